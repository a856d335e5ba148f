; goto_with_nudge: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; frob-obligation-1: property 'no timelock' (timelock) of goto_with_nudge (wrong_conflict.py:31)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_race_end () Int)
(declare-fun a0_2_goto_point__2_0__0_0__ () Int)
(declare-fun a0_3_race_end () Int)
(declare-fun a0_4_till () Int)
(declare-fun a0_5_stop () Int)
(declare-fun a0_6_stop () Int)
(declare-fun a1_1_race_end () Int)
(declare-fun a1_2_goto_point__2_0__0_0__ () Int)
(declare-fun a1_3_stop () Int)
(declare-fun a1_4_race_end () Int)
(declare-fun a1_5_till () Int)

; alternative 0 of 2
;   #1 goto_point((2.0, 0.0)) (line 29, branch p1.body > p2.0): [0, a0_2_goto_point__2_0__0_0__), window 1.., claims base.steer+base.throttle
;   #2 till (line 28, branch p1.body > p2.1 > p3.0): [0, a0_4_till) (active until a0_5_stop), window 200..200
;   #3 set_wheel_speeds (line 28, branch p1.body > p2.1 > p3.1): [0, never ends) (active until a0_6_stop), window 1.., claims base.steer+base.throttle
;   the task ends at tick a0_1_race_end
(define-fun alt_0 () Bool
 (and (>= a0_2_goto_point__2_0__0_0__ (+ 0 1))
     (>= a0_4_till (+ 0 200))
     (<= a0_4_till (+ 0 200))
     (<= a0_5_stop a0_4_till)
     (<= a0_5_stop a0_1_race_end)
     (or (= a0_5_stop a0_4_till) (= a0_5_stop a0_1_race_end))
     (<= a0_6_stop a0_1_race_end)
     (<= a0_6_stop a0_3_race_end)
     (or (= a0_6_stop a0_1_race_end) (= a0_6_stop a0_3_race_end))
     (= a0_3_race_end a0_4_till)
     (= a0_1_race_end a0_2_goto_point__2_0__0_0__)
     (>= a0_3_race_end a0_1_race_end)))

; alternative 1 of 2
;   #1 goto_point((2.0, 0.0)) (line 29, branch p1.body > p2.0): [0, a1_2_goto_point__2_0__0_0__) (active until a1_3_stop), window 1.., claims base.steer+base.throttle
;   #2 till (line 28, branch p1.body > p2.1 > p3.0): [0, a1_5_till), window 200..200
;   #3 set_wheel_speeds (line 28, branch p1.body > p2.1 > p3.1): [0, never ends) (active until a1_4_race_end), window 1.., claims base.steer+base.throttle
;   the task ends at tick a1_1_race_end
(define-fun alt_1 () Bool
 (and (>= a1_2_goto_point__2_0__0_0__ (+ 0 1))
     (<= a1_3_stop a1_2_goto_point__2_0__0_0__)
     (<= a1_3_stop a1_1_race_end)
     (or (= a1_3_stop a1_2_goto_point__2_0__0_0__) (= a1_3_stop a1_1_race_end))
     (>= a1_5_till (+ 0 200))
     (<= a1_5_till (+ 0 200))
     (= a1_4_race_end a1_5_till)
     (= a1_1_race_end a1_4_race_end)
     (> a1_2_goto_point__2_0__0_0__ a1_1_race_end)))

; a phase of alternative 0 ends on the tick it starts, although its window (in alt_0) makes it
;    take at least its lower bound: #1 1.., #2 200..
(define-fun alt_0_instant () Bool
 (or (and (>= a0_2_goto_point__2_0__0_0__ (+ 0 1))
         (>= 0 a0_2_goto_point__2_0__0_0__))
    (and (>= a0_4_till (+ 0 200)) (>= 0 a0_4_till))))

; a phase of alternative 1 ends on the tick it starts, although its window (in alt_1) makes it
;    take at least its lower bound: #1 1.., #2 200..
(define-fun alt_1_instant () Bool
 (or (and (>= a1_2_goto_point__2_0__0_0__ (+ 0 1))
         (>= 0 a1_2_goto_point__2_0__0_0__))
    (and (>= a1_5_till (+ 0 200)) (>= 0 a1_5_till))))

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (or (and alt_0 alt_0_instant) (and alt_1 alt_1_instant)))
(assert violation)
(check-sat)
