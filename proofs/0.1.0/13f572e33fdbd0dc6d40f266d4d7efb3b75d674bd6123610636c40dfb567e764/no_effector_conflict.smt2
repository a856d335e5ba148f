; concurrent: no two phases in different parallel branches that drive one actuator are active on a common tick (0 candidate pair(s) in different branches of 0 sharing an actuator, over 1 alternative(s))
; frob-obligation-1: property 'no effector conflict' (conflict) of concurrent (lyons.py:314)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_forward () Int)
(declare-fun a0_2_beeper () Int)
(declare-fun a0_3_both_end () Int)

; alternative 0 of 1
;   #1 forward (line 152, branch p1.body > p2.0): [0, a0_1_forward), window 30..30, claims base.steer+base.throttle
;   #2 beeper (line 166, branch p1.body > p2.1): [0, a0_2_beeper), window 50..50, claims buzzer
;   the task ends at tick a0_3_both_end
;   no two of its phases claim one actuator
(define-fun alt_0 () Bool
 (and (>= a0_1_forward (+ 0 30))
     (<= a0_1_forward (+ 0 30))
     (>= a0_2_beeper (+ 0 50))
     (<= a0_2_beeper (+ 0 50))
     (>= a0_3_both_end a0_1_forward)
     (>= a0_3_both_end a0_2_beeper)
     (or (= a0_3_both_end a0_1_forward) (= a0_3_both_end a0_2_beeper))))

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (and alt_0 false))
(assert violation)
(check-sat)
