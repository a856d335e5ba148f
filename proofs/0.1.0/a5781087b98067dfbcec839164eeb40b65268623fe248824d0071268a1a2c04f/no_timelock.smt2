; drop_off_object: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; expected answer: unsat
; benchmark generated from python API
(set-info :status unknown)
(declare-fun a1_1_start_drop_off () Int)
(declare-fun a1_2_finish_drop_off () Int)
(declare-fun a0_1_start_drop_off () Int)
(declare-fun a0_2_finish_drop_off () Int)
(assert
 (let (($x25 (and (>= a1_2_finish_drop_off (+ a1_1_start_drop_off 50)) (<= a1_2_finish_drop_off a1_1_start_drop_off))))
(let (($x20 (and (>= a1_1_start_drop_off (+ 0 50)) (>= 0 a1_1_start_drop_off))))
(let (($x16 (and (>= a0_2_finish_drop_off (+ a0_1_start_drop_off 50)) (<= a0_2_finish_drop_off a0_1_start_drop_off))))
(let (($x11 (and (>= a0_1_start_drop_off (+ 0 50)) (>= 0 a0_1_start_drop_off))))
(or $x11 $x16 $x20 $x25))))))
(check-sat)
