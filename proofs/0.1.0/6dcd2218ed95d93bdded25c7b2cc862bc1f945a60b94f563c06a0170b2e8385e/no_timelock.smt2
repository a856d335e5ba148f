; click_beeper: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; frob-obligation-1: property 'no timelock' (timelock) of click_beeper (signal_click.py:126)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat

; alternative 0 of 1
;   #1 set_buzzer (line 126, branch p1.body): [0, never ends), window 1.., claims buzzer
;   none of its phases ends by itself
(define-fun alt_0 () Bool
 true)

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (and alt_0 false))
(assert violation)
(check-sat)
