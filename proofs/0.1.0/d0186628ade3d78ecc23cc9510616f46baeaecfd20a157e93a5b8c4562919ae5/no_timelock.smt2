; traffic: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; expected answer: unsat
; benchmark generated from python API
(set-info :status unknown)
(declare-fun a0_1_traffic () Int)
(assert
 (or (and (>= a0_1_traffic (+ 0 1)) (>= 0 a0_1_traffic))))
(check-sat)
