; disabling: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; expected answer: unsat
; benchmark generated from python API
(set-info :status unknown)
(declare-fun a0_2_wait () Int)
(assert
 (or (and (>= a0_2_wait (+ 0 1)) (>= 0 a0_2_wait))))
(check-sat)
