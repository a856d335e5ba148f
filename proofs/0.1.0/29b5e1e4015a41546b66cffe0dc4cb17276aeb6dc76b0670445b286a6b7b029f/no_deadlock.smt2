; announce_after: no alternative reaches a wait that can never end (0 candidate wait(s) of 0 over 1 alternative(s)); a receive blocks only if every message on its topic was taken by another
; frob-obligation-1: property 'no deadlock' (deadlock) of announce_after (wrong_never.py:55)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_goto_point__2_0__0_0__ () Int)

; alternative 0 of 1
;   #1 goto_point((2.0, 0.0)) (line 48, branch p1.body): [0, a0_1_goto_point__2_0__0_0__), window 1.., claims base.steer+base.throttle
;   #2 speaker := 'arrived' (line 49, branch p1.body): an instant at a0_1_goto_point__2_0__0_0__, claims speaker
;   the task ends at tick a0_1_goto_point__2_0__0_0__
;   none of its phases waits for an event or a message
(define-fun alt_0 () Bool
 (and (>= a0_1_goto_point__2_0__0_0__ (+ 0 1))))

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (and alt_0 false))
(assert violation)
(check-sat)
