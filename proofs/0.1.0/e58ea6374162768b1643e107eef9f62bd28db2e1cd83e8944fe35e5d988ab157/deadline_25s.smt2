; patrol: every way the task can go ends by tick 2500 (25 s)
; expected answer: unsat
; benchmark generated from python API
(set-info :status unknown)
(declare-fun a0_8_move_1_ () Int)
(declare-fun a0_7_turn_to_0_ () Int)
(declare-fun a0_6_move_1_ () Int)
(declare-fun a0_5_turn_to_180_ () Int)
(declare-fun a0_4_move_1_ () Int)
(declare-fun a0_3_turn_to_0_ () Int)
(declare-fun a0_2_move_1_ () Int)
(declare-fun a0_1_turn_to_180_ () Int)
(assert
 (let (($x50 (and (>= a0_1_turn_to_180_ (+ 0 1)) (<= a0_1_turn_to_180_ (+ 0 217)) (>= a0_2_move_1_ (+ a0_1_turn_to_180_ 195)) (<= a0_2_move_1_ (+ a0_1_turn_to_180_ 290)) (>= a0_3_turn_to_0_ (+ a0_2_move_1_ 1)) (<= a0_3_turn_to_0_ (+ a0_2_move_1_ 217)) (>= a0_4_move_1_ (+ a0_3_turn_to_0_ 195)) (<= a0_4_move_1_ (+ a0_3_turn_to_0_ 290)) (>= a0_5_turn_to_180_ (+ a0_4_move_1_ 1)) (<= a0_5_turn_to_180_ (+ a0_4_move_1_ 217)) (>= a0_6_move_1_ (+ a0_5_turn_to_180_ 195)) (<= a0_6_move_1_ (+ a0_5_turn_to_180_ 290)) (>= a0_7_turn_to_0_ (+ a0_6_move_1_ 1)) (<= a0_7_turn_to_0_ (+ a0_6_move_1_ 217)) (>= a0_8_move_1_ (+ a0_7_turn_to_0_ 195)) (<= a0_8_move_1_ (+ a0_7_turn_to_0_ 290)))))
(or (and $x50 (> a0_8_move_1_ 2500)))))
(check-sat)
