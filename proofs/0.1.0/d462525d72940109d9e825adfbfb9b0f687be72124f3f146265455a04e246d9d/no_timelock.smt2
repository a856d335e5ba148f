; approach_track: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; frob-obligation-1: property 'no timelock' (timelock) of approach_track (rap_approach_track.py:118)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_10_goto_point__2_0__1_0__ () Int)
(declare-fun a0_11_stop () Int)
(declare-fun a0_12_iteration () Int)
(declare-fun a0_13_wait () Int)
(declare-fun a0_14_stop () Int)
(declare-fun a0_15_move__0_3_ () Int)
(declare-fun a0_1_race_end () Int)
(declare-fun a0_2_till () Int)
(declare-fun a0_3_race_end () Int)
(declare-fun a0_4_till () Int)
(declare-fun a0_5_stop () Int)
(declare-fun a0_6_race_end () Int)
(declare-fun a0_7_till () Int)
(declare-fun a0_8_stop () Int)
(declare-fun a0_9_race_end () Int)
(declare-fun a1_10_race_end () Int)
(declare-fun a1_11_goto_point__2_0__1_0__ () Int)
(declare-fun a1_12_iteration () Int)
(declare-fun a1_13_wait () Int)
(declare-fun a1_14_stop () Int)
(declare-fun a1_1_race_end () Int)
(declare-fun a1_2_till () Int)
(declare-fun a1_3_stop () Int)
(declare-fun a1_4_race_end () Int)
(declare-fun a1_5_till () Int)
(declare-fun a1_6_stop () Int)
(declare-fun a1_7_race_end () Int)
(declare-fun a1_8_till () Int)
(declare-fun a1_9_stop () Int)
(declare-fun a2_10_goto_point__2_0__1_0__ () Int)
(declare-fun a2_11_stop () Int)
(declare-fun a2_12_iteration () Int)
(declare-fun a2_13_wait () Int)
(declare-fun a2_14_stop () Int)
(declare-fun a2_15_move__0_3_ () Int)
(declare-fun a2_1_race_end () Int)
(declare-fun a2_2_till () Int)
(declare-fun a2_3_race_end () Int)
(declare-fun a2_4_till () Int)
(declare-fun a2_5_stop () Int)
(declare-fun a2_6_race_end () Int)
(declare-fun a2_7_till () Int)
(declare-fun a2_8_stop () Int)
(declare-fun a2_9_race_end () Int)
(declare-fun a3_10_goto_point__2_0__1_0__ () Int)
(declare-fun a3_11_stop () Int)
(declare-fun a3_12_iteration () Int)
(declare-fun a3_13_wait () Int)
(declare-fun a3_14_stop () Int)
(declare-fun a3_1_race_end () Int)
(declare-fun a3_2_till () Int)
(declare-fun a3_3_stop () Int)
(declare-fun a3_4_race_end () Int)
(declare-fun a3_5_till () Int)
(declare-fun a3_6_race_end () Int)
(declare-fun a3_7_till () Int)
(declare-fun a3_8_stop () Int)
(declare-fun a3_9_race_end () Int)
(declare-fun a4_10_goto_point__2_0__1_0__ () Int)
(declare-fun a4_11_stop () Int)
(declare-fun a4_12_iteration () Int)
(declare-fun a4_13_wait () Int)
(declare-fun a4_14_stop () Int)
(declare-fun a4_15_move__0_3_ () Int)
(declare-fun a4_1_race_end () Int)
(declare-fun a4_2_till () Int)
(declare-fun a4_3_race_end () Int)
(declare-fun a4_4_till () Int)
(declare-fun a4_5_stop () Int)
(declare-fun a4_6_race_end () Int)
(declare-fun a4_7_till () Int)
(declare-fun a4_8_stop () Int)
(declare-fun a4_9_race_end () Int)
(declare-fun a5_10_goto_point__2_0__1_0__ () Int)
(declare-fun a5_11_stop () Int)
(declare-fun a5_12_iteration () Int)
(declare-fun a5_13_wait () Int)
(declare-fun a5_14_stop () Int)
(declare-fun a5_15_turn_90_ () Int)
(declare-fun a5_1_race_end () Int)
(declare-fun a5_2_till () Int)
(declare-fun a5_3_stop () Int)
(declare-fun a5_4_race_end () Int)
(declare-fun a5_5_till () Int)
(declare-fun a5_6_stop () Int)
(declare-fun a5_7_race_end () Int)
(declare-fun a5_8_till () Int)
(declare-fun a5_9_race_end () Int)
(declare-fun a6_10_goto_point__2_0__1_0__ () Int)
(declare-fun a6_11_stop () Int)
(declare-fun a6_12_iteration () Int)
(declare-fun a6_13_wait () Int)
(declare-fun a6_14_stop () Int)
(declare-fun a6_15_move__0_3_ () Int)
(declare-fun a6_1_race_end () Int)
(declare-fun a6_2_till () Int)
(declare-fun a6_3_race_end () Int)
(declare-fun a6_4_till () Int)
(declare-fun a6_5_stop () Int)
(declare-fun a6_6_race_end () Int)
(declare-fun a6_7_till () Int)
(declare-fun a6_8_stop () Int)
(declare-fun a6_9_race_end () Int)
(declare-fun a7_10_goto_point__2_0__1_0__ () Int)
(declare-fun a7_11_stop () Int)
(declare-fun a7_12_iteration () Int)
(declare-fun a7_13_wait () Int)
(declare-fun a7_14_stop () Int)
(declare-fun a7_1_race_end () Int)
(declare-fun a7_2_till () Int)
(declare-fun a7_3_stop () Int)
(declare-fun a7_4_race_end () Int)
(declare-fun a7_5_till () Int)
(declare-fun a7_6_race_end () Int)
(declare-fun a7_7_till () Int)
(declare-fun a7_8_stop () Int)
(declare-fun a7_9_race_end () Int)

; alternative 0 of 8
;   #1 camera := True (line 100, branch p1.body): an instant at 0, claims camera
;   #2 till (line 94, branch p1.body > p2.0): [0, a0_2_till), window 1..
;   #3 till (line 93, branch p1.body > p2.1 > p3.0): [0, a0_4_till) (active until a0_5_stop), window 1..
;   #4 till (line 92, branch p1.body > p2.1 > p3.1 > p4.0): [0, a0_7_till) (active until a0_8_stop), window 1..
;   #5 goto_point((2.0, 1.0)) (line 77, branch p1.body > p2.1 > p3.1 > p4.1 > p5.0): [0, a0_10_goto_point__2_0__1_0__) (active until a0_11_stop), window 1.., claims base.steer+base.throttle
;   #6 wait (line 86, branch p1.body > p2.1 > p3.1 > p4.1 > p5.1): [a0_12_iteration, a0_13_wait) (active until a0_14_stop), window 10..10
;   #7 camera := False (line 102, branch p1.body): an instant at a0_1_race_end, claims camera
;   #8 move(-0.3) (line 107, branch p1.body): [a0_1_race_end, a0_15_move__0_3_), window 55..150, claims base.steer+base.throttle
;   the task ends at tick a0_15_move__0_3_
(define-fun alt_0 () Bool
 (and (>= a0_2_till (+ 0 1))
     (>= a0_4_till (+ 0 1))
     (<= a0_5_stop a0_4_till)
     (<= a0_5_stop a0_1_race_end)
     (or (= a0_5_stop a0_4_till) (= a0_5_stop a0_1_race_end))
     (>= a0_7_till (+ 0 1))
     (<= a0_8_stop a0_7_till)
     (<= a0_8_stop a0_1_race_end)
     (<= a0_8_stop a0_3_race_end)
     (or (= a0_8_stop a0_7_till)
         (= a0_8_stop a0_1_race_end)
         (= a0_8_stop a0_3_race_end))
     (>= a0_10_goto_point__2_0__1_0__ (+ 0 1))
     (<= a0_11_stop a0_10_goto_point__2_0__1_0__)
     (<= a0_11_stop a0_1_race_end)
     (<= a0_11_stop a0_3_race_end)
     (<= a0_11_stop a0_6_race_end)
     (or (= a0_11_stop a0_10_goto_point__2_0__1_0__)
         (= a0_11_stop a0_1_race_end)
         (= a0_11_stop a0_3_race_end)
         (= a0_11_stop a0_6_race_end))
     (<= 0 a0_12_iteration)
     (>= a0_13_wait (+ a0_12_iteration 10))
     (<= a0_13_wait (+ a0_12_iteration 10))
     (<= a0_14_stop a0_13_wait)
     (<= a0_14_stop a0_1_race_end)
     (<= a0_14_stop a0_3_race_end)
     (<= a0_14_stop a0_6_race_end)
     (<= a0_14_stop a0_9_race_end)
     (or (= a0_14_stop a0_13_wait)
         (= a0_14_stop a0_1_race_end)
         (= a0_14_stop a0_3_race_end)
         (= a0_14_stop a0_6_race_end)
         (= a0_14_stop a0_9_race_end))
     (= a0_9_race_end a0_10_goto_point__2_0__1_0__)
     (= a0_6_race_end a0_7_till)
     (>= a0_9_race_end a0_6_race_end)
     (= a0_3_race_end a0_4_till)
     (>= a0_6_race_end a0_3_race_end)
     (= a0_1_race_end a0_2_till)
     (>= a0_3_race_end a0_1_race_end)
     (>= a0_15_move__0_3_ (+ a0_1_race_end 55))
     (<= a0_15_move__0_3_ (+ a0_1_race_end 150))))

; alternative 1 of 8
;   #1 camera := True (line 100, branch p1.body): an instant at 0, claims camera
;   #2 till (line 94, branch p1.body > p2.0): [0, a1_2_till) (active until a1_3_stop), window 1..
;   #3 till (line 93, branch p1.body > p2.1 > p3.0): [0, a1_5_till) (active until a1_6_stop), window 1..
;   #4 till (line 92, branch p1.body > p2.1 > p3.1 > p4.0): [0, a1_8_till) (active until a1_9_stop), window 1..
;   #5 goto_point((2.0, 1.0)) (line 77, branch p1.body > p2.1 > p3.1 > p4.1 > p5.0): [0, a1_11_goto_point__2_0__1_0__), window 1.., claims base.steer+base.throttle
;   #6 wait (line 86, branch p1.body > p2.1 > p3.1 > p4.1 > p5.1): [a1_12_iteration, a1_13_wait) (active until a1_14_stop), window 10..10
;   #7 camera := False (line 102, branch p1.body): an instant at a1_1_race_end, claims camera
;   #8 speaker := 'At the target.' (line 112, branch p1.body): an instant at a1_1_race_end, claims speaker
;   the task ends at tick a1_1_race_end
(define-fun alt_1 () Bool
 (and (>= a1_2_till (+ 0 1))
     (<= a1_3_stop a1_2_till)
     (<= a1_3_stop a1_1_race_end)
     (or (= a1_3_stop a1_2_till) (= a1_3_stop a1_1_race_end))
     (>= a1_5_till (+ 0 1))
     (<= a1_6_stop a1_5_till)
     (<= a1_6_stop a1_4_race_end)
     (or (= a1_6_stop a1_5_till) (= a1_6_stop a1_4_race_end))
     (>= a1_8_till (+ 0 1))
     (<= a1_9_stop a1_8_till)
     (<= a1_9_stop a1_7_race_end)
     (or (= a1_9_stop a1_8_till) (= a1_9_stop a1_7_race_end))
     (>= a1_11_goto_point__2_0__1_0__ (+ 0 1))
     (<= 0 a1_12_iteration)
     (>= a1_13_wait (+ a1_12_iteration 10))
     (<= a1_13_wait (+ a1_12_iteration 10))
     (<= a1_14_stop a1_13_wait)
     (<= a1_14_stop a1_10_race_end)
     (or (= a1_14_stop a1_13_wait) (= a1_14_stop a1_10_race_end))
     (= a1_10_race_end a1_11_goto_point__2_0__1_0__)
     (= a1_7_race_end a1_10_race_end)
     (> a1_8_till a1_7_race_end)
     (= a1_4_race_end a1_7_race_end)
     (> a1_5_till a1_4_race_end)
     (= a1_1_race_end a1_4_race_end)
     (> a1_2_till a1_1_race_end)))

; alternative 2 of 8
;   #1 camera := True (line 100, branch p1.body): an instant at 0, claims camera
;   #2 till (line 94, branch p1.body > p2.0): [0, a2_2_till), window 1..
;   #3 till (line 93, branch p1.body > p2.1 > p3.0): [0, a2_4_till) (active until a2_5_stop), window 1..
;   #4 till (line 92, branch p1.body > p2.1 > p3.1 > p4.0): [0, a2_7_till) (active until a2_8_stop), window 1..
;   #5 goto_point((2.0, 1.0)) (line 77, branch p1.body > p2.1 > p3.1 > p4.1 > p5.0): [0, a2_10_goto_point__2_0__1_0__) (active until a2_11_stop), window 1.., claims base.steer+base.throttle
;   #6 wait (line 86, branch p1.body > p2.1 > p3.1 > p4.1 > p5.1): [a2_12_iteration, a2_13_wait) (active until a2_14_stop), window 10..10
;   #7 camera := False (line 102, branch p1.body): an instant at a2_1_race_end, claims camera
;   #8 move(-0.3) (line 107, branch p1.body): [a2_1_race_end, a2_15_move__0_3_), window 55..150, claims base.steer+base.throttle
;   the task ends at tick a2_15_move__0_3_
(define-fun alt_2 () Bool
 (and (>= a2_2_till (+ 0 1))
     (>= a2_4_till (+ 0 1))
     (<= a2_5_stop a2_4_till)
     (<= a2_5_stop a2_1_race_end)
     (<= a2_5_stop a2_3_race_end)
     (or (= a2_5_stop a2_4_till)
         (= a2_5_stop a2_1_race_end)
         (= a2_5_stop a2_3_race_end))
     (>= a2_7_till (+ 0 1))
     (<= a2_8_stop a2_7_till)
     (<= a2_8_stop a2_1_race_end)
     (<= a2_8_stop a2_6_race_end)
     (or (= a2_8_stop a2_7_till)
         (= a2_8_stop a2_1_race_end)
         (= a2_8_stop a2_6_race_end))
     (>= a2_10_goto_point__2_0__1_0__ (+ 0 1))
     (<= a2_11_stop a2_10_goto_point__2_0__1_0__)
     (<= a2_11_stop a2_1_race_end)
     (or (= a2_11_stop a2_10_goto_point__2_0__1_0__)
         (= a2_11_stop a2_1_race_end))
     (<= 0 a2_12_iteration)
     (>= a2_13_wait (+ a2_12_iteration 10))
     (<= a2_13_wait (+ a2_12_iteration 10))
     (<= a2_14_stop a2_13_wait)
     (<= a2_14_stop a2_1_race_end)
     (<= a2_14_stop a2_9_race_end)
     (or (= a2_14_stop a2_13_wait)
         (= a2_14_stop a2_1_race_end)
         (= a2_14_stop a2_9_race_end))
     (= a2_9_race_end a2_10_goto_point__2_0__1_0__)
     (= a2_6_race_end a2_9_race_end)
     (> a2_7_till a2_6_race_end)
     (= a2_3_race_end a2_6_race_end)
     (> a2_4_till a2_3_race_end)
     (= a2_1_race_end a2_2_till)
     (>= a2_3_race_end a2_1_race_end)
     (>= a2_15_move__0_3_ (+ a2_1_race_end 55))
     (<= a2_15_move__0_3_ (+ a2_1_race_end 150))))

; alternative 3 of 8
;   #1 camera := True (line 100, branch p1.body): an instant at 0, claims camera
;   #2 till (line 94, branch p1.body > p2.0): [0, a3_2_till) (active until a3_3_stop), window 1..
;   #3 till (line 93, branch p1.body > p2.1 > p3.0): [0, a3_5_till), window 1..
;   #4 till (line 92, branch p1.body > p2.1 > p3.1 > p4.0): [0, a3_7_till) (active until a3_8_stop), window 1..
;   #5 goto_point((2.0, 1.0)) (line 77, branch p1.body > p2.1 > p3.1 > p4.1 > p5.0): [0, a3_10_goto_point__2_0__1_0__) (active until a3_11_stop), window 1.., claims base.steer+base.throttle
;   #6 wait (line 86, branch p1.body > p2.1 > p3.1 > p4.1 > p5.1): [a3_12_iteration, a3_13_wait) (active until a3_14_stop), window 10..10
;   #7 camera := False (line 102, branch p1.body): an instant at a3_1_race_end, claims camera
;   #8 speaker := 'Camera problem: giving up on the target.' (line 110, branch p1.body): an instant at a3_1_race_end, claims speaker
;   the task ends at tick a3_1_race_end
(define-fun alt_3 () Bool
 (and (>= a3_2_till (+ 0 1))
     (<= a3_3_stop a3_2_till)
     (<= a3_3_stop a3_1_race_end)
     (or (= a3_3_stop a3_2_till) (= a3_3_stop a3_1_race_end))
     (>= a3_5_till (+ 0 1))
     (>= a3_7_till (+ 0 1))
     (<= a3_8_stop a3_7_till)
     (<= a3_8_stop a3_4_race_end)
     (<= a3_8_stop a3_6_race_end)
     (or (= a3_8_stop a3_7_till)
         (= a3_8_stop a3_4_race_end)
         (= a3_8_stop a3_6_race_end))
     (>= a3_10_goto_point__2_0__1_0__ (+ 0 1))
     (<= a3_11_stop a3_10_goto_point__2_0__1_0__)
     (<= a3_11_stop a3_4_race_end)
     (or (= a3_11_stop a3_10_goto_point__2_0__1_0__)
         (= a3_11_stop a3_4_race_end))
     (<= 0 a3_12_iteration)
     (>= a3_13_wait (+ a3_12_iteration 10))
     (<= a3_13_wait (+ a3_12_iteration 10))
     (<= a3_14_stop a3_13_wait)
     (<= a3_14_stop a3_4_race_end)
     (<= a3_14_stop a3_9_race_end)
     (or (= a3_14_stop a3_13_wait)
         (= a3_14_stop a3_4_race_end)
         (= a3_14_stop a3_9_race_end))
     (= a3_9_race_end a3_10_goto_point__2_0__1_0__)
     (= a3_6_race_end a3_9_race_end)
     (> a3_7_till a3_6_race_end)
     (= a3_4_race_end a3_5_till)
     (>= a3_6_race_end a3_4_race_end)
     (= a3_1_race_end a3_4_race_end)
     (> a3_2_till a3_1_race_end)))

; alternative 4 of 8
;   #1 camera := True (line 100, branch p1.body): an instant at 0, claims camera
;   #2 till (line 94, branch p1.body > p2.0): [0, a4_2_till), window 1..
;   #3 till (line 93, branch p1.body > p2.1 > p3.0): [0, a4_4_till) (active until a4_5_stop), window 1..
;   #4 till (line 92, branch p1.body > p2.1 > p3.1 > p4.0): [0, a4_7_till) (active until a4_8_stop), window 1..
;   #5 goto_point((2.0, 1.0)) (line 77, branch p1.body > p2.1 > p3.1 > p4.1 > p5.0): [0, a4_10_goto_point__2_0__1_0__) (active until a4_11_stop), window 1.., claims base.steer+base.throttle
;   #6 wait (line 86, branch p1.body > p2.1 > p3.1 > p4.1 > p5.1): [a4_12_iteration, a4_13_wait) (active until a4_14_stop), window 10..10
;   #7 camera := False (line 102, branch p1.body): an instant at a4_1_race_end, claims camera
;   #8 move(-0.3) (line 107, branch p1.body): [a4_1_race_end, a4_15_move__0_3_), window 55..150, claims base.steer+base.throttle
;   the task ends at tick a4_15_move__0_3_
(define-fun alt_4 () Bool
 (and (>= a4_2_till (+ 0 1))
     (>= a4_4_till (+ 0 1))
     (<= a4_5_stop a4_4_till)
     (<= a4_5_stop a4_1_race_end)
     (or (= a4_5_stop a4_4_till) (= a4_5_stop a4_1_race_end))
     (>= a4_7_till (+ 0 1))
     (<= a4_8_stop a4_7_till)
     (<= a4_8_stop a4_1_race_end)
     (<= a4_8_stop a4_3_race_end)
     (<= a4_8_stop a4_6_race_end)
     (or (= a4_8_stop a4_7_till)
         (= a4_8_stop a4_1_race_end)
         (= a4_8_stop a4_3_race_end)
         (= a4_8_stop a4_6_race_end))
     (>= a4_10_goto_point__2_0__1_0__ (+ 0 1))
     (<= a4_11_stop a4_10_goto_point__2_0__1_0__)
     (<= a4_11_stop a4_1_race_end)
     (<= a4_11_stop a4_3_race_end)
     (or (= a4_11_stop a4_10_goto_point__2_0__1_0__)
         (= a4_11_stop a4_1_race_end)
         (= a4_11_stop a4_3_race_end))
     (<= 0 a4_12_iteration)
     (>= a4_13_wait (+ a4_12_iteration 10))
     (<= a4_13_wait (+ a4_12_iteration 10))
     (<= a4_14_stop a4_13_wait)
     (<= a4_14_stop a4_1_race_end)
     (<= a4_14_stop a4_3_race_end)
     (<= a4_14_stop a4_9_race_end)
     (or (= a4_14_stop a4_13_wait)
         (= a4_14_stop a4_1_race_end)
         (= a4_14_stop a4_3_race_end)
         (= a4_14_stop a4_9_race_end))
     (= a4_9_race_end a4_10_goto_point__2_0__1_0__)
     (= a4_6_race_end a4_9_race_end)
     (> a4_7_till a4_6_race_end)
     (= a4_3_race_end a4_4_till)
     (>= a4_6_race_end a4_3_race_end)
     (= a4_1_race_end a4_2_till)
     (>= a4_3_race_end a4_1_race_end)
     (>= a4_15_move__0_3_ (+ a4_1_race_end 55))
     (<= a4_15_move__0_3_ (+ a4_1_race_end 150))))

; alternative 5 of 8
;   #1 camera := True (line 100, branch p1.body): an instant at 0, claims camera
;   #2 till (line 94, branch p1.body > p2.0): [0, a5_2_till) (active until a5_3_stop), window 1..
;   #3 till (line 93, branch p1.body > p2.1 > p3.0): [0, a5_5_till) (active until a5_6_stop), window 1..
;   #4 till (line 92, branch p1.body > p2.1 > p3.1 > p4.0): [0, a5_8_till), window 1..
;   #5 goto_point((2.0, 1.0)) (line 77, branch p1.body > p2.1 > p3.1 > p4.1 > p5.0): [0, a5_10_goto_point__2_0__1_0__) (active until a5_11_stop), window 1.., claims base.steer+base.throttle
;   #6 wait (line 86, branch p1.body > p2.1 > p3.1 > p4.1 > p5.1): [a5_12_iteration, a5_13_wait) (active until a5_14_stop), window 10..10
;   #7 camera := False (line 102, branch p1.body): an instant at a5_1_race_end, claims camera
;   #8 turn(90) (line 104, branch p1.body): [a5_1_race_end, a5_15_turn_90_), window 97..117, claims base.steer+base.throttle
;   the task ends at tick a5_15_turn_90_
(define-fun alt_5 () Bool
 (and (>= a5_2_till (+ 0 1))
     (<= a5_3_stop a5_2_till)
     (<= a5_3_stop a5_1_race_end)
     (or (= a5_3_stop a5_2_till) (= a5_3_stop a5_1_race_end))
     (>= a5_5_till (+ 0 1))
     (<= a5_6_stop a5_5_till)
     (<= a5_6_stop a5_4_race_end)
     (or (= a5_6_stop a5_5_till) (= a5_6_stop a5_4_race_end))
     (>= a5_8_till (+ 0 1))
     (>= a5_10_goto_point__2_0__1_0__ (+ 0 1))
     (<= a5_11_stop a5_10_goto_point__2_0__1_0__)
     (<= a5_11_stop a5_7_race_end)
     (or (= a5_11_stop a5_10_goto_point__2_0__1_0__)
         (= a5_11_stop a5_7_race_end))
     (<= 0 a5_12_iteration)
     (>= a5_13_wait (+ a5_12_iteration 10))
     (<= a5_13_wait (+ a5_12_iteration 10))
     (<= a5_14_stop a5_13_wait)
     (<= a5_14_stop a5_7_race_end)
     (<= a5_14_stop a5_9_race_end)
     (or (= a5_14_stop a5_13_wait)
         (= a5_14_stop a5_7_race_end)
         (= a5_14_stop a5_9_race_end))
     (= a5_9_race_end a5_10_goto_point__2_0__1_0__)
     (= a5_7_race_end a5_8_till)
     (>= a5_9_race_end a5_7_race_end)
     (= a5_4_race_end a5_7_race_end)
     (> a5_5_till a5_4_race_end)
     (= a5_1_race_end a5_4_race_end)
     (> a5_2_till a5_1_race_end)
     (>= a5_15_turn_90_ (+ a5_1_race_end 97))
     (<= a5_15_turn_90_ (+ a5_1_race_end 117))))

; alternative 6 of 8
;   #1 camera := True (line 100, branch p1.body): an instant at 0, claims camera
;   #2 till (line 94, branch p1.body > p2.0): [0, a6_2_till), window 1..
;   #3 till (line 93, branch p1.body > p2.1 > p3.0): [0, a6_4_till) (active until a6_5_stop), window 1..
;   #4 till (line 92, branch p1.body > p2.1 > p3.1 > p4.0): [0, a6_7_till) (active until a6_8_stop), window 1..
;   #5 goto_point((2.0, 1.0)) (line 77, branch p1.body > p2.1 > p3.1 > p4.1 > p5.0): [0, a6_10_goto_point__2_0__1_0__) (active until a6_11_stop), window 1.., claims base.steer+base.throttle
;   #6 wait (line 86, branch p1.body > p2.1 > p3.1 > p4.1 > p5.1): [a6_12_iteration, a6_13_wait) (active until a6_14_stop), window 10..10
;   #7 camera := False (line 102, branch p1.body): an instant at a6_1_race_end, claims camera
;   #8 move(-0.3) (line 107, branch p1.body): [a6_1_race_end, a6_15_move__0_3_), window 55..150, claims base.steer+base.throttle
;   the task ends at tick a6_15_move__0_3_
(define-fun alt_6 () Bool
 (and (>= a6_2_till (+ 0 1))
     (>= a6_4_till (+ 0 1))
     (<= a6_5_stop a6_4_till)
     (<= a6_5_stop a6_1_race_end)
     (<= a6_5_stop a6_3_race_end)
     (or (= a6_5_stop a6_4_till)
         (= a6_5_stop a6_1_race_end)
         (= a6_5_stop a6_3_race_end))
     (>= a6_7_till (+ 0 1))
     (<= a6_8_stop a6_7_till)
     (<= a6_8_stop a6_1_race_end)
     (or (= a6_8_stop a6_7_till) (= a6_8_stop a6_1_race_end))
     (>= a6_10_goto_point__2_0__1_0__ (+ 0 1))
     (<= a6_11_stop a6_10_goto_point__2_0__1_0__)
     (<= a6_11_stop a6_1_race_end)
     (<= a6_11_stop a6_6_race_end)
     (or (= a6_11_stop a6_10_goto_point__2_0__1_0__)
         (= a6_11_stop a6_1_race_end)
         (= a6_11_stop a6_6_race_end))
     (<= 0 a6_12_iteration)
     (>= a6_13_wait (+ a6_12_iteration 10))
     (<= a6_13_wait (+ a6_12_iteration 10))
     (<= a6_14_stop a6_13_wait)
     (<= a6_14_stop a6_1_race_end)
     (<= a6_14_stop a6_6_race_end)
     (<= a6_14_stop a6_9_race_end)
     (or (= a6_14_stop a6_13_wait)
         (= a6_14_stop a6_1_race_end)
         (= a6_14_stop a6_6_race_end)
         (= a6_14_stop a6_9_race_end))
     (= a6_9_race_end a6_10_goto_point__2_0__1_0__)
     (= a6_6_race_end a6_7_till)
     (>= a6_9_race_end a6_6_race_end)
     (= a6_3_race_end a6_6_race_end)
     (> a6_4_till a6_3_race_end)
     (= a6_1_race_end a6_2_till)
     (>= a6_3_race_end a6_1_race_end)
     (>= a6_15_move__0_3_ (+ a6_1_race_end 55))
     (<= a6_15_move__0_3_ (+ a6_1_race_end 150))))

; alternative 7 of 8
;   #1 camera := True (line 100, branch p1.body): an instant at 0, claims camera
;   #2 till (line 94, branch p1.body > p2.0): [0, a7_2_till) (active until a7_3_stop), window 1..
;   #3 till (line 93, branch p1.body > p2.1 > p3.0): [0, a7_5_till), window 1..
;   #4 till (line 92, branch p1.body > p2.1 > p3.1 > p4.0): [0, a7_7_till) (active until a7_8_stop), window 1..
;   #5 goto_point((2.0, 1.0)) (line 77, branch p1.body > p2.1 > p3.1 > p4.1 > p5.0): [0, a7_10_goto_point__2_0__1_0__) (active until a7_11_stop), window 1.., claims base.steer+base.throttle
;   #6 wait (line 86, branch p1.body > p2.1 > p3.1 > p4.1 > p5.1): [a7_12_iteration, a7_13_wait) (active until a7_14_stop), window 10..10
;   #7 camera := False (line 102, branch p1.body): an instant at a7_1_race_end, claims camera
;   #8 speaker := 'Camera problem: giving up on the target.' (line 110, branch p1.body): an instant at a7_1_race_end, claims speaker
;   the task ends at tick a7_1_race_end
(define-fun alt_7 () Bool
 (and (>= a7_2_till (+ 0 1))
     (<= a7_3_stop a7_2_till)
     (<= a7_3_stop a7_1_race_end)
     (or (= a7_3_stop a7_2_till) (= a7_3_stop a7_1_race_end))
     (>= a7_5_till (+ 0 1))
     (>= a7_7_till (+ 0 1))
     (<= a7_8_stop a7_7_till)
     (<= a7_8_stop a7_4_race_end)
     (or (= a7_8_stop a7_7_till) (= a7_8_stop a7_4_race_end))
     (>= a7_10_goto_point__2_0__1_0__ (+ 0 1))
     (<= a7_11_stop a7_10_goto_point__2_0__1_0__)
     (<= a7_11_stop a7_4_race_end)
     (<= a7_11_stop a7_6_race_end)
     (or (= a7_11_stop a7_10_goto_point__2_0__1_0__)
         (= a7_11_stop a7_4_race_end)
         (= a7_11_stop a7_6_race_end))
     (<= 0 a7_12_iteration)
     (>= a7_13_wait (+ a7_12_iteration 10))
     (<= a7_13_wait (+ a7_12_iteration 10))
     (<= a7_14_stop a7_13_wait)
     (<= a7_14_stop a7_4_race_end)
     (<= a7_14_stop a7_6_race_end)
     (<= a7_14_stop a7_9_race_end)
     (or (= a7_14_stop a7_13_wait)
         (= a7_14_stop a7_4_race_end)
         (= a7_14_stop a7_6_race_end)
         (= a7_14_stop a7_9_race_end))
     (= a7_9_race_end a7_10_goto_point__2_0__1_0__)
     (= a7_6_race_end a7_7_till)
     (>= a7_9_race_end a7_6_race_end)
     (= a7_4_race_end a7_5_till)
     (>= a7_6_race_end a7_4_race_end)
     (= a7_1_race_end a7_4_race_end)
     (> a7_2_till a7_1_race_end)))

; a phase of alternative 0 ends on the tick it starts, although its window (in alt_0) makes it
;    take at least its lower bound: #2 1.., #3 1.., #4 1.., #5 1.., #6 10.., #8 55..
(define-fun alt_0_instant () Bool
 (or (and (>= a0_2_till (+ 0 1)) (>= 0 a0_2_till))
    (and (>= a0_4_till (+ 0 1)) (>= 0 a0_4_till))
    (and (>= a0_7_till (+ 0 1)) (>= 0 a0_7_till))
    (and (>= a0_10_goto_point__2_0__1_0__ (+ 0 1))
         (>= 0 a0_10_goto_point__2_0__1_0__))
    (and (>= a0_13_wait (+ a0_12_iteration 10)) (<= a0_13_wait a0_12_iteration))
    (and (>= a0_15_move__0_3_ (+ a0_1_race_end 55))
         (<= a0_15_move__0_3_ a0_1_race_end))))

; a phase of alternative 1 ends on the tick it starts, although its window (in alt_1) makes it
;    take at least its lower bound: #2 1.., #3 1.., #4 1.., #5 1.., #6 10..
(define-fun alt_1_instant () Bool
 (or (and (>= a1_2_till (+ 0 1)) (>= 0 a1_2_till))
    (and (>= a1_5_till (+ 0 1)) (>= 0 a1_5_till))
    (and (>= a1_8_till (+ 0 1)) (>= 0 a1_8_till))
    (and (>= a1_11_goto_point__2_0__1_0__ (+ 0 1))
         (>= 0 a1_11_goto_point__2_0__1_0__))
    (and (>= a1_13_wait (+ a1_12_iteration 10)) (<= a1_13_wait a1_12_iteration))))

; a phase of alternative 2 ends on the tick it starts, although its window (in alt_2) makes it
;    take at least its lower bound: #2 1.., #3 1.., #4 1.., #5 1.., #6 10.., #8 55..
(define-fun alt_2_instant () Bool
 (or (and (>= a2_2_till (+ 0 1)) (>= 0 a2_2_till))
    (and (>= a2_4_till (+ 0 1)) (>= 0 a2_4_till))
    (and (>= a2_7_till (+ 0 1)) (>= 0 a2_7_till))
    (and (>= a2_10_goto_point__2_0__1_0__ (+ 0 1))
         (>= 0 a2_10_goto_point__2_0__1_0__))
    (and (>= a2_13_wait (+ a2_12_iteration 10)) (<= a2_13_wait a2_12_iteration))
    (and (>= a2_15_move__0_3_ (+ a2_1_race_end 55))
         (<= a2_15_move__0_3_ a2_1_race_end))))

; a phase of alternative 3 ends on the tick it starts, although its window (in alt_3) makes it
;    take at least its lower bound: #2 1.., #3 1.., #4 1.., #5 1.., #6 10..
(define-fun alt_3_instant () Bool
 (or (and (>= a3_2_till (+ 0 1)) (>= 0 a3_2_till))
    (and (>= a3_5_till (+ 0 1)) (>= 0 a3_5_till))
    (and (>= a3_7_till (+ 0 1)) (>= 0 a3_7_till))
    (and (>= a3_10_goto_point__2_0__1_0__ (+ 0 1))
         (>= 0 a3_10_goto_point__2_0__1_0__))
    (and (>= a3_13_wait (+ a3_12_iteration 10)) (<= a3_13_wait a3_12_iteration))))

; a phase of alternative 4 ends on the tick it starts, although its window (in alt_4) makes it
;    take at least its lower bound: #2 1.., #3 1.., #4 1.., #5 1.., #6 10.., #8 55..
(define-fun alt_4_instant () Bool
 (or (and (>= a4_2_till (+ 0 1)) (>= 0 a4_2_till))
    (and (>= a4_4_till (+ 0 1)) (>= 0 a4_4_till))
    (and (>= a4_7_till (+ 0 1)) (>= 0 a4_7_till))
    (and (>= a4_10_goto_point__2_0__1_0__ (+ 0 1))
         (>= 0 a4_10_goto_point__2_0__1_0__))
    (and (>= a4_13_wait (+ a4_12_iteration 10)) (<= a4_13_wait a4_12_iteration))
    (and (>= a4_15_move__0_3_ (+ a4_1_race_end 55))
         (<= a4_15_move__0_3_ a4_1_race_end))))

; a phase of alternative 5 ends on the tick it starts, although its window (in alt_5) makes it
;    take at least its lower bound: #2 1.., #3 1.., #4 1.., #5 1.., #6 10.., #8 97..
(define-fun alt_5_instant () Bool
 (or (and (>= a5_2_till (+ 0 1)) (>= 0 a5_2_till))
    (and (>= a5_5_till (+ 0 1)) (>= 0 a5_5_till))
    (and (>= a5_8_till (+ 0 1)) (>= 0 a5_8_till))
    (and (>= a5_10_goto_point__2_0__1_0__ (+ 0 1))
         (>= 0 a5_10_goto_point__2_0__1_0__))
    (and (>= a5_13_wait (+ a5_12_iteration 10)) (<= a5_13_wait a5_12_iteration))
    (and (>= a5_15_turn_90_ (+ a5_1_race_end 97))
         (<= a5_15_turn_90_ a5_1_race_end))))

; a phase of alternative 6 ends on the tick it starts, although its window (in alt_6) makes it
;    take at least its lower bound: #2 1.., #3 1.., #4 1.., #5 1.., #6 10.., #8 55..
(define-fun alt_6_instant () Bool
 (or (and (>= a6_2_till (+ 0 1)) (>= 0 a6_2_till))
    (and (>= a6_4_till (+ 0 1)) (>= 0 a6_4_till))
    (and (>= a6_7_till (+ 0 1)) (>= 0 a6_7_till))
    (and (>= a6_10_goto_point__2_0__1_0__ (+ 0 1))
         (>= 0 a6_10_goto_point__2_0__1_0__))
    (and (>= a6_13_wait (+ a6_12_iteration 10)) (<= a6_13_wait a6_12_iteration))
    (and (>= a6_15_move__0_3_ (+ a6_1_race_end 55))
         (<= a6_15_move__0_3_ a6_1_race_end))))

; a phase of alternative 7 ends on the tick it starts, although its window (in alt_7) makes it
;    take at least its lower bound: #2 1.., #3 1.., #4 1.., #5 1.., #6 10..
(define-fun alt_7_instant () Bool
 (or (and (>= a7_2_till (+ 0 1)) (>= 0 a7_2_till))
    (and (>= a7_5_till (+ 0 1)) (>= 0 a7_5_till))
    (and (>= a7_7_till (+ 0 1)) (>= 0 a7_7_till))
    (and (>= a7_10_goto_point__2_0__1_0__ (+ 0 1))
         (>= 0 a7_10_goto_point__2_0__1_0__))
    (and (>= a7_13_wait (+ a7_12_iteration 10)) (<= a7_13_wait a7_12_iteration))))

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (or (and alt_0 alt_0_instant)
    (and alt_1 alt_1_instant)
    (and alt_2 alt_2_instant)
    (and alt_3 alt_3_instant)
    (and alt_4 alt_4_instant)
    (and alt_5 alt_5_instant)
    (and alt_6 alt_6_instant)
    (and alt_7 alt_7_instant)))
(assert violation)
(check-sat)
