; deliver_mail: no two phases in different parallel branches that drive one actuator are active on a common tick (0 candidate pair(s) in different branches of 164 sharing an actuator, over 16 alternative(s))
; frob-obligation-1: property 'no effector conflict' (conflict) of deliver_mail (tdl_deliver_mail.py:174)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_race_end () Int)
(declare-fun a0_2_till () Int)
(declare-fun a0_3_goto_point__3_0__0_0__ () Int)
(declare-fun a0_4_stop () Int)
(declare-fun a10_10_stop () Int)
(declare-fun a10_11_iteration () Int)
(declare-fun a10_12_wait () Int)
(declare-fun a10_13_stop () Int)
(declare-fun a10_14_stop () Int)
(declare-fun a10_15_monitor_pick_up () Int)
(declare-fun a10_1_race_end () Int)
(declare-fun a10_2_till () Int)
(declare-fun a10_3_stop () Int)
(declare-fun a10_4_goto_point__3_0__0_0__ () Int)
(declare-fun a10_5_race_end () Int)
(declare-fun a10_6_time_limit_30_ () Int)
(declare-fun a10_7_stop () Int)
(declare-fun a10_8_look_for_door () Int)
(declare-fun a10_9_race_end () Int)
(declare-fun a11_10_stop () Int)
(declare-fun a11_11_iteration () Int)
(declare-fun a11_12_wait () Int)
(declare-fun a11_13_stop () Int)
(declare-fun a11_14_stop () Int)
(declare-fun a11_15_monitor_pick_up () Int)
(declare-fun a11_1_race_end () Int)
(declare-fun a11_2_till () Int)
(declare-fun a11_3_stop () Int)
(declare-fun a11_4_goto_point__3_0__0_0__ () Int)
(declare-fun a11_5_race_end () Int)
(declare-fun a11_6_time_limit_30_ () Int)
(declare-fun a11_7_look_for_door () Int)
(declare-fun a11_8_stop () Int)
(declare-fun a11_9_race_end () Int)
(declare-fun a12_10_stop () Int)
(declare-fun a12_11_move () Int)
(declare-fun a12_12_stop () Int)
(declare-fun a12_13_turn_to () Int)
(declare-fun a12_14_stop () Int)
(declare-fun a12_15_iteration () Int)
(declare-fun a12_16_look_for_door () Int)
(declare-fun a12_17_stop () Int)
(declare-fun a12_18_turn_to () Int)
(declare-fun a12_19_stop () Int)
(declare-fun a12_1_race_end () Int)
(declare-fun a12_20_move () Int)
(declare-fun a12_21_stop () Int)
(declare-fun a12_22_turn_to () Int)
(declare-fun a12_23_stop () Int)
(declare-fun a12_24_race_end () Int)
(declare-fun a12_25_stop () Int)
(declare-fun a12_26_iteration () Int)
(declare-fun a12_27_wait () Int)
(declare-fun a12_28_stop () Int)
(declare-fun a12_29_stop () Int)
(declare-fun a12_2_till () Int)
(declare-fun a12_30_monitor_pick_up () Int)
(declare-fun a12_3_stop () Int)
(declare-fun a12_4_goto_point__3_0__0_0__ () Int)
(declare-fun a12_5_race_end () Int)
(declare-fun a12_6_time_limit_30_ () Int)
(declare-fun a12_7_look_for_door () Int)
(declare-fun a12_8_stop () Int)
(declare-fun a12_9_turn_to () Int)
(declare-fun a13_10_move () Int)
(declare-fun a13_11_turn_to () Int)
(declare-fun a13_12_round () Int)
(declare-fun a13_13_look_for_door () Int)
(declare-fun a13_14_turn_to () Int)
(declare-fun a13_15_move () Int)
(declare-fun a13_16_turn_to () Int)
(declare-fun a13_17_after_rounds () Int)
(declare-fun a13_18_look_for_door () Int)
(declare-fun a13_19_race_end () Int)
(declare-fun a13_1_race_end () Int)
(declare-fun a13_20_stop () Int)
(declare-fun a13_21_iteration () Int)
(declare-fun a13_22_wait () Int)
(declare-fun a13_23_stop () Int)
(declare-fun a13_24_stop () Int)
(declare-fun a13_25_monitor_pick_up () Int)
(declare-fun a13_2_till () Int)
(declare-fun a13_3_stop () Int)
(declare-fun a13_4_goto_point__3_0__0_0__ () Int)
(declare-fun a13_5_race_end () Int)
(declare-fun a13_6_time_limit_30_ () Int)
(declare-fun a13_7_stop () Int)
(declare-fun a13_8_look_for_door () Int)
(declare-fun a13_9_turn_to () Int)
(declare-fun a14_10_stop () Int)
(declare-fun a14_11_move () Int)
(declare-fun a14_12_stop () Int)
(declare-fun a14_13_turn_to () Int)
(declare-fun a14_14_stop () Int)
(declare-fun a14_15_round () Int)
(declare-fun a14_16_look_for_door () Int)
(declare-fun a14_17_stop () Int)
(declare-fun a14_18_turn_to () Int)
(declare-fun a14_19_stop () Int)
(declare-fun a14_1_race_end () Int)
(declare-fun a14_20_move () Int)
(declare-fun a14_21_stop () Int)
(declare-fun a14_22_turn_to () Int)
(declare-fun a14_23_stop () Int)
(declare-fun a14_24_after_rounds () Int)
(declare-fun a14_25_look_for_door () Int)
(declare-fun a14_26_stop () Int)
(declare-fun a14_27_race_end () Int)
(declare-fun a14_28_stop () Int)
(declare-fun a14_29_iteration () Int)
(declare-fun a14_2_till () Int)
(declare-fun a14_30_wait () Int)
(declare-fun a14_31_stop () Int)
(declare-fun a14_32_stop () Int)
(declare-fun a14_33_monitor_pick_up () Int)
(declare-fun a14_3_stop () Int)
(declare-fun a14_4_goto_point__3_0__0_0__ () Int)
(declare-fun a14_5_race_end () Int)
(declare-fun a14_6_time_limit_30_ () Int)
(declare-fun a14_7_look_for_door () Int)
(declare-fun a14_8_stop () Int)
(declare-fun a14_9_turn_to () Int)
(declare-fun a15_10_move () Int)
(declare-fun a15_11_turn_to () Int)
(declare-fun a15_12_look_for_door () Int)
(declare-fun a15_13_race_end () Int)
(declare-fun a15_14_stop () Int)
(declare-fun a15_15_iteration () Int)
(declare-fun a15_16_wait () Int)
(declare-fun a15_17_stop () Int)
(declare-fun a15_18_stop () Int)
(declare-fun a15_19_monitor_pick_up () Int)
(declare-fun a15_1_race_end () Int)
(declare-fun a15_2_till () Int)
(declare-fun a15_3_stop () Int)
(declare-fun a15_4_goto_point__3_0__0_0__ () Int)
(declare-fun a15_5_race_end () Int)
(declare-fun a15_6_time_limit_30_ () Int)
(declare-fun a15_7_stop () Int)
(declare-fun a15_8_look_for_door () Int)
(declare-fun a15_9_turn_to () Int)
(declare-fun a1_10_stop () Int)
(declare-fun a1_11_move () Int)
(declare-fun a1_12_stop () Int)
(declare-fun a1_13_turn_to () Int)
(declare-fun a1_14_stop () Int)
(declare-fun a1_15_look_for_door () Int)
(declare-fun a1_16_stop () Int)
(declare-fun a1_17_race_end () Int)
(declare-fun a1_18_stop () Int)
(declare-fun a1_19_iteration () Int)
(declare-fun a1_1_race_end () Int)
(declare-fun a1_20_wait () Int)
(declare-fun a1_21_stop () Int)
(declare-fun a1_22_stop () Int)
(declare-fun a1_23_monitor_pick_up () Int)
(declare-fun a1_2_till () Int)
(declare-fun a1_3_stop () Int)
(declare-fun a1_4_goto_point__3_0__0_0__ () Int)
(declare-fun a1_5_race_end () Int)
(declare-fun a1_6_time_limit_30_ () Int)
(declare-fun a1_7_look_for_door () Int)
(declare-fun a1_8_stop () Int)
(declare-fun a1_9_turn_to () Int)
(declare-fun a2_10_stop () Int)
(declare-fun a2_11_iteration () Int)
(declare-fun a2_12_wait () Int)
(declare-fun a2_13_stop () Int)
(declare-fun a2_14_stop () Int)
(declare-fun a2_15_monitor_pick_up () Int)
(declare-fun a2_1_race_end () Int)
(declare-fun a2_2_till () Int)
(declare-fun a2_3_stop () Int)
(declare-fun a2_4_goto_point__3_0__0_0__ () Int)
(declare-fun a2_5_race_end () Int)
(declare-fun a2_6_time_limit_30_ () Int)
(declare-fun a2_7_stop () Int)
(declare-fun a2_8_look_for_door () Int)
(declare-fun a2_9_race_end () Int)
(declare-fun a3_10_stop () Int)
(declare-fun a3_11_iteration () Int)
(declare-fun a3_12_wait () Int)
(declare-fun a3_13_stop () Int)
(declare-fun a3_14_stop () Int)
(declare-fun a3_15_monitor_pick_up () Int)
(declare-fun a3_1_race_end () Int)
(declare-fun a3_2_till () Int)
(declare-fun a3_3_stop () Int)
(declare-fun a3_4_goto_point__3_0__0_0__ () Int)
(declare-fun a3_5_race_end () Int)
(declare-fun a3_6_time_limit_30_ () Int)
(declare-fun a3_7_look_for_door () Int)
(declare-fun a3_8_stop () Int)
(declare-fun a3_9_race_end () Int)
(declare-fun a4_10_stop () Int)
(declare-fun a4_11_move () Int)
(declare-fun a4_12_stop () Int)
(declare-fun a4_13_turn_to () Int)
(declare-fun a4_14_stop () Int)
(declare-fun a4_15_iteration () Int)
(declare-fun a4_16_look_for_door () Int)
(declare-fun a4_17_stop () Int)
(declare-fun a4_18_turn_to () Int)
(declare-fun a4_19_stop () Int)
(declare-fun a4_1_race_end () Int)
(declare-fun a4_20_move () Int)
(declare-fun a4_21_stop () Int)
(declare-fun a4_22_turn_to () Int)
(declare-fun a4_23_stop () Int)
(declare-fun a4_24_race_end () Int)
(declare-fun a4_25_stop () Int)
(declare-fun a4_26_iteration () Int)
(declare-fun a4_27_wait () Int)
(declare-fun a4_28_stop () Int)
(declare-fun a4_29_stop () Int)
(declare-fun a4_2_till () Int)
(declare-fun a4_30_monitor_pick_up () Int)
(declare-fun a4_3_stop () Int)
(declare-fun a4_4_goto_point__3_0__0_0__ () Int)
(declare-fun a4_5_race_end () Int)
(declare-fun a4_6_time_limit_30_ () Int)
(declare-fun a4_7_look_for_door () Int)
(declare-fun a4_8_stop () Int)
(declare-fun a4_9_turn_to () Int)
(declare-fun a5_10_move () Int)
(declare-fun a5_11_turn_to () Int)
(declare-fun a5_12_round () Int)
(declare-fun a5_13_look_for_door () Int)
(declare-fun a5_14_turn_to () Int)
(declare-fun a5_15_move () Int)
(declare-fun a5_16_turn_to () Int)
(declare-fun a5_17_after_rounds () Int)
(declare-fun a5_18_look_for_door () Int)
(declare-fun a5_19_race_end () Int)
(declare-fun a5_1_race_end () Int)
(declare-fun a5_20_stop () Int)
(declare-fun a5_21_iteration () Int)
(declare-fun a5_22_wait () Int)
(declare-fun a5_23_stop () Int)
(declare-fun a5_24_stop () Int)
(declare-fun a5_25_monitor_pick_up () Int)
(declare-fun a5_2_till () Int)
(declare-fun a5_3_stop () Int)
(declare-fun a5_4_goto_point__3_0__0_0__ () Int)
(declare-fun a5_5_race_end () Int)
(declare-fun a5_6_time_limit_30_ () Int)
(declare-fun a5_7_stop () Int)
(declare-fun a5_8_look_for_door () Int)
(declare-fun a5_9_turn_to () Int)
(declare-fun a6_10_stop () Int)
(declare-fun a6_11_move () Int)
(declare-fun a6_12_stop () Int)
(declare-fun a6_13_turn_to () Int)
(declare-fun a6_14_stop () Int)
(declare-fun a6_15_round () Int)
(declare-fun a6_16_look_for_door () Int)
(declare-fun a6_17_stop () Int)
(declare-fun a6_18_turn_to () Int)
(declare-fun a6_19_stop () Int)
(declare-fun a6_1_race_end () Int)
(declare-fun a6_20_move () Int)
(declare-fun a6_21_stop () Int)
(declare-fun a6_22_turn_to () Int)
(declare-fun a6_23_stop () Int)
(declare-fun a6_24_after_rounds () Int)
(declare-fun a6_25_look_for_door () Int)
(declare-fun a6_26_stop () Int)
(declare-fun a6_27_race_end () Int)
(declare-fun a6_28_stop () Int)
(declare-fun a6_29_iteration () Int)
(declare-fun a6_2_till () Int)
(declare-fun a6_30_wait () Int)
(declare-fun a6_31_stop () Int)
(declare-fun a6_32_stop () Int)
(declare-fun a6_33_monitor_pick_up () Int)
(declare-fun a6_3_stop () Int)
(declare-fun a6_4_goto_point__3_0__0_0__ () Int)
(declare-fun a6_5_race_end () Int)
(declare-fun a6_6_time_limit_30_ () Int)
(declare-fun a6_7_look_for_door () Int)
(declare-fun a6_8_stop () Int)
(declare-fun a6_9_turn_to () Int)
(declare-fun a7_10_move () Int)
(declare-fun a7_11_turn_to () Int)
(declare-fun a7_12_look_for_door () Int)
(declare-fun a7_13_race_end () Int)
(declare-fun a7_14_stop () Int)
(declare-fun a7_15_iteration () Int)
(declare-fun a7_16_wait () Int)
(declare-fun a7_17_stop () Int)
(declare-fun a7_18_stop () Int)
(declare-fun a7_19_monitor_pick_up () Int)
(declare-fun a7_1_race_end () Int)
(declare-fun a7_2_till () Int)
(declare-fun a7_3_stop () Int)
(declare-fun a7_4_goto_point__3_0__0_0__ () Int)
(declare-fun a7_5_race_end () Int)
(declare-fun a7_6_time_limit_30_ () Int)
(declare-fun a7_7_stop () Int)
(declare-fun a7_8_look_for_door () Int)
(declare-fun a7_9_turn_to () Int)
(declare-fun a8_1_race_end () Int)
(declare-fun a8_2_till () Int)
(declare-fun a8_3_goto_point__3_0__0_0__ () Int)
(declare-fun a8_4_stop () Int)
(declare-fun a9_10_stop () Int)
(declare-fun a9_11_move () Int)
(declare-fun a9_12_stop () Int)
(declare-fun a9_13_turn_to () Int)
(declare-fun a9_14_stop () Int)
(declare-fun a9_15_look_for_door () Int)
(declare-fun a9_16_stop () Int)
(declare-fun a9_17_race_end () Int)
(declare-fun a9_18_stop () Int)
(declare-fun a9_19_iteration () Int)
(declare-fun a9_1_race_end () Int)
(declare-fun a9_20_wait () Int)
(declare-fun a9_21_stop () Int)
(declare-fun a9_22_stop () Int)
(declare-fun a9_23_monitor_pick_up () Int)
(declare-fun a9_2_till () Int)
(declare-fun a9_3_stop () Int)
(declare-fun a9_4_goto_point__3_0__0_0__ () Int)
(declare-fun a9_5_race_end () Int)
(declare-fun a9_6_time_limit_30_ () Int)
(declare-fun a9_7_look_for_door () Int)
(declare-fun a9_8_stop () Int)
(declare-fun a9_9_turn_to () Int)

; alternative 0 of 16
;   #1 till (line 96, branch p1.body > p2.0): [0, a0_2_till), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a0_3_goto_point__3_0__0_0__) (active until a0_4_stop), window 1.., claims base.steer+base.throttle
;   the task ends at tick a0_1_race_end
;   no two of its phases claim one actuator
(define-fun alt_0 () Bool
 (and (>= a0_2_till (+ 0 1))
     (>= a0_3_goto_point__3_0__0_0__ (+ 0 1))
     (<= a0_4_stop a0_3_goto_point__3_0__0_0__)
     (<= a0_4_stop a0_1_race_end)
     (or (= a0_4_stop a0_3_goto_point__3_0__0_0__) (= a0_4_stop a0_1_race_end))
     (= a0_1_race_end a0_2_till)
     (>= a0_3_goto_point__3_0__0_0__ a0_1_race_end)))

; alternative 1 of 16 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a1_2_till) (active until a1_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a1_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a1_1_race_end, a1_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a1_1_race_end, a1_7_look_for_door) (active until a1_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a1_7_look_for_door, a1_9_turn_to) (active until a1_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a1_9_turn_to, a1_11_move) (active until a1_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a1_11_move, a1_13_turn_to) (active until a1_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a1_13_turn_to, a1_15_look_for_door) (active until a1_16_stop), window 1..
;   #9 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a1_5_race_end, claims speaker
;   #10 wait (line 140, branch p1.body > p4.0): [a1_19_iteration, a1_20_wait) (active until a1_21_stop), window 500..500
;   #11 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a1_20_wait, claims speaker
;   #12 monitor_pick_up (line 145, branch p1.body > p4.1): [a1_5_race_end, a1_23_monitor_pick_up), window 1..
;   the task ends at tick a1_17_race_end
(define-fun alt_1 () Bool
 (and (>= a1_2_till (+ 0 1))
     (<= a1_3_stop a1_2_till)
     (<= a1_3_stop a1_1_race_end)
     (or (= a1_3_stop a1_2_till) (= a1_3_stop a1_1_race_end))
     (>= a1_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a1_1_race_end a1_4_goto_point__3_0__0_0__)
     (> a1_2_till a1_1_race_end)
     (>= a1_6_time_limit_30_ (+ a1_1_race_end 3000))
     (<= a1_6_time_limit_30_ (+ a1_1_race_end 3000))
     (>= a1_7_look_for_door (+ a1_1_race_end 1))
     (<= a1_8_stop a1_7_look_for_door)
     (<= a1_8_stop a1_5_race_end)
     (or (= a1_8_stop a1_7_look_for_door) (= a1_8_stop a1_5_race_end))
     (>= a1_9_turn_to (+ a1_7_look_for_door 1))
     (<= a1_10_stop a1_9_turn_to)
     (<= a1_10_stop a1_5_race_end)
     (or (= a1_10_stop a1_9_turn_to) (= a1_10_stop a1_5_race_end))
     (>= a1_11_move (+ a1_9_turn_to 1))
     (<= a1_12_stop a1_11_move)
     (<= a1_12_stop a1_5_race_end)
     (or (= a1_12_stop a1_11_move) (= a1_12_stop a1_5_race_end))
     (>= a1_13_turn_to (+ a1_11_move 1))
     (<= a1_14_stop a1_13_turn_to)
     (<= a1_14_stop a1_5_race_end)
     (or (= a1_14_stop a1_13_turn_to) (= a1_14_stop a1_5_race_end))
     (>= a1_15_look_for_door (+ a1_13_turn_to 1))
     (<= a1_16_stop a1_15_look_for_door)
     (<= a1_16_stop a1_5_race_end)
     (or (= a1_16_stop a1_15_look_for_door) (= a1_16_stop a1_5_race_end))
     (= a1_5_race_end a1_6_time_limit_30_)
     (>= a1_15_look_for_door a1_5_race_end)
     (<= a1_18_stop (+ a1_5_race_end 1))
     (<= a1_18_stop (+ a1_17_race_end 1))
     (or (= a1_18_stop (+ a1_5_race_end 1)) (= a1_18_stop (+ a1_17_race_end 1)))
     (>= a1_19_iteration a1_5_race_end)
     (>= a1_20_wait (+ a1_19_iteration 500))
     (<= a1_20_wait (+ a1_19_iteration 500))
     (<= a1_21_stop a1_20_wait)
     (<= a1_21_stop a1_17_race_end)
     (or (= a1_21_stop a1_20_wait) (= a1_21_stop a1_17_race_end))
     (<= a1_22_stop (+ a1_20_wait 1))
     (<= a1_22_stop (+ a1_17_race_end 1))
     (or (= a1_22_stop (+ a1_20_wait 1)) (= a1_22_stop (+ a1_17_race_end 1)))
     (>= a1_23_monitor_pick_up (+ a1_5_race_end 1))
     (= a1_17_race_end a1_23_monitor_pick_up)))

; alternative 2 of 16 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a2_2_till) (active until a2_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a2_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a2_1_race_end, a2_6_time_limit_30_) (active until a2_7_stop), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a2_1_race_end, a2_8_look_for_door), window 1..
;   #5 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a2_5_race_end, claims speaker
;   #6 wait (line 140, branch p1.body > p4.0): [a2_11_iteration, a2_12_wait) (active until a2_13_stop), window 500..500
;   #7 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a2_12_wait, claims speaker
;   #8 monitor_pick_up (line 145, branch p1.body > p4.1): [a2_5_race_end, a2_15_monitor_pick_up), window 1..
;   the task ends at tick a2_9_race_end
(define-fun alt_2 () Bool
 (and (>= a2_2_till (+ 0 1))
     (<= a2_3_stop a2_2_till)
     (<= a2_3_stop a2_1_race_end)
     (or (= a2_3_stop a2_2_till) (= a2_3_stop a2_1_race_end))
     (>= a2_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a2_1_race_end a2_4_goto_point__3_0__0_0__)
     (> a2_2_till a2_1_race_end)
     (>= a2_6_time_limit_30_ (+ a2_1_race_end 3000))
     (<= a2_6_time_limit_30_ (+ a2_1_race_end 3000))
     (<= a2_7_stop a2_6_time_limit_30_)
     (<= a2_7_stop a2_5_race_end)
     (or (= a2_7_stop a2_6_time_limit_30_) (= a2_7_stop a2_5_race_end))
     (>= a2_8_look_for_door (+ a2_1_race_end 1))
     (= a2_5_race_end a2_8_look_for_door)
     (> a2_6_time_limit_30_ a2_5_race_end)
     (<= a2_10_stop (+ a2_5_race_end 1))
     (<= a2_10_stop (+ a2_9_race_end 1))
     (or (= a2_10_stop (+ a2_5_race_end 1)) (= a2_10_stop (+ a2_9_race_end 1)))
     (>= a2_11_iteration a2_5_race_end)
     (>= a2_12_wait (+ a2_11_iteration 500))
     (<= a2_12_wait (+ a2_11_iteration 500))
     (<= a2_13_stop a2_12_wait)
     (<= a2_13_stop a2_9_race_end)
     (or (= a2_13_stop a2_12_wait) (= a2_13_stop a2_9_race_end))
     (<= a2_14_stop (+ a2_12_wait 1))
     (<= a2_14_stop (+ a2_9_race_end 1))
     (or (= a2_14_stop (+ a2_12_wait 1)) (= a2_14_stop (+ a2_9_race_end 1)))
     (>= a2_15_monitor_pick_up (+ a2_5_race_end 1))
     (= a2_9_race_end a2_15_monitor_pick_up)))

; alternative 3 of 16 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a3_2_till) (active until a3_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a3_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a3_1_race_end, a3_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a3_1_race_end, a3_7_look_for_door) (active until a3_8_stop), window 1..
;   #5 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a3_5_race_end, claims speaker
;   #6 wait (line 140, branch p1.body > p4.0): [a3_11_iteration, a3_12_wait) (active until a3_13_stop), window 500..500
;   #7 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a3_12_wait, claims speaker
;   #8 monitor_pick_up (line 145, branch p1.body > p4.1): [a3_5_race_end, a3_15_monitor_pick_up), window 1..
;   the task ends at tick a3_9_race_end
(define-fun alt_3 () Bool
 (and (>= a3_2_till (+ 0 1))
     (<= a3_3_stop a3_2_till)
     (<= a3_3_stop a3_1_race_end)
     (or (= a3_3_stop a3_2_till) (= a3_3_stop a3_1_race_end))
     (>= a3_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a3_1_race_end a3_4_goto_point__3_0__0_0__)
     (> a3_2_till a3_1_race_end)
     (>= a3_6_time_limit_30_ (+ a3_1_race_end 3000))
     (<= a3_6_time_limit_30_ (+ a3_1_race_end 3000))
     (>= a3_7_look_for_door (+ a3_1_race_end 1))
     (<= a3_8_stop a3_7_look_for_door)
     (<= a3_8_stop a3_5_race_end)
     (or (= a3_8_stop a3_7_look_for_door) (= a3_8_stop a3_5_race_end))
     (= a3_5_race_end a3_6_time_limit_30_)
     (>= a3_7_look_for_door a3_5_race_end)
     (<= a3_10_stop (+ a3_5_race_end 1))
     (<= a3_10_stop (+ a3_9_race_end 1))
     (or (= a3_10_stop (+ a3_5_race_end 1)) (= a3_10_stop (+ a3_9_race_end 1)))
     (>= a3_11_iteration a3_5_race_end)
     (>= a3_12_wait (+ a3_11_iteration 500))
     (<= a3_12_wait (+ a3_11_iteration 500))
     (<= a3_13_stop a3_12_wait)
     (<= a3_13_stop a3_9_race_end)
     (or (= a3_13_stop a3_12_wait) (= a3_13_stop a3_9_race_end))
     (<= a3_14_stop (+ a3_12_wait 1))
     (<= a3_14_stop (+ a3_9_race_end 1))
     (or (= a3_14_stop (+ a3_12_wait 1)) (= a3_14_stop (+ a3_9_race_end 1)))
     (>= a3_15_monitor_pick_up (+ a3_5_race_end 1))
     (= a3_9_race_end a3_15_monitor_pick_up)))

; alternative 4 of 16 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a4_2_till) (active until a4_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a4_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a4_1_race_end, a4_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a4_1_race_end, a4_7_look_for_door) (active until a4_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a4_7_look_for_door, a4_9_turn_to) (active until a4_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a4_9_turn_to, a4_11_move) (active until a4_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a4_11_move, a4_13_turn_to) (active until a4_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a4_15_iteration, a4_16_look_for_door) (active until a4_17_stop), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a4_16_look_for_door, a4_18_turn_to) (active until a4_19_stop), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a4_18_turn_to, a4_20_move) (active until a4_21_stop), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a4_20_move, a4_22_turn_to) (active until a4_23_stop), window 1.., claims base.steer+base.throttle
;   #12 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a4_5_race_end, claims speaker
;   #13 wait (line 140, branch p1.body > p4.0): [a4_26_iteration, a4_27_wait) (active until a4_28_stop), window 500..500
;   #14 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a4_27_wait, claims speaker
;   #15 monitor_pick_up (line 145, branch p1.body > p4.1): [a4_5_race_end, a4_30_monitor_pick_up), window 1..
;   the task ends at tick a4_24_race_end
(define-fun alt_4 () Bool
 (and (>= a4_2_till (+ 0 1))
     (<= a4_3_stop a4_2_till)
     (<= a4_3_stop a4_1_race_end)
     (or (= a4_3_stop a4_2_till) (= a4_3_stop a4_1_race_end))
     (>= a4_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a4_1_race_end a4_4_goto_point__3_0__0_0__)
     (> a4_2_till a4_1_race_end)
     (>= a4_6_time_limit_30_ (+ a4_1_race_end 3000))
     (<= a4_6_time_limit_30_ (+ a4_1_race_end 3000))
     (>= a4_7_look_for_door (+ a4_1_race_end 1))
     (<= a4_8_stop a4_7_look_for_door)
     (<= a4_8_stop a4_5_race_end)
     (or (= a4_8_stop a4_7_look_for_door) (= a4_8_stop a4_5_race_end))
     (>= a4_9_turn_to (+ a4_7_look_for_door 1))
     (<= a4_10_stop a4_9_turn_to)
     (<= a4_10_stop a4_5_race_end)
     (or (= a4_10_stop a4_9_turn_to) (= a4_10_stop a4_5_race_end))
     (>= a4_11_move (+ a4_9_turn_to 1))
     (<= a4_12_stop a4_11_move)
     (<= a4_12_stop a4_5_race_end)
     (or (= a4_12_stop a4_11_move) (= a4_12_stop a4_5_race_end))
     (>= a4_13_turn_to (+ a4_11_move 1))
     (<= a4_14_stop a4_13_turn_to)
     (<= a4_14_stop a4_5_race_end)
     (or (= a4_14_stop a4_13_turn_to) (= a4_14_stop a4_5_race_end))
     (>= a4_15_iteration a4_13_turn_to)
     (>= a4_16_look_for_door (+ a4_15_iteration 1))
     (<= a4_17_stop a4_16_look_for_door)
     (<= a4_17_stop a4_5_race_end)
     (or (= a4_17_stop a4_16_look_for_door) (= a4_17_stop a4_5_race_end))
     (>= a4_18_turn_to (+ a4_16_look_for_door 1))
     (<= a4_19_stop a4_18_turn_to)
     (<= a4_19_stop a4_5_race_end)
     (or (= a4_19_stop a4_18_turn_to) (= a4_19_stop a4_5_race_end))
     (>= a4_20_move (+ a4_18_turn_to 1))
     (<= a4_21_stop a4_20_move)
     (<= a4_21_stop a4_5_race_end)
     (or (= a4_21_stop a4_20_move) (= a4_21_stop a4_5_race_end))
     (>= a4_22_turn_to (+ a4_20_move 1))
     (<= a4_23_stop a4_22_turn_to)
     (<= a4_23_stop a4_5_race_end)
     (or (= a4_23_stop a4_22_turn_to) (= a4_23_stop a4_5_race_end))
     (= a4_5_race_end a4_6_time_limit_30_)
     (<= a4_25_stop (+ a4_5_race_end 1))
     (<= a4_25_stop (+ a4_24_race_end 1))
     (or (= a4_25_stop (+ a4_5_race_end 1)) (= a4_25_stop (+ a4_24_race_end 1)))
     (>= a4_26_iteration a4_5_race_end)
     (>= a4_27_wait (+ a4_26_iteration 500))
     (<= a4_27_wait (+ a4_26_iteration 500))
     (<= a4_28_stop a4_27_wait)
     (<= a4_28_stop a4_24_race_end)
     (or (= a4_28_stop a4_27_wait) (= a4_28_stop a4_24_race_end))
     (<= a4_29_stop (+ a4_27_wait 1))
     (<= a4_29_stop (+ a4_24_race_end 1))
     (or (= a4_29_stop (+ a4_27_wait 1)) (= a4_29_stop (+ a4_24_race_end 1)))
     (>= a4_30_monitor_pick_up (+ a4_5_race_end 1))
     (= a4_24_race_end a4_30_monitor_pick_up)))

; alternative 5 of 16 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a5_2_till) (active until a5_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a5_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a5_1_race_end, a5_6_time_limit_30_) (active until a5_7_stop), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a5_1_race_end, a5_8_look_for_door), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a5_8_look_for_door, a5_9_turn_to), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a5_9_turn_to, a5_10_move), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a5_10_move, a5_11_turn_to), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a5_12_round, a5_13_look_for_door), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a5_13_look_for_door, a5_14_turn_to), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a5_14_turn_to, a5_15_move), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a5_15_move, a5_16_turn_to), window 1.., claims base.steer+base.throttle
;   #12 look_for_door (line 107, branch p1.body > p3.1): [a5_17_after_rounds, a5_18_look_for_door), window 1..
;   #13 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a5_5_race_end, claims speaker
;   #14 wait (line 140, branch p1.body > p4.0): [a5_21_iteration, a5_22_wait) (active until a5_23_stop), window 500..500
;   #15 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a5_22_wait, claims speaker
;   #16 monitor_pick_up (line 145, branch p1.body > p4.1): [a5_5_race_end, a5_25_monitor_pick_up), window 1..
;   the task ends at tick a5_19_race_end
(define-fun alt_5 () Bool
 (and (>= a5_2_till (+ 0 1))
     (<= a5_3_stop a5_2_till)
     (<= a5_3_stop a5_1_race_end)
     (or (= a5_3_stop a5_2_till) (= a5_3_stop a5_1_race_end))
     (>= a5_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a5_1_race_end a5_4_goto_point__3_0__0_0__)
     (> a5_2_till a5_1_race_end)
     (>= a5_6_time_limit_30_ (+ a5_1_race_end 3000))
     (<= a5_6_time_limit_30_ (+ a5_1_race_end 3000))
     (<= a5_7_stop a5_6_time_limit_30_)
     (<= a5_7_stop a5_5_race_end)
     (or (= a5_7_stop a5_6_time_limit_30_) (= a5_7_stop a5_5_race_end))
     (>= a5_8_look_for_door (+ a5_1_race_end 1))
     (>= a5_9_turn_to (+ a5_8_look_for_door 1))
     (>= a5_10_move (+ a5_9_turn_to 1))
     (>= a5_11_turn_to (+ a5_10_move 1))
     (>= a5_12_round a5_11_turn_to)
     (>= a5_13_look_for_door (+ a5_12_round 1))
     (>= a5_14_turn_to (+ a5_13_look_for_door 1))
     (>= a5_15_move (+ a5_14_turn_to 1))
     (>= a5_16_turn_to (+ a5_15_move 1))
     (>= a5_17_after_rounds a5_16_turn_to)
     (>= a5_18_look_for_door (+ a5_17_after_rounds 1))
     (= a5_5_race_end a5_18_look_for_door)
     (> a5_6_time_limit_30_ a5_5_race_end)
     (<= a5_20_stop (+ a5_5_race_end 1))
     (<= a5_20_stop (+ a5_19_race_end 1))
     (or (= a5_20_stop (+ a5_5_race_end 1)) (= a5_20_stop (+ a5_19_race_end 1)))
     (>= a5_21_iteration a5_5_race_end)
     (>= a5_22_wait (+ a5_21_iteration 500))
     (<= a5_22_wait (+ a5_21_iteration 500))
     (<= a5_23_stop a5_22_wait)
     (<= a5_23_stop a5_19_race_end)
     (or (= a5_23_stop a5_22_wait) (= a5_23_stop a5_19_race_end))
     (<= a5_24_stop (+ a5_22_wait 1))
     (<= a5_24_stop (+ a5_19_race_end 1))
     (or (= a5_24_stop (+ a5_22_wait 1)) (= a5_24_stop (+ a5_19_race_end 1)))
     (>= a5_25_monitor_pick_up (+ a5_5_race_end 1))
     (= a5_19_race_end a5_25_monitor_pick_up)))

; alternative 6 of 16 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a6_2_till) (active until a6_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a6_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a6_1_race_end, a6_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a6_1_race_end, a6_7_look_for_door) (active until a6_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a6_7_look_for_door, a6_9_turn_to) (active until a6_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a6_9_turn_to, a6_11_move) (active until a6_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a6_11_move, a6_13_turn_to) (active until a6_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a6_15_round, a6_16_look_for_door) (active until a6_17_stop), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a6_16_look_for_door, a6_18_turn_to) (active until a6_19_stop), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a6_18_turn_to, a6_20_move) (active until a6_21_stop), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a6_20_move, a6_22_turn_to) (active until a6_23_stop), window 1.., claims base.steer+base.throttle
;   #12 look_for_door (line 107, branch p1.body > p3.1): [a6_24_after_rounds, a6_25_look_for_door) (active until a6_26_stop), window 1..
;   #13 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a6_5_race_end, claims speaker
;   #14 wait (line 140, branch p1.body > p4.0): [a6_29_iteration, a6_30_wait) (active until a6_31_stop), window 500..500
;   #15 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a6_30_wait, claims speaker
;   #16 monitor_pick_up (line 145, branch p1.body > p4.1): [a6_5_race_end, a6_33_monitor_pick_up), window 1..
;   the task ends at tick a6_27_race_end
(define-fun alt_6 () Bool
 (and (>= a6_2_till (+ 0 1))
     (<= a6_3_stop a6_2_till)
     (<= a6_3_stop a6_1_race_end)
     (or (= a6_3_stop a6_2_till) (= a6_3_stop a6_1_race_end))
     (>= a6_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a6_1_race_end a6_4_goto_point__3_0__0_0__)
     (> a6_2_till a6_1_race_end)
     (>= a6_6_time_limit_30_ (+ a6_1_race_end 3000))
     (<= a6_6_time_limit_30_ (+ a6_1_race_end 3000))
     (>= a6_7_look_for_door (+ a6_1_race_end 1))
     (<= a6_8_stop a6_7_look_for_door)
     (<= a6_8_stop a6_5_race_end)
     (or (= a6_8_stop a6_7_look_for_door) (= a6_8_stop a6_5_race_end))
     (>= a6_9_turn_to (+ a6_7_look_for_door 1))
     (<= a6_10_stop a6_9_turn_to)
     (<= a6_10_stop a6_5_race_end)
     (or (= a6_10_stop a6_9_turn_to) (= a6_10_stop a6_5_race_end))
     (>= a6_11_move (+ a6_9_turn_to 1))
     (<= a6_12_stop a6_11_move)
     (<= a6_12_stop a6_5_race_end)
     (or (= a6_12_stop a6_11_move) (= a6_12_stop a6_5_race_end))
     (>= a6_13_turn_to (+ a6_11_move 1))
     (<= a6_14_stop a6_13_turn_to)
     (<= a6_14_stop a6_5_race_end)
     (or (= a6_14_stop a6_13_turn_to) (= a6_14_stop a6_5_race_end))
     (>= a6_15_round a6_13_turn_to)
     (>= a6_16_look_for_door (+ a6_15_round 1))
     (<= a6_17_stop a6_16_look_for_door)
     (<= a6_17_stop a6_5_race_end)
     (or (= a6_17_stop a6_16_look_for_door) (= a6_17_stop a6_5_race_end))
     (>= a6_18_turn_to (+ a6_16_look_for_door 1))
     (<= a6_19_stop a6_18_turn_to)
     (<= a6_19_stop a6_5_race_end)
     (or (= a6_19_stop a6_18_turn_to) (= a6_19_stop a6_5_race_end))
     (>= a6_20_move (+ a6_18_turn_to 1))
     (<= a6_21_stop a6_20_move)
     (<= a6_21_stop a6_5_race_end)
     (or (= a6_21_stop a6_20_move) (= a6_21_stop a6_5_race_end))
     (>= a6_22_turn_to (+ a6_20_move 1))
     (<= a6_23_stop a6_22_turn_to)
     (<= a6_23_stop a6_5_race_end)
     (or (= a6_23_stop a6_22_turn_to) (= a6_23_stop a6_5_race_end))
     (>= a6_24_after_rounds a6_22_turn_to)
     (>= a6_25_look_for_door (+ a6_24_after_rounds 1))
     (<= a6_26_stop a6_25_look_for_door)
     (<= a6_26_stop a6_5_race_end)
     (or (= a6_26_stop a6_25_look_for_door) (= a6_26_stop a6_5_race_end))
     (= a6_5_race_end a6_6_time_limit_30_)
     (>= a6_25_look_for_door a6_5_race_end)
     (<= a6_28_stop (+ a6_5_race_end 1))
     (<= a6_28_stop (+ a6_27_race_end 1))
     (or (= a6_28_stop (+ a6_5_race_end 1)) (= a6_28_stop (+ a6_27_race_end 1)))
     (>= a6_29_iteration a6_5_race_end)
     (>= a6_30_wait (+ a6_29_iteration 500))
     (<= a6_30_wait (+ a6_29_iteration 500))
     (<= a6_31_stop a6_30_wait)
     (<= a6_31_stop a6_27_race_end)
     (or (= a6_31_stop a6_30_wait) (= a6_31_stop a6_27_race_end))
     (<= a6_32_stop (+ a6_30_wait 1))
     (<= a6_32_stop (+ a6_27_race_end 1))
     (or (= a6_32_stop (+ a6_30_wait 1)) (= a6_32_stop (+ a6_27_race_end 1)))
     (>= a6_33_monitor_pick_up (+ a6_5_race_end 1))
     (= a6_27_race_end a6_33_monitor_pick_up)))

; alternative 7 of 16 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a7_2_till) (active until a7_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a7_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a7_1_race_end, a7_6_time_limit_30_) (active until a7_7_stop), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a7_1_race_end, a7_8_look_for_door), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a7_8_look_for_door, a7_9_turn_to), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a7_9_turn_to, a7_10_move), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a7_10_move, a7_11_turn_to), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a7_11_turn_to, a7_12_look_for_door), window 1..
;   #9 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a7_5_race_end, claims speaker
;   #10 wait (line 140, branch p1.body > p4.0): [a7_15_iteration, a7_16_wait) (active until a7_17_stop), window 500..500
;   #11 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a7_16_wait, claims speaker
;   #12 monitor_pick_up (line 145, branch p1.body > p4.1): [a7_5_race_end, a7_19_monitor_pick_up), window 1..
;   the task ends at tick a7_13_race_end
(define-fun alt_7 () Bool
 (and (>= a7_2_till (+ 0 1))
     (<= a7_3_stop a7_2_till)
     (<= a7_3_stop a7_1_race_end)
     (or (= a7_3_stop a7_2_till) (= a7_3_stop a7_1_race_end))
     (>= a7_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a7_1_race_end a7_4_goto_point__3_0__0_0__)
     (> a7_2_till a7_1_race_end)
     (>= a7_6_time_limit_30_ (+ a7_1_race_end 3000))
     (<= a7_6_time_limit_30_ (+ a7_1_race_end 3000))
     (<= a7_7_stop a7_6_time_limit_30_)
     (<= a7_7_stop a7_5_race_end)
     (or (= a7_7_stop a7_6_time_limit_30_) (= a7_7_stop a7_5_race_end))
     (>= a7_8_look_for_door (+ a7_1_race_end 1))
     (>= a7_9_turn_to (+ a7_8_look_for_door 1))
     (>= a7_10_move (+ a7_9_turn_to 1))
     (>= a7_11_turn_to (+ a7_10_move 1))
     (>= a7_12_look_for_door (+ a7_11_turn_to 1))
     (= a7_5_race_end a7_12_look_for_door)
     (> a7_6_time_limit_30_ a7_5_race_end)
     (<= a7_14_stop (+ a7_5_race_end 1))
     (<= a7_14_stop (+ a7_13_race_end 1))
     (or (= a7_14_stop (+ a7_5_race_end 1)) (= a7_14_stop (+ a7_13_race_end 1)))
     (>= a7_15_iteration a7_5_race_end)
     (>= a7_16_wait (+ a7_15_iteration 500))
     (<= a7_16_wait (+ a7_15_iteration 500))
     (<= a7_17_stop a7_16_wait)
     (<= a7_17_stop a7_13_race_end)
     (or (= a7_17_stop a7_16_wait) (= a7_17_stop a7_13_race_end))
     (<= a7_18_stop (+ a7_16_wait 1))
     (<= a7_18_stop (+ a7_13_race_end 1))
     (or (= a7_18_stop (+ a7_16_wait 1)) (= a7_18_stop (+ a7_13_race_end 1)))
     (>= a7_19_monitor_pick_up (+ a7_5_race_end 1))
     (= a7_13_race_end a7_19_monitor_pick_up)))

; alternative 8 of 16
;   #1 till (line 96, branch p1.body > p2.0): [0, a8_2_till), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a8_3_goto_point__3_0__0_0__) (active until a8_4_stop), window 1.., claims base.steer+base.throttle
;   the task ends at tick a8_1_race_end
;   no two of its phases claim one actuator
(define-fun alt_8 () Bool
 (and (>= a8_2_till (+ 0 1))
     (>= a8_3_goto_point__3_0__0_0__ (+ 0 1))
     (<= a8_4_stop a8_3_goto_point__3_0__0_0__)
     (<= a8_4_stop a8_1_race_end)
     (or (= a8_4_stop a8_3_goto_point__3_0__0_0__) (= a8_4_stop a8_1_race_end))
     (= a8_1_race_end a8_2_till)
     (>= a8_3_goto_point__3_0__0_0__ a8_1_race_end)))

; alternative 9 of 16 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a9_2_till) (active until a9_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a9_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a9_1_race_end, a9_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a9_1_race_end, a9_7_look_for_door) (active until a9_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a9_7_look_for_door, a9_9_turn_to) (active until a9_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a9_9_turn_to, a9_11_move) (active until a9_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a9_11_move, a9_13_turn_to) (active until a9_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a9_13_turn_to, a9_15_look_for_door) (active until a9_16_stop), window 1..
;   #9 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a9_5_race_end, claims speaker
;   #10 wait (line 140, branch p1.body > p4.0): [a9_19_iteration, a9_20_wait) (active until a9_21_stop), window 500..500
;   #11 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a9_20_wait, claims speaker
;   #12 monitor_pick_up (line 145, branch p1.body > p4.1): [a9_5_race_end, a9_23_monitor_pick_up), window 1..
;   the task ends at tick a9_17_race_end
(define-fun alt_9 () Bool
 (and (>= a9_2_till (+ 0 1))
     (<= a9_3_stop a9_2_till)
     (<= a9_3_stop a9_1_race_end)
     (or (= a9_3_stop a9_2_till) (= a9_3_stop a9_1_race_end))
     (>= a9_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a9_1_race_end a9_4_goto_point__3_0__0_0__)
     (> a9_2_till a9_1_race_end)
     (>= a9_6_time_limit_30_ (+ a9_1_race_end 3000))
     (<= a9_6_time_limit_30_ (+ a9_1_race_end 3000))
     (>= a9_7_look_for_door (+ a9_1_race_end 1))
     (<= a9_8_stop a9_7_look_for_door)
     (<= a9_8_stop a9_5_race_end)
     (or (= a9_8_stop a9_7_look_for_door) (= a9_8_stop a9_5_race_end))
     (>= a9_9_turn_to (+ a9_7_look_for_door 1))
     (<= a9_10_stop a9_9_turn_to)
     (<= a9_10_stop a9_5_race_end)
     (or (= a9_10_stop a9_9_turn_to) (= a9_10_stop a9_5_race_end))
     (>= a9_11_move (+ a9_9_turn_to 1))
     (<= a9_12_stop a9_11_move)
     (<= a9_12_stop a9_5_race_end)
     (or (= a9_12_stop a9_11_move) (= a9_12_stop a9_5_race_end))
     (>= a9_13_turn_to (+ a9_11_move 1))
     (<= a9_14_stop a9_13_turn_to)
     (<= a9_14_stop a9_5_race_end)
     (or (= a9_14_stop a9_13_turn_to) (= a9_14_stop a9_5_race_end))
     (>= a9_15_look_for_door (+ a9_13_turn_to 1))
     (<= a9_16_stop a9_15_look_for_door)
     (<= a9_16_stop a9_5_race_end)
     (or (= a9_16_stop a9_15_look_for_door) (= a9_16_stop a9_5_race_end))
     (= a9_5_race_end a9_6_time_limit_30_)
     (>= a9_15_look_for_door a9_5_race_end)
     (<= a9_18_stop (+ a9_5_race_end 1))
     (<= a9_18_stop (+ a9_17_race_end 1))
     (or (= a9_18_stop (+ a9_5_race_end 1)) (= a9_18_stop (+ a9_17_race_end 1)))
     (>= a9_19_iteration a9_5_race_end)
     (>= a9_20_wait (+ a9_19_iteration 500))
     (<= a9_20_wait (+ a9_19_iteration 500))
     (<= a9_21_stop a9_20_wait)
     (<= a9_21_stop a9_17_race_end)
     (or (= a9_21_stop a9_20_wait) (= a9_21_stop a9_17_race_end))
     (<= a9_22_stop (+ a9_20_wait 1))
     (<= a9_22_stop (+ a9_17_race_end 1))
     (or (= a9_22_stop (+ a9_20_wait 1)) (= a9_22_stop (+ a9_17_race_end 1)))
     (>= a9_23_monitor_pick_up (+ a9_5_race_end 1))
     (= a9_17_race_end a9_23_monitor_pick_up)))

; alternative 10 of 16 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a10_2_till) (active until a10_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a10_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a10_1_race_end, a10_6_time_limit_30_) (active until a10_7_stop), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a10_1_race_end, a10_8_look_for_door), window 1..
;   #5 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a10_5_race_end, claims speaker
;   #6 wait (line 140, branch p1.body > p4.0): [a10_11_iteration, a10_12_wait) (active until a10_13_stop), window 500..500
;   #7 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a10_12_wait, claims speaker
;   #8 monitor_pick_up (line 145, branch p1.body > p4.1): [a10_5_race_end, a10_15_monitor_pick_up), window 1..
;   the task ends at tick a10_9_race_end
(define-fun alt_10 () Bool
 (and (>= a10_2_till (+ 0 1))
     (<= a10_3_stop a10_2_till)
     (<= a10_3_stop a10_1_race_end)
     (or (= a10_3_stop a10_2_till) (= a10_3_stop a10_1_race_end))
     (>= a10_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a10_1_race_end a10_4_goto_point__3_0__0_0__)
     (> a10_2_till a10_1_race_end)
     (>= a10_6_time_limit_30_ (+ a10_1_race_end 3000))
     (<= a10_6_time_limit_30_ (+ a10_1_race_end 3000))
     (<= a10_7_stop a10_6_time_limit_30_)
     (<= a10_7_stop a10_5_race_end)
     (or (= a10_7_stop a10_6_time_limit_30_) (= a10_7_stop a10_5_race_end))
     (>= a10_8_look_for_door (+ a10_1_race_end 1))
     (= a10_5_race_end a10_8_look_for_door)
     (> a10_6_time_limit_30_ a10_5_race_end)
     (<= a10_10_stop (+ a10_5_race_end 1))
     (<= a10_10_stop (+ a10_9_race_end 1))
     (or (= a10_10_stop (+ a10_5_race_end 1))
         (= a10_10_stop (+ a10_9_race_end 1)))
     (>= a10_11_iteration a10_5_race_end)
     (>= a10_12_wait (+ a10_11_iteration 500))
     (<= a10_12_wait (+ a10_11_iteration 500))
     (<= a10_13_stop a10_12_wait)
     (<= a10_13_stop a10_9_race_end)
     (or (= a10_13_stop a10_12_wait) (= a10_13_stop a10_9_race_end))
     (<= a10_14_stop (+ a10_12_wait 1))
     (<= a10_14_stop (+ a10_9_race_end 1))
     (or (= a10_14_stop (+ a10_12_wait 1)) (= a10_14_stop (+ a10_9_race_end 1)))
     (>= a10_15_monitor_pick_up (+ a10_5_race_end 1))
     (= a10_9_race_end a10_15_monitor_pick_up)))

; alternative 11 of 16 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a11_2_till) (active until a11_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a11_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a11_1_race_end, a11_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a11_1_race_end, a11_7_look_for_door) (active until a11_8_stop), window 1..
;   #5 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a11_5_race_end, claims speaker
;   #6 wait (line 140, branch p1.body > p4.0): [a11_11_iteration, a11_12_wait) (active until a11_13_stop), window 500..500
;   #7 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a11_12_wait, claims speaker
;   #8 monitor_pick_up (line 145, branch p1.body > p4.1): [a11_5_race_end, a11_15_monitor_pick_up), window 1..
;   the task ends at tick a11_9_race_end
(define-fun alt_11 () Bool
 (and (>= a11_2_till (+ 0 1))
     (<= a11_3_stop a11_2_till)
     (<= a11_3_stop a11_1_race_end)
     (or (= a11_3_stop a11_2_till) (= a11_3_stop a11_1_race_end))
     (>= a11_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a11_1_race_end a11_4_goto_point__3_0__0_0__)
     (> a11_2_till a11_1_race_end)
     (>= a11_6_time_limit_30_ (+ a11_1_race_end 3000))
     (<= a11_6_time_limit_30_ (+ a11_1_race_end 3000))
     (>= a11_7_look_for_door (+ a11_1_race_end 1))
     (<= a11_8_stop a11_7_look_for_door)
     (<= a11_8_stop a11_5_race_end)
     (or (= a11_8_stop a11_7_look_for_door) (= a11_8_stop a11_5_race_end))
     (= a11_5_race_end a11_6_time_limit_30_)
     (>= a11_7_look_for_door a11_5_race_end)
     (<= a11_10_stop (+ a11_5_race_end 1))
     (<= a11_10_stop (+ a11_9_race_end 1))
     (or (= a11_10_stop (+ a11_5_race_end 1))
         (= a11_10_stop (+ a11_9_race_end 1)))
     (>= a11_11_iteration a11_5_race_end)
     (>= a11_12_wait (+ a11_11_iteration 500))
     (<= a11_12_wait (+ a11_11_iteration 500))
     (<= a11_13_stop a11_12_wait)
     (<= a11_13_stop a11_9_race_end)
     (or (= a11_13_stop a11_12_wait) (= a11_13_stop a11_9_race_end))
     (<= a11_14_stop (+ a11_12_wait 1))
     (<= a11_14_stop (+ a11_9_race_end 1))
     (or (= a11_14_stop (+ a11_12_wait 1)) (= a11_14_stop (+ a11_9_race_end 1)))
     (>= a11_15_monitor_pick_up (+ a11_5_race_end 1))
     (= a11_9_race_end a11_15_monitor_pick_up)))

; alternative 12 of 16 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a12_2_till) (active until a12_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a12_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a12_1_race_end, a12_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a12_1_race_end, a12_7_look_for_door) (active until a12_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a12_7_look_for_door, a12_9_turn_to) (active until a12_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a12_9_turn_to, a12_11_move) (active until a12_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a12_11_move, a12_13_turn_to) (active until a12_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a12_15_iteration, a12_16_look_for_door) (active until a12_17_stop), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a12_16_look_for_door, a12_18_turn_to) (active until a12_19_stop), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a12_18_turn_to, a12_20_move) (active until a12_21_stop), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a12_20_move, a12_22_turn_to) (active until a12_23_stop), window 1.., claims base.steer+base.throttle
;   #12 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a12_5_race_end, claims speaker
;   #13 wait (line 140, branch p1.body > p4.0): [a12_26_iteration, a12_27_wait) (active until a12_28_stop), window 500..500
;   #14 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a12_27_wait, claims speaker
;   #15 monitor_pick_up (line 145, branch p1.body > p4.1): [a12_5_race_end, a12_30_monitor_pick_up), window 1..
;   the task ends at tick a12_24_race_end
(define-fun alt_12 () Bool
 (and (>= a12_2_till (+ 0 1))
     (<= a12_3_stop a12_2_till)
     (<= a12_3_stop a12_1_race_end)
     (or (= a12_3_stop a12_2_till) (= a12_3_stop a12_1_race_end))
     (>= a12_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a12_1_race_end a12_4_goto_point__3_0__0_0__)
     (> a12_2_till a12_1_race_end)
     (>= a12_6_time_limit_30_ (+ a12_1_race_end 3000))
     (<= a12_6_time_limit_30_ (+ a12_1_race_end 3000))
     (>= a12_7_look_for_door (+ a12_1_race_end 1))
     (<= a12_8_stop a12_7_look_for_door)
     (<= a12_8_stop a12_5_race_end)
     (or (= a12_8_stop a12_7_look_for_door) (= a12_8_stop a12_5_race_end))
     (>= a12_9_turn_to (+ a12_7_look_for_door 1))
     (<= a12_10_stop a12_9_turn_to)
     (<= a12_10_stop a12_5_race_end)
     (or (= a12_10_stop a12_9_turn_to) (= a12_10_stop a12_5_race_end))
     (>= a12_11_move (+ a12_9_turn_to 1))
     (<= a12_12_stop a12_11_move)
     (<= a12_12_stop a12_5_race_end)
     (or (= a12_12_stop a12_11_move) (= a12_12_stop a12_5_race_end))
     (>= a12_13_turn_to (+ a12_11_move 1))
     (<= a12_14_stop a12_13_turn_to)
     (<= a12_14_stop a12_5_race_end)
     (or (= a12_14_stop a12_13_turn_to) (= a12_14_stop a12_5_race_end))
     (>= a12_15_iteration a12_13_turn_to)
     (>= a12_16_look_for_door (+ a12_15_iteration 1))
     (<= a12_17_stop a12_16_look_for_door)
     (<= a12_17_stop a12_5_race_end)
     (or (= a12_17_stop a12_16_look_for_door) (= a12_17_stop a12_5_race_end))
     (>= a12_18_turn_to (+ a12_16_look_for_door 1))
     (<= a12_19_stop a12_18_turn_to)
     (<= a12_19_stop a12_5_race_end)
     (or (= a12_19_stop a12_18_turn_to) (= a12_19_stop a12_5_race_end))
     (>= a12_20_move (+ a12_18_turn_to 1))
     (<= a12_21_stop a12_20_move)
     (<= a12_21_stop a12_5_race_end)
     (or (= a12_21_stop a12_20_move) (= a12_21_stop a12_5_race_end))
     (>= a12_22_turn_to (+ a12_20_move 1))
     (<= a12_23_stop a12_22_turn_to)
     (<= a12_23_stop a12_5_race_end)
     (or (= a12_23_stop a12_22_turn_to) (= a12_23_stop a12_5_race_end))
     (= a12_5_race_end a12_6_time_limit_30_)
     (<= a12_25_stop (+ a12_5_race_end 1))
     (<= a12_25_stop (+ a12_24_race_end 1))
     (or (= a12_25_stop (+ a12_5_race_end 1))
         (= a12_25_stop (+ a12_24_race_end 1)))
     (>= a12_26_iteration a12_5_race_end)
     (>= a12_27_wait (+ a12_26_iteration 500))
     (<= a12_27_wait (+ a12_26_iteration 500))
     (<= a12_28_stop a12_27_wait)
     (<= a12_28_stop a12_24_race_end)
     (or (= a12_28_stop a12_27_wait) (= a12_28_stop a12_24_race_end))
     (<= a12_29_stop (+ a12_27_wait 1))
     (<= a12_29_stop (+ a12_24_race_end 1))
     (or (= a12_29_stop (+ a12_27_wait 1))
         (= a12_29_stop (+ a12_24_race_end 1)))
     (>= a12_30_monitor_pick_up (+ a12_5_race_end 1))
     (= a12_24_race_end a12_30_monitor_pick_up)))

; alternative 13 of 16 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a13_2_till) (active until a13_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a13_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a13_1_race_end, a13_6_time_limit_30_) (active until a13_7_stop), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a13_1_race_end, a13_8_look_for_door), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a13_8_look_for_door, a13_9_turn_to), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a13_9_turn_to, a13_10_move), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a13_10_move, a13_11_turn_to), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a13_12_round, a13_13_look_for_door), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a13_13_look_for_door, a13_14_turn_to), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a13_14_turn_to, a13_15_move), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a13_15_move, a13_16_turn_to), window 1.., claims base.steer+base.throttle
;   #12 look_for_door (line 107, branch p1.body > p3.1): [a13_17_after_rounds, a13_18_look_for_door), window 1..
;   #13 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a13_5_race_end, claims speaker
;   #14 wait (line 140, branch p1.body > p4.0): [a13_21_iteration, a13_22_wait) (active until a13_23_stop), window 500..500
;   #15 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a13_22_wait, claims speaker
;   #16 monitor_pick_up (line 145, branch p1.body > p4.1): [a13_5_race_end, a13_25_monitor_pick_up), window 1..
;   the task ends at tick a13_19_race_end
(define-fun alt_13 () Bool
 (and (>= a13_2_till (+ 0 1))
     (<= a13_3_stop a13_2_till)
     (<= a13_3_stop a13_1_race_end)
     (or (= a13_3_stop a13_2_till) (= a13_3_stop a13_1_race_end))
     (>= a13_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a13_1_race_end a13_4_goto_point__3_0__0_0__)
     (> a13_2_till a13_1_race_end)
     (>= a13_6_time_limit_30_ (+ a13_1_race_end 3000))
     (<= a13_6_time_limit_30_ (+ a13_1_race_end 3000))
     (<= a13_7_stop a13_6_time_limit_30_)
     (<= a13_7_stop a13_5_race_end)
     (or (= a13_7_stop a13_6_time_limit_30_) (= a13_7_stop a13_5_race_end))
     (>= a13_8_look_for_door (+ a13_1_race_end 1))
     (>= a13_9_turn_to (+ a13_8_look_for_door 1))
     (>= a13_10_move (+ a13_9_turn_to 1))
     (>= a13_11_turn_to (+ a13_10_move 1))
     (>= a13_12_round a13_11_turn_to)
     (>= a13_13_look_for_door (+ a13_12_round 1))
     (>= a13_14_turn_to (+ a13_13_look_for_door 1))
     (>= a13_15_move (+ a13_14_turn_to 1))
     (>= a13_16_turn_to (+ a13_15_move 1))
     (>= a13_17_after_rounds a13_16_turn_to)
     (>= a13_18_look_for_door (+ a13_17_after_rounds 1))
     (= a13_5_race_end a13_18_look_for_door)
     (> a13_6_time_limit_30_ a13_5_race_end)
     (<= a13_20_stop (+ a13_5_race_end 1))
     (<= a13_20_stop (+ a13_19_race_end 1))
     (or (= a13_20_stop (+ a13_5_race_end 1))
         (= a13_20_stop (+ a13_19_race_end 1)))
     (>= a13_21_iteration a13_5_race_end)
     (>= a13_22_wait (+ a13_21_iteration 500))
     (<= a13_22_wait (+ a13_21_iteration 500))
     (<= a13_23_stop a13_22_wait)
     (<= a13_23_stop a13_19_race_end)
     (or (= a13_23_stop a13_22_wait) (= a13_23_stop a13_19_race_end))
     (<= a13_24_stop (+ a13_22_wait 1))
     (<= a13_24_stop (+ a13_19_race_end 1))
     (or (= a13_24_stop (+ a13_22_wait 1))
         (= a13_24_stop (+ a13_19_race_end 1)))
     (>= a13_25_monitor_pick_up (+ a13_5_race_end 1))
     (= a13_19_race_end a13_25_monitor_pick_up)))

; alternative 14 of 16 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a14_2_till) (active until a14_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a14_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a14_1_race_end, a14_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a14_1_race_end, a14_7_look_for_door) (active until a14_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a14_7_look_for_door, a14_9_turn_to) (active until a14_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a14_9_turn_to, a14_11_move) (active until a14_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a14_11_move, a14_13_turn_to) (active until a14_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a14_15_round, a14_16_look_for_door) (active until a14_17_stop), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a14_16_look_for_door, a14_18_turn_to) (active until a14_19_stop), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a14_18_turn_to, a14_20_move) (active until a14_21_stop), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a14_20_move, a14_22_turn_to) (active until a14_23_stop), window 1.., claims base.steer+base.throttle
;   #12 look_for_door (line 107, branch p1.body > p3.1): [a14_24_after_rounds, a14_25_look_for_door) (active until a14_26_stop), window 1..
;   #13 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a14_5_race_end, claims speaker
;   #14 wait (line 140, branch p1.body > p4.0): [a14_29_iteration, a14_30_wait) (active until a14_31_stop), window 500..500
;   #15 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a14_30_wait, claims speaker
;   #16 monitor_pick_up (line 145, branch p1.body > p4.1): [a14_5_race_end, a14_33_monitor_pick_up), window 1..
;   the task ends at tick a14_27_race_end
(define-fun alt_14 () Bool
 (and (>= a14_2_till (+ 0 1))
     (<= a14_3_stop a14_2_till)
     (<= a14_3_stop a14_1_race_end)
     (or (= a14_3_stop a14_2_till) (= a14_3_stop a14_1_race_end))
     (>= a14_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a14_1_race_end a14_4_goto_point__3_0__0_0__)
     (> a14_2_till a14_1_race_end)
     (>= a14_6_time_limit_30_ (+ a14_1_race_end 3000))
     (<= a14_6_time_limit_30_ (+ a14_1_race_end 3000))
     (>= a14_7_look_for_door (+ a14_1_race_end 1))
     (<= a14_8_stop a14_7_look_for_door)
     (<= a14_8_stop a14_5_race_end)
     (or (= a14_8_stop a14_7_look_for_door) (= a14_8_stop a14_5_race_end))
     (>= a14_9_turn_to (+ a14_7_look_for_door 1))
     (<= a14_10_stop a14_9_turn_to)
     (<= a14_10_stop a14_5_race_end)
     (or (= a14_10_stop a14_9_turn_to) (= a14_10_stop a14_5_race_end))
     (>= a14_11_move (+ a14_9_turn_to 1))
     (<= a14_12_stop a14_11_move)
     (<= a14_12_stop a14_5_race_end)
     (or (= a14_12_stop a14_11_move) (= a14_12_stop a14_5_race_end))
     (>= a14_13_turn_to (+ a14_11_move 1))
     (<= a14_14_stop a14_13_turn_to)
     (<= a14_14_stop a14_5_race_end)
     (or (= a14_14_stop a14_13_turn_to) (= a14_14_stop a14_5_race_end))
     (>= a14_15_round a14_13_turn_to)
     (>= a14_16_look_for_door (+ a14_15_round 1))
     (<= a14_17_stop a14_16_look_for_door)
     (<= a14_17_stop a14_5_race_end)
     (or (= a14_17_stop a14_16_look_for_door) (= a14_17_stop a14_5_race_end))
     (>= a14_18_turn_to (+ a14_16_look_for_door 1))
     (<= a14_19_stop a14_18_turn_to)
     (<= a14_19_stop a14_5_race_end)
     (or (= a14_19_stop a14_18_turn_to) (= a14_19_stop a14_5_race_end))
     (>= a14_20_move (+ a14_18_turn_to 1))
     (<= a14_21_stop a14_20_move)
     (<= a14_21_stop a14_5_race_end)
     (or (= a14_21_stop a14_20_move) (= a14_21_stop a14_5_race_end))
     (>= a14_22_turn_to (+ a14_20_move 1))
     (<= a14_23_stop a14_22_turn_to)
     (<= a14_23_stop a14_5_race_end)
     (or (= a14_23_stop a14_22_turn_to) (= a14_23_stop a14_5_race_end))
     (>= a14_24_after_rounds a14_22_turn_to)
     (>= a14_25_look_for_door (+ a14_24_after_rounds 1))
     (<= a14_26_stop a14_25_look_for_door)
     (<= a14_26_stop a14_5_race_end)
     (or (= a14_26_stop a14_25_look_for_door) (= a14_26_stop a14_5_race_end))
     (= a14_5_race_end a14_6_time_limit_30_)
     (>= a14_25_look_for_door a14_5_race_end)
     (<= a14_28_stop (+ a14_5_race_end 1))
     (<= a14_28_stop (+ a14_27_race_end 1))
     (or (= a14_28_stop (+ a14_5_race_end 1))
         (= a14_28_stop (+ a14_27_race_end 1)))
     (>= a14_29_iteration a14_5_race_end)
     (>= a14_30_wait (+ a14_29_iteration 500))
     (<= a14_30_wait (+ a14_29_iteration 500))
     (<= a14_31_stop a14_30_wait)
     (<= a14_31_stop a14_27_race_end)
     (or (= a14_31_stop a14_30_wait) (= a14_31_stop a14_27_race_end))
     (<= a14_32_stop (+ a14_30_wait 1))
     (<= a14_32_stop (+ a14_27_race_end 1))
     (or (= a14_32_stop (+ a14_30_wait 1))
         (= a14_32_stop (+ a14_27_race_end 1)))
     (>= a14_33_monitor_pick_up (+ a14_5_race_end 1))
     (= a14_27_race_end a14_33_monitor_pick_up)))

; alternative 15 of 16 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a15_2_till) (active until a15_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a15_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a15_1_race_end, a15_6_time_limit_30_) (active until a15_7_stop), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a15_1_race_end, a15_8_look_for_door), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a15_8_look_for_door, a15_9_turn_to), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a15_9_turn_to, a15_10_move), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a15_10_move, a15_11_turn_to), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a15_11_turn_to, a15_12_look_for_door), window 1..
;   #9 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a15_5_race_end, claims speaker
;   #10 wait (line 140, branch p1.body > p4.0): [a15_15_iteration, a15_16_wait) (active until a15_17_stop), window 500..500
;   #11 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a15_16_wait, claims speaker
;   #12 monitor_pick_up (line 145, branch p1.body > p4.1): [a15_5_race_end, a15_19_monitor_pick_up), window 1..
;   the task ends at tick a15_13_race_end
(define-fun alt_15 () Bool
 (and (>= a15_2_till (+ 0 1))
     (<= a15_3_stop a15_2_till)
     (<= a15_3_stop a15_1_race_end)
     (or (= a15_3_stop a15_2_till) (= a15_3_stop a15_1_race_end))
     (>= a15_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a15_1_race_end a15_4_goto_point__3_0__0_0__)
     (> a15_2_till a15_1_race_end)
     (>= a15_6_time_limit_30_ (+ a15_1_race_end 3000))
     (<= a15_6_time_limit_30_ (+ a15_1_race_end 3000))
     (<= a15_7_stop a15_6_time_limit_30_)
     (<= a15_7_stop a15_5_race_end)
     (or (= a15_7_stop a15_6_time_limit_30_) (= a15_7_stop a15_5_race_end))
     (>= a15_8_look_for_door (+ a15_1_race_end 1))
     (>= a15_9_turn_to (+ a15_8_look_for_door 1))
     (>= a15_10_move (+ a15_9_turn_to 1))
     (>= a15_11_turn_to (+ a15_10_move 1))
     (>= a15_12_look_for_door (+ a15_11_turn_to 1))
     (= a15_5_race_end a15_12_look_for_door)
     (> a15_6_time_limit_30_ a15_5_race_end)
     (<= a15_14_stop (+ a15_5_race_end 1))
     (<= a15_14_stop (+ a15_13_race_end 1))
     (or (= a15_14_stop (+ a15_5_race_end 1))
         (= a15_14_stop (+ a15_13_race_end 1)))
     (>= a15_15_iteration a15_5_race_end)
     (>= a15_16_wait (+ a15_15_iteration 500))
     (<= a15_16_wait (+ a15_15_iteration 500))
     (<= a15_17_stop a15_16_wait)
     (<= a15_17_stop a15_13_race_end)
     (or (= a15_17_stop a15_16_wait) (= a15_17_stop a15_13_race_end))
     (<= a15_18_stop (+ a15_16_wait 1))
     (<= a15_18_stop (+ a15_13_race_end 1))
     (or (= a15_18_stop (+ a15_16_wait 1))
         (= a15_18_stop (+ a15_13_race_end 1)))
     (>= a15_19_monitor_pick_up (+ a15_5_race_end 1))
     (= a15_13_race_end a15_19_monitor_pick_up)))

; pairs of alternative 1 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #2-#5 #2-#6 #2-#7 #5-#6 #5-#7 #6-#7 #9-#11
(define-fun alt_1_one_branch () Bool
 false)

; pairs of alternative 2 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #5-#7
(define-fun alt_2_one_branch () Bool
 false)

; pairs of alternative 3 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #5-#7
(define-fun alt_3_one_branch () Bool
 false)

; pairs of alternative 4 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #2-#5 #2-#6 #2-#7 #2-#9 #2-#10 #2-#11 #5-#6 #5-#7 #5-#9
;    #5-#10 #5-#11 #6-#7 #6-#9 #6-#10 #6-#11 #7-#9 #7-#10 #7-#11 #9-#10 #9-#11 #10-#11 #12-#14
(define-fun alt_4_one_branch () Bool
 false)

; pairs of alternative 5 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #2-#5 #2-#6 #2-#7 #2-#9 #2-#10 #2-#11 #5-#6 #5-#7 #5-#9
;    #5-#10 #5-#11 #6-#7 #6-#9 #6-#10 #6-#11 #7-#9 #7-#10 #7-#11 #9-#10 #9-#11 #10-#11 #13-#15
(define-fun alt_5_one_branch () Bool
 false)

; pairs of alternative 6 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #2-#5 #2-#6 #2-#7 #2-#9 #2-#10 #2-#11 #5-#6 #5-#7 #5-#9
;    #5-#10 #5-#11 #6-#7 #6-#9 #6-#10 #6-#11 #7-#9 #7-#10 #7-#11 #9-#10 #9-#11 #10-#11 #13-#15
(define-fun alt_6_one_branch () Bool
 false)

; pairs of alternative 7 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #2-#5 #2-#6 #2-#7 #5-#6 #5-#7 #6-#7 #9-#11
(define-fun alt_7_one_branch () Bool
 false)

; pairs of alternative 9 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #2-#5 #2-#6 #2-#7 #5-#6 #5-#7 #6-#7 #9-#11
(define-fun alt_9_one_branch () Bool
 false)

; pairs of alternative 10 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #5-#7
(define-fun alt_10_one_branch () Bool
 false)

; pairs of alternative 11 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #5-#7
(define-fun alt_11_one_branch () Bool
 false)

; pairs of alternative 12 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #2-#5 #2-#6 #2-#7 #2-#9 #2-#10 #2-#11 #5-#6 #5-#7
;    #5-#9 #5-#10 #5-#11 #6-#7 #6-#9 #6-#10 #6-#11 #7-#9 #7-#10 #7-#11 #9-#10 #9-#11 #10-#11
;    #12-#14
(define-fun alt_12_one_branch () Bool
 false)

; pairs of alternative 13 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #2-#5 #2-#6 #2-#7 #2-#9 #2-#10 #2-#11 #5-#6 #5-#7
;    #5-#9 #5-#10 #5-#11 #6-#7 #6-#9 #6-#10 #6-#11 #7-#9 #7-#10 #7-#11 #9-#10 #9-#11 #10-#11
;    #13-#15
(define-fun alt_13_one_branch () Bool
 false)

; pairs of alternative 14 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #2-#5 #2-#6 #2-#7 #2-#9 #2-#10 #2-#11 #5-#6 #5-#7
;    #5-#9 #5-#10 #5-#11 #6-#7 #6-#9 #6-#10 #6-#11 #7-#9 #7-#10 #7-#11 #9-#10 #9-#11 #10-#11
;    #13-#15
(define-fun alt_14_one_branch () Bool
 false)

; pairs of alternative 15 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #2-#5 #2-#6 #2-#7 #5-#6 #5-#7 #6-#7 #9-#11
(define-fun alt_15_one_branch () Bool
 false)

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (or (and alt_0 false)
    (and alt_1 alt_1_one_branch)
    (and alt_2 alt_2_one_branch)
    (and alt_3 alt_3_one_branch)
    (and alt_4 alt_4_one_branch)
    (and alt_5 alt_5_one_branch)
    (and alt_6 alt_6_one_branch)
    (and alt_7 alt_7_one_branch)
    (and alt_8 false)
    (and alt_9 alt_9_one_branch)
    (and alt_10 alt_10_one_branch)
    (and alt_11 alt_11_one_branch)
    (and alt_12 alt_12_one_branch)
    (and alt_13 alt_13_one_branch)
    (and alt_14 alt_14_one_branch)
    (and alt_15 alt_15_one_branch)))
(assert violation)
(check-sat)
