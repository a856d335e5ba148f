; sequential: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; expected answer: unsat
; benchmark generated from python API
(set-info :status unknown)
(declare-fun a0_1_forward () Int)
(declare-fun a0_2_spin () Int)
(assert
 (let (($x17 (and (>= a0_2_spin (+ a0_1_forward 20)) (<= a0_2_spin a0_1_forward))))
(or (and (>= a0_1_forward (+ 0 30)) (>= 0 a0_1_forward)) $x17)))
(check-sat)
