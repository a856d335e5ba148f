; goto_with_nudge: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; expected answer: unsat
; benchmark generated from python API
(set-info :status unknown)
(declare-fun a1_5_till () Int)
(declare-fun a1_2_goto_point__2_0__0_0__ () Int)
(declare-fun a0_4_till () Int)
(declare-fun a0_2_goto_point__2_0__0_0__ () Int)
(assert
 (let (($x21 (and (>= a1_2_goto_point__2_0__0_0__ (+ 0 1)) (>= 0 a1_2_goto_point__2_0__0_0__))))
(let (($x11 (and (>= a0_2_goto_point__2_0__0_0__ (+ 0 1)) (>= 0 a0_2_goto_point__2_0__0_0__))))
(or $x11 (and (>= a0_4_till (+ 0 200)) (>= 0 a0_4_till)) $x21 (and (>= a1_5_till (+ 0 200)) (>= 0 a1_5_till))))))
(check-sat)
