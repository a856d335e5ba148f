; voting_goalkeeper: no alternative reaches a wait that can never end (0 candidate wait(s) of 0 over 1 alternative(s)); a receive blocks only if every message on its topic was taken by another
; frob-obligation-1: property 'no deadlock' (deadlock) of voting_goalkeeper (goalkeeper.py:185)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat

; alternative 0 of 1
;   #1 voting_keeper (line 185, branch p1.body): [0, never ends), window 1.., claims base.steer+base.throttle
;   none of its phases waits for an event or a message
(define-fun alt_0 () Bool
 true)

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (and alt_0 false))
(assert violation)
(check-sat)
