; drop_off_object: every way the task can go ends by tick 150 (1.5 s)
; expected answer: unsat
; benchmark generated from python API
(set-info :status unknown)
(declare-fun a1_2_finish_drop_off () Int)
(declare-fun a1_1_start_drop_off () Int)
(declare-fun a0_2_finish_drop_off () Int)
(declare-fun a0_1_start_drop_off () Int)
(assert
 (let (($x26 (and (>= a1_1_start_drop_off (+ 0 50)) (<= a1_1_start_drop_off (+ 0 50)) (>= a1_2_finish_drop_off (+ a1_1_start_drop_off 50)) (<= a1_2_finish_drop_off (+ a1_1_start_drop_off 50)))))
(let (($x15 (and (>= a0_1_start_drop_off (+ 0 50)) (<= a0_1_start_drop_off (+ 0 50)) (>= a0_2_finish_drop_off (+ a0_1_start_drop_off 50)) (<= a0_2_finish_drop_off (+ a0_1_start_drop_off 50)))))
(or (and $x15 (> a0_2_finish_drop_off 150)) (and $x26 (> a1_2_finish_drop_off 150))))))
(check-sat)
