; disabling: no two phases in different parallel branches that drive one actuator are active on a common tick (0 candidate pair(s) in different branches of 0 sharing an actuator, over 1 alternative(s))
; frob-obligation-1: property 'no effector conflict' (conflict) of disabling (lyons.py:317)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_race_end () Int)
(declare-fun a0_2_wait () Int)

; alternative 0 of 1
;   #1 set_wheel_speeds (line 317, branch p1.body > p2.0): [0, never ends) (active until a0_1_race_end), window 1.., claims base.steer+base.throttle
;   #2 wait (line 318, branch p1.body > p2.1): [0, a0_2_wait), window 1..
;   the task ends at tick a0_1_race_end
;   no two of its phases claim one actuator
(define-fun alt_0 () Bool
 (and (>= a0_2_wait (+ 0 1)) (= a0_1_race_end a0_2_wait)))

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (and alt_0 false))
(assert violation)
(check-sat)
