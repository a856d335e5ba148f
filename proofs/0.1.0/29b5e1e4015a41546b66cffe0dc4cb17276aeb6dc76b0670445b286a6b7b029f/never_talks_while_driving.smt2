; announce_after: on no tick of any run is 'never never talks while driving' broken (taking whether heading is written, whether speaker is written, whether speed is written as any value)
; frob-obligation-1: property 'never talks while driving' (never) of announce_after (wrong_never.py:36)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_goto_point__2_0__0_0__ () Int)
(declare-fun at!0 () Int)
(declare-fun p0!free1 () Bool)
(declare-fun p0!free2 () Bool)
(declare-fun p0!free3 () Bool)

; alternative 0 of 1
;   #1 goto_point((2.0, 0.0)) (line 48, branch p1.body): [0, a0_1_goto_point__2_0__0_0__), window 1.., claims base.steer+base.throttle
;   #2 speaker := 'arrived' (line 49, branch p1.body): an instant at a0_1_goto_point__2_0__0_0__, claims speaker
;   the task ends at tick a0_1_goto_point__2_0__0_0__
(define-fun alt_0 () Bool
 (and (>= a0_1_goto_point__2_0__0_0__ (+ 0 1))))

; a tick at!0 of alternative 0, from its start to its end a0_1_goto_point__2_0__0_0__
(define-fun alt_0_tick () Bool
 (and (>= at!0 0) (<= at!0 a0_1_goto_point__2_0__0_0__)))

;   on which the predicate is true (taking whether speaker is written, whether heading is written, whether speed is written as any value)
(define-fun alt_0_broken () Bool
 (let ((a!1 (or (and (<= a0_1_goto_point__2_0__0_0__ at!0)
                    (< at!0 (+ a0_1_goto_point__2_0__0_0__ 1)))))
      (a!2 (and (or (and (<= 0 at!0) (< at!0 a0_1_goto_point__2_0__0_0__)))
                p0!free2))
      (a!3 (and (or (and (<= 0 at!0) (< at!0 a0_1_goto_point__2_0__0_0__)))
                p0!free3)))
  (and a!1 p0!free1 (or a!2 a!3))))

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (and alt_0 alt_0_tick alt_0_broken))
(assert violation)
(check-sat)
