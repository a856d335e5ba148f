; announce_after: on no tick of any run is 'never never talks while driving' broken (taking whether heading is written, whether speaker is written, whether speed is written as any value)
; expected answer: unsat
; benchmark generated from python API
(set-info :status unknown)
(declare-fun p0!free3 () Bool)
(declare-fun a0_1_goto_point__2_0__0_0__ () Int)
(declare-fun at!0 () Int)
(declare-fun p0!free2 () Bool)
(declare-fun p0!free1 () Bool)
(assert
 (let (($x24 (or (and (<= 0 at!0) (< at!0 a0_1_goto_point__2_0__0_0__)))))
(let (($x14 (<= a0_1_goto_point__2_0__0_0__ at!0)))
(let (($x20 (and (or (and $x14 (< at!0 (+ a0_1_goto_point__2_0__0_0__ 1)))) p0!free1)))
(let (($x12 (>= at!0 0)))
(let (($x31 (and (and (>= a0_1_goto_point__2_0__0_0__ (+ 0 1))) $x12 (<= at!0 a0_1_goto_point__2_0__0_0__) (and $x20 (or (and $x24 p0!free2) (and $x24 p0!free3))))))
(or $x31)))))))
(check-sat)
