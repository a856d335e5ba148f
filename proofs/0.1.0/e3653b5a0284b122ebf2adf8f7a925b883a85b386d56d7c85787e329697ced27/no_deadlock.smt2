; deliver_mail: no alternative reaches a wait that can never end (0 candidate wait(s) of 158 over 38 alternative(s)); a receive blocks only if every message on its topic was taken by another
; frob-obligation-1: property 'no deadlock' (deadlock) of deliver_mail (tdl_deliver_mail.py:174)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_race_end () Int)
(declare-fun a0_2_till () Int)
(declare-fun a0_3_goto_point__3_0__0_0__ () Int)
(declare-fun a0_4_stop () Int)
(declare-fun a10_10_move () Int)
(declare-fun a10_11_turn_to () Int)
(declare-fun a10_12_look_for_door () Int)
(declare-fun a10_13_race_end () Int)
(declare-fun a10_14_iteration () Int)
(declare-fun a10_15_stop () Int)
(declare-fun a10_16_wait () Int)
(declare-fun a10_17_stop () Int)
(declare-fun a10_18_monitor_pick_up () Int)
(declare-fun a10_1_race_end () Int)
(declare-fun a10_2_till () Int)
(declare-fun a10_3_stop () Int)
(declare-fun a10_4_goto_point__3_0__0_0__ () Int)
(declare-fun a10_5_race_end () Int)
(declare-fun a10_6_time_limit_30_ () Int)
(declare-fun a10_7_stop () Int)
(declare-fun a10_8_look_for_door () Int)
(declare-fun a10_9_turn_to () Int)
(declare-fun a11_10_stop () Int)
(declare-fun a11_11_move () Int)
(declare-fun a11_12_stop () Int)
(declare-fun a11_13_turn_to () Int)
(declare-fun a11_14_stop () Int)
(declare-fun a11_15_look_for_door () Int)
(declare-fun a11_16_stop () Int)
(declare-fun a11_17_race_end () Int)
(declare-fun a11_18_iteration () Int)
(declare-fun a11_19_stop () Int)
(declare-fun a11_1_race_end () Int)
(declare-fun a11_20_wait () Int)
(declare-fun a11_21_stop () Int)
(declare-fun a11_22_monitor_pick_up () Int)
(declare-fun a11_2_till () Int)
(declare-fun a11_3_stop () Int)
(declare-fun a11_4_goto_point__3_0__0_0__ () Int)
(declare-fun a11_5_race_end () Int)
(declare-fun a11_6_time_limit_30_ () Int)
(declare-fun a11_7_look_for_door () Int)
(declare-fun a11_8_stop () Int)
(declare-fun a11_9_turn_to () Int)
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
(declare-fun a12_25_iteration () Int)
(declare-fun a12_26_stop () Int)
(declare-fun a12_27_wait () Int)
(declare-fun a12_28_stop () Int)
(declare-fun a12_29_monitor_pick_up () Int)
(declare-fun a12_2_till () Int)
(declare-fun a12_3_stop () Int)
(declare-fun a12_4_goto_point__3_0__0_0__ () Int)
(declare-fun a12_5_race_end () Int)
(declare-fun a12_6_time_limit_30_ () Int)
(declare-fun a12_7_look_for_door () Int)
(declare-fun a12_8_stop () Int)
(declare-fun a12_9_turn_to () Int)
(declare-fun a13_10_stop () Int)
(declare-fun a13_11_move () Int)
(declare-fun a13_12_stop () Int)
(declare-fun a13_13_turn_to () Int)
(declare-fun a13_14_stop () Int)
(declare-fun a13_15_iteration () Int)
(declare-fun a13_16_look_for_door () Int)
(declare-fun a13_17_stop () Int)
(declare-fun a13_18_turn_to () Int)
(declare-fun a13_19_stop () Int)
(declare-fun a13_1_race_end () Int)
(declare-fun a13_20_move () Int)
(declare-fun a13_21_stop () Int)
(declare-fun a13_22_turn_to () Int)
(declare-fun a13_23_stop () Int)
(declare-fun a13_24_race_end () Int)
(declare-fun a13_25_iteration () Int)
(declare-fun a13_26_stop () Int)
(declare-fun a13_27_wait () Int)
(declare-fun a13_28_stop () Int)
(declare-fun a13_29_monitor_pick_up () Int)
(declare-fun a13_2_till () Int)
(declare-fun a13_3_stop () Int)
(declare-fun a13_4_goto_point__3_0__0_0__ () Int)
(declare-fun a13_5_race_end () Int)
(declare-fun a13_6_time_limit_30_ () Int)
(declare-fun a13_7_look_for_door () Int)
(declare-fun a13_8_stop () Int)
(declare-fun a13_9_turn_to () Int)
(declare-fun a14_10_move () Int)
(declare-fun a14_11_turn_to () Int)
(declare-fun a14_12_round () Int)
(declare-fun a14_13_look_for_door () Int)
(declare-fun a14_14_turn_to () Int)
(declare-fun a14_15_move () Int)
(declare-fun a14_16_turn_to () Int)
(declare-fun a14_17_after_rounds () Int)
(declare-fun a14_18_look_for_door () Int)
(declare-fun a14_19_race_end () Int)
(declare-fun a14_1_race_end () Int)
(declare-fun a14_20_iteration () Int)
(declare-fun a14_21_stop () Int)
(declare-fun a14_22_wait () Int)
(declare-fun a14_23_stop () Int)
(declare-fun a14_24_monitor_pick_up () Int)
(declare-fun a14_2_till () Int)
(declare-fun a14_3_stop () Int)
(declare-fun a14_4_goto_point__3_0__0_0__ () Int)
(declare-fun a14_5_race_end () Int)
(declare-fun a14_6_time_limit_30_ () Int)
(declare-fun a14_7_stop () Int)
(declare-fun a14_8_look_for_door () Int)
(declare-fun a14_9_turn_to () Int)
(declare-fun a15_10_stop () Int)
(declare-fun a15_11_move () Int)
(declare-fun a15_12_stop () Int)
(declare-fun a15_13_turn_to () Int)
(declare-fun a15_14_stop () Int)
(declare-fun a15_15_round () Int)
(declare-fun a15_16_look_for_door () Int)
(declare-fun a15_17_stop () Int)
(declare-fun a15_18_turn_to () Int)
(declare-fun a15_19_stop () Int)
(declare-fun a15_1_race_end () Int)
(declare-fun a15_20_move () Int)
(declare-fun a15_21_stop () Int)
(declare-fun a15_22_turn_to () Int)
(declare-fun a15_23_stop () Int)
(declare-fun a15_24_after_rounds () Int)
(declare-fun a15_25_look_for_door () Int)
(declare-fun a15_26_stop () Int)
(declare-fun a15_27_race_end () Int)
(declare-fun a15_28_iteration () Int)
(declare-fun a15_29_stop () Int)
(declare-fun a15_2_till () Int)
(declare-fun a15_30_wait () Int)
(declare-fun a15_31_stop () Int)
(declare-fun a15_32_monitor_pick_up () Int)
(declare-fun a15_3_stop () Int)
(declare-fun a15_4_goto_point__3_0__0_0__ () Int)
(declare-fun a15_5_race_end () Int)
(declare-fun a15_6_time_limit_30_ () Int)
(declare-fun a15_7_look_for_door () Int)
(declare-fun a15_8_stop () Int)
(declare-fun a15_9_turn_to () Int)
(declare-fun a16_10_move () Int)
(declare-fun a16_11_turn_to () Int)
(declare-fun a16_12_round () Int)
(declare-fun a16_13_look_for_door () Int)
(declare-fun a16_14_turn_to () Int)
(declare-fun a16_15_move () Int)
(declare-fun a16_16_turn_to () Int)
(declare-fun a16_17_after_rounds () Int)
(declare-fun a16_18_look_for_door () Int)
(declare-fun a16_19_race_end () Int)
(declare-fun a16_1_race_end () Int)
(declare-fun a16_20_iteration () Int)
(declare-fun a16_21_stop () Int)
(declare-fun a16_22_wait () Int)
(declare-fun a16_23_stop () Int)
(declare-fun a16_24_monitor_pick_up () Int)
(declare-fun a16_2_till () Int)
(declare-fun a16_3_stop () Int)
(declare-fun a16_4_goto_point__3_0__0_0__ () Int)
(declare-fun a16_5_race_end () Int)
(declare-fun a16_6_time_limit_30_ () Int)
(declare-fun a16_7_stop () Int)
(declare-fun a16_8_look_for_door () Int)
(declare-fun a16_9_turn_to () Int)
(declare-fun a17_10_stop () Int)
(declare-fun a17_11_move () Int)
(declare-fun a17_12_stop () Int)
(declare-fun a17_13_turn_to () Int)
(declare-fun a17_14_stop () Int)
(declare-fun a17_15_round () Int)
(declare-fun a17_16_look_for_door () Int)
(declare-fun a17_17_stop () Int)
(declare-fun a17_18_turn_to () Int)
(declare-fun a17_19_stop () Int)
(declare-fun a17_1_race_end () Int)
(declare-fun a17_20_move () Int)
(declare-fun a17_21_stop () Int)
(declare-fun a17_22_turn_to () Int)
(declare-fun a17_23_stop () Int)
(declare-fun a17_24_after_rounds () Int)
(declare-fun a17_25_look_for_door () Int)
(declare-fun a17_26_stop () Int)
(declare-fun a17_27_race_end () Int)
(declare-fun a17_28_iteration () Int)
(declare-fun a17_29_stop () Int)
(declare-fun a17_2_till () Int)
(declare-fun a17_30_wait () Int)
(declare-fun a17_31_stop () Int)
(declare-fun a17_32_monitor_pick_up () Int)
(declare-fun a17_3_stop () Int)
(declare-fun a17_4_goto_point__3_0__0_0__ () Int)
(declare-fun a17_5_race_end () Int)
(declare-fun a17_6_time_limit_30_ () Int)
(declare-fun a17_7_look_for_door () Int)
(declare-fun a17_8_stop () Int)
(declare-fun a17_9_turn_to () Int)
(declare-fun a18_10_move () Int)
(declare-fun a18_11_turn_to () Int)
(declare-fun a18_12_look_for_door () Int)
(declare-fun a18_13_race_end () Int)
(declare-fun a18_14_iteration () Int)
(declare-fun a18_15_stop () Int)
(declare-fun a18_16_wait () Int)
(declare-fun a18_17_stop () Int)
(declare-fun a18_18_monitor_pick_up () Int)
(declare-fun a18_1_race_end () Int)
(declare-fun a18_2_till () Int)
(declare-fun a18_3_stop () Int)
(declare-fun a18_4_goto_point__3_0__0_0__ () Int)
(declare-fun a18_5_race_end () Int)
(declare-fun a18_6_time_limit_30_ () Int)
(declare-fun a18_7_stop () Int)
(declare-fun a18_8_look_for_door () Int)
(declare-fun a18_9_turn_to () Int)
(declare-fun a19_1_race_end () Int)
(declare-fun a19_2_till () Int)
(declare-fun a19_3_goto_point__3_0__0_0__ () Int)
(declare-fun a19_4_stop () Int)
(declare-fun a1_10_stop () Int)
(declare-fun a1_11_move () Int)
(declare-fun a1_12_stop () Int)
(declare-fun a1_13_turn_to () Int)
(declare-fun a1_14_stop () Int)
(declare-fun a1_15_look_for_door () Int)
(declare-fun a1_16_stop () Int)
(declare-fun a1_17_race_end () Int)
(declare-fun a1_18_iteration () Int)
(declare-fun a1_19_stop () Int)
(declare-fun a1_1_race_end () Int)
(declare-fun a1_20_wait () Int)
(declare-fun a1_21_stop () Int)
(declare-fun a1_22_monitor_pick_up () Int)
(declare-fun a1_2_till () Int)
(declare-fun a1_3_stop () Int)
(declare-fun a1_4_goto_point__3_0__0_0__ () Int)
(declare-fun a1_5_race_end () Int)
(declare-fun a1_6_time_limit_30_ () Int)
(declare-fun a1_7_look_for_door () Int)
(declare-fun a1_8_stop () Int)
(declare-fun a1_9_turn_to () Int)
(declare-fun a20_10_stop () Int)
(declare-fun a20_11_move () Int)
(declare-fun a20_12_stop () Int)
(declare-fun a20_13_turn_to () Int)
(declare-fun a20_14_stop () Int)
(declare-fun a20_15_look_for_door () Int)
(declare-fun a20_16_stop () Int)
(declare-fun a20_17_race_end () Int)
(declare-fun a20_18_iteration () Int)
(declare-fun a20_19_stop () Int)
(declare-fun a20_1_race_end () Int)
(declare-fun a20_20_wait () Int)
(declare-fun a20_21_stop () Int)
(declare-fun a20_22_monitor_pick_up () Int)
(declare-fun a20_2_till () Int)
(declare-fun a20_3_stop () Int)
(declare-fun a20_4_goto_point__3_0__0_0__ () Int)
(declare-fun a20_5_race_end () Int)
(declare-fun a20_6_time_limit_30_ () Int)
(declare-fun a20_7_look_for_door () Int)
(declare-fun a20_8_stop () Int)
(declare-fun a20_9_turn_to () Int)
(declare-fun a21_10_iteration () Int)
(declare-fun a21_11_stop () Int)
(declare-fun a21_12_wait () Int)
(declare-fun a21_13_stop () Int)
(declare-fun a21_14_monitor_pick_up () Int)
(declare-fun a21_1_race_end () Int)
(declare-fun a21_2_till () Int)
(declare-fun a21_3_stop () Int)
(declare-fun a21_4_goto_point__3_0__0_0__ () Int)
(declare-fun a21_5_race_end () Int)
(declare-fun a21_6_time_limit_30_ () Int)
(declare-fun a21_7_stop () Int)
(declare-fun a21_8_look_for_door () Int)
(declare-fun a21_9_race_end () Int)
(declare-fun a22_10_iteration () Int)
(declare-fun a22_11_stop () Int)
(declare-fun a22_12_wait () Int)
(declare-fun a22_13_stop () Int)
(declare-fun a22_14_monitor_pick_up () Int)
(declare-fun a22_1_race_end () Int)
(declare-fun a22_2_till () Int)
(declare-fun a22_3_stop () Int)
(declare-fun a22_4_goto_point__3_0__0_0__ () Int)
(declare-fun a22_5_race_end () Int)
(declare-fun a22_6_time_limit_30_ () Int)
(declare-fun a22_7_look_for_door () Int)
(declare-fun a22_8_stop () Int)
(declare-fun a22_9_race_end () Int)
(declare-fun a23_10_stop () Int)
(declare-fun a23_11_move () Int)
(declare-fun a23_12_stop () Int)
(declare-fun a23_13_turn_to () Int)
(declare-fun a23_14_stop () Int)
(declare-fun a23_15_iteration () Int)
(declare-fun a23_16_look_for_door () Int)
(declare-fun a23_17_stop () Int)
(declare-fun a23_18_turn_to () Int)
(declare-fun a23_19_stop () Int)
(declare-fun a23_1_race_end () Int)
(declare-fun a23_20_move () Int)
(declare-fun a23_21_stop () Int)
(declare-fun a23_22_turn_to () Int)
(declare-fun a23_23_stop () Int)
(declare-fun a23_24_race_end () Int)
(declare-fun a23_25_iteration () Int)
(declare-fun a23_26_stop () Int)
(declare-fun a23_27_wait () Int)
(declare-fun a23_28_stop () Int)
(declare-fun a23_29_monitor_pick_up () Int)
(declare-fun a23_2_till () Int)
(declare-fun a23_3_stop () Int)
(declare-fun a23_4_goto_point__3_0__0_0__ () Int)
(declare-fun a23_5_race_end () Int)
(declare-fun a23_6_time_limit_30_ () Int)
(declare-fun a23_7_look_for_door () Int)
(declare-fun a23_8_stop () Int)
(declare-fun a23_9_turn_to () Int)
(declare-fun a24_10_stop () Int)
(declare-fun a24_11_move () Int)
(declare-fun a24_12_stop () Int)
(declare-fun a24_13_turn_to () Int)
(declare-fun a24_14_stop () Int)
(declare-fun a24_15_iteration () Int)
(declare-fun a24_16_look_for_door () Int)
(declare-fun a24_17_stop () Int)
(declare-fun a24_18_turn_to () Int)
(declare-fun a24_19_stop () Int)
(declare-fun a24_1_race_end () Int)
(declare-fun a24_20_move () Int)
(declare-fun a24_21_stop () Int)
(declare-fun a24_22_turn_to () Int)
(declare-fun a24_23_stop () Int)
(declare-fun a24_24_race_end () Int)
(declare-fun a24_25_iteration () Int)
(declare-fun a24_26_stop () Int)
(declare-fun a24_27_wait () Int)
(declare-fun a24_28_stop () Int)
(declare-fun a24_29_monitor_pick_up () Int)
(declare-fun a24_2_till () Int)
(declare-fun a24_3_stop () Int)
(declare-fun a24_4_goto_point__3_0__0_0__ () Int)
(declare-fun a24_5_race_end () Int)
(declare-fun a24_6_time_limit_30_ () Int)
(declare-fun a24_7_look_for_door () Int)
(declare-fun a24_8_stop () Int)
(declare-fun a24_9_turn_to () Int)
(declare-fun a25_10_move () Int)
(declare-fun a25_11_turn_to () Int)
(declare-fun a25_12_round () Int)
(declare-fun a25_13_look_for_door () Int)
(declare-fun a25_14_turn_to () Int)
(declare-fun a25_15_move () Int)
(declare-fun a25_16_turn_to () Int)
(declare-fun a25_17_after_rounds () Int)
(declare-fun a25_18_look_for_door () Int)
(declare-fun a25_19_race_end () Int)
(declare-fun a25_1_race_end () Int)
(declare-fun a25_20_iteration () Int)
(declare-fun a25_21_stop () Int)
(declare-fun a25_22_wait () Int)
(declare-fun a25_23_stop () Int)
(declare-fun a25_24_monitor_pick_up () Int)
(declare-fun a25_2_till () Int)
(declare-fun a25_3_stop () Int)
(declare-fun a25_4_goto_point__3_0__0_0__ () Int)
(declare-fun a25_5_race_end () Int)
(declare-fun a25_6_time_limit_30_ () Int)
(declare-fun a25_7_stop () Int)
(declare-fun a25_8_look_for_door () Int)
(declare-fun a25_9_turn_to () Int)
(declare-fun a26_10_stop () Int)
(declare-fun a26_11_move () Int)
(declare-fun a26_12_stop () Int)
(declare-fun a26_13_turn_to () Int)
(declare-fun a26_14_stop () Int)
(declare-fun a26_15_round () Int)
(declare-fun a26_16_look_for_door () Int)
(declare-fun a26_17_stop () Int)
(declare-fun a26_18_turn_to () Int)
(declare-fun a26_19_stop () Int)
(declare-fun a26_1_race_end () Int)
(declare-fun a26_20_move () Int)
(declare-fun a26_21_stop () Int)
(declare-fun a26_22_turn_to () Int)
(declare-fun a26_23_stop () Int)
(declare-fun a26_24_after_rounds () Int)
(declare-fun a26_25_look_for_door () Int)
(declare-fun a26_26_stop () Int)
(declare-fun a26_27_race_end () Int)
(declare-fun a26_28_iteration () Int)
(declare-fun a26_29_stop () Int)
(declare-fun a26_2_till () Int)
(declare-fun a26_30_wait () Int)
(declare-fun a26_31_stop () Int)
(declare-fun a26_32_monitor_pick_up () Int)
(declare-fun a26_3_stop () Int)
(declare-fun a26_4_goto_point__3_0__0_0__ () Int)
(declare-fun a26_5_race_end () Int)
(declare-fun a26_6_time_limit_30_ () Int)
(declare-fun a26_7_look_for_door () Int)
(declare-fun a26_8_stop () Int)
(declare-fun a26_9_turn_to () Int)
(declare-fun a27_10_move () Int)
(declare-fun a27_11_turn_to () Int)
(declare-fun a27_12_round () Int)
(declare-fun a27_13_look_for_door () Int)
(declare-fun a27_14_turn_to () Int)
(declare-fun a27_15_move () Int)
(declare-fun a27_16_turn_to () Int)
(declare-fun a27_17_after_rounds () Int)
(declare-fun a27_18_look_for_door () Int)
(declare-fun a27_19_race_end () Int)
(declare-fun a27_1_race_end () Int)
(declare-fun a27_20_iteration () Int)
(declare-fun a27_21_stop () Int)
(declare-fun a27_22_wait () Int)
(declare-fun a27_23_stop () Int)
(declare-fun a27_24_monitor_pick_up () Int)
(declare-fun a27_2_till () Int)
(declare-fun a27_3_stop () Int)
(declare-fun a27_4_goto_point__3_0__0_0__ () Int)
(declare-fun a27_5_race_end () Int)
(declare-fun a27_6_time_limit_30_ () Int)
(declare-fun a27_7_stop () Int)
(declare-fun a27_8_look_for_door () Int)
(declare-fun a27_9_turn_to () Int)
(declare-fun a28_10_stop () Int)
(declare-fun a28_11_move () Int)
(declare-fun a28_12_stop () Int)
(declare-fun a28_13_turn_to () Int)
(declare-fun a28_14_stop () Int)
(declare-fun a28_15_round () Int)
(declare-fun a28_16_look_for_door () Int)
(declare-fun a28_17_stop () Int)
(declare-fun a28_18_turn_to () Int)
(declare-fun a28_19_stop () Int)
(declare-fun a28_1_race_end () Int)
(declare-fun a28_20_move () Int)
(declare-fun a28_21_stop () Int)
(declare-fun a28_22_turn_to () Int)
(declare-fun a28_23_stop () Int)
(declare-fun a28_24_after_rounds () Int)
(declare-fun a28_25_look_for_door () Int)
(declare-fun a28_26_stop () Int)
(declare-fun a28_27_race_end () Int)
(declare-fun a28_28_iteration () Int)
(declare-fun a28_29_stop () Int)
(declare-fun a28_2_till () Int)
(declare-fun a28_30_wait () Int)
(declare-fun a28_31_stop () Int)
(declare-fun a28_32_monitor_pick_up () Int)
(declare-fun a28_3_stop () Int)
(declare-fun a28_4_goto_point__3_0__0_0__ () Int)
(declare-fun a28_5_race_end () Int)
(declare-fun a28_6_time_limit_30_ () Int)
(declare-fun a28_7_look_for_door () Int)
(declare-fun a28_8_stop () Int)
(declare-fun a28_9_turn_to () Int)
(declare-fun a29_10_move () Int)
(declare-fun a29_11_turn_to () Int)
(declare-fun a29_12_look_for_door () Int)
(declare-fun a29_13_race_end () Int)
(declare-fun a29_14_iteration () Int)
(declare-fun a29_15_stop () Int)
(declare-fun a29_16_wait () Int)
(declare-fun a29_17_stop () Int)
(declare-fun a29_18_monitor_pick_up () Int)
(declare-fun a29_1_race_end () Int)
(declare-fun a29_2_till () Int)
(declare-fun a29_3_stop () Int)
(declare-fun a29_4_goto_point__3_0__0_0__ () Int)
(declare-fun a29_5_race_end () Int)
(declare-fun a29_6_time_limit_30_ () Int)
(declare-fun a29_7_stop () Int)
(declare-fun a29_8_look_for_door () Int)
(declare-fun a29_9_turn_to () Int)
(declare-fun a2_10_iteration () Int)
(declare-fun a2_11_stop () Int)
(declare-fun a2_12_wait () Int)
(declare-fun a2_13_stop () Int)
(declare-fun a2_14_monitor_pick_up () Int)
(declare-fun a2_1_race_end () Int)
(declare-fun a2_2_till () Int)
(declare-fun a2_3_stop () Int)
(declare-fun a2_4_goto_point__3_0__0_0__ () Int)
(declare-fun a2_5_race_end () Int)
(declare-fun a2_6_time_limit_30_ () Int)
(declare-fun a2_7_stop () Int)
(declare-fun a2_8_look_for_door () Int)
(declare-fun a2_9_race_end () Int)
(declare-fun a30_10_stop () Int)
(declare-fun a30_11_move () Int)
(declare-fun a30_12_stop () Int)
(declare-fun a30_13_turn_to () Int)
(declare-fun a30_14_stop () Int)
(declare-fun a30_15_look_for_door () Int)
(declare-fun a30_16_stop () Int)
(declare-fun a30_17_race_end () Int)
(declare-fun a30_18_iteration () Int)
(declare-fun a30_19_stop () Int)
(declare-fun a30_1_race_end () Int)
(declare-fun a30_20_wait () Int)
(declare-fun a30_21_stop () Int)
(declare-fun a30_22_monitor_pick_up () Int)
(declare-fun a30_2_till () Int)
(declare-fun a30_3_stop () Int)
(declare-fun a30_4_goto_point__3_0__0_0__ () Int)
(declare-fun a30_5_race_end () Int)
(declare-fun a30_6_time_limit_30_ () Int)
(declare-fun a30_7_look_for_door () Int)
(declare-fun a30_8_stop () Int)
(declare-fun a30_9_turn_to () Int)
(declare-fun a31_10_stop () Int)
(declare-fun a31_11_move () Int)
(declare-fun a31_12_stop () Int)
(declare-fun a31_13_turn_to () Int)
(declare-fun a31_14_stop () Int)
(declare-fun a31_15_iteration () Int)
(declare-fun a31_16_look_for_door () Int)
(declare-fun a31_17_stop () Int)
(declare-fun a31_18_turn_to () Int)
(declare-fun a31_19_stop () Int)
(declare-fun a31_1_race_end () Int)
(declare-fun a31_20_move () Int)
(declare-fun a31_21_stop () Int)
(declare-fun a31_22_turn_to () Int)
(declare-fun a31_23_stop () Int)
(declare-fun a31_24_race_end () Int)
(declare-fun a31_25_iteration () Int)
(declare-fun a31_26_stop () Int)
(declare-fun a31_27_wait () Int)
(declare-fun a31_28_stop () Int)
(declare-fun a31_29_monitor_pick_up () Int)
(declare-fun a31_2_till () Int)
(declare-fun a31_3_stop () Int)
(declare-fun a31_4_goto_point__3_0__0_0__ () Int)
(declare-fun a31_5_race_end () Int)
(declare-fun a31_6_time_limit_30_ () Int)
(declare-fun a31_7_look_for_door () Int)
(declare-fun a31_8_stop () Int)
(declare-fun a31_9_turn_to () Int)
(declare-fun a32_10_stop () Int)
(declare-fun a32_11_move () Int)
(declare-fun a32_12_stop () Int)
(declare-fun a32_13_turn_to () Int)
(declare-fun a32_14_stop () Int)
(declare-fun a32_15_iteration () Int)
(declare-fun a32_16_look_for_door () Int)
(declare-fun a32_17_stop () Int)
(declare-fun a32_18_turn_to () Int)
(declare-fun a32_19_stop () Int)
(declare-fun a32_1_race_end () Int)
(declare-fun a32_20_move () Int)
(declare-fun a32_21_stop () Int)
(declare-fun a32_22_turn_to () Int)
(declare-fun a32_23_stop () Int)
(declare-fun a32_24_race_end () Int)
(declare-fun a32_25_iteration () Int)
(declare-fun a32_26_stop () Int)
(declare-fun a32_27_wait () Int)
(declare-fun a32_28_stop () Int)
(declare-fun a32_29_monitor_pick_up () Int)
(declare-fun a32_2_till () Int)
(declare-fun a32_3_stop () Int)
(declare-fun a32_4_goto_point__3_0__0_0__ () Int)
(declare-fun a32_5_race_end () Int)
(declare-fun a32_6_time_limit_30_ () Int)
(declare-fun a32_7_look_for_door () Int)
(declare-fun a32_8_stop () Int)
(declare-fun a32_9_turn_to () Int)
(declare-fun a33_10_move () Int)
(declare-fun a33_11_turn_to () Int)
(declare-fun a33_12_round () Int)
(declare-fun a33_13_look_for_door () Int)
(declare-fun a33_14_turn_to () Int)
(declare-fun a33_15_move () Int)
(declare-fun a33_16_turn_to () Int)
(declare-fun a33_17_after_rounds () Int)
(declare-fun a33_18_look_for_door () Int)
(declare-fun a33_19_race_end () Int)
(declare-fun a33_1_race_end () Int)
(declare-fun a33_20_iteration () Int)
(declare-fun a33_21_stop () Int)
(declare-fun a33_22_wait () Int)
(declare-fun a33_23_stop () Int)
(declare-fun a33_24_monitor_pick_up () Int)
(declare-fun a33_2_till () Int)
(declare-fun a33_3_stop () Int)
(declare-fun a33_4_goto_point__3_0__0_0__ () Int)
(declare-fun a33_5_race_end () Int)
(declare-fun a33_6_time_limit_30_ () Int)
(declare-fun a33_7_stop () Int)
(declare-fun a33_8_look_for_door () Int)
(declare-fun a33_9_turn_to () Int)
(declare-fun a34_10_stop () Int)
(declare-fun a34_11_move () Int)
(declare-fun a34_12_stop () Int)
(declare-fun a34_13_turn_to () Int)
(declare-fun a34_14_stop () Int)
(declare-fun a34_15_round () Int)
(declare-fun a34_16_look_for_door () Int)
(declare-fun a34_17_stop () Int)
(declare-fun a34_18_turn_to () Int)
(declare-fun a34_19_stop () Int)
(declare-fun a34_1_race_end () Int)
(declare-fun a34_20_move () Int)
(declare-fun a34_21_stop () Int)
(declare-fun a34_22_turn_to () Int)
(declare-fun a34_23_stop () Int)
(declare-fun a34_24_after_rounds () Int)
(declare-fun a34_25_look_for_door () Int)
(declare-fun a34_26_stop () Int)
(declare-fun a34_27_race_end () Int)
(declare-fun a34_28_iteration () Int)
(declare-fun a34_29_stop () Int)
(declare-fun a34_2_till () Int)
(declare-fun a34_30_wait () Int)
(declare-fun a34_31_stop () Int)
(declare-fun a34_32_monitor_pick_up () Int)
(declare-fun a34_3_stop () Int)
(declare-fun a34_4_goto_point__3_0__0_0__ () Int)
(declare-fun a34_5_race_end () Int)
(declare-fun a34_6_time_limit_30_ () Int)
(declare-fun a34_7_look_for_door () Int)
(declare-fun a34_8_stop () Int)
(declare-fun a34_9_turn_to () Int)
(declare-fun a35_10_move () Int)
(declare-fun a35_11_turn_to () Int)
(declare-fun a35_12_round () Int)
(declare-fun a35_13_look_for_door () Int)
(declare-fun a35_14_turn_to () Int)
(declare-fun a35_15_move () Int)
(declare-fun a35_16_turn_to () Int)
(declare-fun a35_17_after_rounds () Int)
(declare-fun a35_18_look_for_door () Int)
(declare-fun a35_19_race_end () Int)
(declare-fun a35_1_race_end () Int)
(declare-fun a35_20_iteration () Int)
(declare-fun a35_21_stop () Int)
(declare-fun a35_22_wait () Int)
(declare-fun a35_23_stop () Int)
(declare-fun a35_24_monitor_pick_up () Int)
(declare-fun a35_2_till () Int)
(declare-fun a35_3_stop () Int)
(declare-fun a35_4_goto_point__3_0__0_0__ () Int)
(declare-fun a35_5_race_end () Int)
(declare-fun a35_6_time_limit_30_ () Int)
(declare-fun a35_7_stop () Int)
(declare-fun a35_8_look_for_door () Int)
(declare-fun a35_9_turn_to () Int)
(declare-fun a36_10_stop () Int)
(declare-fun a36_11_move () Int)
(declare-fun a36_12_stop () Int)
(declare-fun a36_13_turn_to () Int)
(declare-fun a36_14_stop () Int)
(declare-fun a36_15_round () Int)
(declare-fun a36_16_look_for_door () Int)
(declare-fun a36_17_stop () Int)
(declare-fun a36_18_turn_to () Int)
(declare-fun a36_19_stop () Int)
(declare-fun a36_1_race_end () Int)
(declare-fun a36_20_move () Int)
(declare-fun a36_21_stop () Int)
(declare-fun a36_22_turn_to () Int)
(declare-fun a36_23_stop () Int)
(declare-fun a36_24_after_rounds () Int)
(declare-fun a36_25_look_for_door () Int)
(declare-fun a36_26_stop () Int)
(declare-fun a36_27_race_end () Int)
(declare-fun a36_28_iteration () Int)
(declare-fun a36_29_stop () Int)
(declare-fun a36_2_till () Int)
(declare-fun a36_30_wait () Int)
(declare-fun a36_31_stop () Int)
(declare-fun a36_32_monitor_pick_up () Int)
(declare-fun a36_3_stop () Int)
(declare-fun a36_4_goto_point__3_0__0_0__ () Int)
(declare-fun a36_5_race_end () Int)
(declare-fun a36_6_time_limit_30_ () Int)
(declare-fun a36_7_look_for_door () Int)
(declare-fun a36_8_stop () Int)
(declare-fun a36_9_turn_to () Int)
(declare-fun a37_10_move () Int)
(declare-fun a37_11_turn_to () Int)
(declare-fun a37_12_look_for_door () Int)
(declare-fun a37_13_race_end () Int)
(declare-fun a37_14_iteration () Int)
(declare-fun a37_15_stop () Int)
(declare-fun a37_16_wait () Int)
(declare-fun a37_17_stop () Int)
(declare-fun a37_18_monitor_pick_up () Int)
(declare-fun a37_1_race_end () Int)
(declare-fun a37_2_till () Int)
(declare-fun a37_3_stop () Int)
(declare-fun a37_4_goto_point__3_0__0_0__ () Int)
(declare-fun a37_5_race_end () Int)
(declare-fun a37_6_time_limit_30_ () Int)
(declare-fun a37_7_stop () Int)
(declare-fun a37_8_look_for_door () Int)
(declare-fun a37_9_turn_to () Int)
(declare-fun a3_10_iteration () Int)
(declare-fun a3_11_stop () Int)
(declare-fun a3_12_wait () Int)
(declare-fun a3_13_stop () Int)
(declare-fun a3_14_monitor_pick_up () Int)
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
(declare-fun a4_25_iteration () Int)
(declare-fun a4_26_stop () Int)
(declare-fun a4_27_wait () Int)
(declare-fun a4_28_stop () Int)
(declare-fun a4_29_monitor_pick_up () Int)
(declare-fun a4_2_till () Int)
(declare-fun a4_3_stop () Int)
(declare-fun a4_4_goto_point__3_0__0_0__ () Int)
(declare-fun a4_5_race_end () Int)
(declare-fun a4_6_time_limit_30_ () Int)
(declare-fun a4_7_look_for_door () Int)
(declare-fun a4_8_stop () Int)
(declare-fun a4_9_turn_to () Int)
(declare-fun a5_10_stop () Int)
(declare-fun a5_11_move () Int)
(declare-fun a5_12_stop () Int)
(declare-fun a5_13_turn_to () Int)
(declare-fun a5_14_stop () Int)
(declare-fun a5_15_iteration () Int)
(declare-fun a5_16_look_for_door () Int)
(declare-fun a5_17_stop () Int)
(declare-fun a5_18_turn_to () Int)
(declare-fun a5_19_stop () Int)
(declare-fun a5_1_race_end () Int)
(declare-fun a5_20_move () Int)
(declare-fun a5_21_stop () Int)
(declare-fun a5_22_turn_to () Int)
(declare-fun a5_23_stop () Int)
(declare-fun a5_24_race_end () Int)
(declare-fun a5_25_iteration () Int)
(declare-fun a5_26_stop () Int)
(declare-fun a5_27_wait () Int)
(declare-fun a5_28_stop () Int)
(declare-fun a5_29_monitor_pick_up () Int)
(declare-fun a5_2_till () Int)
(declare-fun a5_3_stop () Int)
(declare-fun a5_4_goto_point__3_0__0_0__ () Int)
(declare-fun a5_5_race_end () Int)
(declare-fun a5_6_time_limit_30_ () Int)
(declare-fun a5_7_look_for_door () Int)
(declare-fun a5_8_stop () Int)
(declare-fun a5_9_turn_to () Int)
(declare-fun a6_10_move () Int)
(declare-fun a6_11_turn_to () Int)
(declare-fun a6_12_round () Int)
(declare-fun a6_13_look_for_door () Int)
(declare-fun a6_14_turn_to () Int)
(declare-fun a6_15_move () Int)
(declare-fun a6_16_turn_to () Int)
(declare-fun a6_17_after_rounds () Int)
(declare-fun a6_18_look_for_door () Int)
(declare-fun a6_19_race_end () Int)
(declare-fun a6_1_race_end () Int)
(declare-fun a6_20_iteration () Int)
(declare-fun a6_21_stop () Int)
(declare-fun a6_22_wait () Int)
(declare-fun a6_23_stop () Int)
(declare-fun a6_24_monitor_pick_up () Int)
(declare-fun a6_2_till () Int)
(declare-fun a6_3_stop () Int)
(declare-fun a6_4_goto_point__3_0__0_0__ () Int)
(declare-fun a6_5_race_end () Int)
(declare-fun a6_6_time_limit_30_ () Int)
(declare-fun a6_7_stop () Int)
(declare-fun a6_8_look_for_door () Int)
(declare-fun a6_9_turn_to () Int)
(declare-fun a7_10_stop () Int)
(declare-fun a7_11_move () Int)
(declare-fun a7_12_stop () Int)
(declare-fun a7_13_turn_to () Int)
(declare-fun a7_14_stop () Int)
(declare-fun a7_15_round () Int)
(declare-fun a7_16_look_for_door () Int)
(declare-fun a7_17_stop () Int)
(declare-fun a7_18_turn_to () Int)
(declare-fun a7_19_stop () Int)
(declare-fun a7_1_race_end () Int)
(declare-fun a7_20_move () Int)
(declare-fun a7_21_stop () Int)
(declare-fun a7_22_turn_to () Int)
(declare-fun a7_23_stop () Int)
(declare-fun a7_24_after_rounds () Int)
(declare-fun a7_25_look_for_door () Int)
(declare-fun a7_26_stop () Int)
(declare-fun a7_27_race_end () Int)
(declare-fun a7_28_iteration () Int)
(declare-fun a7_29_stop () Int)
(declare-fun a7_2_till () Int)
(declare-fun a7_30_wait () Int)
(declare-fun a7_31_stop () Int)
(declare-fun a7_32_monitor_pick_up () Int)
(declare-fun a7_3_stop () Int)
(declare-fun a7_4_goto_point__3_0__0_0__ () Int)
(declare-fun a7_5_race_end () Int)
(declare-fun a7_6_time_limit_30_ () Int)
(declare-fun a7_7_look_for_door () Int)
(declare-fun a7_8_stop () Int)
(declare-fun a7_9_turn_to () Int)
(declare-fun a8_10_move () Int)
(declare-fun a8_11_turn_to () Int)
(declare-fun a8_12_round () Int)
(declare-fun a8_13_look_for_door () Int)
(declare-fun a8_14_turn_to () Int)
(declare-fun a8_15_move () Int)
(declare-fun a8_16_turn_to () Int)
(declare-fun a8_17_after_rounds () Int)
(declare-fun a8_18_look_for_door () Int)
(declare-fun a8_19_race_end () Int)
(declare-fun a8_1_race_end () Int)
(declare-fun a8_20_iteration () Int)
(declare-fun a8_21_stop () Int)
(declare-fun a8_22_wait () Int)
(declare-fun a8_23_stop () Int)
(declare-fun a8_24_monitor_pick_up () Int)
(declare-fun a8_2_till () Int)
(declare-fun a8_3_stop () Int)
(declare-fun a8_4_goto_point__3_0__0_0__ () Int)
(declare-fun a8_5_race_end () Int)
(declare-fun a8_6_time_limit_30_ () Int)
(declare-fun a8_7_stop () Int)
(declare-fun a8_8_look_for_door () Int)
(declare-fun a8_9_turn_to () Int)
(declare-fun a9_10_stop () Int)
(declare-fun a9_11_move () Int)
(declare-fun a9_12_stop () Int)
(declare-fun a9_13_turn_to () Int)
(declare-fun a9_14_stop () Int)
(declare-fun a9_15_round () Int)
(declare-fun a9_16_look_for_door () Int)
(declare-fun a9_17_stop () Int)
(declare-fun a9_18_turn_to () Int)
(declare-fun a9_19_stop () Int)
(declare-fun a9_1_race_end () Int)
(declare-fun a9_20_move () Int)
(declare-fun a9_21_stop () Int)
(declare-fun a9_22_turn_to () Int)
(declare-fun a9_23_stop () Int)
(declare-fun a9_24_after_rounds () Int)
(declare-fun a9_25_look_for_door () Int)
(declare-fun a9_26_stop () Int)
(declare-fun a9_27_race_end () Int)
(declare-fun a9_28_iteration () Int)
(declare-fun a9_29_stop () Int)
(declare-fun a9_2_till () Int)
(declare-fun a9_30_wait () Int)
(declare-fun a9_31_stop () Int)
(declare-fun a9_32_monitor_pick_up () Int)
(declare-fun a9_3_stop () Int)
(declare-fun a9_4_goto_point__3_0__0_0__ () Int)
(declare-fun a9_5_race_end () Int)
(declare-fun a9_6_time_limit_30_ () Int)
(declare-fun a9_7_look_for_door () Int)
(declare-fun a9_8_stop () Int)
(declare-fun a9_9_turn_to () Int)

; alternative 0 of 38
;   #1 till (line 96, branch p1.body > p2.0): [0, a0_2_till), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a0_3_goto_point__3_0__0_0__) (active until a0_4_stop), window 1.., claims base.steer+base.throttle
;   the task ends at tick a0_1_race_end
(define-fun alt_0 () Bool
 (and (>= a0_2_till (+ 0 1))
     (>= a0_3_goto_point__3_0__0_0__ (+ 0 1))
     (<= a0_4_stop a0_3_goto_point__3_0__0_0__)
     (<= a0_4_stop a0_1_race_end)
     (or (= a0_4_stop a0_3_goto_point__3_0__0_0__) (= a0_4_stop a0_1_race_end))
     (= a0_1_race_end a0_2_till)
     (>= a0_3_goto_point__3_0__0_0__ a0_1_race_end)))

; alternative 1 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a1_2_till) (active until a1_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a1_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a1_1_race_end, a1_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a1_1_race_end, a1_7_look_for_door) (active until a1_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a1_7_look_for_door, a1_9_turn_to) (active until a1_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a1_9_turn_to, a1_11_move) (active until a1_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a1_11_move, a1_13_turn_to) (active until a1_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a1_13_turn_to, a1_15_look_for_door) (active until a1_16_stop), window 1..
;   #9 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a1_18_iteration, claims speaker
;   #10 wait (line 140, branch p1.body > p4.0): [a1_18_iteration, a1_20_wait) (active until a1_21_stop), window 500..500
;   #11 monitor_pick_up (line 145, branch p1.body > p4.1): [a1_5_race_end, a1_22_monitor_pick_up), window 1..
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
     (>= a1_18_iteration a1_5_race_end)
     (<= a1_19_stop (+ a1_18_iteration 1))
     (<= a1_19_stop (+ a1_17_race_end 1))
     (or (= a1_19_stop (+ a1_18_iteration 1))
         (= a1_19_stop (+ a1_17_race_end 1)))
     (>= a1_20_wait (+ a1_18_iteration 500))
     (<= a1_20_wait (+ a1_18_iteration 500))
     (<= a1_21_stop a1_20_wait)
     (<= a1_21_stop a1_17_race_end)
     (or (= a1_21_stop a1_20_wait) (= a1_21_stop a1_17_race_end))
     (>= a1_22_monitor_pick_up (+ a1_5_race_end 1))
     (= a1_17_race_end a1_22_monitor_pick_up)))

; alternative 2 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a2_2_till) (active until a2_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a2_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a2_1_race_end, a2_6_time_limit_30_) (active until a2_7_stop), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a2_1_race_end, a2_8_look_for_door), window 1..
;   #5 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a2_10_iteration, claims speaker
;   #6 wait (line 140, branch p1.body > p4.0): [a2_10_iteration, a2_12_wait) (active until a2_13_stop), window 500..500
;   #7 monitor_pick_up (line 145, branch p1.body > p4.1): [a2_5_race_end, a2_14_monitor_pick_up), window 1..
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
     (>= a2_10_iteration a2_5_race_end)
     (<= a2_11_stop (+ a2_10_iteration 1))
     (<= a2_11_stop (+ a2_9_race_end 1))
     (or (= a2_11_stop (+ a2_10_iteration 1))
         (= a2_11_stop (+ a2_9_race_end 1)))
     (>= a2_12_wait (+ a2_10_iteration 500))
     (<= a2_12_wait (+ a2_10_iteration 500))
     (<= a2_13_stop a2_12_wait)
     (<= a2_13_stop a2_9_race_end)
     (or (= a2_13_stop a2_12_wait) (= a2_13_stop a2_9_race_end))
     (>= a2_14_monitor_pick_up (+ a2_5_race_end 1))
     (= a2_9_race_end a2_14_monitor_pick_up)))

; alternative 3 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a3_2_till) (active until a3_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a3_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a3_1_race_end, a3_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a3_1_race_end, a3_7_look_for_door) (active until a3_8_stop), window 1..
;   #5 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a3_10_iteration, claims speaker
;   #6 wait (line 140, branch p1.body > p4.0): [a3_10_iteration, a3_12_wait) (active until a3_13_stop), window 500..500
;   #7 monitor_pick_up (line 145, branch p1.body > p4.1): [a3_5_race_end, a3_14_monitor_pick_up), window 1..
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
     (>= a3_10_iteration a3_5_race_end)
     (<= a3_11_stop (+ a3_10_iteration 1))
     (<= a3_11_stop (+ a3_9_race_end 1))
     (or (= a3_11_stop (+ a3_10_iteration 1))
         (= a3_11_stop (+ a3_9_race_end 1)))
     (>= a3_12_wait (+ a3_10_iteration 500))
     (<= a3_12_wait (+ a3_10_iteration 500))
     (<= a3_13_stop a3_12_wait)
     (<= a3_13_stop a3_9_race_end)
     (or (= a3_13_stop a3_12_wait) (= a3_13_stop a3_9_race_end))
     (>= a3_14_monitor_pick_up (+ a3_5_race_end 1))
     (= a3_9_race_end a3_14_monitor_pick_up)))

; alternative 4 of 38 (it depends on data the checker does not track)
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
;   #12 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a4_25_iteration, claims speaker
;   #13 wait (line 140, branch p1.body > p4.0): [a4_25_iteration, a4_27_wait) (active until a4_28_stop), window 500..500
;   #14 monitor_pick_up (line 145, branch p1.body > p4.1): [a4_5_race_end, a4_29_monitor_pick_up), window 1..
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
     (>= a4_25_iteration a4_5_race_end)
     (<= a4_26_stop (+ a4_25_iteration 1))
     (<= a4_26_stop (+ a4_24_race_end 1))
     (or (= a4_26_stop (+ a4_25_iteration 1))
         (= a4_26_stop (+ a4_24_race_end 1)))
     (>= a4_27_wait (+ a4_25_iteration 500))
     (<= a4_27_wait (+ a4_25_iteration 500))
     (<= a4_28_stop a4_27_wait)
     (<= a4_28_stop a4_24_race_end)
     (or (= a4_28_stop a4_27_wait) (= a4_28_stop a4_24_race_end))
     (>= a4_29_monitor_pick_up (+ a4_5_race_end 1))
     (= a4_24_race_end a4_29_monitor_pick_up)))

; alternative 5 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a5_2_till) (active until a5_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a5_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a5_1_race_end, a5_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a5_1_race_end, a5_7_look_for_door) (active until a5_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a5_7_look_for_door, a5_9_turn_to) (active until a5_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a5_9_turn_to, a5_11_move) (active until a5_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a5_11_move, a5_13_turn_to) (active until a5_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a5_15_iteration, a5_16_look_for_door) (active until a5_17_stop), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a5_16_look_for_door, a5_18_turn_to) (active until a5_19_stop), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a5_18_turn_to, a5_20_move) (active until a5_21_stop), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a5_20_move, a5_22_turn_to) (active until a5_23_stop), window 1.., claims base.steer+base.throttle
;   #12 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a5_25_iteration, claims speaker
;   #13 wait (line 140, branch p1.body > p4.0): [a5_25_iteration, a5_27_wait) (active until a5_28_stop), window 500..500
;   #14 monitor_pick_up (line 145, branch p1.body > p4.1): [a5_5_race_end, a5_29_monitor_pick_up), window 1..
;   the task ends at tick a5_24_race_end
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
     (>= a5_7_look_for_door (+ a5_1_race_end 1))
     (<= a5_8_stop a5_7_look_for_door)
     (<= a5_8_stop a5_5_race_end)
     (or (= a5_8_stop a5_7_look_for_door) (= a5_8_stop a5_5_race_end))
     (>= a5_9_turn_to (+ a5_7_look_for_door 1))
     (<= a5_10_stop a5_9_turn_to)
     (<= a5_10_stop a5_5_race_end)
     (or (= a5_10_stop a5_9_turn_to) (= a5_10_stop a5_5_race_end))
     (>= a5_11_move (+ a5_9_turn_to 1))
     (<= a5_12_stop a5_11_move)
     (<= a5_12_stop a5_5_race_end)
     (or (= a5_12_stop a5_11_move) (= a5_12_stop a5_5_race_end))
     (>= a5_13_turn_to (+ a5_11_move 1))
     (<= a5_14_stop a5_13_turn_to)
     (<= a5_14_stop a5_5_race_end)
     (or (= a5_14_stop a5_13_turn_to) (= a5_14_stop a5_5_race_end))
     (>= a5_15_iteration a5_13_turn_to)
     (>= a5_16_look_for_door (+ a5_15_iteration 1))
     (<= a5_17_stop a5_16_look_for_door)
     (<= a5_17_stop a5_5_race_end)
     (or (= a5_17_stop a5_16_look_for_door) (= a5_17_stop a5_5_race_end))
     (>= a5_18_turn_to (+ a5_16_look_for_door 1))
     (<= a5_19_stop a5_18_turn_to)
     (<= a5_19_stop a5_5_race_end)
     (or (= a5_19_stop a5_18_turn_to) (= a5_19_stop a5_5_race_end))
     (>= a5_20_move (+ a5_18_turn_to 1))
     (<= a5_21_stop a5_20_move)
     (<= a5_21_stop a5_5_race_end)
     (or (= a5_21_stop a5_20_move) (= a5_21_stop a5_5_race_end))
     (>= a5_22_turn_to (+ a5_20_move 1))
     (<= a5_23_stop a5_22_turn_to)
     (<= a5_23_stop a5_5_race_end)
     (or (= a5_23_stop a5_22_turn_to) (= a5_23_stop a5_5_race_end))
     (= a5_5_race_end a5_6_time_limit_30_)
     (>= a5_25_iteration a5_5_race_end)
     (<= a5_26_stop (+ a5_25_iteration 1))
     (<= a5_26_stop (+ a5_24_race_end 1))
     (or (= a5_26_stop (+ a5_25_iteration 1))
         (= a5_26_stop (+ a5_24_race_end 1)))
     (>= a5_27_wait (+ a5_25_iteration 500))
     (<= a5_27_wait (+ a5_25_iteration 500))
     (<= a5_28_stop a5_27_wait)
     (<= a5_28_stop a5_24_race_end)
     (or (= a5_28_stop a5_27_wait) (= a5_28_stop a5_24_race_end))
     (>= a5_29_monitor_pick_up (+ a5_5_race_end 1))
     (= a5_24_race_end a5_29_monitor_pick_up)))

; alternative 6 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a6_2_till) (active until a6_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a6_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a6_1_race_end, a6_6_time_limit_30_) (active until a6_7_stop), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a6_1_race_end, a6_8_look_for_door), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a6_8_look_for_door, a6_9_turn_to), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a6_9_turn_to, a6_10_move), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a6_10_move, a6_11_turn_to), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a6_12_round, a6_13_look_for_door), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a6_13_look_for_door, a6_14_turn_to), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a6_14_turn_to, a6_15_move), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a6_15_move, a6_16_turn_to), window 1.., claims base.steer+base.throttle
;   #12 look_for_door (line 107, branch p1.body > p3.1): [a6_17_after_rounds, a6_18_look_for_door), window 1..
;   #13 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a6_20_iteration, claims speaker
;   #14 wait (line 140, branch p1.body > p4.0): [a6_20_iteration, a6_22_wait) (active until a6_23_stop), window 500..500
;   #15 monitor_pick_up (line 145, branch p1.body > p4.1): [a6_5_race_end, a6_24_monitor_pick_up), window 1..
;   the task ends at tick a6_19_race_end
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
     (<= a6_7_stop a6_6_time_limit_30_)
     (<= a6_7_stop a6_5_race_end)
     (or (= a6_7_stop a6_6_time_limit_30_) (= a6_7_stop a6_5_race_end))
     (>= a6_8_look_for_door (+ a6_1_race_end 1))
     (>= a6_9_turn_to (+ a6_8_look_for_door 1))
     (>= a6_10_move (+ a6_9_turn_to 1))
     (>= a6_11_turn_to (+ a6_10_move 1))
     (>= a6_12_round a6_11_turn_to)
     (>= a6_13_look_for_door (+ a6_12_round 1))
     (>= a6_14_turn_to (+ a6_13_look_for_door 1))
     (>= a6_15_move (+ a6_14_turn_to 1))
     (>= a6_16_turn_to (+ a6_15_move 1))
     (>= a6_17_after_rounds a6_16_turn_to)
     (>= a6_18_look_for_door (+ a6_17_after_rounds 1))
     (= a6_5_race_end a6_18_look_for_door)
     (> a6_6_time_limit_30_ a6_5_race_end)
     (>= a6_20_iteration a6_5_race_end)
     (<= a6_21_stop (+ a6_20_iteration 1))
     (<= a6_21_stop (+ a6_19_race_end 1))
     (or (= a6_21_stop (+ a6_20_iteration 1))
         (= a6_21_stop (+ a6_19_race_end 1)))
     (>= a6_22_wait (+ a6_20_iteration 500))
     (<= a6_22_wait (+ a6_20_iteration 500))
     (<= a6_23_stop a6_22_wait)
     (<= a6_23_stop a6_19_race_end)
     (or (= a6_23_stop a6_22_wait) (= a6_23_stop a6_19_race_end))
     (>= a6_24_monitor_pick_up (+ a6_5_race_end 1))
     (= a6_19_race_end a6_24_monitor_pick_up)))

; alternative 7 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a7_2_till) (active until a7_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a7_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a7_1_race_end, a7_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a7_1_race_end, a7_7_look_for_door) (active until a7_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a7_7_look_for_door, a7_9_turn_to) (active until a7_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a7_9_turn_to, a7_11_move) (active until a7_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a7_11_move, a7_13_turn_to) (active until a7_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a7_15_round, a7_16_look_for_door) (active until a7_17_stop), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a7_16_look_for_door, a7_18_turn_to) (active until a7_19_stop), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a7_18_turn_to, a7_20_move) (active until a7_21_stop), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a7_20_move, a7_22_turn_to) (active until a7_23_stop), window 1.., claims base.steer+base.throttle
;   #12 look_for_door (line 107, branch p1.body > p3.1): [a7_24_after_rounds, a7_25_look_for_door) (active until a7_26_stop), window 1..
;   #13 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a7_28_iteration, claims speaker
;   #14 wait (line 140, branch p1.body > p4.0): [a7_28_iteration, a7_30_wait) (active until a7_31_stop), window 500..500
;   #15 monitor_pick_up (line 145, branch p1.body > p4.1): [a7_5_race_end, a7_32_monitor_pick_up), window 1..
;   the task ends at tick a7_27_race_end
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
     (>= a7_7_look_for_door (+ a7_1_race_end 1))
     (<= a7_8_stop a7_7_look_for_door)
     (<= a7_8_stop a7_5_race_end)
     (or (= a7_8_stop a7_7_look_for_door) (= a7_8_stop a7_5_race_end))
     (>= a7_9_turn_to (+ a7_7_look_for_door 1))
     (<= a7_10_stop a7_9_turn_to)
     (<= a7_10_stop a7_5_race_end)
     (or (= a7_10_stop a7_9_turn_to) (= a7_10_stop a7_5_race_end))
     (>= a7_11_move (+ a7_9_turn_to 1))
     (<= a7_12_stop a7_11_move)
     (<= a7_12_stop a7_5_race_end)
     (or (= a7_12_stop a7_11_move) (= a7_12_stop a7_5_race_end))
     (>= a7_13_turn_to (+ a7_11_move 1))
     (<= a7_14_stop a7_13_turn_to)
     (<= a7_14_stop a7_5_race_end)
     (or (= a7_14_stop a7_13_turn_to) (= a7_14_stop a7_5_race_end))
     (>= a7_15_round a7_13_turn_to)
     (>= a7_16_look_for_door (+ a7_15_round 1))
     (<= a7_17_stop a7_16_look_for_door)
     (<= a7_17_stop a7_5_race_end)
     (or (= a7_17_stop a7_16_look_for_door) (= a7_17_stop a7_5_race_end))
     (>= a7_18_turn_to (+ a7_16_look_for_door 1))
     (<= a7_19_stop a7_18_turn_to)
     (<= a7_19_stop a7_5_race_end)
     (or (= a7_19_stop a7_18_turn_to) (= a7_19_stop a7_5_race_end))
     (>= a7_20_move (+ a7_18_turn_to 1))
     (<= a7_21_stop a7_20_move)
     (<= a7_21_stop a7_5_race_end)
     (or (= a7_21_stop a7_20_move) (= a7_21_stop a7_5_race_end))
     (>= a7_22_turn_to (+ a7_20_move 1))
     (<= a7_23_stop a7_22_turn_to)
     (<= a7_23_stop a7_5_race_end)
     (or (= a7_23_stop a7_22_turn_to) (= a7_23_stop a7_5_race_end))
     (>= a7_24_after_rounds a7_22_turn_to)
     (>= a7_25_look_for_door (+ a7_24_after_rounds 1))
     (<= a7_26_stop a7_25_look_for_door)
     (<= a7_26_stop a7_5_race_end)
     (or (= a7_26_stop a7_25_look_for_door) (= a7_26_stop a7_5_race_end))
     (= a7_5_race_end a7_6_time_limit_30_)
     (>= a7_25_look_for_door a7_5_race_end)
     (>= a7_28_iteration a7_5_race_end)
     (<= a7_29_stop (+ a7_28_iteration 1))
     (<= a7_29_stop (+ a7_27_race_end 1))
     (or (= a7_29_stop (+ a7_28_iteration 1))
         (= a7_29_stop (+ a7_27_race_end 1)))
     (>= a7_30_wait (+ a7_28_iteration 500))
     (<= a7_30_wait (+ a7_28_iteration 500))
     (<= a7_31_stop a7_30_wait)
     (<= a7_31_stop a7_27_race_end)
     (or (= a7_31_stop a7_30_wait) (= a7_31_stop a7_27_race_end))
     (>= a7_32_monitor_pick_up (+ a7_5_race_end 1))
     (= a7_27_race_end a7_32_monitor_pick_up)))

; alternative 8 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a8_2_till) (active until a8_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a8_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a8_1_race_end, a8_6_time_limit_30_) (active until a8_7_stop), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a8_1_race_end, a8_8_look_for_door), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a8_8_look_for_door, a8_9_turn_to), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a8_9_turn_to, a8_10_move), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a8_10_move, a8_11_turn_to), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a8_12_round, a8_13_look_for_door), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a8_13_look_for_door, a8_14_turn_to), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a8_14_turn_to, a8_15_move), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a8_15_move, a8_16_turn_to), window 1.., claims base.steer+base.throttle
;   #12 look_for_door (line 107, branch p1.body > p3.1): [a8_17_after_rounds, a8_18_look_for_door), window 1..
;   #13 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a8_20_iteration, claims speaker
;   #14 wait (line 140, branch p1.body > p4.0): [a8_20_iteration, a8_22_wait) (active until a8_23_stop), window 500..500
;   #15 monitor_pick_up (line 145, branch p1.body > p4.1): [a8_5_race_end, a8_24_monitor_pick_up), window 1..
;   the task ends at tick a8_19_race_end
(define-fun alt_8 () Bool
 (and (>= a8_2_till (+ 0 1))
     (<= a8_3_stop a8_2_till)
     (<= a8_3_stop a8_1_race_end)
     (or (= a8_3_stop a8_2_till) (= a8_3_stop a8_1_race_end))
     (>= a8_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a8_1_race_end a8_4_goto_point__3_0__0_0__)
     (> a8_2_till a8_1_race_end)
     (>= a8_6_time_limit_30_ (+ a8_1_race_end 3000))
     (<= a8_6_time_limit_30_ (+ a8_1_race_end 3000))
     (<= a8_7_stop a8_6_time_limit_30_)
     (<= a8_7_stop a8_5_race_end)
     (or (= a8_7_stop a8_6_time_limit_30_) (= a8_7_stop a8_5_race_end))
     (>= a8_8_look_for_door (+ a8_1_race_end 1))
     (>= a8_9_turn_to (+ a8_8_look_for_door 1))
     (>= a8_10_move (+ a8_9_turn_to 1))
     (>= a8_11_turn_to (+ a8_10_move 1))
     (>= a8_12_round a8_11_turn_to)
     (>= a8_13_look_for_door (+ a8_12_round 1))
     (>= a8_14_turn_to (+ a8_13_look_for_door 1))
     (>= a8_15_move (+ a8_14_turn_to 1))
     (>= a8_16_turn_to (+ a8_15_move 1))
     (>= a8_17_after_rounds a8_16_turn_to)
     (>= a8_18_look_for_door (+ a8_17_after_rounds 1))
     (= a8_5_race_end a8_18_look_for_door)
     (> a8_6_time_limit_30_ a8_5_race_end)
     (>= a8_20_iteration a8_5_race_end)
     (<= a8_21_stop (+ a8_20_iteration 1))
     (<= a8_21_stop (+ a8_19_race_end 1))
     (or (= a8_21_stop (+ a8_20_iteration 1))
         (= a8_21_stop (+ a8_19_race_end 1)))
     (>= a8_22_wait (+ a8_20_iteration 500))
     (<= a8_22_wait (+ a8_20_iteration 500))
     (<= a8_23_stop a8_22_wait)
     (<= a8_23_stop a8_19_race_end)
     (or (= a8_23_stop a8_22_wait) (= a8_23_stop a8_19_race_end))
     (>= a8_24_monitor_pick_up (+ a8_5_race_end 1))
     (= a8_19_race_end a8_24_monitor_pick_up)))

; alternative 9 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a9_2_till) (active until a9_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a9_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a9_1_race_end, a9_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a9_1_race_end, a9_7_look_for_door) (active until a9_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a9_7_look_for_door, a9_9_turn_to) (active until a9_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a9_9_turn_to, a9_11_move) (active until a9_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a9_11_move, a9_13_turn_to) (active until a9_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a9_15_round, a9_16_look_for_door) (active until a9_17_stop), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a9_16_look_for_door, a9_18_turn_to) (active until a9_19_stop), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a9_18_turn_to, a9_20_move) (active until a9_21_stop), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a9_20_move, a9_22_turn_to) (active until a9_23_stop), window 1.., claims base.steer+base.throttle
;   #12 look_for_door (line 107, branch p1.body > p3.1): [a9_24_after_rounds, a9_25_look_for_door) (active until a9_26_stop), window 1..
;   #13 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a9_28_iteration, claims speaker
;   #14 wait (line 140, branch p1.body > p4.0): [a9_28_iteration, a9_30_wait) (active until a9_31_stop), window 500..500
;   #15 monitor_pick_up (line 145, branch p1.body > p4.1): [a9_5_race_end, a9_32_monitor_pick_up), window 1..
;   the task ends at tick a9_27_race_end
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
     (>= a9_15_round a9_13_turn_to)
     (>= a9_16_look_for_door (+ a9_15_round 1))
     (<= a9_17_stop a9_16_look_for_door)
     (<= a9_17_stop a9_5_race_end)
     (or (= a9_17_stop a9_16_look_for_door) (= a9_17_stop a9_5_race_end))
     (>= a9_18_turn_to (+ a9_16_look_for_door 1))
     (<= a9_19_stop a9_18_turn_to)
     (<= a9_19_stop a9_5_race_end)
     (or (= a9_19_stop a9_18_turn_to) (= a9_19_stop a9_5_race_end))
     (>= a9_20_move (+ a9_18_turn_to 1))
     (<= a9_21_stop a9_20_move)
     (<= a9_21_stop a9_5_race_end)
     (or (= a9_21_stop a9_20_move) (= a9_21_stop a9_5_race_end))
     (>= a9_22_turn_to (+ a9_20_move 1))
     (<= a9_23_stop a9_22_turn_to)
     (<= a9_23_stop a9_5_race_end)
     (or (= a9_23_stop a9_22_turn_to) (= a9_23_stop a9_5_race_end))
     (>= a9_24_after_rounds a9_22_turn_to)
     (>= a9_25_look_for_door (+ a9_24_after_rounds 1))
     (<= a9_26_stop a9_25_look_for_door)
     (<= a9_26_stop a9_5_race_end)
     (or (= a9_26_stop a9_25_look_for_door) (= a9_26_stop a9_5_race_end))
     (= a9_5_race_end a9_6_time_limit_30_)
     (>= a9_25_look_for_door a9_5_race_end)
     (>= a9_28_iteration a9_5_race_end)
     (<= a9_29_stop (+ a9_28_iteration 1))
     (<= a9_29_stop (+ a9_27_race_end 1))
     (or (= a9_29_stop (+ a9_28_iteration 1))
         (= a9_29_stop (+ a9_27_race_end 1)))
     (>= a9_30_wait (+ a9_28_iteration 500))
     (<= a9_30_wait (+ a9_28_iteration 500))
     (<= a9_31_stop a9_30_wait)
     (<= a9_31_stop a9_27_race_end)
     (or (= a9_31_stop a9_30_wait) (= a9_31_stop a9_27_race_end))
     (>= a9_32_monitor_pick_up (+ a9_5_race_end 1))
     (= a9_27_race_end a9_32_monitor_pick_up)))

; alternative 10 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a10_2_till) (active until a10_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a10_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a10_1_race_end, a10_6_time_limit_30_) (active until a10_7_stop), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a10_1_race_end, a10_8_look_for_door), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a10_8_look_for_door, a10_9_turn_to), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a10_9_turn_to, a10_10_move), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a10_10_move, a10_11_turn_to), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a10_11_turn_to, a10_12_look_for_door), window 1..
;   #9 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a10_14_iteration, claims speaker
;   #10 wait (line 140, branch p1.body > p4.0): [a10_14_iteration, a10_16_wait) (active until a10_17_stop), window 500..500
;   #11 monitor_pick_up (line 145, branch p1.body > p4.1): [a10_5_race_end, a10_18_monitor_pick_up), window 1..
;   the task ends at tick a10_13_race_end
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
     (>= a10_9_turn_to (+ a10_8_look_for_door 1))
     (>= a10_10_move (+ a10_9_turn_to 1))
     (>= a10_11_turn_to (+ a10_10_move 1))
     (>= a10_12_look_for_door (+ a10_11_turn_to 1))
     (= a10_5_race_end a10_12_look_for_door)
     (> a10_6_time_limit_30_ a10_5_race_end)
     (>= a10_14_iteration a10_5_race_end)
     (<= a10_15_stop (+ a10_14_iteration 1))
     (<= a10_15_stop (+ a10_13_race_end 1))
     (or (= a10_15_stop (+ a10_14_iteration 1))
         (= a10_15_stop (+ a10_13_race_end 1)))
     (>= a10_16_wait (+ a10_14_iteration 500))
     (<= a10_16_wait (+ a10_14_iteration 500))
     (<= a10_17_stop a10_16_wait)
     (<= a10_17_stop a10_13_race_end)
     (or (= a10_17_stop a10_16_wait) (= a10_17_stop a10_13_race_end))
     (>= a10_18_monitor_pick_up (+ a10_5_race_end 1))
     (= a10_13_race_end a10_18_monitor_pick_up)))

; alternative 11 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a11_2_till) (active until a11_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a11_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a11_1_race_end, a11_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a11_1_race_end, a11_7_look_for_door) (active until a11_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a11_7_look_for_door, a11_9_turn_to) (active until a11_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a11_9_turn_to, a11_11_move) (active until a11_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a11_11_move, a11_13_turn_to) (active until a11_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a11_13_turn_to, a11_15_look_for_door) (active until a11_16_stop), window 1..
;   #9 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a11_18_iteration, claims speaker
;   #10 wait (line 140, branch p1.body > p4.0): [a11_18_iteration, a11_20_wait) (active until a11_21_stop), window 500..500
;   #11 monitor_pick_up (line 145, branch p1.body > p4.1): [a11_5_race_end, a11_22_monitor_pick_up), window 1..
;   the task ends at tick a11_17_race_end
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
     (>= a11_9_turn_to (+ a11_7_look_for_door 1))
     (<= a11_10_stop a11_9_turn_to)
     (<= a11_10_stop a11_5_race_end)
     (or (= a11_10_stop a11_9_turn_to) (= a11_10_stop a11_5_race_end))
     (>= a11_11_move (+ a11_9_turn_to 1))
     (<= a11_12_stop a11_11_move)
     (<= a11_12_stop a11_5_race_end)
     (or (= a11_12_stop a11_11_move) (= a11_12_stop a11_5_race_end))
     (>= a11_13_turn_to (+ a11_11_move 1))
     (<= a11_14_stop a11_13_turn_to)
     (<= a11_14_stop a11_5_race_end)
     (or (= a11_14_stop a11_13_turn_to) (= a11_14_stop a11_5_race_end))
     (>= a11_15_look_for_door (+ a11_13_turn_to 1))
     (<= a11_16_stop a11_15_look_for_door)
     (<= a11_16_stop a11_5_race_end)
     (or (= a11_16_stop a11_15_look_for_door) (= a11_16_stop a11_5_race_end))
     (= a11_5_race_end a11_6_time_limit_30_)
     (>= a11_15_look_for_door a11_5_race_end)
     (>= a11_18_iteration a11_5_race_end)
     (<= a11_19_stop (+ a11_18_iteration 1))
     (<= a11_19_stop (+ a11_17_race_end 1))
     (or (= a11_19_stop (+ a11_18_iteration 1))
         (= a11_19_stop (+ a11_17_race_end 1)))
     (>= a11_20_wait (+ a11_18_iteration 500))
     (<= a11_20_wait (+ a11_18_iteration 500))
     (<= a11_21_stop a11_20_wait)
     (<= a11_21_stop a11_17_race_end)
     (or (= a11_21_stop a11_20_wait) (= a11_21_stop a11_17_race_end))
     (>= a11_22_monitor_pick_up (+ a11_5_race_end 1))
     (= a11_17_race_end a11_22_monitor_pick_up)))

; alternative 12 of 38 (it depends on data the checker does not track)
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
;   #12 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a12_25_iteration, claims speaker
;   #13 wait (line 140, branch p1.body > p4.0): [a12_25_iteration, a12_27_wait) (active until a12_28_stop), window 500..500
;   #14 monitor_pick_up (line 145, branch p1.body > p4.1): [a12_5_race_end, a12_29_monitor_pick_up), window 1..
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
     (>= a12_25_iteration a12_5_race_end)
     (<= a12_26_stop (+ a12_25_iteration 1))
     (<= a12_26_stop (+ a12_24_race_end 1))
     (or (= a12_26_stop (+ a12_25_iteration 1))
         (= a12_26_stop (+ a12_24_race_end 1)))
     (>= a12_27_wait (+ a12_25_iteration 500))
     (<= a12_27_wait (+ a12_25_iteration 500))
     (<= a12_28_stop a12_27_wait)
     (<= a12_28_stop a12_24_race_end)
     (or (= a12_28_stop a12_27_wait) (= a12_28_stop a12_24_race_end))
     (>= a12_29_monitor_pick_up (+ a12_5_race_end 1))
     (= a12_24_race_end a12_29_monitor_pick_up)))

; alternative 13 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a13_2_till) (active until a13_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a13_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a13_1_race_end, a13_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a13_1_race_end, a13_7_look_for_door) (active until a13_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a13_7_look_for_door, a13_9_turn_to) (active until a13_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a13_9_turn_to, a13_11_move) (active until a13_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a13_11_move, a13_13_turn_to) (active until a13_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a13_15_iteration, a13_16_look_for_door) (active until a13_17_stop), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a13_16_look_for_door, a13_18_turn_to) (active until a13_19_stop), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a13_18_turn_to, a13_20_move) (active until a13_21_stop), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a13_20_move, a13_22_turn_to) (active until a13_23_stop), window 1.., claims base.steer+base.throttle
;   #12 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a13_25_iteration, claims speaker
;   #13 wait (line 140, branch p1.body > p4.0): [a13_25_iteration, a13_27_wait) (active until a13_28_stop), window 500..500
;   #14 monitor_pick_up (line 145, branch p1.body > p4.1): [a13_5_race_end, a13_29_monitor_pick_up), window 1..
;   the task ends at tick a13_24_race_end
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
     (>= a13_7_look_for_door (+ a13_1_race_end 1))
     (<= a13_8_stop a13_7_look_for_door)
     (<= a13_8_stop a13_5_race_end)
     (or (= a13_8_stop a13_7_look_for_door) (= a13_8_stop a13_5_race_end))
     (>= a13_9_turn_to (+ a13_7_look_for_door 1))
     (<= a13_10_stop a13_9_turn_to)
     (<= a13_10_stop a13_5_race_end)
     (or (= a13_10_stop a13_9_turn_to) (= a13_10_stop a13_5_race_end))
     (>= a13_11_move (+ a13_9_turn_to 1))
     (<= a13_12_stop a13_11_move)
     (<= a13_12_stop a13_5_race_end)
     (or (= a13_12_stop a13_11_move) (= a13_12_stop a13_5_race_end))
     (>= a13_13_turn_to (+ a13_11_move 1))
     (<= a13_14_stop a13_13_turn_to)
     (<= a13_14_stop a13_5_race_end)
     (or (= a13_14_stop a13_13_turn_to) (= a13_14_stop a13_5_race_end))
     (>= a13_15_iteration a13_13_turn_to)
     (>= a13_16_look_for_door (+ a13_15_iteration 1))
     (<= a13_17_stop a13_16_look_for_door)
     (<= a13_17_stop a13_5_race_end)
     (or (= a13_17_stop a13_16_look_for_door) (= a13_17_stop a13_5_race_end))
     (>= a13_18_turn_to (+ a13_16_look_for_door 1))
     (<= a13_19_stop a13_18_turn_to)
     (<= a13_19_stop a13_5_race_end)
     (or (= a13_19_stop a13_18_turn_to) (= a13_19_stop a13_5_race_end))
     (>= a13_20_move (+ a13_18_turn_to 1))
     (<= a13_21_stop a13_20_move)
     (<= a13_21_stop a13_5_race_end)
     (or (= a13_21_stop a13_20_move) (= a13_21_stop a13_5_race_end))
     (>= a13_22_turn_to (+ a13_20_move 1))
     (<= a13_23_stop a13_22_turn_to)
     (<= a13_23_stop a13_5_race_end)
     (or (= a13_23_stop a13_22_turn_to) (= a13_23_stop a13_5_race_end))
     (= a13_5_race_end a13_6_time_limit_30_)
     (>= a13_25_iteration a13_5_race_end)
     (<= a13_26_stop (+ a13_25_iteration 1))
     (<= a13_26_stop (+ a13_24_race_end 1))
     (or (= a13_26_stop (+ a13_25_iteration 1))
         (= a13_26_stop (+ a13_24_race_end 1)))
     (>= a13_27_wait (+ a13_25_iteration 500))
     (<= a13_27_wait (+ a13_25_iteration 500))
     (<= a13_28_stop a13_27_wait)
     (<= a13_28_stop a13_24_race_end)
     (or (= a13_28_stop a13_27_wait) (= a13_28_stop a13_24_race_end))
     (>= a13_29_monitor_pick_up (+ a13_5_race_end 1))
     (= a13_24_race_end a13_29_monitor_pick_up)))

; alternative 14 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a14_2_till) (active until a14_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a14_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a14_1_race_end, a14_6_time_limit_30_) (active until a14_7_stop), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a14_1_race_end, a14_8_look_for_door), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a14_8_look_for_door, a14_9_turn_to), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a14_9_turn_to, a14_10_move), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a14_10_move, a14_11_turn_to), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a14_12_round, a14_13_look_for_door), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a14_13_look_for_door, a14_14_turn_to), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a14_14_turn_to, a14_15_move), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a14_15_move, a14_16_turn_to), window 1.., claims base.steer+base.throttle
;   #12 look_for_door (line 107, branch p1.body > p3.1): [a14_17_after_rounds, a14_18_look_for_door), window 1..
;   #13 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a14_20_iteration, claims speaker
;   #14 wait (line 140, branch p1.body > p4.0): [a14_20_iteration, a14_22_wait) (active until a14_23_stop), window 500..500
;   #15 monitor_pick_up (line 145, branch p1.body > p4.1): [a14_5_race_end, a14_24_monitor_pick_up), window 1..
;   the task ends at tick a14_19_race_end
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
     (<= a14_7_stop a14_6_time_limit_30_)
     (<= a14_7_stop a14_5_race_end)
     (or (= a14_7_stop a14_6_time_limit_30_) (= a14_7_stop a14_5_race_end))
     (>= a14_8_look_for_door (+ a14_1_race_end 1))
     (>= a14_9_turn_to (+ a14_8_look_for_door 1))
     (>= a14_10_move (+ a14_9_turn_to 1))
     (>= a14_11_turn_to (+ a14_10_move 1))
     (>= a14_12_round a14_11_turn_to)
     (>= a14_13_look_for_door (+ a14_12_round 1))
     (>= a14_14_turn_to (+ a14_13_look_for_door 1))
     (>= a14_15_move (+ a14_14_turn_to 1))
     (>= a14_16_turn_to (+ a14_15_move 1))
     (>= a14_17_after_rounds a14_16_turn_to)
     (>= a14_18_look_for_door (+ a14_17_after_rounds 1))
     (= a14_5_race_end a14_18_look_for_door)
     (> a14_6_time_limit_30_ a14_5_race_end)
     (>= a14_20_iteration a14_5_race_end)
     (<= a14_21_stop (+ a14_20_iteration 1))
     (<= a14_21_stop (+ a14_19_race_end 1))
     (or (= a14_21_stop (+ a14_20_iteration 1))
         (= a14_21_stop (+ a14_19_race_end 1)))
     (>= a14_22_wait (+ a14_20_iteration 500))
     (<= a14_22_wait (+ a14_20_iteration 500))
     (<= a14_23_stop a14_22_wait)
     (<= a14_23_stop a14_19_race_end)
     (or (= a14_23_stop a14_22_wait) (= a14_23_stop a14_19_race_end))
     (>= a14_24_monitor_pick_up (+ a14_5_race_end 1))
     (= a14_19_race_end a14_24_monitor_pick_up)))

; alternative 15 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a15_2_till) (active until a15_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a15_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a15_1_race_end, a15_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a15_1_race_end, a15_7_look_for_door) (active until a15_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a15_7_look_for_door, a15_9_turn_to) (active until a15_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a15_9_turn_to, a15_11_move) (active until a15_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a15_11_move, a15_13_turn_to) (active until a15_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a15_15_round, a15_16_look_for_door) (active until a15_17_stop), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a15_16_look_for_door, a15_18_turn_to) (active until a15_19_stop), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a15_18_turn_to, a15_20_move) (active until a15_21_stop), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a15_20_move, a15_22_turn_to) (active until a15_23_stop), window 1.., claims base.steer+base.throttle
;   #12 look_for_door (line 107, branch p1.body > p3.1): [a15_24_after_rounds, a15_25_look_for_door) (active until a15_26_stop), window 1..
;   #13 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a15_28_iteration, claims speaker
;   #14 wait (line 140, branch p1.body > p4.0): [a15_28_iteration, a15_30_wait) (active until a15_31_stop), window 500..500
;   #15 monitor_pick_up (line 145, branch p1.body > p4.1): [a15_5_race_end, a15_32_monitor_pick_up), window 1..
;   the task ends at tick a15_27_race_end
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
     (>= a15_7_look_for_door (+ a15_1_race_end 1))
     (<= a15_8_stop a15_7_look_for_door)
     (<= a15_8_stop a15_5_race_end)
     (or (= a15_8_stop a15_7_look_for_door) (= a15_8_stop a15_5_race_end))
     (>= a15_9_turn_to (+ a15_7_look_for_door 1))
     (<= a15_10_stop a15_9_turn_to)
     (<= a15_10_stop a15_5_race_end)
     (or (= a15_10_stop a15_9_turn_to) (= a15_10_stop a15_5_race_end))
     (>= a15_11_move (+ a15_9_turn_to 1))
     (<= a15_12_stop a15_11_move)
     (<= a15_12_stop a15_5_race_end)
     (or (= a15_12_stop a15_11_move) (= a15_12_stop a15_5_race_end))
     (>= a15_13_turn_to (+ a15_11_move 1))
     (<= a15_14_stop a15_13_turn_to)
     (<= a15_14_stop a15_5_race_end)
     (or (= a15_14_stop a15_13_turn_to) (= a15_14_stop a15_5_race_end))
     (>= a15_15_round a15_13_turn_to)
     (>= a15_16_look_for_door (+ a15_15_round 1))
     (<= a15_17_stop a15_16_look_for_door)
     (<= a15_17_stop a15_5_race_end)
     (or (= a15_17_stop a15_16_look_for_door) (= a15_17_stop a15_5_race_end))
     (>= a15_18_turn_to (+ a15_16_look_for_door 1))
     (<= a15_19_stop a15_18_turn_to)
     (<= a15_19_stop a15_5_race_end)
     (or (= a15_19_stop a15_18_turn_to) (= a15_19_stop a15_5_race_end))
     (>= a15_20_move (+ a15_18_turn_to 1))
     (<= a15_21_stop a15_20_move)
     (<= a15_21_stop a15_5_race_end)
     (or (= a15_21_stop a15_20_move) (= a15_21_stop a15_5_race_end))
     (>= a15_22_turn_to (+ a15_20_move 1))
     (<= a15_23_stop a15_22_turn_to)
     (<= a15_23_stop a15_5_race_end)
     (or (= a15_23_stop a15_22_turn_to) (= a15_23_stop a15_5_race_end))
     (>= a15_24_after_rounds a15_22_turn_to)
     (>= a15_25_look_for_door (+ a15_24_after_rounds 1))
     (<= a15_26_stop a15_25_look_for_door)
     (<= a15_26_stop a15_5_race_end)
     (or (= a15_26_stop a15_25_look_for_door) (= a15_26_stop a15_5_race_end))
     (= a15_5_race_end a15_6_time_limit_30_)
     (>= a15_25_look_for_door a15_5_race_end)
     (>= a15_28_iteration a15_5_race_end)
     (<= a15_29_stop (+ a15_28_iteration 1))
     (<= a15_29_stop (+ a15_27_race_end 1))
     (or (= a15_29_stop (+ a15_28_iteration 1))
         (= a15_29_stop (+ a15_27_race_end 1)))
     (>= a15_30_wait (+ a15_28_iteration 500))
     (<= a15_30_wait (+ a15_28_iteration 500))
     (<= a15_31_stop a15_30_wait)
     (<= a15_31_stop a15_27_race_end)
     (or (= a15_31_stop a15_30_wait) (= a15_31_stop a15_27_race_end))
     (>= a15_32_monitor_pick_up (+ a15_5_race_end 1))
     (= a15_27_race_end a15_32_monitor_pick_up)))

; alternative 16 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a16_2_till) (active until a16_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a16_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a16_1_race_end, a16_6_time_limit_30_) (active until a16_7_stop), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a16_1_race_end, a16_8_look_for_door), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a16_8_look_for_door, a16_9_turn_to), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a16_9_turn_to, a16_10_move), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a16_10_move, a16_11_turn_to), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a16_12_round, a16_13_look_for_door), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a16_13_look_for_door, a16_14_turn_to), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a16_14_turn_to, a16_15_move), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a16_15_move, a16_16_turn_to), window 1.., claims base.steer+base.throttle
;   #12 look_for_door (line 107, branch p1.body > p3.1): [a16_17_after_rounds, a16_18_look_for_door), window 1..
;   #13 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a16_20_iteration, claims speaker
;   #14 wait (line 140, branch p1.body > p4.0): [a16_20_iteration, a16_22_wait) (active until a16_23_stop), window 500..500
;   #15 monitor_pick_up (line 145, branch p1.body > p4.1): [a16_5_race_end, a16_24_monitor_pick_up), window 1..
;   the task ends at tick a16_19_race_end
(define-fun alt_16 () Bool
 (and (>= a16_2_till (+ 0 1))
     (<= a16_3_stop a16_2_till)
     (<= a16_3_stop a16_1_race_end)
     (or (= a16_3_stop a16_2_till) (= a16_3_stop a16_1_race_end))
     (>= a16_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a16_1_race_end a16_4_goto_point__3_0__0_0__)
     (> a16_2_till a16_1_race_end)
     (>= a16_6_time_limit_30_ (+ a16_1_race_end 3000))
     (<= a16_6_time_limit_30_ (+ a16_1_race_end 3000))
     (<= a16_7_stop a16_6_time_limit_30_)
     (<= a16_7_stop a16_5_race_end)
     (or (= a16_7_stop a16_6_time_limit_30_) (= a16_7_stop a16_5_race_end))
     (>= a16_8_look_for_door (+ a16_1_race_end 1))
     (>= a16_9_turn_to (+ a16_8_look_for_door 1))
     (>= a16_10_move (+ a16_9_turn_to 1))
     (>= a16_11_turn_to (+ a16_10_move 1))
     (>= a16_12_round a16_11_turn_to)
     (>= a16_13_look_for_door (+ a16_12_round 1))
     (>= a16_14_turn_to (+ a16_13_look_for_door 1))
     (>= a16_15_move (+ a16_14_turn_to 1))
     (>= a16_16_turn_to (+ a16_15_move 1))
     (>= a16_17_after_rounds a16_16_turn_to)
     (>= a16_18_look_for_door (+ a16_17_after_rounds 1))
     (= a16_5_race_end a16_18_look_for_door)
     (> a16_6_time_limit_30_ a16_5_race_end)
     (>= a16_20_iteration a16_5_race_end)
     (<= a16_21_stop (+ a16_20_iteration 1))
     (<= a16_21_stop (+ a16_19_race_end 1))
     (or (= a16_21_stop (+ a16_20_iteration 1))
         (= a16_21_stop (+ a16_19_race_end 1)))
     (>= a16_22_wait (+ a16_20_iteration 500))
     (<= a16_22_wait (+ a16_20_iteration 500))
     (<= a16_23_stop a16_22_wait)
     (<= a16_23_stop a16_19_race_end)
     (or (= a16_23_stop a16_22_wait) (= a16_23_stop a16_19_race_end))
     (>= a16_24_monitor_pick_up (+ a16_5_race_end 1))
     (= a16_19_race_end a16_24_monitor_pick_up)))

; alternative 17 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a17_2_till) (active until a17_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a17_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a17_1_race_end, a17_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a17_1_race_end, a17_7_look_for_door) (active until a17_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a17_7_look_for_door, a17_9_turn_to) (active until a17_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a17_9_turn_to, a17_11_move) (active until a17_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a17_11_move, a17_13_turn_to) (active until a17_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a17_15_round, a17_16_look_for_door) (active until a17_17_stop), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a17_16_look_for_door, a17_18_turn_to) (active until a17_19_stop), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a17_18_turn_to, a17_20_move) (active until a17_21_stop), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a17_20_move, a17_22_turn_to) (active until a17_23_stop), window 1.., claims base.steer+base.throttle
;   #12 look_for_door (line 107, branch p1.body > p3.1): [a17_24_after_rounds, a17_25_look_for_door) (active until a17_26_stop), window 1..
;   #13 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a17_28_iteration, claims speaker
;   #14 wait (line 140, branch p1.body > p4.0): [a17_28_iteration, a17_30_wait) (active until a17_31_stop), window 500..500
;   #15 monitor_pick_up (line 145, branch p1.body > p4.1): [a17_5_race_end, a17_32_monitor_pick_up), window 1..
;   the task ends at tick a17_27_race_end
(define-fun alt_17 () Bool
 (and (>= a17_2_till (+ 0 1))
     (<= a17_3_stop a17_2_till)
     (<= a17_3_stop a17_1_race_end)
     (or (= a17_3_stop a17_2_till) (= a17_3_stop a17_1_race_end))
     (>= a17_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a17_1_race_end a17_4_goto_point__3_0__0_0__)
     (> a17_2_till a17_1_race_end)
     (>= a17_6_time_limit_30_ (+ a17_1_race_end 3000))
     (<= a17_6_time_limit_30_ (+ a17_1_race_end 3000))
     (>= a17_7_look_for_door (+ a17_1_race_end 1))
     (<= a17_8_stop a17_7_look_for_door)
     (<= a17_8_stop a17_5_race_end)
     (or (= a17_8_stop a17_7_look_for_door) (= a17_8_stop a17_5_race_end))
     (>= a17_9_turn_to (+ a17_7_look_for_door 1))
     (<= a17_10_stop a17_9_turn_to)
     (<= a17_10_stop a17_5_race_end)
     (or (= a17_10_stop a17_9_turn_to) (= a17_10_stop a17_5_race_end))
     (>= a17_11_move (+ a17_9_turn_to 1))
     (<= a17_12_stop a17_11_move)
     (<= a17_12_stop a17_5_race_end)
     (or (= a17_12_stop a17_11_move) (= a17_12_stop a17_5_race_end))
     (>= a17_13_turn_to (+ a17_11_move 1))
     (<= a17_14_stop a17_13_turn_to)
     (<= a17_14_stop a17_5_race_end)
     (or (= a17_14_stop a17_13_turn_to) (= a17_14_stop a17_5_race_end))
     (>= a17_15_round a17_13_turn_to)
     (>= a17_16_look_for_door (+ a17_15_round 1))
     (<= a17_17_stop a17_16_look_for_door)
     (<= a17_17_stop a17_5_race_end)
     (or (= a17_17_stop a17_16_look_for_door) (= a17_17_stop a17_5_race_end))
     (>= a17_18_turn_to (+ a17_16_look_for_door 1))
     (<= a17_19_stop a17_18_turn_to)
     (<= a17_19_stop a17_5_race_end)
     (or (= a17_19_stop a17_18_turn_to) (= a17_19_stop a17_5_race_end))
     (>= a17_20_move (+ a17_18_turn_to 1))
     (<= a17_21_stop a17_20_move)
     (<= a17_21_stop a17_5_race_end)
     (or (= a17_21_stop a17_20_move) (= a17_21_stop a17_5_race_end))
     (>= a17_22_turn_to (+ a17_20_move 1))
     (<= a17_23_stop a17_22_turn_to)
     (<= a17_23_stop a17_5_race_end)
     (or (= a17_23_stop a17_22_turn_to) (= a17_23_stop a17_5_race_end))
     (>= a17_24_after_rounds a17_22_turn_to)
     (>= a17_25_look_for_door (+ a17_24_after_rounds 1))
     (<= a17_26_stop a17_25_look_for_door)
     (<= a17_26_stop a17_5_race_end)
     (or (= a17_26_stop a17_25_look_for_door) (= a17_26_stop a17_5_race_end))
     (= a17_5_race_end a17_6_time_limit_30_)
     (>= a17_25_look_for_door a17_5_race_end)
     (>= a17_28_iteration a17_5_race_end)
     (<= a17_29_stop (+ a17_28_iteration 1))
     (<= a17_29_stop (+ a17_27_race_end 1))
     (or (= a17_29_stop (+ a17_28_iteration 1))
         (= a17_29_stop (+ a17_27_race_end 1)))
     (>= a17_30_wait (+ a17_28_iteration 500))
     (<= a17_30_wait (+ a17_28_iteration 500))
     (<= a17_31_stop a17_30_wait)
     (<= a17_31_stop a17_27_race_end)
     (or (= a17_31_stop a17_30_wait) (= a17_31_stop a17_27_race_end))
     (>= a17_32_monitor_pick_up (+ a17_5_race_end 1))
     (= a17_27_race_end a17_32_monitor_pick_up)))

; alternative 18 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a18_2_till) (active until a18_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a18_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a18_1_race_end, a18_6_time_limit_30_) (active until a18_7_stop), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a18_1_race_end, a18_8_look_for_door), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a18_8_look_for_door, a18_9_turn_to), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a18_9_turn_to, a18_10_move), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a18_10_move, a18_11_turn_to), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a18_11_turn_to, a18_12_look_for_door), window 1..
;   #9 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a18_14_iteration, claims speaker
;   #10 wait (line 140, branch p1.body > p4.0): [a18_14_iteration, a18_16_wait) (active until a18_17_stop), window 500..500
;   #11 monitor_pick_up (line 145, branch p1.body > p4.1): [a18_5_race_end, a18_18_monitor_pick_up), window 1..
;   the task ends at tick a18_13_race_end
(define-fun alt_18 () Bool
 (and (>= a18_2_till (+ 0 1))
     (<= a18_3_stop a18_2_till)
     (<= a18_3_stop a18_1_race_end)
     (or (= a18_3_stop a18_2_till) (= a18_3_stop a18_1_race_end))
     (>= a18_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a18_1_race_end a18_4_goto_point__3_0__0_0__)
     (> a18_2_till a18_1_race_end)
     (>= a18_6_time_limit_30_ (+ a18_1_race_end 3000))
     (<= a18_6_time_limit_30_ (+ a18_1_race_end 3000))
     (<= a18_7_stop a18_6_time_limit_30_)
     (<= a18_7_stop a18_5_race_end)
     (or (= a18_7_stop a18_6_time_limit_30_) (= a18_7_stop a18_5_race_end))
     (>= a18_8_look_for_door (+ a18_1_race_end 1))
     (>= a18_9_turn_to (+ a18_8_look_for_door 1))
     (>= a18_10_move (+ a18_9_turn_to 1))
     (>= a18_11_turn_to (+ a18_10_move 1))
     (>= a18_12_look_for_door (+ a18_11_turn_to 1))
     (= a18_5_race_end a18_12_look_for_door)
     (> a18_6_time_limit_30_ a18_5_race_end)
     (>= a18_14_iteration a18_5_race_end)
     (<= a18_15_stop (+ a18_14_iteration 1))
     (<= a18_15_stop (+ a18_13_race_end 1))
     (or (= a18_15_stop (+ a18_14_iteration 1))
         (= a18_15_stop (+ a18_13_race_end 1)))
     (>= a18_16_wait (+ a18_14_iteration 500))
     (<= a18_16_wait (+ a18_14_iteration 500))
     (<= a18_17_stop a18_16_wait)
     (<= a18_17_stop a18_13_race_end)
     (or (= a18_17_stop a18_16_wait) (= a18_17_stop a18_13_race_end))
     (>= a18_18_monitor_pick_up (+ a18_5_race_end 1))
     (= a18_13_race_end a18_18_monitor_pick_up)))

; alternative 19 of 38
;   #1 till (line 96, branch p1.body > p2.0): [0, a19_2_till), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a19_3_goto_point__3_0__0_0__) (active until a19_4_stop), window 1.., claims base.steer+base.throttle
;   the task ends at tick a19_1_race_end
(define-fun alt_19 () Bool
 (and (>= a19_2_till (+ 0 1))
     (>= a19_3_goto_point__3_0__0_0__ (+ 0 1))
     (<= a19_4_stop a19_3_goto_point__3_0__0_0__)
     (<= a19_4_stop a19_1_race_end)
     (or (= a19_4_stop a19_3_goto_point__3_0__0_0__)
         (= a19_4_stop a19_1_race_end))
     (= a19_1_race_end a19_2_till)
     (>= a19_3_goto_point__3_0__0_0__ a19_1_race_end)))

; alternative 20 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a20_2_till) (active until a20_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a20_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a20_1_race_end, a20_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a20_1_race_end, a20_7_look_for_door) (active until a20_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a20_7_look_for_door, a20_9_turn_to) (active until a20_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a20_9_turn_to, a20_11_move) (active until a20_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a20_11_move, a20_13_turn_to) (active until a20_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a20_13_turn_to, a20_15_look_for_door) (active until a20_16_stop), window 1..
;   #9 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a20_18_iteration, claims speaker
;   #10 wait (line 140, branch p1.body > p4.0): [a20_18_iteration, a20_20_wait) (active until a20_21_stop), window 500..500
;   #11 monitor_pick_up (line 145, branch p1.body > p4.1): [a20_5_race_end, a20_22_monitor_pick_up), window 1..
;   the task ends at tick a20_17_race_end
(define-fun alt_20 () Bool
 (and (>= a20_2_till (+ 0 1))
     (<= a20_3_stop a20_2_till)
     (<= a20_3_stop a20_1_race_end)
     (or (= a20_3_stop a20_2_till) (= a20_3_stop a20_1_race_end))
     (>= a20_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a20_1_race_end a20_4_goto_point__3_0__0_0__)
     (> a20_2_till a20_1_race_end)
     (>= a20_6_time_limit_30_ (+ a20_1_race_end 3000))
     (<= a20_6_time_limit_30_ (+ a20_1_race_end 3000))
     (>= a20_7_look_for_door (+ a20_1_race_end 1))
     (<= a20_8_stop a20_7_look_for_door)
     (<= a20_8_stop a20_5_race_end)
     (or (= a20_8_stop a20_7_look_for_door) (= a20_8_stop a20_5_race_end))
     (>= a20_9_turn_to (+ a20_7_look_for_door 1))
     (<= a20_10_stop a20_9_turn_to)
     (<= a20_10_stop a20_5_race_end)
     (or (= a20_10_stop a20_9_turn_to) (= a20_10_stop a20_5_race_end))
     (>= a20_11_move (+ a20_9_turn_to 1))
     (<= a20_12_stop a20_11_move)
     (<= a20_12_stop a20_5_race_end)
     (or (= a20_12_stop a20_11_move) (= a20_12_stop a20_5_race_end))
     (>= a20_13_turn_to (+ a20_11_move 1))
     (<= a20_14_stop a20_13_turn_to)
     (<= a20_14_stop a20_5_race_end)
     (or (= a20_14_stop a20_13_turn_to) (= a20_14_stop a20_5_race_end))
     (>= a20_15_look_for_door (+ a20_13_turn_to 1))
     (<= a20_16_stop a20_15_look_for_door)
     (<= a20_16_stop a20_5_race_end)
     (or (= a20_16_stop a20_15_look_for_door) (= a20_16_stop a20_5_race_end))
     (= a20_5_race_end a20_6_time_limit_30_)
     (>= a20_15_look_for_door a20_5_race_end)
     (>= a20_18_iteration a20_5_race_end)
     (<= a20_19_stop (+ a20_18_iteration 1))
     (<= a20_19_stop (+ a20_17_race_end 1))
     (or (= a20_19_stop (+ a20_18_iteration 1))
         (= a20_19_stop (+ a20_17_race_end 1)))
     (>= a20_20_wait (+ a20_18_iteration 500))
     (<= a20_20_wait (+ a20_18_iteration 500))
     (<= a20_21_stop a20_20_wait)
     (<= a20_21_stop a20_17_race_end)
     (or (= a20_21_stop a20_20_wait) (= a20_21_stop a20_17_race_end))
     (>= a20_22_monitor_pick_up (+ a20_5_race_end 1))
     (= a20_17_race_end a20_22_monitor_pick_up)))

; alternative 21 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a21_2_till) (active until a21_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a21_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a21_1_race_end, a21_6_time_limit_30_) (active until a21_7_stop), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a21_1_race_end, a21_8_look_for_door), window 1..
;   #5 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a21_10_iteration, claims speaker
;   #6 wait (line 140, branch p1.body > p4.0): [a21_10_iteration, a21_12_wait) (active until a21_13_stop), window 500..500
;   #7 monitor_pick_up (line 145, branch p1.body > p4.1): [a21_5_race_end, a21_14_monitor_pick_up), window 1..
;   the task ends at tick a21_9_race_end
(define-fun alt_21 () Bool
 (and (>= a21_2_till (+ 0 1))
     (<= a21_3_stop a21_2_till)
     (<= a21_3_stop a21_1_race_end)
     (or (= a21_3_stop a21_2_till) (= a21_3_stop a21_1_race_end))
     (>= a21_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a21_1_race_end a21_4_goto_point__3_0__0_0__)
     (> a21_2_till a21_1_race_end)
     (>= a21_6_time_limit_30_ (+ a21_1_race_end 3000))
     (<= a21_6_time_limit_30_ (+ a21_1_race_end 3000))
     (<= a21_7_stop a21_6_time_limit_30_)
     (<= a21_7_stop a21_5_race_end)
     (or (= a21_7_stop a21_6_time_limit_30_) (= a21_7_stop a21_5_race_end))
     (>= a21_8_look_for_door (+ a21_1_race_end 1))
     (= a21_5_race_end a21_8_look_for_door)
     (> a21_6_time_limit_30_ a21_5_race_end)
     (>= a21_10_iteration a21_5_race_end)
     (<= a21_11_stop (+ a21_10_iteration 1))
     (<= a21_11_stop (+ a21_9_race_end 1))
     (or (= a21_11_stop (+ a21_10_iteration 1))
         (= a21_11_stop (+ a21_9_race_end 1)))
     (>= a21_12_wait (+ a21_10_iteration 500))
     (<= a21_12_wait (+ a21_10_iteration 500))
     (<= a21_13_stop a21_12_wait)
     (<= a21_13_stop a21_9_race_end)
     (or (= a21_13_stop a21_12_wait) (= a21_13_stop a21_9_race_end))
     (>= a21_14_monitor_pick_up (+ a21_5_race_end 1))
     (= a21_9_race_end a21_14_monitor_pick_up)))

; alternative 22 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a22_2_till) (active until a22_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a22_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a22_1_race_end, a22_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a22_1_race_end, a22_7_look_for_door) (active until a22_8_stop), window 1..
;   #5 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a22_10_iteration, claims speaker
;   #6 wait (line 140, branch p1.body > p4.0): [a22_10_iteration, a22_12_wait) (active until a22_13_stop), window 500..500
;   #7 monitor_pick_up (line 145, branch p1.body > p4.1): [a22_5_race_end, a22_14_monitor_pick_up), window 1..
;   the task ends at tick a22_9_race_end
(define-fun alt_22 () Bool
 (and (>= a22_2_till (+ 0 1))
     (<= a22_3_stop a22_2_till)
     (<= a22_3_stop a22_1_race_end)
     (or (= a22_3_stop a22_2_till) (= a22_3_stop a22_1_race_end))
     (>= a22_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a22_1_race_end a22_4_goto_point__3_0__0_0__)
     (> a22_2_till a22_1_race_end)
     (>= a22_6_time_limit_30_ (+ a22_1_race_end 3000))
     (<= a22_6_time_limit_30_ (+ a22_1_race_end 3000))
     (>= a22_7_look_for_door (+ a22_1_race_end 1))
     (<= a22_8_stop a22_7_look_for_door)
     (<= a22_8_stop a22_5_race_end)
     (or (= a22_8_stop a22_7_look_for_door) (= a22_8_stop a22_5_race_end))
     (= a22_5_race_end a22_6_time_limit_30_)
     (>= a22_7_look_for_door a22_5_race_end)
     (>= a22_10_iteration a22_5_race_end)
     (<= a22_11_stop (+ a22_10_iteration 1))
     (<= a22_11_stop (+ a22_9_race_end 1))
     (or (= a22_11_stop (+ a22_10_iteration 1))
         (= a22_11_stop (+ a22_9_race_end 1)))
     (>= a22_12_wait (+ a22_10_iteration 500))
     (<= a22_12_wait (+ a22_10_iteration 500))
     (<= a22_13_stop a22_12_wait)
     (<= a22_13_stop a22_9_race_end)
     (or (= a22_13_stop a22_12_wait) (= a22_13_stop a22_9_race_end))
     (>= a22_14_monitor_pick_up (+ a22_5_race_end 1))
     (= a22_9_race_end a22_14_monitor_pick_up)))

; alternative 23 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a23_2_till) (active until a23_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a23_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a23_1_race_end, a23_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a23_1_race_end, a23_7_look_for_door) (active until a23_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a23_7_look_for_door, a23_9_turn_to) (active until a23_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a23_9_turn_to, a23_11_move) (active until a23_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a23_11_move, a23_13_turn_to) (active until a23_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a23_15_iteration, a23_16_look_for_door) (active until a23_17_stop), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a23_16_look_for_door, a23_18_turn_to) (active until a23_19_stop), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a23_18_turn_to, a23_20_move) (active until a23_21_stop), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a23_20_move, a23_22_turn_to) (active until a23_23_stop), window 1.., claims base.steer+base.throttle
;   #12 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a23_25_iteration, claims speaker
;   #13 wait (line 140, branch p1.body > p4.0): [a23_25_iteration, a23_27_wait) (active until a23_28_stop), window 500..500
;   #14 monitor_pick_up (line 145, branch p1.body > p4.1): [a23_5_race_end, a23_29_monitor_pick_up), window 1..
;   the task ends at tick a23_24_race_end
(define-fun alt_23 () Bool
 (and (>= a23_2_till (+ 0 1))
     (<= a23_3_stop a23_2_till)
     (<= a23_3_stop a23_1_race_end)
     (or (= a23_3_stop a23_2_till) (= a23_3_stop a23_1_race_end))
     (>= a23_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a23_1_race_end a23_4_goto_point__3_0__0_0__)
     (> a23_2_till a23_1_race_end)
     (>= a23_6_time_limit_30_ (+ a23_1_race_end 3000))
     (<= a23_6_time_limit_30_ (+ a23_1_race_end 3000))
     (>= a23_7_look_for_door (+ a23_1_race_end 1))
     (<= a23_8_stop a23_7_look_for_door)
     (<= a23_8_stop a23_5_race_end)
     (or (= a23_8_stop a23_7_look_for_door) (= a23_8_stop a23_5_race_end))
     (>= a23_9_turn_to (+ a23_7_look_for_door 1))
     (<= a23_10_stop a23_9_turn_to)
     (<= a23_10_stop a23_5_race_end)
     (or (= a23_10_stop a23_9_turn_to) (= a23_10_stop a23_5_race_end))
     (>= a23_11_move (+ a23_9_turn_to 1))
     (<= a23_12_stop a23_11_move)
     (<= a23_12_stop a23_5_race_end)
     (or (= a23_12_stop a23_11_move) (= a23_12_stop a23_5_race_end))
     (>= a23_13_turn_to (+ a23_11_move 1))
     (<= a23_14_stop a23_13_turn_to)
     (<= a23_14_stop a23_5_race_end)
     (or (= a23_14_stop a23_13_turn_to) (= a23_14_stop a23_5_race_end))
     (>= a23_15_iteration a23_13_turn_to)
     (>= a23_16_look_for_door (+ a23_15_iteration 1))
     (<= a23_17_stop a23_16_look_for_door)
     (<= a23_17_stop a23_5_race_end)
     (or (= a23_17_stop a23_16_look_for_door) (= a23_17_stop a23_5_race_end))
     (>= a23_18_turn_to (+ a23_16_look_for_door 1))
     (<= a23_19_stop a23_18_turn_to)
     (<= a23_19_stop a23_5_race_end)
     (or (= a23_19_stop a23_18_turn_to) (= a23_19_stop a23_5_race_end))
     (>= a23_20_move (+ a23_18_turn_to 1))
     (<= a23_21_stop a23_20_move)
     (<= a23_21_stop a23_5_race_end)
     (or (= a23_21_stop a23_20_move) (= a23_21_stop a23_5_race_end))
     (>= a23_22_turn_to (+ a23_20_move 1))
     (<= a23_23_stop a23_22_turn_to)
     (<= a23_23_stop a23_5_race_end)
     (or (= a23_23_stop a23_22_turn_to) (= a23_23_stop a23_5_race_end))
     (= a23_5_race_end a23_6_time_limit_30_)
     (>= a23_25_iteration a23_5_race_end)
     (<= a23_26_stop (+ a23_25_iteration 1))
     (<= a23_26_stop (+ a23_24_race_end 1))
     (or (= a23_26_stop (+ a23_25_iteration 1))
         (= a23_26_stop (+ a23_24_race_end 1)))
     (>= a23_27_wait (+ a23_25_iteration 500))
     (<= a23_27_wait (+ a23_25_iteration 500))
     (<= a23_28_stop a23_27_wait)
     (<= a23_28_stop a23_24_race_end)
     (or (= a23_28_stop a23_27_wait) (= a23_28_stop a23_24_race_end))
     (>= a23_29_monitor_pick_up (+ a23_5_race_end 1))
     (= a23_24_race_end a23_29_monitor_pick_up)))

; alternative 24 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a24_2_till) (active until a24_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a24_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a24_1_race_end, a24_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a24_1_race_end, a24_7_look_for_door) (active until a24_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a24_7_look_for_door, a24_9_turn_to) (active until a24_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a24_9_turn_to, a24_11_move) (active until a24_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a24_11_move, a24_13_turn_to) (active until a24_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a24_15_iteration, a24_16_look_for_door) (active until a24_17_stop), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a24_16_look_for_door, a24_18_turn_to) (active until a24_19_stop), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a24_18_turn_to, a24_20_move) (active until a24_21_stop), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a24_20_move, a24_22_turn_to) (active until a24_23_stop), window 1.., claims base.steer+base.throttle
;   #12 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a24_25_iteration, claims speaker
;   #13 wait (line 140, branch p1.body > p4.0): [a24_25_iteration, a24_27_wait) (active until a24_28_stop), window 500..500
;   #14 monitor_pick_up (line 145, branch p1.body > p4.1): [a24_5_race_end, a24_29_monitor_pick_up), window 1..
;   the task ends at tick a24_24_race_end
(define-fun alt_24 () Bool
 (and (>= a24_2_till (+ 0 1))
     (<= a24_3_stop a24_2_till)
     (<= a24_3_stop a24_1_race_end)
     (or (= a24_3_stop a24_2_till) (= a24_3_stop a24_1_race_end))
     (>= a24_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a24_1_race_end a24_4_goto_point__3_0__0_0__)
     (> a24_2_till a24_1_race_end)
     (>= a24_6_time_limit_30_ (+ a24_1_race_end 3000))
     (<= a24_6_time_limit_30_ (+ a24_1_race_end 3000))
     (>= a24_7_look_for_door (+ a24_1_race_end 1))
     (<= a24_8_stop a24_7_look_for_door)
     (<= a24_8_stop a24_5_race_end)
     (or (= a24_8_stop a24_7_look_for_door) (= a24_8_stop a24_5_race_end))
     (>= a24_9_turn_to (+ a24_7_look_for_door 1))
     (<= a24_10_stop a24_9_turn_to)
     (<= a24_10_stop a24_5_race_end)
     (or (= a24_10_stop a24_9_turn_to) (= a24_10_stop a24_5_race_end))
     (>= a24_11_move (+ a24_9_turn_to 1))
     (<= a24_12_stop a24_11_move)
     (<= a24_12_stop a24_5_race_end)
     (or (= a24_12_stop a24_11_move) (= a24_12_stop a24_5_race_end))
     (>= a24_13_turn_to (+ a24_11_move 1))
     (<= a24_14_stop a24_13_turn_to)
     (<= a24_14_stop a24_5_race_end)
     (or (= a24_14_stop a24_13_turn_to) (= a24_14_stop a24_5_race_end))
     (>= a24_15_iteration a24_13_turn_to)
     (>= a24_16_look_for_door (+ a24_15_iteration 1))
     (<= a24_17_stop a24_16_look_for_door)
     (<= a24_17_stop a24_5_race_end)
     (or (= a24_17_stop a24_16_look_for_door) (= a24_17_stop a24_5_race_end))
     (>= a24_18_turn_to (+ a24_16_look_for_door 1))
     (<= a24_19_stop a24_18_turn_to)
     (<= a24_19_stop a24_5_race_end)
     (or (= a24_19_stop a24_18_turn_to) (= a24_19_stop a24_5_race_end))
     (>= a24_20_move (+ a24_18_turn_to 1))
     (<= a24_21_stop a24_20_move)
     (<= a24_21_stop a24_5_race_end)
     (or (= a24_21_stop a24_20_move) (= a24_21_stop a24_5_race_end))
     (>= a24_22_turn_to (+ a24_20_move 1))
     (<= a24_23_stop a24_22_turn_to)
     (<= a24_23_stop a24_5_race_end)
     (or (= a24_23_stop a24_22_turn_to) (= a24_23_stop a24_5_race_end))
     (= a24_5_race_end a24_6_time_limit_30_)
     (>= a24_25_iteration a24_5_race_end)
     (<= a24_26_stop (+ a24_25_iteration 1))
     (<= a24_26_stop (+ a24_24_race_end 1))
     (or (= a24_26_stop (+ a24_25_iteration 1))
         (= a24_26_stop (+ a24_24_race_end 1)))
     (>= a24_27_wait (+ a24_25_iteration 500))
     (<= a24_27_wait (+ a24_25_iteration 500))
     (<= a24_28_stop a24_27_wait)
     (<= a24_28_stop a24_24_race_end)
     (or (= a24_28_stop a24_27_wait) (= a24_28_stop a24_24_race_end))
     (>= a24_29_monitor_pick_up (+ a24_5_race_end 1))
     (= a24_24_race_end a24_29_monitor_pick_up)))

; alternative 25 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a25_2_till) (active until a25_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a25_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a25_1_race_end, a25_6_time_limit_30_) (active until a25_7_stop), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a25_1_race_end, a25_8_look_for_door), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a25_8_look_for_door, a25_9_turn_to), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a25_9_turn_to, a25_10_move), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a25_10_move, a25_11_turn_to), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a25_12_round, a25_13_look_for_door), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a25_13_look_for_door, a25_14_turn_to), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a25_14_turn_to, a25_15_move), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a25_15_move, a25_16_turn_to), window 1.., claims base.steer+base.throttle
;   #12 look_for_door (line 107, branch p1.body > p3.1): [a25_17_after_rounds, a25_18_look_for_door), window 1..
;   #13 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a25_20_iteration, claims speaker
;   #14 wait (line 140, branch p1.body > p4.0): [a25_20_iteration, a25_22_wait) (active until a25_23_stop), window 500..500
;   #15 monitor_pick_up (line 145, branch p1.body > p4.1): [a25_5_race_end, a25_24_monitor_pick_up), window 1..
;   the task ends at tick a25_19_race_end
(define-fun alt_25 () Bool
 (and (>= a25_2_till (+ 0 1))
     (<= a25_3_stop a25_2_till)
     (<= a25_3_stop a25_1_race_end)
     (or (= a25_3_stop a25_2_till) (= a25_3_stop a25_1_race_end))
     (>= a25_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a25_1_race_end a25_4_goto_point__3_0__0_0__)
     (> a25_2_till a25_1_race_end)
     (>= a25_6_time_limit_30_ (+ a25_1_race_end 3000))
     (<= a25_6_time_limit_30_ (+ a25_1_race_end 3000))
     (<= a25_7_stop a25_6_time_limit_30_)
     (<= a25_7_stop a25_5_race_end)
     (or (= a25_7_stop a25_6_time_limit_30_) (= a25_7_stop a25_5_race_end))
     (>= a25_8_look_for_door (+ a25_1_race_end 1))
     (>= a25_9_turn_to (+ a25_8_look_for_door 1))
     (>= a25_10_move (+ a25_9_turn_to 1))
     (>= a25_11_turn_to (+ a25_10_move 1))
     (>= a25_12_round a25_11_turn_to)
     (>= a25_13_look_for_door (+ a25_12_round 1))
     (>= a25_14_turn_to (+ a25_13_look_for_door 1))
     (>= a25_15_move (+ a25_14_turn_to 1))
     (>= a25_16_turn_to (+ a25_15_move 1))
     (>= a25_17_after_rounds a25_16_turn_to)
     (>= a25_18_look_for_door (+ a25_17_after_rounds 1))
     (= a25_5_race_end a25_18_look_for_door)
     (> a25_6_time_limit_30_ a25_5_race_end)
     (>= a25_20_iteration a25_5_race_end)
     (<= a25_21_stop (+ a25_20_iteration 1))
     (<= a25_21_stop (+ a25_19_race_end 1))
     (or (= a25_21_stop (+ a25_20_iteration 1))
         (= a25_21_stop (+ a25_19_race_end 1)))
     (>= a25_22_wait (+ a25_20_iteration 500))
     (<= a25_22_wait (+ a25_20_iteration 500))
     (<= a25_23_stop a25_22_wait)
     (<= a25_23_stop a25_19_race_end)
     (or (= a25_23_stop a25_22_wait) (= a25_23_stop a25_19_race_end))
     (>= a25_24_monitor_pick_up (+ a25_5_race_end 1))
     (= a25_19_race_end a25_24_monitor_pick_up)))

; alternative 26 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a26_2_till) (active until a26_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a26_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a26_1_race_end, a26_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a26_1_race_end, a26_7_look_for_door) (active until a26_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a26_7_look_for_door, a26_9_turn_to) (active until a26_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a26_9_turn_to, a26_11_move) (active until a26_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a26_11_move, a26_13_turn_to) (active until a26_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a26_15_round, a26_16_look_for_door) (active until a26_17_stop), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a26_16_look_for_door, a26_18_turn_to) (active until a26_19_stop), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a26_18_turn_to, a26_20_move) (active until a26_21_stop), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a26_20_move, a26_22_turn_to) (active until a26_23_stop), window 1.., claims base.steer+base.throttle
;   #12 look_for_door (line 107, branch p1.body > p3.1): [a26_24_after_rounds, a26_25_look_for_door) (active until a26_26_stop), window 1..
;   #13 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a26_28_iteration, claims speaker
;   #14 wait (line 140, branch p1.body > p4.0): [a26_28_iteration, a26_30_wait) (active until a26_31_stop), window 500..500
;   #15 monitor_pick_up (line 145, branch p1.body > p4.1): [a26_5_race_end, a26_32_monitor_pick_up), window 1..
;   the task ends at tick a26_27_race_end
(define-fun alt_26 () Bool
 (and (>= a26_2_till (+ 0 1))
     (<= a26_3_stop a26_2_till)
     (<= a26_3_stop a26_1_race_end)
     (or (= a26_3_stop a26_2_till) (= a26_3_stop a26_1_race_end))
     (>= a26_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a26_1_race_end a26_4_goto_point__3_0__0_0__)
     (> a26_2_till a26_1_race_end)
     (>= a26_6_time_limit_30_ (+ a26_1_race_end 3000))
     (<= a26_6_time_limit_30_ (+ a26_1_race_end 3000))
     (>= a26_7_look_for_door (+ a26_1_race_end 1))
     (<= a26_8_stop a26_7_look_for_door)
     (<= a26_8_stop a26_5_race_end)
     (or (= a26_8_stop a26_7_look_for_door) (= a26_8_stop a26_5_race_end))
     (>= a26_9_turn_to (+ a26_7_look_for_door 1))
     (<= a26_10_stop a26_9_turn_to)
     (<= a26_10_stop a26_5_race_end)
     (or (= a26_10_stop a26_9_turn_to) (= a26_10_stop a26_5_race_end))
     (>= a26_11_move (+ a26_9_turn_to 1))
     (<= a26_12_stop a26_11_move)
     (<= a26_12_stop a26_5_race_end)
     (or (= a26_12_stop a26_11_move) (= a26_12_stop a26_5_race_end))
     (>= a26_13_turn_to (+ a26_11_move 1))
     (<= a26_14_stop a26_13_turn_to)
     (<= a26_14_stop a26_5_race_end)
     (or (= a26_14_stop a26_13_turn_to) (= a26_14_stop a26_5_race_end))
     (>= a26_15_round a26_13_turn_to)
     (>= a26_16_look_for_door (+ a26_15_round 1))
     (<= a26_17_stop a26_16_look_for_door)
     (<= a26_17_stop a26_5_race_end)
     (or (= a26_17_stop a26_16_look_for_door) (= a26_17_stop a26_5_race_end))
     (>= a26_18_turn_to (+ a26_16_look_for_door 1))
     (<= a26_19_stop a26_18_turn_to)
     (<= a26_19_stop a26_5_race_end)
     (or (= a26_19_stop a26_18_turn_to) (= a26_19_stop a26_5_race_end))
     (>= a26_20_move (+ a26_18_turn_to 1))
     (<= a26_21_stop a26_20_move)
     (<= a26_21_stop a26_5_race_end)
     (or (= a26_21_stop a26_20_move) (= a26_21_stop a26_5_race_end))
     (>= a26_22_turn_to (+ a26_20_move 1))
     (<= a26_23_stop a26_22_turn_to)
     (<= a26_23_stop a26_5_race_end)
     (or (= a26_23_stop a26_22_turn_to) (= a26_23_stop a26_5_race_end))
     (>= a26_24_after_rounds a26_22_turn_to)
     (>= a26_25_look_for_door (+ a26_24_after_rounds 1))
     (<= a26_26_stop a26_25_look_for_door)
     (<= a26_26_stop a26_5_race_end)
     (or (= a26_26_stop a26_25_look_for_door) (= a26_26_stop a26_5_race_end))
     (= a26_5_race_end a26_6_time_limit_30_)
     (>= a26_25_look_for_door a26_5_race_end)
     (>= a26_28_iteration a26_5_race_end)
     (<= a26_29_stop (+ a26_28_iteration 1))
     (<= a26_29_stop (+ a26_27_race_end 1))
     (or (= a26_29_stop (+ a26_28_iteration 1))
         (= a26_29_stop (+ a26_27_race_end 1)))
     (>= a26_30_wait (+ a26_28_iteration 500))
     (<= a26_30_wait (+ a26_28_iteration 500))
     (<= a26_31_stop a26_30_wait)
     (<= a26_31_stop a26_27_race_end)
     (or (= a26_31_stop a26_30_wait) (= a26_31_stop a26_27_race_end))
     (>= a26_32_monitor_pick_up (+ a26_5_race_end 1))
     (= a26_27_race_end a26_32_monitor_pick_up)))

; alternative 27 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a27_2_till) (active until a27_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a27_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a27_1_race_end, a27_6_time_limit_30_) (active until a27_7_stop), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a27_1_race_end, a27_8_look_for_door), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a27_8_look_for_door, a27_9_turn_to), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a27_9_turn_to, a27_10_move), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a27_10_move, a27_11_turn_to), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a27_12_round, a27_13_look_for_door), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a27_13_look_for_door, a27_14_turn_to), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a27_14_turn_to, a27_15_move), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a27_15_move, a27_16_turn_to), window 1.., claims base.steer+base.throttle
;   #12 look_for_door (line 107, branch p1.body > p3.1): [a27_17_after_rounds, a27_18_look_for_door), window 1..
;   #13 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a27_20_iteration, claims speaker
;   #14 wait (line 140, branch p1.body > p4.0): [a27_20_iteration, a27_22_wait) (active until a27_23_stop), window 500..500
;   #15 monitor_pick_up (line 145, branch p1.body > p4.1): [a27_5_race_end, a27_24_monitor_pick_up), window 1..
;   the task ends at tick a27_19_race_end
(define-fun alt_27 () Bool
 (and (>= a27_2_till (+ 0 1))
     (<= a27_3_stop a27_2_till)
     (<= a27_3_stop a27_1_race_end)
     (or (= a27_3_stop a27_2_till) (= a27_3_stop a27_1_race_end))
     (>= a27_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a27_1_race_end a27_4_goto_point__3_0__0_0__)
     (> a27_2_till a27_1_race_end)
     (>= a27_6_time_limit_30_ (+ a27_1_race_end 3000))
     (<= a27_6_time_limit_30_ (+ a27_1_race_end 3000))
     (<= a27_7_stop a27_6_time_limit_30_)
     (<= a27_7_stop a27_5_race_end)
     (or (= a27_7_stop a27_6_time_limit_30_) (= a27_7_stop a27_5_race_end))
     (>= a27_8_look_for_door (+ a27_1_race_end 1))
     (>= a27_9_turn_to (+ a27_8_look_for_door 1))
     (>= a27_10_move (+ a27_9_turn_to 1))
     (>= a27_11_turn_to (+ a27_10_move 1))
     (>= a27_12_round a27_11_turn_to)
     (>= a27_13_look_for_door (+ a27_12_round 1))
     (>= a27_14_turn_to (+ a27_13_look_for_door 1))
     (>= a27_15_move (+ a27_14_turn_to 1))
     (>= a27_16_turn_to (+ a27_15_move 1))
     (>= a27_17_after_rounds a27_16_turn_to)
     (>= a27_18_look_for_door (+ a27_17_after_rounds 1))
     (= a27_5_race_end a27_18_look_for_door)
     (> a27_6_time_limit_30_ a27_5_race_end)
     (>= a27_20_iteration a27_5_race_end)
     (<= a27_21_stop (+ a27_20_iteration 1))
     (<= a27_21_stop (+ a27_19_race_end 1))
     (or (= a27_21_stop (+ a27_20_iteration 1))
         (= a27_21_stop (+ a27_19_race_end 1)))
     (>= a27_22_wait (+ a27_20_iteration 500))
     (<= a27_22_wait (+ a27_20_iteration 500))
     (<= a27_23_stop a27_22_wait)
     (<= a27_23_stop a27_19_race_end)
     (or (= a27_23_stop a27_22_wait) (= a27_23_stop a27_19_race_end))
     (>= a27_24_monitor_pick_up (+ a27_5_race_end 1))
     (= a27_19_race_end a27_24_monitor_pick_up)))

; alternative 28 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a28_2_till) (active until a28_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a28_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a28_1_race_end, a28_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a28_1_race_end, a28_7_look_for_door) (active until a28_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a28_7_look_for_door, a28_9_turn_to) (active until a28_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a28_9_turn_to, a28_11_move) (active until a28_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a28_11_move, a28_13_turn_to) (active until a28_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a28_15_round, a28_16_look_for_door) (active until a28_17_stop), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a28_16_look_for_door, a28_18_turn_to) (active until a28_19_stop), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a28_18_turn_to, a28_20_move) (active until a28_21_stop), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a28_20_move, a28_22_turn_to) (active until a28_23_stop), window 1.., claims base.steer+base.throttle
;   #12 look_for_door (line 107, branch p1.body > p3.1): [a28_24_after_rounds, a28_25_look_for_door) (active until a28_26_stop), window 1..
;   #13 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a28_28_iteration, claims speaker
;   #14 wait (line 140, branch p1.body > p4.0): [a28_28_iteration, a28_30_wait) (active until a28_31_stop), window 500..500
;   #15 monitor_pick_up (line 145, branch p1.body > p4.1): [a28_5_race_end, a28_32_monitor_pick_up), window 1..
;   the task ends at tick a28_27_race_end
(define-fun alt_28 () Bool
 (and (>= a28_2_till (+ 0 1))
     (<= a28_3_stop a28_2_till)
     (<= a28_3_stop a28_1_race_end)
     (or (= a28_3_stop a28_2_till) (= a28_3_stop a28_1_race_end))
     (>= a28_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a28_1_race_end a28_4_goto_point__3_0__0_0__)
     (> a28_2_till a28_1_race_end)
     (>= a28_6_time_limit_30_ (+ a28_1_race_end 3000))
     (<= a28_6_time_limit_30_ (+ a28_1_race_end 3000))
     (>= a28_7_look_for_door (+ a28_1_race_end 1))
     (<= a28_8_stop a28_7_look_for_door)
     (<= a28_8_stop a28_5_race_end)
     (or (= a28_8_stop a28_7_look_for_door) (= a28_8_stop a28_5_race_end))
     (>= a28_9_turn_to (+ a28_7_look_for_door 1))
     (<= a28_10_stop a28_9_turn_to)
     (<= a28_10_stop a28_5_race_end)
     (or (= a28_10_stop a28_9_turn_to) (= a28_10_stop a28_5_race_end))
     (>= a28_11_move (+ a28_9_turn_to 1))
     (<= a28_12_stop a28_11_move)
     (<= a28_12_stop a28_5_race_end)
     (or (= a28_12_stop a28_11_move) (= a28_12_stop a28_5_race_end))
     (>= a28_13_turn_to (+ a28_11_move 1))
     (<= a28_14_stop a28_13_turn_to)
     (<= a28_14_stop a28_5_race_end)
     (or (= a28_14_stop a28_13_turn_to) (= a28_14_stop a28_5_race_end))
     (>= a28_15_round a28_13_turn_to)
     (>= a28_16_look_for_door (+ a28_15_round 1))
     (<= a28_17_stop a28_16_look_for_door)
     (<= a28_17_stop a28_5_race_end)
     (or (= a28_17_stop a28_16_look_for_door) (= a28_17_stop a28_5_race_end))
     (>= a28_18_turn_to (+ a28_16_look_for_door 1))
     (<= a28_19_stop a28_18_turn_to)
     (<= a28_19_stop a28_5_race_end)
     (or (= a28_19_stop a28_18_turn_to) (= a28_19_stop a28_5_race_end))
     (>= a28_20_move (+ a28_18_turn_to 1))
     (<= a28_21_stop a28_20_move)
     (<= a28_21_stop a28_5_race_end)
     (or (= a28_21_stop a28_20_move) (= a28_21_stop a28_5_race_end))
     (>= a28_22_turn_to (+ a28_20_move 1))
     (<= a28_23_stop a28_22_turn_to)
     (<= a28_23_stop a28_5_race_end)
     (or (= a28_23_stop a28_22_turn_to) (= a28_23_stop a28_5_race_end))
     (>= a28_24_after_rounds a28_22_turn_to)
     (>= a28_25_look_for_door (+ a28_24_after_rounds 1))
     (<= a28_26_stop a28_25_look_for_door)
     (<= a28_26_stop a28_5_race_end)
     (or (= a28_26_stop a28_25_look_for_door) (= a28_26_stop a28_5_race_end))
     (= a28_5_race_end a28_6_time_limit_30_)
     (>= a28_25_look_for_door a28_5_race_end)
     (>= a28_28_iteration a28_5_race_end)
     (<= a28_29_stop (+ a28_28_iteration 1))
     (<= a28_29_stop (+ a28_27_race_end 1))
     (or (= a28_29_stop (+ a28_28_iteration 1))
         (= a28_29_stop (+ a28_27_race_end 1)))
     (>= a28_30_wait (+ a28_28_iteration 500))
     (<= a28_30_wait (+ a28_28_iteration 500))
     (<= a28_31_stop a28_30_wait)
     (<= a28_31_stop a28_27_race_end)
     (or (= a28_31_stop a28_30_wait) (= a28_31_stop a28_27_race_end))
     (>= a28_32_monitor_pick_up (+ a28_5_race_end 1))
     (= a28_27_race_end a28_32_monitor_pick_up)))

; alternative 29 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a29_2_till) (active until a29_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a29_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a29_1_race_end, a29_6_time_limit_30_) (active until a29_7_stop), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a29_1_race_end, a29_8_look_for_door), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a29_8_look_for_door, a29_9_turn_to), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a29_9_turn_to, a29_10_move), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a29_10_move, a29_11_turn_to), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a29_11_turn_to, a29_12_look_for_door), window 1..
;   #9 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a29_14_iteration, claims speaker
;   #10 wait (line 140, branch p1.body > p4.0): [a29_14_iteration, a29_16_wait) (active until a29_17_stop), window 500..500
;   #11 monitor_pick_up (line 145, branch p1.body > p4.1): [a29_5_race_end, a29_18_monitor_pick_up), window 1..
;   the task ends at tick a29_13_race_end
(define-fun alt_29 () Bool
 (and (>= a29_2_till (+ 0 1))
     (<= a29_3_stop a29_2_till)
     (<= a29_3_stop a29_1_race_end)
     (or (= a29_3_stop a29_2_till) (= a29_3_stop a29_1_race_end))
     (>= a29_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a29_1_race_end a29_4_goto_point__3_0__0_0__)
     (> a29_2_till a29_1_race_end)
     (>= a29_6_time_limit_30_ (+ a29_1_race_end 3000))
     (<= a29_6_time_limit_30_ (+ a29_1_race_end 3000))
     (<= a29_7_stop a29_6_time_limit_30_)
     (<= a29_7_stop a29_5_race_end)
     (or (= a29_7_stop a29_6_time_limit_30_) (= a29_7_stop a29_5_race_end))
     (>= a29_8_look_for_door (+ a29_1_race_end 1))
     (>= a29_9_turn_to (+ a29_8_look_for_door 1))
     (>= a29_10_move (+ a29_9_turn_to 1))
     (>= a29_11_turn_to (+ a29_10_move 1))
     (>= a29_12_look_for_door (+ a29_11_turn_to 1))
     (= a29_5_race_end a29_12_look_for_door)
     (> a29_6_time_limit_30_ a29_5_race_end)
     (>= a29_14_iteration a29_5_race_end)
     (<= a29_15_stop (+ a29_14_iteration 1))
     (<= a29_15_stop (+ a29_13_race_end 1))
     (or (= a29_15_stop (+ a29_14_iteration 1))
         (= a29_15_stop (+ a29_13_race_end 1)))
     (>= a29_16_wait (+ a29_14_iteration 500))
     (<= a29_16_wait (+ a29_14_iteration 500))
     (<= a29_17_stop a29_16_wait)
     (<= a29_17_stop a29_13_race_end)
     (or (= a29_17_stop a29_16_wait) (= a29_17_stop a29_13_race_end))
     (>= a29_18_monitor_pick_up (+ a29_5_race_end 1))
     (= a29_13_race_end a29_18_monitor_pick_up)))

; alternative 30 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a30_2_till) (active until a30_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a30_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a30_1_race_end, a30_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a30_1_race_end, a30_7_look_for_door) (active until a30_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a30_7_look_for_door, a30_9_turn_to) (active until a30_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a30_9_turn_to, a30_11_move) (active until a30_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a30_11_move, a30_13_turn_to) (active until a30_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a30_13_turn_to, a30_15_look_for_door) (active until a30_16_stop), window 1..
;   #9 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a30_18_iteration, claims speaker
;   #10 wait (line 140, branch p1.body > p4.0): [a30_18_iteration, a30_20_wait) (active until a30_21_stop), window 500..500
;   #11 monitor_pick_up (line 145, branch p1.body > p4.1): [a30_5_race_end, a30_22_monitor_pick_up), window 1..
;   the task ends at tick a30_17_race_end
(define-fun alt_30 () Bool
 (and (>= a30_2_till (+ 0 1))
     (<= a30_3_stop a30_2_till)
     (<= a30_3_stop a30_1_race_end)
     (or (= a30_3_stop a30_2_till) (= a30_3_stop a30_1_race_end))
     (>= a30_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a30_1_race_end a30_4_goto_point__3_0__0_0__)
     (> a30_2_till a30_1_race_end)
     (>= a30_6_time_limit_30_ (+ a30_1_race_end 3000))
     (<= a30_6_time_limit_30_ (+ a30_1_race_end 3000))
     (>= a30_7_look_for_door (+ a30_1_race_end 1))
     (<= a30_8_stop a30_7_look_for_door)
     (<= a30_8_stop a30_5_race_end)
     (or (= a30_8_stop a30_7_look_for_door) (= a30_8_stop a30_5_race_end))
     (>= a30_9_turn_to (+ a30_7_look_for_door 1))
     (<= a30_10_stop a30_9_turn_to)
     (<= a30_10_stop a30_5_race_end)
     (or (= a30_10_stop a30_9_turn_to) (= a30_10_stop a30_5_race_end))
     (>= a30_11_move (+ a30_9_turn_to 1))
     (<= a30_12_stop a30_11_move)
     (<= a30_12_stop a30_5_race_end)
     (or (= a30_12_stop a30_11_move) (= a30_12_stop a30_5_race_end))
     (>= a30_13_turn_to (+ a30_11_move 1))
     (<= a30_14_stop a30_13_turn_to)
     (<= a30_14_stop a30_5_race_end)
     (or (= a30_14_stop a30_13_turn_to) (= a30_14_stop a30_5_race_end))
     (>= a30_15_look_for_door (+ a30_13_turn_to 1))
     (<= a30_16_stop a30_15_look_for_door)
     (<= a30_16_stop a30_5_race_end)
     (or (= a30_16_stop a30_15_look_for_door) (= a30_16_stop a30_5_race_end))
     (= a30_5_race_end a30_6_time_limit_30_)
     (>= a30_15_look_for_door a30_5_race_end)
     (>= a30_18_iteration a30_5_race_end)
     (<= a30_19_stop (+ a30_18_iteration 1))
     (<= a30_19_stop (+ a30_17_race_end 1))
     (or (= a30_19_stop (+ a30_18_iteration 1))
         (= a30_19_stop (+ a30_17_race_end 1)))
     (>= a30_20_wait (+ a30_18_iteration 500))
     (<= a30_20_wait (+ a30_18_iteration 500))
     (<= a30_21_stop a30_20_wait)
     (<= a30_21_stop a30_17_race_end)
     (or (= a30_21_stop a30_20_wait) (= a30_21_stop a30_17_race_end))
     (>= a30_22_monitor_pick_up (+ a30_5_race_end 1))
     (= a30_17_race_end a30_22_monitor_pick_up)))

; alternative 31 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a31_2_till) (active until a31_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a31_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a31_1_race_end, a31_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a31_1_race_end, a31_7_look_for_door) (active until a31_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a31_7_look_for_door, a31_9_turn_to) (active until a31_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a31_9_turn_to, a31_11_move) (active until a31_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a31_11_move, a31_13_turn_to) (active until a31_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a31_15_iteration, a31_16_look_for_door) (active until a31_17_stop), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a31_16_look_for_door, a31_18_turn_to) (active until a31_19_stop), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a31_18_turn_to, a31_20_move) (active until a31_21_stop), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a31_20_move, a31_22_turn_to) (active until a31_23_stop), window 1.., claims base.steer+base.throttle
;   #12 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a31_25_iteration, claims speaker
;   #13 wait (line 140, branch p1.body > p4.0): [a31_25_iteration, a31_27_wait) (active until a31_28_stop), window 500..500
;   #14 monitor_pick_up (line 145, branch p1.body > p4.1): [a31_5_race_end, a31_29_monitor_pick_up), window 1..
;   the task ends at tick a31_24_race_end
(define-fun alt_31 () Bool
 (and (>= a31_2_till (+ 0 1))
     (<= a31_3_stop a31_2_till)
     (<= a31_3_stop a31_1_race_end)
     (or (= a31_3_stop a31_2_till) (= a31_3_stop a31_1_race_end))
     (>= a31_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a31_1_race_end a31_4_goto_point__3_0__0_0__)
     (> a31_2_till a31_1_race_end)
     (>= a31_6_time_limit_30_ (+ a31_1_race_end 3000))
     (<= a31_6_time_limit_30_ (+ a31_1_race_end 3000))
     (>= a31_7_look_for_door (+ a31_1_race_end 1))
     (<= a31_8_stop a31_7_look_for_door)
     (<= a31_8_stop a31_5_race_end)
     (or (= a31_8_stop a31_7_look_for_door) (= a31_8_stop a31_5_race_end))
     (>= a31_9_turn_to (+ a31_7_look_for_door 1))
     (<= a31_10_stop a31_9_turn_to)
     (<= a31_10_stop a31_5_race_end)
     (or (= a31_10_stop a31_9_turn_to) (= a31_10_stop a31_5_race_end))
     (>= a31_11_move (+ a31_9_turn_to 1))
     (<= a31_12_stop a31_11_move)
     (<= a31_12_stop a31_5_race_end)
     (or (= a31_12_stop a31_11_move) (= a31_12_stop a31_5_race_end))
     (>= a31_13_turn_to (+ a31_11_move 1))
     (<= a31_14_stop a31_13_turn_to)
     (<= a31_14_stop a31_5_race_end)
     (or (= a31_14_stop a31_13_turn_to) (= a31_14_stop a31_5_race_end))
     (>= a31_15_iteration a31_13_turn_to)
     (>= a31_16_look_for_door (+ a31_15_iteration 1))
     (<= a31_17_stop a31_16_look_for_door)
     (<= a31_17_stop a31_5_race_end)
     (or (= a31_17_stop a31_16_look_for_door) (= a31_17_stop a31_5_race_end))
     (>= a31_18_turn_to (+ a31_16_look_for_door 1))
     (<= a31_19_stop a31_18_turn_to)
     (<= a31_19_stop a31_5_race_end)
     (or (= a31_19_stop a31_18_turn_to) (= a31_19_stop a31_5_race_end))
     (>= a31_20_move (+ a31_18_turn_to 1))
     (<= a31_21_stop a31_20_move)
     (<= a31_21_stop a31_5_race_end)
     (or (= a31_21_stop a31_20_move) (= a31_21_stop a31_5_race_end))
     (>= a31_22_turn_to (+ a31_20_move 1))
     (<= a31_23_stop a31_22_turn_to)
     (<= a31_23_stop a31_5_race_end)
     (or (= a31_23_stop a31_22_turn_to) (= a31_23_stop a31_5_race_end))
     (= a31_5_race_end a31_6_time_limit_30_)
     (>= a31_25_iteration a31_5_race_end)
     (<= a31_26_stop (+ a31_25_iteration 1))
     (<= a31_26_stop (+ a31_24_race_end 1))
     (or (= a31_26_stop (+ a31_25_iteration 1))
         (= a31_26_stop (+ a31_24_race_end 1)))
     (>= a31_27_wait (+ a31_25_iteration 500))
     (<= a31_27_wait (+ a31_25_iteration 500))
     (<= a31_28_stop a31_27_wait)
     (<= a31_28_stop a31_24_race_end)
     (or (= a31_28_stop a31_27_wait) (= a31_28_stop a31_24_race_end))
     (>= a31_29_monitor_pick_up (+ a31_5_race_end 1))
     (= a31_24_race_end a31_29_monitor_pick_up)))

; alternative 32 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a32_2_till) (active until a32_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a32_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a32_1_race_end, a32_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a32_1_race_end, a32_7_look_for_door) (active until a32_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a32_7_look_for_door, a32_9_turn_to) (active until a32_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a32_9_turn_to, a32_11_move) (active until a32_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a32_11_move, a32_13_turn_to) (active until a32_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a32_15_iteration, a32_16_look_for_door) (active until a32_17_stop), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a32_16_look_for_door, a32_18_turn_to) (active until a32_19_stop), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a32_18_turn_to, a32_20_move) (active until a32_21_stop), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a32_20_move, a32_22_turn_to) (active until a32_23_stop), window 1.., claims base.steer+base.throttle
;   #12 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a32_25_iteration, claims speaker
;   #13 wait (line 140, branch p1.body > p4.0): [a32_25_iteration, a32_27_wait) (active until a32_28_stop), window 500..500
;   #14 monitor_pick_up (line 145, branch p1.body > p4.1): [a32_5_race_end, a32_29_monitor_pick_up), window 1..
;   the task ends at tick a32_24_race_end
(define-fun alt_32 () Bool
 (and (>= a32_2_till (+ 0 1))
     (<= a32_3_stop a32_2_till)
     (<= a32_3_stop a32_1_race_end)
     (or (= a32_3_stop a32_2_till) (= a32_3_stop a32_1_race_end))
     (>= a32_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a32_1_race_end a32_4_goto_point__3_0__0_0__)
     (> a32_2_till a32_1_race_end)
     (>= a32_6_time_limit_30_ (+ a32_1_race_end 3000))
     (<= a32_6_time_limit_30_ (+ a32_1_race_end 3000))
     (>= a32_7_look_for_door (+ a32_1_race_end 1))
     (<= a32_8_stop a32_7_look_for_door)
     (<= a32_8_stop a32_5_race_end)
     (or (= a32_8_stop a32_7_look_for_door) (= a32_8_stop a32_5_race_end))
     (>= a32_9_turn_to (+ a32_7_look_for_door 1))
     (<= a32_10_stop a32_9_turn_to)
     (<= a32_10_stop a32_5_race_end)
     (or (= a32_10_stop a32_9_turn_to) (= a32_10_stop a32_5_race_end))
     (>= a32_11_move (+ a32_9_turn_to 1))
     (<= a32_12_stop a32_11_move)
     (<= a32_12_stop a32_5_race_end)
     (or (= a32_12_stop a32_11_move) (= a32_12_stop a32_5_race_end))
     (>= a32_13_turn_to (+ a32_11_move 1))
     (<= a32_14_stop a32_13_turn_to)
     (<= a32_14_stop a32_5_race_end)
     (or (= a32_14_stop a32_13_turn_to) (= a32_14_stop a32_5_race_end))
     (>= a32_15_iteration a32_13_turn_to)
     (>= a32_16_look_for_door (+ a32_15_iteration 1))
     (<= a32_17_stop a32_16_look_for_door)
     (<= a32_17_stop a32_5_race_end)
     (or (= a32_17_stop a32_16_look_for_door) (= a32_17_stop a32_5_race_end))
     (>= a32_18_turn_to (+ a32_16_look_for_door 1))
     (<= a32_19_stop a32_18_turn_to)
     (<= a32_19_stop a32_5_race_end)
     (or (= a32_19_stop a32_18_turn_to) (= a32_19_stop a32_5_race_end))
     (>= a32_20_move (+ a32_18_turn_to 1))
     (<= a32_21_stop a32_20_move)
     (<= a32_21_stop a32_5_race_end)
     (or (= a32_21_stop a32_20_move) (= a32_21_stop a32_5_race_end))
     (>= a32_22_turn_to (+ a32_20_move 1))
     (<= a32_23_stop a32_22_turn_to)
     (<= a32_23_stop a32_5_race_end)
     (or (= a32_23_stop a32_22_turn_to) (= a32_23_stop a32_5_race_end))
     (= a32_5_race_end a32_6_time_limit_30_)
     (>= a32_25_iteration a32_5_race_end)
     (<= a32_26_stop (+ a32_25_iteration 1))
     (<= a32_26_stop (+ a32_24_race_end 1))
     (or (= a32_26_stop (+ a32_25_iteration 1))
         (= a32_26_stop (+ a32_24_race_end 1)))
     (>= a32_27_wait (+ a32_25_iteration 500))
     (<= a32_27_wait (+ a32_25_iteration 500))
     (<= a32_28_stop a32_27_wait)
     (<= a32_28_stop a32_24_race_end)
     (or (= a32_28_stop a32_27_wait) (= a32_28_stop a32_24_race_end))
     (>= a32_29_monitor_pick_up (+ a32_5_race_end 1))
     (= a32_24_race_end a32_29_monitor_pick_up)))

; alternative 33 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a33_2_till) (active until a33_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a33_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a33_1_race_end, a33_6_time_limit_30_) (active until a33_7_stop), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a33_1_race_end, a33_8_look_for_door), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a33_8_look_for_door, a33_9_turn_to), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a33_9_turn_to, a33_10_move), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a33_10_move, a33_11_turn_to), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a33_12_round, a33_13_look_for_door), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a33_13_look_for_door, a33_14_turn_to), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a33_14_turn_to, a33_15_move), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a33_15_move, a33_16_turn_to), window 1.., claims base.steer+base.throttle
;   #12 look_for_door (line 107, branch p1.body > p3.1): [a33_17_after_rounds, a33_18_look_for_door), window 1..
;   #13 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a33_20_iteration, claims speaker
;   #14 wait (line 140, branch p1.body > p4.0): [a33_20_iteration, a33_22_wait) (active until a33_23_stop), window 500..500
;   #15 monitor_pick_up (line 145, branch p1.body > p4.1): [a33_5_race_end, a33_24_monitor_pick_up), window 1..
;   the task ends at tick a33_19_race_end
(define-fun alt_33 () Bool
 (and (>= a33_2_till (+ 0 1))
     (<= a33_3_stop a33_2_till)
     (<= a33_3_stop a33_1_race_end)
     (or (= a33_3_stop a33_2_till) (= a33_3_stop a33_1_race_end))
     (>= a33_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a33_1_race_end a33_4_goto_point__3_0__0_0__)
     (> a33_2_till a33_1_race_end)
     (>= a33_6_time_limit_30_ (+ a33_1_race_end 3000))
     (<= a33_6_time_limit_30_ (+ a33_1_race_end 3000))
     (<= a33_7_stop a33_6_time_limit_30_)
     (<= a33_7_stop a33_5_race_end)
     (or (= a33_7_stop a33_6_time_limit_30_) (= a33_7_stop a33_5_race_end))
     (>= a33_8_look_for_door (+ a33_1_race_end 1))
     (>= a33_9_turn_to (+ a33_8_look_for_door 1))
     (>= a33_10_move (+ a33_9_turn_to 1))
     (>= a33_11_turn_to (+ a33_10_move 1))
     (>= a33_12_round a33_11_turn_to)
     (>= a33_13_look_for_door (+ a33_12_round 1))
     (>= a33_14_turn_to (+ a33_13_look_for_door 1))
     (>= a33_15_move (+ a33_14_turn_to 1))
     (>= a33_16_turn_to (+ a33_15_move 1))
     (>= a33_17_after_rounds a33_16_turn_to)
     (>= a33_18_look_for_door (+ a33_17_after_rounds 1))
     (= a33_5_race_end a33_18_look_for_door)
     (> a33_6_time_limit_30_ a33_5_race_end)
     (>= a33_20_iteration a33_5_race_end)
     (<= a33_21_stop (+ a33_20_iteration 1))
     (<= a33_21_stop (+ a33_19_race_end 1))
     (or (= a33_21_stop (+ a33_20_iteration 1))
         (= a33_21_stop (+ a33_19_race_end 1)))
     (>= a33_22_wait (+ a33_20_iteration 500))
     (<= a33_22_wait (+ a33_20_iteration 500))
     (<= a33_23_stop a33_22_wait)
     (<= a33_23_stop a33_19_race_end)
     (or (= a33_23_stop a33_22_wait) (= a33_23_stop a33_19_race_end))
     (>= a33_24_monitor_pick_up (+ a33_5_race_end 1))
     (= a33_19_race_end a33_24_monitor_pick_up)))

; alternative 34 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a34_2_till) (active until a34_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a34_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a34_1_race_end, a34_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a34_1_race_end, a34_7_look_for_door) (active until a34_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a34_7_look_for_door, a34_9_turn_to) (active until a34_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a34_9_turn_to, a34_11_move) (active until a34_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a34_11_move, a34_13_turn_to) (active until a34_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a34_15_round, a34_16_look_for_door) (active until a34_17_stop), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a34_16_look_for_door, a34_18_turn_to) (active until a34_19_stop), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a34_18_turn_to, a34_20_move) (active until a34_21_stop), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a34_20_move, a34_22_turn_to) (active until a34_23_stop), window 1.., claims base.steer+base.throttle
;   #12 look_for_door (line 107, branch p1.body > p3.1): [a34_24_after_rounds, a34_25_look_for_door) (active until a34_26_stop), window 1..
;   #13 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a34_28_iteration, claims speaker
;   #14 wait (line 140, branch p1.body > p4.0): [a34_28_iteration, a34_30_wait) (active until a34_31_stop), window 500..500
;   #15 monitor_pick_up (line 145, branch p1.body > p4.1): [a34_5_race_end, a34_32_monitor_pick_up), window 1..
;   the task ends at tick a34_27_race_end
(define-fun alt_34 () Bool
 (and (>= a34_2_till (+ 0 1))
     (<= a34_3_stop a34_2_till)
     (<= a34_3_stop a34_1_race_end)
     (or (= a34_3_stop a34_2_till) (= a34_3_stop a34_1_race_end))
     (>= a34_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a34_1_race_end a34_4_goto_point__3_0__0_0__)
     (> a34_2_till a34_1_race_end)
     (>= a34_6_time_limit_30_ (+ a34_1_race_end 3000))
     (<= a34_6_time_limit_30_ (+ a34_1_race_end 3000))
     (>= a34_7_look_for_door (+ a34_1_race_end 1))
     (<= a34_8_stop a34_7_look_for_door)
     (<= a34_8_stop a34_5_race_end)
     (or (= a34_8_stop a34_7_look_for_door) (= a34_8_stop a34_5_race_end))
     (>= a34_9_turn_to (+ a34_7_look_for_door 1))
     (<= a34_10_stop a34_9_turn_to)
     (<= a34_10_stop a34_5_race_end)
     (or (= a34_10_stop a34_9_turn_to) (= a34_10_stop a34_5_race_end))
     (>= a34_11_move (+ a34_9_turn_to 1))
     (<= a34_12_stop a34_11_move)
     (<= a34_12_stop a34_5_race_end)
     (or (= a34_12_stop a34_11_move) (= a34_12_stop a34_5_race_end))
     (>= a34_13_turn_to (+ a34_11_move 1))
     (<= a34_14_stop a34_13_turn_to)
     (<= a34_14_stop a34_5_race_end)
     (or (= a34_14_stop a34_13_turn_to) (= a34_14_stop a34_5_race_end))
     (>= a34_15_round a34_13_turn_to)
     (>= a34_16_look_for_door (+ a34_15_round 1))
     (<= a34_17_stop a34_16_look_for_door)
     (<= a34_17_stop a34_5_race_end)
     (or (= a34_17_stop a34_16_look_for_door) (= a34_17_stop a34_5_race_end))
     (>= a34_18_turn_to (+ a34_16_look_for_door 1))
     (<= a34_19_stop a34_18_turn_to)
     (<= a34_19_stop a34_5_race_end)
     (or (= a34_19_stop a34_18_turn_to) (= a34_19_stop a34_5_race_end))
     (>= a34_20_move (+ a34_18_turn_to 1))
     (<= a34_21_stop a34_20_move)
     (<= a34_21_stop a34_5_race_end)
     (or (= a34_21_stop a34_20_move) (= a34_21_stop a34_5_race_end))
     (>= a34_22_turn_to (+ a34_20_move 1))
     (<= a34_23_stop a34_22_turn_to)
     (<= a34_23_stop a34_5_race_end)
     (or (= a34_23_stop a34_22_turn_to) (= a34_23_stop a34_5_race_end))
     (>= a34_24_after_rounds a34_22_turn_to)
     (>= a34_25_look_for_door (+ a34_24_after_rounds 1))
     (<= a34_26_stop a34_25_look_for_door)
     (<= a34_26_stop a34_5_race_end)
     (or (= a34_26_stop a34_25_look_for_door) (= a34_26_stop a34_5_race_end))
     (= a34_5_race_end a34_6_time_limit_30_)
     (>= a34_25_look_for_door a34_5_race_end)
     (>= a34_28_iteration a34_5_race_end)
     (<= a34_29_stop (+ a34_28_iteration 1))
     (<= a34_29_stop (+ a34_27_race_end 1))
     (or (= a34_29_stop (+ a34_28_iteration 1))
         (= a34_29_stop (+ a34_27_race_end 1)))
     (>= a34_30_wait (+ a34_28_iteration 500))
     (<= a34_30_wait (+ a34_28_iteration 500))
     (<= a34_31_stop a34_30_wait)
     (<= a34_31_stop a34_27_race_end)
     (or (= a34_31_stop a34_30_wait) (= a34_31_stop a34_27_race_end))
     (>= a34_32_monitor_pick_up (+ a34_5_race_end 1))
     (= a34_27_race_end a34_32_monitor_pick_up)))

; alternative 35 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a35_2_till) (active until a35_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a35_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a35_1_race_end, a35_6_time_limit_30_) (active until a35_7_stop), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a35_1_race_end, a35_8_look_for_door), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a35_8_look_for_door, a35_9_turn_to), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a35_9_turn_to, a35_10_move), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a35_10_move, a35_11_turn_to), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a35_12_round, a35_13_look_for_door), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a35_13_look_for_door, a35_14_turn_to), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a35_14_turn_to, a35_15_move), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a35_15_move, a35_16_turn_to), window 1.., claims base.steer+base.throttle
;   #12 look_for_door (line 107, branch p1.body > p3.1): [a35_17_after_rounds, a35_18_look_for_door), window 1..
;   #13 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a35_20_iteration, claims speaker
;   #14 wait (line 140, branch p1.body > p4.0): [a35_20_iteration, a35_22_wait) (active until a35_23_stop), window 500..500
;   #15 monitor_pick_up (line 145, branch p1.body > p4.1): [a35_5_race_end, a35_24_monitor_pick_up), window 1..
;   the task ends at tick a35_19_race_end
(define-fun alt_35 () Bool
 (and (>= a35_2_till (+ 0 1))
     (<= a35_3_stop a35_2_till)
     (<= a35_3_stop a35_1_race_end)
     (or (= a35_3_stop a35_2_till) (= a35_3_stop a35_1_race_end))
     (>= a35_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a35_1_race_end a35_4_goto_point__3_0__0_0__)
     (> a35_2_till a35_1_race_end)
     (>= a35_6_time_limit_30_ (+ a35_1_race_end 3000))
     (<= a35_6_time_limit_30_ (+ a35_1_race_end 3000))
     (<= a35_7_stop a35_6_time_limit_30_)
     (<= a35_7_stop a35_5_race_end)
     (or (= a35_7_stop a35_6_time_limit_30_) (= a35_7_stop a35_5_race_end))
     (>= a35_8_look_for_door (+ a35_1_race_end 1))
     (>= a35_9_turn_to (+ a35_8_look_for_door 1))
     (>= a35_10_move (+ a35_9_turn_to 1))
     (>= a35_11_turn_to (+ a35_10_move 1))
     (>= a35_12_round a35_11_turn_to)
     (>= a35_13_look_for_door (+ a35_12_round 1))
     (>= a35_14_turn_to (+ a35_13_look_for_door 1))
     (>= a35_15_move (+ a35_14_turn_to 1))
     (>= a35_16_turn_to (+ a35_15_move 1))
     (>= a35_17_after_rounds a35_16_turn_to)
     (>= a35_18_look_for_door (+ a35_17_after_rounds 1))
     (= a35_5_race_end a35_18_look_for_door)
     (> a35_6_time_limit_30_ a35_5_race_end)
     (>= a35_20_iteration a35_5_race_end)
     (<= a35_21_stop (+ a35_20_iteration 1))
     (<= a35_21_stop (+ a35_19_race_end 1))
     (or (= a35_21_stop (+ a35_20_iteration 1))
         (= a35_21_stop (+ a35_19_race_end 1)))
     (>= a35_22_wait (+ a35_20_iteration 500))
     (<= a35_22_wait (+ a35_20_iteration 500))
     (<= a35_23_stop a35_22_wait)
     (<= a35_23_stop a35_19_race_end)
     (or (= a35_23_stop a35_22_wait) (= a35_23_stop a35_19_race_end))
     (>= a35_24_monitor_pick_up (+ a35_5_race_end 1))
     (= a35_19_race_end a35_24_monitor_pick_up)))

; alternative 36 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a36_2_till) (active until a36_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a36_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a36_1_race_end, a36_6_time_limit_30_), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a36_1_race_end, a36_7_look_for_door) (active until a36_8_stop), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a36_7_look_for_door, a36_9_turn_to) (active until a36_10_stop), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a36_9_turn_to, a36_11_move) (active until a36_12_stop), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a36_11_move, a36_13_turn_to) (active until a36_14_stop), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a36_15_round, a36_16_look_for_door) (active until a36_17_stop), window 1..
;   #9 turn_to (line 120, branch p1.body > p3.1): [a36_16_look_for_door, a36_18_turn_to) (active until a36_19_stop), window 1.., claims base.steer+base.throttle
;   #10 move (line 121, branch p1.body > p3.1): [a36_18_turn_to, a36_20_move) (active until a36_21_stop), window 1.., claims base.steer+base.throttle
;   #11 turn_to (line 122, branch p1.body > p3.1): [a36_20_move, a36_22_turn_to) (active until a36_23_stop), window 1.., claims base.steer+base.throttle
;   #12 look_for_door (line 107, branch p1.body > p3.1): [a36_24_after_rounds, a36_25_look_for_door) (active until a36_26_stop), window 1..
;   #13 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a36_28_iteration, claims speaker
;   #14 wait (line 140, branch p1.body > p4.0): [a36_28_iteration, a36_30_wait) (active until a36_31_stop), window 500..500
;   #15 monitor_pick_up (line 145, branch p1.body > p4.1): [a36_5_race_end, a36_32_monitor_pick_up), window 1..
;   the task ends at tick a36_27_race_end
(define-fun alt_36 () Bool
 (and (>= a36_2_till (+ 0 1))
     (<= a36_3_stop a36_2_till)
     (<= a36_3_stop a36_1_race_end)
     (or (= a36_3_stop a36_2_till) (= a36_3_stop a36_1_race_end))
     (>= a36_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a36_1_race_end a36_4_goto_point__3_0__0_0__)
     (> a36_2_till a36_1_race_end)
     (>= a36_6_time_limit_30_ (+ a36_1_race_end 3000))
     (<= a36_6_time_limit_30_ (+ a36_1_race_end 3000))
     (>= a36_7_look_for_door (+ a36_1_race_end 1))
     (<= a36_8_stop a36_7_look_for_door)
     (<= a36_8_stop a36_5_race_end)
     (or (= a36_8_stop a36_7_look_for_door) (= a36_8_stop a36_5_race_end))
     (>= a36_9_turn_to (+ a36_7_look_for_door 1))
     (<= a36_10_stop a36_9_turn_to)
     (<= a36_10_stop a36_5_race_end)
     (or (= a36_10_stop a36_9_turn_to) (= a36_10_stop a36_5_race_end))
     (>= a36_11_move (+ a36_9_turn_to 1))
     (<= a36_12_stop a36_11_move)
     (<= a36_12_stop a36_5_race_end)
     (or (= a36_12_stop a36_11_move) (= a36_12_stop a36_5_race_end))
     (>= a36_13_turn_to (+ a36_11_move 1))
     (<= a36_14_stop a36_13_turn_to)
     (<= a36_14_stop a36_5_race_end)
     (or (= a36_14_stop a36_13_turn_to) (= a36_14_stop a36_5_race_end))
     (>= a36_15_round a36_13_turn_to)
     (>= a36_16_look_for_door (+ a36_15_round 1))
     (<= a36_17_stop a36_16_look_for_door)
     (<= a36_17_stop a36_5_race_end)
     (or (= a36_17_stop a36_16_look_for_door) (= a36_17_stop a36_5_race_end))
     (>= a36_18_turn_to (+ a36_16_look_for_door 1))
     (<= a36_19_stop a36_18_turn_to)
     (<= a36_19_stop a36_5_race_end)
     (or (= a36_19_stop a36_18_turn_to) (= a36_19_stop a36_5_race_end))
     (>= a36_20_move (+ a36_18_turn_to 1))
     (<= a36_21_stop a36_20_move)
     (<= a36_21_stop a36_5_race_end)
     (or (= a36_21_stop a36_20_move) (= a36_21_stop a36_5_race_end))
     (>= a36_22_turn_to (+ a36_20_move 1))
     (<= a36_23_stop a36_22_turn_to)
     (<= a36_23_stop a36_5_race_end)
     (or (= a36_23_stop a36_22_turn_to) (= a36_23_stop a36_5_race_end))
     (>= a36_24_after_rounds a36_22_turn_to)
     (>= a36_25_look_for_door (+ a36_24_after_rounds 1))
     (<= a36_26_stop a36_25_look_for_door)
     (<= a36_26_stop a36_5_race_end)
     (or (= a36_26_stop a36_25_look_for_door) (= a36_26_stop a36_5_race_end))
     (= a36_5_race_end a36_6_time_limit_30_)
     (>= a36_25_look_for_door a36_5_race_end)
     (>= a36_28_iteration a36_5_race_end)
     (<= a36_29_stop (+ a36_28_iteration 1))
     (<= a36_29_stop (+ a36_27_race_end 1))
     (or (= a36_29_stop (+ a36_28_iteration 1))
         (= a36_29_stop (+ a36_27_race_end 1)))
     (>= a36_30_wait (+ a36_28_iteration 500))
     (<= a36_30_wait (+ a36_28_iteration 500))
     (<= a36_31_stop a36_30_wait)
     (<= a36_31_stop a36_27_race_end)
     (or (= a36_31_stop a36_30_wait) (= a36_31_stop a36_27_race_end))
     (>= a36_32_monitor_pick_up (+ a36_5_race_end 1))
     (= a36_27_race_end a36_32_monitor_pick_up)))

; alternative 37 of 38 (it depends on data the checker does not track)
;   #1 till (line 96, branch p1.body > p2.0): [0, a37_2_till) (active until a37_3_stop), window 1..
;   #2 goto_point((3.0, 0.0)) (line 97, branch p1.body > p2.1): [0, a37_4_goto_point__3_0__0_0__), window 1.., claims base.steer+base.throttle
;   #3 time_limit(30) (line 153, branch p1.body > p3.0): [a37_1_race_end, a37_6_time_limit_30_) (active until a37_7_stop), window 3000..3000
;   #4 look_for_door (line 107, branch p1.body > p3.1): [a37_1_race_end, a37_8_look_for_door), window 1..
;   #5 turn_to (line 120, branch p1.body > p3.1): [a37_8_look_for_door, a37_9_turn_to), window 1.., claims base.steer+base.throttle
;   #6 move (line 121, branch p1.body > p3.1): [a37_9_turn_to, a37_10_move), window 1.., claims base.steer+base.throttle
;   #7 turn_to (line 122, branch p1.body > p3.1): [a37_10_move, a37_11_turn_to), window 1.., claims base.steer+base.throttle
;   #8 look_for_door (line 107, branch p1.body > p3.1): [a37_11_turn_to, a37_12_look_for_door), window 1..
;   #9 speaker := 'Xavier here with your mail.' (line 139, branch p1.body > p4.0): an instant at a37_14_iteration, claims speaker
;   #10 wait (line 140, branch p1.body > p4.0): [a37_14_iteration, a37_16_wait) (active until a37_17_stop), window 500..500
;   #11 monitor_pick_up (line 145, branch p1.body > p4.1): [a37_5_race_end, a37_18_monitor_pick_up), window 1..
;   the task ends at tick a37_13_race_end
(define-fun alt_37 () Bool
 (and (>= a37_2_till (+ 0 1))
     (<= a37_3_stop a37_2_till)
     (<= a37_3_stop a37_1_race_end)
     (or (= a37_3_stop a37_2_till) (= a37_3_stop a37_1_race_end))
     (>= a37_4_goto_point__3_0__0_0__ (+ 0 1))
     (= a37_1_race_end a37_4_goto_point__3_0__0_0__)
     (> a37_2_till a37_1_race_end)
     (>= a37_6_time_limit_30_ (+ a37_1_race_end 3000))
     (<= a37_6_time_limit_30_ (+ a37_1_race_end 3000))
     (<= a37_7_stop a37_6_time_limit_30_)
     (<= a37_7_stop a37_5_race_end)
     (or (= a37_7_stop a37_6_time_limit_30_) (= a37_7_stop a37_5_race_end))
     (>= a37_8_look_for_door (+ a37_1_race_end 1))
     (>= a37_9_turn_to (+ a37_8_look_for_door 1))
     (>= a37_10_move (+ a37_9_turn_to 1))
     (>= a37_11_turn_to (+ a37_10_move 1))
     (>= a37_12_look_for_door (+ a37_11_turn_to 1))
     (= a37_5_race_end a37_12_look_for_door)
     (> a37_6_time_limit_30_ a37_5_race_end)
     (>= a37_14_iteration a37_5_race_end)
     (<= a37_15_stop (+ a37_14_iteration 1))
     (<= a37_15_stop (+ a37_13_race_end 1))
     (or (= a37_15_stop (+ a37_14_iteration 1))
         (= a37_15_stop (+ a37_13_race_end 1)))
     (>= a37_16_wait (+ a37_14_iteration 500))
     (<= a37_16_wait (+ a37_14_iteration 500))
     (<= a37_17_stop a37_16_wait)
     (<= a37_17_stop a37_13_race_end)
     (or (= a37_17_stop a37_16_wait) (= a37_17_stop a37_13_race_end))
     (>= a37_18_monitor_pick_up (+ a37_5_race_end 1))
     (= a37_13_race_end a37_18_monitor_pick_up)))

; the waits of alternative 0 that an event or a message may always end (they cannot block): #1
(define-fun alt_0_waits_end () Bool
 false)

; the waits of alternative 1 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #11
(define-fun alt_1_waits_end () Bool
 false)

; the waits of alternative 2 that an event or a message may always end (they cannot block): #1,
;    #4, #7
(define-fun alt_2_waits_end () Bool
 false)

; the waits of alternative 3 that an event or a message may always end (they cannot block): #1,
;    #4, #7
(define-fun alt_3_waits_end () Bool
 false)

; the waits of alternative 4 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #14
(define-fun alt_4_waits_end () Bool
 false)

; the waits of alternative 5 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #14
(define-fun alt_5_waits_end () Bool
 false)

; the waits of alternative 6 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #12, #15
(define-fun alt_6_waits_end () Bool
 false)

; the waits of alternative 7 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #12, #15
(define-fun alt_7_waits_end () Bool
 false)

; the waits of alternative 8 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #12, #15
(define-fun alt_8_waits_end () Bool
 false)

; the waits of alternative 9 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #12, #15
(define-fun alt_9_waits_end () Bool
 false)

; the waits of alternative 10 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #11
(define-fun alt_10_waits_end () Bool
 false)

; the waits of alternative 11 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #11
(define-fun alt_11_waits_end () Bool
 false)

; the waits of alternative 12 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #14
(define-fun alt_12_waits_end () Bool
 false)

; the waits of alternative 13 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #14
(define-fun alt_13_waits_end () Bool
 false)

; the waits of alternative 14 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #12, #15
(define-fun alt_14_waits_end () Bool
 false)

; the waits of alternative 15 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #12, #15
(define-fun alt_15_waits_end () Bool
 false)

; the waits of alternative 16 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #12, #15
(define-fun alt_16_waits_end () Bool
 false)

; the waits of alternative 17 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #12, #15
(define-fun alt_17_waits_end () Bool
 false)

; the waits of alternative 18 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #11
(define-fun alt_18_waits_end () Bool
 false)

; the waits of alternative 19 that an event or a message may always end (they cannot block): #1
(define-fun alt_19_waits_end () Bool
 false)

; the waits of alternative 20 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #11
(define-fun alt_20_waits_end () Bool
 false)

; the waits of alternative 21 that an event or a message may always end (they cannot block): #1,
;    #4, #7
(define-fun alt_21_waits_end () Bool
 false)

; the waits of alternative 22 that an event or a message may always end (they cannot block): #1,
;    #4, #7
(define-fun alt_22_waits_end () Bool
 false)

; the waits of alternative 23 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #14
(define-fun alt_23_waits_end () Bool
 false)

; the waits of alternative 24 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #14
(define-fun alt_24_waits_end () Bool
 false)

; the waits of alternative 25 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #12, #15
(define-fun alt_25_waits_end () Bool
 false)

; the waits of alternative 26 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #12, #15
(define-fun alt_26_waits_end () Bool
 false)

; the waits of alternative 27 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #12, #15
(define-fun alt_27_waits_end () Bool
 false)

; the waits of alternative 28 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #12, #15
(define-fun alt_28_waits_end () Bool
 false)

; the waits of alternative 29 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #11
(define-fun alt_29_waits_end () Bool
 false)

; the waits of alternative 30 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #11
(define-fun alt_30_waits_end () Bool
 false)

; the waits of alternative 31 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #14
(define-fun alt_31_waits_end () Bool
 false)

; the waits of alternative 32 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #14
(define-fun alt_32_waits_end () Bool
 false)

; the waits of alternative 33 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #12, #15
(define-fun alt_33_waits_end () Bool
 false)

; the waits of alternative 34 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #12, #15
(define-fun alt_34_waits_end () Bool
 false)

; the waits of alternative 35 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #12, #15
(define-fun alt_35_waits_end () Bool
 false)

; the waits of alternative 36 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #12, #15
(define-fun alt_36_waits_end () Bool
 false)

; the waits of alternative 37 that an event or a message may always end (they cannot block): #1,
;    #4, #8, #11
(define-fun alt_37_waits_end () Bool
 false)

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (or (and alt_0 alt_0_waits_end)
    (and alt_1 alt_1_waits_end)
    (and alt_2 alt_2_waits_end)
    (and alt_3 alt_3_waits_end)
    (and alt_4 alt_4_waits_end)
    (and alt_5 alt_5_waits_end)
    (and alt_6 alt_6_waits_end)
    (and alt_7 alt_7_waits_end)
    (and alt_8 alt_8_waits_end)
    (and alt_9 alt_9_waits_end)
    (and alt_10 alt_10_waits_end)
    (and alt_11 alt_11_waits_end)
    (and alt_12 alt_12_waits_end)
    (and alt_13 alt_13_waits_end)
    (and alt_14 alt_14_waits_end)
    (and alt_15 alt_15_waits_end)
    (and alt_16 alt_16_waits_end)
    (and alt_17 alt_17_waits_end)
    (and alt_18 alt_18_waits_end)
    (and alt_19 alt_19_waits_end)
    (and alt_20 alt_20_waits_end)
    (and alt_21 alt_21_waits_end)
    (and alt_22 alt_22_waits_end)
    (and alt_23 alt_23_waits_end)
    (and alt_24 alt_24_waits_end)
    (and alt_25 alt_25_waits_end)
    (and alt_26 alt_26_waits_end)
    (and alt_27 alt_27_waits_end)
    (and alt_28 alt_28_waits_end)
    (and alt_29 alt_29_waits_end)
    (and alt_30 alt_30_waits_end)
    (and alt_31 alt_31_waits_end)
    (and alt_32 alt_32_waits_end)
    (and alt_33 alt_33_waits_end)
    (and alt_34 alt_34_waits_end)
    (and alt_35 alt_35_waits_end)
    (and alt_36 alt_36_waits_end)
    (and alt_37 alt_37_waits_end)))
(assert violation)
(check-sat)
