; courier_waits_forever: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; frob-obligation-1: property 'no timelock' (timelock) of courier_waits_forever (wrong_deadlock.py:33)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_goto_point__1_0__0_0__ () Int)
(declare-fun a0_2_receive_loaded_ () Int)
(declare-fun a0_3_goto_point__0_0__0_0__ () Int)
(declare-fun a0_4_both_end () Int)
(declare-fun a1_1_goto_point__1_0__0_0__ () Int)

; alternative 0 of 2
;   #1 goto_point((1.0, 0.0)) (line 22, branch p1.body > p2.0): [0, a0_1_goto_point__1_0__0_0__), window 1.., claims base.steer+base.throttle
;   #2 receive(loaded) (line 23, branch p1.body > p2.0): [a0_1_goto_point__1_0__0_0__, a0_2_receive_loaded_), window 0..
;   #3 goto_point((0.0, 0.0)) (line 24, branch p1.body > p2.0): [a0_2_receive_loaded_, a0_3_goto_point__0_0__0_0__), window 1.., claims base.steer+base.throttle
;   #4 speaker := 'loading' (line 29, branch p1.body > p2.1): an instant at 0, claims speaker
;   #5 send(ready) (line 30, branch p1.body > p2.1): an instant at 0
;   the task ends at tick a0_4_both_end
(define-fun alt_0 () Bool
 (and (>= a0_1_goto_point__1_0__0_0__ (+ 0 1))
     (>= a0_2_receive_loaded_ (+ a0_1_goto_point__1_0__0_0__ 0))
     (>= a0_3_goto_point__0_0__0_0__ (+ a0_2_receive_loaded_ 1))
     (>= a0_4_both_end a0_3_goto_point__0_0__0_0__)
     (<= 0 a0_4_both_end)
     (or (= a0_4_both_end a0_3_goto_point__0_0__0_0__) (= 0 a0_4_both_end))
     (=> (or (< a0_1_goto_point__1_0__0_0__ a0_2_receive_loaded_)
             (= a0_2_receive_loaded_ a0_1_goto_point__1_0__0_0__))
         false)))

; alternative 1 of 2
;   #1 goto_point((1.0, 0.0)) (line 22, branch p1.body > p2.0): [0, a1_1_goto_point__1_0__0_0__), window 1.., claims base.steer+base.throttle
;   #2 receive(loaded) (line 23, branch p1.body > p2.0): [a1_1_goto_point__1_0__0_0__, never ends), window 1..
;   #3 speaker := 'loading' (line 29, branch p1.body > p2.1): an instant at 0, claims speaker
;   #4 send(ready) (line 30, branch p1.body > p2.1): an instant at 0
(define-fun alt_1 () Bool
 (and (>= a1_1_goto_point__1_0__0_0__ (+ 0 1)) (<= (+ 0) 0)))

; a phase of alternative 0 ends on the tick it starts, although its window (in alt_0) makes it
;    take at least its lower bound: #1 1.., #3 1..
(define-fun alt_0_instant () Bool
 (or (and (>= a0_1_goto_point__1_0__0_0__ (+ 0 1))
         (>= 0 a0_1_goto_point__1_0__0_0__))
    (and (>= a0_3_goto_point__0_0__0_0__ (+ a0_2_receive_loaded_ 1))
         (<= a0_3_goto_point__0_0__0_0__ a0_2_receive_loaded_))))

; a phase of alternative 1 ends on the tick it starts, although its window (in alt_1) makes it
;    take at least its lower bound: #1 1..
(define-fun alt_1_instant () Bool
 (and (>= a1_1_goto_point__1_0__0_0__ (+ 0 1))
     (>= 0 a1_1_goto_point__1_0__0_0__)))

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (or (and alt_0 alt_0_instant) (and alt_1 alt_1_instant)))
(assert violation)
(check-sat)
