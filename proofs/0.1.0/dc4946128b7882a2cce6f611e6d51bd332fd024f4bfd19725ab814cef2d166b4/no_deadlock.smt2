; courier: no alternative reaches a wait that can never end (1 candidate wait(s) over 2 alternative(s)); a receive blocks only if every message on its topic was taken by another
; expected answer: unsat
; benchmark generated from python API
(set-info :status unknown)
(declare-fun a1_1_goto_point__1_0__0_0__ () Int)
(assert
 (let (($x14 (and (>= a1_1_goto_point__1_0__0_0__ (+ 0 1)) (<= (+ (ite (< 0 (+ 0 1)) 1 0)) 0))))
(or (and $x14 true))))
(check-sat)
