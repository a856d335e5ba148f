; concurrent: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; expected answer: unsat
; benchmark generated from python API
(set-info :status unknown)
(declare-fun a0_2_beeper () Int)
(declare-fun a0_1_forward () Int)
(assert
 (or (and (>= a0_1_forward (+ 0 30)) (>= 0 a0_1_forward)) (and (>= a0_2_beeper (+ 0 50)) (>= 0 a0_2_beeper))))
(check-sat)
