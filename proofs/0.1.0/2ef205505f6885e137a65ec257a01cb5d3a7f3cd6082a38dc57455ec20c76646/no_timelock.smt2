; goto_khepera: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; expected answer: unsat
; benchmark generated from python API
(set-info :status unknown)
(declare-fun a0_1_goto_point_wheels_1__2_ () Int)
(assert
 (let (($x11 (and (>= a0_1_goto_point_wheels_1__2_ (+ 0 1)) (>= 0 a0_1_goto_point_wheels_1__2_))))
(or $x11)))
(check-sat)
