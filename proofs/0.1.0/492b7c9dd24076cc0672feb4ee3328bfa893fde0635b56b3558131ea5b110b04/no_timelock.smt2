; conditional: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; expected answer: unsat
; benchmark generated from python API
(set-info :status unknown)
(declare-fun a1_1_measure () Int)
(declare-fun a1_2_forward () Int)
(declare-fun a0_1_measure () Int)
(declare-fun a0_2_spin () Int)
(assert
 (let (($x27 (and (>= a1_2_forward (+ a1_1_measure 30)) (<= a1_2_forward a1_1_measure))))
(let (($x17 (and (>= a0_2_spin (+ a0_1_measure 20)) (<= a0_2_spin a0_1_measure))))
(or (and (>= a0_1_measure (+ 0 5)) (>= 0 a0_1_measure)) $x17 (and (>= a1_1_measure (+ 0 5)) (>= 0 a1_1_measure)) $x27))))
(check-sat)
