; courier_waits_forever: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; expected answer: unsat
; benchmark generated from python API
(set-info :status unknown)
(declare-fun a1_1_goto_point__1_0__0_0__ () Int)
(declare-fun a0_2_receive_loaded_ () Int)
(declare-fun a0_3_goto_point__0_0__0_0__ () Int)
(declare-fun a0_1_goto_point__1_0__0_0__ () Int)
(assert
 (let (($x25 (and (>= a1_1_goto_point__1_0__0_0__ (+ 0 1)) (>= 0 a1_1_goto_point__1_0__0_0__))))
(let (($x21 (and (>= a0_3_goto_point__0_0__0_0__ (+ a0_2_receive_loaded_ 1)) (<= a0_3_goto_point__0_0__0_0__ a0_2_receive_loaded_))))
(let (($x16 (and (>= a0_2_receive_loaded_ (+ a0_1_goto_point__1_0__0_0__ 1)) (<= a0_2_receive_loaded_ a0_1_goto_point__1_0__0_0__))))
(let (($x11 (and (>= a0_1_goto_point__1_0__0_0__ (+ 0 1)) (>= 0 a0_1_goto_point__1_0__0_0__))))
(or $x11 $x16 $x21 $x25))))))
(check-sat)
