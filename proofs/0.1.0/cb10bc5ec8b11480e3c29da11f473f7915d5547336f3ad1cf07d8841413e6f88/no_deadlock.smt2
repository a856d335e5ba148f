; click_beeper: no alternative reaches a wait that can never end (0 candidate wait(s) over 1 alternative(s)); a receive blocks only if every message on its topic was taken by another
; expected answer: unsat
; benchmark generated from python API
(set-info :status unknown)
(assert
 false)
(check-sat)
