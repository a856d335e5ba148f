; docking_on_mains: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; frob-obligation-1: property 'no timelock' (timelock) of docking_on_mains (prs_goals.py:187)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_race_end () Int)
(declare-fun a0_2_iteration () Int)
(declare-fun a0_3_wait () Int)
(declare-fun a0_4_stop () Int)
(declare-fun a0_5_iteration () Int)
(declare-fun a0_6_wait () Int)
(declare-fun a0_7_stop () Int)
(declare-fun a0_8_stop () Int)
(declare-fun a10_10_wait () Int)
(declare-fun a10_11_stop () Int)
(declare-fun a10_1_race_end () Int)
(declare-fun a10_2_iteration () Int)
(declare-fun a10_3_wait () Int)
(declare-fun a10_4_stop () Int)
(declare-fun a10_5_iteration () Int)
(declare-fun a10_6_wait () Int)
(declare-fun a10_7_stop () Int)
(declare-fun a10_8_race_end () Int)
(declare-fun a10_9_move_2_ () Int)
(declare-fun a11_10_stop () Int)
(declare-fun a11_11_wait () Int)
(declare-fun a11_1_race_end () Int)
(declare-fun a11_2_iteration () Int)
(declare-fun a11_3_wait () Int)
(declare-fun a11_4_stop () Int)
(declare-fun a11_5_iteration () Int)
(declare-fun a11_6_wait () Int)
(declare-fun a11_7_stop () Int)
(declare-fun a11_8_race_end () Int)
(declare-fun a11_9_move_2_ () Int)
(declare-fun a12_10_stop () Int)
(declare-fun a12_11_wait () Int)
(declare-fun a12_12_race_end () Int)
(declare-fun a12_13_turn_90_ () Int)
(declare-fun a12_14_move_0_8_ () Int)
(declare-fun a12_15_turn__90_ () Int)
(declare-fun a12_16_move_2_ () Int)
(declare-fun a12_17_turn__90_ () Int)
(declare-fun a12_18_move_0_8_ () Int)
(declare-fun a12_19_wait () Int)
(declare-fun a12_1_race_end () Int)
(declare-fun a12_20_stop () Int)
(declare-fun a12_2_iteration () Int)
(declare-fun a12_3_wait () Int)
(declare-fun a12_4_stop () Int)
(declare-fun a12_5_iteration () Int)
(declare-fun a12_6_wait () Int)
(declare-fun a12_7_stop () Int)
(declare-fun a12_8_race_end () Int)
(declare-fun a12_9_move_2_ () Int)
(declare-fun a13_10_stop () Int)
(declare-fun a13_11_wait () Int)
(declare-fun a13_12_race_end () Int)
(declare-fun a13_13_turn_90_ () Int)
(declare-fun a13_14_stop () Int)
(declare-fun a13_15_move_0_8_ () Int)
(declare-fun a13_16_stop () Int)
(declare-fun a13_17_turn__90_ () Int)
(declare-fun a13_18_stop () Int)
(declare-fun a13_19_move_2_ () Int)
(declare-fun a13_1_race_end () Int)
(declare-fun a13_20_stop () Int)
(declare-fun a13_21_turn__90_ () Int)
(declare-fun a13_22_stop () Int)
(declare-fun a13_23_move_0_8_ () Int)
(declare-fun a13_24_stop () Int)
(declare-fun a13_25_wait () Int)
(declare-fun a13_2_iteration () Int)
(declare-fun a13_3_wait () Int)
(declare-fun a13_4_stop () Int)
(declare-fun a13_5_iteration () Int)
(declare-fun a13_6_wait () Int)
(declare-fun a13_7_stop () Int)
(declare-fun a13_8_race_end () Int)
(declare-fun a13_9_move_2_ () Int)
(declare-fun a1_10_turn_90_ () Int)
(declare-fun a1_11_move_0_8_ () Int)
(declare-fun a1_12_turn__90_ () Int)
(declare-fun a1_13_move_2_ () Int)
(declare-fun a1_14_turn__90_ () Int)
(declare-fun a1_15_move_0_8_ () Int)
(declare-fun a1_16_wait () Int)
(declare-fun a1_17_stop () Int)
(declare-fun a1_1_race_end () Int)
(declare-fun a1_2_iteration () Int)
(declare-fun a1_3_wait () Int)
(declare-fun a1_4_stop () Int)
(declare-fun a1_5_iteration () Int)
(declare-fun a1_6_wait () Int)
(declare-fun a1_7_stop () Int)
(declare-fun a1_8_stop () Int)
(declare-fun a1_9_race_end () Int)
(declare-fun a2_10_turn_90_ () Int)
(declare-fun a2_11_stop () Int)
(declare-fun a2_12_move_0_8_ () Int)
(declare-fun a2_13_stop () Int)
(declare-fun a2_14_turn__90_ () Int)
(declare-fun a2_15_stop () Int)
(declare-fun a2_16_move_2_ () Int)
(declare-fun a2_17_stop () Int)
(declare-fun a2_18_turn__90_ () Int)
(declare-fun a2_19_stop () Int)
(declare-fun a2_1_race_end () Int)
(declare-fun a2_20_move_0_8_ () Int)
(declare-fun a2_21_stop () Int)
(declare-fun a2_22_wait () Int)
(declare-fun a2_2_iteration () Int)
(declare-fun a2_3_wait () Int)
(declare-fun a2_4_stop () Int)
(declare-fun a2_5_iteration () Int)
(declare-fun a2_6_wait () Int)
(declare-fun a2_7_stop () Int)
(declare-fun a2_8_stop () Int)
(declare-fun a2_9_race_end () Int)
(declare-fun a3_10_move_2_ () Int)
(declare-fun a3_11_wait () Int)
(declare-fun a3_12_stop () Int)
(declare-fun a3_1_race_end () Int)
(declare-fun a3_2_iteration () Int)
(declare-fun a3_3_wait () Int)
(declare-fun a3_4_stop () Int)
(declare-fun a3_5_iteration () Int)
(declare-fun a3_6_wait () Int)
(declare-fun a3_7_stop () Int)
(declare-fun a3_8_stop () Int)
(declare-fun a3_9_race_end () Int)
(declare-fun a4_10_move_2_ () Int)
(declare-fun a4_11_stop () Int)
(declare-fun a4_12_wait () Int)
(declare-fun a4_1_race_end () Int)
(declare-fun a4_2_iteration () Int)
(declare-fun a4_3_wait () Int)
(declare-fun a4_4_stop () Int)
(declare-fun a4_5_iteration () Int)
(declare-fun a4_6_wait () Int)
(declare-fun a4_7_stop () Int)
(declare-fun a4_8_stop () Int)
(declare-fun a4_9_race_end () Int)
(declare-fun a5_10_move_2_ () Int)
(declare-fun a5_11_stop () Int)
(declare-fun a5_12_wait () Int)
(declare-fun a5_13_race_end () Int)
(declare-fun a5_14_turn_90_ () Int)
(declare-fun a5_15_move_0_8_ () Int)
(declare-fun a5_16_turn__90_ () Int)
(declare-fun a5_17_move_2_ () Int)
(declare-fun a5_18_turn__90_ () Int)
(declare-fun a5_19_move_0_8_ () Int)
(declare-fun a5_1_race_end () Int)
(declare-fun a5_20_wait () Int)
(declare-fun a5_21_stop () Int)
(declare-fun a5_2_iteration () Int)
(declare-fun a5_3_wait () Int)
(declare-fun a5_4_stop () Int)
(declare-fun a5_5_iteration () Int)
(declare-fun a5_6_wait () Int)
(declare-fun a5_7_stop () Int)
(declare-fun a5_8_stop () Int)
(declare-fun a5_9_race_end () Int)
(declare-fun a6_10_move_2_ () Int)
(declare-fun a6_11_stop () Int)
(declare-fun a6_12_wait () Int)
(declare-fun a6_13_race_end () Int)
(declare-fun a6_14_turn_90_ () Int)
(declare-fun a6_15_stop () Int)
(declare-fun a6_16_move_0_8_ () Int)
(declare-fun a6_17_stop () Int)
(declare-fun a6_18_turn__90_ () Int)
(declare-fun a6_19_stop () Int)
(declare-fun a6_1_race_end () Int)
(declare-fun a6_20_move_2_ () Int)
(declare-fun a6_21_stop () Int)
(declare-fun a6_22_turn__90_ () Int)
(declare-fun a6_23_stop () Int)
(declare-fun a6_24_move_0_8_ () Int)
(declare-fun a6_25_stop () Int)
(declare-fun a6_26_wait () Int)
(declare-fun a6_2_iteration () Int)
(declare-fun a6_3_wait () Int)
(declare-fun a6_4_stop () Int)
(declare-fun a6_5_iteration () Int)
(declare-fun a6_6_wait () Int)
(declare-fun a6_7_stop () Int)
(declare-fun a6_8_stop () Int)
(declare-fun a6_9_race_end () Int)
(declare-fun a7_1_race_end () Int)
(declare-fun a7_2_iteration () Int)
(declare-fun a7_3_wait () Int)
(declare-fun a7_4_stop () Int)
(declare-fun a7_5_iteration () Int)
(declare-fun a7_6_wait () Int)
(declare-fun a7_7_stop () Int)
(declare-fun a8_10_move_0_8_ () Int)
(declare-fun a8_11_turn__90_ () Int)
(declare-fun a8_12_move_2_ () Int)
(declare-fun a8_13_turn__90_ () Int)
(declare-fun a8_14_move_0_8_ () Int)
(declare-fun a8_15_wait () Int)
(declare-fun a8_16_stop () Int)
(declare-fun a8_1_race_end () Int)
(declare-fun a8_2_iteration () Int)
(declare-fun a8_3_wait () Int)
(declare-fun a8_4_stop () Int)
(declare-fun a8_5_iteration () Int)
(declare-fun a8_6_wait () Int)
(declare-fun a8_7_stop () Int)
(declare-fun a8_8_race_end () Int)
(declare-fun a8_9_turn_90_ () Int)
(declare-fun a9_10_stop () Int)
(declare-fun a9_11_move_0_8_ () Int)
(declare-fun a9_12_stop () Int)
(declare-fun a9_13_turn__90_ () Int)
(declare-fun a9_14_stop () Int)
(declare-fun a9_15_move_2_ () Int)
(declare-fun a9_16_stop () Int)
(declare-fun a9_17_turn__90_ () Int)
(declare-fun a9_18_stop () Int)
(declare-fun a9_19_move_0_8_ () Int)
(declare-fun a9_1_race_end () Int)
(declare-fun a9_20_stop () Int)
(declare-fun a9_21_wait () Int)
(declare-fun a9_2_iteration () Int)
(declare-fun a9_3_wait () Int)
(declare-fun a9_4_stop () Int)
(declare-fun a9_5_iteration () Int)
(declare-fun a9_6_wait () Int)
(declare-fun a9_7_stop () Int)
(declare-fun a9_8_race_end () Int)
(declare-fun a9_9_turn_90_ () Int)

; alternative 0 of 14 (it depends on data the checker does not track)
;   #1 wait (line 150, branch p1.body > p2.0 > p3.0): [a0_2_iteration, a0_3_wait) (active until a0_4_stop), window 1..
;   #2 wait (line 165, branch p1.body > p2.0 > p3.1): [a0_5_iteration, a0_6_wait) (active until a0_7_stop), window 1..
;   #3 speaker := 'docking' (line 158, branch p1.body > p2.0 > p3.1): an instant at a0_6_wait, claims speaker
;   the task ends at tick a0_1_race_end
(define-fun alt_0 () Bool
 (and (<= 0 a0_2_iteration)
     (>= a0_3_wait (+ a0_2_iteration 1))
     (<= a0_4_stop a0_3_wait)
     (<= a0_4_stop a0_1_race_end)
     (or (= a0_4_stop a0_3_wait) (= a0_4_stop a0_1_race_end))
     (<= 0 a0_5_iteration)
     (>= a0_6_wait (+ a0_5_iteration 1))
     (<= a0_7_stop a0_6_wait)
     (<= a0_7_stop a0_1_race_end)
     (or (= a0_7_stop a0_6_wait) (= a0_7_stop a0_1_race_end))
     (<= a0_8_stop (+ a0_6_wait 1))
     (<= a0_8_stop (+ a0_1_race_end 1))
     (or (= a0_8_stop (+ a0_6_wait 1)) (= a0_8_stop (+ a0_1_race_end 1)))
     (= 0 a0_1_race_end)))

; alternative 1 of 14 (it depends on data the checker does not track)
;   #1 wait (line 150, branch p1.body > p2.0 > p3.0): [a1_2_iteration, a1_3_wait) (active until a1_4_stop), window 1..
;   #2 wait (line 165, branch p1.body > p2.0 > p3.1): [a1_5_iteration, a1_6_wait) (active until a1_7_stop), window 1..
;   #3 speaker := 'docking' (line 158, branch p1.body > p2.0 > p3.1): an instant at a1_6_wait, claims speaker
;   #4 turn(90) (line 124, branch p1.body > p2.1 > p4.0): [0, a1_10_turn_90_), window 97..117, claims base.steer+base.throttle
;   #5 move(0.8) (line 125, branch p1.body > p2.1 > p4.0): [a1_10_turn_90_, a1_11_move_0_8_), window 155..250, claims base.steer+base.throttle
;   #6 turn(-90) (line 126, branch p1.body > p2.1 > p4.0): [a1_11_move_0_8_, a1_12_turn__90_), window 97..117, claims base.steer+base.throttle
;   #7 move(2) (line 127, branch p1.body > p2.1 > p4.0): [a1_12_turn__90_, a1_13_move_2_), window 395..490, claims base.steer+base.throttle
;   #8 turn(-90) (line 128, branch p1.body > p2.1 > p4.0): [a1_13_move_2_, a1_14_turn__90_), window 97..117, claims base.steer+base.throttle
;   #9 move(0.8) (line 129, branch p1.body > p2.1 > p4.0): [a1_14_turn__90_, a1_15_move_0_8_), window 155..250, claims base.steer+base.throttle
;   #10 wait (line 114, branch p1.body > p2.1 > p4.1): [0, a1_16_wait) (active until a1_17_stop), window 1..
;   the task ends at tick a1_1_race_end
(define-fun alt_1 () Bool
 (and (<= 0 a1_2_iteration)
     (>= a1_3_wait (+ a1_2_iteration 1))
     (<= a1_4_stop a1_3_wait)
     (<= a1_4_stop a1_1_race_end)
     (or (= a1_4_stop a1_3_wait) (= a1_4_stop a1_1_race_end))
     (<= 0 a1_5_iteration)
     (>= a1_6_wait (+ a1_5_iteration 1))
     (<= a1_7_stop a1_6_wait)
     (<= a1_7_stop a1_1_race_end)
     (or (= a1_7_stop a1_6_wait) (= a1_7_stop a1_1_race_end))
     (<= a1_8_stop (+ a1_6_wait 1))
     (<= a1_8_stop (+ a1_1_race_end 1))
     (or (= a1_8_stop (+ a1_6_wait 1)) (= a1_8_stop (+ a1_1_race_end 1)))
     (>= a1_10_turn_90_ (+ 0 97))
     (<= a1_10_turn_90_ (+ 0 117))
     (>= a1_11_move_0_8_ (+ a1_10_turn_90_ 155))
     (<= a1_11_move_0_8_ (+ a1_10_turn_90_ 250))
     (>= a1_12_turn__90_ (+ a1_11_move_0_8_ 97))
     (<= a1_12_turn__90_ (+ a1_11_move_0_8_ 117))
     (>= a1_13_move_2_ (+ a1_12_turn__90_ 395))
     (<= a1_13_move_2_ (+ a1_12_turn__90_ 490))
     (>= a1_14_turn__90_ (+ a1_13_move_2_ 97))
     (<= a1_14_turn__90_ (+ a1_13_move_2_ 117))
     (>= a1_15_move_0_8_ (+ a1_14_turn__90_ 155))
     (<= a1_15_move_0_8_ (+ a1_14_turn__90_ 250))
     (>= a1_16_wait (+ 0 1))
     (<= a1_17_stop a1_16_wait)
     (<= a1_17_stop a1_9_race_end)
     (or (= a1_17_stop a1_16_wait) (= a1_17_stop a1_9_race_end))
     (= a1_9_race_end a1_15_move_0_8_)
     (>= a1_16_wait a1_9_race_end)
     (= a1_1_race_end a1_9_race_end)))

; alternative 2 of 14 (it depends on data the checker does not track)
;   #1 wait (line 150, branch p1.body > p2.0 > p3.0): [a2_2_iteration, a2_3_wait) (active until a2_4_stop), window 1..
;   #2 wait (line 165, branch p1.body > p2.0 > p3.1): [a2_5_iteration, a2_6_wait) (active until a2_7_stop), window 1..
;   #3 speaker := 'docking' (line 158, branch p1.body > p2.0 > p3.1): an instant at a2_6_wait, claims speaker
;   #4 turn(90) (line 124, branch p1.body > p2.1 > p4.0): [0, a2_10_turn_90_) (active until a2_11_stop), window 97..117, claims base.steer+base.throttle
;   #5 move(0.8) (line 125, branch p1.body > p2.1 > p4.0): [a2_10_turn_90_, a2_12_move_0_8_) (active until a2_13_stop), window 155..250, claims base.steer+base.throttle
;   #6 turn(-90) (line 126, branch p1.body > p2.1 > p4.0): [a2_12_move_0_8_, a2_14_turn__90_) (active until a2_15_stop), window 97..117, claims base.steer+base.throttle
;   #7 move(2) (line 127, branch p1.body > p2.1 > p4.0): [a2_14_turn__90_, a2_16_move_2_) (active until a2_17_stop), window 395..490, claims base.steer+base.throttle
;   #8 turn(-90) (line 128, branch p1.body > p2.1 > p4.0): [a2_16_move_2_, a2_18_turn__90_) (active until a2_19_stop), window 97..117, claims base.steer+base.throttle
;   #9 move(0.8) (line 129, branch p1.body > p2.1 > p4.0): [a2_18_turn__90_, a2_20_move_0_8_) (active until a2_21_stop), window 155..250, claims base.steer+base.throttle
;   #10 wait (line 114, branch p1.body > p2.1 > p4.1): [0, a2_22_wait), window 1..
;   the task ends at tick a2_1_race_end
(define-fun alt_2 () Bool
 (and (<= 0 a2_2_iteration)
     (>= a2_3_wait (+ a2_2_iteration 1))
     (<= a2_4_stop a2_3_wait)
     (<= a2_4_stop a2_1_race_end)
     (or (= a2_4_stop a2_3_wait) (= a2_4_stop a2_1_race_end))
     (<= 0 a2_5_iteration)
     (>= a2_6_wait (+ a2_5_iteration 1))
     (<= a2_7_stop a2_6_wait)
     (<= a2_7_stop a2_1_race_end)
     (or (= a2_7_stop a2_6_wait) (= a2_7_stop a2_1_race_end))
     (<= a2_8_stop (+ a2_6_wait 1))
     (<= a2_8_stop (+ a2_1_race_end 1))
     (or (= a2_8_stop (+ a2_6_wait 1)) (= a2_8_stop (+ a2_1_race_end 1)))
     (>= a2_10_turn_90_ (+ 0 97))
     (<= a2_10_turn_90_ (+ 0 117))
     (<= a2_11_stop a2_10_turn_90_)
     (<= a2_11_stop a2_9_race_end)
     (or (= a2_11_stop a2_10_turn_90_) (= a2_11_stop a2_9_race_end))
     (>= a2_12_move_0_8_ (+ a2_10_turn_90_ 155))
     (<= a2_12_move_0_8_ (+ a2_10_turn_90_ 250))
     (<= a2_13_stop a2_12_move_0_8_)
     (<= a2_13_stop a2_9_race_end)
     (or (= a2_13_stop a2_12_move_0_8_) (= a2_13_stop a2_9_race_end))
     (>= a2_14_turn__90_ (+ a2_12_move_0_8_ 97))
     (<= a2_14_turn__90_ (+ a2_12_move_0_8_ 117))
     (<= a2_15_stop a2_14_turn__90_)
     (<= a2_15_stop a2_9_race_end)
     (or (= a2_15_stop a2_14_turn__90_) (= a2_15_stop a2_9_race_end))
     (>= a2_16_move_2_ (+ a2_14_turn__90_ 395))
     (<= a2_16_move_2_ (+ a2_14_turn__90_ 490))
     (<= a2_17_stop a2_16_move_2_)
     (<= a2_17_stop a2_9_race_end)
     (or (= a2_17_stop a2_16_move_2_) (= a2_17_stop a2_9_race_end))
     (>= a2_18_turn__90_ (+ a2_16_move_2_ 97))
     (<= a2_18_turn__90_ (+ a2_16_move_2_ 117))
     (<= a2_19_stop a2_18_turn__90_)
     (<= a2_19_stop a2_9_race_end)
     (or (= a2_19_stop a2_18_turn__90_) (= a2_19_stop a2_9_race_end))
     (>= a2_20_move_0_8_ (+ a2_18_turn__90_ 155))
     (<= a2_20_move_0_8_ (+ a2_18_turn__90_ 250))
     (<= a2_21_stop a2_20_move_0_8_)
     (<= a2_21_stop a2_9_race_end)
     (or (= a2_21_stop a2_20_move_0_8_) (= a2_21_stop a2_9_race_end))
     (>= a2_22_wait (+ 0 1))
     (= a2_9_race_end a2_22_wait)
     (> a2_20_move_0_8_ a2_9_race_end)
     (= a2_1_race_end a2_9_race_end)))

; alternative 3 of 14 (it depends on data the checker does not track)
;   #1 wait (line 150, branch p1.body > p2.0 > p3.0): [a3_2_iteration, a3_3_wait) (active until a3_4_stop), window 1..
;   #2 wait (line 165, branch p1.body > p2.0 > p3.1): [a3_5_iteration, a3_6_wait) (active until a3_7_stop), window 1..
;   #3 speaker := 'docking' (line 158, branch p1.body > p2.0 > p3.1): an instant at a3_6_wait, claims speaker
;   #4 move(2) (line 119, branch p1.body > p2.1 > p4.0): [0, a3_10_move_2_), window 395..490, claims base.steer+base.throttle
;   #5 wait (line 114, branch p1.body > p2.1 > p4.1): [0, a3_11_wait) (active until a3_12_stop), window 1..
;   the task ends at tick a3_1_race_end
(define-fun alt_3 () Bool
 (and (<= 0 a3_2_iteration)
     (>= a3_3_wait (+ a3_2_iteration 1))
     (<= a3_4_stop a3_3_wait)
     (<= a3_4_stop a3_1_race_end)
     (or (= a3_4_stop a3_3_wait) (= a3_4_stop a3_1_race_end))
     (<= 0 a3_5_iteration)
     (>= a3_6_wait (+ a3_5_iteration 1))
     (<= a3_7_stop a3_6_wait)
     (<= a3_7_stop a3_1_race_end)
     (or (= a3_7_stop a3_6_wait) (= a3_7_stop a3_1_race_end))
     (<= a3_8_stop (+ a3_6_wait 1))
     (<= a3_8_stop (+ a3_1_race_end 1))
     (or (= a3_8_stop (+ a3_6_wait 1)) (= a3_8_stop (+ a3_1_race_end 1)))
     (>= a3_10_move_2_ (+ 0 395))
     (<= a3_10_move_2_ (+ 0 490))
     (>= a3_11_wait (+ 0 1))
     (<= a3_12_stop a3_11_wait)
     (<= a3_12_stop a3_9_race_end)
     (or (= a3_12_stop a3_11_wait) (= a3_12_stop a3_9_race_end))
     (= a3_9_race_end a3_10_move_2_)
     (>= a3_11_wait a3_9_race_end)
     (= a3_1_race_end a3_9_race_end)))

; alternative 4 of 14 (it depends on data the checker does not track)
;   #1 wait (line 150, branch p1.body > p2.0 > p3.0): [a4_2_iteration, a4_3_wait) (active until a4_4_stop), window 1..
;   #2 wait (line 165, branch p1.body > p2.0 > p3.1): [a4_5_iteration, a4_6_wait) (active until a4_7_stop), window 1..
;   #3 speaker := 'docking' (line 158, branch p1.body > p2.0 > p3.1): an instant at a4_6_wait, claims speaker
;   #4 move(2) (line 119, branch p1.body > p2.1 > p4.0): [0, a4_10_move_2_) (active until a4_11_stop), window 395..490, claims base.steer+base.throttle
;   #5 wait (line 114, branch p1.body > p2.1 > p4.1): [0, a4_12_wait), window 1..
;   the task ends at tick a4_1_race_end
(define-fun alt_4 () Bool
 (and (<= 0 a4_2_iteration)
     (>= a4_3_wait (+ a4_2_iteration 1))
     (<= a4_4_stop a4_3_wait)
     (<= a4_4_stop a4_1_race_end)
     (or (= a4_4_stop a4_3_wait) (= a4_4_stop a4_1_race_end))
     (<= 0 a4_5_iteration)
     (>= a4_6_wait (+ a4_5_iteration 1))
     (<= a4_7_stop a4_6_wait)
     (<= a4_7_stop a4_1_race_end)
     (or (= a4_7_stop a4_6_wait) (= a4_7_stop a4_1_race_end))
     (<= a4_8_stop (+ a4_6_wait 1))
     (<= a4_8_stop (+ a4_1_race_end 1))
     (or (= a4_8_stop (+ a4_6_wait 1)) (= a4_8_stop (+ a4_1_race_end 1)))
     (>= a4_10_move_2_ (+ 0 395))
     (<= a4_10_move_2_ (+ 0 490))
     (<= a4_11_stop a4_10_move_2_)
     (<= a4_11_stop a4_9_race_end)
     (or (= a4_11_stop a4_10_move_2_) (= a4_11_stop a4_9_race_end))
     (>= a4_12_wait (+ 0 1))
     (= a4_9_race_end a4_12_wait)
     (> a4_10_move_2_ a4_9_race_end)
     (= a4_1_race_end a4_9_race_end)))

; alternative 5 of 14 (it depends on data the checker does not track)
;   #1 wait (line 150, branch p1.body > p2.0 > p3.0): [a5_2_iteration, a5_3_wait) (active until a5_4_stop), window 1..
;   #2 wait (line 165, branch p1.body > p2.0 > p3.1): [a5_5_iteration, a5_6_wait) (active until a5_7_stop), window 1..
;   #3 speaker := 'docking' (line 158, branch p1.body > p2.0 > p3.1): an instant at a5_6_wait, claims speaker
;   #4 move(2) (line 119, branch p1.body > p2.1 > p4.0): [0, a5_10_move_2_) (active until a5_11_stop), window 395..490, claims base.steer+base.throttle
;   #5 wait (line 114, branch p1.body > p2.1 > p4.1): [0, a5_12_wait), window 1..
;   #6 turn(90) (line 124, branch p1.body > p2.1 > p5.0): [a5_9_race_end, a5_14_turn_90_), window 97..117, claims base.steer+base.throttle
;   #7 move(0.8) (line 125, branch p1.body > p2.1 > p5.0): [a5_14_turn_90_, a5_15_move_0_8_), window 155..250, claims base.steer+base.throttle
;   #8 turn(-90) (line 126, branch p1.body > p2.1 > p5.0): [a5_15_move_0_8_, a5_16_turn__90_), window 97..117, claims base.steer+base.throttle
;   #9 move(2) (line 127, branch p1.body > p2.1 > p5.0): [a5_16_turn__90_, a5_17_move_2_), window 395..490, claims base.steer+base.throttle
;   #10 turn(-90) (line 128, branch p1.body > p2.1 > p5.0): [a5_17_move_2_, a5_18_turn__90_), window 97..117, claims base.steer+base.throttle
;   #11 move(0.8) (line 129, branch p1.body > p2.1 > p5.0): [a5_18_turn__90_, a5_19_move_0_8_), window 155..250, claims base.steer+base.throttle
;   #12 wait (line 114, branch p1.body > p2.1 > p5.1): [a5_9_race_end, a5_20_wait) (active until a5_21_stop), window 1..
;   the task ends at tick a5_1_race_end
(define-fun alt_5 () Bool
 (and (<= 0 a5_2_iteration)
     (>= a5_3_wait (+ a5_2_iteration 1))
     (<= a5_4_stop a5_3_wait)
     (<= a5_4_stop a5_1_race_end)
     (or (= a5_4_stop a5_3_wait) (= a5_4_stop a5_1_race_end))
     (<= 0 a5_5_iteration)
     (>= a5_6_wait (+ a5_5_iteration 1))
     (<= a5_7_stop a5_6_wait)
     (<= a5_7_stop a5_1_race_end)
     (or (= a5_7_stop a5_6_wait) (= a5_7_stop a5_1_race_end))
     (<= a5_8_stop (+ a5_6_wait 1))
     (<= a5_8_stop (+ a5_1_race_end 1))
     (or (= a5_8_stop (+ a5_6_wait 1)) (= a5_8_stop (+ a5_1_race_end 1)))
     (>= a5_10_move_2_ (+ 0 395))
     (<= a5_10_move_2_ (+ 0 490))
     (<= a5_11_stop a5_10_move_2_)
     (<= a5_11_stop a5_9_race_end)
     (or (= a5_11_stop a5_10_move_2_) (= a5_11_stop a5_9_race_end))
     (>= a5_12_wait (+ 0 1))
     (= a5_9_race_end a5_12_wait)
     (> a5_10_move_2_ a5_9_race_end)
     (>= a5_14_turn_90_ (+ a5_9_race_end 97))
     (<= a5_14_turn_90_ (+ a5_9_race_end 117))
     (>= a5_15_move_0_8_ (+ a5_14_turn_90_ 155))
     (<= a5_15_move_0_8_ (+ a5_14_turn_90_ 250))
     (>= a5_16_turn__90_ (+ a5_15_move_0_8_ 97))
     (<= a5_16_turn__90_ (+ a5_15_move_0_8_ 117))
     (>= a5_17_move_2_ (+ a5_16_turn__90_ 395))
     (<= a5_17_move_2_ (+ a5_16_turn__90_ 490))
     (>= a5_18_turn__90_ (+ a5_17_move_2_ 97))
     (<= a5_18_turn__90_ (+ a5_17_move_2_ 117))
     (>= a5_19_move_0_8_ (+ a5_18_turn__90_ 155))
     (<= a5_19_move_0_8_ (+ a5_18_turn__90_ 250))
     (>= a5_20_wait (+ a5_9_race_end 1))
     (<= a5_21_stop a5_20_wait)
     (<= a5_21_stop a5_13_race_end)
     (or (= a5_21_stop a5_20_wait) (= a5_21_stop a5_13_race_end))
     (= a5_13_race_end a5_19_move_0_8_)
     (>= a5_20_wait a5_13_race_end)
     (= a5_1_race_end a5_13_race_end)))

; alternative 6 of 14 (it depends on data the checker does not track)
;   #1 wait (line 150, branch p1.body > p2.0 > p3.0): [a6_2_iteration, a6_3_wait) (active until a6_4_stop), window 1..
;   #2 wait (line 165, branch p1.body > p2.0 > p3.1): [a6_5_iteration, a6_6_wait) (active until a6_7_stop), window 1..
;   #3 speaker := 'docking' (line 158, branch p1.body > p2.0 > p3.1): an instant at a6_6_wait, claims speaker
;   #4 move(2) (line 119, branch p1.body > p2.1 > p4.0): [0, a6_10_move_2_) (active until a6_11_stop), window 395..490, claims base.steer+base.throttle
;   #5 wait (line 114, branch p1.body > p2.1 > p4.1): [0, a6_12_wait), window 1..
;   #6 turn(90) (line 124, branch p1.body > p2.1 > p5.0): [a6_9_race_end, a6_14_turn_90_) (active until a6_15_stop), window 97..117, claims base.steer+base.throttle
;   #7 move(0.8) (line 125, branch p1.body > p2.1 > p5.0): [a6_14_turn_90_, a6_16_move_0_8_) (active until a6_17_stop), window 155..250, claims base.steer+base.throttle
;   #8 turn(-90) (line 126, branch p1.body > p2.1 > p5.0): [a6_16_move_0_8_, a6_18_turn__90_) (active until a6_19_stop), window 97..117, claims base.steer+base.throttle
;   #9 move(2) (line 127, branch p1.body > p2.1 > p5.0): [a6_18_turn__90_, a6_20_move_2_) (active until a6_21_stop), window 395..490, claims base.steer+base.throttle
;   #10 turn(-90) (line 128, branch p1.body > p2.1 > p5.0): [a6_20_move_2_, a6_22_turn__90_) (active until a6_23_stop), window 97..117, claims base.steer+base.throttle
;   #11 move(0.8) (line 129, branch p1.body > p2.1 > p5.0): [a6_22_turn__90_, a6_24_move_0_8_) (active until a6_25_stop), window 155..250, claims base.steer+base.throttle
;   #12 wait (line 114, branch p1.body > p2.1 > p5.1): [a6_9_race_end, a6_26_wait), window 1..
;   the task ends at tick a6_1_race_end
(define-fun alt_6 () Bool
 (and (<= 0 a6_2_iteration)
     (>= a6_3_wait (+ a6_2_iteration 1))
     (<= a6_4_stop a6_3_wait)
     (<= a6_4_stop a6_1_race_end)
     (or (= a6_4_stop a6_3_wait) (= a6_4_stop a6_1_race_end))
     (<= 0 a6_5_iteration)
     (>= a6_6_wait (+ a6_5_iteration 1))
     (<= a6_7_stop a6_6_wait)
     (<= a6_7_stop a6_1_race_end)
     (or (= a6_7_stop a6_6_wait) (= a6_7_stop a6_1_race_end))
     (<= a6_8_stop (+ a6_6_wait 1))
     (<= a6_8_stop (+ a6_1_race_end 1))
     (or (= a6_8_stop (+ a6_6_wait 1)) (= a6_8_stop (+ a6_1_race_end 1)))
     (>= a6_10_move_2_ (+ 0 395))
     (<= a6_10_move_2_ (+ 0 490))
     (<= a6_11_stop a6_10_move_2_)
     (<= a6_11_stop a6_9_race_end)
     (or (= a6_11_stop a6_10_move_2_) (= a6_11_stop a6_9_race_end))
     (>= a6_12_wait (+ 0 1))
     (= a6_9_race_end a6_12_wait)
     (> a6_10_move_2_ a6_9_race_end)
     (>= a6_14_turn_90_ (+ a6_9_race_end 97))
     (<= a6_14_turn_90_ (+ a6_9_race_end 117))
     (<= a6_15_stop a6_14_turn_90_)
     (<= a6_15_stop a6_13_race_end)
     (or (= a6_15_stop a6_14_turn_90_) (= a6_15_stop a6_13_race_end))
     (>= a6_16_move_0_8_ (+ a6_14_turn_90_ 155))
     (<= a6_16_move_0_8_ (+ a6_14_turn_90_ 250))
     (<= a6_17_stop a6_16_move_0_8_)
     (<= a6_17_stop a6_13_race_end)
     (or (= a6_17_stop a6_16_move_0_8_) (= a6_17_stop a6_13_race_end))
     (>= a6_18_turn__90_ (+ a6_16_move_0_8_ 97))
     (<= a6_18_turn__90_ (+ a6_16_move_0_8_ 117))
     (<= a6_19_stop a6_18_turn__90_)
     (<= a6_19_stop a6_13_race_end)
     (or (= a6_19_stop a6_18_turn__90_) (= a6_19_stop a6_13_race_end))
     (>= a6_20_move_2_ (+ a6_18_turn__90_ 395))
     (<= a6_20_move_2_ (+ a6_18_turn__90_ 490))
     (<= a6_21_stop a6_20_move_2_)
     (<= a6_21_stop a6_13_race_end)
     (or (= a6_21_stop a6_20_move_2_) (= a6_21_stop a6_13_race_end))
     (>= a6_22_turn__90_ (+ a6_20_move_2_ 97))
     (<= a6_22_turn__90_ (+ a6_20_move_2_ 117))
     (<= a6_23_stop a6_22_turn__90_)
     (<= a6_23_stop a6_13_race_end)
     (or (= a6_23_stop a6_22_turn__90_) (= a6_23_stop a6_13_race_end))
     (>= a6_24_move_0_8_ (+ a6_22_turn__90_ 155))
     (<= a6_24_move_0_8_ (+ a6_22_turn__90_ 250))
     (<= a6_25_stop a6_24_move_0_8_)
     (<= a6_25_stop a6_13_race_end)
     (or (= a6_25_stop a6_24_move_0_8_) (= a6_25_stop a6_13_race_end))
     (>= a6_26_wait (+ a6_9_race_end 1))
     (= a6_13_race_end a6_26_wait)
     (> a6_24_move_0_8_ a6_13_race_end)
     (= a6_1_race_end a6_13_race_end)))

; alternative 7 of 14 (it depends on data the checker does not track)
;   #1 wait (line 150, branch p1.body > p2.0 > p3.0): [a7_2_iteration, a7_3_wait) (active until a7_4_stop), window 1..
;   #2 wait (line 165, branch p1.body > p2.0 > p3.1): [a7_5_iteration, a7_6_wait) (active until a7_7_stop), window 1..
;   the task ends at tick a7_1_race_end
(define-fun alt_7 () Bool
 (and (<= 0 a7_2_iteration)
     (>= a7_3_wait (+ a7_2_iteration 1))
     (<= a7_4_stop a7_3_wait)
     (<= a7_4_stop a7_1_race_end)
     (or (= a7_4_stop a7_3_wait) (= a7_4_stop a7_1_race_end))
     (<= 0 a7_5_iteration)
     (>= a7_6_wait (+ a7_5_iteration 1))
     (<= a7_7_stop a7_6_wait)
     (<= a7_7_stop a7_1_race_end)
     (or (= a7_7_stop a7_6_wait) (= a7_7_stop a7_1_race_end))
     (= 0 a7_1_race_end)))

; alternative 8 of 14 (it depends on data the checker does not track)
;   #1 wait (line 150, branch p1.body > p2.0 > p3.0): [a8_2_iteration, a8_3_wait) (active until a8_4_stop), window 1..
;   #2 wait (line 165, branch p1.body > p2.0 > p3.1): [a8_5_iteration, a8_6_wait) (active until a8_7_stop), window 1..
;   #3 turn(90) (line 124, branch p1.body > p2.1 > p4.0): [0, a8_9_turn_90_), window 97..117, claims base.steer+base.throttle
;   #4 move(0.8) (line 125, branch p1.body > p2.1 > p4.0): [a8_9_turn_90_, a8_10_move_0_8_), window 155..250, claims base.steer+base.throttle
;   #5 turn(-90) (line 126, branch p1.body > p2.1 > p4.0): [a8_10_move_0_8_, a8_11_turn__90_), window 97..117, claims base.steer+base.throttle
;   #6 move(2) (line 127, branch p1.body > p2.1 > p4.0): [a8_11_turn__90_, a8_12_move_2_), window 395..490, claims base.steer+base.throttle
;   #7 turn(-90) (line 128, branch p1.body > p2.1 > p4.0): [a8_12_move_2_, a8_13_turn__90_), window 97..117, claims base.steer+base.throttle
;   #8 move(0.8) (line 129, branch p1.body > p2.1 > p4.0): [a8_13_turn__90_, a8_14_move_0_8_), window 155..250, claims base.steer+base.throttle
;   #9 wait (line 114, branch p1.body > p2.1 > p4.1): [0, a8_15_wait) (active until a8_16_stop), window 1..
;   the task ends at tick a8_1_race_end
(define-fun alt_8 () Bool
 (and (<= 0 a8_2_iteration)
     (>= a8_3_wait (+ a8_2_iteration 1))
     (<= a8_4_stop a8_3_wait)
     (<= a8_4_stop a8_1_race_end)
     (or (= a8_4_stop a8_3_wait) (= a8_4_stop a8_1_race_end))
     (<= 0 a8_5_iteration)
     (>= a8_6_wait (+ a8_5_iteration 1))
     (<= a8_7_stop a8_6_wait)
     (<= a8_7_stop a8_1_race_end)
     (or (= a8_7_stop a8_6_wait) (= a8_7_stop a8_1_race_end))
     (>= a8_9_turn_90_ (+ 0 97))
     (<= a8_9_turn_90_ (+ 0 117))
     (>= a8_10_move_0_8_ (+ a8_9_turn_90_ 155))
     (<= a8_10_move_0_8_ (+ a8_9_turn_90_ 250))
     (>= a8_11_turn__90_ (+ a8_10_move_0_8_ 97))
     (<= a8_11_turn__90_ (+ a8_10_move_0_8_ 117))
     (>= a8_12_move_2_ (+ a8_11_turn__90_ 395))
     (<= a8_12_move_2_ (+ a8_11_turn__90_ 490))
     (>= a8_13_turn__90_ (+ a8_12_move_2_ 97))
     (<= a8_13_turn__90_ (+ a8_12_move_2_ 117))
     (>= a8_14_move_0_8_ (+ a8_13_turn__90_ 155))
     (<= a8_14_move_0_8_ (+ a8_13_turn__90_ 250))
     (>= a8_15_wait (+ 0 1))
     (<= a8_16_stop a8_15_wait)
     (<= a8_16_stop a8_8_race_end)
     (or (= a8_16_stop a8_15_wait) (= a8_16_stop a8_8_race_end))
     (= a8_8_race_end a8_14_move_0_8_)
     (>= a8_15_wait a8_8_race_end)
     (= a8_1_race_end a8_8_race_end)))

; alternative 9 of 14 (it depends on data the checker does not track)
;   #1 wait (line 150, branch p1.body > p2.0 > p3.0): [a9_2_iteration, a9_3_wait) (active until a9_4_stop), window 1..
;   #2 wait (line 165, branch p1.body > p2.0 > p3.1): [a9_5_iteration, a9_6_wait) (active until a9_7_stop), window 1..
;   #3 turn(90) (line 124, branch p1.body > p2.1 > p4.0): [0, a9_9_turn_90_) (active until a9_10_stop), window 97..117, claims base.steer+base.throttle
;   #4 move(0.8) (line 125, branch p1.body > p2.1 > p4.0): [a9_9_turn_90_, a9_11_move_0_8_) (active until a9_12_stop), window 155..250, claims base.steer+base.throttle
;   #5 turn(-90) (line 126, branch p1.body > p2.1 > p4.0): [a9_11_move_0_8_, a9_13_turn__90_) (active until a9_14_stop), window 97..117, claims base.steer+base.throttle
;   #6 move(2) (line 127, branch p1.body > p2.1 > p4.0): [a9_13_turn__90_, a9_15_move_2_) (active until a9_16_stop), window 395..490, claims base.steer+base.throttle
;   #7 turn(-90) (line 128, branch p1.body > p2.1 > p4.0): [a9_15_move_2_, a9_17_turn__90_) (active until a9_18_stop), window 97..117, claims base.steer+base.throttle
;   #8 move(0.8) (line 129, branch p1.body > p2.1 > p4.0): [a9_17_turn__90_, a9_19_move_0_8_) (active until a9_20_stop), window 155..250, claims base.steer+base.throttle
;   #9 wait (line 114, branch p1.body > p2.1 > p4.1): [0, a9_21_wait), window 1..
;   the task ends at tick a9_1_race_end
(define-fun alt_9 () Bool
 (and (<= 0 a9_2_iteration)
     (>= a9_3_wait (+ a9_2_iteration 1))
     (<= a9_4_stop a9_3_wait)
     (<= a9_4_stop a9_1_race_end)
     (or (= a9_4_stop a9_3_wait) (= a9_4_stop a9_1_race_end))
     (<= 0 a9_5_iteration)
     (>= a9_6_wait (+ a9_5_iteration 1))
     (<= a9_7_stop a9_6_wait)
     (<= a9_7_stop a9_1_race_end)
     (or (= a9_7_stop a9_6_wait) (= a9_7_stop a9_1_race_end))
     (>= a9_9_turn_90_ (+ 0 97))
     (<= a9_9_turn_90_ (+ 0 117))
     (<= a9_10_stop a9_9_turn_90_)
     (<= a9_10_stop a9_8_race_end)
     (or (= a9_10_stop a9_9_turn_90_) (= a9_10_stop a9_8_race_end))
     (>= a9_11_move_0_8_ (+ a9_9_turn_90_ 155))
     (<= a9_11_move_0_8_ (+ a9_9_turn_90_ 250))
     (<= a9_12_stop a9_11_move_0_8_)
     (<= a9_12_stop a9_8_race_end)
     (or (= a9_12_stop a9_11_move_0_8_) (= a9_12_stop a9_8_race_end))
     (>= a9_13_turn__90_ (+ a9_11_move_0_8_ 97))
     (<= a9_13_turn__90_ (+ a9_11_move_0_8_ 117))
     (<= a9_14_stop a9_13_turn__90_)
     (<= a9_14_stop a9_8_race_end)
     (or (= a9_14_stop a9_13_turn__90_) (= a9_14_stop a9_8_race_end))
     (>= a9_15_move_2_ (+ a9_13_turn__90_ 395))
     (<= a9_15_move_2_ (+ a9_13_turn__90_ 490))
     (<= a9_16_stop a9_15_move_2_)
     (<= a9_16_stop a9_8_race_end)
     (or (= a9_16_stop a9_15_move_2_) (= a9_16_stop a9_8_race_end))
     (>= a9_17_turn__90_ (+ a9_15_move_2_ 97))
     (<= a9_17_turn__90_ (+ a9_15_move_2_ 117))
     (<= a9_18_stop a9_17_turn__90_)
     (<= a9_18_stop a9_8_race_end)
     (or (= a9_18_stop a9_17_turn__90_) (= a9_18_stop a9_8_race_end))
     (>= a9_19_move_0_8_ (+ a9_17_turn__90_ 155))
     (<= a9_19_move_0_8_ (+ a9_17_turn__90_ 250))
     (<= a9_20_stop a9_19_move_0_8_)
     (<= a9_20_stop a9_8_race_end)
     (or (= a9_20_stop a9_19_move_0_8_) (= a9_20_stop a9_8_race_end))
     (>= a9_21_wait (+ 0 1))
     (= a9_8_race_end a9_21_wait)
     (> a9_19_move_0_8_ a9_8_race_end)
     (= a9_1_race_end a9_8_race_end)))

; alternative 10 of 14 (it depends on data the checker does not track)
;   #1 wait (line 150, branch p1.body > p2.0 > p3.0): [a10_2_iteration, a10_3_wait) (active until a10_4_stop), window 1..
;   #2 wait (line 165, branch p1.body > p2.0 > p3.1): [a10_5_iteration, a10_6_wait) (active until a10_7_stop), window 1..
;   #3 move(2) (line 119, branch p1.body > p2.1 > p4.0): [0, a10_9_move_2_), window 395..490, claims base.steer+base.throttle
;   #4 wait (line 114, branch p1.body > p2.1 > p4.1): [0, a10_10_wait) (active until a10_11_stop), window 1..
;   the task ends at tick a10_1_race_end
(define-fun alt_10 () Bool
 (and (<= 0 a10_2_iteration)
     (>= a10_3_wait (+ a10_2_iteration 1))
     (<= a10_4_stop a10_3_wait)
     (<= a10_4_stop a10_1_race_end)
     (or (= a10_4_stop a10_3_wait) (= a10_4_stop a10_1_race_end))
     (<= 0 a10_5_iteration)
     (>= a10_6_wait (+ a10_5_iteration 1))
     (<= a10_7_stop a10_6_wait)
     (<= a10_7_stop a10_1_race_end)
     (or (= a10_7_stop a10_6_wait) (= a10_7_stop a10_1_race_end))
     (>= a10_9_move_2_ (+ 0 395))
     (<= a10_9_move_2_ (+ 0 490))
     (>= a10_10_wait (+ 0 1))
     (<= a10_11_stop a10_10_wait)
     (<= a10_11_stop a10_8_race_end)
     (or (= a10_11_stop a10_10_wait) (= a10_11_stop a10_8_race_end))
     (= a10_8_race_end a10_9_move_2_)
     (>= a10_10_wait a10_8_race_end)
     (= a10_1_race_end a10_8_race_end)))

; alternative 11 of 14 (it depends on data the checker does not track)
;   #1 wait (line 150, branch p1.body > p2.0 > p3.0): [a11_2_iteration, a11_3_wait) (active until a11_4_stop), window 1..
;   #2 wait (line 165, branch p1.body > p2.0 > p3.1): [a11_5_iteration, a11_6_wait) (active until a11_7_stop), window 1..
;   #3 move(2) (line 119, branch p1.body > p2.1 > p4.0): [0, a11_9_move_2_) (active until a11_10_stop), window 395..490, claims base.steer+base.throttle
;   #4 wait (line 114, branch p1.body > p2.1 > p4.1): [0, a11_11_wait), window 1..
;   the task ends at tick a11_1_race_end
(define-fun alt_11 () Bool
 (and (<= 0 a11_2_iteration)
     (>= a11_3_wait (+ a11_2_iteration 1))
     (<= a11_4_stop a11_3_wait)
     (<= a11_4_stop a11_1_race_end)
     (or (= a11_4_stop a11_3_wait) (= a11_4_stop a11_1_race_end))
     (<= 0 a11_5_iteration)
     (>= a11_6_wait (+ a11_5_iteration 1))
     (<= a11_7_stop a11_6_wait)
     (<= a11_7_stop a11_1_race_end)
     (or (= a11_7_stop a11_6_wait) (= a11_7_stop a11_1_race_end))
     (>= a11_9_move_2_ (+ 0 395))
     (<= a11_9_move_2_ (+ 0 490))
     (<= a11_10_stop a11_9_move_2_)
     (<= a11_10_stop a11_8_race_end)
     (or (= a11_10_stop a11_9_move_2_) (= a11_10_stop a11_8_race_end))
     (>= a11_11_wait (+ 0 1))
     (= a11_8_race_end a11_11_wait)
     (> a11_9_move_2_ a11_8_race_end)
     (= a11_1_race_end a11_8_race_end)))

; alternative 12 of 14 (it depends on data the checker does not track)
;   #1 wait (line 150, branch p1.body > p2.0 > p3.0): [a12_2_iteration, a12_3_wait) (active until a12_4_stop), window 1..
;   #2 wait (line 165, branch p1.body > p2.0 > p3.1): [a12_5_iteration, a12_6_wait) (active until a12_7_stop), window 1..
;   #3 move(2) (line 119, branch p1.body > p2.1 > p4.0): [0, a12_9_move_2_) (active until a12_10_stop), window 395..490, claims base.steer+base.throttle
;   #4 wait (line 114, branch p1.body > p2.1 > p4.1): [0, a12_11_wait), window 1..
;   #5 turn(90) (line 124, branch p1.body > p2.1 > p5.0): [a12_8_race_end, a12_13_turn_90_), window 97..117, claims base.steer+base.throttle
;   #6 move(0.8) (line 125, branch p1.body > p2.1 > p5.0): [a12_13_turn_90_, a12_14_move_0_8_), window 155..250, claims base.steer+base.throttle
;   #7 turn(-90) (line 126, branch p1.body > p2.1 > p5.0): [a12_14_move_0_8_, a12_15_turn__90_), window 97..117, claims base.steer+base.throttle
;   #8 move(2) (line 127, branch p1.body > p2.1 > p5.0): [a12_15_turn__90_, a12_16_move_2_), window 395..490, claims base.steer+base.throttle
;   #9 turn(-90) (line 128, branch p1.body > p2.1 > p5.0): [a12_16_move_2_, a12_17_turn__90_), window 97..117, claims base.steer+base.throttle
;   #10 move(0.8) (line 129, branch p1.body > p2.1 > p5.0): [a12_17_turn__90_, a12_18_move_0_8_), window 155..250, claims base.steer+base.throttle
;   #11 wait (line 114, branch p1.body > p2.1 > p5.1): [a12_8_race_end, a12_19_wait) (active until a12_20_stop), window 1..
;   the task ends at tick a12_1_race_end
(define-fun alt_12 () Bool
 (and (<= 0 a12_2_iteration)
     (>= a12_3_wait (+ a12_2_iteration 1))
     (<= a12_4_stop a12_3_wait)
     (<= a12_4_stop a12_1_race_end)
     (or (= a12_4_stop a12_3_wait) (= a12_4_stop a12_1_race_end))
     (<= 0 a12_5_iteration)
     (>= a12_6_wait (+ a12_5_iteration 1))
     (<= a12_7_stop a12_6_wait)
     (<= a12_7_stop a12_1_race_end)
     (or (= a12_7_stop a12_6_wait) (= a12_7_stop a12_1_race_end))
     (>= a12_9_move_2_ (+ 0 395))
     (<= a12_9_move_2_ (+ 0 490))
     (<= a12_10_stop a12_9_move_2_)
     (<= a12_10_stop a12_8_race_end)
     (or (= a12_10_stop a12_9_move_2_) (= a12_10_stop a12_8_race_end))
     (>= a12_11_wait (+ 0 1))
     (= a12_8_race_end a12_11_wait)
     (> a12_9_move_2_ a12_8_race_end)
     (>= a12_13_turn_90_ (+ a12_8_race_end 97))
     (<= a12_13_turn_90_ (+ a12_8_race_end 117))
     (>= a12_14_move_0_8_ (+ a12_13_turn_90_ 155))
     (<= a12_14_move_0_8_ (+ a12_13_turn_90_ 250))
     (>= a12_15_turn__90_ (+ a12_14_move_0_8_ 97))
     (<= a12_15_turn__90_ (+ a12_14_move_0_8_ 117))
     (>= a12_16_move_2_ (+ a12_15_turn__90_ 395))
     (<= a12_16_move_2_ (+ a12_15_turn__90_ 490))
     (>= a12_17_turn__90_ (+ a12_16_move_2_ 97))
     (<= a12_17_turn__90_ (+ a12_16_move_2_ 117))
     (>= a12_18_move_0_8_ (+ a12_17_turn__90_ 155))
     (<= a12_18_move_0_8_ (+ a12_17_turn__90_ 250))
     (>= a12_19_wait (+ a12_8_race_end 1))
     (<= a12_20_stop a12_19_wait)
     (<= a12_20_stop a12_12_race_end)
     (or (= a12_20_stop a12_19_wait) (= a12_20_stop a12_12_race_end))
     (= a12_12_race_end a12_18_move_0_8_)
     (>= a12_19_wait a12_12_race_end)
     (= a12_1_race_end a12_12_race_end)))

; alternative 13 of 14 (it depends on data the checker does not track)
;   #1 wait (line 150, branch p1.body > p2.0 > p3.0): [a13_2_iteration, a13_3_wait) (active until a13_4_stop), window 1..
;   #2 wait (line 165, branch p1.body > p2.0 > p3.1): [a13_5_iteration, a13_6_wait) (active until a13_7_stop), window 1..
;   #3 move(2) (line 119, branch p1.body > p2.1 > p4.0): [0, a13_9_move_2_) (active until a13_10_stop), window 395..490, claims base.steer+base.throttle
;   #4 wait (line 114, branch p1.body > p2.1 > p4.1): [0, a13_11_wait), window 1..
;   #5 turn(90) (line 124, branch p1.body > p2.1 > p5.0): [a13_8_race_end, a13_13_turn_90_) (active until a13_14_stop), window 97..117, claims base.steer+base.throttle
;   #6 move(0.8) (line 125, branch p1.body > p2.1 > p5.0): [a13_13_turn_90_, a13_15_move_0_8_) (active until a13_16_stop), window 155..250, claims base.steer+base.throttle
;   #7 turn(-90) (line 126, branch p1.body > p2.1 > p5.0): [a13_15_move_0_8_, a13_17_turn__90_) (active until a13_18_stop), window 97..117, claims base.steer+base.throttle
;   #8 move(2) (line 127, branch p1.body > p2.1 > p5.0): [a13_17_turn__90_, a13_19_move_2_) (active until a13_20_stop), window 395..490, claims base.steer+base.throttle
;   #9 turn(-90) (line 128, branch p1.body > p2.1 > p5.0): [a13_19_move_2_, a13_21_turn__90_) (active until a13_22_stop), window 97..117, claims base.steer+base.throttle
;   #10 move(0.8) (line 129, branch p1.body > p2.1 > p5.0): [a13_21_turn__90_, a13_23_move_0_8_) (active until a13_24_stop), window 155..250, claims base.steer+base.throttle
;   #11 wait (line 114, branch p1.body > p2.1 > p5.1): [a13_8_race_end, a13_25_wait), window 1..
;   the task ends at tick a13_1_race_end
(define-fun alt_13 () Bool
 (and (<= 0 a13_2_iteration)
     (>= a13_3_wait (+ a13_2_iteration 1))
     (<= a13_4_stop a13_3_wait)
     (<= a13_4_stop a13_1_race_end)
     (or (= a13_4_stop a13_3_wait) (= a13_4_stop a13_1_race_end))
     (<= 0 a13_5_iteration)
     (>= a13_6_wait (+ a13_5_iteration 1))
     (<= a13_7_stop a13_6_wait)
     (<= a13_7_stop a13_1_race_end)
     (or (= a13_7_stop a13_6_wait) (= a13_7_stop a13_1_race_end))
     (>= a13_9_move_2_ (+ 0 395))
     (<= a13_9_move_2_ (+ 0 490))
     (<= a13_10_stop a13_9_move_2_)
     (<= a13_10_stop a13_8_race_end)
     (or (= a13_10_stop a13_9_move_2_) (= a13_10_stop a13_8_race_end))
     (>= a13_11_wait (+ 0 1))
     (= a13_8_race_end a13_11_wait)
     (> a13_9_move_2_ a13_8_race_end)
     (>= a13_13_turn_90_ (+ a13_8_race_end 97))
     (<= a13_13_turn_90_ (+ a13_8_race_end 117))
     (<= a13_14_stop a13_13_turn_90_)
     (<= a13_14_stop a13_12_race_end)
     (or (= a13_14_stop a13_13_turn_90_) (= a13_14_stop a13_12_race_end))
     (>= a13_15_move_0_8_ (+ a13_13_turn_90_ 155))
     (<= a13_15_move_0_8_ (+ a13_13_turn_90_ 250))
     (<= a13_16_stop a13_15_move_0_8_)
     (<= a13_16_stop a13_12_race_end)
     (or (= a13_16_stop a13_15_move_0_8_) (= a13_16_stop a13_12_race_end))
     (>= a13_17_turn__90_ (+ a13_15_move_0_8_ 97))
     (<= a13_17_turn__90_ (+ a13_15_move_0_8_ 117))
     (<= a13_18_stop a13_17_turn__90_)
     (<= a13_18_stop a13_12_race_end)
     (or (= a13_18_stop a13_17_turn__90_) (= a13_18_stop a13_12_race_end))
     (>= a13_19_move_2_ (+ a13_17_turn__90_ 395))
     (<= a13_19_move_2_ (+ a13_17_turn__90_ 490))
     (<= a13_20_stop a13_19_move_2_)
     (<= a13_20_stop a13_12_race_end)
     (or (= a13_20_stop a13_19_move_2_) (= a13_20_stop a13_12_race_end))
     (>= a13_21_turn__90_ (+ a13_19_move_2_ 97))
     (<= a13_21_turn__90_ (+ a13_19_move_2_ 117))
     (<= a13_22_stop a13_21_turn__90_)
     (<= a13_22_stop a13_12_race_end)
     (or (= a13_22_stop a13_21_turn__90_) (= a13_22_stop a13_12_race_end))
     (>= a13_23_move_0_8_ (+ a13_21_turn__90_ 155))
     (<= a13_23_move_0_8_ (+ a13_21_turn__90_ 250))
     (<= a13_24_stop a13_23_move_0_8_)
     (<= a13_24_stop a13_12_race_end)
     (or (= a13_24_stop a13_23_move_0_8_) (= a13_24_stop a13_12_race_end))
     (>= a13_25_wait (+ a13_8_race_end 1))
     (= a13_12_race_end a13_25_wait)
     (> a13_23_move_0_8_ a13_12_race_end)
     (= a13_1_race_end a13_12_race_end)))

; a phase of alternative 0 ends on the tick it starts, although its window (in alt_0) makes it
;    take at least its lower bound: #1 1.., #2 1..
(define-fun alt_0_instant () Bool
 (or (and (>= a0_3_wait (+ a0_2_iteration 1)) (<= a0_3_wait a0_2_iteration))
    (and (>= a0_6_wait (+ a0_5_iteration 1)) (<= a0_6_wait a0_5_iteration))))

; a phase of alternative 1 ends on the tick it starts, although its window (in alt_1) makes it
;    take at least its lower bound: #1 1.., #2 1.., #4 97.., #5 155.., #6 97.., #7 395.., #8 97..,
;    #9 155.., #10 1..
(define-fun alt_1_instant () Bool
 (or (and (>= a1_3_wait (+ a1_2_iteration 1)) (<= a1_3_wait a1_2_iteration))
    (and (>= a1_6_wait (+ a1_5_iteration 1)) (<= a1_6_wait a1_5_iteration))
    (and (>= a1_10_turn_90_ (+ 0 97)) (>= 0 a1_10_turn_90_))
    (and (>= a1_11_move_0_8_ (+ a1_10_turn_90_ 155))
         (<= a1_11_move_0_8_ a1_10_turn_90_))
    (and (>= a1_12_turn__90_ (+ a1_11_move_0_8_ 97))
         (<= a1_12_turn__90_ a1_11_move_0_8_))
    (and (>= a1_13_move_2_ (+ a1_12_turn__90_ 395))
         (<= a1_13_move_2_ a1_12_turn__90_))
    (and (>= a1_14_turn__90_ (+ a1_13_move_2_ 97))
         (<= a1_14_turn__90_ a1_13_move_2_))
    (and (>= a1_15_move_0_8_ (+ a1_14_turn__90_ 155))
         (<= a1_15_move_0_8_ a1_14_turn__90_))
    (and (>= a1_16_wait (+ 0 1)) (>= 0 a1_16_wait))))

; a phase of alternative 2 ends on the tick it starts, although its window (in alt_2) makes it
;    take at least its lower bound: #1 1.., #2 1.., #4 97.., #5 155.., #6 97.., #7 395.., #8 97..,
;    #9 155.., #10 1..
(define-fun alt_2_instant () Bool
 (or (and (>= a2_3_wait (+ a2_2_iteration 1)) (<= a2_3_wait a2_2_iteration))
    (and (>= a2_6_wait (+ a2_5_iteration 1)) (<= a2_6_wait a2_5_iteration))
    (and (>= a2_10_turn_90_ (+ 0 97)) (>= 0 a2_10_turn_90_))
    (and (>= a2_12_move_0_8_ (+ a2_10_turn_90_ 155))
         (<= a2_12_move_0_8_ a2_10_turn_90_))
    (and (>= a2_14_turn__90_ (+ a2_12_move_0_8_ 97))
         (<= a2_14_turn__90_ a2_12_move_0_8_))
    (and (>= a2_16_move_2_ (+ a2_14_turn__90_ 395))
         (<= a2_16_move_2_ a2_14_turn__90_))
    (and (>= a2_18_turn__90_ (+ a2_16_move_2_ 97))
         (<= a2_18_turn__90_ a2_16_move_2_))
    (and (>= a2_20_move_0_8_ (+ a2_18_turn__90_ 155))
         (<= a2_20_move_0_8_ a2_18_turn__90_))
    (and (>= a2_22_wait (+ 0 1)) (>= 0 a2_22_wait))))

; a phase of alternative 3 ends on the tick it starts, although its window (in alt_3) makes it
;    take at least its lower bound: #1 1.., #2 1.., #4 395.., #5 1..
(define-fun alt_3_instant () Bool
 (or (and (>= a3_3_wait (+ a3_2_iteration 1)) (<= a3_3_wait a3_2_iteration))
    (and (>= a3_6_wait (+ a3_5_iteration 1)) (<= a3_6_wait a3_5_iteration))
    (and (>= a3_10_move_2_ (+ 0 395)) (>= 0 a3_10_move_2_))
    (and (>= a3_11_wait (+ 0 1)) (>= 0 a3_11_wait))))

; a phase of alternative 4 ends on the tick it starts, although its window (in alt_4) makes it
;    take at least its lower bound: #1 1.., #2 1.., #4 395.., #5 1..
(define-fun alt_4_instant () Bool
 (or (and (>= a4_3_wait (+ a4_2_iteration 1)) (<= a4_3_wait a4_2_iteration))
    (and (>= a4_6_wait (+ a4_5_iteration 1)) (<= a4_6_wait a4_5_iteration))
    (and (>= a4_10_move_2_ (+ 0 395)) (>= 0 a4_10_move_2_))
    (and (>= a4_12_wait (+ 0 1)) (>= 0 a4_12_wait))))

; a phase of alternative 5 ends on the tick it starts, although its window (in alt_5) makes it
;    take at least its lower bound: #1 1.., #2 1.., #4 395.., #5 1.., #6 97.., #7 155.., #8 97..,
;    #9 395.., #10 97.., #11 155.., #12 1..
(define-fun alt_5_instant () Bool
 (or (and (>= a5_3_wait (+ a5_2_iteration 1)) (<= a5_3_wait a5_2_iteration))
    (and (>= a5_6_wait (+ a5_5_iteration 1)) (<= a5_6_wait a5_5_iteration))
    (and (>= a5_10_move_2_ (+ 0 395)) (>= 0 a5_10_move_2_))
    (and (>= a5_12_wait (+ 0 1)) (>= 0 a5_12_wait))
    (and (>= a5_14_turn_90_ (+ a5_9_race_end 97))
         (<= a5_14_turn_90_ a5_9_race_end))
    (and (>= a5_15_move_0_8_ (+ a5_14_turn_90_ 155))
         (<= a5_15_move_0_8_ a5_14_turn_90_))
    (and (>= a5_16_turn__90_ (+ a5_15_move_0_8_ 97))
         (<= a5_16_turn__90_ a5_15_move_0_8_))
    (and (>= a5_17_move_2_ (+ a5_16_turn__90_ 395))
         (<= a5_17_move_2_ a5_16_turn__90_))
    (and (>= a5_18_turn__90_ (+ a5_17_move_2_ 97))
         (<= a5_18_turn__90_ a5_17_move_2_))
    (and (>= a5_19_move_0_8_ (+ a5_18_turn__90_ 155))
         (<= a5_19_move_0_8_ a5_18_turn__90_))
    (and (>= a5_20_wait (+ a5_9_race_end 1)) (<= a5_20_wait a5_9_race_end))))

; a phase of alternative 6 ends on the tick it starts, although its window (in alt_6) makes it
;    take at least its lower bound: #1 1.., #2 1.., #4 395.., #5 1.., #6 97.., #7 155.., #8 97..,
;    #9 395.., #10 97.., #11 155.., #12 1..
(define-fun alt_6_instant () Bool
 (or (and (>= a6_3_wait (+ a6_2_iteration 1)) (<= a6_3_wait a6_2_iteration))
    (and (>= a6_6_wait (+ a6_5_iteration 1)) (<= a6_6_wait a6_5_iteration))
    (and (>= a6_10_move_2_ (+ 0 395)) (>= 0 a6_10_move_2_))
    (and (>= a6_12_wait (+ 0 1)) (>= 0 a6_12_wait))
    (and (>= a6_14_turn_90_ (+ a6_9_race_end 97))
         (<= a6_14_turn_90_ a6_9_race_end))
    (and (>= a6_16_move_0_8_ (+ a6_14_turn_90_ 155))
         (<= a6_16_move_0_8_ a6_14_turn_90_))
    (and (>= a6_18_turn__90_ (+ a6_16_move_0_8_ 97))
         (<= a6_18_turn__90_ a6_16_move_0_8_))
    (and (>= a6_20_move_2_ (+ a6_18_turn__90_ 395))
         (<= a6_20_move_2_ a6_18_turn__90_))
    (and (>= a6_22_turn__90_ (+ a6_20_move_2_ 97))
         (<= a6_22_turn__90_ a6_20_move_2_))
    (and (>= a6_24_move_0_8_ (+ a6_22_turn__90_ 155))
         (<= a6_24_move_0_8_ a6_22_turn__90_))
    (and (>= a6_26_wait (+ a6_9_race_end 1)) (<= a6_26_wait a6_9_race_end))))

; a phase of alternative 7 ends on the tick it starts, although its window (in alt_7) makes it
;    take at least its lower bound: #1 1.., #2 1..
(define-fun alt_7_instant () Bool
 (or (and (>= a7_3_wait (+ a7_2_iteration 1)) (<= a7_3_wait a7_2_iteration))
    (and (>= a7_6_wait (+ a7_5_iteration 1)) (<= a7_6_wait a7_5_iteration))))

; a phase of alternative 8 ends on the tick it starts, although its window (in alt_8) makes it
;    take at least its lower bound: #1 1.., #2 1.., #3 97.., #4 155.., #5 97.., #6 395.., #7 97..,
;    #8 155.., #9 1..
(define-fun alt_8_instant () Bool
 (or (and (>= a8_3_wait (+ a8_2_iteration 1)) (<= a8_3_wait a8_2_iteration))
    (and (>= a8_6_wait (+ a8_5_iteration 1)) (<= a8_6_wait a8_5_iteration))
    (and (>= a8_9_turn_90_ (+ 0 97)) (>= 0 a8_9_turn_90_))
    (and (>= a8_10_move_0_8_ (+ a8_9_turn_90_ 155))
         (<= a8_10_move_0_8_ a8_9_turn_90_))
    (and (>= a8_11_turn__90_ (+ a8_10_move_0_8_ 97))
         (<= a8_11_turn__90_ a8_10_move_0_8_))
    (and (>= a8_12_move_2_ (+ a8_11_turn__90_ 395))
         (<= a8_12_move_2_ a8_11_turn__90_))
    (and (>= a8_13_turn__90_ (+ a8_12_move_2_ 97))
         (<= a8_13_turn__90_ a8_12_move_2_))
    (and (>= a8_14_move_0_8_ (+ a8_13_turn__90_ 155))
         (<= a8_14_move_0_8_ a8_13_turn__90_))
    (and (>= a8_15_wait (+ 0 1)) (>= 0 a8_15_wait))))

; a phase of alternative 9 ends on the tick it starts, although its window (in alt_9) makes it
;    take at least its lower bound: #1 1.., #2 1.., #3 97.., #4 155.., #5 97.., #6 395.., #7 97..,
;    #8 155.., #9 1..
(define-fun alt_9_instant () Bool
 (or (and (>= a9_3_wait (+ a9_2_iteration 1)) (<= a9_3_wait a9_2_iteration))
    (and (>= a9_6_wait (+ a9_5_iteration 1)) (<= a9_6_wait a9_5_iteration))
    (and (>= a9_9_turn_90_ (+ 0 97)) (>= 0 a9_9_turn_90_))
    (and (>= a9_11_move_0_8_ (+ a9_9_turn_90_ 155))
         (<= a9_11_move_0_8_ a9_9_turn_90_))
    (and (>= a9_13_turn__90_ (+ a9_11_move_0_8_ 97))
         (<= a9_13_turn__90_ a9_11_move_0_8_))
    (and (>= a9_15_move_2_ (+ a9_13_turn__90_ 395))
         (<= a9_15_move_2_ a9_13_turn__90_))
    (and (>= a9_17_turn__90_ (+ a9_15_move_2_ 97))
         (<= a9_17_turn__90_ a9_15_move_2_))
    (and (>= a9_19_move_0_8_ (+ a9_17_turn__90_ 155))
         (<= a9_19_move_0_8_ a9_17_turn__90_))
    (and (>= a9_21_wait (+ 0 1)) (>= 0 a9_21_wait))))

; a phase of alternative 10 ends on the tick it starts, although its window (in alt_10) makes it
;    take at least its lower bound: #1 1.., #2 1.., #3 395.., #4 1..
(define-fun alt_10_instant () Bool
 (or (and (>= a10_3_wait (+ a10_2_iteration 1)) (<= a10_3_wait a10_2_iteration))
    (and (>= a10_6_wait (+ a10_5_iteration 1)) (<= a10_6_wait a10_5_iteration))
    (and (>= a10_9_move_2_ (+ 0 395)) (>= 0 a10_9_move_2_))
    (and (>= a10_10_wait (+ 0 1)) (>= 0 a10_10_wait))))

; a phase of alternative 11 ends on the tick it starts, although its window (in alt_11) makes it
;    take at least its lower bound: #1 1.., #2 1.., #3 395.., #4 1..
(define-fun alt_11_instant () Bool
 (or (and (>= a11_3_wait (+ a11_2_iteration 1)) (<= a11_3_wait a11_2_iteration))
    (and (>= a11_6_wait (+ a11_5_iteration 1)) (<= a11_6_wait a11_5_iteration))
    (and (>= a11_9_move_2_ (+ 0 395)) (>= 0 a11_9_move_2_))
    (and (>= a11_11_wait (+ 0 1)) (>= 0 a11_11_wait))))

; a phase of alternative 12 ends on the tick it starts, although its window (in alt_12) makes it
;    take at least its lower bound: #1 1.., #2 1.., #3 395.., #4 1.., #5 97.., #6 155.., #7 97..,
;    #8 395.., #9 97.., #10 155.., #11 1..
(define-fun alt_12_instant () Bool
 (or (and (>= a12_3_wait (+ a12_2_iteration 1)) (<= a12_3_wait a12_2_iteration))
    (and (>= a12_6_wait (+ a12_5_iteration 1)) (<= a12_6_wait a12_5_iteration))
    (and (>= a12_9_move_2_ (+ 0 395)) (>= 0 a12_9_move_2_))
    (and (>= a12_11_wait (+ 0 1)) (>= 0 a12_11_wait))
    (and (>= a12_13_turn_90_ (+ a12_8_race_end 97))
         (<= a12_13_turn_90_ a12_8_race_end))
    (and (>= a12_14_move_0_8_ (+ a12_13_turn_90_ 155))
         (<= a12_14_move_0_8_ a12_13_turn_90_))
    (and (>= a12_15_turn__90_ (+ a12_14_move_0_8_ 97))
         (<= a12_15_turn__90_ a12_14_move_0_8_))
    (and (>= a12_16_move_2_ (+ a12_15_turn__90_ 395))
         (<= a12_16_move_2_ a12_15_turn__90_))
    (and (>= a12_17_turn__90_ (+ a12_16_move_2_ 97))
         (<= a12_17_turn__90_ a12_16_move_2_))
    (and (>= a12_18_move_0_8_ (+ a12_17_turn__90_ 155))
         (<= a12_18_move_0_8_ a12_17_turn__90_))
    (and (>= a12_19_wait (+ a12_8_race_end 1)) (<= a12_19_wait a12_8_race_end))))

; a phase of alternative 13 ends on the tick it starts, although its window (in alt_13) makes it
;    take at least its lower bound: #1 1.., #2 1.., #3 395.., #4 1.., #5 97.., #6 155.., #7 97..,
;    #8 395.., #9 97.., #10 155.., #11 1..
(define-fun alt_13_instant () Bool
 (or (and (>= a13_3_wait (+ a13_2_iteration 1)) (<= a13_3_wait a13_2_iteration))
    (and (>= a13_6_wait (+ a13_5_iteration 1)) (<= a13_6_wait a13_5_iteration))
    (and (>= a13_9_move_2_ (+ 0 395)) (>= 0 a13_9_move_2_))
    (and (>= a13_11_wait (+ 0 1)) (>= 0 a13_11_wait))
    (and (>= a13_13_turn_90_ (+ a13_8_race_end 97))
         (<= a13_13_turn_90_ a13_8_race_end))
    (and (>= a13_15_move_0_8_ (+ a13_13_turn_90_ 155))
         (<= a13_15_move_0_8_ a13_13_turn_90_))
    (and (>= a13_17_turn__90_ (+ a13_15_move_0_8_ 97))
         (<= a13_17_turn__90_ a13_15_move_0_8_))
    (and (>= a13_19_move_2_ (+ a13_17_turn__90_ 395))
         (<= a13_19_move_2_ a13_17_turn__90_))
    (and (>= a13_21_turn__90_ (+ a13_19_move_2_ 97))
         (<= a13_21_turn__90_ a13_19_move_2_))
    (and (>= a13_23_move_0_8_ (+ a13_21_turn__90_ 155))
         (<= a13_23_move_0_8_ a13_21_turn__90_))
    (and (>= a13_25_wait (+ a13_8_race_end 1)) (<= a13_25_wait a13_8_race_end))))

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (or (and alt_0 alt_0_instant)
    (and alt_1 alt_1_instant)
    (and alt_2 alt_2_instant)
    (and alt_3 alt_3_instant)
    (and alt_4 alt_4_instant)
    (and alt_5 alt_5_instant)
    (and alt_6 alt_6_instant)
    (and alt_7 alt_7_instant)
    (and alt_8 alt_8_instant)
    (and alt_9 alt_9_instant)
    (and alt_10 alt_10_instant)
    (and alt_11 alt_11_instant)
    (and alt_12 alt_12_instant)
    (and alt_13 alt_13_instant)))
(assert violation)
(check-sat)
