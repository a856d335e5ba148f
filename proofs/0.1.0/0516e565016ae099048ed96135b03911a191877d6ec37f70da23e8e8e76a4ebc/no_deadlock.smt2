; arbitrated: no alternative reaches a wait that can never end (0 candidate wait(s) of 0 over 1 alternative(s)); a receive blocks only if every message on its topic was taken by another
; frob-obligation-1: property 'no deadlock' (deadlock) of arbitrated (wrong_conflict.py:38)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_race_end () Int)
(declare-fun a0_2_till () Int)

; alternative 0 of 1
;   #1 till (line 38, branch p1.body > p2.0): [0, a0_2_till), window 200..200
;   #2 set_wheel_speeds>set_wheel_speeds (line 38, branch p1.body > p2.1): [0, never ends) (active until a0_1_race_end), window 1.., claims base.steer+base.throttle
;   the task ends at tick a0_1_race_end
;   none of its phases waits for an event or a message
(define-fun alt_0 () Bool
 (and (>= a0_2_till (+ 0 200))
     (<= a0_2_till (+ 0 200))
     (= a0_1_race_end a0_2_till)))

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (and alt_0 false))
(assert violation)
(check-sat)
