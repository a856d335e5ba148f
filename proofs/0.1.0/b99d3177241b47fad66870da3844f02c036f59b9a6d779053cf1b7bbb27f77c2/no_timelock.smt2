; announce_early: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; frob-obligation-1: property 'no timelock' (timelock) of announce_early (wrong_never.py:52)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_goto_point__2_0__0_0__ () Int)
(declare-fun a0_2_wait () Int)
(declare-fun a0_3_both_end () Int)

; alternative 0 of 1
;   #1 goto_point((2.0, 0.0)) (line 52, branch p1.body > p2.0): [0, a0_1_goto_point__2_0__0_0__), window 1.., claims base.steer+base.throttle
;   #2 wait (line 42, branch p1.body > p2.1): [0, a0_2_wait), window 100..100
;   #3 speaker := 'arrived' (line 43, branch p1.body > p2.1): an instant at a0_2_wait, claims speaker
;   the task ends at tick a0_3_both_end
(define-fun alt_0 () Bool
 (and (>= a0_1_goto_point__2_0__0_0__ (+ 0 1))
     (>= a0_2_wait (+ 0 100))
     (<= a0_2_wait (+ 0 100))
     (>= a0_3_both_end a0_1_goto_point__2_0__0_0__)
     (>= a0_3_both_end a0_2_wait)
     (or (= a0_3_both_end a0_1_goto_point__2_0__0_0__)
         (= a0_3_both_end a0_2_wait))))

; a phase of alternative 0 ends on the tick it starts, although its window (in alt_0) makes it
;    take at least its lower bound: #1 1.., #2 100..
(define-fun alt_0_instant () Bool
 (or (and (>= a0_1_goto_point__2_0__0_0__ (+ 0 1))
         (>= 0 a0_1_goto_point__2_0__0_0__))
    (and (>= a0_2_wait (+ 0 100)) (>= 0 a0_2_wait))))

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (and alt_0 alt_0_instant))
(assert violation)
(check-sat)
