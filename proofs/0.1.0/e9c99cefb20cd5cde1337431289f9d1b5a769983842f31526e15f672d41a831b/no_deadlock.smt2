; sequential: no alternative reaches a wait that can never end (0 candidate wait(s) of 0 over 1 alternative(s)); a receive blocks only if every message on its topic was taken by another
; frob-obligation-1: property 'no deadlock' (deadlock) of sequential (lyons.py:313)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_forward () Int)
(declare-fun a0_2_spin () Int)

; alternative 0 of 1
;   #1 forward (line 152, branch p1.body): [0, a0_1_forward), window 30..30, claims base.steer+base.throttle
;   #2 spin (line 158, branch p1.body): [a0_1_forward, a0_2_spin), window 20..20, claims base.steer+base.throttle
;   the task ends at tick a0_2_spin
;   none of its phases waits for an event or a message
(define-fun alt_0 () Bool
 (and (>= a0_1_forward (+ 0 30))
     (<= a0_1_forward (+ 0 30))
     (>= a0_2_spin (+ a0_1_forward 20))
     (<= a0_2_spin (+ a0_1_forward 20))))

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (and alt_0 false))
(assert violation)
(check-sat)
