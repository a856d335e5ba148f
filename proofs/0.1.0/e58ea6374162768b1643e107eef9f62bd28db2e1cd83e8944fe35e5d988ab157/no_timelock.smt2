; patrol: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; expected answer: unsat
; benchmark generated from python API
(set-info :status unknown)
(declare-fun a0_7_turn_to_0_ () Int)
(declare-fun a0_8_move_1_ () Int)
(declare-fun a0_6_move_1_ () Int)
(declare-fun a0_5_turn_to_180_ () Int)
(declare-fun a0_4_move_1_ () Int)
(declare-fun a0_3_turn_to_0_ () Int)
(declare-fun a0_2_move_1_ () Int)
(declare-fun a0_1_turn_to_180_ () Int)
(assert
 (let (($x47 (and (>= a0_8_move_1_ (+ a0_7_turn_to_0_ 195)) (<= a0_8_move_1_ a0_7_turn_to_0_))))
(let (($x42 (and (>= a0_7_turn_to_0_ (+ a0_6_move_1_ 1)) (<= a0_7_turn_to_0_ a0_6_move_1_))))
(let (($x37 (and (>= a0_6_move_1_ (+ a0_5_turn_to_180_ 195)) (<= a0_6_move_1_ a0_5_turn_to_180_))))
(let (($x32 (and (>= a0_5_turn_to_180_ (+ a0_4_move_1_ 1)) (<= a0_5_turn_to_180_ a0_4_move_1_))))
(let (($x27 (and (>= a0_4_move_1_ (+ a0_3_turn_to_0_ 195)) (<= a0_4_move_1_ a0_3_turn_to_0_))))
(let (($x22 (and (>= a0_3_turn_to_0_ (+ a0_2_move_1_ 1)) (<= a0_3_turn_to_0_ a0_2_move_1_))))
(let (($x17 (and (>= a0_2_move_1_ (+ a0_1_turn_to_180_ 195)) (<= a0_2_move_1_ a0_1_turn_to_180_))))
(let (($x11 (and (>= a0_1_turn_to_180_ (+ 0 1)) (>= 0 a0_1_turn_to_180_))))
(or $x11 $x17 $x22 $x27 $x32 $x37 $x42 $x47))))))))))
(check-sat)
