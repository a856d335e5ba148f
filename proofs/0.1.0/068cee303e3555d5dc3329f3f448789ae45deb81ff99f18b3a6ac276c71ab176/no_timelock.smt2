; arbitrated: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; expected answer: unsat
; benchmark generated from python API
(set-info :status unknown)
(declare-fun a0_2_till () Int)
(assert
 (or (and (>= a0_2_till (+ 0 200)) (>= 0 a0_2_till))))
(check-sat)
