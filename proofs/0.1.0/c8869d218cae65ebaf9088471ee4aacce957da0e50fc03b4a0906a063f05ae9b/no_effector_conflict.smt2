; mixed_batch: no two phases in different parallel branches that drive one actuator are active on a common tick (0 candidate pair(s) in different branches of 6464 sharing an actuator, over 64 alternative(s))
; frob-obligation-1: property 'no effector conflict' (conflict) of mixed_batch (lyons.py:320)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_10_yarn_collar () Int)
(declare-fun a0_11_knit_collar () Int)
(declare-fun a0_12_cut () Int)
(declare-fun a0_13_yarn_body () Int)
(declare-fun a0_14_knit_body () Int)
(declare-fun a0_15_cut () Int)
(declare-fun a0_16_watch_for_a_piece () Int)
(declare-fun a0_17_watch_for_the_cut () Int)
(declare-fun a0_18_watch_for_a_piece () Int)
(declare-fun a0_19_watch_for_the_cut () Int)
(declare-fun a0_1_race_end () Int)
(declare-fun a0_20_watch_for_a_piece () Int)
(declare-fun a0_21_watch_for_the_cut () Int)
(declare-fun a0_22_watch_for_a_piece () Int)
(declare-fun a0_23_watch_for_the_cut () Int)
(declare-fun a0_24_watch_for_a_piece () Int)
(declare-fun a0_25_watch_for_the_cut () Int)
(declare-fun a0_26_both_end () Int)
(declare-fun a0_27_wait () Int)
(declare-fun a0_28_stop () Int)
(declare-fun a0_2_yarn_sleeve () Int)
(declare-fun a0_3_knit_sleeve () Int)
(declare-fun a0_4_cut () Int)
(declare-fun a0_5_knit_sleeve () Int)
(declare-fun a0_6_cut () Int)
(declare-fun a0_7_yarn_body () Int)
(declare-fun a0_8_knit_body () Int)
(declare-fun a0_9_cut () Int)
(declare-fun a10_10_yarn_collar () Int)
(declare-fun a10_11_knit_collar () Int)
(declare-fun a10_12_cut () Int)
(declare-fun a10_13_yarn_body () Int)
(declare-fun a10_14_knit_body () Int)
(declare-fun a10_15_cut () Int)
(declare-fun a10_16_watch_for_a_piece () Int)
(declare-fun a10_17_watch_for_the_cut () Int)
(declare-fun a10_18_watch_for_a_piece () Int)
(declare-fun a10_19_watch_for_the_cut () Int)
(declare-fun a10_1_race_end () Int)
(declare-fun a10_20_watch_for_a_piece () Int)
(declare-fun a10_21_watch_for_the_cut () Int)
(declare-fun a10_22_watch_for_a_piece () Int)
(declare-fun a10_23_watch_for_the_cut () Int)
(declare-fun a10_24_watch_for_a_piece () Int)
(declare-fun a10_25_watch_for_the_cut () Int)
(declare-fun a10_26_both_end () Int)
(declare-fun a10_27_wait () Int)
(declare-fun a10_28_stop () Int)
(declare-fun a10_2_yarn_sleeve () Int)
(declare-fun a10_3_knit_sleeve () Int)
(declare-fun a10_4_cut () Int)
(declare-fun a10_5_knit_sleeve () Int)
(declare-fun a10_6_cut () Int)
(declare-fun a10_7_yarn_body () Int)
(declare-fun a10_8_knit_body () Int)
(declare-fun a10_9_cut () Int)
(declare-fun a11_10_cut () Int)
(declare-fun a11_11_stop () Int)
(declare-fun a11_12_yarn_body () Int)
(declare-fun a11_13_stop () Int)
(declare-fun a11_14_knit_body () Int)
(declare-fun a11_15_stop () Int)
(declare-fun a11_16_cut () Int)
(declare-fun a11_17_stop () Int)
(declare-fun a11_18_yarn_collar () Int)
(declare-fun a11_19_stop () Int)
(declare-fun a11_1_race_end () Int)
(declare-fun a11_20_knit_collar () Int)
(declare-fun a11_21_stop () Int)
(declare-fun a11_22_cut () Int)
(declare-fun a11_23_stop () Int)
(declare-fun a11_24_yarn_body () Int)
(declare-fun a11_25_stop () Int)
(declare-fun a11_26_knit_body () Int)
(declare-fun a11_27_stop () Int)
(declare-fun a11_28_cut () Int)
(declare-fun a11_29_stop () Int)
(declare-fun a11_2_yarn_sleeve () Int)
(declare-fun a11_30_watch_for_a_piece () Int)
(declare-fun a11_31_stop () Int)
(declare-fun a11_32_stop () Int)
(declare-fun a11_33_watch_for_the_cut () Int)
(declare-fun a11_34_stop () Int)
(declare-fun a11_35_watch_for_a_piece () Int)
(declare-fun a11_36_stop () Int)
(declare-fun a11_37_stop () Int)
(declare-fun a11_38_watch_for_the_cut () Int)
(declare-fun a11_39_stop () Int)
(declare-fun a11_3_stop () Int)
(declare-fun a11_40_watch_for_a_piece () Int)
(declare-fun a11_41_stop () Int)
(declare-fun a11_42_stop () Int)
(declare-fun a11_43_watch_for_the_cut () Int)
(declare-fun a11_44_stop () Int)
(declare-fun a11_45_watch_for_a_piece () Int)
(declare-fun a11_46_stop () Int)
(declare-fun a11_47_stop () Int)
(declare-fun a11_48_watch_for_the_cut () Int)
(declare-fun a11_49_stop () Int)
(declare-fun a11_4_knit_sleeve () Int)
(declare-fun a11_50_watch_for_a_piece () Int)
(declare-fun a11_51_stop () Int)
(declare-fun a11_52_stop () Int)
(declare-fun a11_53_watch_for_the_cut () Int)
(declare-fun a11_54_stop () Int)
(declare-fun a11_55_both_end () Int)
(declare-fun a11_56_wait () Int)
(declare-fun a11_5_stop () Int)
(declare-fun a11_6_cut () Int)
(declare-fun a11_7_stop () Int)
(declare-fun a11_8_knit_sleeve () Int)
(declare-fun a11_9_stop () Int)
(declare-fun a12_10_yarn_collar () Int)
(declare-fun a12_11_knit_collar () Int)
(declare-fun a12_12_cut () Int)
(declare-fun a12_13_yarn_body () Int)
(declare-fun a12_14_knit_body () Int)
(declare-fun a12_15_cut () Int)
(declare-fun a12_16_watch_for_a_piece () Int)
(declare-fun a12_17_watch_for_the_cut () Int)
(declare-fun a12_18_watch_for_a_piece () Int)
(declare-fun a12_19_watch_for_the_cut () Int)
(declare-fun a12_1_race_end () Int)
(declare-fun a12_20_watch_for_a_piece () Int)
(declare-fun a12_21_watch_for_the_cut () Int)
(declare-fun a12_22_watch_for_a_piece () Int)
(declare-fun a12_23_watch_for_the_cut () Int)
(declare-fun a12_24_watch_for_a_piece () Int)
(declare-fun a12_25_watch_for_the_cut () Int)
(declare-fun a12_26_both_end () Int)
(declare-fun a12_27_wait () Int)
(declare-fun a12_28_stop () Int)
(declare-fun a12_2_yarn_sleeve () Int)
(declare-fun a12_3_knit_sleeve () Int)
(declare-fun a12_4_cut () Int)
(declare-fun a12_5_knit_sleeve () Int)
(declare-fun a12_6_cut () Int)
(declare-fun a12_7_yarn_body () Int)
(declare-fun a12_8_knit_body () Int)
(declare-fun a12_9_cut () Int)
(declare-fun a13_10_cut () Int)
(declare-fun a13_11_stop () Int)
(declare-fun a13_12_yarn_body () Int)
(declare-fun a13_13_stop () Int)
(declare-fun a13_14_knit_body () Int)
(declare-fun a13_15_stop () Int)
(declare-fun a13_16_cut () Int)
(declare-fun a13_17_stop () Int)
(declare-fun a13_18_yarn_collar () Int)
(declare-fun a13_19_stop () Int)
(declare-fun a13_1_race_end () Int)
(declare-fun a13_20_knit_collar () Int)
(declare-fun a13_21_stop () Int)
(declare-fun a13_22_cut () Int)
(declare-fun a13_23_stop () Int)
(declare-fun a13_24_yarn_body () Int)
(declare-fun a13_25_stop () Int)
(declare-fun a13_26_knit_body () Int)
(declare-fun a13_27_stop () Int)
(declare-fun a13_28_cut () Int)
(declare-fun a13_29_stop () Int)
(declare-fun a13_2_yarn_sleeve () Int)
(declare-fun a13_30_watch_for_a_piece () Int)
(declare-fun a13_31_stop () Int)
(declare-fun a13_32_stop () Int)
(declare-fun a13_33_watch_for_the_cut () Int)
(declare-fun a13_34_stop () Int)
(declare-fun a13_35_watch_for_a_piece () Int)
(declare-fun a13_36_stop () Int)
(declare-fun a13_37_stop () Int)
(declare-fun a13_38_watch_for_the_cut () Int)
(declare-fun a13_39_stop () Int)
(declare-fun a13_3_stop () Int)
(declare-fun a13_40_watch_for_a_piece () Int)
(declare-fun a13_41_stop () Int)
(declare-fun a13_42_stop () Int)
(declare-fun a13_43_watch_for_the_cut () Int)
(declare-fun a13_44_stop () Int)
(declare-fun a13_45_watch_for_a_piece () Int)
(declare-fun a13_46_stop () Int)
(declare-fun a13_47_stop () Int)
(declare-fun a13_48_watch_for_the_cut () Int)
(declare-fun a13_49_stop () Int)
(declare-fun a13_4_knit_sleeve () Int)
(declare-fun a13_50_watch_for_a_piece () Int)
(declare-fun a13_51_stop () Int)
(declare-fun a13_52_stop () Int)
(declare-fun a13_53_watch_for_the_cut () Int)
(declare-fun a13_54_stop () Int)
(declare-fun a13_55_both_end () Int)
(declare-fun a13_56_wait () Int)
(declare-fun a13_5_stop () Int)
(declare-fun a13_6_cut () Int)
(declare-fun a13_7_stop () Int)
(declare-fun a13_8_knit_sleeve () Int)
(declare-fun a13_9_stop () Int)
(declare-fun a14_10_yarn_collar () Int)
(declare-fun a14_11_knit_collar () Int)
(declare-fun a14_12_cut () Int)
(declare-fun a14_13_yarn_body () Int)
(declare-fun a14_14_knit_body () Int)
(declare-fun a14_15_cut () Int)
(declare-fun a14_16_watch_for_a_piece () Int)
(declare-fun a14_17_watch_for_the_cut () Int)
(declare-fun a14_18_watch_for_a_piece () Int)
(declare-fun a14_19_watch_for_the_cut () Int)
(declare-fun a14_1_race_end () Int)
(declare-fun a14_20_watch_for_a_piece () Int)
(declare-fun a14_21_watch_for_the_cut () Int)
(declare-fun a14_22_watch_for_a_piece () Int)
(declare-fun a14_23_watch_for_the_cut () Int)
(declare-fun a14_24_watch_for_a_piece () Int)
(declare-fun a14_25_watch_for_the_cut () Int)
(declare-fun a14_26_both_end () Int)
(declare-fun a14_27_wait () Int)
(declare-fun a14_28_stop () Int)
(declare-fun a14_2_yarn_sleeve () Int)
(declare-fun a14_3_knit_sleeve () Int)
(declare-fun a14_4_cut () Int)
(declare-fun a14_5_knit_sleeve () Int)
(declare-fun a14_6_cut () Int)
(declare-fun a14_7_yarn_body () Int)
(declare-fun a14_8_knit_body () Int)
(declare-fun a14_9_cut () Int)
(declare-fun a15_10_cut () Int)
(declare-fun a15_11_stop () Int)
(declare-fun a15_12_yarn_body () Int)
(declare-fun a15_13_stop () Int)
(declare-fun a15_14_knit_body () Int)
(declare-fun a15_15_stop () Int)
(declare-fun a15_16_cut () Int)
(declare-fun a15_17_stop () Int)
(declare-fun a15_18_yarn_collar () Int)
(declare-fun a15_19_stop () Int)
(declare-fun a15_1_race_end () Int)
(declare-fun a15_20_knit_collar () Int)
(declare-fun a15_21_stop () Int)
(declare-fun a15_22_cut () Int)
(declare-fun a15_23_stop () Int)
(declare-fun a15_24_yarn_body () Int)
(declare-fun a15_25_stop () Int)
(declare-fun a15_26_knit_body () Int)
(declare-fun a15_27_stop () Int)
(declare-fun a15_28_cut () Int)
(declare-fun a15_29_stop () Int)
(declare-fun a15_2_yarn_sleeve () Int)
(declare-fun a15_30_watch_for_a_piece () Int)
(declare-fun a15_31_stop () Int)
(declare-fun a15_32_stop () Int)
(declare-fun a15_33_watch_for_the_cut () Int)
(declare-fun a15_34_stop () Int)
(declare-fun a15_35_watch_for_a_piece () Int)
(declare-fun a15_36_stop () Int)
(declare-fun a15_37_stop () Int)
(declare-fun a15_38_watch_for_the_cut () Int)
(declare-fun a15_39_stop () Int)
(declare-fun a15_3_stop () Int)
(declare-fun a15_40_watch_for_a_piece () Int)
(declare-fun a15_41_stop () Int)
(declare-fun a15_42_stop () Int)
(declare-fun a15_43_watch_for_the_cut () Int)
(declare-fun a15_44_stop () Int)
(declare-fun a15_45_watch_for_a_piece () Int)
(declare-fun a15_46_stop () Int)
(declare-fun a15_47_stop () Int)
(declare-fun a15_48_watch_for_the_cut () Int)
(declare-fun a15_49_stop () Int)
(declare-fun a15_4_knit_sleeve () Int)
(declare-fun a15_50_watch_for_a_piece () Int)
(declare-fun a15_51_stop () Int)
(declare-fun a15_52_stop () Int)
(declare-fun a15_53_watch_for_the_cut () Int)
(declare-fun a15_54_stop () Int)
(declare-fun a15_55_both_end () Int)
(declare-fun a15_56_wait () Int)
(declare-fun a15_5_stop () Int)
(declare-fun a15_6_cut () Int)
(declare-fun a15_7_stop () Int)
(declare-fun a15_8_knit_sleeve () Int)
(declare-fun a15_9_stop () Int)
(declare-fun a16_10_yarn_collar () Int)
(declare-fun a16_11_knit_collar () Int)
(declare-fun a16_12_cut () Int)
(declare-fun a16_13_yarn_body () Int)
(declare-fun a16_14_knit_body () Int)
(declare-fun a16_15_cut () Int)
(declare-fun a16_16_watch_for_a_piece () Int)
(declare-fun a16_17_watch_for_the_cut () Int)
(declare-fun a16_18_watch_for_a_piece () Int)
(declare-fun a16_19_watch_for_the_cut () Int)
(declare-fun a16_1_race_end () Int)
(declare-fun a16_20_watch_for_a_piece () Int)
(declare-fun a16_21_watch_for_the_cut () Int)
(declare-fun a16_22_watch_for_a_piece () Int)
(declare-fun a16_23_watch_for_the_cut () Int)
(declare-fun a16_24_watch_for_a_piece () Int)
(declare-fun a16_25_watch_for_the_cut () Int)
(declare-fun a16_26_both_end () Int)
(declare-fun a16_27_wait () Int)
(declare-fun a16_28_stop () Int)
(declare-fun a16_2_yarn_sleeve () Int)
(declare-fun a16_3_knit_sleeve () Int)
(declare-fun a16_4_cut () Int)
(declare-fun a16_5_knit_sleeve () Int)
(declare-fun a16_6_cut () Int)
(declare-fun a16_7_yarn_body () Int)
(declare-fun a16_8_knit_body () Int)
(declare-fun a16_9_cut () Int)
(declare-fun a17_10_cut () Int)
(declare-fun a17_11_stop () Int)
(declare-fun a17_12_yarn_body () Int)
(declare-fun a17_13_stop () Int)
(declare-fun a17_14_knit_body () Int)
(declare-fun a17_15_stop () Int)
(declare-fun a17_16_cut () Int)
(declare-fun a17_17_stop () Int)
(declare-fun a17_18_yarn_collar () Int)
(declare-fun a17_19_stop () Int)
(declare-fun a17_1_race_end () Int)
(declare-fun a17_20_knit_collar () Int)
(declare-fun a17_21_stop () Int)
(declare-fun a17_22_cut () Int)
(declare-fun a17_23_stop () Int)
(declare-fun a17_24_yarn_body () Int)
(declare-fun a17_25_stop () Int)
(declare-fun a17_26_knit_body () Int)
(declare-fun a17_27_stop () Int)
(declare-fun a17_28_cut () Int)
(declare-fun a17_29_stop () Int)
(declare-fun a17_2_yarn_sleeve () Int)
(declare-fun a17_30_watch_for_a_piece () Int)
(declare-fun a17_31_stop () Int)
(declare-fun a17_32_stop () Int)
(declare-fun a17_33_watch_for_the_cut () Int)
(declare-fun a17_34_stop () Int)
(declare-fun a17_35_watch_for_a_piece () Int)
(declare-fun a17_36_stop () Int)
(declare-fun a17_37_stop () Int)
(declare-fun a17_38_watch_for_the_cut () Int)
(declare-fun a17_39_stop () Int)
(declare-fun a17_3_stop () Int)
(declare-fun a17_40_watch_for_a_piece () Int)
(declare-fun a17_41_stop () Int)
(declare-fun a17_42_stop () Int)
(declare-fun a17_43_watch_for_the_cut () Int)
(declare-fun a17_44_stop () Int)
(declare-fun a17_45_watch_for_a_piece () Int)
(declare-fun a17_46_stop () Int)
(declare-fun a17_47_stop () Int)
(declare-fun a17_48_watch_for_the_cut () Int)
(declare-fun a17_49_stop () Int)
(declare-fun a17_4_knit_sleeve () Int)
(declare-fun a17_50_watch_for_a_piece () Int)
(declare-fun a17_51_stop () Int)
(declare-fun a17_52_stop () Int)
(declare-fun a17_53_watch_for_the_cut () Int)
(declare-fun a17_54_stop () Int)
(declare-fun a17_55_both_end () Int)
(declare-fun a17_56_wait () Int)
(declare-fun a17_5_stop () Int)
(declare-fun a17_6_cut () Int)
(declare-fun a17_7_stop () Int)
(declare-fun a17_8_knit_sleeve () Int)
(declare-fun a17_9_stop () Int)
(declare-fun a18_10_yarn_collar () Int)
(declare-fun a18_11_knit_collar () Int)
(declare-fun a18_12_cut () Int)
(declare-fun a18_13_yarn_body () Int)
(declare-fun a18_14_knit_body () Int)
(declare-fun a18_15_cut () Int)
(declare-fun a18_16_watch_for_a_piece () Int)
(declare-fun a18_17_watch_for_the_cut () Int)
(declare-fun a18_18_watch_for_a_piece () Int)
(declare-fun a18_19_watch_for_the_cut () Int)
(declare-fun a18_1_race_end () Int)
(declare-fun a18_20_watch_for_a_piece () Int)
(declare-fun a18_21_watch_for_the_cut () Int)
(declare-fun a18_22_watch_for_a_piece () Int)
(declare-fun a18_23_watch_for_the_cut () Int)
(declare-fun a18_24_watch_for_a_piece () Int)
(declare-fun a18_25_watch_for_the_cut () Int)
(declare-fun a18_26_both_end () Int)
(declare-fun a18_27_wait () Int)
(declare-fun a18_28_stop () Int)
(declare-fun a18_2_yarn_sleeve () Int)
(declare-fun a18_3_knit_sleeve () Int)
(declare-fun a18_4_cut () Int)
(declare-fun a18_5_knit_sleeve () Int)
(declare-fun a18_6_cut () Int)
(declare-fun a18_7_yarn_body () Int)
(declare-fun a18_8_knit_body () Int)
(declare-fun a18_9_cut () Int)
(declare-fun a19_10_cut () Int)
(declare-fun a19_11_stop () Int)
(declare-fun a19_12_yarn_body () Int)
(declare-fun a19_13_stop () Int)
(declare-fun a19_14_knit_body () Int)
(declare-fun a19_15_stop () Int)
(declare-fun a19_16_cut () Int)
(declare-fun a19_17_stop () Int)
(declare-fun a19_18_yarn_collar () Int)
(declare-fun a19_19_stop () Int)
(declare-fun a19_1_race_end () Int)
(declare-fun a19_20_knit_collar () Int)
(declare-fun a19_21_stop () Int)
(declare-fun a19_22_cut () Int)
(declare-fun a19_23_stop () Int)
(declare-fun a19_24_yarn_body () Int)
(declare-fun a19_25_stop () Int)
(declare-fun a19_26_knit_body () Int)
(declare-fun a19_27_stop () Int)
(declare-fun a19_28_cut () Int)
(declare-fun a19_29_stop () Int)
(declare-fun a19_2_yarn_sleeve () Int)
(declare-fun a19_30_watch_for_a_piece () Int)
(declare-fun a19_31_stop () Int)
(declare-fun a19_32_stop () Int)
(declare-fun a19_33_watch_for_the_cut () Int)
(declare-fun a19_34_stop () Int)
(declare-fun a19_35_watch_for_a_piece () Int)
(declare-fun a19_36_stop () Int)
(declare-fun a19_37_stop () Int)
(declare-fun a19_38_watch_for_the_cut () Int)
(declare-fun a19_39_stop () Int)
(declare-fun a19_3_stop () Int)
(declare-fun a19_40_watch_for_a_piece () Int)
(declare-fun a19_41_stop () Int)
(declare-fun a19_42_stop () Int)
(declare-fun a19_43_watch_for_the_cut () Int)
(declare-fun a19_44_stop () Int)
(declare-fun a19_45_watch_for_a_piece () Int)
(declare-fun a19_46_stop () Int)
(declare-fun a19_47_stop () Int)
(declare-fun a19_48_watch_for_the_cut () Int)
(declare-fun a19_49_stop () Int)
(declare-fun a19_4_knit_sleeve () Int)
(declare-fun a19_50_watch_for_a_piece () Int)
(declare-fun a19_51_stop () Int)
(declare-fun a19_52_stop () Int)
(declare-fun a19_53_watch_for_the_cut () Int)
(declare-fun a19_54_stop () Int)
(declare-fun a19_55_both_end () Int)
(declare-fun a19_56_wait () Int)
(declare-fun a19_5_stop () Int)
(declare-fun a19_6_cut () Int)
(declare-fun a19_7_stop () Int)
(declare-fun a19_8_knit_sleeve () Int)
(declare-fun a19_9_stop () Int)
(declare-fun a1_10_cut () Int)
(declare-fun a1_11_stop () Int)
(declare-fun a1_12_yarn_body () Int)
(declare-fun a1_13_stop () Int)
(declare-fun a1_14_knit_body () Int)
(declare-fun a1_15_stop () Int)
(declare-fun a1_16_cut () Int)
(declare-fun a1_17_stop () Int)
(declare-fun a1_18_yarn_collar () Int)
(declare-fun a1_19_stop () Int)
(declare-fun a1_1_race_end () Int)
(declare-fun a1_20_knit_collar () Int)
(declare-fun a1_21_stop () Int)
(declare-fun a1_22_cut () Int)
(declare-fun a1_23_stop () Int)
(declare-fun a1_24_yarn_body () Int)
(declare-fun a1_25_stop () Int)
(declare-fun a1_26_knit_body () Int)
(declare-fun a1_27_stop () Int)
(declare-fun a1_28_cut () Int)
(declare-fun a1_29_stop () Int)
(declare-fun a1_2_yarn_sleeve () Int)
(declare-fun a1_30_watch_for_a_piece () Int)
(declare-fun a1_31_stop () Int)
(declare-fun a1_32_stop () Int)
(declare-fun a1_33_watch_for_the_cut () Int)
(declare-fun a1_34_stop () Int)
(declare-fun a1_35_watch_for_a_piece () Int)
(declare-fun a1_36_stop () Int)
(declare-fun a1_37_stop () Int)
(declare-fun a1_38_watch_for_the_cut () Int)
(declare-fun a1_39_stop () Int)
(declare-fun a1_3_stop () Int)
(declare-fun a1_40_watch_for_a_piece () Int)
(declare-fun a1_41_stop () Int)
(declare-fun a1_42_stop () Int)
(declare-fun a1_43_watch_for_the_cut () Int)
(declare-fun a1_44_stop () Int)
(declare-fun a1_45_watch_for_a_piece () Int)
(declare-fun a1_46_stop () Int)
(declare-fun a1_47_stop () Int)
(declare-fun a1_48_watch_for_the_cut () Int)
(declare-fun a1_49_stop () Int)
(declare-fun a1_4_knit_sleeve () Int)
(declare-fun a1_50_watch_for_a_piece () Int)
(declare-fun a1_51_stop () Int)
(declare-fun a1_52_stop () Int)
(declare-fun a1_53_watch_for_the_cut () Int)
(declare-fun a1_54_stop () Int)
(declare-fun a1_55_both_end () Int)
(declare-fun a1_56_wait () Int)
(declare-fun a1_5_stop () Int)
(declare-fun a1_6_cut () Int)
(declare-fun a1_7_stop () Int)
(declare-fun a1_8_knit_sleeve () Int)
(declare-fun a1_9_stop () Int)
(declare-fun a20_10_yarn_collar () Int)
(declare-fun a20_11_knit_collar () Int)
(declare-fun a20_12_cut () Int)
(declare-fun a20_13_yarn_body () Int)
(declare-fun a20_14_knit_body () Int)
(declare-fun a20_15_cut () Int)
(declare-fun a20_16_watch_for_a_piece () Int)
(declare-fun a20_17_watch_for_the_cut () Int)
(declare-fun a20_18_watch_for_a_piece () Int)
(declare-fun a20_19_watch_for_the_cut () Int)
(declare-fun a20_1_race_end () Int)
(declare-fun a20_20_watch_for_a_piece () Int)
(declare-fun a20_21_watch_for_the_cut () Int)
(declare-fun a20_22_watch_for_a_piece () Int)
(declare-fun a20_23_watch_for_the_cut () Int)
(declare-fun a20_24_watch_for_a_piece () Int)
(declare-fun a20_25_watch_for_the_cut () Int)
(declare-fun a20_26_both_end () Int)
(declare-fun a20_27_wait () Int)
(declare-fun a20_28_stop () Int)
(declare-fun a20_2_yarn_sleeve () Int)
(declare-fun a20_3_knit_sleeve () Int)
(declare-fun a20_4_cut () Int)
(declare-fun a20_5_knit_sleeve () Int)
(declare-fun a20_6_cut () Int)
(declare-fun a20_7_yarn_body () Int)
(declare-fun a20_8_knit_body () Int)
(declare-fun a20_9_cut () Int)
(declare-fun a21_10_cut () Int)
(declare-fun a21_11_stop () Int)
(declare-fun a21_12_yarn_body () Int)
(declare-fun a21_13_stop () Int)
(declare-fun a21_14_knit_body () Int)
(declare-fun a21_15_stop () Int)
(declare-fun a21_16_cut () Int)
(declare-fun a21_17_stop () Int)
(declare-fun a21_18_yarn_collar () Int)
(declare-fun a21_19_stop () Int)
(declare-fun a21_1_race_end () Int)
(declare-fun a21_20_knit_collar () Int)
(declare-fun a21_21_stop () Int)
(declare-fun a21_22_cut () Int)
(declare-fun a21_23_stop () Int)
(declare-fun a21_24_yarn_body () Int)
(declare-fun a21_25_stop () Int)
(declare-fun a21_26_knit_body () Int)
(declare-fun a21_27_stop () Int)
(declare-fun a21_28_cut () Int)
(declare-fun a21_29_stop () Int)
(declare-fun a21_2_yarn_sleeve () Int)
(declare-fun a21_30_watch_for_a_piece () Int)
(declare-fun a21_31_stop () Int)
(declare-fun a21_32_stop () Int)
(declare-fun a21_33_watch_for_the_cut () Int)
(declare-fun a21_34_stop () Int)
(declare-fun a21_35_watch_for_a_piece () Int)
(declare-fun a21_36_stop () Int)
(declare-fun a21_37_stop () Int)
(declare-fun a21_38_watch_for_the_cut () Int)
(declare-fun a21_39_stop () Int)
(declare-fun a21_3_stop () Int)
(declare-fun a21_40_watch_for_a_piece () Int)
(declare-fun a21_41_stop () Int)
(declare-fun a21_42_stop () Int)
(declare-fun a21_43_watch_for_the_cut () Int)
(declare-fun a21_44_stop () Int)
(declare-fun a21_45_watch_for_a_piece () Int)
(declare-fun a21_46_stop () Int)
(declare-fun a21_47_stop () Int)
(declare-fun a21_48_watch_for_the_cut () Int)
(declare-fun a21_49_stop () Int)
(declare-fun a21_4_knit_sleeve () Int)
(declare-fun a21_50_watch_for_a_piece () Int)
(declare-fun a21_51_stop () Int)
(declare-fun a21_52_stop () Int)
(declare-fun a21_53_watch_for_the_cut () Int)
(declare-fun a21_54_stop () Int)
(declare-fun a21_55_both_end () Int)
(declare-fun a21_56_wait () Int)
(declare-fun a21_5_stop () Int)
(declare-fun a21_6_cut () Int)
(declare-fun a21_7_stop () Int)
(declare-fun a21_8_knit_sleeve () Int)
(declare-fun a21_9_stop () Int)
(declare-fun a22_10_yarn_collar () Int)
(declare-fun a22_11_knit_collar () Int)
(declare-fun a22_12_cut () Int)
(declare-fun a22_13_yarn_body () Int)
(declare-fun a22_14_knit_body () Int)
(declare-fun a22_15_cut () Int)
(declare-fun a22_16_watch_for_a_piece () Int)
(declare-fun a22_17_watch_for_the_cut () Int)
(declare-fun a22_18_watch_for_a_piece () Int)
(declare-fun a22_19_watch_for_the_cut () Int)
(declare-fun a22_1_race_end () Int)
(declare-fun a22_20_watch_for_a_piece () Int)
(declare-fun a22_21_watch_for_the_cut () Int)
(declare-fun a22_22_watch_for_a_piece () Int)
(declare-fun a22_23_watch_for_the_cut () Int)
(declare-fun a22_24_watch_for_a_piece () Int)
(declare-fun a22_25_watch_for_the_cut () Int)
(declare-fun a22_26_both_end () Int)
(declare-fun a22_27_wait () Int)
(declare-fun a22_28_stop () Int)
(declare-fun a22_2_yarn_sleeve () Int)
(declare-fun a22_3_knit_sleeve () Int)
(declare-fun a22_4_cut () Int)
(declare-fun a22_5_knit_sleeve () Int)
(declare-fun a22_6_cut () Int)
(declare-fun a22_7_yarn_body () Int)
(declare-fun a22_8_knit_body () Int)
(declare-fun a22_9_cut () Int)
(declare-fun a23_10_cut () Int)
(declare-fun a23_11_stop () Int)
(declare-fun a23_12_yarn_body () Int)
(declare-fun a23_13_stop () Int)
(declare-fun a23_14_knit_body () Int)
(declare-fun a23_15_stop () Int)
(declare-fun a23_16_cut () Int)
(declare-fun a23_17_stop () Int)
(declare-fun a23_18_yarn_collar () Int)
(declare-fun a23_19_stop () Int)
(declare-fun a23_1_race_end () Int)
(declare-fun a23_20_knit_collar () Int)
(declare-fun a23_21_stop () Int)
(declare-fun a23_22_cut () Int)
(declare-fun a23_23_stop () Int)
(declare-fun a23_24_yarn_body () Int)
(declare-fun a23_25_stop () Int)
(declare-fun a23_26_knit_body () Int)
(declare-fun a23_27_stop () Int)
(declare-fun a23_28_cut () Int)
(declare-fun a23_29_stop () Int)
(declare-fun a23_2_yarn_sleeve () Int)
(declare-fun a23_30_watch_for_a_piece () Int)
(declare-fun a23_31_stop () Int)
(declare-fun a23_32_stop () Int)
(declare-fun a23_33_watch_for_the_cut () Int)
(declare-fun a23_34_stop () Int)
(declare-fun a23_35_watch_for_a_piece () Int)
(declare-fun a23_36_stop () Int)
(declare-fun a23_37_stop () Int)
(declare-fun a23_38_watch_for_the_cut () Int)
(declare-fun a23_39_stop () Int)
(declare-fun a23_3_stop () Int)
(declare-fun a23_40_watch_for_a_piece () Int)
(declare-fun a23_41_stop () Int)
(declare-fun a23_42_stop () Int)
(declare-fun a23_43_watch_for_the_cut () Int)
(declare-fun a23_44_stop () Int)
(declare-fun a23_45_watch_for_a_piece () Int)
(declare-fun a23_46_stop () Int)
(declare-fun a23_47_stop () Int)
(declare-fun a23_48_watch_for_the_cut () Int)
(declare-fun a23_49_stop () Int)
(declare-fun a23_4_knit_sleeve () Int)
(declare-fun a23_50_watch_for_a_piece () Int)
(declare-fun a23_51_stop () Int)
(declare-fun a23_52_stop () Int)
(declare-fun a23_53_watch_for_the_cut () Int)
(declare-fun a23_54_stop () Int)
(declare-fun a23_55_both_end () Int)
(declare-fun a23_56_wait () Int)
(declare-fun a23_5_stop () Int)
(declare-fun a23_6_cut () Int)
(declare-fun a23_7_stop () Int)
(declare-fun a23_8_knit_sleeve () Int)
(declare-fun a23_9_stop () Int)
(declare-fun a24_10_yarn_collar () Int)
(declare-fun a24_11_knit_collar () Int)
(declare-fun a24_12_cut () Int)
(declare-fun a24_13_yarn_body () Int)
(declare-fun a24_14_knit_body () Int)
(declare-fun a24_15_cut () Int)
(declare-fun a24_16_watch_for_a_piece () Int)
(declare-fun a24_17_watch_for_the_cut () Int)
(declare-fun a24_18_watch_for_a_piece () Int)
(declare-fun a24_19_watch_for_the_cut () Int)
(declare-fun a24_1_race_end () Int)
(declare-fun a24_20_watch_for_a_piece () Int)
(declare-fun a24_21_watch_for_the_cut () Int)
(declare-fun a24_22_watch_for_a_piece () Int)
(declare-fun a24_23_watch_for_the_cut () Int)
(declare-fun a24_24_watch_for_a_piece () Int)
(declare-fun a24_25_watch_for_the_cut () Int)
(declare-fun a24_26_both_end () Int)
(declare-fun a24_27_wait () Int)
(declare-fun a24_28_stop () Int)
(declare-fun a24_2_yarn_sleeve () Int)
(declare-fun a24_3_knit_sleeve () Int)
(declare-fun a24_4_cut () Int)
(declare-fun a24_5_knit_sleeve () Int)
(declare-fun a24_6_cut () Int)
(declare-fun a24_7_yarn_body () Int)
(declare-fun a24_8_knit_body () Int)
(declare-fun a24_9_cut () Int)
(declare-fun a25_10_cut () Int)
(declare-fun a25_11_stop () Int)
(declare-fun a25_12_yarn_body () Int)
(declare-fun a25_13_stop () Int)
(declare-fun a25_14_knit_body () Int)
(declare-fun a25_15_stop () Int)
(declare-fun a25_16_cut () Int)
(declare-fun a25_17_stop () Int)
(declare-fun a25_18_yarn_collar () Int)
(declare-fun a25_19_stop () Int)
(declare-fun a25_1_race_end () Int)
(declare-fun a25_20_knit_collar () Int)
(declare-fun a25_21_stop () Int)
(declare-fun a25_22_cut () Int)
(declare-fun a25_23_stop () Int)
(declare-fun a25_24_yarn_body () Int)
(declare-fun a25_25_stop () Int)
(declare-fun a25_26_knit_body () Int)
(declare-fun a25_27_stop () Int)
(declare-fun a25_28_cut () Int)
(declare-fun a25_29_stop () Int)
(declare-fun a25_2_yarn_sleeve () Int)
(declare-fun a25_30_watch_for_a_piece () Int)
(declare-fun a25_31_stop () Int)
(declare-fun a25_32_stop () Int)
(declare-fun a25_33_watch_for_the_cut () Int)
(declare-fun a25_34_stop () Int)
(declare-fun a25_35_watch_for_a_piece () Int)
(declare-fun a25_36_stop () Int)
(declare-fun a25_37_stop () Int)
(declare-fun a25_38_watch_for_the_cut () Int)
(declare-fun a25_39_stop () Int)
(declare-fun a25_3_stop () Int)
(declare-fun a25_40_watch_for_a_piece () Int)
(declare-fun a25_41_stop () Int)
(declare-fun a25_42_stop () Int)
(declare-fun a25_43_watch_for_the_cut () Int)
(declare-fun a25_44_stop () Int)
(declare-fun a25_45_watch_for_a_piece () Int)
(declare-fun a25_46_stop () Int)
(declare-fun a25_47_stop () Int)
(declare-fun a25_48_watch_for_the_cut () Int)
(declare-fun a25_49_stop () Int)
(declare-fun a25_4_knit_sleeve () Int)
(declare-fun a25_50_watch_for_a_piece () Int)
(declare-fun a25_51_stop () Int)
(declare-fun a25_52_stop () Int)
(declare-fun a25_53_watch_for_the_cut () Int)
(declare-fun a25_54_stop () Int)
(declare-fun a25_55_both_end () Int)
(declare-fun a25_56_wait () Int)
(declare-fun a25_5_stop () Int)
(declare-fun a25_6_cut () Int)
(declare-fun a25_7_stop () Int)
(declare-fun a25_8_knit_sleeve () Int)
(declare-fun a25_9_stop () Int)
(declare-fun a26_10_yarn_collar () Int)
(declare-fun a26_11_knit_collar () Int)
(declare-fun a26_12_cut () Int)
(declare-fun a26_13_yarn_body () Int)
(declare-fun a26_14_knit_body () Int)
(declare-fun a26_15_cut () Int)
(declare-fun a26_16_watch_for_a_piece () Int)
(declare-fun a26_17_watch_for_the_cut () Int)
(declare-fun a26_18_watch_for_a_piece () Int)
(declare-fun a26_19_watch_for_the_cut () Int)
(declare-fun a26_1_race_end () Int)
(declare-fun a26_20_watch_for_a_piece () Int)
(declare-fun a26_21_watch_for_the_cut () Int)
(declare-fun a26_22_watch_for_a_piece () Int)
(declare-fun a26_23_watch_for_the_cut () Int)
(declare-fun a26_24_watch_for_a_piece () Int)
(declare-fun a26_25_watch_for_the_cut () Int)
(declare-fun a26_26_both_end () Int)
(declare-fun a26_27_wait () Int)
(declare-fun a26_28_stop () Int)
(declare-fun a26_2_yarn_sleeve () Int)
(declare-fun a26_3_knit_sleeve () Int)
(declare-fun a26_4_cut () Int)
(declare-fun a26_5_knit_sleeve () Int)
(declare-fun a26_6_cut () Int)
(declare-fun a26_7_yarn_body () Int)
(declare-fun a26_8_knit_body () Int)
(declare-fun a26_9_cut () Int)
(declare-fun a27_10_cut () Int)
(declare-fun a27_11_stop () Int)
(declare-fun a27_12_yarn_body () Int)
(declare-fun a27_13_stop () Int)
(declare-fun a27_14_knit_body () Int)
(declare-fun a27_15_stop () Int)
(declare-fun a27_16_cut () Int)
(declare-fun a27_17_stop () Int)
(declare-fun a27_18_yarn_collar () Int)
(declare-fun a27_19_stop () Int)
(declare-fun a27_1_race_end () Int)
(declare-fun a27_20_knit_collar () Int)
(declare-fun a27_21_stop () Int)
(declare-fun a27_22_cut () Int)
(declare-fun a27_23_stop () Int)
(declare-fun a27_24_yarn_body () Int)
(declare-fun a27_25_stop () Int)
(declare-fun a27_26_knit_body () Int)
(declare-fun a27_27_stop () Int)
(declare-fun a27_28_cut () Int)
(declare-fun a27_29_stop () Int)
(declare-fun a27_2_yarn_sleeve () Int)
(declare-fun a27_30_watch_for_a_piece () Int)
(declare-fun a27_31_stop () Int)
(declare-fun a27_32_stop () Int)
(declare-fun a27_33_watch_for_the_cut () Int)
(declare-fun a27_34_stop () Int)
(declare-fun a27_35_watch_for_a_piece () Int)
(declare-fun a27_36_stop () Int)
(declare-fun a27_37_stop () Int)
(declare-fun a27_38_watch_for_the_cut () Int)
(declare-fun a27_39_stop () Int)
(declare-fun a27_3_stop () Int)
(declare-fun a27_40_watch_for_a_piece () Int)
(declare-fun a27_41_stop () Int)
(declare-fun a27_42_stop () Int)
(declare-fun a27_43_watch_for_the_cut () Int)
(declare-fun a27_44_stop () Int)
(declare-fun a27_45_watch_for_a_piece () Int)
(declare-fun a27_46_stop () Int)
(declare-fun a27_47_stop () Int)
(declare-fun a27_48_watch_for_the_cut () Int)
(declare-fun a27_49_stop () Int)
(declare-fun a27_4_knit_sleeve () Int)
(declare-fun a27_50_watch_for_a_piece () Int)
(declare-fun a27_51_stop () Int)
(declare-fun a27_52_stop () Int)
(declare-fun a27_53_watch_for_the_cut () Int)
(declare-fun a27_54_stop () Int)
(declare-fun a27_55_both_end () Int)
(declare-fun a27_56_wait () Int)
(declare-fun a27_5_stop () Int)
(declare-fun a27_6_cut () Int)
(declare-fun a27_7_stop () Int)
(declare-fun a27_8_knit_sleeve () Int)
(declare-fun a27_9_stop () Int)
(declare-fun a28_10_yarn_collar () Int)
(declare-fun a28_11_knit_collar () Int)
(declare-fun a28_12_cut () Int)
(declare-fun a28_13_yarn_body () Int)
(declare-fun a28_14_knit_body () Int)
(declare-fun a28_15_cut () Int)
(declare-fun a28_16_watch_for_a_piece () Int)
(declare-fun a28_17_watch_for_the_cut () Int)
(declare-fun a28_18_watch_for_a_piece () Int)
(declare-fun a28_19_watch_for_the_cut () Int)
(declare-fun a28_1_race_end () Int)
(declare-fun a28_20_watch_for_a_piece () Int)
(declare-fun a28_21_watch_for_the_cut () Int)
(declare-fun a28_22_watch_for_a_piece () Int)
(declare-fun a28_23_watch_for_the_cut () Int)
(declare-fun a28_24_watch_for_a_piece () Int)
(declare-fun a28_25_watch_for_the_cut () Int)
(declare-fun a28_26_both_end () Int)
(declare-fun a28_27_wait () Int)
(declare-fun a28_28_stop () Int)
(declare-fun a28_2_yarn_sleeve () Int)
(declare-fun a28_3_knit_sleeve () Int)
(declare-fun a28_4_cut () Int)
(declare-fun a28_5_knit_sleeve () Int)
(declare-fun a28_6_cut () Int)
(declare-fun a28_7_yarn_body () Int)
(declare-fun a28_8_knit_body () Int)
(declare-fun a28_9_cut () Int)
(declare-fun a29_10_cut () Int)
(declare-fun a29_11_stop () Int)
(declare-fun a29_12_yarn_body () Int)
(declare-fun a29_13_stop () Int)
(declare-fun a29_14_knit_body () Int)
(declare-fun a29_15_stop () Int)
(declare-fun a29_16_cut () Int)
(declare-fun a29_17_stop () Int)
(declare-fun a29_18_yarn_collar () Int)
(declare-fun a29_19_stop () Int)
(declare-fun a29_1_race_end () Int)
(declare-fun a29_20_knit_collar () Int)
(declare-fun a29_21_stop () Int)
(declare-fun a29_22_cut () Int)
(declare-fun a29_23_stop () Int)
(declare-fun a29_24_yarn_body () Int)
(declare-fun a29_25_stop () Int)
(declare-fun a29_26_knit_body () Int)
(declare-fun a29_27_stop () Int)
(declare-fun a29_28_cut () Int)
(declare-fun a29_29_stop () Int)
(declare-fun a29_2_yarn_sleeve () Int)
(declare-fun a29_30_watch_for_a_piece () Int)
(declare-fun a29_31_stop () Int)
(declare-fun a29_32_stop () Int)
(declare-fun a29_33_watch_for_the_cut () Int)
(declare-fun a29_34_stop () Int)
(declare-fun a29_35_watch_for_a_piece () Int)
(declare-fun a29_36_stop () Int)
(declare-fun a29_37_stop () Int)
(declare-fun a29_38_watch_for_the_cut () Int)
(declare-fun a29_39_stop () Int)
(declare-fun a29_3_stop () Int)
(declare-fun a29_40_watch_for_a_piece () Int)
(declare-fun a29_41_stop () Int)
(declare-fun a29_42_stop () Int)
(declare-fun a29_43_watch_for_the_cut () Int)
(declare-fun a29_44_stop () Int)
(declare-fun a29_45_watch_for_a_piece () Int)
(declare-fun a29_46_stop () Int)
(declare-fun a29_47_stop () Int)
(declare-fun a29_48_watch_for_the_cut () Int)
(declare-fun a29_49_stop () Int)
(declare-fun a29_4_knit_sleeve () Int)
(declare-fun a29_50_watch_for_a_piece () Int)
(declare-fun a29_51_stop () Int)
(declare-fun a29_52_stop () Int)
(declare-fun a29_53_watch_for_the_cut () Int)
(declare-fun a29_54_stop () Int)
(declare-fun a29_55_both_end () Int)
(declare-fun a29_56_wait () Int)
(declare-fun a29_5_stop () Int)
(declare-fun a29_6_cut () Int)
(declare-fun a29_7_stop () Int)
(declare-fun a29_8_knit_sleeve () Int)
(declare-fun a29_9_stop () Int)
(declare-fun a2_10_yarn_collar () Int)
(declare-fun a2_11_knit_collar () Int)
(declare-fun a2_12_cut () Int)
(declare-fun a2_13_yarn_body () Int)
(declare-fun a2_14_knit_body () Int)
(declare-fun a2_15_cut () Int)
(declare-fun a2_16_watch_for_a_piece () Int)
(declare-fun a2_17_watch_for_the_cut () Int)
(declare-fun a2_18_watch_for_a_piece () Int)
(declare-fun a2_19_watch_for_the_cut () Int)
(declare-fun a2_1_race_end () Int)
(declare-fun a2_20_watch_for_a_piece () Int)
(declare-fun a2_21_watch_for_the_cut () Int)
(declare-fun a2_22_watch_for_a_piece () Int)
(declare-fun a2_23_watch_for_the_cut () Int)
(declare-fun a2_24_watch_for_a_piece () Int)
(declare-fun a2_25_watch_for_the_cut () Int)
(declare-fun a2_26_both_end () Int)
(declare-fun a2_27_wait () Int)
(declare-fun a2_28_stop () Int)
(declare-fun a2_2_yarn_sleeve () Int)
(declare-fun a2_3_knit_sleeve () Int)
(declare-fun a2_4_cut () Int)
(declare-fun a2_5_knit_sleeve () Int)
(declare-fun a2_6_cut () Int)
(declare-fun a2_7_yarn_body () Int)
(declare-fun a2_8_knit_body () Int)
(declare-fun a2_9_cut () Int)
(declare-fun a30_10_yarn_collar () Int)
(declare-fun a30_11_knit_collar () Int)
(declare-fun a30_12_cut () Int)
(declare-fun a30_13_yarn_body () Int)
(declare-fun a30_14_knit_body () Int)
(declare-fun a30_15_cut () Int)
(declare-fun a30_16_watch_for_a_piece () Int)
(declare-fun a30_17_watch_for_the_cut () Int)
(declare-fun a30_18_watch_for_a_piece () Int)
(declare-fun a30_19_watch_for_the_cut () Int)
(declare-fun a30_1_race_end () Int)
(declare-fun a30_20_watch_for_a_piece () Int)
(declare-fun a30_21_watch_for_the_cut () Int)
(declare-fun a30_22_watch_for_a_piece () Int)
(declare-fun a30_23_watch_for_the_cut () Int)
(declare-fun a30_24_watch_for_a_piece () Int)
(declare-fun a30_25_watch_for_the_cut () Int)
(declare-fun a30_26_both_end () Int)
(declare-fun a30_27_wait () Int)
(declare-fun a30_28_stop () Int)
(declare-fun a30_2_yarn_sleeve () Int)
(declare-fun a30_3_knit_sleeve () Int)
(declare-fun a30_4_cut () Int)
(declare-fun a30_5_knit_sleeve () Int)
(declare-fun a30_6_cut () Int)
(declare-fun a30_7_yarn_body () Int)
(declare-fun a30_8_knit_body () Int)
(declare-fun a30_9_cut () Int)
(declare-fun a31_10_cut () Int)
(declare-fun a31_11_stop () Int)
(declare-fun a31_12_yarn_body () Int)
(declare-fun a31_13_stop () Int)
(declare-fun a31_14_knit_body () Int)
(declare-fun a31_15_stop () Int)
(declare-fun a31_16_cut () Int)
(declare-fun a31_17_stop () Int)
(declare-fun a31_18_yarn_collar () Int)
(declare-fun a31_19_stop () Int)
(declare-fun a31_1_race_end () Int)
(declare-fun a31_20_knit_collar () Int)
(declare-fun a31_21_stop () Int)
(declare-fun a31_22_cut () Int)
(declare-fun a31_23_stop () Int)
(declare-fun a31_24_yarn_body () Int)
(declare-fun a31_25_stop () Int)
(declare-fun a31_26_knit_body () Int)
(declare-fun a31_27_stop () Int)
(declare-fun a31_28_cut () Int)
(declare-fun a31_29_stop () Int)
(declare-fun a31_2_yarn_sleeve () Int)
(declare-fun a31_30_watch_for_a_piece () Int)
(declare-fun a31_31_stop () Int)
(declare-fun a31_32_stop () Int)
(declare-fun a31_33_watch_for_the_cut () Int)
(declare-fun a31_34_stop () Int)
(declare-fun a31_35_watch_for_a_piece () Int)
(declare-fun a31_36_stop () Int)
(declare-fun a31_37_stop () Int)
(declare-fun a31_38_watch_for_the_cut () Int)
(declare-fun a31_39_stop () Int)
(declare-fun a31_3_stop () Int)
(declare-fun a31_40_watch_for_a_piece () Int)
(declare-fun a31_41_stop () Int)
(declare-fun a31_42_stop () Int)
(declare-fun a31_43_watch_for_the_cut () Int)
(declare-fun a31_44_stop () Int)
(declare-fun a31_45_watch_for_a_piece () Int)
(declare-fun a31_46_stop () Int)
(declare-fun a31_47_stop () Int)
(declare-fun a31_48_watch_for_the_cut () Int)
(declare-fun a31_49_stop () Int)
(declare-fun a31_4_knit_sleeve () Int)
(declare-fun a31_50_watch_for_a_piece () Int)
(declare-fun a31_51_stop () Int)
(declare-fun a31_52_stop () Int)
(declare-fun a31_53_watch_for_the_cut () Int)
(declare-fun a31_54_stop () Int)
(declare-fun a31_55_both_end () Int)
(declare-fun a31_56_wait () Int)
(declare-fun a31_5_stop () Int)
(declare-fun a31_6_cut () Int)
(declare-fun a31_7_stop () Int)
(declare-fun a31_8_knit_sleeve () Int)
(declare-fun a31_9_stop () Int)
(declare-fun a32_10_yarn_collar () Int)
(declare-fun a32_11_knit_collar () Int)
(declare-fun a32_12_cut () Int)
(declare-fun a32_13_yarn_body () Int)
(declare-fun a32_14_knit_body () Int)
(declare-fun a32_15_cut () Int)
(declare-fun a32_16_watch_for_a_piece () Int)
(declare-fun a32_17_watch_for_the_cut () Int)
(declare-fun a32_18_watch_for_a_piece () Int)
(declare-fun a32_19_watch_for_the_cut () Int)
(declare-fun a32_1_race_end () Int)
(declare-fun a32_20_watch_for_a_piece () Int)
(declare-fun a32_21_watch_for_the_cut () Int)
(declare-fun a32_22_watch_for_a_piece () Int)
(declare-fun a32_23_watch_for_the_cut () Int)
(declare-fun a32_24_watch_for_a_piece () Int)
(declare-fun a32_25_watch_for_the_cut () Int)
(declare-fun a32_26_both_end () Int)
(declare-fun a32_27_wait () Int)
(declare-fun a32_28_stop () Int)
(declare-fun a32_2_yarn_sleeve () Int)
(declare-fun a32_3_knit_sleeve () Int)
(declare-fun a32_4_cut () Int)
(declare-fun a32_5_knit_sleeve () Int)
(declare-fun a32_6_cut () Int)
(declare-fun a32_7_yarn_body () Int)
(declare-fun a32_8_knit_body () Int)
(declare-fun a32_9_cut () Int)
(declare-fun a33_10_cut () Int)
(declare-fun a33_11_stop () Int)
(declare-fun a33_12_yarn_body () Int)
(declare-fun a33_13_stop () Int)
(declare-fun a33_14_knit_body () Int)
(declare-fun a33_15_stop () Int)
(declare-fun a33_16_cut () Int)
(declare-fun a33_17_stop () Int)
(declare-fun a33_18_yarn_collar () Int)
(declare-fun a33_19_stop () Int)
(declare-fun a33_1_race_end () Int)
(declare-fun a33_20_knit_collar () Int)
(declare-fun a33_21_stop () Int)
(declare-fun a33_22_cut () Int)
(declare-fun a33_23_stop () Int)
(declare-fun a33_24_yarn_body () Int)
(declare-fun a33_25_stop () Int)
(declare-fun a33_26_knit_body () Int)
(declare-fun a33_27_stop () Int)
(declare-fun a33_28_cut () Int)
(declare-fun a33_29_stop () Int)
(declare-fun a33_2_yarn_sleeve () Int)
(declare-fun a33_30_watch_for_a_piece () Int)
(declare-fun a33_31_stop () Int)
(declare-fun a33_32_stop () Int)
(declare-fun a33_33_watch_for_the_cut () Int)
(declare-fun a33_34_stop () Int)
(declare-fun a33_35_watch_for_a_piece () Int)
(declare-fun a33_36_stop () Int)
(declare-fun a33_37_stop () Int)
(declare-fun a33_38_watch_for_the_cut () Int)
(declare-fun a33_39_stop () Int)
(declare-fun a33_3_stop () Int)
(declare-fun a33_40_watch_for_a_piece () Int)
(declare-fun a33_41_stop () Int)
(declare-fun a33_42_stop () Int)
(declare-fun a33_43_watch_for_the_cut () Int)
(declare-fun a33_44_stop () Int)
(declare-fun a33_45_watch_for_a_piece () Int)
(declare-fun a33_46_stop () Int)
(declare-fun a33_47_stop () Int)
(declare-fun a33_48_watch_for_the_cut () Int)
(declare-fun a33_49_stop () Int)
(declare-fun a33_4_knit_sleeve () Int)
(declare-fun a33_50_watch_for_a_piece () Int)
(declare-fun a33_51_stop () Int)
(declare-fun a33_52_stop () Int)
(declare-fun a33_53_watch_for_the_cut () Int)
(declare-fun a33_54_stop () Int)
(declare-fun a33_55_both_end () Int)
(declare-fun a33_56_wait () Int)
(declare-fun a33_5_stop () Int)
(declare-fun a33_6_cut () Int)
(declare-fun a33_7_stop () Int)
(declare-fun a33_8_knit_sleeve () Int)
(declare-fun a33_9_stop () Int)
(declare-fun a34_10_yarn_collar () Int)
(declare-fun a34_11_knit_collar () Int)
(declare-fun a34_12_cut () Int)
(declare-fun a34_13_yarn_body () Int)
(declare-fun a34_14_knit_body () Int)
(declare-fun a34_15_cut () Int)
(declare-fun a34_16_watch_for_a_piece () Int)
(declare-fun a34_17_watch_for_the_cut () Int)
(declare-fun a34_18_watch_for_a_piece () Int)
(declare-fun a34_19_watch_for_the_cut () Int)
(declare-fun a34_1_race_end () Int)
(declare-fun a34_20_watch_for_a_piece () Int)
(declare-fun a34_21_watch_for_the_cut () Int)
(declare-fun a34_22_watch_for_a_piece () Int)
(declare-fun a34_23_watch_for_the_cut () Int)
(declare-fun a34_24_watch_for_a_piece () Int)
(declare-fun a34_25_watch_for_the_cut () Int)
(declare-fun a34_26_both_end () Int)
(declare-fun a34_27_wait () Int)
(declare-fun a34_28_stop () Int)
(declare-fun a34_2_yarn_sleeve () Int)
(declare-fun a34_3_knit_sleeve () Int)
(declare-fun a34_4_cut () Int)
(declare-fun a34_5_knit_sleeve () Int)
(declare-fun a34_6_cut () Int)
(declare-fun a34_7_yarn_body () Int)
(declare-fun a34_8_knit_body () Int)
(declare-fun a34_9_cut () Int)
(declare-fun a35_10_cut () Int)
(declare-fun a35_11_stop () Int)
(declare-fun a35_12_yarn_body () Int)
(declare-fun a35_13_stop () Int)
(declare-fun a35_14_knit_body () Int)
(declare-fun a35_15_stop () Int)
(declare-fun a35_16_cut () Int)
(declare-fun a35_17_stop () Int)
(declare-fun a35_18_yarn_collar () Int)
(declare-fun a35_19_stop () Int)
(declare-fun a35_1_race_end () Int)
(declare-fun a35_20_knit_collar () Int)
(declare-fun a35_21_stop () Int)
(declare-fun a35_22_cut () Int)
(declare-fun a35_23_stop () Int)
(declare-fun a35_24_yarn_body () Int)
(declare-fun a35_25_stop () Int)
(declare-fun a35_26_knit_body () Int)
(declare-fun a35_27_stop () Int)
(declare-fun a35_28_cut () Int)
(declare-fun a35_29_stop () Int)
(declare-fun a35_2_yarn_sleeve () Int)
(declare-fun a35_30_watch_for_a_piece () Int)
(declare-fun a35_31_stop () Int)
(declare-fun a35_32_stop () Int)
(declare-fun a35_33_watch_for_the_cut () Int)
(declare-fun a35_34_stop () Int)
(declare-fun a35_35_watch_for_a_piece () Int)
(declare-fun a35_36_stop () Int)
(declare-fun a35_37_stop () Int)
(declare-fun a35_38_watch_for_the_cut () Int)
(declare-fun a35_39_stop () Int)
(declare-fun a35_3_stop () Int)
(declare-fun a35_40_watch_for_a_piece () Int)
(declare-fun a35_41_stop () Int)
(declare-fun a35_42_stop () Int)
(declare-fun a35_43_watch_for_the_cut () Int)
(declare-fun a35_44_stop () Int)
(declare-fun a35_45_watch_for_a_piece () Int)
(declare-fun a35_46_stop () Int)
(declare-fun a35_47_stop () Int)
(declare-fun a35_48_watch_for_the_cut () Int)
(declare-fun a35_49_stop () Int)
(declare-fun a35_4_knit_sleeve () Int)
(declare-fun a35_50_watch_for_a_piece () Int)
(declare-fun a35_51_stop () Int)
(declare-fun a35_52_stop () Int)
(declare-fun a35_53_watch_for_the_cut () Int)
(declare-fun a35_54_stop () Int)
(declare-fun a35_55_both_end () Int)
(declare-fun a35_56_wait () Int)
(declare-fun a35_5_stop () Int)
(declare-fun a35_6_cut () Int)
(declare-fun a35_7_stop () Int)
(declare-fun a35_8_knit_sleeve () Int)
(declare-fun a35_9_stop () Int)
(declare-fun a36_10_yarn_collar () Int)
(declare-fun a36_11_knit_collar () Int)
(declare-fun a36_12_cut () Int)
(declare-fun a36_13_yarn_body () Int)
(declare-fun a36_14_knit_body () Int)
(declare-fun a36_15_cut () Int)
(declare-fun a36_16_watch_for_a_piece () Int)
(declare-fun a36_17_watch_for_the_cut () Int)
(declare-fun a36_18_watch_for_a_piece () Int)
(declare-fun a36_19_watch_for_the_cut () Int)
(declare-fun a36_1_race_end () Int)
(declare-fun a36_20_watch_for_a_piece () Int)
(declare-fun a36_21_watch_for_the_cut () Int)
(declare-fun a36_22_watch_for_a_piece () Int)
(declare-fun a36_23_watch_for_the_cut () Int)
(declare-fun a36_24_watch_for_a_piece () Int)
(declare-fun a36_25_watch_for_the_cut () Int)
(declare-fun a36_26_both_end () Int)
(declare-fun a36_27_wait () Int)
(declare-fun a36_28_stop () Int)
(declare-fun a36_2_yarn_sleeve () Int)
(declare-fun a36_3_knit_sleeve () Int)
(declare-fun a36_4_cut () Int)
(declare-fun a36_5_knit_sleeve () Int)
(declare-fun a36_6_cut () Int)
(declare-fun a36_7_yarn_body () Int)
(declare-fun a36_8_knit_body () Int)
(declare-fun a36_9_cut () Int)
(declare-fun a37_10_cut () Int)
(declare-fun a37_11_stop () Int)
(declare-fun a37_12_yarn_body () Int)
(declare-fun a37_13_stop () Int)
(declare-fun a37_14_knit_body () Int)
(declare-fun a37_15_stop () Int)
(declare-fun a37_16_cut () Int)
(declare-fun a37_17_stop () Int)
(declare-fun a37_18_yarn_collar () Int)
(declare-fun a37_19_stop () Int)
(declare-fun a37_1_race_end () Int)
(declare-fun a37_20_knit_collar () Int)
(declare-fun a37_21_stop () Int)
(declare-fun a37_22_cut () Int)
(declare-fun a37_23_stop () Int)
(declare-fun a37_24_yarn_body () Int)
(declare-fun a37_25_stop () Int)
(declare-fun a37_26_knit_body () Int)
(declare-fun a37_27_stop () Int)
(declare-fun a37_28_cut () Int)
(declare-fun a37_29_stop () Int)
(declare-fun a37_2_yarn_sleeve () Int)
(declare-fun a37_30_watch_for_a_piece () Int)
(declare-fun a37_31_stop () Int)
(declare-fun a37_32_stop () Int)
(declare-fun a37_33_watch_for_the_cut () Int)
(declare-fun a37_34_stop () Int)
(declare-fun a37_35_watch_for_a_piece () Int)
(declare-fun a37_36_stop () Int)
(declare-fun a37_37_stop () Int)
(declare-fun a37_38_watch_for_the_cut () Int)
(declare-fun a37_39_stop () Int)
(declare-fun a37_3_stop () Int)
(declare-fun a37_40_watch_for_a_piece () Int)
(declare-fun a37_41_stop () Int)
(declare-fun a37_42_stop () Int)
(declare-fun a37_43_watch_for_the_cut () Int)
(declare-fun a37_44_stop () Int)
(declare-fun a37_45_watch_for_a_piece () Int)
(declare-fun a37_46_stop () Int)
(declare-fun a37_47_stop () Int)
(declare-fun a37_48_watch_for_the_cut () Int)
(declare-fun a37_49_stop () Int)
(declare-fun a37_4_knit_sleeve () Int)
(declare-fun a37_50_watch_for_a_piece () Int)
(declare-fun a37_51_stop () Int)
(declare-fun a37_52_stop () Int)
(declare-fun a37_53_watch_for_the_cut () Int)
(declare-fun a37_54_stop () Int)
(declare-fun a37_55_both_end () Int)
(declare-fun a37_56_wait () Int)
(declare-fun a37_5_stop () Int)
(declare-fun a37_6_cut () Int)
(declare-fun a37_7_stop () Int)
(declare-fun a37_8_knit_sleeve () Int)
(declare-fun a37_9_stop () Int)
(declare-fun a38_10_yarn_collar () Int)
(declare-fun a38_11_knit_collar () Int)
(declare-fun a38_12_cut () Int)
(declare-fun a38_13_yarn_body () Int)
(declare-fun a38_14_knit_body () Int)
(declare-fun a38_15_cut () Int)
(declare-fun a38_16_watch_for_a_piece () Int)
(declare-fun a38_17_watch_for_the_cut () Int)
(declare-fun a38_18_watch_for_a_piece () Int)
(declare-fun a38_19_watch_for_the_cut () Int)
(declare-fun a38_1_race_end () Int)
(declare-fun a38_20_watch_for_a_piece () Int)
(declare-fun a38_21_watch_for_the_cut () Int)
(declare-fun a38_22_watch_for_a_piece () Int)
(declare-fun a38_23_watch_for_the_cut () Int)
(declare-fun a38_24_watch_for_a_piece () Int)
(declare-fun a38_25_watch_for_the_cut () Int)
(declare-fun a38_26_both_end () Int)
(declare-fun a38_27_wait () Int)
(declare-fun a38_28_stop () Int)
(declare-fun a38_2_yarn_sleeve () Int)
(declare-fun a38_3_knit_sleeve () Int)
(declare-fun a38_4_cut () Int)
(declare-fun a38_5_knit_sleeve () Int)
(declare-fun a38_6_cut () Int)
(declare-fun a38_7_yarn_body () Int)
(declare-fun a38_8_knit_body () Int)
(declare-fun a38_9_cut () Int)
(declare-fun a39_10_cut () Int)
(declare-fun a39_11_stop () Int)
(declare-fun a39_12_yarn_body () Int)
(declare-fun a39_13_stop () Int)
(declare-fun a39_14_knit_body () Int)
(declare-fun a39_15_stop () Int)
(declare-fun a39_16_cut () Int)
(declare-fun a39_17_stop () Int)
(declare-fun a39_18_yarn_collar () Int)
(declare-fun a39_19_stop () Int)
(declare-fun a39_1_race_end () Int)
(declare-fun a39_20_knit_collar () Int)
(declare-fun a39_21_stop () Int)
(declare-fun a39_22_cut () Int)
(declare-fun a39_23_stop () Int)
(declare-fun a39_24_yarn_body () Int)
(declare-fun a39_25_stop () Int)
(declare-fun a39_26_knit_body () Int)
(declare-fun a39_27_stop () Int)
(declare-fun a39_28_cut () Int)
(declare-fun a39_29_stop () Int)
(declare-fun a39_2_yarn_sleeve () Int)
(declare-fun a39_30_watch_for_a_piece () Int)
(declare-fun a39_31_stop () Int)
(declare-fun a39_32_stop () Int)
(declare-fun a39_33_watch_for_the_cut () Int)
(declare-fun a39_34_stop () Int)
(declare-fun a39_35_watch_for_a_piece () Int)
(declare-fun a39_36_stop () Int)
(declare-fun a39_37_stop () Int)
(declare-fun a39_38_watch_for_the_cut () Int)
(declare-fun a39_39_stop () Int)
(declare-fun a39_3_stop () Int)
(declare-fun a39_40_watch_for_a_piece () Int)
(declare-fun a39_41_stop () Int)
(declare-fun a39_42_stop () Int)
(declare-fun a39_43_watch_for_the_cut () Int)
(declare-fun a39_44_stop () Int)
(declare-fun a39_45_watch_for_a_piece () Int)
(declare-fun a39_46_stop () Int)
(declare-fun a39_47_stop () Int)
(declare-fun a39_48_watch_for_the_cut () Int)
(declare-fun a39_49_stop () Int)
(declare-fun a39_4_knit_sleeve () Int)
(declare-fun a39_50_watch_for_a_piece () Int)
(declare-fun a39_51_stop () Int)
(declare-fun a39_52_stop () Int)
(declare-fun a39_53_watch_for_the_cut () Int)
(declare-fun a39_54_stop () Int)
(declare-fun a39_55_both_end () Int)
(declare-fun a39_56_wait () Int)
(declare-fun a39_5_stop () Int)
(declare-fun a39_6_cut () Int)
(declare-fun a39_7_stop () Int)
(declare-fun a39_8_knit_sleeve () Int)
(declare-fun a39_9_stop () Int)
(declare-fun a3_10_cut () Int)
(declare-fun a3_11_stop () Int)
(declare-fun a3_12_yarn_body () Int)
(declare-fun a3_13_stop () Int)
(declare-fun a3_14_knit_body () Int)
(declare-fun a3_15_stop () Int)
(declare-fun a3_16_cut () Int)
(declare-fun a3_17_stop () Int)
(declare-fun a3_18_yarn_collar () Int)
(declare-fun a3_19_stop () Int)
(declare-fun a3_1_race_end () Int)
(declare-fun a3_20_knit_collar () Int)
(declare-fun a3_21_stop () Int)
(declare-fun a3_22_cut () Int)
(declare-fun a3_23_stop () Int)
(declare-fun a3_24_yarn_body () Int)
(declare-fun a3_25_stop () Int)
(declare-fun a3_26_knit_body () Int)
(declare-fun a3_27_stop () Int)
(declare-fun a3_28_cut () Int)
(declare-fun a3_29_stop () Int)
(declare-fun a3_2_yarn_sleeve () Int)
(declare-fun a3_30_watch_for_a_piece () Int)
(declare-fun a3_31_stop () Int)
(declare-fun a3_32_stop () Int)
(declare-fun a3_33_watch_for_the_cut () Int)
(declare-fun a3_34_stop () Int)
(declare-fun a3_35_watch_for_a_piece () Int)
(declare-fun a3_36_stop () Int)
(declare-fun a3_37_stop () Int)
(declare-fun a3_38_watch_for_the_cut () Int)
(declare-fun a3_39_stop () Int)
(declare-fun a3_3_stop () Int)
(declare-fun a3_40_watch_for_a_piece () Int)
(declare-fun a3_41_stop () Int)
(declare-fun a3_42_stop () Int)
(declare-fun a3_43_watch_for_the_cut () Int)
(declare-fun a3_44_stop () Int)
(declare-fun a3_45_watch_for_a_piece () Int)
(declare-fun a3_46_stop () Int)
(declare-fun a3_47_stop () Int)
(declare-fun a3_48_watch_for_the_cut () Int)
(declare-fun a3_49_stop () Int)
(declare-fun a3_4_knit_sleeve () Int)
(declare-fun a3_50_watch_for_a_piece () Int)
(declare-fun a3_51_stop () Int)
(declare-fun a3_52_stop () Int)
(declare-fun a3_53_watch_for_the_cut () Int)
(declare-fun a3_54_stop () Int)
(declare-fun a3_55_both_end () Int)
(declare-fun a3_56_wait () Int)
(declare-fun a3_5_stop () Int)
(declare-fun a3_6_cut () Int)
(declare-fun a3_7_stop () Int)
(declare-fun a3_8_knit_sleeve () Int)
(declare-fun a3_9_stop () Int)
(declare-fun a40_10_yarn_collar () Int)
(declare-fun a40_11_knit_collar () Int)
(declare-fun a40_12_cut () Int)
(declare-fun a40_13_yarn_body () Int)
(declare-fun a40_14_knit_body () Int)
(declare-fun a40_15_cut () Int)
(declare-fun a40_16_watch_for_a_piece () Int)
(declare-fun a40_17_watch_for_the_cut () Int)
(declare-fun a40_18_watch_for_a_piece () Int)
(declare-fun a40_19_watch_for_the_cut () Int)
(declare-fun a40_1_race_end () Int)
(declare-fun a40_20_watch_for_a_piece () Int)
(declare-fun a40_21_watch_for_the_cut () Int)
(declare-fun a40_22_watch_for_a_piece () Int)
(declare-fun a40_23_watch_for_the_cut () Int)
(declare-fun a40_24_watch_for_a_piece () Int)
(declare-fun a40_25_watch_for_the_cut () Int)
(declare-fun a40_26_both_end () Int)
(declare-fun a40_27_wait () Int)
(declare-fun a40_28_stop () Int)
(declare-fun a40_2_yarn_sleeve () Int)
(declare-fun a40_3_knit_sleeve () Int)
(declare-fun a40_4_cut () Int)
(declare-fun a40_5_knit_sleeve () Int)
(declare-fun a40_6_cut () Int)
(declare-fun a40_7_yarn_body () Int)
(declare-fun a40_8_knit_body () Int)
(declare-fun a40_9_cut () Int)
(declare-fun a41_10_cut () Int)
(declare-fun a41_11_stop () Int)
(declare-fun a41_12_yarn_body () Int)
(declare-fun a41_13_stop () Int)
(declare-fun a41_14_knit_body () Int)
(declare-fun a41_15_stop () Int)
(declare-fun a41_16_cut () Int)
(declare-fun a41_17_stop () Int)
(declare-fun a41_18_yarn_collar () Int)
(declare-fun a41_19_stop () Int)
(declare-fun a41_1_race_end () Int)
(declare-fun a41_20_knit_collar () Int)
(declare-fun a41_21_stop () Int)
(declare-fun a41_22_cut () Int)
(declare-fun a41_23_stop () Int)
(declare-fun a41_24_yarn_body () Int)
(declare-fun a41_25_stop () Int)
(declare-fun a41_26_knit_body () Int)
(declare-fun a41_27_stop () Int)
(declare-fun a41_28_cut () Int)
(declare-fun a41_29_stop () Int)
(declare-fun a41_2_yarn_sleeve () Int)
(declare-fun a41_30_watch_for_a_piece () Int)
(declare-fun a41_31_stop () Int)
(declare-fun a41_32_stop () Int)
(declare-fun a41_33_watch_for_the_cut () Int)
(declare-fun a41_34_stop () Int)
(declare-fun a41_35_watch_for_a_piece () Int)
(declare-fun a41_36_stop () Int)
(declare-fun a41_37_stop () Int)
(declare-fun a41_38_watch_for_the_cut () Int)
(declare-fun a41_39_stop () Int)
(declare-fun a41_3_stop () Int)
(declare-fun a41_40_watch_for_a_piece () Int)
(declare-fun a41_41_stop () Int)
(declare-fun a41_42_stop () Int)
(declare-fun a41_43_watch_for_the_cut () Int)
(declare-fun a41_44_stop () Int)
(declare-fun a41_45_watch_for_a_piece () Int)
(declare-fun a41_46_stop () Int)
(declare-fun a41_47_stop () Int)
(declare-fun a41_48_watch_for_the_cut () Int)
(declare-fun a41_49_stop () Int)
(declare-fun a41_4_knit_sleeve () Int)
(declare-fun a41_50_watch_for_a_piece () Int)
(declare-fun a41_51_stop () Int)
(declare-fun a41_52_stop () Int)
(declare-fun a41_53_watch_for_the_cut () Int)
(declare-fun a41_54_stop () Int)
(declare-fun a41_55_both_end () Int)
(declare-fun a41_56_wait () Int)
(declare-fun a41_5_stop () Int)
(declare-fun a41_6_cut () Int)
(declare-fun a41_7_stop () Int)
(declare-fun a41_8_knit_sleeve () Int)
(declare-fun a41_9_stop () Int)
(declare-fun a42_10_yarn_collar () Int)
(declare-fun a42_11_knit_collar () Int)
(declare-fun a42_12_cut () Int)
(declare-fun a42_13_yarn_body () Int)
(declare-fun a42_14_knit_body () Int)
(declare-fun a42_15_cut () Int)
(declare-fun a42_16_watch_for_a_piece () Int)
(declare-fun a42_17_watch_for_the_cut () Int)
(declare-fun a42_18_watch_for_a_piece () Int)
(declare-fun a42_19_watch_for_the_cut () Int)
(declare-fun a42_1_race_end () Int)
(declare-fun a42_20_watch_for_a_piece () Int)
(declare-fun a42_21_watch_for_the_cut () Int)
(declare-fun a42_22_watch_for_a_piece () Int)
(declare-fun a42_23_watch_for_the_cut () Int)
(declare-fun a42_24_watch_for_a_piece () Int)
(declare-fun a42_25_watch_for_the_cut () Int)
(declare-fun a42_26_both_end () Int)
(declare-fun a42_27_wait () Int)
(declare-fun a42_28_stop () Int)
(declare-fun a42_2_yarn_sleeve () Int)
(declare-fun a42_3_knit_sleeve () Int)
(declare-fun a42_4_cut () Int)
(declare-fun a42_5_knit_sleeve () Int)
(declare-fun a42_6_cut () Int)
(declare-fun a42_7_yarn_body () Int)
(declare-fun a42_8_knit_body () Int)
(declare-fun a42_9_cut () Int)
(declare-fun a43_10_cut () Int)
(declare-fun a43_11_stop () Int)
(declare-fun a43_12_yarn_body () Int)
(declare-fun a43_13_stop () Int)
(declare-fun a43_14_knit_body () Int)
(declare-fun a43_15_stop () Int)
(declare-fun a43_16_cut () Int)
(declare-fun a43_17_stop () Int)
(declare-fun a43_18_yarn_collar () Int)
(declare-fun a43_19_stop () Int)
(declare-fun a43_1_race_end () Int)
(declare-fun a43_20_knit_collar () Int)
(declare-fun a43_21_stop () Int)
(declare-fun a43_22_cut () Int)
(declare-fun a43_23_stop () Int)
(declare-fun a43_24_yarn_body () Int)
(declare-fun a43_25_stop () Int)
(declare-fun a43_26_knit_body () Int)
(declare-fun a43_27_stop () Int)
(declare-fun a43_28_cut () Int)
(declare-fun a43_29_stop () Int)
(declare-fun a43_2_yarn_sleeve () Int)
(declare-fun a43_30_watch_for_a_piece () Int)
(declare-fun a43_31_stop () Int)
(declare-fun a43_32_stop () Int)
(declare-fun a43_33_watch_for_the_cut () Int)
(declare-fun a43_34_stop () Int)
(declare-fun a43_35_watch_for_a_piece () Int)
(declare-fun a43_36_stop () Int)
(declare-fun a43_37_stop () Int)
(declare-fun a43_38_watch_for_the_cut () Int)
(declare-fun a43_39_stop () Int)
(declare-fun a43_3_stop () Int)
(declare-fun a43_40_watch_for_a_piece () Int)
(declare-fun a43_41_stop () Int)
(declare-fun a43_42_stop () Int)
(declare-fun a43_43_watch_for_the_cut () Int)
(declare-fun a43_44_stop () Int)
(declare-fun a43_45_watch_for_a_piece () Int)
(declare-fun a43_46_stop () Int)
(declare-fun a43_47_stop () Int)
(declare-fun a43_48_watch_for_the_cut () Int)
(declare-fun a43_49_stop () Int)
(declare-fun a43_4_knit_sleeve () Int)
(declare-fun a43_50_watch_for_a_piece () Int)
(declare-fun a43_51_stop () Int)
(declare-fun a43_52_stop () Int)
(declare-fun a43_53_watch_for_the_cut () Int)
(declare-fun a43_54_stop () Int)
(declare-fun a43_55_both_end () Int)
(declare-fun a43_56_wait () Int)
(declare-fun a43_5_stop () Int)
(declare-fun a43_6_cut () Int)
(declare-fun a43_7_stop () Int)
(declare-fun a43_8_knit_sleeve () Int)
(declare-fun a43_9_stop () Int)
(declare-fun a44_10_yarn_collar () Int)
(declare-fun a44_11_knit_collar () Int)
(declare-fun a44_12_cut () Int)
(declare-fun a44_13_yarn_body () Int)
(declare-fun a44_14_knit_body () Int)
(declare-fun a44_15_cut () Int)
(declare-fun a44_16_watch_for_a_piece () Int)
(declare-fun a44_17_watch_for_the_cut () Int)
(declare-fun a44_18_watch_for_a_piece () Int)
(declare-fun a44_19_watch_for_the_cut () Int)
(declare-fun a44_1_race_end () Int)
(declare-fun a44_20_watch_for_a_piece () Int)
(declare-fun a44_21_watch_for_the_cut () Int)
(declare-fun a44_22_watch_for_a_piece () Int)
(declare-fun a44_23_watch_for_the_cut () Int)
(declare-fun a44_24_watch_for_a_piece () Int)
(declare-fun a44_25_watch_for_the_cut () Int)
(declare-fun a44_26_both_end () Int)
(declare-fun a44_27_wait () Int)
(declare-fun a44_28_stop () Int)
(declare-fun a44_2_yarn_sleeve () Int)
(declare-fun a44_3_knit_sleeve () Int)
(declare-fun a44_4_cut () Int)
(declare-fun a44_5_knit_sleeve () Int)
(declare-fun a44_6_cut () Int)
(declare-fun a44_7_yarn_body () Int)
(declare-fun a44_8_knit_body () Int)
(declare-fun a44_9_cut () Int)
(declare-fun a45_10_cut () Int)
(declare-fun a45_11_stop () Int)
(declare-fun a45_12_yarn_body () Int)
(declare-fun a45_13_stop () Int)
(declare-fun a45_14_knit_body () Int)
(declare-fun a45_15_stop () Int)
(declare-fun a45_16_cut () Int)
(declare-fun a45_17_stop () Int)
(declare-fun a45_18_yarn_collar () Int)
(declare-fun a45_19_stop () Int)
(declare-fun a45_1_race_end () Int)
(declare-fun a45_20_knit_collar () Int)
(declare-fun a45_21_stop () Int)
(declare-fun a45_22_cut () Int)
(declare-fun a45_23_stop () Int)
(declare-fun a45_24_yarn_body () Int)
(declare-fun a45_25_stop () Int)
(declare-fun a45_26_knit_body () Int)
(declare-fun a45_27_stop () Int)
(declare-fun a45_28_cut () Int)
(declare-fun a45_29_stop () Int)
(declare-fun a45_2_yarn_sleeve () Int)
(declare-fun a45_30_watch_for_a_piece () Int)
(declare-fun a45_31_stop () Int)
(declare-fun a45_32_stop () Int)
(declare-fun a45_33_watch_for_the_cut () Int)
(declare-fun a45_34_stop () Int)
(declare-fun a45_35_watch_for_a_piece () Int)
(declare-fun a45_36_stop () Int)
(declare-fun a45_37_stop () Int)
(declare-fun a45_38_watch_for_the_cut () Int)
(declare-fun a45_39_stop () Int)
(declare-fun a45_3_stop () Int)
(declare-fun a45_40_watch_for_a_piece () Int)
(declare-fun a45_41_stop () Int)
(declare-fun a45_42_stop () Int)
(declare-fun a45_43_watch_for_the_cut () Int)
(declare-fun a45_44_stop () Int)
(declare-fun a45_45_watch_for_a_piece () Int)
(declare-fun a45_46_stop () Int)
(declare-fun a45_47_stop () Int)
(declare-fun a45_48_watch_for_the_cut () Int)
(declare-fun a45_49_stop () Int)
(declare-fun a45_4_knit_sleeve () Int)
(declare-fun a45_50_watch_for_a_piece () Int)
(declare-fun a45_51_stop () Int)
(declare-fun a45_52_stop () Int)
(declare-fun a45_53_watch_for_the_cut () Int)
(declare-fun a45_54_stop () Int)
(declare-fun a45_55_both_end () Int)
(declare-fun a45_56_wait () Int)
(declare-fun a45_5_stop () Int)
(declare-fun a45_6_cut () Int)
(declare-fun a45_7_stop () Int)
(declare-fun a45_8_knit_sleeve () Int)
(declare-fun a45_9_stop () Int)
(declare-fun a46_10_yarn_collar () Int)
(declare-fun a46_11_knit_collar () Int)
(declare-fun a46_12_cut () Int)
(declare-fun a46_13_yarn_body () Int)
(declare-fun a46_14_knit_body () Int)
(declare-fun a46_15_cut () Int)
(declare-fun a46_16_watch_for_a_piece () Int)
(declare-fun a46_17_watch_for_the_cut () Int)
(declare-fun a46_18_watch_for_a_piece () Int)
(declare-fun a46_19_watch_for_the_cut () Int)
(declare-fun a46_1_race_end () Int)
(declare-fun a46_20_watch_for_a_piece () Int)
(declare-fun a46_21_watch_for_the_cut () Int)
(declare-fun a46_22_watch_for_a_piece () Int)
(declare-fun a46_23_watch_for_the_cut () Int)
(declare-fun a46_24_watch_for_a_piece () Int)
(declare-fun a46_25_watch_for_the_cut () Int)
(declare-fun a46_26_both_end () Int)
(declare-fun a46_27_wait () Int)
(declare-fun a46_28_stop () Int)
(declare-fun a46_2_yarn_sleeve () Int)
(declare-fun a46_3_knit_sleeve () Int)
(declare-fun a46_4_cut () Int)
(declare-fun a46_5_knit_sleeve () Int)
(declare-fun a46_6_cut () Int)
(declare-fun a46_7_yarn_body () Int)
(declare-fun a46_8_knit_body () Int)
(declare-fun a46_9_cut () Int)
(declare-fun a47_10_cut () Int)
(declare-fun a47_11_stop () Int)
(declare-fun a47_12_yarn_body () Int)
(declare-fun a47_13_stop () Int)
(declare-fun a47_14_knit_body () Int)
(declare-fun a47_15_stop () Int)
(declare-fun a47_16_cut () Int)
(declare-fun a47_17_stop () Int)
(declare-fun a47_18_yarn_collar () Int)
(declare-fun a47_19_stop () Int)
(declare-fun a47_1_race_end () Int)
(declare-fun a47_20_knit_collar () Int)
(declare-fun a47_21_stop () Int)
(declare-fun a47_22_cut () Int)
(declare-fun a47_23_stop () Int)
(declare-fun a47_24_yarn_body () Int)
(declare-fun a47_25_stop () Int)
(declare-fun a47_26_knit_body () Int)
(declare-fun a47_27_stop () Int)
(declare-fun a47_28_cut () Int)
(declare-fun a47_29_stop () Int)
(declare-fun a47_2_yarn_sleeve () Int)
(declare-fun a47_30_watch_for_a_piece () Int)
(declare-fun a47_31_stop () Int)
(declare-fun a47_32_stop () Int)
(declare-fun a47_33_watch_for_the_cut () Int)
(declare-fun a47_34_stop () Int)
(declare-fun a47_35_watch_for_a_piece () Int)
(declare-fun a47_36_stop () Int)
(declare-fun a47_37_stop () Int)
(declare-fun a47_38_watch_for_the_cut () Int)
(declare-fun a47_39_stop () Int)
(declare-fun a47_3_stop () Int)
(declare-fun a47_40_watch_for_a_piece () Int)
(declare-fun a47_41_stop () Int)
(declare-fun a47_42_stop () Int)
(declare-fun a47_43_watch_for_the_cut () Int)
(declare-fun a47_44_stop () Int)
(declare-fun a47_45_watch_for_a_piece () Int)
(declare-fun a47_46_stop () Int)
(declare-fun a47_47_stop () Int)
(declare-fun a47_48_watch_for_the_cut () Int)
(declare-fun a47_49_stop () Int)
(declare-fun a47_4_knit_sleeve () Int)
(declare-fun a47_50_watch_for_a_piece () Int)
(declare-fun a47_51_stop () Int)
(declare-fun a47_52_stop () Int)
(declare-fun a47_53_watch_for_the_cut () Int)
(declare-fun a47_54_stop () Int)
(declare-fun a47_55_both_end () Int)
(declare-fun a47_56_wait () Int)
(declare-fun a47_5_stop () Int)
(declare-fun a47_6_cut () Int)
(declare-fun a47_7_stop () Int)
(declare-fun a47_8_knit_sleeve () Int)
(declare-fun a47_9_stop () Int)
(declare-fun a48_10_yarn_collar () Int)
(declare-fun a48_11_knit_collar () Int)
(declare-fun a48_12_cut () Int)
(declare-fun a48_13_yarn_body () Int)
(declare-fun a48_14_knit_body () Int)
(declare-fun a48_15_cut () Int)
(declare-fun a48_16_watch_for_a_piece () Int)
(declare-fun a48_17_watch_for_the_cut () Int)
(declare-fun a48_18_watch_for_a_piece () Int)
(declare-fun a48_19_watch_for_the_cut () Int)
(declare-fun a48_1_race_end () Int)
(declare-fun a48_20_watch_for_a_piece () Int)
(declare-fun a48_21_watch_for_the_cut () Int)
(declare-fun a48_22_watch_for_a_piece () Int)
(declare-fun a48_23_watch_for_the_cut () Int)
(declare-fun a48_24_watch_for_a_piece () Int)
(declare-fun a48_25_watch_for_the_cut () Int)
(declare-fun a48_26_both_end () Int)
(declare-fun a48_27_wait () Int)
(declare-fun a48_28_stop () Int)
(declare-fun a48_2_yarn_sleeve () Int)
(declare-fun a48_3_knit_sleeve () Int)
(declare-fun a48_4_cut () Int)
(declare-fun a48_5_knit_sleeve () Int)
(declare-fun a48_6_cut () Int)
(declare-fun a48_7_yarn_body () Int)
(declare-fun a48_8_knit_body () Int)
(declare-fun a48_9_cut () Int)
(declare-fun a49_10_cut () Int)
(declare-fun a49_11_stop () Int)
(declare-fun a49_12_yarn_body () Int)
(declare-fun a49_13_stop () Int)
(declare-fun a49_14_knit_body () Int)
(declare-fun a49_15_stop () Int)
(declare-fun a49_16_cut () Int)
(declare-fun a49_17_stop () Int)
(declare-fun a49_18_yarn_collar () Int)
(declare-fun a49_19_stop () Int)
(declare-fun a49_1_race_end () Int)
(declare-fun a49_20_knit_collar () Int)
(declare-fun a49_21_stop () Int)
(declare-fun a49_22_cut () Int)
(declare-fun a49_23_stop () Int)
(declare-fun a49_24_yarn_body () Int)
(declare-fun a49_25_stop () Int)
(declare-fun a49_26_knit_body () Int)
(declare-fun a49_27_stop () Int)
(declare-fun a49_28_cut () Int)
(declare-fun a49_29_stop () Int)
(declare-fun a49_2_yarn_sleeve () Int)
(declare-fun a49_30_watch_for_a_piece () Int)
(declare-fun a49_31_stop () Int)
(declare-fun a49_32_stop () Int)
(declare-fun a49_33_watch_for_the_cut () Int)
(declare-fun a49_34_stop () Int)
(declare-fun a49_35_watch_for_a_piece () Int)
(declare-fun a49_36_stop () Int)
(declare-fun a49_37_stop () Int)
(declare-fun a49_38_watch_for_the_cut () Int)
(declare-fun a49_39_stop () Int)
(declare-fun a49_3_stop () Int)
(declare-fun a49_40_watch_for_a_piece () Int)
(declare-fun a49_41_stop () Int)
(declare-fun a49_42_stop () Int)
(declare-fun a49_43_watch_for_the_cut () Int)
(declare-fun a49_44_stop () Int)
(declare-fun a49_45_watch_for_a_piece () Int)
(declare-fun a49_46_stop () Int)
(declare-fun a49_47_stop () Int)
(declare-fun a49_48_watch_for_the_cut () Int)
(declare-fun a49_49_stop () Int)
(declare-fun a49_4_knit_sleeve () Int)
(declare-fun a49_50_watch_for_a_piece () Int)
(declare-fun a49_51_stop () Int)
(declare-fun a49_52_stop () Int)
(declare-fun a49_53_watch_for_the_cut () Int)
(declare-fun a49_54_stop () Int)
(declare-fun a49_55_both_end () Int)
(declare-fun a49_56_wait () Int)
(declare-fun a49_5_stop () Int)
(declare-fun a49_6_cut () Int)
(declare-fun a49_7_stop () Int)
(declare-fun a49_8_knit_sleeve () Int)
(declare-fun a49_9_stop () Int)
(declare-fun a4_10_yarn_collar () Int)
(declare-fun a4_11_knit_collar () Int)
(declare-fun a4_12_cut () Int)
(declare-fun a4_13_yarn_body () Int)
(declare-fun a4_14_knit_body () Int)
(declare-fun a4_15_cut () Int)
(declare-fun a4_16_watch_for_a_piece () Int)
(declare-fun a4_17_watch_for_the_cut () Int)
(declare-fun a4_18_watch_for_a_piece () Int)
(declare-fun a4_19_watch_for_the_cut () Int)
(declare-fun a4_1_race_end () Int)
(declare-fun a4_20_watch_for_a_piece () Int)
(declare-fun a4_21_watch_for_the_cut () Int)
(declare-fun a4_22_watch_for_a_piece () Int)
(declare-fun a4_23_watch_for_the_cut () Int)
(declare-fun a4_24_watch_for_a_piece () Int)
(declare-fun a4_25_watch_for_the_cut () Int)
(declare-fun a4_26_both_end () Int)
(declare-fun a4_27_wait () Int)
(declare-fun a4_28_stop () Int)
(declare-fun a4_2_yarn_sleeve () Int)
(declare-fun a4_3_knit_sleeve () Int)
(declare-fun a4_4_cut () Int)
(declare-fun a4_5_knit_sleeve () Int)
(declare-fun a4_6_cut () Int)
(declare-fun a4_7_yarn_body () Int)
(declare-fun a4_8_knit_body () Int)
(declare-fun a4_9_cut () Int)
(declare-fun a50_10_yarn_collar () Int)
(declare-fun a50_11_knit_collar () Int)
(declare-fun a50_12_cut () Int)
(declare-fun a50_13_yarn_body () Int)
(declare-fun a50_14_knit_body () Int)
(declare-fun a50_15_cut () Int)
(declare-fun a50_16_watch_for_a_piece () Int)
(declare-fun a50_17_watch_for_the_cut () Int)
(declare-fun a50_18_watch_for_a_piece () Int)
(declare-fun a50_19_watch_for_the_cut () Int)
(declare-fun a50_1_race_end () Int)
(declare-fun a50_20_watch_for_a_piece () Int)
(declare-fun a50_21_watch_for_the_cut () Int)
(declare-fun a50_22_watch_for_a_piece () Int)
(declare-fun a50_23_watch_for_the_cut () Int)
(declare-fun a50_24_watch_for_a_piece () Int)
(declare-fun a50_25_watch_for_the_cut () Int)
(declare-fun a50_26_both_end () Int)
(declare-fun a50_27_wait () Int)
(declare-fun a50_28_stop () Int)
(declare-fun a50_2_yarn_sleeve () Int)
(declare-fun a50_3_knit_sleeve () Int)
(declare-fun a50_4_cut () Int)
(declare-fun a50_5_knit_sleeve () Int)
(declare-fun a50_6_cut () Int)
(declare-fun a50_7_yarn_body () Int)
(declare-fun a50_8_knit_body () Int)
(declare-fun a50_9_cut () Int)
(declare-fun a51_10_cut () Int)
(declare-fun a51_11_stop () Int)
(declare-fun a51_12_yarn_body () Int)
(declare-fun a51_13_stop () Int)
(declare-fun a51_14_knit_body () Int)
(declare-fun a51_15_stop () Int)
(declare-fun a51_16_cut () Int)
(declare-fun a51_17_stop () Int)
(declare-fun a51_18_yarn_collar () Int)
(declare-fun a51_19_stop () Int)
(declare-fun a51_1_race_end () Int)
(declare-fun a51_20_knit_collar () Int)
(declare-fun a51_21_stop () Int)
(declare-fun a51_22_cut () Int)
(declare-fun a51_23_stop () Int)
(declare-fun a51_24_yarn_body () Int)
(declare-fun a51_25_stop () Int)
(declare-fun a51_26_knit_body () Int)
(declare-fun a51_27_stop () Int)
(declare-fun a51_28_cut () Int)
(declare-fun a51_29_stop () Int)
(declare-fun a51_2_yarn_sleeve () Int)
(declare-fun a51_30_watch_for_a_piece () Int)
(declare-fun a51_31_stop () Int)
(declare-fun a51_32_stop () Int)
(declare-fun a51_33_watch_for_the_cut () Int)
(declare-fun a51_34_stop () Int)
(declare-fun a51_35_watch_for_a_piece () Int)
(declare-fun a51_36_stop () Int)
(declare-fun a51_37_stop () Int)
(declare-fun a51_38_watch_for_the_cut () Int)
(declare-fun a51_39_stop () Int)
(declare-fun a51_3_stop () Int)
(declare-fun a51_40_watch_for_a_piece () Int)
(declare-fun a51_41_stop () Int)
(declare-fun a51_42_stop () Int)
(declare-fun a51_43_watch_for_the_cut () Int)
(declare-fun a51_44_stop () Int)
(declare-fun a51_45_watch_for_a_piece () Int)
(declare-fun a51_46_stop () Int)
(declare-fun a51_47_stop () Int)
(declare-fun a51_48_watch_for_the_cut () Int)
(declare-fun a51_49_stop () Int)
(declare-fun a51_4_knit_sleeve () Int)
(declare-fun a51_50_watch_for_a_piece () Int)
(declare-fun a51_51_stop () Int)
(declare-fun a51_52_stop () Int)
(declare-fun a51_53_watch_for_the_cut () Int)
(declare-fun a51_54_stop () Int)
(declare-fun a51_55_both_end () Int)
(declare-fun a51_56_wait () Int)
(declare-fun a51_5_stop () Int)
(declare-fun a51_6_cut () Int)
(declare-fun a51_7_stop () Int)
(declare-fun a51_8_knit_sleeve () Int)
(declare-fun a51_9_stop () Int)
(declare-fun a52_10_yarn_collar () Int)
(declare-fun a52_11_knit_collar () Int)
(declare-fun a52_12_cut () Int)
(declare-fun a52_13_yarn_body () Int)
(declare-fun a52_14_knit_body () Int)
(declare-fun a52_15_cut () Int)
(declare-fun a52_16_watch_for_a_piece () Int)
(declare-fun a52_17_watch_for_the_cut () Int)
(declare-fun a52_18_watch_for_a_piece () Int)
(declare-fun a52_19_watch_for_the_cut () Int)
(declare-fun a52_1_race_end () Int)
(declare-fun a52_20_watch_for_a_piece () Int)
(declare-fun a52_21_watch_for_the_cut () Int)
(declare-fun a52_22_watch_for_a_piece () Int)
(declare-fun a52_23_watch_for_the_cut () Int)
(declare-fun a52_24_watch_for_a_piece () Int)
(declare-fun a52_25_watch_for_the_cut () Int)
(declare-fun a52_26_both_end () Int)
(declare-fun a52_27_wait () Int)
(declare-fun a52_28_stop () Int)
(declare-fun a52_2_yarn_sleeve () Int)
(declare-fun a52_3_knit_sleeve () Int)
(declare-fun a52_4_cut () Int)
(declare-fun a52_5_knit_sleeve () Int)
(declare-fun a52_6_cut () Int)
(declare-fun a52_7_yarn_body () Int)
(declare-fun a52_8_knit_body () Int)
(declare-fun a52_9_cut () Int)
(declare-fun a53_10_cut () Int)
(declare-fun a53_11_stop () Int)
(declare-fun a53_12_yarn_body () Int)
(declare-fun a53_13_stop () Int)
(declare-fun a53_14_knit_body () Int)
(declare-fun a53_15_stop () Int)
(declare-fun a53_16_cut () Int)
(declare-fun a53_17_stop () Int)
(declare-fun a53_18_yarn_collar () Int)
(declare-fun a53_19_stop () Int)
(declare-fun a53_1_race_end () Int)
(declare-fun a53_20_knit_collar () Int)
(declare-fun a53_21_stop () Int)
(declare-fun a53_22_cut () Int)
(declare-fun a53_23_stop () Int)
(declare-fun a53_24_yarn_body () Int)
(declare-fun a53_25_stop () Int)
(declare-fun a53_26_knit_body () Int)
(declare-fun a53_27_stop () Int)
(declare-fun a53_28_cut () Int)
(declare-fun a53_29_stop () Int)
(declare-fun a53_2_yarn_sleeve () Int)
(declare-fun a53_30_watch_for_a_piece () Int)
(declare-fun a53_31_stop () Int)
(declare-fun a53_32_stop () Int)
(declare-fun a53_33_watch_for_the_cut () Int)
(declare-fun a53_34_stop () Int)
(declare-fun a53_35_watch_for_a_piece () Int)
(declare-fun a53_36_stop () Int)
(declare-fun a53_37_stop () Int)
(declare-fun a53_38_watch_for_the_cut () Int)
(declare-fun a53_39_stop () Int)
(declare-fun a53_3_stop () Int)
(declare-fun a53_40_watch_for_a_piece () Int)
(declare-fun a53_41_stop () Int)
(declare-fun a53_42_stop () Int)
(declare-fun a53_43_watch_for_the_cut () Int)
(declare-fun a53_44_stop () Int)
(declare-fun a53_45_watch_for_a_piece () Int)
(declare-fun a53_46_stop () Int)
(declare-fun a53_47_stop () Int)
(declare-fun a53_48_watch_for_the_cut () Int)
(declare-fun a53_49_stop () Int)
(declare-fun a53_4_knit_sleeve () Int)
(declare-fun a53_50_watch_for_a_piece () Int)
(declare-fun a53_51_stop () Int)
(declare-fun a53_52_stop () Int)
(declare-fun a53_53_watch_for_the_cut () Int)
(declare-fun a53_54_stop () Int)
(declare-fun a53_55_both_end () Int)
(declare-fun a53_56_wait () Int)
(declare-fun a53_5_stop () Int)
(declare-fun a53_6_cut () Int)
(declare-fun a53_7_stop () Int)
(declare-fun a53_8_knit_sleeve () Int)
(declare-fun a53_9_stop () Int)
(declare-fun a54_10_yarn_collar () Int)
(declare-fun a54_11_knit_collar () Int)
(declare-fun a54_12_cut () Int)
(declare-fun a54_13_yarn_body () Int)
(declare-fun a54_14_knit_body () Int)
(declare-fun a54_15_cut () Int)
(declare-fun a54_16_watch_for_a_piece () Int)
(declare-fun a54_17_watch_for_the_cut () Int)
(declare-fun a54_18_watch_for_a_piece () Int)
(declare-fun a54_19_watch_for_the_cut () Int)
(declare-fun a54_1_race_end () Int)
(declare-fun a54_20_watch_for_a_piece () Int)
(declare-fun a54_21_watch_for_the_cut () Int)
(declare-fun a54_22_watch_for_a_piece () Int)
(declare-fun a54_23_watch_for_the_cut () Int)
(declare-fun a54_24_watch_for_a_piece () Int)
(declare-fun a54_25_watch_for_the_cut () Int)
(declare-fun a54_26_both_end () Int)
(declare-fun a54_27_wait () Int)
(declare-fun a54_28_stop () Int)
(declare-fun a54_2_yarn_sleeve () Int)
(declare-fun a54_3_knit_sleeve () Int)
(declare-fun a54_4_cut () Int)
(declare-fun a54_5_knit_sleeve () Int)
(declare-fun a54_6_cut () Int)
(declare-fun a54_7_yarn_body () Int)
(declare-fun a54_8_knit_body () Int)
(declare-fun a54_9_cut () Int)
(declare-fun a55_10_cut () Int)
(declare-fun a55_11_stop () Int)
(declare-fun a55_12_yarn_body () Int)
(declare-fun a55_13_stop () Int)
(declare-fun a55_14_knit_body () Int)
(declare-fun a55_15_stop () Int)
(declare-fun a55_16_cut () Int)
(declare-fun a55_17_stop () Int)
(declare-fun a55_18_yarn_collar () Int)
(declare-fun a55_19_stop () Int)
(declare-fun a55_1_race_end () Int)
(declare-fun a55_20_knit_collar () Int)
(declare-fun a55_21_stop () Int)
(declare-fun a55_22_cut () Int)
(declare-fun a55_23_stop () Int)
(declare-fun a55_24_yarn_body () Int)
(declare-fun a55_25_stop () Int)
(declare-fun a55_26_knit_body () Int)
(declare-fun a55_27_stop () Int)
(declare-fun a55_28_cut () Int)
(declare-fun a55_29_stop () Int)
(declare-fun a55_2_yarn_sleeve () Int)
(declare-fun a55_30_watch_for_a_piece () Int)
(declare-fun a55_31_stop () Int)
(declare-fun a55_32_stop () Int)
(declare-fun a55_33_watch_for_the_cut () Int)
(declare-fun a55_34_stop () Int)
(declare-fun a55_35_watch_for_a_piece () Int)
(declare-fun a55_36_stop () Int)
(declare-fun a55_37_stop () Int)
(declare-fun a55_38_watch_for_the_cut () Int)
(declare-fun a55_39_stop () Int)
(declare-fun a55_3_stop () Int)
(declare-fun a55_40_watch_for_a_piece () Int)
(declare-fun a55_41_stop () Int)
(declare-fun a55_42_stop () Int)
(declare-fun a55_43_watch_for_the_cut () Int)
(declare-fun a55_44_stop () Int)
(declare-fun a55_45_watch_for_a_piece () Int)
(declare-fun a55_46_stop () Int)
(declare-fun a55_47_stop () Int)
(declare-fun a55_48_watch_for_the_cut () Int)
(declare-fun a55_49_stop () Int)
(declare-fun a55_4_knit_sleeve () Int)
(declare-fun a55_50_watch_for_a_piece () Int)
(declare-fun a55_51_stop () Int)
(declare-fun a55_52_stop () Int)
(declare-fun a55_53_watch_for_the_cut () Int)
(declare-fun a55_54_stop () Int)
(declare-fun a55_55_both_end () Int)
(declare-fun a55_56_wait () Int)
(declare-fun a55_5_stop () Int)
(declare-fun a55_6_cut () Int)
(declare-fun a55_7_stop () Int)
(declare-fun a55_8_knit_sleeve () Int)
(declare-fun a55_9_stop () Int)
(declare-fun a56_10_yarn_collar () Int)
(declare-fun a56_11_knit_collar () Int)
(declare-fun a56_12_cut () Int)
(declare-fun a56_13_yarn_body () Int)
(declare-fun a56_14_knit_body () Int)
(declare-fun a56_15_cut () Int)
(declare-fun a56_16_watch_for_a_piece () Int)
(declare-fun a56_17_watch_for_the_cut () Int)
(declare-fun a56_18_watch_for_a_piece () Int)
(declare-fun a56_19_watch_for_the_cut () Int)
(declare-fun a56_1_race_end () Int)
(declare-fun a56_20_watch_for_a_piece () Int)
(declare-fun a56_21_watch_for_the_cut () Int)
(declare-fun a56_22_watch_for_a_piece () Int)
(declare-fun a56_23_watch_for_the_cut () Int)
(declare-fun a56_24_watch_for_a_piece () Int)
(declare-fun a56_25_watch_for_the_cut () Int)
(declare-fun a56_26_both_end () Int)
(declare-fun a56_27_wait () Int)
(declare-fun a56_28_stop () Int)
(declare-fun a56_2_yarn_sleeve () Int)
(declare-fun a56_3_knit_sleeve () Int)
(declare-fun a56_4_cut () Int)
(declare-fun a56_5_knit_sleeve () Int)
(declare-fun a56_6_cut () Int)
(declare-fun a56_7_yarn_body () Int)
(declare-fun a56_8_knit_body () Int)
(declare-fun a56_9_cut () Int)
(declare-fun a57_10_cut () Int)
(declare-fun a57_11_stop () Int)
(declare-fun a57_12_yarn_body () Int)
(declare-fun a57_13_stop () Int)
(declare-fun a57_14_knit_body () Int)
(declare-fun a57_15_stop () Int)
(declare-fun a57_16_cut () Int)
(declare-fun a57_17_stop () Int)
(declare-fun a57_18_yarn_collar () Int)
(declare-fun a57_19_stop () Int)
(declare-fun a57_1_race_end () Int)
(declare-fun a57_20_knit_collar () Int)
(declare-fun a57_21_stop () Int)
(declare-fun a57_22_cut () Int)
(declare-fun a57_23_stop () Int)
(declare-fun a57_24_yarn_body () Int)
(declare-fun a57_25_stop () Int)
(declare-fun a57_26_knit_body () Int)
(declare-fun a57_27_stop () Int)
(declare-fun a57_28_cut () Int)
(declare-fun a57_29_stop () Int)
(declare-fun a57_2_yarn_sleeve () Int)
(declare-fun a57_30_watch_for_a_piece () Int)
(declare-fun a57_31_stop () Int)
(declare-fun a57_32_stop () Int)
(declare-fun a57_33_watch_for_the_cut () Int)
(declare-fun a57_34_stop () Int)
(declare-fun a57_35_watch_for_a_piece () Int)
(declare-fun a57_36_stop () Int)
(declare-fun a57_37_stop () Int)
(declare-fun a57_38_watch_for_the_cut () Int)
(declare-fun a57_39_stop () Int)
(declare-fun a57_3_stop () Int)
(declare-fun a57_40_watch_for_a_piece () Int)
(declare-fun a57_41_stop () Int)
(declare-fun a57_42_stop () Int)
(declare-fun a57_43_watch_for_the_cut () Int)
(declare-fun a57_44_stop () Int)
(declare-fun a57_45_watch_for_a_piece () Int)
(declare-fun a57_46_stop () Int)
(declare-fun a57_47_stop () Int)
(declare-fun a57_48_watch_for_the_cut () Int)
(declare-fun a57_49_stop () Int)
(declare-fun a57_4_knit_sleeve () Int)
(declare-fun a57_50_watch_for_a_piece () Int)
(declare-fun a57_51_stop () Int)
(declare-fun a57_52_stop () Int)
(declare-fun a57_53_watch_for_the_cut () Int)
(declare-fun a57_54_stop () Int)
(declare-fun a57_55_both_end () Int)
(declare-fun a57_56_wait () Int)
(declare-fun a57_5_stop () Int)
(declare-fun a57_6_cut () Int)
(declare-fun a57_7_stop () Int)
(declare-fun a57_8_knit_sleeve () Int)
(declare-fun a57_9_stop () Int)
(declare-fun a58_10_yarn_collar () Int)
(declare-fun a58_11_knit_collar () Int)
(declare-fun a58_12_cut () Int)
(declare-fun a58_13_yarn_body () Int)
(declare-fun a58_14_knit_body () Int)
(declare-fun a58_15_cut () Int)
(declare-fun a58_16_watch_for_a_piece () Int)
(declare-fun a58_17_watch_for_the_cut () Int)
(declare-fun a58_18_watch_for_a_piece () Int)
(declare-fun a58_19_watch_for_the_cut () Int)
(declare-fun a58_1_race_end () Int)
(declare-fun a58_20_watch_for_a_piece () Int)
(declare-fun a58_21_watch_for_the_cut () Int)
(declare-fun a58_22_watch_for_a_piece () Int)
(declare-fun a58_23_watch_for_the_cut () Int)
(declare-fun a58_24_watch_for_a_piece () Int)
(declare-fun a58_25_watch_for_the_cut () Int)
(declare-fun a58_26_both_end () Int)
(declare-fun a58_27_wait () Int)
(declare-fun a58_28_stop () Int)
(declare-fun a58_2_yarn_sleeve () Int)
(declare-fun a58_3_knit_sleeve () Int)
(declare-fun a58_4_cut () Int)
(declare-fun a58_5_knit_sleeve () Int)
(declare-fun a58_6_cut () Int)
(declare-fun a58_7_yarn_body () Int)
(declare-fun a58_8_knit_body () Int)
(declare-fun a58_9_cut () Int)
(declare-fun a59_10_cut () Int)
(declare-fun a59_11_stop () Int)
(declare-fun a59_12_yarn_body () Int)
(declare-fun a59_13_stop () Int)
(declare-fun a59_14_knit_body () Int)
(declare-fun a59_15_stop () Int)
(declare-fun a59_16_cut () Int)
(declare-fun a59_17_stop () Int)
(declare-fun a59_18_yarn_collar () Int)
(declare-fun a59_19_stop () Int)
(declare-fun a59_1_race_end () Int)
(declare-fun a59_20_knit_collar () Int)
(declare-fun a59_21_stop () Int)
(declare-fun a59_22_cut () Int)
(declare-fun a59_23_stop () Int)
(declare-fun a59_24_yarn_body () Int)
(declare-fun a59_25_stop () Int)
(declare-fun a59_26_knit_body () Int)
(declare-fun a59_27_stop () Int)
(declare-fun a59_28_cut () Int)
(declare-fun a59_29_stop () Int)
(declare-fun a59_2_yarn_sleeve () Int)
(declare-fun a59_30_watch_for_a_piece () Int)
(declare-fun a59_31_stop () Int)
(declare-fun a59_32_stop () Int)
(declare-fun a59_33_watch_for_the_cut () Int)
(declare-fun a59_34_stop () Int)
(declare-fun a59_35_watch_for_a_piece () Int)
(declare-fun a59_36_stop () Int)
(declare-fun a59_37_stop () Int)
(declare-fun a59_38_watch_for_the_cut () Int)
(declare-fun a59_39_stop () Int)
(declare-fun a59_3_stop () Int)
(declare-fun a59_40_watch_for_a_piece () Int)
(declare-fun a59_41_stop () Int)
(declare-fun a59_42_stop () Int)
(declare-fun a59_43_watch_for_the_cut () Int)
(declare-fun a59_44_stop () Int)
(declare-fun a59_45_watch_for_a_piece () Int)
(declare-fun a59_46_stop () Int)
(declare-fun a59_47_stop () Int)
(declare-fun a59_48_watch_for_the_cut () Int)
(declare-fun a59_49_stop () Int)
(declare-fun a59_4_knit_sleeve () Int)
(declare-fun a59_50_watch_for_a_piece () Int)
(declare-fun a59_51_stop () Int)
(declare-fun a59_52_stop () Int)
(declare-fun a59_53_watch_for_the_cut () Int)
(declare-fun a59_54_stop () Int)
(declare-fun a59_55_both_end () Int)
(declare-fun a59_56_wait () Int)
(declare-fun a59_5_stop () Int)
(declare-fun a59_6_cut () Int)
(declare-fun a59_7_stop () Int)
(declare-fun a59_8_knit_sleeve () Int)
(declare-fun a59_9_stop () Int)
(declare-fun a5_10_cut () Int)
(declare-fun a5_11_stop () Int)
(declare-fun a5_12_yarn_body () Int)
(declare-fun a5_13_stop () Int)
(declare-fun a5_14_knit_body () Int)
(declare-fun a5_15_stop () Int)
(declare-fun a5_16_cut () Int)
(declare-fun a5_17_stop () Int)
(declare-fun a5_18_yarn_collar () Int)
(declare-fun a5_19_stop () Int)
(declare-fun a5_1_race_end () Int)
(declare-fun a5_20_knit_collar () Int)
(declare-fun a5_21_stop () Int)
(declare-fun a5_22_cut () Int)
(declare-fun a5_23_stop () Int)
(declare-fun a5_24_yarn_body () Int)
(declare-fun a5_25_stop () Int)
(declare-fun a5_26_knit_body () Int)
(declare-fun a5_27_stop () Int)
(declare-fun a5_28_cut () Int)
(declare-fun a5_29_stop () Int)
(declare-fun a5_2_yarn_sleeve () Int)
(declare-fun a5_30_watch_for_a_piece () Int)
(declare-fun a5_31_stop () Int)
(declare-fun a5_32_stop () Int)
(declare-fun a5_33_watch_for_the_cut () Int)
(declare-fun a5_34_stop () Int)
(declare-fun a5_35_watch_for_a_piece () Int)
(declare-fun a5_36_stop () Int)
(declare-fun a5_37_stop () Int)
(declare-fun a5_38_watch_for_the_cut () Int)
(declare-fun a5_39_stop () Int)
(declare-fun a5_3_stop () Int)
(declare-fun a5_40_watch_for_a_piece () Int)
(declare-fun a5_41_stop () Int)
(declare-fun a5_42_stop () Int)
(declare-fun a5_43_watch_for_the_cut () Int)
(declare-fun a5_44_stop () Int)
(declare-fun a5_45_watch_for_a_piece () Int)
(declare-fun a5_46_stop () Int)
(declare-fun a5_47_stop () Int)
(declare-fun a5_48_watch_for_the_cut () Int)
(declare-fun a5_49_stop () Int)
(declare-fun a5_4_knit_sleeve () Int)
(declare-fun a5_50_watch_for_a_piece () Int)
(declare-fun a5_51_stop () Int)
(declare-fun a5_52_stop () Int)
(declare-fun a5_53_watch_for_the_cut () Int)
(declare-fun a5_54_stop () Int)
(declare-fun a5_55_both_end () Int)
(declare-fun a5_56_wait () Int)
(declare-fun a5_5_stop () Int)
(declare-fun a5_6_cut () Int)
(declare-fun a5_7_stop () Int)
(declare-fun a5_8_knit_sleeve () Int)
(declare-fun a5_9_stop () Int)
(declare-fun a60_10_yarn_collar () Int)
(declare-fun a60_11_knit_collar () Int)
(declare-fun a60_12_cut () Int)
(declare-fun a60_13_yarn_body () Int)
(declare-fun a60_14_knit_body () Int)
(declare-fun a60_15_cut () Int)
(declare-fun a60_16_watch_for_a_piece () Int)
(declare-fun a60_17_watch_for_the_cut () Int)
(declare-fun a60_18_watch_for_a_piece () Int)
(declare-fun a60_19_watch_for_the_cut () Int)
(declare-fun a60_1_race_end () Int)
(declare-fun a60_20_watch_for_a_piece () Int)
(declare-fun a60_21_watch_for_the_cut () Int)
(declare-fun a60_22_watch_for_a_piece () Int)
(declare-fun a60_23_watch_for_the_cut () Int)
(declare-fun a60_24_watch_for_a_piece () Int)
(declare-fun a60_25_watch_for_the_cut () Int)
(declare-fun a60_26_both_end () Int)
(declare-fun a60_27_wait () Int)
(declare-fun a60_28_stop () Int)
(declare-fun a60_2_yarn_sleeve () Int)
(declare-fun a60_3_knit_sleeve () Int)
(declare-fun a60_4_cut () Int)
(declare-fun a60_5_knit_sleeve () Int)
(declare-fun a60_6_cut () Int)
(declare-fun a60_7_yarn_body () Int)
(declare-fun a60_8_knit_body () Int)
(declare-fun a60_9_cut () Int)
(declare-fun a61_10_cut () Int)
(declare-fun a61_11_stop () Int)
(declare-fun a61_12_yarn_body () Int)
(declare-fun a61_13_stop () Int)
(declare-fun a61_14_knit_body () Int)
(declare-fun a61_15_stop () Int)
(declare-fun a61_16_cut () Int)
(declare-fun a61_17_stop () Int)
(declare-fun a61_18_yarn_collar () Int)
(declare-fun a61_19_stop () Int)
(declare-fun a61_1_race_end () Int)
(declare-fun a61_20_knit_collar () Int)
(declare-fun a61_21_stop () Int)
(declare-fun a61_22_cut () Int)
(declare-fun a61_23_stop () Int)
(declare-fun a61_24_yarn_body () Int)
(declare-fun a61_25_stop () Int)
(declare-fun a61_26_knit_body () Int)
(declare-fun a61_27_stop () Int)
(declare-fun a61_28_cut () Int)
(declare-fun a61_29_stop () Int)
(declare-fun a61_2_yarn_sleeve () Int)
(declare-fun a61_30_watch_for_a_piece () Int)
(declare-fun a61_31_stop () Int)
(declare-fun a61_32_stop () Int)
(declare-fun a61_33_watch_for_the_cut () Int)
(declare-fun a61_34_stop () Int)
(declare-fun a61_35_watch_for_a_piece () Int)
(declare-fun a61_36_stop () Int)
(declare-fun a61_37_stop () Int)
(declare-fun a61_38_watch_for_the_cut () Int)
(declare-fun a61_39_stop () Int)
(declare-fun a61_3_stop () Int)
(declare-fun a61_40_watch_for_a_piece () Int)
(declare-fun a61_41_stop () Int)
(declare-fun a61_42_stop () Int)
(declare-fun a61_43_watch_for_the_cut () Int)
(declare-fun a61_44_stop () Int)
(declare-fun a61_45_watch_for_a_piece () Int)
(declare-fun a61_46_stop () Int)
(declare-fun a61_47_stop () Int)
(declare-fun a61_48_watch_for_the_cut () Int)
(declare-fun a61_49_stop () Int)
(declare-fun a61_4_knit_sleeve () Int)
(declare-fun a61_50_watch_for_a_piece () Int)
(declare-fun a61_51_stop () Int)
(declare-fun a61_52_stop () Int)
(declare-fun a61_53_watch_for_the_cut () Int)
(declare-fun a61_54_stop () Int)
(declare-fun a61_55_both_end () Int)
(declare-fun a61_56_wait () Int)
(declare-fun a61_5_stop () Int)
(declare-fun a61_6_cut () Int)
(declare-fun a61_7_stop () Int)
(declare-fun a61_8_knit_sleeve () Int)
(declare-fun a61_9_stop () Int)
(declare-fun a62_10_yarn_collar () Int)
(declare-fun a62_11_knit_collar () Int)
(declare-fun a62_12_cut () Int)
(declare-fun a62_13_yarn_body () Int)
(declare-fun a62_14_knit_body () Int)
(declare-fun a62_15_cut () Int)
(declare-fun a62_16_watch_for_a_piece () Int)
(declare-fun a62_17_watch_for_the_cut () Int)
(declare-fun a62_18_watch_for_a_piece () Int)
(declare-fun a62_19_watch_for_the_cut () Int)
(declare-fun a62_1_race_end () Int)
(declare-fun a62_20_watch_for_a_piece () Int)
(declare-fun a62_21_watch_for_the_cut () Int)
(declare-fun a62_22_watch_for_a_piece () Int)
(declare-fun a62_23_watch_for_the_cut () Int)
(declare-fun a62_24_watch_for_a_piece () Int)
(declare-fun a62_25_watch_for_the_cut () Int)
(declare-fun a62_26_both_end () Int)
(declare-fun a62_27_wait () Int)
(declare-fun a62_28_stop () Int)
(declare-fun a62_2_yarn_sleeve () Int)
(declare-fun a62_3_knit_sleeve () Int)
(declare-fun a62_4_cut () Int)
(declare-fun a62_5_knit_sleeve () Int)
(declare-fun a62_6_cut () Int)
(declare-fun a62_7_yarn_body () Int)
(declare-fun a62_8_knit_body () Int)
(declare-fun a62_9_cut () Int)
(declare-fun a63_10_cut () Int)
(declare-fun a63_11_stop () Int)
(declare-fun a63_12_yarn_body () Int)
(declare-fun a63_13_stop () Int)
(declare-fun a63_14_knit_body () Int)
(declare-fun a63_15_stop () Int)
(declare-fun a63_16_cut () Int)
(declare-fun a63_17_stop () Int)
(declare-fun a63_18_yarn_collar () Int)
(declare-fun a63_19_stop () Int)
(declare-fun a63_1_race_end () Int)
(declare-fun a63_20_knit_collar () Int)
(declare-fun a63_21_stop () Int)
(declare-fun a63_22_cut () Int)
(declare-fun a63_23_stop () Int)
(declare-fun a63_24_yarn_body () Int)
(declare-fun a63_25_stop () Int)
(declare-fun a63_26_knit_body () Int)
(declare-fun a63_27_stop () Int)
(declare-fun a63_28_cut () Int)
(declare-fun a63_29_stop () Int)
(declare-fun a63_2_yarn_sleeve () Int)
(declare-fun a63_30_watch_for_a_piece () Int)
(declare-fun a63_31_stop () Int)
(declare-fun a63_32_stop () Int)
(declare-fun a63_33_watch_for_the_cut () Int)
(declare-fun a63_34_stop () Int)
(declare-fun a63_35_watch_for_a_piece () Int)
(declare-fun a63_36_stop () Int)
(declare-fun a63_37_stop () Int)
(declare-fun a63_38_watch_for_the_cut () Int)
(declare-fun a63_39_stop () Int)
(declare-fun a63_3_stop () Int)
(declare-fun a63_40_watch_for_a_piece () Int)
(declare-fun a63_41_stop () Int)
(declare-fun a63_42_stop () Int)
(declare-fun a63_43_watch_for_the_cut () Int)
(declare-fun a63_44_stop () Int)
(declare-fun a63_45_watch_for_a_piece () Int)
(declare-fun a63_46_stop () Int)
(declare-fun a63_47_stop () Int)
(declare-fun a63_48_watch_for_the_cut () Int)
(declare-fun a63_49_stop () Int)
(declare-fun a63_4_knit_sleeve () Int)
(declare-fun a63_50_watch_for_a_piece () Int)
(declare-fun a63_51_stop () Int)
(declare-fun a63_52_stop () Int)
(declare-fun a63_53_watch_for_the_cut () Int)
(declare-fun a63_54_stop () Int)
(declare-fun a63_55_both_end () Int)
(declare-fun a63_56_wait () Int)
(declare-fun a63_5_stop () Int)
(declare-fun a63_6_cut () Int)
(declare-fun a63_7_stop () Int)
(declare-fun a63_8_knit_sleeve () Int)
(declare-fun a63_9_stop () Int)
(declare-fun a6_10_yarn_collar () Int)
(declare-fun a6_11_knit_collar () Int)
(declare-fun a6_12_cut () Int)
(declare-fun a6_13_yarn_body () Int)
(declare-fun a6_14_knit_body () Int)
(declare-fun a6_15_cut () Int)
(declare-fun a6_16_watch_for_a_piece () Int)
(declare-fun a6_17_watch_for_the_cut () Int)
(declare-fun a6_18_watch_for_a_piece () Int)
(declare-fun a6_19_watch_for_the_cut () Int)
(declare-fun a6_1_race_end () Int)
(declare-fun a6_20_watch_for_a_piece () Int)
(declare-fun a6_21_watch_for_the_cut () Int)
(declare-fun a6_22_watch_for_a_piece () Int)
(declare-fun a6_23_watch_for_the_cut () Int)
(declare-fun a6_24_watch_for_a_piece () Int)
(declare-fun a6_25_watch_for_the_cut () Int)
(declare-fun a6_26_both_end () Int)
(declare-fun a6_27_wait () Int)
(declare-fun a6_28_stop () Int)
(declare-fun a6_2_yarn_sleeve () Int)
(declare-fun a6_3_knit_sleeve () Int)
(declare-fun a6_4_cut () Int)
(declare-fun a6_5_knit_sleeve () Int)
(declare-fun a6_6_cut () Int)
(declare-fun a6_7_yarn_body () Int)
(declare-fun a6_8_knit_body () Int)
(declare-fun a6_9_cut () Int)
(declare-fun a7_10_cut () Int)
(declare-fun a7_11_stop () Int)
(declare-fun a7_12_yarn_body () Int)
(declare-fun a7_13_stop () Int)
(declare-fun a7_14_knit_body () Int)
(declare-fun a7_15_stop () Int)
(declare-fun a7_16_cut () Int)
(declare-fun a7_17_stop () Int)
(declare-fun a7_18_yarn_collar () Int)
(declare-fun a7_19_stop () Int)
(declare-fun a7_1_race_end () Int)
(declare-fun a7_20_knit_collar () Int)
(declare-fun a7_21_stop () Int)
(declare-fun a7_22_cut () Int)
(declare-fun a7_23_stop () Int)
(declare-fun a7_24_yarn_body () Int)
(declare-fun a7_25_stop () Int)
(declare-fun a7_26_knit_body () Int)
(declare-fun a7_27_stop () Int)
(declare-fun a7_28_cut () Int)
(declare-fun a7_29_stop () Int)
(declare-fun a7_2_yarn_sleeve () Int)
(declare-fun a7_30_watch_for_a_piece () Int)
(declare-fun a7_31_stop () Int)
(declare-fun a7_32_stop () Int)
(declare-fun a7_33_watch_for_the_cut () Int)
(declare-fun a7_34_stop () Int)
(declare-fun a7_35_watch_for_a_piece () Int)
(declare-fun a7_36_stop () Int)
(declare-fun a7_37_stop () Int)
(declare-fun a7_38_watch_for_the_cut () Int)
(declare-fun a7_39_stop () Int)
(declare-fun a7_3_stop () Int)
(declare-fun a7_40_watch_for_a_piece () Int)
(declare-fun a7_41_stop () Int)
(declare-fun a7_42_stop () Int)
(declare-fun a7_43_watch_for_the_cut () Int)
(declare-fun a7_44_stop () Int)
(declare-fun a7_45_watch_for_a_piece () Int)
(declare-fun a7_46_stop () Int)
(declare-fun a7_47_stop () Int)
(declare-fun a7_48_watch_for_the_cut () Int)
(declare-fun a7_49_stop () Int)
(declare-fun a7_4_knit_sleeve () Int)
(declare-fun a7_50_watch_for_a_piece () Int)
(declare-fun a7_51_stop () Int)
(declare-fun a7_52_stop () Int)
(declare-fun a7_53_watch_for_the_cut () Int)
(declare-fun a7_54_stop () Int)
(declare-fun a7_55_both_end () Int)
(declare-fun a7_56_wait () Int)
(declare-fun a7_5_stop () Int)
(declare-fun a7_6_cut () Int)
(declare-fun a7_7_stop () Int)
(declare-fun a7_8_knit_sleeve () Int)
(declare-fun a7_9_stop () Int)
(declare-fun a8_10_yarn_collar () Int)
(declare-fun a8_11_knit_collar () Int)
(declare-fun a8_12_cut () Int)
(declare-fun a8_13_yarn_body () Int)
(declare-fun a8_14_knit_body () Int)
(declare-fun a8_15_cut () Int)
(declare-fun a8_16_watch_for_a_piece () Int)
(declare-fun a8_17_watch_for_the_cut () Int)
(declare-fun a8_18_watch_for_a_piece () Int)
(declare-fun a8_19_watch_for_the_cut () Int)
(declare-fun a8_1_race_end () Int)
(declare-fun a8_20_watch_for_a_piece () Int)
(declare-fun a8_21_watch_for_the_cut () Int)
(declare-fun a8_22_watch_for_a_piece () Int)
(declare-fun a8_23_watch_for_the_cut () Int)
(declare-fun a8_24_watch_for_a_piece () Int)
(declare-fun a8_25_watch_for_the_cut () Int)
(declare-fun a8_26_both_end () Int)
(declare-fun a8_27_wait () Int)
(declare-fun a8_28_stop () Int)
(declare-fun a8_2_yarn_sleeve () Int)
(declare-fun a8_3_knit_sleeve () Int)
(declare-fun a8_4_cut () Int)
(declare-fun a8_5_knit_sleeve () Int)
(declare-fun a8_6_cut () Int)
(declare-fun a8_7_yarn_body () Int)
(declare-fun a8_8_knit_body () Int)
(declare-fun a8_9_cut () Int)
(declare-fun a9_10_cut () Int)
(declare-fun a9_11_stop () Int)
(declare-fun a9_12_yarn_body () Int)
(declare-fun a9_13_stop () Int)
(declare-fun a9_14_knit_body () Int)
(declare-fun a9_15_stop () Int)
(declare-fun a9_16_cut () Int)
(declare-fun a9_17_stop () Int)
(declare-fun a9_18_yarn_collar () Int)
(declare-fun a9_19_stop () Int)
(declare-fun a9_1_race_end () Int)
(declare-fun a9_20_knit_collar () Int)
(declare-fun a9_21_stop () Int)
(declare-fun a9_22_cut () Int)
(declare-fun a9_23_stop () Int)
(declare-fun a9_24_yarn_body () Int)
(declare-fun a9_25_stop () Int)
(declare-fun a9_26_knit_body () Int)
(declare-fun a9_27_stop () Int)
(declare-fun a9_28_cut () Int)
(declare-fun a9_29_stop () Int)
(declare-fun a9_2_yarn_sleeve () Int)
(declare-fun a9_30_watch_for_a_piece () Int)
(declare-fun a9_31_stop () Int)
(declare-fun a9_32_stop () Int)
(declare-fun a9_33_watch_for_the_cut () Int)
(declare-fun a9_34_stop () Int)
(declare-fun a9_35_watch_for_a_piece () Int)
(declare-fun a9_36_stop () Int)
(declare-fun a9_37_stop () Int)
(declare-fun a9_38_watch_for_the_cut () Int)
(declare-fun a9_39_stop () Int)
(declare-fun a9_3_stop () Int)
(declare-fun a9_40_watch_for_a_piece () Int)
(declare-fun a9_41_stop () Int)
(declare-fun a9_42_stop () Int)
(declare-fun a9_43_watch_for_the_cut () Int)
(declare-fun a9_44_stop () Int)
(declare-fun a9_45_watch_for_a_piece () Int)
(declare-fun a9_46_stop () Int)
(declare-fun a9_47_stop () Int)
(declare-fun a9_48_watch_for_the_cut () Int)
(declare-fun a9_49_stop () Int)
(declare-fun a9_4_knit_sleeve () Int)
(declare-fun a9_50_watch_for_a_piece () Int)
(declare-fun a9_51_stop () Int)
(declare-fun a9_52_stop () Int)
(declare-fun a9_53_watch_for_the_cut () Int)
(declare-fun a9_54_stop () Int)
(declare-fun a9_55_both_end () Int)
(declare-fun a9_56_wait () Int)
(declare-fun a9_5_stop () Int)
(declare-fun a9_6_cut () Int)
(declare-fun a9_7_stop () Int)
(declare-fun a9_8_knit_sleeve () Int)
(declare-fun a9_9_stop () Int)

; alternative 0 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a0_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a0_2_yarn_sleeve, a0_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a0_3_knit_sleeve, a0_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a0_4_cut, a0_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a0_5_knit_sleeve, a0_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a0_6_cut, a0_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a0_7_yarn_body, a0_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a0_8_knit_body, a0_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a0_9_cut, a0_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a0_10_yarn_collar, a0_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a0_11_knit_collar, a0_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a0_12_cut, a0_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a0_13_yarn_body, a0_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a0_14_knit_body, a0_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a0_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a0_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a0_16_watch_for_a_piece, a0_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a0_17_watch_for_the_cut, a0_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a0_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a0_18_watch_for_a_piece, a0_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a0_19_watch_for_the_cut, a0_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a0_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a0_20_watch_for_a_piece, a0_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a0_21_watch_for_the_cut, a0_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a0_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a0_22_watch_for_a_piece, a0_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a0_23_watch_for_the_cut, a0_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a0_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a0_24_watch_for_a_piece, a0_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a0_27_wait) (active until a0_28_stop), window 1..
;   the task ends at tick a0_1_race_end
(define-fun alt_0 () Bool
 (and (>= a0_2_yarn_sleeve (+ 0 10))
     (<= a0_2_yarn_sleeve (+ 0 10))
     (>= a0_3_knit_sleeve (+ a0_2_yarn_sleeve 30))
     (<= a0_3_knit_sleeve (+ a0_2_yarn_sleeve 30))
     (>= a0_4_cut (+ a0_3_knit_sleeve 5))
     (<= a0_4_cut (+ a0_3_knit_sleeve 5))
     (>= a0_5_knit_sleeve (+ a0_4_cut 30))
     (<= a0_5_knit_sleeve (+ a0_4_cut 30))
     (>= a0_6_cut (+ a0_5_knit_sleeve 5))
     (<= a0_6_cut (+ a0_5_knit_sleeve 5))
     (>= a0_7_yarn_body (+ a0_6_cut 10))
     (<= a0_7_yarn_body (+ a0_6_cut 10))
     (>= a0_8_knit_body (+ a0_7_yarn_body 50))
     (<= a0_8_knit_body (+ a0_7_yarn_body 50))
     (>= a0_9_cut (+ a0_8_knit_body 5))
     (<= a0_9_cut (+ a0_8_knit_body 5))
     (>= a0_10_yarn_collar (+ a0_9_cut 10))
     (<= a0_10_yarn_collar (+ a0_9_cut 10))
     (>= a0_11_knit_collar (+ a0_10_yarn_collar 20))
     (<= a0_11_knit_collar (+ a0_10_yarn_collar 20))
     (>= a0_12_cut (+ a0_11_knit_collar 5))
     (<= a0_12_cut (+ a0_11_knit_collar 5))
     (>= a0_13_yarn_body (+ a0_12_cut 10))
     (<= a0_13_yarn_body (+ a0_12_cut 10))
     (>= a0_14_knit_body (+ a0_13_yarn_body 50))
     (<= a0_14_knit_body (+ a0_13_yarn_body 50))
     (>= a0_15_cut (+ a0_14_knit_body 5))
     (<= a0_15_cut (+ a0_14_knit_body 5))
     (>= a0_16_watch_for_a_piece (+ 0 1))
     (>= a0_17_watch_for_the_cut (+ a0_16_watch_for_a_piece 1))
     (>= a0_18_watch_for_a_piece (+ a0_17_watch_for_the_cut 1))
     (>= a0_19_watch_for_the_cut (+ a0_18_watch_for_a_piece 1))
     (>= a0_20_watch_for_a_piece (+ a0_19_watch_for_the_cut 1))
     (>= a0_21_watch_for_the_cut (+ a0_20_watch_for_a_piece 1))
     (>= a0_22_watch_for_a_piece (+ a0_21_watch_for_the_cut 1))
     (>= a0_23_watch_for_the_cut (+ a0_22_watch_for_a_piece 1))
     (>= a0_24_watch_for_a_piece (+ a0_23_watch_for_the_cut 1))
     (>= a0_25_watch_for_the_cut (+ a0_24_watch_for_a_piece 1))
     (>= a0_26_both_end a0_15_cut)
     (>= a0_26_both_end a0_25_watch_for_the_cut)
     (or (= a0_26_both_end a0_15_cut)
         (= a0_26_both_end a0_25_watch_for_the_cut))
     (>= a0_27_wait (+ 0 1))
     (<= a0_28_stop a0_27_wait)
     (<= a0_28_stop a0_1_race_end)
     (or (= a0_28_stop a0_27_wait) (= a0_28_stop a0_1_race_end))
     (= a0_1_race_end a0_26_both_end)
     (>= a0_27_wait a0_1_race_end)))

; alternative 1 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a1_2_yarn_sleeve) (active until a1_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a1_2_yarn_sleeve, a1_4_knit_sleeve) (active until a1_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a1_4_knit_sleeve, a1_6_cut) (active until a1_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a1_6_cut, a1_8_knit_sleeve) (active until a1_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a1_8_knit_sleeve, a1_10_cut) (active until a1_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a1_10_cut, a1_12_yarn_body) (active until a1_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a1_12_yarn_body, a1_14_knit_body) (active until a1_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a1_14_knit_body, a1_16_cut) (active until a1_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a1_16_cut, a1_18_yarn_collar) (active until a1_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a1_18_yarn_collar, a1_20_knit_collar) (active until a1_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a1_20_knit_collar, a1_22_cut) (active until a1_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a1_22_cut, a1_24_yarn_body) (active until a1_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a1_24_yarn_body, a1_26_knit_body) (active until a1_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a1_26_knit_body, a1_28_cut) (active until a1_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a1_30_watch_for_a_piece) (active until a1_31_stop), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a1_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a1_30_watch_for_a_piece, a1_33_watch_for_the_cut) (active until a1_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a1_33_watch_for_the_cut, a1_35_watch_for_a_piece) (active until a1_36_stop), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a1_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a1_35_watch_for_a_piece, a1_38_watch_for_the_cut) (active until a1_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a1_38_watch_for_the_cut, a1_40_watch_for_a_piece) (active until a1_41_stop), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a1_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a1_40_watch_for_a_piece, a1_43_watch_for_the_cut) (active until a1_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a1_43_watch_for_the_cut, a1_45_watch_for_a_piece) (active until a1_46_stop), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a1_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a1_45_watch_for_a_piece, a1_48_watch_for_the_cut) (active until a1_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a1_48_watch_for_the_cut, a1_50_watch_for_a_piece) (active until a1_51_stop), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a1_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a1_50_watch_for_a_piece, a1_53_watch_for_the_cut) (active until a1_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a1_56_wait), window 1..
;   the task ends at tick a1_1_race_end
(define-fun alt_1 () Bool
 (and (>= a1_2_yarn_sleeve (+ 0 10))
     (<= a1_2_yarn_sleeve (+ 0 10))
     (<= a1_3_stop a1_2_yarn_sleeve)
     (<= a1_3_stop a1_1_race_end)
     (or (= a1_3_stop a1_2_yarn_sleeve) (= a1_3_stop a1_1_race_end))
     (>= a1_4_knit_sleeve (+ a1_2_yarn_sleeve 30))
     (<= a1_4_knit_sleeve (+ a1_2_yarn_sleeve 30))
     (<= a1_5_stop a1_4_knit_sleeve)
     (<= a1_5_stop a1_1_race_end)
     (or (= a1_5_stop a1_4_knit_sleeve) (= a1_5_stop a1_1_race_end))
     (>= a1_6_cut (+ a1_4_knit_sleeve 5))
     (<= a1_6_cut (+ a1_4_knit_sleeve 5))
     (<= a1_7_stop a1_6_cut)
     (<= a1_7_stop a1_1_race_end)
     (or (= a1_7_stop a1_6_cut) (= a1_7_stop a1_1_race_end))
     (>= a1_8_knit_sleeve (+ a1_6_cut 30))
     (<= a1_8_knit_sleeve (+ a1_6_cut 30))
     (<= a1_9_stop a1_8_knit_sleeve)
     (<= a1_9_stop a1_1_race_end)
     (or (= a1_9_stop a1_8_knit_sleeve) (= a1_9_stop a1_1_race_end))
     (>= a1_10_cut (+ a1_8_knit_sleeve 5))
     (<= a1_10_cut (+ a1_8_knit_sleeve 5))
     (<= a1_11_stop a1_10_cut)
     (<= a1_11_stop a1_1_race_end)
     (or (= a1_11_stop a1_10_cut) (= a1_11_stop a1_1_race_end))
     (>= a1_12_yarn_body (+ a1_10_cut 10))
     (<= a1_12_yarn_body (+ a1_10_cut 10))
     (<= a1_13_stop a1_12_yarn_body)
     (<= a1_13_stop a1_1_race_end)
     (or (= a1_13_stop a1_12_yarn_body) (= a1_13_stop a1_1_race_end))
     (>= a1_14_knit_body (+ a1_12_yarn_body 50))
     (<= a1_14_knit_body (+ a1_12_yarn_body 50))
     (<= a1_15_stop a1_14_knit_body)
     (<= a1_15_stop a1_1_race_end)
     (or (= a1_15_stop a1_14_knit_body) (= a1_15_stop a1_1_race_end))
     (>= a1_16_cut (+ a1_14_knit_body 5))
     (<= a1_16_cut (+ a1_14_knit_body 5))
     (<= a1_17_stop a1_16_cut)
     (<= a1_17_stop a1_1_race_end)
     (or (= a1_17_stop a1_16_cut) (= a1_17_stop a1_1_race_end))
     (>= a1_18_yarn_collar (+ a1_16_cut 10))
     (<= a1_18_yarn_collar (+ a1_16_cut 10))
     (<= a1_19_stop a1_18_yarn_collar)
     (<= a1_19_stop a1_1_race_end)
     (or (= a1_19_stop a1_18_yarn_collar) (= a1_19_stop a1_1_race_end))
     (>= a1_20_knit_collar (+ a1_18_yarn_collar 20))
     (<= a1_20_knit_collar (+ a1_18_yarn_collar 20))
     (<= a1_21_stop a1_20_knit_collar)
     (<= a1_21_stop a1_1_race_end)
     (or (= a1_21_stop a1_20_knit_collar) (= a1_21_stop a1_1_race_end))
     (>= a1_22_cut (+ a1_20_knit_collar 5))
     (<= a1_22_cut (+ a1_20_knit_collar 5))
     (<= a1_23_stop a1_22_cut)
     (<= a1_23_stop a1_1_race_end)
     (or (= a1_23_stop a1_22_cut) (= a1_23_stop a1_1_race_end))
     (>= a1_24_yarn_body (+ a1_22_cut 10))
     (<= a1_24_yarn_body (+ a1_22_cut 10))
     (<= a1_25_stop a1_24_yarn_body)
     (<= a1_25_stop a1_1_race_end)
     (or (= a1_25_stop a1_24_yarn_body) (= a1_25_stop a1_1_race_end))
     (>= a1_26_knit_body (+ a1_24_yarn_body 50))
     (<= a1_26_knit_body (+ a1_24_yarn_body 50))
     (<= a1_27_stop a1_26_knit_body)
     (<= a1_27_stop a1_1_race_end)
     (or (= a1_27_stop a1_26_knit_body) (= a1_27_stop a1_1_race_end))
     (>= a1_28_cut (+ a1_26_knit_body 5))
     (<= a1_28_cut (+ a1_26_knit_body 5))
     (<= a1_29_stop a1_28_cut)
     (<= a1_29_stop a1_1_race_end)
     (or (= a1_29_stop a1_28_cut) (= a1_29_stop a1_1_race_end))
     (>= a1_30_watch_for_a_piece (+ 0 1))
     (<= a1_31_stop a1_30_watch_for_a_piece)
     (<= a1_31_stop a1_1_race_end)
     (or (= a1_31_stop a1_30_watch_for_a_piece) (= a1_31_stop a1_1_race_end))
     (<= a1_32_stop (+ a1_30_watch_for_a_piece 1))
     (<= a1_32_stop (+ a1_1_race_end 1))
     (or (= a1_32_stop (+ a1_30_watch_for_a_piece 1))
         (= a1_32_stop (+ a1_1_race_end 1)))
     (>= a1_33_watch_for_the_cut (+ a1_30_watch_for_a_piece 1))
     (<= a1_34_stop a1_33_watch_for_the_cut)
     (<= a1_34_stop a1_1_race_end)
     (or (= a1_34_stop a1_33_watch_for_the_cut) (= a1_34_stop a1_1_race_end))
     (>= a1_35_watch_for_a_piece (+ a1_33_watch_for_the_cut 1))
     (<= a1_36_stop a1_35_watch_for_a_piece)
     (<= a1_36_stop a1_1_race_end)
     (or (= a1_36_stop a1_35_watch_for_a_piece) (= a1_36_stop a1_1_race_end))
     (<= a1_37_stop (+ a1_35_watch_for_a_piece 1))
     (<= a1_37_stop (+ a1_1_race_end 1))
     (or (= a1_37_stop (+ a1_35_watch_for_a_piece 1))
         (= a1_37_stop (+ a1_1_race_end 1)))
     (>= a1_38_watch_for_the_cut (+ a1_35_watch_for_a_piece 1))
     (<= a1_39_stop a1_38_watch_for_the_cut)
     (<= a1_39_stop a1_1_race_end)
     (or (= a1_39_stop a1_38_watch_for_the_cut) (= a1_39_stop a1_1_race_end))
     (>= a1_40_watch_for_a_piece (+ a1_38_watch_for_the_cut 1))
     (<= a1_41_stop a1_40_watch_for_a_piece)
     (<= a1_41_stop a1_1_race_end)
     (or (= a1_41_stop a1_40_watch_for_a_piece) (= a1_41_stop a1_1_race_end))
     (<= a1_42_stop (+ a1_40_watch_for_a_piece 1))
     (<= a1_42_stop (+ a1_1_race_end 1))
     (or (= a1_42_stop (+ a1_40_watch_for_a_piece 1))
         (= a1_42_stop (+ a1_1_race_end 1)))
     (>= a1_43_watch_for_the_cut (+ a1_40_watch_for_a_piece 1))
     (<= a1_44_stop a1_43_watch_for_the_cut)
     (<= a1_44_stop a1_1_race_end)
     (or (= a1_44_stop a1_43_watch_for_the_cut) (= a1_44_stop a1_1_race_end))
     (>= a1_45_watch_for_a_piece (+ a1_43_watch_for_the_cut 1))
     (<= a1_46_stop a1_45_watch_for_a_piece)
     (<= a1_46_stop a1_1_race_end)
     (or (= a1_46_stop a1_45_watch_for_a_piece) (= a1_46_stop a1_1_race_end))
     (<= a1_47_stop (+ a1_45_watch_for_a_piece 1))
     (<= a1_47_stop (+ a1_1_race_end 1))
     (or (= a1_47_stop (+ a1_45_watch_for_a_piece 1))
         (= a1_47_stop (+ a1_1_race_end 1)))
     (>= a1_48_watch_for_the_cut (+ a1_45_watch_for_a_piece 1))
     (<= a1_49_stop a1_48_watch_for_the_cut)
     (<= a1_49_stop a1_1_race_end)
     (or (= a1_49_stop a1_48_watch_for_the_cut) (= a1_49_stop a1_1_race_end))
     (>= a1_50_watch_for_a_piece (+ a1_48_watch_for_the_cut 1))
     (<= a1_51_stop a1_50_watch_for_a_piece)
     (<= a1_51_stop a1_1_race_end)
     (or (= a1_51_stop a1_50_watch_for_a_piece) (= a1_51_stop a1_1_race_end))
     (<= a1_52_stop (+ a1_50_watch_for_a_piece 1))
     (<= a1_52_stop (+ a1_1_race_end 1))
     (or (= a1_52_stop (+ a1_50_watch_for_a_piece 1))
         (= a1_52_stop (+ a1_1_race_end 1)))
     (>= a1_53_watch_for_the_cut (+ a1_50_watch_for_a_piece 1))
     (<= a1_54_stop a1_53_watch_for_the_cut)
     (<= a1_54_stop a1_1_race_end)
     (or (= a1_54_stop a1_53_watch_for_the_cut) (= a1_54_stop a1_1_race_end))
     (>= a1_55_both_end a1_28_cut)
     (>= a1_55_both_end a1_53_watch_for_the_cut)
     (or (= a1_55_both_end a1_28_cut)
         (= a1_55_both_end a1_53_watch_for_the_cut))
     (>= a1_56_wait (+ 0 1))
     (= a1_1_race_end a1_56_wait)
     (> a1_55_both_end a1_1_race_end)))

; alternative 2 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a2_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a2_2_yarn_sleeve, a2_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a2_3_knit_sleeve, a2_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a2_4_cut, a2_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a2_5_knit_sleeve, a2_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a2_6_cut, a2_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a2_7_yarn_body, a2_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a2_8_knit_body, a2_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a2_9_cut, a2_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a2_10_yarn_collar, a2_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a2_11_knit_collar, a2_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a2_12_cut, a2_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a2_13_yarn_body, a2_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a2_14_knit_body, a2_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a2_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a2_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a2_16_watch_for_a_piece, a2_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a2_17_watch_for_the_cut, a2_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a2_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a2_18_watch_for_a_piece, a2_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a2_19_watch_for_the_cut, a2_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a2_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a2_20_watch_for_a_piece, a2_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a2_21_watch_for_the_cut, a2_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a2_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a2_22_watch_for_a_piece, a2_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a2_23_watch_for_the_cut, a2_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a2_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a2_24_watch_for_a_piece, a2_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a2_27_wait) (active until a2_28_stop), window 1..
;   the task ends at tick a2_1_race_end
(define-fun alt_2 () Bool
 (and (>= a2_2_yarn_sleeve (+ 0 10))
     (<= a2_2_yarn_sleeve (+ 0 10))
     (>= a2_3_knit_sleeve (+ a2_2_yarn_sleeve 30))
     (<= a2_3_knit_sleeve (+ a2_2_yarn_sleeve 30))
     (>= a2_4_cut (+ a2_3_knit_sleeve 5))
     (<= a2_4_cut (+ a2_3_knit_sleeve 5))
     (>= a2_5_knit_sleeve (+ a2_4_cut 30))
     (<= a2_5_knit_sleeve (+ a2_4_cut 30))
     (>= a2_6_cut (+ a2_5_knit_sleeve 5))
     (<= a2_6_cut (+ a2_5_knit_sleeve 5))
     (>= a2_7_yarn_body (+ a2_6_cut 10))
     (<= a2_7_yarn_body (+ a2_6_cut 10))
     (>= a2_8_knit_body (+ a2_7_yarn_body 50))
     (<= a2_8_knit_body (+ a2_7_yarn_body 50))
     (>= a2_9_cut (+ a2_8_knit_body 5))
     (<= a2_9_cut (+ a2_8_knit_body 5))
     (>= a2_10_yarn_collar (+ a2_9_cut 10))
     (<= a2_10_yarn_collar (+ a2_9_cut 10))
     (>= a2_11_knit_collar (+ a2_10_yarn_collar 20))
     (<= a2_11_knit_collar (+ a2_10_yarn_collar 20))
     (>= a2_12_cut (+ a2_11_knit_collar 5))
     (<= a2_12_cut (+ a2_11_knit_collar 5))
     (>= a2_13_yarn_body (+ a2_12_cut 10))
     (<= a2_13_yarn_body (+ a2_12_cut 10))
     (>= a2_14_knit_body (+ a2_13_yarn_body 50))
     (<= a2_14_knit_body (+ a2_13_yarn_body 50))
     (>= a2_15_cut (+ a2_14_knit_body 5))
     (<= a2_15_cut (+ a2_14_knit_body 5))
     (>= a2_16_watch_for_a_piece (+ 0 1))
     (>= a2_17_watch_for_the_cut (+ a2_16_watch_for_a_piece 1))
     (>= a2_18_watch_for_a_piece (+ a2_17_watch_for_the_cut 1))
     (>= a2_19_watch_for_the_cut (+ a2_18_watch_for_a_piece 1))
     (>= a2_20_watch_for_a_piece (+ a2_19_watch_for_the_cut 1))
     (>= a2_21_watch_for_the_cut (+ a2_20_watch_for_a_piece 1))
     (>= a2_22_watch_for_a_piece (+ a2_21_watch_for_the_cut 1))
     (>= a2_23_watch_for_the_cut (+ a2_22_watch_for_a_piece 1))
     (>= a2_24_watch_for_a_piece (+ a2_23_watch_for_the_cut 1))
     (>= a2_25_watch_for_the_cut (+ a2_24_watch_for_a_piece 1))
     (>= a2_26_both_end a2_15_cut)
     (>= a2_26_both_end a2_25_watch_for_the_cut)
     (or (= a2_26_both_end a2_15_cut)
         (= a2_26_both_end a2_25_watch_for_the_cut))
     (>= a2_27_wait (+ 0 1))
     (<= a2_28_stop a2_27_wait)
     (<= a2_28_stop a2_1_race_end)
     (or (= a2_28_stop a2_27_wait) (= a2_28_stop a2_1_race_end))
     (= a2_1_race_end a2_26_both_end)
     (>= a2_27_wait a2_1_race_end)))

; alternative 3 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a3_2_yarn_sleeve) (active until a3_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a3_2_yarn_sleeve, a3_4_knit_sleeve) (active until a3_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a3_4_knit_sleeve, a3_6_cut) (active until a3_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a3_6_cut, a3_8_knit_sleeve) (active until a3_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a3_8_knit_sleeve, a3_10_cut) (active until a3_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a3_10_cut, a3_12_yarn_body) (active until a3_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a3_12_yarn_body, a3_14_knit_body) (active until a3_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a3_14_knit_body, a3_16_cut) (active until a3_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a3_16_cut, a3_18_yarn_collar) (active until a3_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a3_18_yarn_collar, a3_20_knit_collar) (active until a3_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a3_20_knit_collar, a3_22_cut) (active until a3_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a3_22_cut, a3_24_yarn_body) (active until a3_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a3_24_yarn_body, a3_26_knit_body) (active until a3_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a3_26_knit_body, a3_28_cut) (active until a3_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a3_30_watch_for_a_piece) (active until a3_31_stop), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a3_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a3_30_watch_for_a_piece, a3_33_watch_for_the_cut) (active until a3_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a3_33_watch_for_the_cut, a3_35_watch_for_a_piece) (active until a3_36_stop), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a3_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a3_35_watch_for_a_piece, a3_38_watch_for_the_cut) (active until a3_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a3_38_watch_for_the_cut, a3_40_watch_for_a_piece) (active until a3_41_stop), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a3_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a3_40_watch_for_a_piece, a3_43_watch_for_the_cut) (active until a3_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a3_43_watch_for_the_cut, a3_45_watch_for_a_piece) (active until a3_46_stop), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a3_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a3_45_watch_for_a_piece, a3_48_watch_for_the_cut) (active until a3_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a3_48_watch_for_the_cut, a3_50_watch_for_a_piece) (active until a3_51_stop), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a3_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a3_50_watch_for_a_piece, a3_53_watch_for_the_cut) (active until a3_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a3_56_wait), window 1..
;   the task ends at tick a3_1_race_end
(define-fun alt_3 () Bool
 (and (>= a3_2_yarn_sleeve (+ 0 10))
     (<= a3_2_yarn_sleeve (+ 0 10))
     (<= a3_3_stop a3_2_yarn_sleeve)
     (<= a3_3_stop a3_1_race_end)
     (or (= a3_3_stop a3_2_yarn_sleeve) (= a3_3_stop a3_1_race_end))
     (>= a3_4_knit_sleeve (+ a3_2_yarn_sleeve 30))
     (<= a3_4_knit_sleeve (+ a3_2_yarn_sleeve 30))
     (<= a3_5_stop a3_4_knit_sleeve)
     (<= a3_5_stop a3_1_race_end)
     (or (= a3_5_stop a3_4_knit_sleeve) (= a3_5_stop a3_1_race_end))
     (>= a3_6_cut (+ a3_4_knit_sleeve 5))
     (<= a3_6_cut (+ a3_4_knit_sleeve 5))
     (<= a3_7_stop a3_6_cut)
     (<= a3_7_stop a3_1_race_end)
     (or (= a3_7_stop a3_6_cut) (= a3_7_stop a3_1_race_end))
     (>= a3_8_knit_sleeve (+ a3_6_cut 30))
     (<= a3_8_knit_sleeve (+ a3_6_cut 30))
     (<= a3_9_stop a3_8_knit_sleeve)
     (<= a3_9_stop a3_1_race_end)
     (or (= a3_9_stop a3_8_knit_sleeve) (= a3_9_stop a3_1_race_end))
     (>= a3_10_cut (+ a3_8_knit_sleeve 5))
     (<= a3_10_cut (+ a3_8_knit_sleeve 5))
     (<= a3_11_stop a3_10_cut)
     (<= a3_11_stop a3_1_race_end)
     (or (= a3_11_stop a3_10_cut) (= a3_11_stop a3_1_race_end))
     (>= a3_12_yarn_body (+ a3_10_cut 10))
     (<= a3_12_yarn_body (+ a3_10_cut 10))
     (<= a3_13_stop a3_12_yarn_body)
     (<= a3_13_stop a3_1_race_end)
     (or (= a3_13_stop a3_12_yarn_body) (= a3_13_stop a3_1_race_end))
     (>= a3_14_knit_body (+ a3_12_yarn_body 50))
     (<= a3_14_knit_body (+ a3_12_yarn_body 50))
     (<= a3_15_stop a3_14_knit_body)
     (<= a3_15_stop a3_1_race_end)
     (or (= a3_15_stop a3_14_knit_body) (= a3_15_stop a3_1_race_end))
     (>= a3_16_cut (+ a3_14_knit_body 5))
     (<= a3_16_cut (+ a3_14_knit_body 5))
     (<= a3_17_stop a3_16_cut)
     (<= a3_17_stop a3_1_race_end)
     (or (= a3_17_stop a3_16_cut) (= a3_17_stop a3_1_race_end))
     (>= a3_18_yarn_collar (+ a3_16_cut 10))
     (<= a3_18_yarn_collar (+ a3_16_cut 10))
     (<= a3_19_stop a3_18_yarn_collar)
     (<= a3_19_stop a3_1_race_end)
     (or (= a3_19_stop a3_18_yarn_collar) (= a3_19_stop a3_1_race_end))
     (>= a3_20_knit_collar (+ a3_18_yarn_collar 20))
     (<= a3_20_knit_collar (+ a3_18_yarn_collar 20))
     (<= a3_21_stop a3_20_knit_collar)
     (<= a3_21_stop a3_1_race_end)
     (or (= a3_21_stop a3_20_knit_collar) (= a3_21_stop a3_1_race_end))
     (>= a3_22_cut (+ a3_20_knit_collar 5))
     (<= a3_22_cut (+ a3_20_knit_collar 5))
     (<= a3_23_stop a3_22_cut)
     (<= a3_23_stop a3_1_race_end)
     (or (= a3_23_stop a3_22_cut) (= a3_23_stop a3_1_race_end))
     (>= a3_24_yarn_body (+ a3_22_cut 10))
     (<= a3_24_yarn_body (+ a3_22_cut 10))
     (<= a3_25_stop a3_24_yarn_body)
     (<= a3_25_stop a3_1_race_end)
     (or (= a3_25_stop a3_24_yarn_body) (= a3_25_stop a3_1_race_end))
     (>= a3_26_knit_body (+ a3_24_yarn_body 50))
     (<= a3_26_knit_body (+ a3_24_yarn_body 50))
     (<= a3_27_stop a3_26_knit_body)
     (<= a3_27_stop a3_1_race_end)
     (or (= a3_27_stop a3_26_knit_body) (= a3_27_stop a3_1_race_end))
     (>= a3_28_cut (+ a3_26_knit_body 5))
     (<= a3_28_cut (+ a3_26_knit_body 5))
     (<= a3_29_stop a3_28_cut)
     (<= a3_29_stop a3_1_race_end)
     (or (= a3_29_stop a3_28_cut) (= a3_29_stop a3_1_race_end))
     (>= a3_30_watch_for_a_piece (+ 0 1))
     (<= a3_31_stop a3_30_watch_for_a_piece)
     (<= a3_31_stop a3_1_race_end)
     (or (= a3_31_stop a3_30_watch_for_a_piece) (= a3_31_stop a3_1_race_end))
     (<= a3_32_stop (+ a3_30_watch_for_a_piece 1))
     (<= a3_32_stop (+ a3_1_race_end 1))
     (or (= a3_32_stop (+ a3_30_watch_for_a_piece 1))
         (= a3_32_stop (+ a3_1_race_end 1)))
     (>= a3_33_watch_for_the_cut (+ a3_30_watch_for_a_piece 1))
     (<= a3_34_stop a3_33_watch_for_the_cut)
     (<= a3_34_stop a3_1_race_end)
     (or (= a3_34_stop a3_33_watch_for_the_cut) (= a3_34_stop a3_1_race_end))
     (>= a3_35_watch_for_a_piece (+ a3_33_watch_for_the_cut 1))
     (<= a3_36_stop a3_35_watch_for_a_piece)
     (<= a3_36_stop a3_1_race_end)
     (or (= a3_36_stop a3_35_watch_for_a_piece) (= a3_36_stop a3_1_race_end))
     (<= a3_37_stop (+ a3_35_watch_for_a_piece 1))
     (<= a3_37_stop (+ a3_1_race_end 1))
     (or (= a3_37_stop (+ a3_35_watch_for_a_piece 1))
         (= a3_37_stop (+ a3_1_race_end 1)))
     (>= a3_38_watch_for_the_cut (+ a3_35_watch_for_a_piece 1))
     (<= a3_39_stop a3_38_watch_for_the_cut)
     (<= a3_39_stop a3_1_race_end)
     (or (= a3_39_stop a3_38_watch_for_the_cut) (= a3_39_stop a3_1_race_end))
     (>= a3_40_watch_for_a_piece (+ a3_38_watch_for_the_cut 1))
     (<= a3_41_stop a3_40_watch_for_a_piece)
     (<= a3_41_stop a3_1_race_end)
     (or (= a3_41_stop a3_40_watch_for_a_piece) (= a3_41_stop a3_1_race_end))
     (<= a3_42_stop (+ a3_40_watch_for_a_piece 1))
     (<= a3_42_stop (+ a3_1_race_end 1))
     (or (= a3_42_stop (+ a3_40_watch_for_a_piece 1))
         (= a3_42_stop (+ a3_1_race_end 1)))
     (>= a3_43_watch_for_the_cut (+ a3_40_watch_for_a_piece 1))
     (<= a3_44_stop a3_43_watch_for_the_cut)
     (<= a3_44_stop a3_1_race_end)
     (or (= a3_44_stop a3_43_watch_for_the_cut) (= a3_44_stop a3_1_race_end))
     (>= a3_45_watch_for_a_piece (+ a3_43_watch_for_the_cut 1))
     (<= a3_46_stop a3_45_watch_for_a_piece)
     (<= a3_46_stop a3_1_race_end)
     (or (= a3_46_stop a3_45_watch_for_a_piece) (= a3_46_stop a3_1_race_end))
     (<= a3_47_stop (+ a3_45_watch_for_a_piece 1))
     (<= a3_47_stop (+ a3_1_race_end 1))
     (or (= a3_47_stop (+ a3_45_watch_for_a_piece 1))
         (= a3_47_stop (+ a3_1_race_end 1)))
     (>= a3_48_watch_for_the_cut (+ a3_45_watch_for_a_piece 1))
     (<= a3_49_stop a3_48_watch_for_the_cut)
     (<= a3_49_stop a3_1_race_end)
     (or (= a3_49_stop a3_48_watch_for_the_cut) (= a3_49_stop a3_1_race_end))
     (>= a3_50_watch_for_a_piece (+ a3_48_watch_for_the_cut 1))
     (<= a3_51_stop a3_50_watch_for_a_piece)
     (<= a3_51_stop a3_1_race_end)
     (or (= a3_51_stop a3_50_watch_for_a_piece) (= a3_51_stop a3_1_race_end))
     (<= a3_52_stop (+ a3_50_watch_for_a_piece 1))
     (<= a3_52_stop (+ a3_1_race_end 1))
     (or (= a3_52_stop (+ a3_50_watch_for_a_piece 1))
         (= a3_52_stop (+ a3_1_race_end 1)))
     (>= a3_53_watch_for_the_cut (+ a3_50_watch_for_a_piece 1))
     (<= a3_54_stop a3_53_watch_for_the_cut)
     (<= a3_54_stop a3_1_race_end)
     (or (= a3_54_stop a3_53_watch_for_the_cut) (= a3_54_stop a3_1_race_end))
     (>= a3_55_both_end a3_28_cut)
     (>= a3_55_both_end a3_53_watch_for_the_cut)
     (or (= a3_55_both_end a3_28_cut)
         (= a3_55_both_end a3_53_watch_for_the_cut))
     (>= a3_56_wait (+ 0 1))
     (= a3_1_race_end a3_56_wait)
     (> a3_55_both_end a3_1_race_end)))

; alternative 4 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a4_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a4_2_yarn_sleeve, a4_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a4_3_knit_sleeve, a4_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a4_4_cut, a4_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a4_5_knit_sleeve, a4_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a4_6_cut, a4_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a4_7_yarn_body, a4_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a4_8_knit_body, a4_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a4_9_cut, a4_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a4_10_yarn_collar, a4_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a4_11_knit_collar, a4_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a4_12_cut, a4_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a4_13_yarn_body, a4_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a4_14_knit_body, a4_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a4_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a4_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a4_16_watch_for_a_piece, a4_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a4_17_watch_for_the_cut, a4_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a4_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a4_18_watch_for_a_piece, a4_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a4_19_watch_for_the_cut, a4_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a4_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a4_20_watch_for_a_piece, a4_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a4_21_watch_for_the_cut, a4_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a4_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a4_22_watch_for_a_piece, a4_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a4_23_watch_for_the_cut, a4_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a4_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a4_24_watch_for_a_piece, a4_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a4_27_wait) (active until a4_28_stop), window 1..
;   the task ends at tick a4_1_race_end
(define-fun alt_4 () Bool
 (and (>= a4_2_yarn_sleeve (+ 0 10))
     (<= a4_2_yarn_sleeve (+ 0 10))
     (>= a4_3_knit_sleeve (+ a4_2_yarn_sleeve 30))
     (<= a4_3_knit_sleeve (+ a4_2_yarn_sleeve 30))
     (>= a4_4_cut (+ a4_3_knit_sleeve 5))
     (<= a4_4_cut (+ a4_3_knit_sleeve 5))
     (>= a4_5_knit_sleeve (+ a4_4_cut 30))
     (<= a4_5_knit_sleeve (+ a4_4_cut 30))
     (>= a4_6_cut (+ a4_5_knit_sleeve 5))
     (<= a4_6_cut (+ a4_5_knit_sleeve 5))
     (>= a4_7_yarn_body (+ a4_6_cut 10))
     (<= a4_7_yarn_body (+ a4_6_cut 10))
     (>= a4_8_knit_body (+ a4_7_yarn_body 50))
     (<= a4_8_knit_body (+ a4_7_yarn_body 50))
     (>= a4_9_cut (+ a4_8_knit_body 5))
     (<= a4_9_cut (+ a4_8_knit_body 5))
     (>= a4_10_yarn_collar (+ a4_9_cut 10))
     (<= a4_10_yarn_collar (+ a4_9_cut 10))
     (>= a4_11_knit_collar (+ a4_10_yarn_collar 20))
     (<= a4_11_knit_collar (+ a4_10_yarn_collar 20))
     (>= a4_12_cut (+ a4_11_knit_collar 5))
     (<= a4_12_cut (+ a4_11_knit_collar 5))
     (>= a4_13_yarn_body (+ a4_12_cut 10))
     (<= a4_13_yarn_body (+ a4_12_cut 10))
     (>= a4_14_knit_body (+ a4_13_yarn_body 50))
     (<= a4_14_knit_body (+ a4_13_yarn_body 50))
     (>= a4_15_cut (+ a4_14_knit_body 5))
     (<= a4_15_cut (+ a4_14_knit_body 5))
     (>= a4_16_watch_for_a_piece (+ 0 1))
     (>= a4_17_watch_for_the_cut (+ a4_16_watch_for_a_piece 1))
     (>= a4_18_watch_for_a_piece (+ a4_17_watch_for_the_cut 1))
     (>= a4_19_watch_for_the_cut (+ a4_18_watch_for_a_piece 1))
     (>= a4_20_watch_for_a_piece (+ a4_19_watch_for_the_cut 1))
     (>= a4_21_watch_for_the_cut (+ a4_20_watch_for_a_piece 1))
     (>= a4_22_watch_for_a_piece (+ a4_21_watch_for_the_cut 1))
     (>= a4_23_watch_for_the_cut (+ a4_22_watch_for_a_piece 1))
     (>= a4_24_watch_for_a_piece (+ a4_23_watch_for_the_cut 1))
     (>= a4_25_watch_for_the_cut (+ a4_24_watch_for_a_piece 1))
     (>= a4_26_both_end a4_15_cut)
     (>= a4_26_both_end a4_25_watch_for_the_cut)
     (or (= a4_26_both_end a4_15_cut)
         (= a4_26_both_end a4_25_watch_for_the_cut))
     (>= a4_27_wait (+ 0 1))
     (<= a4_28_stop a4_27_wait)
     (<= a4_28_stop a4_1_race_end)
     (or (= a4_28_stop a4_27_wait) (= a4_28_stop a4_1_race_end))
     (= a4_1_race_end a4_26_both_end)
     (>= a4_27_wait a4_1_race_end)))

; alternative 5 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a5_2_yarn_sleeve) (active until a5_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a5_2_yarn_sleeve, a5_4_knit_sleeve) (active until a5_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a5_4_knit_sleeve, a5_6_cut) (active until a5_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a5_6_cut, a5_8_knit_sleeve) (active until a5_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a5_8_knit_sleeve, a5_10_cut) (active until a5_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a5_10_cut, a5_12_yarn_body) (active until a5_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a5_12_yarn_body, a5_14_knit_body) (active until a5_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a5_14_knit_body, a5_16_cut) (active until a5_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a5_16_cut, a5_18_yarn_collar) (active until a5_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a5_18_yarn_collar, a5_20_knit_collar) (active until a5_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a5_20_knit_collar, a5_22_cut) (active until a5_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a5_22_cut, a5_24_yarn_body) (active until a5_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a5_24_yarn_body, a5_26_knit_body) (active until a5_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a5_26_knit_body, a5_28_cut) (active until a5_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a5_30_watch_for_a_piece) (active until a5_31_stop), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a5_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a5_30_watch_for_a_piece, a5_33_watch_for_the_cut) (active until a5_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a5_33_watch_for_the_cut, a5_35_watch_for_a_piece) (active until a5_36_stop), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a5_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a5_35_watch_for_a_piece, a5_38_watch_for_the_cut) (active until a5_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a5_38_watch_for_the_cut, a5_40_watch_for_a_piece) (active until a5_41_stop), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a5_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a5_40_watch_for_a_piece, a5_43_watch_for_the_cut) (active until a5_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a5_43_watch_for_the_cut, a5_45_watch_for_a_piece) (active until a5_46_stop), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a5_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a5_45_watch_for_a_piece, a5_48_watch_for_the_cut) (active until a5_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a5_48_watch_for_the_cut, a5_50_watch_for_a_piece) (active until a5_51_stop), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a5_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a5_50_watch_for_a_piece, a5_53_watch_for_the_cut) (active until a5_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a5_56_wait), window 1..
;   the task ends at tick a5_1_race_end
(define-fun alt_5 () Bool
 (and (>= a5_2_yarn_sleeve (+ 0 10))
     (<= a5_2_yarn_sleeve (+ 0 10))
     (<= a5_3_stop a5_2_yarn_sleeve)
     (<= a5_3_stop a5_1_race_end)
     (or (= a5_3_stop a5_2_yarn_sleeve) (= a5_3_stop a5_1_race_end))
     (>= a5_4_knit_sleeve (+ a5_2_yarn_sleeve 30))
     (<= a5_4_knit_sleeve (+ a5_2_yarn_sleeve 30))
     (<= a5_5_stop a5_4_knit_sleeve)
     (<= a5_5_stop a5_1_race_end)
     (or (= a5_5_stop a5_4_knit_sleeve) (= a5_5_stop a5_1_race_end))
     (>= a5_6_cut (+ a5_4_knit_sleeve 5))
     (<= a5_6_cut (+ a5_4_knit_sleeve 5))
     (<= a5_7_stop a5_6_cut)
     (<= a5_7_stop a5_1_race_end)
     (or (= a5_7_stop a5_6_cut) (= a5_7_stop a5_1_race_end))
     (>= a5_8_knit_sleeve (+ a5_6_cut 30))
     (<= a5_8_knit_sleeve (+ a5_6_cut 30))
     (<= a5_9_stop a5_8_knit_sleeve)
     (<= a5_9_stop a5_1_race_end)
     (or (= a5_9_stop a5_8_knit_sleeve) (= a5_9_stop a5_1_race_end))
     (>= a5_10_cut (+ a5_8_knit_sleeve 5))
     (<= a5_10_cut (+ a5_8_knit_sleeve 5))
     (<= a5_11_stop a5_10_cut)
     (<= a5_11_stop a5_1_race_end)
     (or (= a5_11_stop a5_10_cut) (= a5_11_stop a5_1_race_end))
     (>= a5_12_yarn_body (+ a5_10_cut 10))
     (<= a5_12_yarn_body (+ a5_10_cut 10))
     (<= a5_13_stop a5_12_yarn_body)
     (<= a5_13_stop a5_1_race_end)
     (or (= a5_13_stop a5_12_yarn_body) (= a5_13_stop a5_1_race_end))
     (>= a5_14_knit_body (+ a5_12_yarn_body 50))
     (<= a5_14_knit_body (+ a5_12_yarn_body 50))
     (<= a5_15_stop a5_14_knit_body)
     (<= a5_15_stop a5_1_race_end)
     (or (= a5_15_stop a5_14_knit_body) (= a5_15_stop a5_1_race_end))
     (>= a5_16_cut (+ a5_14_knit_body 5))
     (<= a5_16_cut (+ a5_14_knit_body 5))
     (<= a5_17_stop a5_16_cut)
     (<= a5_17_stop a5_1_race_end)
     (or (= a5_17_stop a5_16_cut) (= a5_17_stop a5_1_race_end))
     (>= a5_18_yarn_collar (+ a5_16_cut 10))
     (<= a5_18_yarn_collar (+ a5_16_cut 10))
     (<= a5_19_stop a5_18_yarn_collar)
     (<= a5_19_stop a5_1_race_end)
     (or (= a5_19_stop a5_18_yarn_collar) (= a5_19_stop a5_1_race_end))
     (>= a5_20_knit_collar (+ a5_18_yarn_collar 20))
     (<= a5_20_knit_collar (+ a5_18_yarn_collar 20))
     (<= a5_21_stop a5_20_knit_collar)
     (<= a5_21_stop a5_1_race_end)
     (or (= a5_21_stop a5_20_knit_collar) (= a5_21_stop a5_1_race_end))
     (>= a5_22_cut (+ a5_20_knit_collar 5))
     (<= a5_22_cut (+ a5_20_knit_collar 5))
     (<= a5_23_stop a5_22_cut)
     (<= a5_23_stop a5_1_race_end)
     (or (= a5_23_stop a5_22_cut) (= a5_23_stop a5_1_race_end))
     (>= a5_24_yarn_body (+ a5_22_cut 10))
     (<= a5_24_yarn_body (+ a5_22_cut 10))
     (<= a5_25_stop a5_24_yarn_body)
     (<= a5_25_stop a5_1_race_end)
     (or (= a5_25_stop a5_24_yarn_body) (= a5_25_stop a5_1_race_end))
     (>= a5_26_knit_body (+ a5_24_yarn_body 50))
     (<= a5_26_knit_body (+ a5_24_yarn_body 50))
     (<= a5_27_stop a5_26_knit_body)
     (<= a5_27_stop a5_1_race_end)
     (or (= a5_27_stop a5_26_knit_body) (= a5_27_stop a5_1_race_end))
     (>= a5_28_cut (+ a5_26_knit_body 5))
     (<= a5_28_cut (+ a5_26_knit_body 5))
     (<= a5_29_stop a5_28_cut)
     (<= a5_29_stop a5_1_race_end)
     (or (= a5_29_stop a5_28_cut) (= a5_29_stop a5_1_race_end))
     (>= a5_30_watch_for_a_piece (+ 0 1))
     (<= a5_31_stop a5_30_watch_for_a_piece)
     (<= a5_31_stop a5_1_race_end)
     (or (= a5_31_stop a5_30_watch_for_a_piece) (= a5_31_stop a5_1_race_end))
     (<= a5_32_stop (+ a5_30_watch_for_a_piece 1))
     (<= a5_32_stop (+ a5_1_race_end 1))
     (or (= a5_32_stop (+ a5_30_watch_for_a_piece 1))
         (= a5_32_stop (+ a5_1_race_end 1)))
     (>= a5_33_watch_for_the_cut (+ a5_30_watch_for_a_piece 1))
     (<= a5_34_stop a5_33_watch_for_the_cut)
     (<= a5_34_stop a5_1_race_end)
     (or (= a5_34_stop a5_33_watch_for_the_cut) (= a5_34_stop a5_1_race_end))
     (>= a5_35_watch_for_a_piece (+ a5_33_watch_for_the_cut 1))
     (<= a5_36_stop a5_35_watch_for_a_piece)
     (<= a5_36_stop a5_1_race_end)
     (or (= a5_36_stop a5_35_watch_for_a_piece) (= a5_36_stop a5_1_race_end))
     (<= a5_37_stop (+ a5_35_watch_for_a_piece 1))
     (<= a5_37_stop (+ a5_1_race_end 1))
     (or (= a5_37_stop (+ a5_35_watch_for_a_piece 1))
         (= a5_37_stop (+ a5_1_race_end 1)))
     (>= a5_38_watch_for_the_cut (+ a5_35_watch_for_a_piece 1))
     (<= a5_39_stop a5_38_watch_for_the_cut)
     (<= a5_39_stop a5_1_race_end)
     (or (= a5_39_stop a5_38_watch_for_the_cut) (= a5_39_stop a5_1_race_end))
     (>= a5_40_watch_for_a_piece (+ a5_38_watch_for_the_cut 1))
     (<= a5_41_stop a5_40_watch_for_a_piece)
     (<= a5_41_stop a5_1_race_end)
     (or (= a5_41_stop a5_40_watch_for_a_piece) (= a5_41_stop a5_1_race_end))
     (<= a5_42_stop (+ a5_40_watch_for_a_piece 1))
     (<= a5_42_stop (+ a5_1_race_end 1))
     (or (= a5_42_stop (+ a5_40_watch_for_a_piece 1))
         (= a5_42_stop (+ a5_1_race_end 1)))
     (>= a5_43_watch_for_the_cut (+ a5_40_watch_for_a_piece 1))
     (<= a5_44_stop a5_43_watch_for_the_cut)
     (<= a5_44_stop a5_1_race_end)
     (or (= a5_44_stop a5_43_watch_for_the_cut) (= a5_44_stop a5_1_race_end))
     (>= a5_45_watch_for_a_piece (+ a5_43_watch_for_the_cut 1))
     (<= a5_46_stop a5_45_watch_for_a_piece)
     (<= a5_46_stop a5_1_race_end)
     (or (= a5_46_stop a5_45_watch_for_a_piece) (= a5_46_stop a5_1_race_end))
     (<= a5_47_stop (+ a5_45_watch_for_a_piece 1))
     (<= a5_47_stop (+ a5_1_race_end 1))
     (or (= a5_47_stop (+ a5_45_watch_for_a_piece 1))
         (= a5_47_stop (+ a5_1_race_end 1)))
     (>= a5_48_watch_for_the_cut (+ a5_45_watch_for_a_piece 1))
     (<= a5_49_stop a5_48_watch_for_the_cut)
     (<= a5_49_stop a5_1_race_end)
     (or (= a5_49_stop a5_48_watch_for_the_cut) (= a5_49_stop a5_1_race_end))
     (>= a5_50_watch_for_a_piece (+ a5_48_watch_for_the_cut 1))
     (<= a5_51_stop a5_50_watch_for_a_piece)
     (<= a5_51_stop a5_1_race_end)
     (or (= a5_51_stop a5_50_watch_for_a_piece) (= a5_51_stop a5_1_race_end))
     (<= a5_52_stop (+ a5_50_watch_for_a_piece 1))
     (<= a5_52_stop (+ a5_1_race_end 1))
     (or (= a5_52_stop (+ a5_50_watch_for_a_piece 1))
         (= a5_52_stop (+ a5_1_race_end 1)))
     (>= a5_53_watch_for_the_cut (+ a5_50_watch_for_a_piece 1))
     (<= a5_54_stop a5_53_watch_for_the_cut)
     (<= a5_54_stop a5_1_race_end)
     (or (= a5_54_stop a5_53_watch_for_the_cut) (= a5_54_stop a5_1_race_end))
     (>= a5_55_both_end a5_28_cut)
     (>= a5_55_both_end a5_53_watch_for_the_cut)
     (or (= a5_55_both_end a5_28_cut)
         (= a5_55_both_end a5_53_watch_for_the_cut))
     (>= a5_56_wait (+ 0 1))
     (= a5_1_race_end a5_56_wait)
     (> a5_55_both_end a5_1_race_end)))

; alternative 6 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a6_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a6_2_yarn_sleeve, a6_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a6_3_knit_sleeve, a6_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a6_4_cut, a6_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a6_5_knit_sleeve, a6_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a6_6_cut, a6_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a6_7_yarn_body, a6_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a6_8_knit_body, a6_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a6_9_cut, a6_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a6_10_yarn_collar, a6_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a6_11_knit_collar, a6_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a6_12_cut, a6_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a6_13_yarn_body, a6_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a6_14_knit_body, a6_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a6_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a6_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a6_16_watch_for_a_piece, a6_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a6_17_watch_for_the_cut, a6_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a6_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a6_18_watch_for_a_piece, a6_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a6_19_watch_for_the_cut, a6_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a6_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a6_20_watch_for_a_piece, a6_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a6_21_watch_for_the_cut, a6_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a6_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a6_22_watch_for_a_piece, a6_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a6_23_watch_for_the_cut, a6_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a6_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a6_24_watch_for_a_piece, a6_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a6_27_wait) (active until a6_28_stop), window 1..
;   the task ends at tick a6_1_race_end
(define-fun alt_6 () Bool
 (and (>= a6_2_yarn_sleeve (+ 0 10))
     (<= a6_2_yarn_sleeve (+ 0 10))
     (>= a6_3_knit_sleeve (+ a6_2_yarn_sleeve 30))
     (<= a6_3_knit_sleeve (+ a6_2_yarn_sleeve 30))
     (>= a6_4_cut (+ a6_3_knit_sleeve 5))
     (<= a6_4_cut (+ a6_3_knit_sleeve 5))
     (>= a6_5_knit_sleeve (+ a6_4_cut 30))
     (<= a6_5_knit_sleeve (+ a6_4_cut 30))
     (>= a6_6_cut (+ a6_5_knit_sleeve 5))
     (<= a6_6_cut (+ a6_5_knit_sleeve 5))
     (>= a6_7_yarn_body (+ a6_6_cut 10))
     (<= a6_7_yarn_body (+ a6_6_cut 10))
     (>= a6_8_knit_body (+ a6_7_yarn_body 50))
     (<= a6_8_knit_body (+ a6_7_yarn_body 50))
     (>= a6_9_cut (+ a6_8_knit_body 5))
     (<= a6_9_cut (+ a6_8_knit_body 5))
     (>= a6_10_yarn_collar (+ a6_9_cut 10))
     (<= a6_10_yarn_collar (+ a6_9_cut 10))
     (>= a6_11_knit_collar (+ a6_10_yarn_collar 20))
     (<= a6_11_knit_collar (+ a6_10_yarn_collar 20))
     (>= a6_12_cut (+ a6_11_knit_collar 5))
     (<= a6_12_cut (+ a6_11_knit_collar 5))
     (>= a6_13_yarn_body (+ a6_12_cut 10))
     (<= a6_13_yarn_body (+ a6_12_cut 10))
     (>= a6_14_knit_body (+ a6_13_yarn_body 50))
     (<= a6_14_knit_body (+ a6_13_yarn_body 50))
     (>= a6_15_cut (+ a6_14_knit_body 5))
     (<= a6_15_cut (+ a6_14_knit_body 5))
     (>= a6_16_watch_for_a_piece (+ 0 1))
     (>= a6_17_watch_for_the_cut (+ a6_16_watch_for_a_piece 1))
     (>= a6_18_watch_for_a_piece (+ a6_17_watch_for_the_cut 1))
     (>= a6_19_watch_for_the_cut (+ a6_18_watch_for_a_piece 1))
     (>= a6_20_watch_for_a_piece (+ a6_19_watch_for_the_cut 1))
     (>= a6_21_watch_for_the_cut (+ a6_20_watch_for_a_piece 1))
     (>= a6_22_watch_for_a_piece (+ a6_21_watch_for_the_cut 1))
     (>= a6_23_watch_for_the_cut (+ a6_22_watch_for_a_piece 1))
     (>= a6_24_watch_for_a_piece (+ a6_23_watch_for_the_cut 1))
     (>= a6_25_watch_for_the_cut (+ a6_24_watch_for_a_piece 1))
     (>= a6_26_both_end a6_15_cut)
     (>= a6_26_both_end a6_25_watch_for_the_cut)
     (or (= a6_26_both_end a6_15_cut)
         (= a6_26_both_end a6_25_watch_for_the_cut))
     (>= a6_27_wait (+ 0 1))
     (<= a6_28_stop a6_27_wait)
     (<= a6_28_stop a6_1_race_end)
     (or (= a6_28_stop a6_27_wait) (= a6_28_stop a6_1_race_end))
     (= a6_1_race_end a6_26_both_end)
     (>= a6_27_wait a6_1_race_end)))

; alternative 7 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a7_2_yarn_sleeve) (active until a7_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a7_2_yarn_sleeve, a7_4_knit_sleeve) (active until a7_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a7_4_knit_sleeve, a7_6_cut) (active until a7_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a7_6_cut, a7_8_knit_sleeve) (active until a7_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a7_8_knit_sleeve, a7_10_cut) (active until a7_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a7_10_cut, a7_12_yarn_body) (active until a7_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a7_12_yarn_body, a7_14_knit_body) (active until a7_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a7_14_knit_body, a7_16_cut) (active until a7_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a7_16_cut, a7_18_yarn_collar) (active until a7_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a7_18_yarn_collar, a7_20_knit_collar) (active until a7_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a7_20_knit_collar, a7_22_cut) (active until a7_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a7_22_cut, a7_24_yarn_body) (active until a7_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a7_24_yarn_body, a7_26_knit_body) (active until a7_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a7_26_knit_body, a7_28_cut) (active until a7_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a7_30_watch_for_a_piece) (active until a7_31_stop), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a7_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a7_30_watch_for_a_piece, a7_33_watch_for_the_cut) (active until a7_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a7_33_watch_for_the_cut, a7_35_watch_for_a_piece) (active until a7_36_stop), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a7_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a7_35_watch_for_a_piece, a7_38_watch_for_the_cut) (active until a7_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a7_38_watch_for_the_cut, a7_40_watch_for_a_piece) (active until a7_41_stop), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a7_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a7_40_watch_for_a_piece, a7_43_watch_for_the_cut) (active until a7_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a7_43_watch_for_the_cut, a7_45_watch_for_a_piece) (active until a7_46_stop), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a7_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a7_45_watch_for_a_piece, a7_48_watch_for_the_cut) (active until a7_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a7_48_watch_for_the_cut, a7_50_watch_for_a_piece) (active until a7_51_stop), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a7_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a7_50_watch_for_a_piece, a7_53_watch_for_the_cut) (active until a7_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a7_56_wait), window 1..
;   the task ends at tick a7_1_race_end
(define-fun alt_7 () Bool
 (and (>= a7_2_yarn_sleeve (+ 0 10))
     (<= a7_2_yarn_sleeve (+ 0 10))
     (<= a7_3_stop a7_2_yarn_sleeve)
     (<= a7_3_stop a7_1_race_end)
     (or (= a7_3_stop a7_2_yarn_sleeve) (= a7_3_stop a7_1_race_end))
     (>= a7_4_knit_sleeve (+ a7_2_yarn_sleeve 30))
     (<= a7_4_knit_sleeve (+ a7_2_yarn_sleeve 30))
     (<= a7_5_stop a7_4_knit_sleeve)
     (<= a7_5_stop a7_1_race_end)
     (or (= a7_5_stop a7_4_knit_sleeve) (= a7_5_stop a7_1_race_end))
     (>= a7_6_cut (+ a7_4_knit_sleeve 5))
     (<= a7_6_cut (+ a7_4_knit_sleeve 5))
     (<= a7_7_stop a7_6_cut)
     (<= a7_7_stop a7_1_race_end)
     (or (= a7_7_stop a7_6_cut) (= a7_7_stop a7_1_race_end))
     (>= a7_8_knit_sleeve (+ a7_6_cut 30))
     (<= a7_8_knit_sleeve (+ a7_6_cut 30))
     (<= a7_9_stop a7_8_knit_sleeve)
     (<= a7_9_stop a7_1_race_end)
     (or (= a7_9_stop a7_8_knit_sleeve) (= a7_9_stop a7_1_race_end))
     (>= a7_10_cut (+ a7_8_knit_sleeve 5))
     (<= a7_10_cut (+ a7_8_knit_sleeve 5))
     (<= a7_11_stop a7_10_cut)
     (<= a7_11_stop a7_1_race_end)
     (or (= a7_11_stop a7_10_cut) (= a7_11_stop a7_1_race_end))
     (>= a7_12_yarn_body (+ a7_10_cut 10))
     (<= a7_12_yarn_body (+ a7_10_cut 10))
     (<= a7_13_stop a7_12_yarn_body)
     (<= a7_13_stop a7_1_race_end)
     (or (= a7_13_stop a7_12_yarn_body) (= a7_13_stop a7_1_race_end))
     (>= a7_14_knit_body (+ a7_12_yarn_body 50))
     (<= a7_14_knit_body (+ a7_12_yarn_body 50))
     (<= a7_15_stop a7_14_knit_body)
     (<= a7_15_stop a7_1_race_end)
     (or (= a7_15_stop a7_14_knit_body) (= a7_15_stop a7_1_race_end))
     (>= a7_16_cut (+ a7_14_knit_body 5))
     (<= a7_16_cut (+ a7_14_knit_body 5))
     (<= a7_17_stop a7_16_cut)
     (<= a7_17_stop a7_1_race_end)
     (or (= a7_17_stop a7_16_cut) (= a7_17_stop a7_1_race_end))
     (>= a7_18_yarn_collar (+ a7_16_cut 10))
     (<= a7_18_yarn_collar (+ a7_16_cut 10))
     (<= a7_19_stop a7_18_yarn_collar)
     (<= a7_19_stop a7_1_race_end)
     (or (= a7_19_stop a7_18_yarn_collar) (= a7_19_stop a7_1_race_end))
     (>= a7_20_knit_collar (+ a7_18_yarn_collar 20))
     (<= a7_20_knit_collar (+ a7_18_yarn_collar 20))
     (<= a7_21_stop a7_20_knit_collar)
     (<= a7_21_stop a7_1_race_end)
     (or (= a7_21_stop a7_20_knit_collar) (= a7_21_stop a7_1_race_end))
     (>= a7_22_cut (+ a7_20_knit_collar 5))
     (<= a7_22_cut (+ a7_20_knit_collar 5))
     (<= a7_23_stop a7_22_cut)
     (<= a7_23_stop a7_1_race_end)
     (or (= a7_23_stop a7_22_cut) (= a7_23_stop a7_1_race_end))
     (>= a7_24_yarn_body (+ a7_22_cut 10))
     (<= a7_24_yarn_body (+ a7_22_cut 10))
     (<= a7_25_stop a7_24_yarn_body)
     (<= a7_25_stop a7_1_race_end)
     (or (= a7_25_stop a7_24_yarn_body) (= a7_25_stop a7_1_race_end))
     (>= a7_26_knit_body (+ a7_24_yarn_body 50))
     (<= a7_26_knit_body (+ a7_24_yarn_body 50))
     (<= a7_27_stop a7_26_knit_body)
     (<= a7_27_stop a7_1_race_end)
     (or (= a7_27_stop a7_26_knit_body) (= a7_27_stop a7_1_race_end))
     (>= a7_28_cut (+ a7_26_knit_body 5))
     (<= a7_28_cut (+ a7_26_knit_body 5))
     (<= a7_29_stop a7_28_cut)
     (<= a7_29_stop a7_1_race_end)
     (or (= a7_29_stop a7_28_cut) (= a7_29_stop a7_1_race_end))
     (>= a7_30_watch_for_a_piece (+ 0 1))
     (<= a7_31_stop a7_30_watch_for_a_piece)
     (<= a7_31_stop a7_1_race_end)
     (or (= a7_31_stop a7_30_watch_for_a_piece) (= a7_31_stop a7_1_race_end))
     (<= a7_32_stop (+ a7_30_watch_for_a_piece 1))
     (<= a7_32_stop (+ a7_1_race_end 1))
     (or (= a7_32_stop (+ a7_30_watch_for_a_piece 1))
         (= a7_32_stop (+ a7_1_race_end 1)))
     (>= a7_33_watch_for_the_cut (+ a7_30_watch_for_a_piece 1))
     (<= a7_34_stop a7_33_watch_for_the_cut)
     (<= a7_34_stop a7_1_race_end)
     (or (= a7_34_stop a7_33_watch_for_the_cut) (= a7_34_stop a7_1_race_end))
     (>= a7_35_watch_for_a_piece (+ a7_33_watch_for_the_cut 1))
     (<= a7_36_stop a7_35_watch_for_a_piece)
     (<= a7_36_stop a7_1_race_end)
     (or (= a7_36_stop a7_35_watch_for_a_piece) (= a7_36_stop a7_1_race_end))
     (<= a7_37_stop (+ a7_35_watch_for_a_piece 1))
     (<= a7_37_stop (+ a7_1_race_end 1))
     (or (= a7_37_stop (+ a7_35_watch_for_a_piece 1))
         (= a7_37_stop (+ a7_1_race_end 1)))
     (>= a7_38_watch_for_the_cut (+ a7_35_watch_for_a_piece 1))
     (<= a7_39_stop a7_38_watch_for_the_cut)
     (<= a7_39_stop a7_1_race_end)
     (or (= a7_39_stop a7_38_watch_for_the_cut) (= a7_39_stop a7_1_race_end))
     (>= a7_40_watch_for_a_piece (+ a7_38_watch_for_the_cut 1))
     (<= a7_41_stop a7_40_watch_for_a_piece)
     (<= a7_41_stop a7_1_race_end)
     (or (= a7_41_stop a7_40_watch_for_a_piece) (= a7_41_stop a7_1_race_end))
     (<= a7_42_stop (+ a7_40_watch_for_a_piece 1))
     (<= a7_42_stop (+ a7_1_race_end 1))
     (or (= a7_42_stop (+ a7_40_watch_for_a_piece 1))
         (= a7_42_stop (+ a7_1_race_end 1)))
     (>= a7_43_watch_for_the_cut (+ a7_40_watch_for_a_piece 1))
     (<= a7_44_stop a7_43_watch_for_the_cut)
     (<= a7_44_stop a7_1_race_end)
     (or (= a7_44_stop a7_43_watch_for_the_cut) (= a7_44_stop a7_1_race_end))
     (>= a7_45_watch_for_a_piece (+ a7_43_watch_for_the_cut 1))
     (<= a7_46_stop a7_45_watch_for_a_piece)
     (<= a7_46_stop a7_1_race_end)
     (or (= a7_46_stop a7_45_watch_for_a_piece) (= a7_46_stop a7_1_race_end))
     (<= a7_47_stop (+ a7_45_watch_for_a_piece 1))
     (<= a7_47_stop (+ a7_1_race_end 1))
     (or (= a7_47_stop (+ a7_45_watch_for_a_piece 1))
         (= a7_47_stop (+ a7_1_race_end 1)))
     (>= a7_48_watch_for_the_cut (+ a7_45_watch_for_a_piece 1))
     (<= a7_49_stop a7_48_watch_for_the_cut)
     (<= a7_49_stop a7_1_race_end)
     (or (= a7_49_stop a7_48_watch_for_the_cut) (= a7_49_stop a7_1_race_end))
     (>= a7_50_watch_for_a_piece (+ a7_48_watch_for_the_cut 1))
     (<= a7_51_stop a7_50_watch_for_a_piece)
     (<= a7_51_stop a7_1_race_end)
     (or (= a7_51_stop a7_50_watch_for_a_piece) (= a7_51_stop a7_1_race_end))
     (<= a7_52_stop (+ a7_50_watch_for_a_piece 1))
     (<= a7_52_stop (+ a7_1_race_end 1))
     (or (= a7_52_stop (+ a7_50_watch_for_a_piece 1))
         (= a7_52_stop (+ a7_1_race_end 1)))
     (>= a7_53_watch_for_the_cut (+ a7_50_watch_for_a_piece 1))
     (<= a7_54_stop a7_53_watch_for_the_cut)
     (<= a7_54_stop a7_1_race_end)
     (or (= a7_54_stop a7_53_watch_for_the_cut) (= a7_54_stop a7_1_race_end))
     (>= a7_55_both_end a7_28_cut)
     (>= a7_55_both_end a7_53_watch_for_the_cut)
     (or (= a7_55_both_end a7_28_cut)
         (= a7_55_both_end a7_53_watch_for_the_cut))
     (>= a7_56_wait (+ 0 1))
     (= a7_1_race_end a7_56_wait)
     (> a7_55_both_end a7_1_race_end)))

; alternative 8 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a8_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a8_2_yarn_sleeve, a8_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a8_3_knit_sleeve, a8_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a8_4_cut, a8_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a8_5_knit_sleeve, a8_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a8_6_cut, a8_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a8_7_yarn_body, a8_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a8_8_knit_body, a8_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a8_9_cut, a8_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a8_10_yarn_collar, a8_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a8_11_knit_collar, a8_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a8_12_cut, a8_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a8_13_yarn_body, a8_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a8_14_knit_body, a8_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a8_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a8_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a8_16_watch_for_a_piece, a8_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a8_17_watch_for_the_cut, a8_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a8_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a8_18_watch_for_a_piece, a8_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a8_19_watch_for_the_cut, a8_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a8_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a8_20_watch_for_a_piece, a8_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a8_21_watch_for_the_cut, a8_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a8_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a8_22_watch_for_a_piece, a8_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a8_23_watch_for_the_cut, a8_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a8_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a8_24_watch_for_a_piece, a8_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a8_27_wait) (active until a8_28_stop), window 1..
;   the task ends at tick a8_1_race_end
(define-fun alt_8 () Bool
 (and (>= a8_2_yarn_sleeve (+ 0 10))
     (<= a8_2_yarn_sleeve (+ 0 10))
     (>= a8_3_knit_sleeve (+ a8_2_yarn_sleeve 30))
     (<= a8_3_knit_sleeve (+ a8_2_yarn_sleeve 30))
     (>= a8_4_cut (+ a8_3_knit_sleeve 5))
     (<= a8_4_cut (+ a8_3_knit_sleeve 5))
     (>= a8_5_knit_sleeve (+ a8_4_cut 30))
     (<= a8_5_knit_sleeve (+ a8_4_cut 30))
     (>= a8_6_cut (+ a8_5_knit_sleeve 5))
     (<= a8_6_cut (+ a8_5_knit_sleeve 5))
     (>= a8_7_yarn_body (+ a8_6_cut 10))
     (<= a8_7_yarn_body (+ a8_6_cut 10))
     (>= a8_8_knit_body (+ a8_7_yarn_body 50))
     (<= a8_8_knit_body (+ a8_7_yarn_body 50))
     (>= a8_9_cut (+ a8_8_knit_body 5))
     (<= a8_9_cut (+ a8_8_knit_body 5))
     (>= a8_10_yarn_collar (+ a8_9_cut 10))
     (<= a8_10_yarn_collar (+ a8_9_cut 10))
     (>= a8_11_knit_collar (+ a8_10_yarn_collar 20))
     (<= a8_11_knit_collar (+ a8_10_yarn_collar 20))
     (>= a8_12_cut (+ a8_11_knit_collar 5))
     (<= a8_12_cut (+ a8_11_knit_collar 5))
     (>= a8_13_yarn_body (+ a8_12_cut 10))
     (<= a8_13_yarn_body (+ a8_12_cut 10))
     (>= a8_14_knit_body (+ a8_13_yarn_body 50))
     (<= a8_14_knit_body (+ a8_13_yarn_body 50))
     (>= a8_15_cut (+ a8_14_knit_body 5))
     (<= a8_15_cut (+ a8_14_knit_body 5))
     (>= a8_16_watch_for_a_piece (+ 0 1))
     (>= a8_17_watch_for_the_cut (+ a8_16_watch_for_a_piece 1))
     (>= a8_18_watch_for_a_piece (+ a8_17_watch_for_the_cut 1))
     (>= a8_19_watch_for_the_cut (+ a8_18_watch_for_a_piece 1))
     (>= a8_20_watch_for_a_piece (+ a8_19_watch_for_the_cut 1))
     (>= a8_21_watch_for_the_cut (+ a8_20_watch_for_a_piece 1))
     (>= a8_22_watch_for_a_piece (+ a8_21_watch_for_the_cut 1))
     (>= a8_23_watch_for_the_cut (+ a8_22_watch_for_a_piece 1))
     (>= a8_24_watch_for_a_piece (+ a8_23_watch_for_the_cut 1))
     (>= a8_25_watch_for_the_cut (+ a8_24_watch_for_a_piece 1))
     (>= a8_26_both_end a8_15_cut)
     (>= a8_26_both_end a8_25_watch_for_the_cut)
     (or (= a8_26_both_end a8_15_cut)
         (= a8_26_both_end a8_25_watch_for_the_cut))
     (>= a8_27_wait (+ 0 1))
     (<= a8_28_stop a8_27_wait)
     (<= a8_28_stop a8_1_race_end)
     (or (= a8_28_stop a8_27_wait) (= a8_28_stop a8_1_race_end))
     (= a8_1_race_end a8_26_both_end)
     (>= a8_27_wait a8_1_race_end)))

; alternative 9 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a9_2_yarn_sleeve) (active until a9_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a9_2_yarn_sleeve, a9_4_knit_sleeve) (active until a9_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a9_4_knit_sleeve, a9_6_cut) (active until a9_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a9_6_cut, a9_8_knit_sleeve) (active until a9_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a9_8_knit_sleeve, a9_10_cut) (active until a9_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a9_10_cut, a9_12_yarn_body) (active until a9_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a9_12_yarn_body, a9_14_knit_body) (active until a9_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a9_14_knit_body, a9_16_cut) (active until a9_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a9_16_cut, a9_18_yarn_collar) (active until a9_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a9_18_yarn_collar, a9_20_knit_collar) (active until a9_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a9_20_knit_collar, a9_22_cut) (active until a9_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a9_22_cut, a9_24_yarn_body) (active until a9_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a9_24_yarn_body, a9_26_knit_body) (active until a9_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a9_26_knit_body, a9_28_cut) (active until a9_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a9_30_watch_for_a_piece) (active until a9_31_stop), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a9_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a9_30_watch_for_a_piece, a9_33_watch_for_the_cut) (active until a9_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a9_33_watch_for_the_cut, a9_35_watch_for_a_piece) (active until a9_36_stop), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a9_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a9_35_watch_for_a_piece, a9_38_watch_for_the_cut) (active until a9_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a9_38_watch_for_the_cut, a9_40_watch_for_a_piece) (active until a9_41_stop), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a9_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a9_40_watch_for_a_piece, a9_43_watch_for_the_cut) (active until a9_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a9_43_watch_for_the_cut, a9_45_watch_for_a_piece) (active until a9_46_stop), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a9_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a9_45_watch_for_a_piece, a9_48_watch_for_the_cut) (active until a9_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a9_48_watch_for_the_cut, a9_50_watch_for_a_piece) (active until a9_51_stop), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a9_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a9_50_watch_for_a_piece, a9_53_watch_for_the_cut) (active until a9_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a9_56_wait), window 1..
;   the task ends at tick a9_1_race_end
(define-fun alt_9 () Bool
 (and (>= a9_2_yarn_sleeve (+ 0 10))
     (<= a9_2_yarn_sleeve (+ 0 10))
     (<= a9_3_stop a9_2_yarn_sleeve)
     (<= a9_3_stop a9_1_race_end)
     (or (= a9_3_stop a9_2_yarn_sleeve) (= a9_3_stop a9_1_race_end))
     (>= a9_4_knit_sleeve (+ a9_2_yarn_sleeve 30))
     (<= a9_4_knit_sleeve (+ a9_2_yarn_sleeve 30))
     (<= a9_5_stop a9_4_knit_sleeve)
     (<= a9_5_stop a9_1_race_end)
     (or (= a9_5_stop a9_4_knit_sleeve) (= a9_5_stop a9_1_race_end))
     (>= a9_6_cut (+ a9_4_knit_sleeve 5))
     (<= a9_6_cut (+ a9_4_knit_sleeve 5))
     (<= a9_7_stop a9_6_cut)
     (<= a9_7_stop a9_1_race_end)
     (or (= a9_7_stop a9_6_cut) (= a9_7_stop a9_1_race_end))
     (>= a9_8_knit_sleeve (+ a9_6_cut 30))
     (<= a9_8_knit_sleeve (+ a9_6_cut 30))
     (<= a9_9_stop a9_8_knit_sleeve)
     (<= a9_9_stop a9_1_race_end)
     (or (= a9_9_stop a9_8_knit_sleeve) (= a9_9_stop a9_1_race_end))
     (>= a9_10_cut (+ a9_8_knit_sleeve 5))
     (<= a9_10_cut (+ a9_8_knit_sleeve 5))
     (<= a9_11_stop a9_10_cut)
     (<= a9_11_stop a9_1_race_end)
     (or (= a9_11_stop a9_10_cut) (= a9_11_stop a9_1_race_end))
     (>= a9_12_yarn_body (+ a9_10_cut 10))
     (<= a9_12_yarn_body (+ a9_10_cut 10))
     (<= a9_13_stop a9_12_yarn_body)
     (<= a9_13_stop a9_1_race_end)
     (or (= a9_13_stop a9_12_yarn_body) (= a9_13_stop a9_1_race_end))
     (>= a9_14_knit_body (+ a9_12_yarn_body 50))
     (<= a9_14_knit_body (+ a9_12_yarn_body 50))
     (<= a9_15_stop a9_14_knit_body)
     (<= a9_15_stop a9_1_race_end)
     (or (= a9_15_stop a9_14_knit_body) (= a9_15_stop a9_1_race_end))
     (>= a9_16_cut (+ a9_14_knit_body 5))
     (<= a9_16_cut (+ a9_14_knit_body 5))
     (<= a9_17_stop a9_16_cut)
     (<= a9_17_stop a9_1_race_end)
     (or (= a9_17_stop a9_16_cut) (= a9_17_stop a9_1_race_end))
     (>= a9_18_yarn_collar (+ a9_16_cut 10))
     (<= a9_18_yarn_collar (+ a9_16_cut 10))
     (<= a9_19_stop a9_18_yarn_collar)
     (<= a9_19_stop a9_1_race_end)
     (or (= a9_19_stop a9_18_yarn_collar) (= a9_19_stop a9_1_race_end))
     (>= a9_20_knit_collar (+ a9_18_yarn_collar 20))
     (<= a9_20_knit_collar (+ a9_18_yarn_collar 20))
     (<= a9_21_stop a9_20_knit_collar)
     (<= a9_21_stop a9_1_race_end)
     (or (= a9_21_stop a9_20_knit_collar) (= a9_21_stop a9_1_race_end))
     (>= a9_22_cut (+ a9_20_knit_collar 5))
     (<= a9_22_cut (+ a9_20_knit_collar 5))
     (<= a9_23_stop a9_22_cut)
     (<= a9_23_stop a9_1_race_end)
     (or (= a9_23_stop a9_22_cut) (= a9_23_stop a9_1_race_end))
     (>= a9_24_yarn_body (+ a9_22_cut 10))
     (<= a9_24_yarn_body (+ a9_22_cut 10))
     (<= a9_25_stop a9_24_yarn_body)
     (<= a9_25_stop a9_1_race_end)
     (or (= a9_25_stop a9_24_yarn_body) (= a9_25_stop a9_1_race_end))
     (>= a9_26_knit_body (+ a9_24_yarn_body 50))
     (<= a9_26_knit_body (+ a9_24_yarn_body 50))
     (<= a9_27_stop a9_26_knit_body)
     (<= a9_27_stop a9_1_race_end)
     (or (= a9_27_stop a9_26_knit_body) (= a9_27_stop a9_1_race_end))
     (>= a9_28_cut (+ a9_26_knit_body 5))
     (<= a9_28_cut (+ a9_26_knit_body 5))
     (<= a9_29_stop a9_28_cut)
     (<= a9_29_stop a9_1_race_end)
     (or (= a9_29_stop a9_28_cut) (= a9_29_stop a9_1_race_end))
     (>= a9_30_watch_for_a_piece (+ 0 1))
     (<= a9_31_stop a9_30_watch_for_a_piece)
     (<= a9_31_stop a9_1_race_end)
     (or (= a9_31_stop a9_30_watch_for_a_piece) (= a9_31_stop a9_1_race_end))
     (<= a9_32_stop (+ a9_30_watch_for_a_piece 1))
     (<= a9_32_stop (+ a9_1_race_end 1))
     (or (= a9_32_stop (+ a9_30_watch_for_a_piece 1))
         (= a9_32_stop (+ a9_1_race_end 1)))
     (>= a9_33_watch_for_the_cut (+ a9_30_watch_for_a_piece 1))
     (<= a9_34_stop a9_33_watch_for_the_cut)
     (<= a9_34_stop a9_1_race_end)
     (or (= a9_34_stop a9_33_watch_for_the_cut) (= a9_34_stop a9_1_race_end))
     (>= a9_35_watch_for_a_piece (+ a9_33_watch_for_the_cut 1))
     (<= a9_36_stop a9_35_watch_for_a_piece)
     (<= a9_36_stop a9_1_race_end)
     (or (= a9_36_stop a9_35_watch_for_a_piece) (= a9_36_stop a9_1_race_end))
     (<= a9_37_stop (+ a9_35_watch_for_a_piece 1))
     (<= a9_37_stop (+ a9_1_race_end 1))
     (or (= a9_37_stop (+ a9_35_watch_for_a_piece 1))
         (= a9_37_stop (+ a9_1_race_end 1)))
     (>= a9_38_watch_for_the_cut (+ a9_35_watch_for_a_piece 1))
     (<= a9_39_stop a9_38_watch_for_the_cut)
     (<= a9_39_stop a9_1_race_end)
     (or (= a9_39_stop a9_38_watch_for_the_cut) (= a9_39_stop a9_1_race_end))
     (>= a9_40_watch_for_a_piece (+ a9_38_watch_for_the_cut 1))
     (<= a9_41_stop a9_40_watch_for_a_piece)
     (<= a9_41_stop a9_1_race_end)
     (or (= a9_41_stop a9_40_watch_for_a_piece) (= a9_41_stop a9_1_race_end))
     (<= a9_42_stop (+ a9_40_watch_for_a_piece 1))
     (<= a9_42_stop (+ a9_1_race_end 1))
     (or (= a9_42_stop (+ a9_40_watch_for_a_piece 1))
         (= a9_42_stop (+ a9_1_race_end 1)))
     (>= a9_43_watch_for_the_cut (+ a9_40_watch_for_a_piece 1))
     (<= a9_44_stop a9_43_watch_for_the_cut)
     (<= a9_44_stop a9_1_race_end)
     (or (= a9_44_stop a9_43_watch_for_the_cut) (= a9_44_stop a9_1_race_end))
     (>= a9_45_watch_for_a_piece (+ a9_43_watch_for_the_cut 1))
     (<= a9_46_stop a9_45_watch_for_a_piece)
     (<= a9_46_stop a9_1_race_end)
     (or (= a9_46_stop a9_45_watch_for_a_piece) (= a9_46_stop a9_1_race_end))
     (<= a9_47_stop (+ a9_45_watch_for_a_piece 1))
     (<= a9_47_stop (+ a9_1_race_end 1))
     (or (= a9_47_stop (+ a9_45_watch_for_a_piece 1))
         (= a9_47_stop (+ a9_1_race_end 1)))
     (>= a9_48_watch_for_the_cut (+ a9_45_watch_for_a_piece 1))
     (<= a9_49_stop a9_48_watch_for_the_cut)
     (<= a9_49_stop a9_1_race_end)
     (or (= a9_49_stop a9_48_watch_for_the_cut) (= a9_49_stop a9_1_race_end))
     (>= a9_50_watch_for_a_piece (+ a9_48_watch_for_the_cut 1))
     (<= a9_51_stop a9_50_watch_for_a_piece)
     (<= a9_51_stop a9_1_race_end)
     (or (= a9_51_stop a9_50_watch_for_a_piece) (= a9_51_stop a9_1_race_end))
     (<= a9_52_stop (+ a9_50_watch_for_a_piece 1))
     (<= a9_52_stop (+ a9_1_race_end 1))
     (or (= a9_52_stop (+ a9_50_watch_for_a_piece 1))
         (= a9_52_stop (+ a9_1_race_end 1)))
     (>= a9_53_watch_for_the_cut (+ a9_50_watch_for_a_piece 1))
     (<= a9_54_stop a9_53_watch_for_the_cut)
     (<= a9_54_stop a9_1_race_end)
     (or (= a9_54_stop a9_53_watch_for_the_cut) (= a9_54_stop a9_1_race_end))
     (>= a9_55_both_end a9_28_cut)
     (>= a9_55_both_end a9_53_watch_for_the_cut)
     (or (= a9_55_both_end a9_28_cut)
         (= a9_55_both_end a9_53_watch_for_the_cut))
     (>= a9_56_wait (+ 0 1))
     (= a9_1_race_end a9_56_wait)
     (> a9_55_both_end a9_1_race_end)))

; alternative 10 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a10_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a10_2_yarn_sleeve, a10_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a10_3_knit_sleeve, a10_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a10_4_cut, a10_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a10_5_knit_sleeve, a10_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a10_6_cut, a10_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a10_7_yarn_body, a10_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a10_8_knit_body, a10_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a10_9_cut, a10_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a10_10_yarn_collar, a10_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a10_11_knit_collar, a10_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a10_12_cut, a10_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a10_13_yarn_body, a10_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a10_14_knit_body, a10_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a10_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a10_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a10_16_watch_for_a_piece, a10_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a10_17_watch_for_the_cut, a10_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a10_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a10_18_watch_for_a_piece, a10_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a10_19_watch_for_the_cut, a10_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a10_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a10_20_watch_for_a_piece, a10_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a10_21_watch_for_the_cut, a10_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a10_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a10_22_watch_for_a_piece, a10_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a10_23_watch_for_the_cut, a10_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a10_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a10_24_watch_for_a_piece, a10_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a10_27_wait) (active until a10_28_stop), window 1..
;   the task ends at tick a10_1_race_end
(define-fun alt_10 () Bool
 (and (>= a10_2_yarn_sleeve (+ 0 10))
     (<= a10_2_yarn_sleeve (+ 0 10))
     (>= a10_3_knit_sleeve (+ a10_2_yarn_sleeve 30))
     (<= a10_3_knit_sleeve (+ a10_2_yarn_sleeve 30))
     (>= a10_4_cut (+ a10_3_knit_sleeve 5))
     (<= a10_4_cut (+ a10_3_knit_sleeve 5))
     (>= a10_5_knit_sleeve (+ a10_4_cut 30))
     (<= a10_5_knit_sleeve (+ a10_4_cut 30))
     (>= a10_6_cut (+ a10_5_knit_sleeve 5))
     (<= a10_6_cut (+ a10_5_knit_sleeve 5))
     (>= a10_7_yarn_body (+ a10_6_cut 10))
     (<= a10_7_yarn_body (+ a10_6_cut 10))
     (>= a10_8_knit_body (+ a10_7_yarn_body 50))
     (<= a10_8_knit_body (+ a10_7_yarn_body 50))
     (>= a10_9_cut (+ a10_8_knit_body 5))
     (<= a10_9_cut (+ a10_8_knit_body 5))
     (>= a10_10_yarn_collar (+ a10_9_cut 10))
     (<= a10_10_yarn_collar (+ a10_9_cut 10))
     (>= a10_11_knit_collar (+ a10_10_yarn_collar 20))
     (<= a10_11_knit_collar (+ a10_10_yarn_collar 20))
     (>= a10_12_cut (+ a10_11_knit_collar 5))
     (<= a10_12_cut (+ a10_11_knit_collar 5))
     (>= a10_13_yarn_body (+ a10_12_cut 10))
     (<= a10_13_yarn_body (+ a10_12_cut 10))
     (>= a10_14_knit_body (+ a10_13_yarn_body 50))
     (<= a10_14_knit_body (+ a10_13_yarn_body 50))
     (>= a10_15_cut (+ a10_14_knit_body 5))
     (<= a10_15_cut (+ a10_14_knit_body 5))
     (>= a10_16_watch_for_a_piece (+ 0 1))
     (>= a10_17_watch_for_the_cut (+ a10_16_watch_for_a_piece 1))
     (>= a10_18_watch_for_a_piece (+ a10_17_watch_for_the_cut 1))
     (>= a10_19_watch_for_the_cut (+ a10_18_watch_for_a_piece 1))
     (>= a10_20_watch_for_a_piece (+ a10_19_watch_for_the_cut 1))
     (>= a10_21_watch_for_the_cut (+ a10_20_watch_for_a_piece 1))
     (>= a10_22_watch_for_a_piece (+ a10_21_watch_for_the_cut 1))
     (>= a10_23_watch_for_the_cut (+ a10_22_watch_for_a_piece 1))
     (>= a10_24_watch_for_a_piece (+ a10_23_watch_for_the_cut 1))
     (>= a10_25_watch_for_the_cut (+ a10_24_watch_for_a_piece 1))
     (>= a10_26_both_end a10_15_cut)
     (>= a10_26_both_end a10_25_watch_for_the_cut)
     (or (= a10_26_both_end a10_15_cut)
         (= a10_26_both_end a10_25_watch_for_the_cut))
     (>= a10_27_wait (+ 0 1))
     (<= a10_28_stop a10_27_wait)
     (<= a10_28_stop a10_1_race_end)
     (or (= a10_28_stop a10_27_wait) (= a10_28_stop a10_1_race_end))
     (= a10_1_race_end a10_26_both_end)
     (>= a10_27_wait a10_1_race_end)))

; alternative 11 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a11_2_yarn_sleeve) (active until a11_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a11_2_yarn_sleeve, a11_4_knit_sleeve) (active until a11_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a11_4_knit_sleeve, a11_6_cut) (active until a11_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a11_6_cut, a11_8_knit_sleeve) (active until a11_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a11_8_knit_sleeve, a11_10_cut) (active until a11_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a11_10_cut, a11_12_yarn_body) (active until a11_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a11_12_yarn_body, a11_14_knit_body) (active until a11_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a11_14_knit_body, a11_16_cut) (active until a11_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a11_16_cut, a11_18_yarn_collar) (active until a11_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a11_18_yarn_collar, a11_20_knit_collar) (active until a11_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a11_20_knit_collar, a11_22_cut) (active until a11_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a11_22_cut, a11_24_yarn_body) (active until a11_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a11_24_yarn_body, a11_26_knit_body) (active until a11_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a11_26_knit_body, a11_28_cut) (active until a11_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a11_30_watch_for_a_piece) (active until a11_31_stop), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a11_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a11_30_watch_for_a_piece, a11_33_watch_for_the_cut) (active until a11_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a11_33_watch_for_the_cut, a11_35_watch_for_a_piece) (active until a11_36_stop), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a11_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a11_35_watch_for_a_piece, a11_38_watch_for_the_cut) (active until a11_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a11_38_watch_for_the_cut, a11_40_watch_for_a_piece) (active until a11_41_stop), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a11_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a11_40_watch_for_a_piece, a11_43_watch_for_the_cut) (active until a11_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a11_43_watch_for_the_cut, a11_45_watch_for_a_piece) (active until a11_46_stop), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a11_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a11_45_watch_for_a_piece, a11_48_watch_for_the_cut) (active until a11_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a11_48_watch_for_the_cut, a11_50_watch_for_a_piece) (active until a11_51_stop), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a11_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a11_50_watch_for_a_piece, a11_53_watch_for_the_cut) (active until a11_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a11_56_wait), window 1..
;   the task ends at tick a11_1_race_end
(define-fun alt_11 () Bool
 (and (>= a11_2_yarn_sleeve (+ 0 10))
     (<= a11_2_yarn_sleeve (+ 0 10))
     (<= a11_3_stop a11_2_yarn_sleeve)
     (<= a11_3_stop a11_1_race_end)
     (or (= a11_3_stop a11_2_yarn_sleeve) (= a11_3_stop a11_1_race_end))
     (>= a11_4_knit_sleeve (+ a11_2_yarn_sleeve 30))
     (<= a11_4_knit_sleeve (+ a11_2_yarn_sleeve 30))
     (<= a11_5_stop a11_4_knit_sleeve)
     (<= a11_5_stop a11_1_race_end)
     (or (= a11_5_stop a11_4_knit_sleeve) (= a11_5_stop a11_1_race_end))
     (>= a11_6_cut (+ a11_4_knit_sleeve 5))
     (<= a11_6_cut (+ a11_4_knit_sleeve 5))
     (<= a11_7_stop a11_6_cut)
     (<= a11_7_stop a11_1_race_end)
     (or (= a11_7_stop a11_6_cut) (= a11_7_stop a11_1_race_end))
     (>= a11_8_knit_sleeve (+ a11_6_cut 30))
     (<= a11_8_knit_sleeve (+ a11_6_cut 30))
     (<= a11_9_stop a11_8_knit_sleeve)
     (<= a11_9_stop a11_1_race_end)
     (or (= a11_9_stop a11_8_knit_sleeve) (= a11_9_stop a11_1_race_end))
     (>= a11_10_cut (+ a11_8_knit_sleeve 5))
     (<= a11_10_cut (+ a11_8_knit_sleeve 5))
     (<= a11_11_stop a11_10_cut)
     (<= a11_11_stop a11_1_race_end)
     (or (= a11_11_stop a11_10_cut) (= a11_11_stop a11_1_race_end))
     (>= a11_12_yarn_body (+ a11_10_cut 10))
     (<= a11_12_yarn_body (+ a11_10_cut 10))
     (<= a11_13_stop a11_12_yarn_body)
     (<= a11_13_stop a11_1_race_end)
     (or (= a11_13_stop a11_12_yarn_body) (= a11_13_stop a11_1_race_end))
     (>= a11_14_knit_body (+ a11_12_yarn_body 50))
     (<= a11_14_knit_body (+ a11_12_yarn_body 50))
     (<= a11_15_stop a11_14_knit_body)
     (<= a11_15_stop a11_1_race_end)
     (or (= a11_15_stop a11_14_knit_body) (= a11_15_stop a11_1_race_end))
     (>= a11_16_cut (+ a11_14_knit_body 5))
     (<= a11_16_cut (+ a11_14_knit_body 5))
     (<= a11_17_stop a11_16_cut)
     (<= a11_17_stop a11_1_race_end)
     (or (= a11_17_stop a11_16_cut) (= a11_17_stop a11_1_race_end))
     (>= a11_18_yarn_collar (+ a11_16_cut 10))
     (<= a11_18_yarn_collar (+ a11_16_cut 10))
     (<= a11_19_stop a11_18_yarn_collar)
     (<= a11_19_stop a11_1_race_end)
     (or (= a11_19_stop a11_18_yarn_collar) (= a11_19_stop a11_1_race_end))
     (>= a11_20_knit_collar (+ a11_18_yarn_collar 20))
     (<= a11_20_knit_collar (+ a11_18_yarn_collar 20))
     (<= a11_21_stop a11_20_knit_collar)
     (<= a11_21_stop a11_1_race_end)
     (or (= a11_21_stop a11_20_knit_collar) (= a11_21_stop a11_1_race_end))
     (>= a11_22_cut (+ a11_20_knit_collar 5))
     (<= a11_22_cut (+ a11_20_knit_collar 5))
     (<= a11_23_stop a11_22_cut)
     (<= a11_23_stop a11_1_race_end)
     (or (= a11_23_stop a11_22_cut) (= a11_23_stop a11_1_race_end))
     (>= a11_24_yarn_body (+ a11_22_cut 10))
     (<= a11_24_yarn_body (+ a11_22_cut 10))
     (<= a11_25_stop a11_24_yarn_body)
     (<= a11_25_stop a11_1_race_end)
     (or (= a11_25_stop a11_24_yarn_body) (= a11_25_stop a11_1_race_end))
     (>= a11_26_knit_body (+ a11_24_yarn_body 50))
     (<= a11_26_knit_body (+ a11_24_yarn_body 50))
     (<= a11_27_stop a11_26_knit_body)
     (<= a11_27_stop a11_1_race_end)
     (or (= a11_27_stop a11_26_knit_body) (= a11_27_stop a11_1_race_end))
     (>= a11_28_cut (+ a11_26_knit_body 5))
     (<= a11_28_cut (+ a11_26_knit_body 5))
     (<= a11_29_stop a11_28_cut)
     (<= a11_29_stop a11_1_race_end)
     (or (= a11_29_stop a11_28_cut) (= a11_29_stop a11_1_race_end))
     (>= a11_30_watch_for_a_piece (+ 0 1))
     (<= a11_31_stop a11_30_watch_for_a_piece)
     (<= a11_31_stop a11_1_race_end)
     (or (= a11_31_stop a11_30_watch_for_a_piece)
         (= a11_31_stop a11_1_race_end))
     (<= a11_32_stop (+ a11_30_watch_for_a_piece 1))
     (<= a11_32_stop (+ a11_1_race_end 1))
     (or (= a11_32_stop (+ a11_30_watch_for_a_piece 1))
         (= a11_32_stop (+ a11_1_race_end 1)))
     (>= a11_33_watch_for_the_cut (+ a11_30_watch_for_a_piece 1))
     (<= a11_34_stop a11_33_watch_for_the_cut)
     (<= a11_34_stop a11_1_race_end)
     (or (= a11_34_stop a11_33_watch_for_the_cut)
         (= a11_34_stop a11_1_race_end))
     (>= a11_35_watch_for_a_piece (+ a11_33_watch_for_the_cut 1))
     (<= a11_36_stop a11_35_watch_for_a_piece)
     (<= a11_36_stop a11_1_race_end)
     (or (= a11_36_stop a11_35_watch_for_a_piece)
         (= a11_36_stop a11_1_race_end))
     (<= a11_37_stop (+ a11_35_watch_for_a_piece 1))
     (<= a11_37_stop (+ a11_1_race_end 1))
     (or (= a11_37_stop (+ a11_35_watch_for_a_piece 1))
         (= a11_37_stop (+ a11_1_race_end 1)))
     (>= a11_38_watch_for_the_cut (+ a11_35_watch_for_a_piece 1))
     (<= a11_39_stop a11_38_watch_for_the_cut)
     (<= a11_39_stop a11_1_race_end)
     (or (= a11_39_stop a11_38_watch_for_the_cut)
         (= a11_39_stop a11_1_race_end))
     (>= a11_40_watch_for_a_piece (+ a11_38_watch_for_the_cut 1))
     (<= a11_41_stop a11_40_watch_for_a_piece)
     (<= a11_41_stop a11_1_race_end)
     (or (= a11_41_stop a11_40_watch_for_a_piece)
         (= a11_41_stop a11_1_race_end))
     (<= a11_42_stop (+ a11_40_watch_for_a_piece 1))
     (<= a11_42_stop (+ a11_1_race_end 1))
     (or (= a11_42_stop (+ a11_40_watch_for_a_piece 1))
         (= a11_42_stop (+ a11_1_race_end 1)))
     (>= a11_43_watch_for_the_cut (+ a11_40_watch_for_a_piece 1))
     (<= a11_44_stop a11_43_watch_for_the_cut)
     (<= a11_44_stop a11_1_race_end)
     (or (= a11_44_stop a11_43_watch_for_the_cut)
         (= a11_44_stop a11_1_race_end))
     (>= a11_45_watch_for_a_piece (+ a11_43_watch_for_the_cut 1))
     (<= a11_46_stop a11_45_watch_for_a_piece)
     (<= a11_46_stop a11_1_race_end)
     (or (= a11_46_stop a11_45_watch_for_a_piece)
         (= a11_46_stop a11_1_race_end))
     (<= a11_47_stop (+ a11_45_watch_for_a_piece 1))
     (<= a11_47_stop (+ a11_1_race_end 1))
     (or (= a11_47_stop (+ a11_45_watch_for_a_piece 1))
         (= a11_47_stop (+ a11_1_race_end 1)))
     (>= a11_48_watch_for_the_cut (+ a11_45_watch_for_a_piece 1))
     (<= a11_49_stop a11_48_watch_for_the_cut)
     (<= a11_49_stop a11_1_race_end)
     (or (= a11_49_stop a11_48_watch_for_the_cut)
         (= a11_49_stop a11_1_race_end))
     (>= a11_50_watch_for_a_piece (+ a11_48_watch_for_the_cut 1))
     (<= a11_51_stop a11_50_watch_for_a_piece)
     (<= a11_51_stop a11_1_race_end)
     (or (= a11_51_stop a11_50_watch_for_a_piece)
         (= a11_51_stop a11_1_race_end))
     (<= a11_52_stop (+ a11_50_watch_for_a_piece 1))
     (<= a11_52_stop (+ a11_1_race_end 1))
     (or (= a11_52_stop (+ a11_50_watch_for_a_piece 1))
         (= a11_52_stop (+ a11_1_race_end 1)))
     (>= a11_53_watch_for_the_cut (+ a11_50_watch_for_a_piece 1))
     (<= a11_54_stop a11_53_watch_for_the_cut)
     (<= a11_54_stop a11_1_race_end)
     (or (= a11_54_stop a11_53_watch_for_the_cut)
         (= a11_54_stop a11_1_race_end))
     (>= a11_55_both_end a11_28_cut)
     (>= a11_55_both_end a11_53_watch_for_the_cut)
     (or (= a11_55_both_end a11_28_cut)
         (= a11_55_both_end a11_53_watch_for_the_cut))
     (>= a11_56_wait (+ 0 1))
     (= a11_1_race_end a11_56_wait)
     (> a11_55_both_end a11_1_race_end)))

; alternative 12 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a12_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a12_2_yarn_sleeve, a12_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a12_3_knit_sleeve, a12_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a12_4_cut, a12_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a12_5_knit_sleeve, a12_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a12_6_cut, a12_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a12_7_yarn_body, a12_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a12_8_knit_body, a12_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a12_9_cut, a12_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a12_10_yarn_collar, a12_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a12_11_knit_collar, a12_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a12_12_cut, a12_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a12_13_yarn_body, a12_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a12_14_knit_body, a12_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a12_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a12_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a12_16_watch_for_a_piece, a12_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a12_17_watch_for_the_cut, a12_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a12_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a12_18_watch_for_a_piece, a12_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a12_19_watch_for_the_cut, a12_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a12_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a12_20_watch_for_a_piece, a12_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a12_21_watch_for_the_cut, a12_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a12_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a12_22_watch_for_a_piece, a12_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a12_23_watch_for_the_cut, a12_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a12_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a12_24_watch_for_a_piece, a12_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a12_27_wait) (active until a12_28_stop), window 1..
;   the task ends at tick a12_1_race_end
(define-fun alt_12 () Bool
 (and (>= a12_2_yarn_sleeve (+ 0 10))
     (<= a12_2_yarn_sleeve (+ 0 10))
     (>= a12_3_knit_sleeve (+ a12_2_yarn_sleeve 30))
     (<= a12_3_knit_sleeve (+ a12_2_yarn_sleeve 30))
     (>= a12_4_cut (+ a12_3_knit_sleeve 5))
     (<= a12_4_cut (+ a12_3_knit_sleeve 5))
     (>= a12_5_knit_sleeve (+ a12_4_cut 30))
     (<= a12_5_knit_sleeve (+ a12_4_cut 30))
     (>= a12_6_cut (+ a12_5_knit_sleeve 5))
     (<= a12_6_cut (+ a12_5_knit_sleeve 5))
     (>= a12_7_yarn_body (+ a12_6_cut 10))
     (<= a12_7_yarn_body (+ a12_6_cut 10))
     (>= a12_8_knit_body (+ a12_7_yarn_body 50))
     (<= a12_8_knit_body (+ a12_7_yarn_body 50))
     (>= a12_9_cut (+ a12_8_knit_body 5))
     (<= a12_9_cut (+ a12_8_knit_body 5))
     (>= a12_10_yarn_collar (+ a12_9_cut 10))
     (<= a12_10_yarn_collar (+ a12_9_cut 10))
     (>= a12_11_knit_collar (+ a12_10_yarn_collar 20))
     (<= a12_11_knit_collar (+ a12_10_yarn_collar 20))
     (>= a12_12_cut (+ a12_11_knit_collar 5))
     (<= a12_12_cut (+ a12_11_knit_collar 5))
     (>= a12_13_yarn_body (+ a12_12_cut 10))
     (<= a12_13_yarn_body (+ a12_12_cut 10))
     (>= a12_14_knit_body (+ a12_13_yarn_body 50))
     (<= a12_14_knit_body (+ a12_13_yarn_body 50))
     (>= a12_15_cut (+ a12_14_knit_body 5))
     (<= a12_15_cut (+ a12_14_knit_body 5))
     (>= a12_16_watch_for_a_piece (+ 0 1))
     (>= a12_17_watch_for_the_cut (+ a12_16_watch_for_a_piece 1))
     (>= a12_18_watch_for_a_piece (+ a12_17_watch_for_the_cut 1))
     (>= a12_19_watch_for_the_cut (+ a12_18_watch_for_a_piece 1))
     (>= a12_20_watch_for_a_piece (+ a12_19_watch_for_the_cut 1))
     (>= a12_21_watch_for_the_cut (+ a12_20_watch_for_a_piece 1))
     (>= a12_22_watch_for_a_piece (+ a12_21_watch_for_the_cut 1))
     (>= a12_23_watch_for_the_cut (+ a12_22_watch_for_a_piece 1))
     (>= a12_24_watch_for_a_piece (+ a12_23_watch_for_the_cut 1))
     (>= a12_25_watch_for_the_cut (+ a12_24_watch_for_a_piece 1))
     (>= a12_26_both_end a12_15_cut)
     (>= a12_26_both_end a12_25_watch_for_the_cut)
     (or (= a12_26_both_end a12_15_cut)
         (= a12_26_both_end a12_25_watch_for_the_cut))
     (>= a12_27_wait (+ 0 1))
     (<= a12_28_stop a12_27_wait)
     (<= a12_28_stop a12_1_race_end)
     (or (= a12_28_stop a12_27_wait) (= a12_28_stop a12_1_race_end))
     (= a12_1_race_end a12_26_both_end)
     (>= a12_27_wait a12_1_race_end)))

; alternative 13 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a13_2_yarn_sleeve) (active until a13_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a13_2_yarn_sleeve, a13_4_knit_sleeve) (active until a13_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a13_4_knit_sleeve, a13_6_cut) (active until a13_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a13_6_cut, a13_8_knit_sleeve) (active until a13_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a13_8_knit_sleeve, a13_10_cut) (active until a13_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a13_10_cut, a13_12_yarn_body) (active until a13_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a13_12_yarn_body, a13_14_knit_body) (active until a13_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a13_14_knit_body, a13_16_cut) (active until a13_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a13_16_cut, a13_18_yarn_collar) (active until a13_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a13_18_yarn_collar, a13_20_knit_collar) (active until a13_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a13_20_knit_collar, a13_22_cut) (active until a13_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a13_22_cut, a13_24_yarn_body) (active until a13_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a13_24_yarn_body, a13_26_knit_body) (active until a13_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a13_26_knit_body, a13_28_cut) (active until a13_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a13_30_watch_for_a_piece) (active until a13_31_stop), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a13_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a13_30_watch_for_a_piece, a13_33_watch_for_the_cut) (active until a13_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a13_33_watch_for_the_cut, a13_35_watch_for_a_piece) (active until a13_36_stop), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a13_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a13_35_watch_for_a_piece, a13_38_watch_for_the_cut) (active until a13_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a13_38_watch_for_the_cut, a13_40_watch_for_a_piece) (active until a13_41_stop), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a13_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a13_40_watch_for_a_piece, a13_43_watch_for_the_cut) (active until a13_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a13_43_watch_for_the_cut, a13_45_watch_for_a_piece) (active until a13_46_stop), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a13_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a13_45_watch_for_a_piece, a13_48_watch_for_the_cut) (active until a13_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a13_48_watch_for_the_cut, a13_50_watch_for_a_piece) (active until a13_51_stop), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a13_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a13_50_watch_for_a_piece, a13_53_watch_for_the_cut) (active until a13_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a13_56_wait), window 1..
;   the task ends at tick a13_1_race_end
(define-fun alt_13 () Bool
 (and (>= a13_2_yarn_sleeve (+ 0 10))
     (<= a13_2_yarn_sleeve (+ 0 10))
     (<= a13_3_stop a13_2_yarn_sleeve)
     (<= a13_3_stop a13_1_race_end)
     (or (= a13_3_stop a13_2_yarn_sleeve) (= a13_3_stop a13_1_race_end))
     (>= a13_4_knit_sleeve (+ a13_2_yarn_sleeve 30))
     (<= a13_4_knit_sleeve (+ a13_2_yarn_sleeve 30))
     (<= a13_5_stop a13_4_knit_sleeve)
     (<= a13_5_stop a13_1_race_end)
     (or (= a13_5_stop a13_4_knit_sleeve) (= a13_5_stop a13_1_race_end))
     (>= a13_6_cut (+ a13_4_knit_sleeve 5))
     (<= a13_6_cut (+ a13_4_knit_sleeve 5))
     (<= a13_7_stop a13_6_cut)
     (<= a13_7_stop a13_1_race_end)
     (or (= a13_7_stop a13_6_cut) (= a13_7_stop a13_1_race_end))
     (>= a13_8_knit_sleeve (+ a13_6_cut 30))
     (<= a13_8_knit_sleeve (+ a13_6_cut 30))
     (<= a13_9_stop a13_8_knit_sleeve)
     (<= a13_9_stop a13_1_race_end)
     (or (= a13_9_stop a13_8_knit_sleeve) (= a13_9_stop a13_1_race_end))
     (>= a13_10_cut (+ a13_8_knit_sleeve 5))
     (<= a13_10_cut (+ a13_8_knit_sleeve 5))
     (<= a13_11_stop a13_10_cut)
     (<= a13_11_stop a13_1_race_end)
     (or (= a13_11_stop a13_10_cut) (= a13_11_stop a13_1_race_end))
     (>= a13_12_yarn_body (+ a13_10_cut 10))
     (<= a13_12_yarn_body (+ a13_10_cut 10))
     (<= a13_13_stop a13_12_yarn_body)
     (<= a13_13_stop a13_1_race_end)
     (or (= a13_13_stop a13_12_yarn_body) (= a13_13_stop a13_1_race_end))
     (>= a13_14_knit_body (+ a13_12_yarn_body 50))
     (<= a13_14_knit_body (+ a13_12_yarn_body 50))
     (<= a13_15_stop a13_14_knit_body)
     (<= a13_15_stop a13_1_race_end)
     (or (= a13_15_stop a13_14_knit_body) (= a13_15_stop a13_1_race_end))
     (>= a13_16_cut (+ a13_14_knit_body 5))
     (<= a13_16_cut (+ a13_14_knit_body 5))
     (<= a13_17_stop a13_16_cut)
     (<= a13_17_stop a13_1_race_end)
     (or (= a13_17_stop a13_16_cut) (= a13_17_stop a13_1_race_end))
     (>= a13_18_yarn_collar (+ a13_16_cut 10))
     (<= a13_18_yarn_collar (+ a13_16_cut 10))
     (<= a13_19_stop a13_18_yarn_collar)
     (<= a13_19_stop a13_1_race_end)
     (or (= a13_19_stop a13_18_yarn_collar) (= a13_19_stop a13_1_race_end))
     (>= a13_20_knit_collar (+ a13_18_yarn_collar 20))
     (<= a13_20_knit_collar (+ a13_18_yarn_collar 20))
     (<= a13_21_stop a13_20_knit_collar)
     (<= a13_21_stop a13_1_race_end)
     (or (= a13_21_stop a13_20_knit_collar) (= a13_21_stop a13_1_race_end))
     (>= a13_22_cut (+ a13_20_knit_collar 5))
     (<= a13_22_cut (+ a13_20_knit_collar 5))
     (<= a13_23_stop a13_22_cut)
     (<= a13_23_stop a13_1_race_end)
     (or (= a13_23_stop a13_22_cut) (= a13_23_stop a13_1_race_end))
     (>= a13_24_yarn_body (+ a13_22_cut 10))
     (<= a13_24_yarn_body (+ a13_22_cut 10))
     (<= a13_25_stop a13_24_yarn_body)
     (<= a13_25_stop a13_1_race_end)
     (or (= a13_25_stop a13_24_yarn_body) (= a13_25_stop a13_1_race_end))
     (>= a13_26_knit_body (+ a13_24_yarn_body 50))
     (<= a13_26_knit_body (+ a13_24_yarn_body 50))
     (<= a13_27_stop a13_26_knit_body)
     (<= a13_27_stop a13_1_race_end)
     (or (= a13_27_stop a13_26_knit_body) (= a13_27_stop a13_1_race_end))
     (>= a13_28_cut (+ a13_26_knit_body 5))
     (<= a13_28_cut (+ a13_26_knit_body 5))
     (<= a13_29_stop a13_28_cut)
     (<= a13_29_stop a13_1_race_end)
     (or (= a13_29_stop a13_28_cut) (= a13_29_stop a13_1_race_end))
     (>= a13_30_watch_for_a_piece (+ 0 1))
     (<= a13_31_stop a13_30_watch_for_a_piece)
     (<= a13_31_stop a13_1_race_end)
     (or (= a13_31_stop a13_30_watch_for_a_piece)
         (= a13_31_stop a13_1_race_end))
     (<= a13_32_stop (+ a13_30_watch_for_a_piece 1))
     (<= a13_32_stop (+ a13_1_race_end 1))
     (or (= a13_32_stop (+ a13_30_watch_for_a_piece 1))
         (= a13_32_stop (+ a13_1_race_end 1)))
     (>= a13_33_watch_for_the_cut (+ a13_30_watch_for_a_piece 1))
     (<= a13_34_stop a13_33_watch_for_the_cut)
     (<= a13_34_stop a13_1_race_end)
     (or (= a13_34_stop a13_33_watch_for_the_cut)
         (= a13_34_stop a13_1_race_end))
     (>= a13_35_watch_for_a_piece (+ a13_33_watch_for_the_cut 1))
     (<= a13_36_stop a13_35_watch_for_a_piece)
     (<= a13_36_stop a13_1_race_end)
     (or (= a13_36_stop a13_35_watch_for_a_piece)
         (= a13_36_stop a13_1_race_end))
     (<= a13_37_stop (+ a13_35_watch_for_a_piece 1))
     (<= a13_37_stop (+ a13_1_race_end 1))
     (or (= a13_37_stop (+ a13_35_watch_for_a_piece 1))
         (= a13_37_stop (+ a13_1_race_end 1)))
     (>= a13_38_watch_for_the_cut (+ a13_35_watch_for_a_piece 1))
     (<= a13_39_stop a13_38_watch_for_the_cut)
     (<= a13_39_stop a13_1_race_end)
     (or (= a13_39_stop a13_38_watch_for_the_cut)
         (= a13_39_stop a13_1_race_end))
     (>= a13_40_watch_for_a_piece (+ a13_38_watch_for_the_cut 1))
     (<= a13_41_stop a13_40_watch_for_a_piece)
     (<= a13_41_stop a13_1_race_end)
     (or (= a13_41_stop a13_40_watch_for_a_piece)
         (= a13_41_stop a13_1_race_end))
     (<= a13_42_stop (+ a13_40_watch_for_a_piece 1))
     (<= a13_42_stop (+ a13_1_race_end 1))
     (or (= a13_42_stop (+ a13_40_watch_for_a_piece 1))
         (= a13_42_stop (+ a13_1_race_end 1)))
     (>= a13_43_watch_for_the_cut (+ a13_40_watch_for_a_piece 1))
     (<= a13_44_stop a13_43_watch_for_the_cut)
     (<= a13_44_stop a13_1_race_end)
     (or (= a13_44_stop a13_43_watch_for_the_cut)
         (= a13_44_stop a13_1_race_end))
     (>= a13_45_watch_for_a_piece (+ a13_43_watch_for_the_cut 1))
     (<= a13_46_stop a13_45_watch_for_a_piece)
     (<= a13_46_stop a13_1_race_end)
     (or (= a13_46_stop a13_45_watch_for_a_piece)
         (= a13_46_stop a13_1_race_end))
     (<= a13_47_stop (+ a13_45_watch_for_a_piece 1))
     (<= a13_47_stop (+ a13_1_race_end 1))
     (or (= a13_47_stop (+ a13_45_watch_for_a_piece 1))
         (= a13_47_stop (+ a13_1_race_end 1)))
     (>= a13_48_watch_for_the_cut (+ a13_45_watch_for_a_piece 1))
     (<= a13_49_stop a13_48_watch_for_the_cut)
     (<= a13_49_stop a13_1_race_end)
     (or (= a13_49_stop a13_48_watch_for_the_cut)
         (= a13_49_stop a13_1_race_end))
     (>= a13_50_watch_for_a_piece (+ a13_48_watch_for_the_cut 1))
     (<= a13_51_stop a13_50_watch_for_a_piece)
     (<= a13_51_stop a13_1_race_end)
     (or (= a13_51_stop a13_50_watch_for_a_piece)
         (= a13_51_stop a13_1_race_end))
     (<= a13_52_stop (+ a13_50_watch_for_a_piece 1))
     (<= a13_52_stop (+ a13_1_race_end 1))
     (or (= a13_52_stop (+ a13_50_watch_for_a_piece 1))
         (= a13_52_stop (+ a13_1_race_end 1)))
     (>= a13_53_watch_for_the_cut (+ a13_50_watch_for_a_piece 1))
     (<= a13_54_stop a13_53_watch_for_the_cut)
     (<= a13_54_stop a13_1_race_end)
     (or (= a13_54_stop a13_53_watch_for_the_cut)
         (= a13_54_stop a13_1_race_end))
     (>= a13_55_both_end a13_28_cut)
     (>= a13_55_both_end a13_53_watch_for_the_cut)
     (or (= a13_55_both_end a13_28_cut)
         (= a13_55_both_end a13_53_watch_for_the_cut))
     (>= a13_56_wait (+ 0 1))
     (= a13_1_race_end a13_56_wait)
     (> a13_55_both_end a13_1_race_end)))

; alternative 14 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a14_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a14_2_yarn_sleeve, a14_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a14_3_knit_sleeve, a14_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a14_4_cut, a14_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a14_5_knit_sleeve, a14_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a14_6_cut, a14_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a14_7_yarn_body, a14_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a14_8_knit_body, a14_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a14_9_cut, a14_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a14_10_yarn_collar, a14_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a14_11_knit_collar, a14_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a14_12_cut, a14_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a14_13_yarn_body, a14_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a14_14_knit_body, a14_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a14_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a14_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a14_16_watch_for_a_piece, a14_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a14_17_watch_for_the_cut, a14_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a14_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a14_18_watch_for_a_piece, a14_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a14_19_watch_for_the_cut, a14_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a14_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a14_20_watch_for_a_piece, a14_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a14_21_watch_for_the_cut, a14_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a14_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a14_22_watch_for_a_piece, a14_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a14_23_watch_for_the_cut, a14_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a14_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a14_24_watch_for_a_piece, a14_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a14_27_wait) (active until a14_28_stop), window 1..
;   the task ends at tick a14_1_race_end
(define-fun alt_14 () Bool
 (and (>= a14_2_yarn_sleeve (+ 0 10))
     (<= a14_2_yarn_sleeve (+ 0 10))
     (>= a14_3_knit_sleeve (+ a14_2_yarn_sleeve 30))
     (<= a14_3_knit_sleeve (+ a14_2_yarn_sleeve 30))
     (>= a14_4_cut (+ a14_3_knit_sleeve 5))
     (<= a14_4_cut (+ a14_3_knit_sleeve 5))
     (>= a14_5_knit_sleeve (+ a14_4_cut 30))
     (<= a14_5_knit_sleeve (+ a14_4_cut 30))
     (>= a14_6_cut (+ a14_5_knit_sleeve 5))
     (<= a14_6_cut (+ a14_5_knit_sleeve 5))
     (>= a14_7_yarn_body (+ a14_6_cut 10))
     (<= a14_7_yarn_body (+ a14_6_cut 10))
     (>= a14_8_knit_body (+ a14_7_yarn_body 50))
     (<= a14_8_knit_body (+ a14_7_yarn_body 50))
     (>= a14_9_cut (+ a14_8_knit_body 5))
     (<= a14_9_cut (+ a14_8_knit_body 5))
     (>= a14_10_yarn_collar (+ a14_9_cut 10))
     (<= a14_10_yarn_collar (+ a14_9_cut 10))
     (>= a14_11_knit_collar (+ a14_10_yarn_collar 20))
     (<= a14_11_knit_collar (+ a14_10_yarn_collar 20))
     (>= a14_12_cut (+ a14_11_knit_collar 5))
     (<= a14_12_cut (+ a14_11_knit_collar 5))
     (>= a14_13_yarn_body (+ a14_12_cut 10))
     (<= a14_13_yarn_body (+ a14_12_cut 10))
     (>= a14_14_knit_body (+ a14_13_yarn_body 50))
     (<= a14_14_knit_body (+ a14_13_yarn_body 50))
     (>= a14_15_cut (+ a14_14_knit_body 5))
     (<= a14_15_cut (+ a14_14_knit_body 5))
     (>= a14_16_watch_for_a_piece (+ 0 1))
     (>= a14_17_watch_for_the_cut (+ a14_16_watch_for_a_piece 1))
     (>= a14_18_watch_for_a_piece (+ a14_17_watch_for_the_cut 1))
     (>= a14_19_watch_for_the_cut (+ a14_18_watch_for_a_piece 1))
     (>= a14_20_watch_for_a_piece (+ a14_19_watch_for_the_cut 1))
     (>= a14_21_watch_for_the_cut (+ a14_20_watch_for_a_piece 1))
     (>= a14_22_watch_for_a_piece (+ a14_21_watch_for_the_cut 1))
     (>= a14_23_watch_for_the_cut (+ a14_22_watch_for_a_piece 1))
     (>= a14_24_watch_for_a_piece (+ a14_23_watch_for_the_cut 1))
     (>= a14_25_watch_for_the_cut (+ a14_24_watch_for_a_piece 1))
     (>= a14_26_both_end a14_15_cut)
     (>= a14_26_both_end a14_25_watch_for_the_cut)
     (or (= a14_26_both_end a14_15_cut)
         (= a14_26_both_end a14_25_watch_for_the_cut))
     (>= a14_27_wait (+ 0 1))
     (<= a14_28_stop a14_27_wait)
     (<= a14_28_stop a14_1_race_end)
     (or (= a14_28_stop a14_27_wait) (= a14_28_stop a14_1_race_end))
     (= a14_1_race_end a14_26_both_end)
     (>= a14_27_wait a14_1_race_end)))

; alternative 15 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a15_2_yarn_sleeve) (active until a15_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a15_2_yarn_sleeve, a15_4_knit_sleeve) (active until a15_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a15_4_knit_sleeve, a15_6_cut) (active until a15_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a15_6_cut, a15_8_knit_sleeve) (active until a15_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a15_8_knit_sleeve, a15_10_cut) (active until a15_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a15_10_cut, a15_12_yarn_body) (active until a15_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a15_12_yarn_body, a15_14_knit_body) (active until a15_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a15_14_knit_body, a15_16_cut) (active until a15_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a15_16_cut, a15_18_yarn_collar) (active until a15_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a15_18_yarn_collar, a15_20_knit_collar) (active until a15_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a15_20_knit_collar, a15_22_cut) (active until a15_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a15_22_cut, a15_24_yarn_body) (active until a15_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a15_24_yarn_body, a15_26_knit_body) (active until a15_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a15_26_knit_body, a15_28_cut) (active until a15_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a15_30_watch_for_a_piece) (active until a15_31_stop), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a15_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a15_30_watch_for_a_piece, a15_33_watch_for_the_cut) (active until a15_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a15_33_watch_for_the_cut, a15_35_watch_for_a_piece) (active until a15_36_stop), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a15_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a15_35_watch_for_a_piece, a15_38_watch_for_the_cut) (active until a15_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a15_38_watch_for_the_cut, a15_40_watch_for_a_piece) (active until a15_41_stop), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a15_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a15_40_watch_for_a_piece, a15_43_watch_for_the_cut) (active until a15_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a15_43_watch_for_the_cut, a15_45_watch_for_a_piece) (active until a15_46_stop), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a15_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a15_45_watch_for_a_piece, a15_48_watch_for_the_cut) (active until a15_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a15_48_watch_for_the_cut, a15_50_watch_for_a_piece) (active until a15_51_stop), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a15_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a15_50_watch_for_a_piece, a15_53_watch_for_the_cut) (active until a15_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a15_56_wait), window 1..
;   the task ends at tick a15_1_race_end
(define-fun alt_15 () Bool
 (and (>= a15_2_yarn_sleeve (+ 0 10))
     (<= a15_2_yarn_sleeve (+ 0 10))
     (<= a15_3_stop a15_2_yarn_sleeve)
     (<= a15_3_stop a15_1_race_end)
     (or (= a15_3_stop a15_2_yarn_sleeve) (= a15_3_stop a15_1_race_end))
     (>= a15_4_knit_sleeve (+ a15_2_yarn_sleeve 30))
     (<= a15_4_knit_sleeve (+ a15_2_yarn_sleeve 30))
     (<= a15_5_stop a15_4_knit_sleeve)
     (<= a15_5_stop a15_1_race_end)
     (or (= a15_5_stop a15_4_knit_sleeve) (= a15_5_stop a15_1_race_end))
     (>= a15_6_cut (+ a15_4_knit_sleeve 5))
     (<= a15_6_cut (+ a15_4_knit_sleeve 5))
     (<= a15_7_stop a15_6_cut)
     (<= a15_7_stop a15_1_race_end)
     (or (= a15_7_stop a15_6_cut) (= a15_7_stop a15_1_race_end))
     (>= a15_8_knit_sleeve (+ a15_6_cut 30))
     (<= a15_8_knit_sleeve (+ a15_6_cut 30))
     (<= a15_9_stop a15_8_knit_sleeve)
     (<= a15_9_stop a15_1_race_end)
     (or (= a15_9_stop a15_8_knit_sleeve) (= a15_9_stop a15_1_race_end))
     (>= a15_10_cut (+ a15_8_knit_sleeve 5))
     (<= a15_10_cut (+ a15_8_knit_sleeve 5))
     (<= a15_11_stop a15_10_cut)
     (<= a15_11_stop a15_1_race_end)
     (or (= a15_11_stop a15_10_cut) (= a15_11_stop a15_1_race_end))
     (>= a15_12_yarn_body (+ a15_10_cut 10))
     (<= a15_12_yarn_body (+ a15_10_cut 10))
     (<= a15_13_stop a15_12_yarn_body)
     (<= a15_13_stop a15_1_race_end)
     (or (= a15_13_stop a15_12_yarn_body) (= a15_13_stop a15_1_race_end))
     (>= a15_14_knit_body (+ a15_12_yarn_body 50))
     (<= a15_14_knit_body (+ a15_12_yarn_body 50))
     (<= a15_15_stop a15_14_knit_body)
     (<= a15_15_stop a15_1_race_end)
     (or (= a15_15_stop a15_14_knit_body) (= a15_15_stop a15_1_race_end))
     (>= a15_16_cut (+ a15_14_knit_body 5))
     (<= a15_16_cut (+ a15_14_knit_body 5))
     (<= a15_17_stop a15_16_cut)
     (<= a15_17_stop a15_1_race_end)
     (or (= a15_17_stop a15_16_cut) (= a15_17_stop a15_1_race_end))
     (>= a15_18_yarn_collar (+ a15_16_cut 10))
     (<= a15_18_yarn_collar (+ a15_16_cut 10))
     (<= a15_19_stop a15_18_yarn_collar)
     (<= a15_19_stop a15_1_race_end)
     (or (= a15_19_stop a15_18_yarn_collar) (= a15_19_stop a15_1_race_end))
     (>= a15_20_knit_collar (+ a15_18_yarn_collar 20))
     (<= a15_20_knit_collar (+ a15_18_yarn_collar 20))
     (<= a15_21_stop a15_20_knit_collar)
     (<= a15_21_stop a15_1_race_end)
     (or (= a15_21_stop a15_20_knit_collar) (= a15_21_stop a15_1_race_end))
     (>= a15_22_cut (+ a15_20_knit_collar 5))
     (<= a15_22_cut (+ a15_20_knit_collar 5))
     (<= a15_23_stop a15_22_cut)
     (<= a15_23_stop a15_1_race_end)
     (or (= a15_23_stop a15_22_cut) (= a15_23_stop a15_1_race_end))
     (>= a15_24_yarn_body (+ a15_22_cut 10))
     (<= a15_24_yarn_body (+ a15_22_cut 10))
     (<= a15_25_stop a15_24_yarn_body)
     (<= a15_25_stop a15_1_race_end)
     (or (= a15_25_stop a15_24_yarn_body) (= a15_25_stop a15_1_race_end))
     (>= a15_26_knit_body (+ a15_24_yarn_body 50))
     (<= a15_26_knit_body (+ a15_24_yarn_body 50))
     (<= a15_27_stop a15_26_knit_body)
     (<= a15_27_stop a15_1_race_end)
     (or (= a15_27_stop a15_26_knit_body) (= a15_27_stop a15_1_race_end))
     (>= a15_28_cut (+ a15_26_knit_body 5))
     (<= a15_28_cut (+ a15_26_knit_body 5))
     (<= a15_29_stop a15_28_cut)
     (<= a15_29_stop a15_1_race_end)
     (or (= a15_29_stop a15_28_cut) (= a15_29_stop a15_1_race_end))
     (>= a15_30_watch_for_a_piece (+ 0 1))
     (<= a15_31_stop a15_30_watch_for_a_piece)
     (<= a15_31_stop a15_1_race_end)
     (or (= a15_31_stop a15_30_watch_for_a_piece)
         (= a15_31_stop a15_1_race_end))
     (<= a15_32_stop (+ a15_30_watch_for_a_piece 1))
     (<= a15_32_stop (+ a15_1_race_end 1))
     (or (= a15_32_stop (+ a15_30_watch_for_a_piece 1))
         (= a15_32_stop (+ a15_1_race_end 1)))
     (>= a15_33_watch_for_the_cut (+ a15_30_watch_for_a_piece 1))
     (<= a15_34_stop a15_33_watch_for_the_cut)
     (<= a15_34_stop a15_1_race_end)
     (or (= a15_34_stop a15_33_watch_for_the_cut)
         (= a15_34_stop a15_1_race_end))
     (>= a15_35_watch_for_a_piece (+ a15_33_watch_for_the_cut 1))
     (<= a15_36_stop a15_35_watch_for_a_piece)
     (<= a15_36_stop a15_1_race_end)
     (or (= a15_36_stop a15_35_watch_for_a_piece)
         (= a15_36_stop a15_1_race_end))
     (<= a15_37_stop (+ a15_35_watch_for_a_piece 1))
     (<= a15_37_stop (+ a15_1_race_end 1))
     (or (= a15_37_stop (+ a15_35_watch_for_a_piece 1))
         (= a15_37_stop (+ a15_1_race_end 1)))
     (>= a15_38_watch_for_the_cut (+ a15_35_watch_for_a_piece 1))
     (<= a15_39_stop a15_38_watch_for_the_cut)
     (<= a15_39_stop a15_1_race_end)
     (or (= a15_39_stop a15_38_watch_for_the_cut)
         (= a15_39_stop a15_1_race_end))
     (>= a15_40_watch_for_a_piece (+ a15_38_watch_for_the_cut 1))
     (<= a15_41_stop a15_40_watch_for_a_piece)
     (<= a15_41_stop a15_1_race_end)
     (or (= a15_41_stop a15_40_watch_for_a_piece)
         (= a15_41_stop a15_1_race_end))
     (<= a15_42_stop (+ a15_40_watch_for_a_piece 1))
     (<= a15_42_stop (+ a15_1_race_end 1))
     (or (= a15_42_stop (+ a15_40_watch_for_a_piece 1))
         (= a15_42_stop (+ a15_1_race_end 1)))
     (>= a15_43_watch_for_the_cut (+ a15_40_watch_for_a_piece 1))
     (<= a15_44_stop a15_43_watch_for_the_cut)
     (<= a15_44_stop a15_1_race_end)
     (or (= a15_44_stop a15_43_watch_for_the_cut)
         (= a15_44_stop a15_1_race_end))
     (>= a15_45_watch_for_a_piece (+ a15_43_watch_for_the_cut 1))
     (<= a15_46_stop a15_45_watch_for_a_piece)
     (<= a15_46_stop a15_1_race_end)
     (or (= a15_46_stop a15_45_watch_for_a_piece)
         (= a15_46_stop a15_1_race_end))
     (<= a15_47_stop (+ a15_45_watch_for_a_piece 1))
     (<= a15_47_stop (+ a15_1_race_end 1))
     (or (= a15_47_stop (+ a15_45_watch_for_a_piece 1))
         (= a15_47_stop (+ a15_1_race_end 1)))
     (>= a15_48_watch_for_the_cut (+ a15_45_watch_for_a_piece 1))
     (<= a15_49_stop a15_48_watch_for_the_cut)
     (<= a15_49_stop a15_1_race_end)
     (or (= a15_49_stop a15_48_watch_for_the_cut)
         (= a15_49_stop a15_1_race_end))
     (>= a15_50_watch_for_a_piece (+ a15_48_watch_for_the_cut 1))
     (<= a15_51_stop a15_50_watch_for_a_piece)
     (<= a15_51_stop a15_1_race_end)
     (or (= a15_51_stop a15_50_watch_for_a_piece)
         (= a15_51_stop a15_1_race_end))
     (<= a15_52_stop (+ a15_50_watch_for_a_piece 1))
     (<= a15_52_stop (+ a15_1_race_end 1))
     (or (= a15_52_stop (+ a15_50_watch_for_a_piece 1))
         (= a15_52_stop (+ a15_1_race_end 1)))
     (>= a15_53_watch_for_the_cut (+ a15_50_watch_for_a_piece 1))
     (<= a15_54_stop a15_53_watch_for_the_cut)
     (<= a15_54_stop a15_1_race_end)
     (or (= a15_54_stop a15_53_watch_for_the_cut)
         (= a15_54_stop a15_1_race_end))
     (>= a15_55_both_end a15_28_cut)
     (>= a15_55_both_end a15_53_watch_for_the_cut)
     (or (= a15_55_both_end a15_28_cut)
         (= a15_55_both_end a15_53_watch_for_the_cut))
     (>= a15_56_wait (+ 0 1))
     (= a15_1_race_end a15_56_wait)
     (> a15_55_both_end a15_1_race_end)))

; alternative 16 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a16_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a16_2_yarn_sleeve, a16_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a16_3_knit_sleeve, a16_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a16_4_cut, a16_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a16_5_knit_sleeve, a16_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a16_6_cut, a16_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a16_7_yarn_body, a16_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a16_8_knit_body, a16_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a16_9_cut, a16_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a16_10_yarn_collar, a16_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a16_11_knit_collar, a16_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a16_12_cut, a16_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a16_13_yarn_body, a16_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a16_14_knit_body, a16_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a16_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a16_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a16_16_watch_for_a_piece, a16_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a16_17_watch_for_the_cut, a16_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a16_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a16_18_watch_for_a_piece, a16_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a16_19_watch_for_the_cut, a16_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a16_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a16_20_watch_for_a_piece, a16_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a16_21_watch_for_the_cut, a16_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a16_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a16_22_watch_for_a_piece, a16_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a16_23_watch_for_the_cut, a16_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a16_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a16_24_watch_for_a_piece, a16_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a16_27_wait) (active until a16_28_stop), window 1..
;   the task ends at tick a16_1_race_end
(define-fun alt_16 () Bool
 (and (>= a16_2_yarn_sleeve (+ 0 10))
     (<= a16_2_yarn_sleeve (+ 0 10))
     (>= a16_3_knit_sleeve (+ a16_2_yarn_sleeve 30))
     (<= a16_3_knit_sleeve (+ a16_2_yarn_sleeve 30))
     (>= a16_4_cut (+ a16_3_knit_sleeve 5))
     (<= a16_4_cut (+ a16_3_knit_sleeve 5))
     (>= a16_5_knit_sleeve (+ a16_4_cut 30))
     (<= a16_5_knit_sleeve (+ a16_4_cut 30))
     (>= a16_6_cut (+ a16_5_knit_sleeve 5))
     (<= a16_6_cut (+ a16_5_knit_sleeve 5))
     (>= a16_7_yarn_body (+ a16_6_cut 10))
     (<= a16_7_yarn_body (+ a16_6_cut 10))
     (>= a16_8_knit_body (+ a16_7_yarn_body 50))
     (<= a16_8_knit_body (+ a16_7_yarn_body 50))
     (>= a16_9_cut (+ a16_8_knit_body 5))
     (<= a16_9_cut (+ a16_8_knit_body 5))
     (>= a16_10_yarn_collar (+ a16_9_cut 10))
     (<= a16_10_yarn_collar (+ a16_9_cut 10))
     (>= a16_11_knit_collar (+ a16_10_yarn_collar 20))
     (<= a16_11_knit_collar (+ a16_10_yarn_collar 20))
     (>= a16_12_cut (+ a16_11_knit_collar 5))
     (<= a16_12_cut (+ a16_11_knit_collar 5))
     (>= a16_13_yarn_body (+ a16_12_cut 10))
     (<= a16_13_yarn_body (+ a16_12_cut 10))
     (>= a16_14_knit_body (+ a16_13_yarn_body 50))
     (<= a16_14_knit_body (+ a16_13_yarn_body 50))
     (>= a16_15_cut (+ a16_14_knit_body 5))
     (<= a16_15_cut (+ a16_14_knit_body 5))
     (>= a16_16_watch_for_a_piece (+ 0 1))
     (>= a16_17_watch_for_the_cut (+ a16_16_watch_for_a_piece 1))
     (>= a16_18_watch_for_a_piece (+ a16_17_watch_for_the_cut 1))
     (>= a16_19_watch_for_the_cut (+ a16_18_watch_for_a_piece 1))
     (>= a16_20_watch_for_a_piece (+ a16_19_watch_for_the_cut 1))
     (>= a16_21_watch_for_the_cut (+ a16_20_watch_for_a_piece 1))
     (>= a16_22_watch_for_a_piece (+ a16_21_watch_for_the_cut 1))
     (>= a16_23_watch_for_the_cut (+ a16_22_watch_for_a_piece 1))
     (>= a16_24_watch_for_a_piece (+ a16_23_watch_for_the_cut 1))
     (>= a16_25_watch_for_the_cut (+ a16_24_watch_for_a_piece 1))
     (>= a16_26_both_end a16_15_cut)
     (>= a16_26_both_end a16_25_watch_for_the_cut)
     (or (= a16_26_both_end a16_15_cut)
         (= a16_26_both_end a16_25_watch_for_the_cut))
     (>= a16_27_wait (+ 0 1))
     (<= a16_28_stop a16_27_wait)
     (<= a16_28_stop a16_1_race_end)
     (or (= a16_28_stop a16_27_wait) (= a16_28_stop a16_1_race_end))
     (= a16_1_race_end a16_26_both_end)
     (>= a16_27_wait a16_1_race_end)))

; alternative 17 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a17_2_yarn_sleeve) (active until a17_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a17_2_yarn_sleeve, a17_4_knit_sleeve) (active until a17_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a17_4_knit_sleeve, a17_6_cut) (active until a17_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a17_6_cut, a17_8_knit_sleeve) (active until a17_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a17_8_knit_sleeve, a17_10_cut) (active until a17_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a17_10_cut, a17_12_yarn_body) (active until a17_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a17_12_yarn_body, a17_14_knit_body) (active until a17_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a17_14_knit_body, a17_16_cut) (active until a17_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a17_16_cut, a17_18_yarn_collar) (active until a17_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a17_18_yarn_collar, a17_20_knit_collar) (active until a17_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a17_20_knit_collar, a17_22_cut) (active until a17_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a17_22_cut, a17_24_yarn_body) (active until a17_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a17_24_yarn_body, a17_26_knit_body) (active until a17_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a17_26_knit_body, a17_28_cut) (active until a17_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a17_30_watch_for_a_piece) (active until a17_31_stop), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a17_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a17_30_watch_for_a_piece, a17_33_watch_for_the_cut) (active until a17_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a17_33_watch_for_the_cut, a17_35_watch_for_a_piece) (active until a17_36_stop), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a17_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a17_35_watch_for_a_piece, a17_38_watch_for_the_cut) (active until a17_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a17_38_watch_for_the_cut, a17_40_watch_for_a_piece) (active until a17_41_stop), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a17_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a17_40_watch_for_a_piece, a17_43_watch_for_the_cut) (active until a17_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a17_43_watch_for_the_cut, a17_45_watch_for_a_piece) (active until a17_46_stop), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a17_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a17_45_watch_for_a_piece, a17_48_watch_for_the_cut) (active until a17_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a17_48_watch_for_the_cut, a17_50_watch_for_a_piece) (active until a17_51_stop), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a17_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a17_50_watch_for_a_piece, a17_53_watch_for_the_cut) (active until a17_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a17_56_wait), window 1..
;   the task ends at tick a17_1_race_end
(define-fun alt_17 () Bool
 (and (>= a17_2_yarn_sleeve (+ 0 10))
     (<= a17_2_yarn_sleeve (+ 0 10))
     (<= a17_3_stop a17_2_yarn_sleeve)
     (<= a17_3_stop a17_1_race_end)
     (or (= a17_3_stop a17_2_yarn_sleeve) (= a17_3_stop a17_1_race_end))
     (>= a17_4_knit_sleeve (+ a17_2_yarn_sleeve 30))
     (<= a17_4_knit_sleeve (+ a17_2_yarn_sleeve 30))
     (<= a17_5_stop a17_4_knit_sleeve)
     (<= a17_5_stop a17_1_race_end)
     (or (= a17_5_stop a17_4_knit_sleeve) (= a17_5_stop a17_1_race_end))
     (>= a17_6_cut (+ a17_4_knit_sleeve 5))
     (<= a17_6_cut (+ a17_4_knit_sleeve 5))
     (<= a17_7_stop a17_6_cut)
     (<= a17_7_stop a17_1_race_end)
     (or (= a17_7_stop a17_6_cut) (= a17_7_stop a17_1_race_end))
     (>= a17_8_knit_sleeve (+ a17_6_cut 30))
     (<= a17_8_knit_sleeve (+ a17_6_cut 30))
     (<= a17_9_stop a17_8_knit_sleeve)
     (<= a17_9_stop a17_1_race_end)
     (or (= a17_9_stop a17_8_knit_sleeve) (= a17_9_stop a17_1_race_end))
     (>= a17_10_cut (+ a17_8_knit_sleeve 5))
     (<= a17_10_cut (+ a17_8_knit_sleeve 5))
     (<= a17_11_stop a17_10_cut)
     (<= a17_11_stop a17_1_race_end)
     (or (= a17_11_stop a17_10_cut) (= a17_11_stop a17_1_race_end))
     (>= a17_12_yarn_body (+ a17_10_cut 10))
     (<= a17_12_yarn_body (+ a17_10_cut 10))
     (<= a17_13_stop a17_12_yarn_body)
     (<= a17_13_stop a17_1_race_end)
     (or (= a17_13_stop a17_12_yarn_body) (= a17_13_stop a17_1_race_end))
     (>= a17_14_knit_body (+ a17_12_yarn_body 50))
     (<= a17_14_knit_body (+ a17_12_yarn_body 50))
     (<= a17_15_stop a17_14_knit_body)
     (<= a17_15_stop a17_1_race_end)
     (or (= a17_15_stop a17_14_knit_body) (= a17_15_stop a17_1_race_end))
     (>= a17_16_cut (+ a17_14_knit_body 5))
     (<= a17_16_cut (+ a17_14_knit_body 5))
     (<= a17_17_stop a17_16_cut)
     (<= a17_17_stop a17_1_race_end)
     (or (= a17_17_stop a17_16_cut) (= a17_17_stop a17_1_race_end))
     (>= a17_18_yarn_collar (+ a17_16_cut 10))
     (<= a17_18_yarn_collar (+ a17_16_cut 10))
     (<= a17_19_stop a17_18_yarn_collar)
     (<= a17_19_stop a17_1_race_end)
     (or (= a17_19_stop a17_18_yarn_collar) (= a17_19_stop a17_1_race_end))
     (>= a17_20_knit_collar (+ a17_18_yarn_collar 20))
     (<= a17_20_knit_collar (+ a17_18_yarn_collar 20))
     (<= a17_21_stop a17_20_knit_collar)
     (<= a17_21_stop a17_1_race_end)
     (or (= a17_21_stop a17_20_knit_collar) (= a17_21_stop a17_1_race_end))
     (>= a17_22_cut (+ a17_20_knit_collar 5))
     (<= a17_22_cut (+ a17_20_knit_collar 5))
     (<= a17_23_stop a17_22_cut)
     (<= a17_23_stop a17_1_race_end)
     (or (= a17_23_stop a17_22_cut) (= a17_23_stop a17_1_race_end))
     (>= a17_24_yarn_body (+ a17_22_cut 10))
     (<= a17_24_yarn_body (+ a17_22_cut 10))
     (<= a17_25_stop a17_24_yarn_body)
     (<= a17_25_stop a17_1_race_end)
     (or (= a17_25_stop a17_24_yarn_body) (= a17_25_stop a17_1_race_end))
     (>= a17_26_knit_body (+ a17_24_yarn_body 50))
     (<= a17_26_knit_body (+ a17_24_yarn_body 50))
     (<= a17_27_stop a17_26_knit_body)
     (<= a17_27_stop a17_1_race_end)
     (or (= a17_27_stop a17_26_knit_body) (= a17_27_stop a17_1_race_end))
     (>= a17_28_cut (+ a17_26_knit_body 5))
     (<= a17_28_cut (+ a17_26_knit_body 5))
     (<= a17_29_stop a17_28_cut)
     (<= a17_29_stop a17_1_race_end)
     (or (= a17_29_stop a17_28_cut) (= a17_29_stop a17_1_race_end))
     (>= a17_30_watch_for_a_piece (+ 0 1))
     (<= a17_31_stop a17_30_watch_for_a_piece)
     (<= a17_31_stop a17_1_race_end)
     (or (= a17_31_stop a17_30_watch_for_a_piece)
         (= a17_31_stop a17_1_race_end))
     (<= a17_32_stop (+ a17_30_watch_for_a_piece 1))
     (<= a17_32_stop (+ a17_1_race_end 1))
     (or (= a17_32_stop (+ a17_30_watch_for_a_piece 1))
         (= a17_32_stop (+ a17_1_race_end 1)))
     (>= a17_33_watch_for_the_cut (+ a17_30_watch_for_a_piece 1))
     (<= a17_34_stop a17_33_watch_for_the_cut)
     (<= a17_34_stop a17_1_race_end)
     (or (= a17_34_stop a17_33_watch_for_the_cut)
         (= a17_34_stop a17_1_race_end))
     (>= a17_35_watch_for_a_piece (+ a17_33_watch_for_the_cut 1))
     (<= a17_36_stop a17_35_watch_for_a_piece)
     (<= a17_36_stop a17_1_race_end)
     (or (= a17_36_stop a17_35_watch_for_a_piece)
         (= a17_36_stop a17_1_race_end))
     (<= a17_37_stop (+ a17_35_watch_for_a_piece 1))
     (<= a17_37_stop (+ a17_1_race_end 1))
     (or (= a17_37_stop (+ a17_35_watch_for_a_piece 1))
         (= a17_37_stop (+ a17_1_race_end 1)))
     (>= a17_38_watch_for_the_cut (+ a17_35_watch_for_a_piece 1))
     (<= a17_39_stop a17_38_watch_for_the_cut)
     (<= a17_39_stop a17_1_race_end)
     (or (= a17_39_stop a17_38_watch_for_the_cut)
         (= a17_39_stop a17_1_race_end))
     (>= a17_40_watch_for_a_piece (+ a17_38_watch_for_the_cut 1))
     (<= a17_41_stop a17_40_watch_for_a_piece)
     (<= a17_41_stop a17_1_race_end)
     (or (= a17_41_stop a17_40_watch_for_a_piece)
         (= a17_41_stop a17_1_race_end))
     (<= a17_42_stop (+ a17_40_watch_for_a_piece 1))
     (<= a17_42_stop (+ a17_1_race_end 1))
     (or (= a17_42_stop (+ a17_40_watch_for_a_piece 1))
         (= a17_42_stop (+ a17_1_race_end 1)))
     (>= a17_43_watch_for_the_cut (+ a17_40_watch_for_a_piece 1))
     (<= a17_44_stop a17_43_watch_for_the_cut)
     (<= a17_44_stop a17_1_race_end)
     (or (= a17_44_stop a17_43_watch_for_the_cut)
         (= a17_44_stop a17_1_race_end))
     (>= a17_45_watch_for_a_piece (+ a17_43_watch_for_the_cut 1))
     (<= a17_46_stop a17_45_watch_for_a_piece)
     (<= a17_46_stop a17_1_race_end)
     (or (= a17_46_stop a17_45_watch_for_a_piece)
         (= a17_46_stop a17_1_race_end))
     (<= a17_47_stop (+ a17_45_watch_for_a_piece 1))
     (<= a17_47_stop (+ a17_1_race_end 1))
     (or (= a17_47_stop (+ a17_45_watch_for_a_piece 1))
         (= a17_47_stop (+ a17_1_race_end 1)))
     (>= a17_48_watch_for_the_cut (+ a17_45_watch_for_a_piece 1))
     (<= a17_49_stop a17_48_watch_for_the_cut)
     (<= a17_49_stop a17_1_race_end)
     (or (= a17_49_stop a17_48_watch_for_the_cut)
         (= a17_49_stop a17_1_race_end))
     (>= a17_50_watch_for_a_piece (+ a17_48_watch_for_the_cut 1))
     (<= a17_51_stop a17_50_watch_for_a_piece)
     (<= a17_51_stop a17_1_race_end)
     (or (= a17_51_stop a17_50_watch_for_a_piece)
         (= a17_51_stop a17_1_race_end))
     (<= a17_52_stop (+ a17_50_watch_for_a_piece 1))
     (<= a17_52_stop (+ a17_1_race_end 1))
     (or (= a17_52_stop (+ a17_50_watch_for_a_piece 1))
         (= a17_52_stop (+ a17_1_race_end 1)))
     (>= a17_53_watch_for_the_cut (+ a17_50_watch_for_a_piece 1))
     (<= a17_54_stop a17_53_watch_for_the_cut)
     (<= a17_54_stop a17_1_race_end)
     (or (= a17_54_stop a17_53_watch_for_the_cut)
         (= a17_54_stop a17_1_race_end))
     (>= a17_55_both_end a17_28_cut)
     (>= a17_55_both_end a17_53_watch_for_the_cut)
     (or (= a17_55_both_end a17_28_cut)
         (= a17_55_both_end a17_53_watch_for_the_cut))
     (>= a17_56_wait (+ 0 1))
     (= a17_1_race_end a17_56_wait)
     (> a17_55_both_end a17_1_race_end)))

; alternative 18 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a18_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a18_2_yarn_sleeve, a18_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a18_3_knit_sleeve, a18_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a18_4_cut, a18_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a18_5_knit_sleeve, a18_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a18_6_cut, a18_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a18_7_yarn_body, a18_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a18_8_knit_body, a18_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a18_9_cut, a18_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a18_10_yarn_collar, a18_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a18_11_knit_collar, a18_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a18_12_cut, a18_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a18_13_yarn_body, a18_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a18_14_knit_body, a18_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a18_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a18_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a18_16_watch_for_a_piece, a18_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a18_17_watch_for_the_cut, a18_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a18_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a18_18_watch_for_a_piece, a18_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a18_19_watch_for_the_cut, a18_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a18_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a18_20_watch_for_a_piece, a18_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a18_21_watch_for_the_cut, a18_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a18_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a18_22_watch_for_a_piece, a18_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a18_23_watch_for_the_cut, a18_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a18_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a18_24_watch_for_a_piece, a18_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a18_27_wait) (active until a18_28_stop), window 1..
;   the task ends at tick a18_1_race_end
(define-fun alt_18 () Bool
 (and (>= a18_2_yarn_sleeve (+ 0 10))
     (<= a18_2_yarn_sleeve (+ 0 10))
     (>= a18_3_knit_sleeve (+ a18_2_yarn_sleeve 30))
     (<= a18_3_knit_sleeve (+ a18_2_yarn_sleeve 30))
     (>= a18_4_cut (+ a18_3_knit_sleeve 5))
     (<= a18_4_cut (+ a18_3_knit_sleeve 5))
     (>= a18_5_knit_sleeve (+ a18_4_cut 30))
     (<= a18_5_knit_sleeve (+ a18_4_cut 30))
     (>= a18_6_cut (+ a18_5_knit_sleeve 5))
     (<= a18_6_cut (+ a18_5_knit_sleeve 5))
     (>= a18_7_yarn_body (+ a18_6_cut 10))
     (<= a18_7_yarn_body (+ a18_6_cut 10))
     (>= a18_8_knit_body (+ a18_7_yarn_body 50))
     (<= a18_8_knit_body (+ a18_7_yarn_body 50))
     (>= a18_9_cut (+ a18_8_knit_body 5))
     (<= a18_9_cut (+ a18_8_knit_body 5))
     (>= a18_10_yarn_collar (+ a18_9_cut 10))
     (<= a18_10_yarn_collar (+ a18_9_cut 10))
     (>= a18_11_knit_collar (+ a18_10_yarn_collar 20))
     (<= a18_11_knit_collar (+ a18_10_yarn_collar 20))
     (>= a18_12_cut (+ a18_11_knit_collar 5))
     (<= a18_12_cut (+ a18_11_knit_collar 5))
     (>= a18_13_yarn_body (+ a18_12_cut 10))
     (<= a18_13_yarn_body (+ a18_12_cut 10))
     (>= a18_14_knit_body (+ a18_13_yarn_body 50))
     (<= a18_14_knit_body (+ a18_13_yarn_body 50))
     (>= a18_15_cut (+ a18_14_knit_body 5))
     (<= a18_15_cut (+ a18_14_knit_body 5))
     (>= a18_16_watch_for_a_piece (+ 0 1))
     (>= a18_17_watch_for_the_cut (+ a18_16_watch_for_a_piece 1))
     (>= a18_18_watch_for_a_piece (+ a18_17_watch_for_the_cut 1))
     (>= a18_19_watch_for_the_cut (+ a18_18_watch_for_a_piece 1))
     (>= a18_20_watch_for_a_piece (+ a18_19_watch_for_the_cut 1))
     (>= a18_21_watch_for_the_cut (+ a18_20_watch_for_a_piece 1))
     (>= a18_22_watch_for_a_piece (+ a18_21_watch_for_the_cut 1))
     (>= a18_23_watch_for_the_cut (+ a18_22_watch_for_a_piece 1))
     (>= a18_24_watch_for_a_piece (+ a18_23_watch_for_the_cut 1))
     (>= a18_25_watch_for_the_cut (+ a18_24_watch_for_a_piece 1))
     (>= a18_26_both_end a18_15_cut)
     (>= a18_26_both_end a18_25_watch_for_the_cut)
     (or (= a18_26_both_end a18_15_cut)
         (= a18_26_both_end a18_25_watch_for_the_cut))
     (>= a18_27_wait (+ 0 1))
     (<= a18_28_stop a18_27_wait)
     (<= a18_28_stop a18_1_race_end)
     (or (= a18_28_stop a18_27_wait) (= a18_28_stop a18_1_race_end))
     (= a18_1_race_end a18_26_both_end)
     (>= a18_27_wait a18_1_race_end)))

; alternative 19 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a19_2_yarn_sleeve) (active until a19_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a19_2_yarn_sleeve, a19_4_knit_sleeve) (active until a19_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a19_4_knit_sleeve, a19_6_cut) (active until a19_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a19_6_cut, a19_8_knit_sleeve) (active until a19_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a19_8_knit_sleeve, a19_10_cut) (active until a19_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a19_10_cut, a19_12_yarn_body) (active until a19_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a19_12_yarn_body, a19_14_knit_body) (active until a19_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a19_14_knit_body, a19_16_cut) (active until a19_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a19_16_cut, a19_18_yarn_collar) (active until a19_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a19_18_yarn_collar, a19_20_knit_collar) (active until a19_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a19_20_knit_collar, a19_22_cut) (active until a19_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a19_22_cut, a19_24_yarn_body) (active until a19_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a19_24_yarn_body, a19_26_knit_body) (active until a19_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a19_26_knit_body, a19_28_cut) (active until a19_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a19_30_watch_for_a_piece) (active until a19_31_stop), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a19_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a19_30_watch_for_a_piece, a19_33_watch_for_the_cut) (active until a19_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a19_33_watch_for_the_cut, a19_35_watch_for_a_piece) (active until a19_36_stop), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a19_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a19_35_watch_for_a_piece, a19_38_watch_for_the_cut) (active until a19_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a19_38_watch_for_the_cut, a19_40_watch_for_a_piece) (active until a19_41_stop), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a19_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a19_40_watch_for_a_piece, a19_43_watch_for_the_cut) (active until a19_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a19_43_watch_for_the_cut, a19_45_watch_for_a_piece) (active until a19_46_stop), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a19_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a19_45_watch_for_a_piece, a19_48_watch_for_the_cut) (active until a19_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a19_48_watch_for_the_cut, a19_50_watch_for_a_piece) (active until a19_51_stop), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a19_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a19_50_watch_for_a_piece, a19_53_watch_for_the_cut) (active until a19_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a19_56_wait), window 1..
;   the task ends at tick a19_1_race_end
(define-fun alt_19 () Bool
 (and (>= a19_2_yarn_sleeve (+ 0 10))
     (<= a19_2_yarn_sleeve (+ 0 10))
     (<= a19_3_stop a19_2_yarn_sleeve)
     (<= a19_3_stop a19_1_race_end)
     (or (= a19_3_stop a19_2_yarn_sleeve) (= a19_3_stop a19_1_race_end))
     (>= a19_4_knit_sleeve (+ a19_2_yarn_sleeve 30))
     (<= a19_4_knit_sleeve (+ a19_2_yarn_sleeve 30))
     (<= a19_5_stop a19_4_knit_sleeve)
     (<= a19_5_stop a19_1_race_end)
     (or (= a19_5_stop a19_4_knit_sleeve) (= a19_5_stop a19_1_race_end))
     (>= a19_6_cut (+ a19_4_knit_sleeve 5))
     (<= a19_6_cut (+ a19_4_knit_sleeve 5))
     (<= a19_7_stop a19_6_cut)
     (<= a19_7_stop a19_1_race_end)
     (or (= a19_7_stop a19_6_cut) (= a19_7_stop a19_1_race_end))
     (>= a19_8_knit_sleeve (+ a19_6_cut 30))
     (<= a19_8_knit_sleeve (+ a19_6_cut 30))
     (<= a19_9_stop a19_8_knit_sleeve)
     (<= a19_9_stop a19_1_race_end)
     (or (= a19_9_stop a19_8_knit_sleeve) (= a19_9_stop a19_1_race_end))
     (>= a19_10_cut (+ a19_8_knit_sleeve 5))
     (<= a19_10_cut (+ a19_8_knit_sleeve 5))
     (<= a19_11_stop a19_10_cut)
     (<= a19_11_stop a19_1_race_end)
     (or (= a19_11_stop a19_10_cut) (= a19_11_stop a19_1_race_end))
     (>= a19_12_yarn_body (+ a19_10_cut 10))
     (<= a19_12_yarn_body (+ a19_10_cut 10))
     (<= a19_13_stop a19_12_yarn_body)
     (<= a19_13_stop a19_1_race_end)
     (or (= a19_13_stop a19_12_yarn_body) (= a19_13_stop a19_1_race_end))
     (>= a19_14_knit_body (+ a19_12_yarn_body 50))
     (<= a19_14_knit_body (+ a19_12_yarn_body 50))
     (<= a19_15_stop a19_14_knit_body)
     (<= a19_15_stop a19_1_race_end)
     (or (= a19_15_stop a19_14_knit_body) (= a19_15_stop a19_1_race_end))
     (>= a19_16_cut (+ a19_14_knit_body 5))
     (<= a19_16_cut (+ a19_14_knit_body 5))
     (<= a19_17_stop a19_16_cut)
     (<= a19_17_stop a19_1_race_end)
     (or (= a19_17_stop a19_16_cut) (= a19_17_stop a19_1_race_end))
     (>= a19_18_yarn_collar (+ a19_16_cut 10))
     (<= a19_18_yarn_collar (+ a19_16_cut 10))
     (<= a19_19_stop a19_18_yarn_collar)
     (<= a19_19_stop a19_1_race_end)
     (or (= a19_19_stop a19_18_yarn_collar) (= a19_19_stop a19_1_race_end))
     (>= a19_20_knit_collar (+ a19_18_yarn_collar 20))
     (<= a19_20_knit_collar (+ a19_18_yarn_collar 20))
     (<= a19_21_stop a19_20_knit_collar)
     (<= a19_21_stop a19_1_race_end)
     (or (= a19_21_stop a19_20_knit_collar) (= a19_21_stop a19_1_race_end))
     (>= a19_22_cut (+ a19_20_knit_collar 5))
     (<= a19_22_cut (+ a19_20_knit_collar 5))
     (<= a19_23_stop a19_22_cut)
     (<= a19_23_stop a19_1_race_end)
     (or (= a19_23_stop a19_22_cut) (= a19_23_stop a19_1_race_end))
     (>= a19_24_yarn_body (+ a19_22_cut 10))
     (<= a19_24_yarn_body (+ a19_22_cut 10))
     (<= a19_25_stop a19_24_yarn_body)
     (<= a19_25_stop a19_1_race_end)
     (or (= a19_25_stop a19_24_yarn_body) (= a19_25_stop a19_1_race_end))
     (>= a19_26_knit_body (+ a19_24_yarn_body 50))
     (<= a19_26_knit_body (+ a19_24_yarn_body 50))
     (<= a19_27_stop a19_26_knit_body)
     (<= a19_27_stop a19_1_race_end)
     (or (= a19_27_stop a19_26_knit_body) (= a19_27_stop a19_1_race_end))
     (>= a19_28_cut (+ a19_26_knit_body 5))
     (<= a19_28_cut (+ a19_26_knit_body 5))
     (<= a19_29_stop a19_28_cut)
     (<= a19_29_stop a19_1_race_end)
     (or (= a19_29_stop a19_28_cut) (= a19_29_stop a19_1_race_end))
     (>= a19_30_watch_for_a_piece (+ 0 1))
     (<= a19_31_stop a19_30_watch_for_a_piece)
     (<= a19_31_stop a19_1_race_end)
     (or (= a19_31_stop a19_30_watch_for_a_piece)
         (= a19_31_stop a19_1_race_end))
     (<= a19_32_stop (+ a19_30_watch_for_a_piece 1))
     (<= a19_32_stop (+ a19_1_race_end 1))
     (or (= a19_32_stop (+ a19_30_watch_for_a_piece 1))
         (= a19_32_stop (+ a19_1_race_end 1)))
     (>= a19_33_watch_for_the_cut (+ a19_30_watch_for_a_piece 1))
     (<= a19_34_stop a19_33_watch_for_the_cut)
     (<= a19_34_stop a19_1_race_end)
     (or (= a19_34_stop a19_33_watch_for_the_cut)
         (= a19_34_stop a19_1_race_end))
     (>= a19_35_watch_for_a_piece (+ a19_33_watch_for_the_cut 1))
     (<= a19_36_stop a19_35_watch_for_a_piece)
     (<= a19_36_stop a19_1_race_end)
     (or (= a19_36_stop a19_35_watch_for_a_piece)
         (= a19_36_stop a19_1_race_end))
     (<= a19_37_stop (+ a19_35_watch_for_a_piece 1))
     (<= a19_37_stop (+ a19_1_race_end 1))
     (or (= a19_37_stop (+ a19_35_watch_for_a_piece 1))
         (= a19_37_stop (+ a19_1_race_end 1)))
     (>= a19_38_watch_for_the_cut (+ a19_35_watch_for_a_piece 1))
     (<= a19_39_stop a19_38_watch_for_the_cut)
     (<= a19_39_stop a19_1_race_end)
     (or (= a19_39_stop a19_38_watch_for_the_cut)
         (= a19_39_stop a19_1_race_end))
     (>= a19_40_watch_for_a_piece (+ a19_38_watch_for_the_cut 1))
     (<= a19_41_stop a19_40_watch_for_a_piece)
     (<= a19_41_stop a19_1_race_end)
     (or (= a19_41_stop a19_40_watch_for_a_piece)
         (= a19_41_stop a19_1_race_end))
     (<= a19_42_stop (+ a19_40_watch_for_a_piece 1))
     (<= a19_42_stop (+ a19_1_race_end 1))
     (or (= a19_42_stop (+ a19_40_watch_for_a_piece 1))
         (= a19_42_stop (+ a19_1_race_end 1)))
     (>= a19_43_watch_for_the_cut (+ a19_40_watch_for_a_piece 1))
     (<= a19_44_stop a19_43_watch_for_the_cut)
     (<= a19_44_stop a19_1_race_end)
     (or (= a19_44_stop a19_43_watch_for_the_cut)
         (= a19_44_stop a19_1_race_end))
     (>= a19_45_watch_for_a_piece (+ a19_43_watch_for_the_cut 1))
     (<= a19_46_stop a19_45_watch_for_a_piece)
     (<= a19_46_stop a19_1_race_end)
     (or (= a19_46_stop a19_45_watch_for_a_piece)
         (= a19_46_stop a19_1_race_end))
     (<= a19_47_stop (+ a19_45_watch_for_a_piece 1))
     (<= a19_47_stop (+ a19_1_race_end 1))
     (or (= a19_47_stop (+ a19_45_watch_for_a_piece 1))
         (= a19_47_stop (+ a19_1_race_end 1)))
     (>= a19_48_watch_for_the_cut (+ a19_45_watch_for_a_piece 1))
     (<= a19_49_stop a19_48_watch_for_the_cut)
     (<= a19_49_stop a19_1_race_end)
     (or (= a19_49_stop a19_48_watch_for_the_cut)
         (= a19_49_stop a19_1_race_end))
     (>= a19_50_watch_for_a_piece (+ a19_48_watch_for_the_cut 1))
     (<= a19_51_stop a19_50_watch_for_a_piece)
     (<= a19_51_stop a19_1_race_end)
     (or (= a19_51_stop a19_50_watch_for_a_piece)
         (= a19_51_stop a19_1_race_end))
     (<= a19_52_stop (+ a19_50_watch_for_a_piece 1))
     (<= a19_52_stop (+ a19_1_race_end 1))
     (or (= a19_52_stop (+ a19_50_watch_for_a_piece 1))
         (= a19_52_stop (+ a19_1_race_end 1)))
     (>= a19_53_watch_for_the_cut (+ a19_50_watch_for_a_piece 1))
     (<= a19_54_stop a19_53_watch_for_the_cut)
     (<= a19_54_stop a19_1_race_end)
     (or (= a19_54_stop a19_53_watch_for_the_cut)
         (= a19_54_stop a19_1_race_end))
     (>= a19_55_both_end a19_28_cut)
     (>= a19_55_both_end a19_53_watch_for_the_cut)
     (or (= a19_55_both_end a19_28_cut)
         (= a19_55_both_end a19_53_watch_for_the_cut))
     (>= a19_56_wait (+ 0 1))
     (= a19_1_race_end a19_56_wait)
     (> a19_55_both_end a19_1_race_end)))

; alternative 20 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a20_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a20_2_yarn_sleeve, a20_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a20_3_knit_sleeve, a20_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a20_4_cut, a20_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a20_5_knit_sleeve, a20_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a20_6_cut, a20_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a20_7_yarn_body, a20_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a20_8_knit_body, a20_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a20_9_cut, a20_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a20_10_yarn_collar, a20_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a20_11_knit_collar, a20_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a20_12_cut, a20_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a20_13_yarn_body, a20_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a20_14_knit_body, a20_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a20_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a20_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a20_16_watch_for_a_piece, a20_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a20_17_watch_for_the_cut, a20_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a20_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a20_18_watch_for_a_piece, a20_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a20_19_watch_for_the_cut, a20_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a20_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a20_20_watch_for_a_piece, a20_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a20_21_watch_for_the_cut, a20_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a20_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a20_22_watch_for_a_piece, a20_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a20_23_watch_for_the_cut, a20_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a20_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a20_24_watch_for_a_piece, a20_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a20_27_wait) (active until a20_28_stop), window 1..
;   the task ends at tick a20_1_race_end
(define-fun alt_20 () Bool
 (and (>= a20_2_yarn_sleeve (+ 0 10))
     (<= a20_2_yarn_sleeve (+ 0 10))
     (>= a20_3_knit_sleeve (+ a20_2_yarn_sleeve 30))
     (<= a20_3_knit_sleeve (+ a20_2_yarn_sleeve 30))
     (>= a20_4_cut (+ a20_3_knit_sleeve 5))
     (<= a20_4_cut (+ a20_3_knit_sleeve 5))
     (>= a20_5_knit_sleeve (+ a20_4_cut 30))
     (<= a20_5_knit_sleeve (+ a20_4_cut 30))
     (>= a20_6_cut (+ a20_5_knit_sleeve 5))
     (<= a20_6_cut (+ a20_5_knit_sleeve 5))
     (>= a20_7_yarn_body (+ a20_6_cut 10))
     (<= a20_7_yarn_body (+ a20_6_cut 10))
     (>= a20_8_knit_body (+ a20_7_yarn_body 50))
     (<= a20_8_knit_body (+ a20_7_yarn_body 50))
     (>= a20_9_cut (+ a20_8_knit_body 5))
     (<= a20_9_cut (+ a20_8_knit_body 5))
     (>= a20_10_yarn_collar (+ a20_9_cut 10))
     (<= a20_10_yarn_collar (+ a20_9_cut 10))
     (>= a20_11_knit_collar (+ a20_10_yarn_collar 20))
     (<= a20_11_knit_collar (+ a20_10_yarn_collar 20))
     (>= a20_12_cut (+ a20_11_knit_collar 5))
     (<= a20_12_cut (+ a20_11_knit_collar 5))
     (>= a20_13_yarn_body (+ a20_12_cut 10))
     (<= a20_13_yarn_body (+ a20_12_cut 10))
     (>= a20_14_knit_body (+ a20_13_yarn_body 50))
     (<= a20_14_knit_body (+ a20_13_yarn_body 50))
     (>= a20_15_cut (+ a20_14_knit_body 5))
     (<= a20_15_cut (+ a20_14_knit_body 5))
     (>= a20_16_watch_for_a_piece (+ 0 1))
     (>= a20_17_watch_for_the_cut (+ a20_16_watch_for_a_piece 1))
     (>= a20_18_watch_for_a_piece (+ a20_17_watch_for_the_cut 1))
     (>= a20_19_watch_for_the_cut (+ a20_18_watch_for_a_piece 1))
     (>= a20_20_watch_for_a_piece (+ a20_19_watch_for_the_cut 1))
     (>= a20_21_watch_for_the_cut (+ a20_20_watch_for_a_piece 1))
     (>= a20_22_watch_for_a_piece (+ a20_21_watch_for_the_cut 1))
     (>= a20_23_watch_for_the_cut (+ a20_22_watch_for_a_piece 1))
     (>= a20_24_watch_for_a_piece (+ a20_23_watch_for_the_cut 1))
     (>= a20_25_watch_for_the_cut (+ a20_24_watch_for_a_piece 1))
     (>= a20_26_both_end a20_15_cut)
     (>= a20_26_both_end a20_25_watch_for_the_cut)
     (or (= a20_26_both_end a20_15_cut)
         (= a20_26_both_end a20_25_watch_for_the_cut))
     (>= a20_27_wait (+ 0 1))
     (<= a20_28_stop a20_27_wait)
     (<= a20_28_stop a20_1_race_end)
     (or (= a20_28_stop a20_27_wait) (= a20_28_stop a20_1_race_end))
     (= a20_1_race_end a20_26_both_end)
     (>= a20_27_wait a20_1_race_end)))

; alternative 21 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a21_2_yarn_sleeve) (active until a21_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a21_2_yarn_sleeve, a21_4_knit_sleeve) (active until a21_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a21_4_knit_sleeve, a21_6_cut) (active until a21_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a21_6_cut, a21_8_knit_sleeve) (active until a21_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a21_8_knit_sleeve, a21_10_cut) (active until a21_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a21_10_cut, a21_12_yarn_body) (active until a21_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a21_12_yarn_body, a21_14_knit_body) (active until a21_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a21_14_knit_body, a21_16_cut) (active until a21_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a21_16_cut, a21_18_yarn_collar) (active until a21_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a21_18_yarn_collar, a21_20_knit_collar) (active until a21_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a21_20_knit_collar, a21_22_cut) (active until a21_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a21_22_cut, a21_24_yarn_body) (active until a21_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a21_24_yarn_body, a21_26_knit_body) (active until a21_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a21_26_knit_body, a21_28_cut) (active until a21_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a21_30_watch_for_a_piece) (active until a21_31_stop), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a21_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a21_30_watch_for_a_piece, a21_33_watch_for_the_cut) (active until a21_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a21_33_watch_for_the_cut, a21_35_watch_for_a_piece) (active until a21_36_stop), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a21_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a21_35_watch_for_a_piece, a21_38_watch_for_the_cut) (active until a21_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a21_38_watch_for_the_cut, a21_40_watch_for_a_piece) (active until a21_41_stop), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a21_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a21_40_watch_for_a_piece, a21_43_watch_for_the_cut) (active until a21_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a21_43_watch_for_the_cut, a21_45_watch_for_a_piece) (active until a21_46_stop), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a21_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a21_45_watch_for_a_piece, a21_48_watch_for_the_cut) (active until a21_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a21_48_watch_for_the_cut, a21_50_watch_for_a_piece) (active until a21_51_stop), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a21_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a21_50_watch_for_a_piece, a21_53_watch_for_the_cut) (active until a21_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a21_56_wait), window 1..
;   the task ends at tick a21_1_race_end
(define-fun alt_21 () Bool
 (and (>= a21_2_yarn_sleeve (+ 0 10))
     (<= a21_2_yarn_sleeve (+ 0 10))
     (<= a21_3_stop a21_2_yarn_sleeve)
     (<= a21_3_stop a21_1_race_end)
     (or (= a21_3_stop a21_2_yarn_sleeve) (= a21_3_stop a21_1_race_end))
     (>= a21_4_knit_sleeve (+ a21_2_yarn_sleeve 30))
     (<= a21_4_knit_sleeve (+ a21_2_yarn_sleeve 30))
     (<= a21_5_stop a21_4_knit_sleeve)
     (<= a21_5_stop a21_1_race_end)
     (or (= a21_5_stop a21_4_knit_sleeve) (= a21_5_stop a21_1_race_end))
     (>= a21_6_cut (+ a21_4_knit_sleeve 5))
     (<= a21_6_cut (+ a21_4_knit_sleeve 5))
     (<= a21_7_stop a21_6_cut)
     (<= a21_7_stop a21_1_race_end)
     (or (= a21_7_stop a21_6_cut) (= a21_7_stop a21_1_race_end))
     (>= a21_8_knit_sleeve (+ a21_6_cut 30))
     (<= a21_8_knit_sleeve (+ a21_6_cut 30))
     (<= a21_9_stop a21_8_knit_sleeve)
     (<= a21_9_stop a21_1_race_end)
     (or (= a21_9_stop a21_8_knit_sleeve) (= a21_9_stop a21_1_race_end))
     (>= a21_10_cut (+ a21_8_knit_sleeve 5))
     (<= a21_10_cut (+ a21_8_knit_sleeve 5))
     (<= a21_11_stop a21_10_cut)
     (<= a21_11_stop a21_1_race_end)
     (or (= a21_11_stop a21_10_cut) (= a21_11_stop a21_1_race_end))
     (>= a21_12_yarn_body (+ a21_10_cut 10))
     (<= a21_12_yarn_body (+ a21_10_cut 10))
     (<= a21_13_stop a21_12_yarn_body)
     (<= a21_13_stop a21_1_race_end)
     (or (= a21_13_stop a21_12_yarn_body) (= a21_13_stop a21_1_race_end))
     (>= a21_14_knit_body (+ a21_12_yarn_body 50))
     (<= a21_14_knit_body (+ a21_12_yarn_body 50))
     (<= a21_15_stop a21_14_knit_body)
     (<= a21_15_stop a21_1_race_end)
     (or (= a21_15_stop a21_14_knit_body) (= a21_15_stop a21_1_race_end))
     (>= a21_16_cut (+ a21_14_knit_body 5))
     (<= a21_16_cut (+ a21_14_knit_body 5))
     (<= a21_17_stop a21_16_cut)
     (<= a21_17_stop a21_1_race_end)
     (or (= a21_17_stop a21_16_cut) (= a21_17_stop a21_1_race_end))
     (>= a21_18_yarn_collar (+ a21_16_cut 10))
     (<= a21_18_yarn_collar (+ a21_16_cut 10))
     (<= a21_19_stop a21_18_yarn_collar)
     (<= a21_19_stop a21_1_race_end)
     (or (= a21_19_stop a21_18_yarn_collar) (= a21_19_stop a21_1_race_end))
     (>= a21_20_knit_collar (+ a21_18_yarn_collar 20))
     (<= a21_20_knit_collar (+ a21_18_yarn_collar 20))
     (<= a21_21_stop a21_20_knit_collar)
     (<= a21_21_stop a21_1_race_end)
     (or (= a21_21_stop a21_20_knit_collar) (= a21_21_stop a21_1_race_end))
     (>= a21_22_cut (+ a21_20_knit_collar 5))
     (<= a21_22_cut (+ a21_20_knit_collar 5))
     (<= a21_23_stop a21_22_cut)
     (<= a21_23_stop a21_1_race_end)
     (or (= a21_23_stop a21_22_cut) (= a21_23_stop a21_1_race_end))
     (>= a21_24_yarn_body (+ a21_22_cut 10))
     (<= a21_24_yarn_body (+ a21_22_cut 10))
     (<= a21_25_stop a21_24_yarn_body)
     (<= a21_25_stop a21_1_race_end)
     (or (= a21_25_stop a21_24_yarn_body) (= a21_25_stop a21_1_race_end))
     (>= a21_26_knit_body (+ a21_24_yarn_body 50))
     (<= a21_26_knit_body (+ a21_24_yarn_body 50))
     (<= a21_27_stop a21_26_knit_body)
     (<= a21_27_stop a21_1_race_end)
     (or (= a21_27_stop a21_26_knit_body) (= a21_27_stop a21_1_race_end))
     (>= a21_28_cut (+ a21_26_knit_body 5))
     (<= a21_28_cut (+ a21_26_knit_body 5))
     (<= a21_29_stop a21_28_cut)
     (<= a21_29_stop a21_1_race_end)
     (or (= a21_29_stop a21_28_cut) (= a21_29_stop a21_1_race_end))
     (>= a21_30_watch_for_a_piece (+ 0 1))
     (<= a21_31_stop a21_30_watch_for_a_piece)
     (<= a21_31_stop a21_1_race_end)
     (or (= a21_31_stop a21_30_watch_for_a_piece)
         (= a21_31_stop a21_1_race_end))
     (<= a21_32_stop (+ a21_30_watch_for_a_piece 1))
     (<= a21_32_stop (+ a21_1_race_end 1))
     (or (= a21_32_stop (+ a21_30_watch_for_a_piece 1))
         (= a21_32_stop (+ a21_1_race_end 1)))
     (>= a21_33_watch_for_the_cut (+ a21_30_watch_for_a_piece 1))
     (<= a21_34_stop a21_33_watch_for_the_cut)
     (<= a21_34_stop a21_1_race_end)
     (or (= a21_34_stop a21_33_watch_for_the_cut)
         (= a21_34_stop a21_1_race_end))
     (>= a21_35_watch_for_a_piece (+ a21_33_watch_for_the_cut 1))
     (<= a21_36_stop a21_35_watch_for_a_piece)
     (<= a21_36_stop a21_1_race_end)
     (or (= a21_36_stop a21_35_watch_for_a_piece)
         (= a21_36_stop a21_1_race_end))
     (<= a21_37_stop (+ a21_35_watch_for_a_piece 1))
     (<= a21_37_stop (+ a21_1_race_end 1))
     (or (= a21_37_stop (+ a21_35_watch_for_a_piece 1))
         (= a21_37_stop (+ a21_1_race_end 1)))
     (>= a21_38_watch_for_the_cut (+ a21_35_watch_for_a_piece 1))
     (<= a21_39_stop a21_38_watch_for_the_cut)
     (<= a21_39_stop a21_1_race_end)
     (or (= a21_39_stop a21_38_watch_for_the_cut)
         (= a21_39_stop a21_1_race_end))
     (>= a21_40_watch_for_a_piece (+ a21_38_watch_for_the_cut 1))
     (<= a21_41_stop a21_40_watch_for_a_piece)
     (<= a21_41_stop a21_1_race_end)
     (or (= a21_41_stop a21_40_watch_for_a_piece)
         (= a21_41_stop a21_1_race_end))
     (<= a21_42_stop (+ a21_40_watch_for_a_piece 1))
     (<= a21_42_stop (+ a21_1_race_end 1))
     (or (= a21_42_stop (+ a21_40_watch_for_a_piece 1))
         (= a21_42_stop (+ a21_1_race_end 1)))
     (>= a21_43_watch_for_the_cut (+ a21_40_watch_for_a_piece 1))
     (<= a21_44_stop a21_43_watch_for_the_cut)
     (<= a21_44_stop a21_1_race_end)
     (or (= a21_44_stop a21_43_watch_for_the_cut)
         (= a21_44_stop a21_1_race_end))
     (>= a21_45_watch_for_a_piece (+ a21_43_watch_for_the_cut 1))
     (<= a21_46_stop a21_45_watch_for_a_piece)
     (<= a21_46_stop a21_1_race_end)
     (or (= a21_46_stop a21_45_watch_for_a_piece)
         (= a21_46_stop a21_1_race_end))
     (<= a21_47_stop (+ a21_45_watch_for_a_piece 1))
     (<= a21_47_stop (+ a21_1_race_end 1))
     (or (= a21_47_stop (+ a21_45_watch_for_a_piece 1))
         (= a21_47_stop (+ a21_1_race_end 1)))
     (>= a21_48_watch_for_the_cut (+ a21_45_watch_for_a_piece 1))
     (<= a21_49_stop a21_48_watch_for_the_cut)
     (<= a21_49_stop a21_1_race_end)
     (or (= a21_49_stop a21_48_watch_for_the_cut)
         (= a21_49_stop a21_1_race_end))
     (>= a21_50_watch_for_a_piece (+ a21_48_watch_for_the_cut 1))
     (<= a21_51_stop a21_50_watch_for_a_piece)
     (<= a21_51_stop a21_1_race_end)
     (or (= a21_51_stop a21_50_watch_for_a_piece)
         (= a21_51_stop a21_1_race_end))
     (<= a21_52_stop (+ a21_50_watch_for_a_piece 1))
     (<= a21_52_stop (+ a21_1_race_end 1))
     (or (= a21_52_stop (+ a21_50_watch_for_a_piece 1))
         (= a21_52_stop (+ a21_1_race_end 1)))
     (>= a21_53_watch_for_the_cut (+ a21_50_watch_for_a_piece 1))
     (<= a21_54_stop a21_53_watch_for_the_cut)
     (<= a21_54_stop a21_1_race_end)
     (or (= a21_54_stop a21_53_watch_for_the_cut)
         (= a21_54_stop a21_1_race_end))
     (>= a21_55_both_end a21_28_cut)
     (>= a21_55_both_end a21_53_watch_for_the_cut)
     (or (= a21_55_both_end a21_28_cut)
         (= a21_55_both_end a21_53_watch_for_the_cut))
     (>= a21_56_wait (+ 0 1))
     (= a21_1_race_end a21_56_wait)
     (> a21_55_both_end a21_1_race_end)))

; alternative 22 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a22_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a22_2_yarn_sleeve, a22_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a22_3_knit_sleeve, a22_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a22_4_cut, a22_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a22_5_knit_sleeve, a22_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a22_6_cut, a22_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a22_7_yarn_body, a22_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a22_8_knit_body, a22_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a22_9_cut, a22_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a22_10_yarn_collar, a22_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a22_11_knit_collar, a22_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a22_12_cut, a22_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a22_13_yarn_body, a22_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a22_14_knit_body, a22_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a22_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a22_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a22_16_watch_for_a_piece, a22_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a22_17_watch_for_the_cut, a22_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a22_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a22_18_watch_for_a_piece, a22_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a22_19_watch_for_the_cut, a22_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a22_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a22_20_watch_for_a_piece, a22_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a22_21_watch_for_the_cut, a22_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a22_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a22_22_watch_for_a_piece, a22_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a22_23_watch_for_the_cut, a22_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a22_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a22_24_watch_for_a_piece, a22_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a22_27_wait) (active until a22_28_stop), window 1..
;   the task ends at tick a22_1_race_end
(define-fun alt_22 () Bool
 (and (>= a22_2_yarn_sleeve (+ 0 10))
     (<= a22_2_yarn_sleeve (+ 0 10))
     (>= a22_3_knit_sleeve (+ a22_2_yarn_sleeve 30))
     (<= a22_3_knit_sleeve (+ a22_2_yarn_sleeve 30))
     (>= a22_4_cut (+ a22_3_knit_sleeve 5))
     (<= a22_4_cut (+ a22_3_knit_sleeve 5))
     (>= a22_5_knit_sleeve (+ a22_4_cut 30))
     (<= a22_5_knit_sleeve (+ a22_4_cut 30))
     (>= a22_6_cut (+ a22_5_knit_sleeve 5))
     (<= a22_6_cut (+ a22_5_knit_sleeve 5))
     (>= a22_7_yarn_body (+ a22_6_cut 10))
     (<= a22_7_yarn_body (+ a22_6_cut 10))
     (>= a22_8_knit_body (+ a22_7_yarn_body 50))
     (<= a22_8_knit_body (+ a22_7_yarn_body 50))
     (>= a22_9_cut (+ a22_8_knit_body 5))
     (<= a22_9_cut (+ a22_8_knit_body 5))
     (>= a22_10_yarn_collar (+ a22_9_cut 10))
     (<= a22_10_yarn_collar (+ a22_9_cut 10))
     (>= a22_11_knit_collar (+ a22_10_yarn_collar 20))
     (<= a22_11_knit_collar (+ a22_10_yarn_collar 20))
     (>= a22_12_cut (+ a22_11_knit_collar 5))
     (<= a22_12_cut (+ a22_11_knit_collar 5))
     (>= a22_13_yarn_body (+ a22_12_cut 10))
     (<= a22_13_yarn_body (+ a22_12_cut 10))
     (>= a22_14_knit_body (+ a22_13_yarn_body 50))
     (<= a22_14_knit_body (+ a22_13_yarn_body 50))
     (>= a22_15_cut (+ a22_14_knit_body 5))
     (<= a22_15_cut (+ a22_14_knit_body 5))
     (>= a22_16_watch_for_a_piece (+ 0 1))
     (>= a22_17_watch_for_the_cut (+ a22_16_watch_for_a_piece 1))
     (>= a22_18_watch_for_a_piece (+ a22_17_watch_for_the_cut 1))
     (>= a22_19_watch_for_the_cut (+ a22_18_watch_for_a_piece 1))
     (>= a22_20_watch_for_a_piece (+ a22_19_watch_for_the_cut 1))
     (>= a22_21_watch_for_the_cut (+ a22_20_watch_for_a_piece 1))
     (>= a22_22_watch_for_a_piece (+ a22_21_watch_for_the_cut 1))
     (>= a22_23_watch_for_the_cut (+ a22_22_watch_for_a_piece 1))
     (>= a22_24_watch_for_a_piece (+ a22_23_watch_for_the_cut 1))
     (>= a22_25_watch_for_the_cut (+ a22_24_watch_for_a_piece 1))
     (>= a22_26_both_end a22_15_cut)
     (>= a22_26_both_end a22_25_watch_for_the_cut)
     (or (= a22_26_both_end a22_15_cut)
         (= a22_26_both_end a22_25_watch_for_the_cut))
     (>= a22_27_wait (+ 0 1))
     (<= a22_28_stop a22_27_wait)
     (<= a22_28_stop a22_1_race_end)
     (or (= a22_28_stop a22_27_wait) (= a22_28_stop a22_1_race_end))
     (= a22_1_race_end a22_26_both_end)
     (>= a22_27_wait a22_1_race_end)))

; alternative 23 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a23_2_yarn_sleeve) (active until a23_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a23_2_yarn_sleeve, a23_4_knit_sleeve) (active until a23_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a23_4_knit_sleeve, a23_6_cut) (active until a23_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a23_6_cut, a23_8_knit_sleeve) (active until a23_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a23_8_knit_sleeve, a23_10_cut) (active until a23_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a23_10_cut, a23_12_yarn_body) (active until a23_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a23_12_yarn_body, a23_14_knit_body) (active until a23_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a23_14_knit_body, a23_16_cut) (active until a23_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a23_16_cut, a23_18_yarn_collar) (active until a23_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a23_18_yarn_collar, a23_20_knit_collar) (active until a23_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a23_20_knit_collar, a23_22_cut) (active until a23_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a23_22_cut, a23_24_yarn_body) (active until a23_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a23_24_yarn_body, a23_26_knit_body) (active until a23_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a23_26_knit_body, a23_28_cut) (active until a23_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a23_30_watch_for_a_piece) (active until a23_31_stop), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a23_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a23_30_watch_for_a_piece, a23_33_watch_for_the_cut) (active until a23_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a23_33_watch_for_the_cut, a23_35_watch_for_a_piece) (active until a23_36_stop), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a23_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a23_35_watch_for_a_piece, a23_38_watch_for_the_cut) (active until a23_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a23_38_watch_for_the_cut, a23_40_watch_for_a_piece) (active until a23_41_stop), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a23_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a23_40_watch_for_a_piece, a23_43_watch_for_the_cut) (active until a23_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a23_43_watch_for_the_cut, a23_45_watch_for_a_piece) (active until a23_46_stop), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a23_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a23_45_watch_for_a_piece, a23_48_watch_for_the_cut) (active until a23_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a23_48_watch_for_the_cut, a23_50_watch_for_a_piece) (active until a23_51_stop), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a23_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a23_50_watch_for_a_piece, a23_53_watch_for_the_cut) (active until a23_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a23_56_wait), window 1..
;   the task ends at tick a23_1_race_end
(define-fun alt_23 () Bool
 (and (>= a23_2_yarn_sleeve (+ 0 10))
     (<= a23_2_yarn_sleeve (+ 0 10))
     (<= a23_3_stop a23_2_yarn_sleeve)
     (<= a23_3_stop a23_1_race_end)
     (or (= a23_3_stop a23_2_yarn_sleeve) (= a23_3_stop a23_1_race_end))
     (>= a23_4_knit_sleeve (+ a23_2_yarn_sleeve 30))
     (<= a23_4_knit_sleeve (+ a23_2_yarn_sleeve 30))
     (<= a23_5_stop a23_4_knit_sleeve)
     (<= a23_5_stop a23_1_race_end)
     (or (= a23_5_stop a23_4_knit_sleeve) (= a23_5_stop a23_1_race_end))
     (>= a23_6_cut (+ a23_4_knit_sleeve 5))
     (<= a23_6_cut (+ a23_4_knit_sleeve 5))
     (<= a23_7_stop a23_6_cut)
     (<= a23_7_stop a23_1_race_end)
     (or (= a23_7_stop a23_6_cut) (= a23_7_stop a23_1_race_end))
     (>= a23_8_knit_sleeve (+ a23_6_cut 30))
     (<= a23_8_knit_sleeve (+ a23_6_cut 30))
     (<= a23_9_stop a23_8_knit_sleeve)
     (<= a23_9_stop a23_1_race_end)
     (or (= a23_9_stop a23_8_knit_sleeve) (= a23_9_stop a23_1_race_end))
     (>= a23_10_cut (+ a23_8_knit_sleeve 5))
     (<= a23_10_cut (+ a23_8_knit_sleeve 5))
     (<= a23_11_stop a23_10_cut)
     (<= a23_11_stop a23_1_race_end)
     (or (= a23_11_stop a23_10_cut) (= a23_11_stop a23_1_race_end))
     (>= a23_12_yarn_body (+ a23_10_cut 10))
     (<= a23_12_yarn_body (+ a23_10_cut 10))
     (<= a23_13_stop a23_12_yarn_body)
     (<= a23_13_stop a23_1_race_end)
     (or (= a23_13_stop a23_12_yarn_body) (= a23_13_stop a23_1_race_end))
     (>= a23_14_knit_body (+ a23_12_yarn_body 50))
     (<= a23_14_knit_body (+ a23_12_yarn_body 50))
     (<= a23_15_stop a23_14_knit_body)
     (<= a23_15_stop a23_1_race_end)
     (or (= a23_15_stop a23_14_knit_body) (= a23_15_stop a23_1_race_end))
     (>= a23_16_cut (+ a23_14_knit_body 5))
     (<= a23_16_cut (+ a23_14_knit_body 5))
     (<= a23_17_stop a23_16_cut)
     (<= a23_17_stop a23_1_race_end)
     (or (= a23_17_stop a23_16_cut) (= a23_17_stop a23_1_race_end))
     (>= a23_18_yarn_collar (+ a23_16_cut 10))
     (<= a23_18_yarn_collar (+ a23_16_cut 10))
     (<= a23_19_stop a23_18_yarn_collar)
     (<= a23_19_stop a23_1_race_end)
     (or (= a23_19_stop a23_18_yarn_collar) (= a23_19_stop a23_1_race_end))
     (>= a23_20_knit_collar (+ a23_18_yarn_collar 20))
     (<= a23_20_knit_collar (+ a23_18_yarn_collar 20))
     (<= a23_21_stop a23_20_knit_collar)
     (<= a23_21_stop a23_1_race_end)
     (or (= a23_21_stop a23_20_knit_collar) (= a23_21_stop a23_1_race_end))
     (>= a23_22_cut (+ a23_20_knit_collar 5))
     (<= a23_22_cut (+ a23_20_knit_collar 5))
     (<= a23_23_stop a23_22_cut)
     (<= a23_23_stop a23_1_race_end)
     (or (= a23_23_stop a23_22_cut) (= a23_23_stop a23_1_race_end))
     (>= a23_24_yarn_body (+ a23_22_cut 10))
     (<= a23_24_yarn_body (+ a23_22_cut 10))
     (<= a23_25_stop a23_24_yarn_body)
     (<= a23_25_stop a23_1_race_end)
     (or (= a23_25_stop a23_24_yarn_body) (= a23_25_stop a23_1_race_end))
     (>= a23_26_knit_body (+ a23_24_yarn_body 50))
     (<= a23_26_knit_body (+ a23_24_yarn_body 50))
     (<= a23_27_stop a23_26_knit_body)
     (<= a23_27_stop a23_1_race_end)
     (or (= a23_27_stop a23_26_knit_body) (= a23_27_stop a23_1_race_end))
     (>= a23_28_cut (+ a23_26_knit_body 5))
     (<= a23_28_cut (+ a23_26_knit_body 5))
     (<= a23_29_stop a23_28_cut)
     (<= a23_29_stop a23_1_race_end)
     (or (= a23_29_stop a23_28_cut) (= a23_29_stop a23_1_race_end))
     (>= a23_30_watch_for_a_piece (+ 0 1))
     (<= a23_31_stop a23_30_watch_for_a_piece)
     (<= a23_31_stop a23_1_race_end)
     (or (= a23_31_stop a23_30_watch_for_a_piece)
         (= a23_31_stop a23_1_race_end))
     (<= a23_32_stop (+ a23_30_watch_for_a_piece 1))
     (<= a23_32_stop (+ a23_1_race_end 1))
     (or (= a23_32_stop (+ a23_30_watch_for_a_piece 1))
         (= a23_32_stop (+ a23_1_race_end 1)))
     (>= a23_33_watch_for_the_cut (+ a23_30_watch_for_a_piece 1))
     (<= a23_34_stop a23_33_watch_for_the_cut)
     (<= a23_34_stop a23_1_race_end)
     (or (= a23_34_stop a23_33_watch_for_the_cut)
         (= a23_34_stop a23_1_race_end))
     (>= a23_35_watch_for_a_piece (+ a23_33_watch_for_the_cut 1))
     (<= a23_36_stop a23_35_watch_for_a_piece)
     (<= a23_36_stop a23_1_race_end)
     (or (= a23_36_stop a23_35_watch_for_a_piece)
         (= a23_36_stop a23_1_race_end))
     (<= a23_37_stop (+ a23_35_watch_for_a_piece 1))
     (<= a23_37_stop (+ a23_1_race_end 1))
     (or (= a23_37_stop (+ a23_35_watch_for_a_piece 1))
         (= a23_37_stop (+ a23_1_race_end 1)))
     (>= a23_38_watch_for_the_cut (+ a23_35_watch_for_a_piece 1))
     (<= a23_39_stop a23_38_watch_for_the_cut)
     (<= a23_39_stop a23_1_race_end)
     (or (= a23_39_stop a23_38_watch_for_the_cut)
         (= a23_39_stop a23_1_race_end))
     (>= a23_40_watch_for_a_piece (+ a23_38_watch_for_the_cut 1))
     (<= a23_41_stop a23_40_watch_for_a_piece)
     (<= a23_41_stop a23_1_race_end)
     (or (= a23_41_stop a23_40_watch_for_a_piece)
         (= a23_41_stop a23_1_race_end))
     (<= a23_42_stop (+ a23_40_watch_for_a_piece 1))
     (<= a23_42_stop (+ a23_1_race_end 1))
     (or (= a23_42_stop (+ a23_40_watch_for_a_piece 1))
         (= a23_42_stop (+ a23_1_race_end 1)))
     (>= a23_43_watch_for_the_cut (+ a23_40_watch_for_a_piece 1))
     (<= a23_44_stop a23_43_watch_for_the_cut)
     (<= a23_44_stop a23_1_race_end)
     (or (= a23_44_stop a23_43_watch_for_the_cut)
         (= a23_44_stop a23_1_race_end))
     (>= a23_45_watch_for_a_piece (+ a23_43_watch_for_the_cut 1))
     (<= a23_46_stop a23_45_watch_for_a_piece)
     (<= a23_46_stop a23_1_race_end)
     (or (= a23_46_stop a23_45_watch_for_a_piece)
         (= a23_46_stop a23_1_race_end))
     (<= a23_47_stop (+ a23_45_watch_for_a_piece 1))
     (<= a23_47_stop (+ a23_1_race_end 1))
     (or (= a23_47_stop (+ a23_45_watch_for_a_piece 1))
         (= a23_47_stop (+ a23_1_race_end 1)))
     (>= a23_48_watch_for_the_cut (+ a23_45_watch_for_a_piece 1))
     (<= a23_49_stop a23_48_watch_for_the_cut)
     (<= a23_49_stop a23_1_race_end)
     (or (= a23_49_stop a23_48_watch_for_the_cut)
         (= a23_49_stop a23_1_race_end))
     (>= a23_50_watch_for_a_piece (+ a23_48_watch_for_the_cut 1))
     (<= a23_51_stop a23_50_watch_for_a_piece)
     (<= a23_51_stop a23_1_race_end)
     (or (= a23_51_stop a23_50_watch_for_a_piece)
         (= a23_51_stop a23_1_race_end))
     (<= a23_52_stop (+ a23_50_watch_for_a_piece 1))
     (<= a23_52_stop (+ a23_1_race_end 1))
     (or (= a23_52_stop (+ a23_50_watch_for_a_piece 1))
         (= a23_52_stop (+ a23_1_race_end 1)))
     (>= a23_53_watch_for_the_cut (+ a23_50_watch_for_a_piece 1))
     (<= a23_54_stop a23_53_watch_for_the_cut)
     (<= a23_54_stop a23_1_race_end)
     (or (= a23_54_stop a23_53_watch_for_the_cut)
         (= a23_54_stop a23_1_race_end))
     (>= a23_55_both_end a23_28_cut)
     (>= a23_55_both_end a23_53_watch_for_the_cut)
     (or (= a23_55_both_end a23_28_cut)
         (= a23_55_both_end a23_53_watch_for_the_cut))
     (>= a23_56_wait (+ 0 1))
     (= a23_1_race_end a23_56_wait)
     (> a23_55_both_end a23_1_race_end)))

; alternative 24 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a24_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a24_2_yarn_sleeve, a24_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a24_3_knit_sleeve, a24_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a24_4_cut, a24_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a24_5_knit_sleeve, a24_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a24_6_cut, a24_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a24_7_yarn_body, a24_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a24_8_knit_body, a24_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a24_9_cut, a24_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a24_10_yarn_collar, a24_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a24_11_knit_collar, a24_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a24_12_cut, a24_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a24_13_yarn_body, a24_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a24_14_knit_body, a24_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a24_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a24_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a24_16_watch_for_a_piece, a24_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a24_17_watch_for_the_cut, a24_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a24_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a24_18_watch_for_a_piece, a24_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a24_19_watch_for_the_cut, a24_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a24_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a24_20_watch_for_a_piece, a24_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a24_21_watch_for_the_cut, a24_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a24_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a24_22_watch_for_a_piece, a24_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a24_23_watch_for_the_cut, a24_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a24_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a24_24_watch_for_a_piece, a24_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a24_27_wait) (active until a24_28_stop), window 1..
;   the task ends at tick a24_1_race_end
(define-fun alt_24 () Bool
 (and (>= a24_2_yarn_sleeve (+ 0 10))
     (<= a24_2_yarn_sleeve (+ 0 10))
     (>= a24_3_knit_sleeve (+ a24_2_yarn_sleeve 30))
     (<= a24_3_knit_sleeve (+ a24_2_yarn_sleeve 30))
     (>= a24_4_cut (+ a24_3_knit_sleeve 5))
     (<= a24_4_cut (+ a24_3_knit_sleeve 5))
     (>= a24_5_knit_sleeve (+ a24_4_cut 30))
     (<= a24_5_knit_sleeve (+ a24_4_cut 30))
     (>= a24_6_cut (+ a24_5_knit_sleeve 5))
     (<= a24_6_cut (+ a24_5_knit_sleeve 5))
     (>= a24_7_yarn_body (+ a24_6_cut 10))
     (<= a24_7_yarn_body (+ a24_6_cut 10))
     (>= a24_8_knit_body (+ a24_7_yarn_body 50))
     (<= a24_8_knit_body (+ a24_7_yarn_body 50))
     (>= a24_9_cut (+ a24_8_knit_body 5))
     (<= a24_9_cut (+ a24_8_knit_body 5))
     (>= a24_10_yarn_collar (+ a24_9_cut 10))
     (<= a24_10_yarn_collar (+ a24_9_cut 10))
     (>= a24_11_knit_collar (+ a24_10_yarn_collar 20))
     (<= a24_11_knit_collar (+ a24_10_yarn_collar 20))
     (>= a24_12_cut (+ a24_11_knit_collar 5))
     (<= a24_12_cut (+ a24_11_knit_collar 5))
     (>= a24_13_yarn_body (+ a24_12_cut 10))
     (<= a24_13_yarn_body (+ a24_12_cut 10))
     (>= a24_14_knit_body (+ a24_13_yarn_body 50))
     (<= a24_14_knit_body (+ a24_13_yarn_body 50))
     (>= a24_15_cut (+ a24_14_knit_body 5))
     (<= a24_15_cut (+ a24_14_knit_body 5))
     (>= a24_16_watch_for_a_piece (+ 0 1))
     (>= a24_17_watch_for_the_cut (+ a24_16_watch_for_a_piece 1))
     (>= a24_18_watch_for_a_piece (+ a24_17_watch_for_the_cut 1))
     (>= a24_19_watch_for_the_cut (+ a24_18_watch_for_a_piece 1))
     (>= a24_20_watch_for_a_piece (+ a24_19_watch_for_the_cut 1))
     (>= a24_21_watch_for_the_cut (+ a24_20_watch_for_a_piece 1))
     (>= a24_22_watch_for_a_piece (+ a24_21_watch_for_the_cut 1))
     (>= a24_23_watch_for_the_cut (+ a24_22_watch_for_a_piece 1))
     (>= a24_24_watch_for_a_piece (+ a24_23_watch_for_the_cut 1))
     (>= a24_25_watch_for_the_cut (+ a24_24_watch_for_a_piece 1))
     (>= a24_26_both_end a24_15_cut)
     (>= a24_26_both_end a24_25_watch_for_the_cut)
     (or (= a24_26_both_end a24_15_cut)
         (= a24_26_both_end a24_25_watch_for_the_cut))
     (>= a24_27_wait (+ 0 1))
     (<= a24_28_stop a24_27_wait)
     (<= a24_28_stop a24_1_race_end)
     (or (= a24_28_stop a24_27_wait) (= a24_28_stop a24_1_race_end))
     (= a24_1_race_end a24_26_both_end)
     (>= a24_27_wait a24_1_race_end)))

; alternative 25 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a25_2_yarn_sleeve) (active until a25_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a25_2_yarn_sleeve, a25_4_knit_sleeve) (active until a25_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a25_4_knit_sleeve, a25_6_cut) (active until a25_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a25_6_cut, a25_8_knit_sleeve) (active until a25_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a25_8_knit_sleeve, a25_10_cut) (active until a25_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a25_10_cut, a25_12_yarn_body) (active until a25_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a25_12_yarn_body, a25_14_knit_body) (active until a25_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a25_14_knit_body, a25_16_cut) (active until a25_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a25_16_cut, a25_18_yarn_collar) (active until a25_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a25_18_yarn_collar, a25_20_knit_collar) (active until a25_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a25_20_knit_collar, a25_22_cut) (active until a25_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a25_22_cut, a25_24_yarn_body) (active until a25_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a25_24_yarn_body, a25_26_knit_body) (active until a25_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a25_26_knit_body, a25_28_cut) (active until a25_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a25_30_watch_for_a_piece) (active until a25_31_stop), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a25_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a25_30_watch_for_a_piece, a25_33_watch_for_the_cut) (active until a25_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a25_33_watch_for_the_cut, a25_35_watch_for_a_piece) (active until a25_36_stop), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a25_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a25_35_watch_for_a_piece, a25_38_watch_for_the_cut) (active until a25_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a25_38_watch_for_the_cut, a25_40_watch_for_a_piece) (active until a25_41_stop), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a25_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a25_40_watch_for_a_piece, a25_43_watch_for_the_cut) (active until a25_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a25_43_watch_for_the_cut, a25_45_watch_for_a_piece) (active until a25_46_stop), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a25_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a25_45_watch_for_a_piece, a25_48_watch_for_the_cut) (active until a25_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a25_48_watch_for_the_cut, a25_50_watch_for_a_piece) (active until a25_51_stop), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a25_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a25_50_watch_for_a_piece, a25_53_watch_for_the_cut) (active until a25_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a25_56_wait), window 1..
;   the task ends at tick a25_1_race_end
(define-fun alt_25 () Bool
 (and (>= a25_2_yarn_sleeve (+ 0 10))
     (<= a25_2_yarn_sleeve (+ 0 10))
     (<= a25_3_stop a25_2_yarn_sleeve)
     (<= a25_3_stop a25_1_race_end)
     (or (= a25_3_stop a25_2_yarn_sleeve) (= a25_3_stop a25_1_race_end))
     (>= a25_4_knit_sleeve (+ a25_2_yarn_sleeve 30))
     (<= a25_4_knit_sleeve (+ a25_2_yarn_sleeve 30))
     (<= a25_5_stop a25_4_knit_sleeve)
     (<= a25_5_stop a25_1_race_end)
     (or (= a25_5_stop a25_4_knit_sleeve) (= a25_5_stop a25_1_race_end))
     (>= a25_6_cut (+ a25_4_knit_sleeve 5))
     (<= a25_6_cut (+ a25_4_knit_sleeve 5))
     (<= a25_7_stop a25_6_cut)
     (<= a25_7_stop a25_1_race_end)
     (or (= a25_7_stop a25_6_cut) (= a25_7_stop a25_1_race_end))
     (>= a25_8_knit_sleeve (+ a25_6_cut 30))
     (<= a25_8_knit_sleeve (+ a25_6_cut 30))
     (<= a25_9_stop a25_8_knit_sleeve)
     (<= a25_9_stop a25_1_race_end)
     (or (= a25_9_stop a25_8_knit_sleeve) (= a25_9_stop a25_1_race_end))
     (>= a25_10_cut (+ a25_8_knit_sleeve 5))
     (<= a25_10_cut (+ a25_8_knit_sleeve 5))
     (<= a25_11_stop a25_10_cut)
     (<= a25_11_stop a25_1_race_end)
     (or (= a25_11_stop a25_10_cut) (= a25_11_stop a25_1_race_end))
     (>= a25_12_yarn_body (+ a25_10_cut 10))
     (<= a25_12_yarn_body (+ a25_10_cut 10))
     (<= a25_13_stop a25_12_yarn_body)
     (<= a25_13_stop a25_1_race_end)
     (or (= a25_13_stop a25_12_yarn_body) (= a25_13_stop a25_1_race_end))
     (>= a25_14_knit_body (+ a25_12_yarn_body 50))
     (<= a25_14_knit_body (+ a25_12_yarn_body 50))
     (<= a25_15_stop a25_14_knit_body)
     (<= a25_15_stop a25_1_race_end)
     (or (= a25_15_stop a25_14_knit_body) (= a25_15_stop a25_1_race_end))
     (>= a25_16_cut (+ a25_14_knit_body 5))
     (<= a25_16_cut (+ a25_14_knit_body 5))
     (<= a25_17_stop a25_16_cut)
     (<= a25_17_stop a25_1_race_end)
     (or (= a25_17_stop a25_16_cut) (= a25_17_stop a25_1_race_end))
     (>= a25_18_yarn_collar (+ a25_16_cut 10))
     (<= a25_18_yarn_collar (+ a25_16_cut 10))
     (<= a25_19_stop a25_18_yarn_collar)
     (<= a25_19_stop a25_1_race_end)
     (or (= a25_19_stop a25_18_yarn_collar) (= a25_19_stop a25_1_race_end))
     (>= a25_20_knit_collar (+ a25_18_yarn_collar 20))
     (<= a25_20_knit_collar (+ a25_18_yarn_collar 20))
     (<= a25_21_stop a25_20_knit_collar)
     (<= a25_21_stop a25_1_race_end)
     (or (= a25_21_stop a25_20_knit_collar) (= a25_21_stop a25_1_race_end))
     (>= a25_22_cut (+ a25_20_knit_collar 5))
     (<= a25_22_cut (+ a25_20_knit_collar 5))
     (<= a25_23_stop a25_22_cut)
     (<= a25_23_stop a25_1_race_end)
     (or (= a25_23_stop a25_22_cut) (= a25_23_stop a25_1_race_end))
     (>= a25_24_yarn_body (+ a25_22_cut 10))
     (<= a25_24_yarn_body (+ a25_22_cut 10))
     (<= a25_25_stop a25_24_yarn_body)
     (<= a25_25_stop a25_1_race_end)
     (or (= a25_25_stop a25_24_yarn_body) (= a25_25_stop a25_1_race_end))
     (>= a25_26_knit_body (+ a25_24_yarn_body 50))
     (<= a25_26_knit_body (+ a25_24_yarn_body 50))
     (<= a25_27_stop a25_26_knit_body)
     (<= a25_27_stop a25_1_race_end)
     (or (= a25_27_stop a25_26_knit_body) (= a25_27_stop a25_1_race_end))
     (>= a25_28_cut (+ a25_26_knit_body 5))
     (<= a25_28_cut (+ a25_26_knit_body 5))
     (<= a25_29_stop a25_28_cut)
     (<= a25_29_stop a25_1_race_end)
     (or (= a25_29_stop a25_28_cut) (= a25_29_stop a25_1_race_end))
     (>= a25_30_watch_for_a_piece (+ 0 1))
     (<= a25_31_stop a25_30_watch_for_a_piece)
     (<= a25_31_stop a25_1_race_end)
     (or (= a25_31_stop a25_30_watch_for_a_piece)
         (= a25_31_stop a25_1_race_end))
     (<= a25_32_stop (+ a25_30_watch_for_a_piece 1))
     (<= a25_32_stop (+ a25_1_race_end 1))
     (or (= a25_32_stop (+ a25_30_watch_for_a_piece 1))
         (= a25_32_stop (+ a25_1_race_end 1)))
     (>= a25_33_watch_for_the_cut (+ a25_30_watch_for_a_piece 1))
     (<= a25_34_stop a25_33_watch_for_the_cut)
     (<= a25_34_stop a25_1_race_end)
     (or (= a25_34_stop a25_33_watch_for_the_cut)
         (= a25_34_stop a25_1_race_end))
     (>= a25_35_watch_for_a_piece (+ a25_33_watch_for_the_cut 1))
     (<= a25_36_stop a25_35_watch_for_a_piece)
     (<= a25_36_stop a25_1_race_end)
     (or (= a25_36_stop a25_35_watch_for_a_piece)
         (= a25_36_stop a25_1_race_end))
     (<= a25_37_stop (+ a25_35_watch_for_a_piece 1))
     (<= a25_37_stop (+ a25_1_race_end 1))
     (or (= a25_37_stop (+ a25_35_watch_for_a_piece 1))
         (= a25_37_stop (+ a25_1_race_end 1)))
     (>= a25_38_watch_for_the_cut (+ a25_35_watch_for_a_piece 1))
     (<= a25_39_stop a25_38_watch_for_the_cut)
     (<= a25_39_stop a25_1_race_end)
     (or (= a25_39_stop a25_38_watch_for_the_cut)
         (= a25_39_stop a25_1_race_end))
     (>= a25_40_watch_for_a_piece (+ a25_38_watch_for_the_cut 1))
     (<= a25_41_stop a25_40_watch_for_a_piece)
     (<= a25_41_stop a25_1_race_end)
     (or (= a25_41_stop a25_40_watch_for_a_piece)
         (= a25_41_stop a25_1_race_end))
     (<= a25_42_stop (+ a25_40_watch_for_a_piece 1))
     (<= a25_42_stop (+ a25_1_race_end 1))
     (or (= a25_42_stop (+ a25_40_watch_for_a_piece 1))
         (= a25_42_stop (+ a25_1_race_end 1)))
     (>= a25_43_watch_for_the_cut (+ a25_40_watch_for_a_piece 1))
     (<= a25_44_stop a25_43_watch_for_the_cut)
     (<= a25_44_stop a25_1_race_end)
     (or (= a25_44_stop a25_43_watch_for_the_cut)
         (= a25_44_stop a25_1_race_end))
     (>= a25_45_watch_for_a_piece (+ a25_43_watch_for_the_cut 1))
     (<= a25_46_stop a25_45_watch_for_a_piece)
     (<= a25_46_stop a25_1_race_end)
     (or (= a25_46_stop a25_45_watch_for_a_piece)
         (= a25_46_stop a25_1_race_end))
     (<= a25_47_stop (+ a25_45_watch_for_a_piece 1))
     (<= a25_47_stop (+ a25_1_race_end 1))
     (or (= a25_47_stop (+ a25_45_watch_for_a_piece 1))
         (= a25_47_stop (+ a25_1_race_end 1)))
     (>= a25_48_watch_for_the_cut (+ a25_45_watch_for_a_piece 1))
     (<= a25_49_stop a25_48_watch_for_the_cut)
     (<= a25_49_stop a25_1_race_end)
     (or (= a25_49_stop a25_48_watch_for_the_cut)
         (= a25_49_stop a25_1_race_end))
     (>= a25_50_watch_for_a_piece (+ a25_48_watch_for_the_cut 1))
     (<= a25_51_stop a25_50_watch_for_a_piece)
     (<= a25_51_stop a25_1_race_end)
     (or (= a25_51_stop a25_50_watch_for_a_piece)
         (= a25_51_stop a25_1_race_end))
     (<= a25_52_stop (+ a25_50_watch_for_a_piece 1))
     (<= a25_52_stop (+ a25_1_race_end 1))
     (or (= a25_52_stop (+ a25_50_watch_for_a_piece 1))
         (= a25_52_stop (+ a25_1_race_end 1)))
     (>= a25_53_watch_for_the_cut (+ a25_50_watch_for_a_piece 1))
     (<= a25_54_stop a25_53_watch_for_the_cut)
     (<= a25_54_stop a25_1_race_end)
     (or (= a25_54_stop a25_53_watch_for_the_cut)
         (= a25_54_stop a25_1_race_end))
     (>= a25_55_both_end a25_28_cut)
     (>= a25_55_both_end a25_53_watch_for_the_cut)
     (or (= a25_55_both_end a25_28_cut)
         (= a25_55_both_end a25_53_watch_for_the_cut))
     (>= a25_56_wait (+ 0 1))
     (= a25_1_race_end a25_56_wait)
     (> a25_55_both_end a25_1_race_end)))

; alternative 26 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a26_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a26_2_yarn_sleeve, a26_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a26_3_knit_sleeve, a26_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a26_4_cut, a26_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a26_5_knit_sleeve, a26_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a26_6_cut, a26_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a26_7_yarn_body, a26_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a26_8_knit_body, a26_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a26_9_cut, a26_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a26_10_yarn_collar, a26_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a26_11_knit_collar, a26_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a26_12_cut, a26_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a26_13_yarn_body, a26_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a26_14_knit_body, a26_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a26_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a26_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a26_16_watch_for_a_piece, a26_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a26_17_watch_for_the_cut, a26_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a26_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a26_18_watch_for_a_piece, a26_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a26_19_watch_for_the_cut, a26_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a26_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a26_20_watch_for_a_piece, a26_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a26_21_watch_for_the_cut, a26_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a26_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a26_22_watch_for_a_piece, a26_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a26_23_watch_for_the_cut, a26_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a26_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a26_24_watch_for_a_piece, a26_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a26_27_wait) (active until a26_28_stop), window 1..
;   the task ends at tick a26_1_race_end
(define-fun alt_26 () Bool
 (and (>= a26_2_yarn_sleeve (+ 0 10))
     (<= a26_2_yarn_sleeve (+ 0 10))
     (>= a26_3_knit_sleeve (+ a26_2_yarn_sleeve 30))
     (<= a26_3_knit_sleeve (+ a26_2_yarn_sleeve 30))
     (>= a26_4_cut (+ a26_3_knit_sleeve 5))
     (<= a26_4_cut (+ a26_3_knit_sleeve 5))
     (>= a26_5_knit_sleeve (+ a26_4_cut 30))
     (<= a26_5_knit_sleeve (+ a26_4_cut 30))
     (>= a26_6_cut (+ a26_5_knit_sleeve 5))
     (<= a26_6_cut (+ a26_5_knit_sleeve 5))
     (>= a26_7_yarn_body (+ a26_6_cut 10))
     (<= a26_7_yarn_body (+ a26_6_cut 10))
     (>= a26_8_knit_body (+ a26_7_yarn_body 50))
     (<= a26_8_knit_body (+ a26_7_yarn_body 50))
     (>= a26_9_cut (+ a26_8_knit_body 5))
     (<= a26_9_cut (+ a26_8_knit_body 5))
     (>= a26_10_yarn_collar (+ a26_9_cut 10))
     (<= a26_10_yarn_collar (+ a26_9_cut 10))
     (>= a26_11_knit_collar (+ a26_10_yarn_collar 20))
     (<= a26_11_knit_collar (+ a26_10_yarn_collar 20))
     (>= a26_12_cut (+ a26_11_knit_collar 5))
     (<= a26_12_cut (+ a26_11_knit_collar 5))
     (>= a26_13_yarn_body (+ a26_12_cut 10))
     (<= a26_13_yarn_body (+ a26_12_cut 10))
     (>= a26_14_knit_body (+ a26_13_yarn_body 50))
     (<= a26_14_knit_body (+ a26_13_yarn_body 50))
     (>= a26_15_cut (+ a26_14_knit_body 5))
     (<= a26_15_cut (+ a26_14_knit_body 5))
     (>= a26_16_watch_for_a_piece (+ 0 1))
     (>= a26_17_watch_for_the_cut (+ a26_16_watch_for_a_piece 1))
     (>= a26_18_watch_for_a_piece (+ a26_17_watch_for_the_cut 1))
     (>= a26_19_watch_for_the_cut (+ a26_18_watch_for_a_piece 1))
     (>= a26_20_watch_for_a_piece (+ a26_19_watch_for_the_cut 1))
     (>= a26_21_watch_for_the_cut (+ a26_20_watch_for_a_piece 1))
     (>= a26_22_watch_for_a_piece (+ a26_21_watch_for_the_cut 1))
     (>= a26_23_watch_for_the_cut (+ a26_22_watch_for_a_piece 1))
     (>= a26_24_watch_for_a_piece (+ a26_23_watch_for_the_cut 1))
     (>= a26_25_watch_for_the_cut (+ a26_24_watch_for_a_piece 1))
     (>= a26_26_both_end a26_15_cut)
     (>= a26_26_both_end a26_25_watch_for_the_cut)
     (or (= a26_26_both_end a26_15_cut)
         (= a26_26_both_end a26_25_watch_for_the_cut))
     (>= a26_27_wait (+ 0 1))
     (<= a26_28_stop a26_27_wait)
     (<= a26_28_stop a26_1_race_end)
     (or (= a26_28_stop a26_27_wait) (= a26_28_stop a26_1_race_end))
     (= a26_1_race_end a26_26_both_end)
     (>= a26_27_wait a26_1_race_end)))

; alternative 27 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a27_2_yarn_sleeve) (active until a27_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a27_2_yarn_sleeve, a27_4_knit_sleeve) (active until a27_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a27_4_knit_sleeve, a27_6_cut) (active until a27_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a27_6_cut, a27_8_knit_sleeve) (active until a27_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a27_8_knit_sleeve, a27_10_cut) (active until a27_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a27_10_cut, a27_12_yarn_body) (active until a27_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a27_12_yarn_body, a27_14_knit_body) (active until a27_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a27_14_knit_body, a27_16_cut) (active until a27_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a27_16_cut, a27_18_yarn_collar) (active until a27_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a27_18_yarn_collar, a27_20_knit_collar) (active until a27_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a27_20_knit_collar, a27_22_cut) (active until a27_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a27_22_cut, a27_24_yarn_body) (active until a27_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a27_24_yarn_body, a27_26_knit_body) (active until a27_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a27_26_knit_body, a27_28_cut) (active until a27_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a27_30_watch_for_a_piece) (active until a27_31_stop), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a27_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a27_30_watch_for_a_piece, a27_33_watch_for_the_cut) (active until a27_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a27_33_watch_for_the_cut, a27_35_watch_for_a_piece) (active until a27_36_stop), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a27_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a27_35_watch_for_a_piece, a27_38_watch_for_the_cut) (active until a27_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a27_38_watch_for_the_cut, a27_40_watch_for_a_piece) (active until a27_41_stop), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a27_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a27_40_watch_for_a_piece, a27_43_watch_for_the_cut) (active until a27_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a27_43_watch_for_the_cut, a27_45_watch_for_a_piece) (active until a27_46_stop), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a27_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a27_45_watch_for_a_piece, a27_48_watch_for_the_cut) (active until a27_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a27_48_watch_for_the_cut, a27_50_watch_for_a_piece) (active until a27_51_stop), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a27_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a27_50_watch_for_a_piece, a27_53_watch_for_the_cut) (active until a27_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a27_56_wait), window 1..
;   the task ends at tick a27_1_race_end
(define-fun alt_27 () Bool
 (and (>= a27_2_yarn_sleeve (+ 0 10))
     (<= a27_2_yarn_sleeve (+ 0 10))
     (<= a27_3_stop a27_2_yarn_sleeve)
     (<= a27_3_stop a27_1_race_end)
     (or (= a27_3_stop a27_2_yarn_sleeve) (= a27_3_stop a27_1_race_end))
     (>= a27_4_knit_sleeve (+ a27_2_yarn_sleeve 30))
     (<= a27_4_knit_sleeve (+ a27_2_yarn_sleeve 30))
     (<= a27_5_stop a27_4_knit_sleeve)
     (<= a27_5_stop a27_1_race_end)
     (or (= a27_5_stop a27_4_knit_sleeve) (= a27_5_stop a27_1_race_end))
     (>= a27_6_cut (+ a27_4_knit_sleeve 5))
     (<= a27_6_cut (+ a27_4_knit_sleeve 5))
     (<= a27_7_stop a27_6_cut)
     (<= a27_7_stop a27_1_race_end)
     (or (= a27_7_stop a27_6_cut) (= a27_7_stop a27_1_race_end))
     (>= a27_8_knit_sleeve (+ a27_6_cut 30))
     (<= a27_8_knit_sleeve (+ a27_6_cut 30))
     (<= a27_9_stop a27_8_knit_sleeve)
     (<= a27_9_stop a27_1_race_end)
     (or (= a27_9_stop a27_8_knit_sleeve) (= a27_9_stop a27_1_race_end))
     (>= a27_10_cut (+ a27_8_knit_sleeve 5))
     (<= a27_10_cut (+ a27_8_knit_sleeve 5))
     (<= a27_11_stop a27_10_cut)
     (<= a27_11_stop a27_1_race_end)
     (or (= a27_11_stop a27_10_cut) (= a27_11_stop a27_1_race_end))
     (>= a27_12_yarn_body (+ a27_10_cut 10))
     (<= a27_12_yarn_body (+ a27_10_cut 10))
     (<= a27_13_stop a27_12_yarn_body)
     (<= a27_13_stop a27_1_race_end)
     (or (= a27_13_stop a27_12_yarn_body) (= a27_13_stop a27_1_race_end))
     (>= a27_14_knit_body (+ a27_12_yarn_body 50))
     (<= a27_14_knit_body (+ a27_12_yarn_body 50))
     (<= a27_15_stop a27_14_knit_body)
     (<= a27_15_stop a27_1_race_end)
     (or (= a27_15_stop a27_14_knit_body) (= a27_15_stop a27_1_race_end))
     (>= a27_16_cut (+ a27_14_knit_body 5))
     (<= a27_16_cut (+ a27_14_knit_body 5))
     (<= a27_17_stop a27_16_cut)
     (<= a27_17_stop a27_1_race_end)
     (or (= a27_17_stop a27_16_cut) (= a27_17_stop a27_1_race_end))
     (>= a27_18_yarn_collar (+ a27_16_cut 10))
     (<= a27_18_yarn_collar (+ a27_16_cut 10))
     (<= a27_19_stop a27_18_yarn_collar)
     (<= a27_19_stop a27_1_race_end)
     (or (= a27_19_stop a27_18_yarn_collar) (= a27_19_stop a27_1_race_end))
     (>= a27_20_knit_collar (+ a27_18_yarn_collar 20))
     (<= a27_20_knit_collar (+ a27_18_yarn_collar 20))
     (<= a27_21_stop a27_20_knit_collar)
     (<= a27_21_stop a27_1_race_end)
     (or (= a27_21_stop a27_20_knit_collar) (= a27_21_stop a27_1_race_end))
     (>= a27_22_cut (+ a27_20_knit_collar 5))
     (<= a27_22_cut (+ a27_20_knit_collar 5))
     (<= a27_23_stop a27_22_cut)
     (<= a27_23_stop a27_1_race_end)
     (or (= a27_23_stop a27_22_cut) (= a27_23_stop a27_1_race_end))
     (>= a27_24_yarn_body (+ a27_22_cut 10))
     (<= a27_24_yarn_body (+ a27_22_cut 10))
     (<= a27_25_stop a27_24_yarn_body)
     (<= a27_25_stop a27_1_race_end)
     (or (= a27_25_stop a27_24_yarn_body) (= a27_25_stop a27_1_race_end))
     (>= a27_26_knit_body (+ a27_24_yarn_body 50))
     (<= a27_26_knit_body (+ a27_24_yarn_body 50))
     (<= a27_27_stop a27_26_knit_body)
     (<= a27_27_stop a27_1_race_end)
     (or (= a27_27_stop a27_26_knit_body) (= a27_27_stop a27_1_race_end))
     (>= a27_28_cut (+ a27_26_knit_body 5))
     (<= a27_28_cut (+ a27_26_knit_body 5))
     (<= a27_29_stop a27_28_cut)
     (<= a27_29_stop a27_1_race_end)
     (or (= a27_29_stop a27_28_cut) (= a27_29_stop a27_1_race_end))
     (>= a27_30_watch_for_a_piece (+ 0 1))
     (<= a27_31_stop a27_30_watch_for_a_piece)
     (<= a27_31_stop a27_1_race_end)
     (or (= a27_31_stop a27_30_watch_for_a_piece)
         (= a27_31_stop a27_1_race_end))
     (<= a27_32_stop (+ a27_30_watch_for_a_piece 1))
     (<= a27_32_stop (+ a27_1_race_end 1))
     (or (= a27_32_stop (+ a27_30_watch_for_a_piece 1))
         (= a27_32_stop (+ a27_1_race_end 1)))
     (>= a27_33_watch_for_the_cut (+ a27_30_watch_for_a_piece 1))
     (<= a27_34_stop a27_33_watch_for_the_cut)
     (<= a27_34_stop a27_1_race_end)
     (or (= a27_34_stop a27_33_watch_for_the_cut)
         (= a27_34_stop a27_1_race_end))
     (>= a27_35_watch_for_a_piece (+ a27_33_watch_for_the_cut 1))
     (<= a27_36_stop a27_35_watch_for_a_piece)
     (<= a27_36_stop a27_1_race_end)
     (or (= a27_36_stop a27_35_watch_for_a_piece)
         (= a27_36_stop a27_1_race_end))
     (<= a27_37_stop (+ a27_35_watch_for_a_piece 1))
     (<= a27_37_stop (+ a27_1_race_end 1))
     (or (= a27_37_stop (+ a27_35_watch_for_a_piece 1))
         (= a27_37_stop (+ a27_1_race_end 1)))
     (>= a27_38_watch_for_the_cut (+ a27_35_watch_for_a_piece 1))
     (<= a27_39_stop a27_38_watch_for_the_cut)
     (<= a27_39_stop a27_1_race_end)
     (or (= a27_39_stop a27_38_watch_for_the_cut)
         (= a27_39_stop a27_1_race_end))
     (>= a27_40_watch_for_a_piece (+ a27_38_watch_for_the_cut 1))
     (<= a27_41_stop a27_40_watch_for_a_piece)
     (<= a27_41_stop a27_1_race_end)
     (or (= a27_41_stop a27_40_watch_for_a_piece)
         (= a27_41_stop a27_1_race_end))
     (<= a27_42_stop (+ a27_40_watch_for_a_piece 1))
     (<= a27_42_stop (+ a27_1_race_end 1))
     (or (= a27_42_stop (+ a27_40_watch_for_a_piece 1))
         (= a27_42_stop (+ a27_1_race_end 1)))
     (>= a27_43_watch_for_the_cut (+ a27_40_watch_for_a_piece 1))
     (<= a27_44_stop a27_43_watch_for_the_cut)
     (<= a27_44_stop a27_1_race_end)
     (or (= a27_44_stop a27_43_watch_for_the_cut)
         (= a27_44_stop a27_1_race_end))
     (>= a27_45_watch_for_a_piece (+ a27_43_watch_for_the_cut 1))
     (<= a27_46_stop a27_45_watch_for_a_piece)
     (<= a27_46_stop a27_1_race_end)
     (or (= a27_46_stop a27_45_watch_for_a_piece)
         (= a27_46_stop a27_1_race_end))
     (<= a27_47_stop (+ a27_45_watch_for_a_piece 1))
     (<= a27_47_stop (+ a27_1_race_end 1))
     (or (= a27_47_stop (+ a27_45_watch_for_a_piece 1))
         (= a27_47_stop (+ a27_1_race_end 1)))
     (>= a27_48_watch_for_the_cut (+ a27_45_watch_for_a_piece 1))
     (<= a27_49_stop a27_48_watch_for_the_cut)
     (<= a27_49_stop a27_1_race_end)
     (or (= a27_49_stop a27_48_watch_for_the_cut)
         (= a27_49_stop a27_1_race_end))
     (>= a27_50_watch_for_a_piece (+ a27_48_watch_for_the_cut 1))
     (<= a27_51_stop a27_50_watch_for_a_piece)
     (<= a27_51_stop a27_1_race_end)
     (or (= a27_51_stop a27_50_watch_for_a_piece)
         (= a27_51_stop a27_1_race_end))
     (<= a27_52_stop (+ a27_50_watch_for_a_piece 1))
     (<= a27_52_stop (+ a27_1_race_end 1))
     (or (= a27_52_stop (+ a27_50_watch_for_a_piece 1))
         (= a27_52_stop (+ a27_1_race_end 1)))
     (>= a27_53_watch_for_the_cut (+ a27_50_watch_for_a_piece 1))
     (<= a27_54_stop a27_53_watch_for_the_cut)
     (<= a27_54_stop a27_1_race_end)
     (or (= a27_54_stop a27_53_watch_for_the_cut)
         (= a27_54_stop a27_1_race_end))
     (>= a27_55_both_end a27_28_cut)
     (>= a27_55_both_end a27_53_watch_for_the_cut)
     (or (= a27_55_both_end a27_28_cut)
         (= a27_55_both_end a27_53_watch_for_the_cut))
     (>= a27_56_wait (+ 0 1))
     (= a27_1_race_end a27_56_wait)
     (> a27_55_both_end a27_1_race_end)))

; alternative 28 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a28_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a28_2_yarn_sleeve, a28_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a28_3_knit_sleeve, a28_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a28_4_cut, a28_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a28_5_knit_sleeve, a28_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a28_6_cut, a28_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a28_7_yarn_body, a28_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a28_8_knit_body, a28_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a28_9_cut, a28_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a28_10_yarn_collar, a28_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a28_11_knit_collar, a28_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a28_12_cut, a28_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a28_13_yarn_body, a28_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a28_14_knit_body, a28_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a28_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a28_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a28_16_watch_for_a_piece, a28_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a28_17_watch_for_the_cut, a28_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a28_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a28_18_watch_for_a_piece, a28_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a28_19_watch_for_the_cut, a28_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a28_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a28_20_watch_for_a_piece, a28_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a28_21_watch_for_the_cut, a28_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a28_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a28_22_watch_for_a_piece, a28_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a28_23_watch_for_the_cut, a28_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a28_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a28_24_watch_for_a_piece, a28_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a28_27_wait) (active until a28_28_stop), window 1..
;   the task ends at tick a28_1_race_end
(define-fun alt_28 () Bool
 (and (>= a28_2_yarn_sleeve (+ 0 10))
     (<= a28_2_yarn_sleeve (+ 0 10))
     (>= a28_3_knit_sleeve (+ a28_2_yarn_sleeve 30))
     (<= a28_3_knit_sleeve (+ a28_2_yarn_sleeve 30))
     (>= a28_4_cut (+ a28_3_knit_sleeve 5))
     (<= a28_4_cut (+ a28_3_knit_sleeve 5))
     (>= a28_5_knit_sleeve (+ a28_4_cut 30))
     (<= a28_5_knit_sleeve (+ a28_4_cut 30))
     (>= a28_6_cut (+ a28_5_knit_sleeve 5))
     (<= a28_6_cut (+ a28_5_knit_sleeve 5))
     (>= a28_7_yarn_body (+ a28_6_cut 10))
     (<= a28_7_yarn_body (+ a28_6_cut 10))
     (>= a28_8_knit_body (+ a28_7_yarn_body 50))
     (<= a28_8_knit_body (+ a28_7_yarn_body 50))
     (>= a28_9_cut (+ a28_8_knit_body 5))
     (<= a28_9_cut (+ a28_8_knit_body 5))
     (>= a28_10_yarn_collar (+ a28_9_cut 10))
     (<= a28_10_yarn_collar (+ a28_9_cut 10))
     (>= a28_11_knit_collar (+ a28_10_yarn_collar 20))
     (<= a28_11_knit_collar (+ a28_10_yarn_collar 20))
     (>= a28_12_cut (+ a28_11_knit_collar 5))
     (<= a28_12_cut (+ a28_11_knit_collar 5))
     (>= a28_13_yarn_body (+ a28_12_cut 10))
     (<= a28_13_yarn_body (+ a28_12_cut 10))
     (>= a28_14_knit_body (+ a28_13_yarn_body 50))
     (<= a28_14_knit_body (+ a28_13_yarn_body 50))
     (>= a28_15_cut (+ a28_14_knit_body 5))
     (<= a28_15_cut (+ a28_14_knit_body 5))
     (>= a28_16_watch_for_a_piece (+ 0 1))
     (>= a28_17_watch_for_the_cut (+ a28_16_watch_for_a_piece 1))
     (>= a28_18_watch_for_a_piece (+ a28_17_watch_for_the_cut 1))
     (>= a28_19_watch_for_the_cut (+ a28_18_watch_for_a_piece 1))
     (>= a28_20_watch_for_a_piece (+ a28_19_watch_for_the_cut 1))
     (>= a28_21_watch_for_the_cut (+ a28_20_watch_for_a_piece 1))
     (>= a28_22_watch_for_a_piece (+ a28_21_watch_for_the_cut 1))
     (>= a28_23_watch_for_the_cut (+ a28_22_watch_for_a_piece 1))
     (>= a28_24_watch_for_a_piece (+ a28_23_watch_for_the_cut 1))
     (>= a28_25_watch_for_the_cut (+ a28_24_watch_for_a_piece 1))
     (>= a28_26_both_end a28_15_cut)
     (>= a28_26_both_end a28_25_watch_for_the_cut)
     (or (= a28_26_both_end a28_15_cut)
         (= a28_26_both_end a28_25_watch_for_the_cut))
     (>= a28_27_wait (+ 0 1))
     (<= a28_28_stop a28_27_wait)
     (<= a28_28_stop a28_1_race_end)
     (or (= a28_28_stop a28_27_wait) (= a28_28_stop a28_1_race_end))
     (= a28_1_race_end a28_26_both_end)
     (>= a28_27_wait a28_1_race_end)))

; alternative 29 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a29_2_yarn_sleeve) (active until a29_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a29_2_yarn_sleeve, a29_4_knit_sleeve) (active until a29_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a29_4_knit_sleeve, a29_6_cut) (active until a29_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a29_6_cut, a29_8_knit_sleeve) (active until a29_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a29_8_knit_sleeve, a29_10_cut) (active until a29_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a29_10_cut, a29_12_yarn_body) (active until a29_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a29_12_yarn_body, a29_14_knit_body) (active until a29_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a29_14_knit_body, a29_16_cut) (active until a29_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a29_16_cut, a29_18_yarn_collar) (active until a29_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a29_18_yarn_collar, a29_20_knit_collar) (active until a29_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a29_20_knit_collar, a29_22_cut) (active until a29_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a29_22_cut, a29_24_yarn_body) (active until a29_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a29_24_yarn_body, a29_26_knit_body) (active until a29_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a29_26_knit_body, a29_28_cut) (active until a29_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a29_30_watch_for_a_piece) (active until a29_31_stop), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a29_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a29_30_watch_for_a_piece, a29_33_watch_for_the_cut) (active until a29_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a29_33_watch_for_the_cut, a29_35_watch_for_a_piece) (active until a29_36_stop), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a29_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a29_35_watch_for_a_piece, a29_38_watch_for_the_cut) (active until a29_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a29_38_watch_for_the_cut, a29_40_watch_for_a_piece) (active until a29_41_stop), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a29_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a29_40_watch_for_a_piece, a29_43_watch_for_the_cut) (active until a29_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a29_43_watch_for_the_cut, a29_45_watch_for_a_piece) (active until a29_46_stop), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a29_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a29_45_watch_for_a_piece, a29_48_watch_for_the_cut) (active until a29_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a29_48_watch_for_the_cut, a29_50_watch_for_a_piece) (active until a29_51_stop), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a29_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a29_50_watch_for_a_piece, a29_53_watch_for_the_cut) (active until a29_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a29_56_wait), window 1..
;   the task ends at tick a29_1_race_end
(define-fun alt_29 () Bool
 (and (>= a29_2_yarn_sleeve (+ 0 10))
     (<= a29_2_yarn_sleeve (+ 0 10))
     (<= a29_3_stop a29_2_yarn_sleeve)
     (<= a29_3_stop a29_1_race_end)
     (or (= a29_3_stop a29_2_yarn_sleeve) (= a29_3_stop a29_1_race_end))
     (>= a29_4_knit_sleeve (+ a29_2_yarn_sleeve 30))
     (<= a29_4_knit_sleeve (+ a29_2_yarn_sleeve 30))
     (<= a29_5_stop a29_4_knit_sleeve)
     (<= a29_5_stop a29_1_race_end)
     (or (= a29_5_stop a29_4_knit_sleeve) (= a29_5_stop a29_1_race_end))
     (>= a29_6_cut (+ a29_4_knit_sleeve 5))
     (<= a29_6_cut (+ a29_4_knit_sleeve 5))
     (<= a29_7_stop a29_6_cut)
     (<= a29_7_stop a29_1_race_end)
     (or (= a29_7_stop a29_6_cut) (= a29_7_stop a29_1_race_end))
     (>= a29_8_knit_sleeve (+ a29_6_cut 30))
     (<= a29_8_knit_sleeve (+ a29_6_cut 30))
     (<= a29_9_stop a29_8_knit_sleeve)
     (<= a29_9_stop a29_1_race_end)
     (or (= a29_9_stop a29_8_knit_sleeve) (= a29_9_stop a29_1_race_end))
     (>= a29_10_cut (+ a29_8_knit_sleeve 5))
     (<= a29_10_cut (+ a29_8_knit_sleeve 5))
     (<= a29_11_stop a29_10_cut)
     (<= a29_11_stop a29_1_race_end)
     (or (= a29_11_stop a29_10_cut) (= a29_11_stop a29_1_race_end))
     (>= a29_12_yarn_body (+ a29_10_cut 10))
     (<= a29_12_yarn_body (+ a29_10_cut 10))
     (<= a29_13_stop a29_12_yarn_body)
     (<= a29_13_stop a29_1_race_end)
     (or (= a29_13_stop a29_12_yarn_body) (= a29_13_stop a29_1_race_end))
     (>= a29_14_knit_body (+ a29_12_yarn_body 50))
     (<= a29_14_knit_body (+ a29_12_yarn_body 50))
     (<= a29_15_stop a29_14_knit_body)
     (<= a29_15_stop a29_1_race_end)
     (or (= a29_15_stop a29_14_knit_body) (= a29_15_stop a29_1_race_end))
     (>= a29_16_cut (+ a29_14_knit_body 5))
     (<= a29_16_cut (+ a29_14_knit_body 5))
     (<= a29_17_stop a29_16_cut)
     (<= a29_17_stop a29_1_race_end)
     (or (= a29_17_stop a29_16_cut) (= a29_17_stop a29_1_race_end))
     (>= a29_18_yarn_collar (+ a29_16_cut 10))
     (<= a29_18_yarn_collar (+ a29_16_cut 10))
     (<= a29_19_stop a29_18_yarn_collar)
     (<= a29_19_stop a29_1_race_end)
     (or (= a29_19_stop a29_18_yarn_collar) (= a29_19_stop a29_1_race_end))
     (>= a29_20_knit_collar (+ a29_18_yarn_collar 20))
     (<= a29_20_knit_collar (+ a29_18_yarn_collar 20))
     (<= a29_21_stop a29_20_knit_collar)
     (<= a29_21_stop a29_1_race_end)
     (or (= a29_21_stop a29_20_knit_collar) (= a29_21_stop a29_1_race_end))
     (>= a29_22_cut (+ a29_20_knit_collar 5))
     (<= a29_22_cut (+ a29_20_knit_collar 5))
     (<= a29_23_stop a29_22_cut)
     (<= a29_23_stop a29_1_race_end)
     (or (= a29_23_stop a29_22_cut) (= a29_23_stop a29_1_race_end))
     (>= a29_24_yarn_body (+ a29_22_cut 10))
     (<= a29_24_yarn_body (+ a29_22_cut 10))
     (<= a29_25_stop a29_24_yarn_body)
     (<= a29_25_stop a29_1_race_end)
     (or (= a29_25_stop a29_24_yarn_body) (= a29_25_stop a29_1_race_end))
     (>= a29_26_knit_body (+ a29_24_yarn_body 50))
     (<= a29_26_knit_body (+ a29_24_yarn_body 50))
     (<= a29_27_stop a29_26_knit_body)
     (<= a29_27_stop a29_1_race_end)
     (or (= a29_27_stop a29_26_knit_body) (= a29_27_stop a29_1_race_end))
     (>= a29_28_cut (+ a29_26_knit_body 5))
     (<= a29_28_cut (+ a29_26_knit_body 5))
     (<= a29_29_stop a29_28_cut)
     (<= a29_29_stop a29_1_race_end)
     (or (= a29_29_stop a29_28_cut) (= a29_29_stop a29_1_race_end))
     (>= a29_30_watch_for_a_piece (+ 0 1))
     (<= a29_31_stop a29_30_watch_for_a_piece)
     (<= a29_31_stop a29_1_race_end)
     (or (= a29_31_stop a29_30_watch_for_a_piece)
         (= a29_31_stop a29_1_race_end))
     (<= a29_32_stop (+ a29_30_watch_for_a_piece 1))
     (<= a29_32_stop (+ a29_1_race_end 1))
     (or (= a29_32_stop (+ a29_30_watch_for_a_piece 1))
         (= a29_32_stop (+ a29_1_race_end 1)))
     (>= a29_33_watch_for_the_cut (+ a29_30_watch_for_a_piece 1))
     (<= a29_34_stop a29_33_watch_for_the_cut)
     (<= a29_34_stop a29_1_race_end)
     (or (= a29_34_stop a29_33_watch_for_the_cut)
         (= a29_34_stop a29_1_race_end))
     (>= a29_35_watch_for_a_piece (+ a29_33_watch_for_the_cut 1))
     (<= a29_36_stop a29_35_watch_for_a_piece)
     (<= a29_36_stop a29_1_race_end)
     (or (= a29_36_stop a29_35_watch_for_a_piece)
         (= a29_36_stop a29_1_race_end))
     (<= a29_37_stop (+ a29_35_watch_for_a_piece 1))
     (<= a29_37_stop (+ a29_1_race_end 1))
     (or (= a29_37_stop (+ a29_35_watch_for_a_piece 1))
         (= a29_37_stop (+ a29_1_race_end 1)))
     (>= a29_38_watch_for_the_cut (+ a29_35_watch_for_a_piece 1))
     (<= a29_39_stop a29_38_watch_for_the_cut)
     (<= a29_39_stop a29_1_race_end)
     (or (= a29_39_stop a29_38_watch_for_the_cut)
         (= a29_39_stop a29_1_race_end))
     (>= a29_40_watch_for_a_piece (+ a29_38_watch_for_the_cut 1))
     (<= a29_41_stop a29_40_watch_for_a_piece)
     (<= a29_41_stop a29_1_race_end)
     (or (= a29_41_stop a29_40_watch_for_a_piece)
         (= a29_41_stop a29_1_race_end))
     (<= a29_42_stop (+ a29_40_watch_for_a_piece 1))
     (<= a29_42_stop (+ a29_1_race_end 1))
     (or (= a29_42_stop (+ a29_40_watch_for_a_piece 1))
         (= a29_42_stop (+ a29_1_race_end 1)))
     (>= a29_43_watch_for_the_cut (+ a29_40_watch_for_a_piece 1))
     (<= a29_44_stop a29_43_watch_for_the_cut)
     (<= a29_44_stop a29_1_race_end)
     (or (= a29_44_stop a29_43_watch_for_the_cut)
         (= a29_44_stop a29_1_race_end))
     (>= a29_45_watch_for_a_piece (+ a29_43_watch_for_the_cut 1))
     (<= a29_46_stop a29_45_watch_for_a_piece)
     (<= a29_46_stop a29_1_race_end)
     (or (= a29_46_stop a29_45_watch_for_a_piece)
         (= a29_46_stop a29_1_race_end))
     (<= a29_47_stop (+ a29_45_watch_for_a_piece 1))
     (<= a29_47_stop (+ a29_1_race_end 1))
     (or (= a29_47_stop (+ a29_45_watch_for_a_piece 1))
         (= a29_47_stop (+ a29_1_race_end 1)))
     (>= a29_48_watch_for_the_cut (+ a29_45_watch_for_a_piece 1))
     (<= a29_49_stop a29_48_watch_for_the_cut)
     (<= a29_49_stop a29_1_race_end)
     (or (= a29_49_stop a29_48_watch_for_the_cut)
         (= a29_49_stop a29_1_race_end))
     (>= a29_50_watch_for_a_piece (+ a29_48_watch_for_the_cut 1))
     (<= a29_51_stop a29_50_watch_for_a_piece)
     (<= a29_51_stop a29_1_race_end)
     (or (= a29_51_stop a29_50_watch_for_a_piece)
         (= a29_51_stop a29_1_race_end))
     (<= a29_52_stop (+ a29_50_watch_for_a_piece 1))
     (<= a29_52_stop (+ a29_1_race_end 1))
     (or (= a29_52_stop (+ a29_50_watch_for_a_piece 1))
         (= a29_52_stop (+ a29_1_race_end 1)))
     (>= a29_53_watch_for_the_cut (+ a29_50_watch_for_a_piece 1))
     (<= a29_54_stop a29_53_watch_for_the_cut)
     (<= a29_54_stop a29_1_race_end)
     (or (= a29_54_stop a29_53_watch_for_the_cut)
         (= a29_54_stop a29_1_race_end))
     (>= a29_55_both_end a29_28_cut)
     (>= a29_55_both_end a29_53_watch_for_the_cut)
     (or (= a29_55_both_end a29_28_cut)
         (= a29_55_both_end a29_53_watch_for_the_cut))
     (>= a29_56_wait (+ 0 1))
     (= a29_1_race_end a29_56_wait)
     (> a29_55_both_end a29_1_race_end)))

; alternative 30 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a30_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a30_2_yarn_sleeve, a30_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a30_3_knit_sleeve, a30_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a30_4_cut, a30_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a30_5_knit_sleeve, a30_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a30_6_cut, a30_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a30_7_yarn_body, a30_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a30_8_knit_body, a30_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a30_9_cut, a30_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a30_10_yarn_collar, a30_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a30_11_knit_collar, a30_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a30_12_cut, a30_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a30_13_yarn_body, a30_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a30_14_knit_body, a30_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a30_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a30_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a30_16_watch_for_a_piece, a30_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a30_17_watch_for_the_cut, a30_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a30_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a30_18_watch_for_a_piece, a30_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a30_19_watch_for_the_cut, a30_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a30_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a30_20_watch_for_a_piece, a30_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a30_21_watch_for_the_cut, a30_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a30_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a30_22_watch_for_a_piece, a30_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a30_23_watch_for_the_cut, a30_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a30_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a30_24_watch_for_a_piece, a30_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a30_27_wait) (active until a30_28_stop), window 1..
;   the task ends at tick a30_1_race_end
(define-fun alt_30 () Bool
 (and (>= a30_2_yarn_sleeve (+ 0 10))
     (<= a30_2_yarn_sleeve (+ 0 10))
     (>= a30_3_knit_sleeve (+ a30_2_yarn_sleeve 30))
     (<= a30_3_knit_sleeve (+ a30_2_yarn_sleeve 30))
     (>= a30_4_cut (+ a30_3_knit_sleeve 5))
     (<= a30_4_cut (+ a30_3_knit_sleeve 5))
     (>= a30_5_knit_sleeve (+ a30_4_cut 30))
     (<= a30_5_knit_sleeve (+ a30_4_cut 30))
     (>= a30_6_cut (+ a30_5_knit_sleeve 5))
     (<= a30_6_cut (+ a30_5_knit_sleeve 5))
     (>= a30_7_yarn_body (+ a30_6_cut 10))
     (<= a30_7_yarn_body (+ a30_6_cut 10))
     (>= a30_8_knit_body (+ a30_7_yarn_body 50))
     (<= a30_8_knit_body (+ a30_7_yarn_body 50))
     (>= a30_9_cut (+ a30_8_knit_body 5))
     (<= a30_9_cut (+ a30_8_knit_body 5))
     (>= a30_10_yarn_collar (+ a30_9_cut 10))
     (<= a30_10_yarn_collar (+ a30_9_cut 10))
     (>= a30_11_knit_collar (+ a30_10_yarn_collar 20))
     (<= a30_11_knit_collar (+ a30_10_yarn_collar 20))
     (>= a30_12_cut (+ a30_11_knit_collar 5))
     (<= a30_12_cut (+ a30_11_knit_collar 5))
     (>= a30_13_yarn_body (+ a30_12_cut 10))
     (<= a30_13_yarn_body (+ a30_12_cut 10))
     (>= a30_14_knit_body (+ a30_13_yarn_body 50))
     (<= a30_14_knit_body (+ a30_13_yarn_body 50))
     (>= a30_15_cut (+ a30_14_knit_body 5))
     (<= a30_15_cut (+ a30_14_knit_body 5))
     (>= a30_16_watch_for_a_piece (+ 0 1))
     (>= a30_17_watch_for_the_cut (+ a30_16_watch_for_a_piece 1))
     (>= a30_18_watch_for_a_piece (+ a30_17_watch_for_the_cut 1))
     (>= a30_19_watch_for_the_cut (+ a30_18_watch_for_a_piece 1))
     (>= a30_20_watch_for_a_piece (+ a30_19_watch_for_the_cut 1))
     (>= a30_21_watch_for_the_cut (+ a30_20_watch_for_a_piece 1))
     (>= a30_22_watch_for_a_piece (+ a30_21_watch_for_the_cut 1))
     (>= a30_23_watch_for_the_cut (+ a30_22_watch_for_a_piece 1))
     (>= a30_24_watch_for_a_piece (+ a30_23_watch_for_the_cut 1))
     (>= a30_25_watch_for_the_cut (+ a30_24_watch_for_a_piece 1))
     (>= a30_26_both_end a30_15_cut)
     (>= a30_26_both_end a30_25_watch_for_the_cut)
     (or (= a30_26_both_end a30_15_cut)
         (= a30_26_both_end a30_25_watch_for_the_cut))
     (>= a30_27_wait (+ 0 1))
     (<= a30_28_stop a30_27_wait)
     (<= a30_28_stop a30_1_race_end)
     (or (= a30_28_stop a30_27_wait) (= a30_28_stop a30_1_race_end))
     (= a30_1_race_end a30_26_both_end)
     (>= a30_27_wait a30_1_race_end)))

; alternative 31 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a31_2_yarn_sleeve) (active until a31_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a31_2_yarn_sleeve, a31_4_knit_sleeve) (active until a31_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a31_4_knit_sleeve, a31_6_cut) (active until a31_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a31_6_cut, a31_8_knit_sleeve) (active until a31_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a31_8_knit_sleeve, a31_10_cut) (active until a31_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a31_10_cut, a31_12_yarn_body) (active until a31_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a31_12_yarn_body, a31_14_knit_body) (active until a31_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a31_14_knit_body, a31_16_cut) (active until a31_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a31_16_cut, a31_18_yarn_collar) (active until a31_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a31_18_yarn_collar, a31_20_knit_collar) (active until a31_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a31_20_knit_collar, a31_22_cut) (active until a31_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a31_22_cut, a31_24_yarn_body) (active until a31_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a31_24_yarn_body, a31_26_knit_body) (active until a31_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a31_26_knit_body, a31_28_cut) (active until a31_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a31_30_watch_for_a_piece) (active until a31_31_stop), window 1..
;   #16 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a31_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a31_30_watch_for_a_piece, a31_33_watch_for_the_cut) (active until a31_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a31_33_watch_for_the_cut, a31_35_watch_for_a_piece) (active until a31_36_stop), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a31_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a31_35_watch_for_a_piece, a31_38_watch_for_the_cut) (active until a31_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a31_38_watch_for_the_cut, a31_40_watch_for_a_piece) (active until a31_41_stop), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a31_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a31_40_watch_for_a_piece, a31_43_watch_for_the_cut) (active until a31_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a31_43_watch_for_the_cut, a31_45_watch_for_a_piece) (active until a31_46_stop), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a31_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a31_45_watch_for_a_piece, a31_48_watch_for_the_cut) (active until a31_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a31_48_watch_for_the_cut, a31_50_watch_for_a_piece) (active until a31_51_stop), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a31_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a31_50_watch_for_a_piece, a31_53_watch_for_the_cut) (active until a31_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a31_56_wait), window 1..
;   the task ends at tick a31_1_race_end
(define-fun alt_31 () Bool
 (and (>= a31_2_yarn_sleeve (+ 0 10))
     (<= a31_2_yarn_sleeve (+ 0 10))
     (<= a31_3_stop a31_2_yarn_sleeve)
     (<= a31_3_stop a31_1_race_end)
     (or (= a31_3_stop a31_2_yarn_sleeve) (= a31_3_stop a31_1_race_end))
     (>= a31_4_knit_sleeve (+ a31_2_yarn_sleeve 30))
     (<= a31_4_knit_sleeve (+ a31_2_yarn_sleeve 30))
     (<= a31_5_stop a31_4_knit_sleeve)
     (<= a31_5_stop a31_1_race_end)
     (or (= a31_5_stop a31_4_knit_sleeve) (= a31_5_stop a31_1_race_end))
     (>= a31_6_cut (+ a31_4_knit_sleeve 5))
     (<= a31_6_cut (+ a31_4_knit_sleeve 5))
     (<= a31_7_stop a31_6_cut)
     (<= a31_7_stop a31_1_race_end)
     (or (= a31_7_stop a31_6_cut) (= a31_7_stop a31_1_race_end))
     (>= a31_8_knit_sleeve (+ a31_6_cut 30))
     (<= a31_8_knit_sleeve (+ a31_6_cut 30))
     (<= a31_9_stop a31_8_knit_sleeve)
     (<= a31_9_stop a31_1_race_end)
     (or (= a31_9_stop a31_8_knit_sleeve) (= a31_9_stop a31_1_race_end))
     (>= a31_10_cut (+ a31_8_knit_sleeve 5))
     (<= a31_10_cut (+ a31_8_knit_sleeve 5))
     (<= a31_11_stop a31_10_cut)
     (<= a31_11_stop a31_1_race_end)
     (or (= a31_11_stop a31_10_cut) (= a31_11_stop a31_1_race_end))
     (>= a31_12_yarn_body (+ a31_10_cut 10))
     (<= a31_12_yarn_body (+ a31_10_cut 10))
     (<= a31_13_stop a31_12_yarn_body)
     (<= a31_13_stop a31_1_race_end)
     (or (= a31_13_stop a31_12_yarn_body) (= a31_13_stop a31_1_race_end))
     (>= a31_14_knit_body (+ a31_12_yarn_body 50))
     (<= a31_14_knit_body (+ a31_12_yarn_body 50))
     (<= a31_15_stop a31_14_knit_body)
     (<= a31_15_stop a31_1_race_end)
     (or (= a31_15_stop a31_14_knit_body) (= a31_15_stop a31_1_race_end))
     (>= a31_16_cut (+ a31_14_knit_body 5))
     (<= a31_16_cut (+ a31_14_knit_body 5))
     (<= a31_17_stop a31_16_cut)
     (<= a31_17_stop a31_1_race_end)
     (or (= a31_17_stop a31_16_cut) (= a31_17_stop a31_1_race_end))
     (>= a31_18_yarn_collar (+ a31_16_cut 10))
     (<= a31_18_yarn_collar (+ a31_16_cut 10))
     (<= a31_19_stop a31_18_yarn_collar)
     (<= a31_19_stop a31_1_race_end)
     (or (= a31_19_stop a31_18_yarn_collar) (= a31_19_stop a31_1_race_end))
     (>= a31_20_knit_collar (+ a31_18_yarn_collar 20))
     (<= a31_20_knit_collar (+ a31_18_yarn_collar 20))
     (<= a31_21_stop a31_20_knit_collar)
     (<= a31_21_stop a31_1_race_end)
     (or (= a31_21_stop a31_20_knit_collar) (= a31_21_stop a31_1_race_end))
     (>= a31_22_cut (+ a31_20_knit_collar 5))
     (<= a31_22_cut (+ a31_20_knit_collar 5))
     (<= a31_23_stop a31_22_cut)
     (<= a31_23_stop a31_1_race_end)
     (or (= a31_23_stop a31_22_cut) (= a31_23_stop a31_1_race_end))
     (>= a31_24_yarn_body (+ a31_22_cut 10))
     (<= a31_24_yarn_body (+ a31_22_cut 10))
     (<= a31_25_stop a31_24_yarn_body)
     (<= a31_25_stop a31_1_race_end)
     (or (= a31_25_stop a31_24_yarn_body) (= a31_25_stop a31_1_race_end))
     (>= a31_26_knit_body (+ a31_24_yarn_body 50))
     (<= a31_26_knit_body (+ a31_24_yarn_body 50))
     (<= a31_27_stop a31_26_knit_body)
     (<= a31_27_stop a31_1_race_end)
     (or (= a31_27_stop a31_26_knit_body) (= a31_27_stop a31_1_race_end))
     (>= a31_28_cut (+ a31_26_knit_body 5))
     (<= a31_28_cut (+ a31_26_knit_body 5))
     (<= a31_29_stop a31_28_cut)
     (<= a31_29_stop a31_1_race_end)
     (or (= a31_29_stop a31_28_cut) (= a31_29_stop a31_1_race_end))
     (>= a31_30_watch_for_a_piece (+ 0 1))
     (<= a31_31_stop a31_30_watch_for_a_piece)
     (<= a31_31_stop a31_1_race_end)
     (or (= a31_31_stop a31_30_watch_for_a_piece)
         (= a31_31_stop a31_1_race_end))
     (<= a31_32_stop (+ a31_30_watch_for_a_piece 1))
     (<= a31_32_stop (+ a31_1_race_end 1))
     (or (= a31_32_stop (+ a31_30_watch_for_a_piece 1))
         (= a31_32_stop (+ a31_1_race_end 1)))
     (>= a31_33_watch_for_the_cut (+ a31_30_watch_for_a_piece 1))
     (<= a31_34_stop a31_33_watch_for_the_cut)
     (<= a31_34_stop a31_1_race_end)
     (or (= a31_34_stop a31_33_watch_for_the_cut)
         (= a31_34_stop a31_1_race_end))
     (>= a31_35_watch_for_a_piece (+ a31_33_watch_for_the_cut 1))
     (<= a31_36_stop a31_35_watch_for_a_piece)
     (<= a31_36_stop a31_1_race_end)
     (or (= a31_36_stop a31_35_watch_for_a_piece)
         (= a31_36_stop a31_1_race_end))
     (<= a31_37_stop (+ a31_35_watch_for_a_piece 1))
     (<= a31_37_stop (+ a31_1_race_end 1))
     (or (= a31_37_stop (+ a31_35_watch_for_a_piece 1))
         (= a31_37_stop (+ a31_1_race_end 1)))
     (>= a31_38_watch_for_the_cut (+ a31_35_watch_for_a_piece 1))
     (<= a31_39_stop a31_38_watch_for_the_cut)
     (<= a31_39_stop a31_1_race_end)
     (or (= a31_39_stop a31_38_watch_for_the_cut)
         (= a31_39_stop a31_1_race_end))
     (>= a31_40_watch_for_a_piece (+ a31_38_watch_for_the_cut 1))
     (<= a31_41_stop a31_40_watch_for_a_piece)
     (<= a31_41_stop a31_1_race_end)
     (or (= a31_41_stop a31_40_watch_for_a_piece)
         (= a31_41_stop a31_1_race_end))
     (<= a31_42_stop (+ a31_40_watch_for_a_piece 1))
     (<= a31_42_stop (+ a31_1_race_end 1))
     (or (= a31_42_stop (+ a31_40_watch_for_a_piece 1))
         (= a31_42_stop (+ a31_1_race_end 1)))
     (>= a31_43_watch_for_the_cut (+ a31_40_watch_for_a_piece 1))
     (<= a31_44_stop a31_43_watch_for_the_cut)
     (<= a31_44_stop a31_1_race_end)
     (or (= a31_44_stop a31_43_watch_for_the_cut)
         (= a31_44_stop a31_1_race_end))
     (>= a31_45_watch_for_a_piece (+ a31_43_watch_for_the_cut 1))
     (<= a31_46_stop a31_45_watch_for_a_piece)
     (<= a31_46_stop a31_1_race_end)
     (or (= a31_46_stop a31_45_watch_for_a_piece)
         (= a31_46_stop a31_1_race_end))
     (<= a31_47_stop (+ a31_45_watch_for_a_piece 1))
     (<= a31_47_stop (+ a31_1_race_end 1))
     (or (= a31_47_stop (+ a31_45_watch_for_a_piece 1))
         (= a31_47_stop (+ a31_1_race_end 1)))
     (>= a31_48_watch_for_the_cut (+ a31_45_watch_for_a_piece 1))
     (<= a31_49_stop a31_48_watch_for_the_cut)
     (<= a31_49_stop a31_1_race_end)
     (or (= a31_49_stop a31_48_watch_for_the_cut)
         (= a31_49_stop a31_1_race_end))
     (>= a31_50_watch_for_a_piece (+ a31_48_watch_for_the_cut 1))
     (<= a31_51_stop a31_50_watch_for_a_piece)
     (<= a31_51_stop a31_1_race_end)
     (or (= a31_51_stop a31_50_watch_for_a_piece)
         (= a31_51_stop a31_1_race_end))
     (<= a31_52_stop (+ a31_50_watch_for_a_piece 1))
     (<= a31_52_stop (+ a31_1_race_end 1))
     (or (= a31_52_stop (+ a31_50_watch_for_a_piece 1))
         (= a31_52_stop (+ a31_1_race_end 1)))
     (>= a31_53_watch_for_the_cut (+ a31_50_watch_for_a_piece 1))
     (<= a31_54_stop a31_53_watch_for_the_cut)
     (<= a31_54_stop a31_1_race_end)
     (or (= a31_54_stop a31_53_watch_for_the_cut)
         (= a31_54_stop a31_1_race_end))
     (>= a31_55_both_end a31_28_cut)
     (>= a31_55_both_end a31_53_watch_for_the_cut)
     (or (= a31_55_both_end a31_28_cut)
         (= a31_55_both_end a31_53_watch_for_the_cut))
     (>= a31_56_wait (+ 0 1))
     (= a31_1_race_end a31_56_wait)
     (> a31_55_both_end a31_1_race_end)))

; alternative 32 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a32_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a32_2_yarn_sleeve, a32_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a32_3_knit_sleeve, a32_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a32_4_cut, a32_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a32_5_knit_sleeve, a32_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a32_6_cut, a32_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a32_7_yarn_body, a32_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a32_8_knit_body, a32_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a32_9_cut, a32_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a32_10_yarn_collar, a32_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a32_11_knit_collar, a32_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a32_12_cut, a32_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a32_13_yarn_body, a32_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a32_14_knit_body, a32_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a32_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a32_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a32_16_watch_for_a_piece, a32_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a32_17_watch_for_the_cut, a32_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a32_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a32_18_watch_for_a_piece, a32_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a32_19_watch_for_the_cut, a32_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a32_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a32_20_watch_for_a_piece, a32_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a32_21_watch_for_the_cut, a32_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a32_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a32_22_watch_for_a_piece, a32_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a32_23_watch_for_the_cut, a32_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a32_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a32_24_watch_for_a_piece, a32_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a32_27_wait) (active until a32_28_stop), window 1..
;   the task ends at tick a32_1_race_end
(define-fun alt_32 () Bool
 (and (>= a32_2_yarn_sleeve (+ 0 10))
     (<= a32_2_yarn_sleeve (+ 0 10))
     (>= a32_3_knit_sleeve (+ a32_2_yarn_sleeve 30))
     (<= a32_3_knit_sleeve (+ a32_2_yarn_sleeve 30))
     (>= a32_4_cut (+ a32_3_knit_sleeve 5))
     (<= a32_4_cut (+ a32_3_knit_sleeve 5))
     (>= a32_5_knit_sleeve (+ a32_4_cut 30))
     (<= a32_5_knit_sleeve (+ a32_4_cut 30))
     (>= a32_6_cut (+ a32_5_knit_sleeve 5))
     (<= a32_6_cut (+ a32_5_knit_sleeve 5))
     (>= a32_7_yarn_body (+ a32_6_cut 10))
     (<= a32_7_yarn_body (+ a32_6_cut 10))
     (>= a32_8_knit_body (+ a32_7_yarn_body 50))
     (<= a32_8_knit_body (+ a32_7_yarn_body 50))
     (>= a32_9_cut (+ a32_8_knit_body 5))
     (<= a32_9_cut (+ a32_8_knit_body 5))
     (>= a32_10_yarn_collar (+ a32_9_cut 10))
     (<= a32_10_yarn_collar (+ a32_9_cut 10))
     (>= a32_11_knit_collar (+ a32_10_yarn_collar 20))
     (<= a32_11_knit_collar (+ a32_10_yarn_collar 20))
     (>= a32_12_cut (+ a32_11_knit_collar 5))
     (<= a32_12_cut (+ a32_11_knit_collar 5))
     (>= a32_13_yarn_body (+ a32_12_cut 10))
     (<= a32_13_yarn_body (+ a32_12_cut 10))
     (>= a32_14_knit_body (+ a32_13_yarn_body 50))
     (<= a32_14_knit_body (+ a32_13_yarn_body 50))
     (>= a32_15_cut (+ a32_14_knit_body 5))
     (<= a32_15_cut (+ a32_14_knit_body 5))
     (>= a32_16_watch_for_a_piece (+ 0 1))
     (>= a32_17_watch_for_the_cut (+ a32_16_watch_for_a_piece 1))
     (>= a32_18_watch_for_a_piece (+ a32_17_watch_for_the_cut 1))
     (>= a32_19_watch_for_the_cut (+ a32_18_watch_for_a_piece 1))
     (>= a32_20_watch_for_a_piece (+ a32_19_watch_for_the_cut 1))
     (>= a32_21_watch_for_the_cut (+ a32_20_watch_for_a_piece 1))
     (>= a32_22_watch_for_a_piece (+ a32_21_watch_for_the_cut 1))
     (>= a32_23_watch_for_the_cut (+ a32_22_watch_for_a_piece 1))
     (>= a32_24_watch_for_a_piece (+ a32_23_watch_for_the_cut 1))
     (>= a32_25_watch_for_the_cut (+ a32_24_watch_for_a_piece 1))
     (>= a32_26_both_end a32_15_cut)
     (>= a32_26_both_end a32_25_watch_for_the_cut)
     (or (= a32_26_both_end a32_15_cut)
         (= a32_26_both_end a32_25_watch_for_the_cut))
     (>= a32_27_wait (+ 0 1))
     (<= a32_28_stop a32_27_wait)
     (<= a32_28_stop a32_1_race_end)
     (or (= a32_28_stop a32_27_wait) (= a32_28_stop a32_1_race_end))
     (= a32_1_race_end a32_26_both_end)
     (>= a32_27_wait a32_1_race_end)))

; alternative 33 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a33_2_yarn_sleeve) (active until a33_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a33_2_yarn_sleeve, a33_4_knit_sleeve) (active until a33_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a33_4_knit_sleeve, a33_6_cut) (active until a33_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a33_6_cut, a33_8_knit_sleeve) (active until a33_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a33_8_knit_sleeve, a33_10_cut) (active until a33_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a33_10_cut, a33_12_yarn_body) (active until a33_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a33_12_yarn_body, a33_14_knit_body) (active until a33_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a33_14_knit_body, a33_16_cut) (active until a33_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a33_16_cut, a33_18_yarn_collar) (active until a33_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a33_18_yarn_collar, a33_20_knit_collar) (active until a33_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a33_20_knit_collar, a33_22_cut) (active until a33_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a33_22_cut, a33_24_yarn_body) (active until a33_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a33_24_yarn_body, a33_26_knit_body) (active until a33_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a33_26_knit_body, a33_28_cut) (active until a33_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a33_30_watch_for_a_piece) (active until a33_31_stop), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a33_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a33_30_watch_for_a_piece, a33_33_watch_for_the_cut) (active until a33_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a33_33_watch_for_the_cut, a33_35_watch_for_a_piece) (active until a33_36_stop), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a33_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a33_35_watch_for_a_piece, a33_38_watch_for_the_cut) (active until a33_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a33_38_watch_for_the_cut, a33_40_watch_for_a_piece) (active until a33_41_stop), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a33_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a33_40_watch_for_a_piece, a33_43_watch_for_the_cut) (active until a33_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a33_43_watch_for_the_cut, a33_45_watch_for_a_piece) (active until a33_46_stop), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a33_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a33_45_watch_for_a_piece, a33_48_watch_for_the_cut) (active until a33_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a33_48_watch_for_the_cut, a33_50_watch_for_a_piece) (active until a33_51_stop), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a33_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a33_50_watch_for_a_piece, a33_53_watch_for_the_cut) (active until a33_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a33_56_wait), window 1..
;   the task ends at tick a33_1_race_end
(define-fun alt_33 () Bool
 (and (>= a33_2_yarn_sleeve (+ 0 10))
     (<= a33_2_yarn_sleeve (+ 0 10))
     (<= a33_3_stop a33_2_yarn_sleeve)
     (<= a33_3_stop a33_1_race_end)
     (or (= a33_3_stop a33_2_yarn_sleeve) (= a33_3_stop a33_1_race_end))
     (>= a33_4_knit_sleeve (+ a33_2_yarn_sleeve 30))
     (<= a33_4_knit_sleeve (+ a33_2_yarn_sleeve 30))
     (<= a33_5_stop a33_4_knit_sleeve)
     (<= a33_5_stop a33_1_race_end)
     (or (= a33_5_stop a33_4_knit_sleeve) (= a33_5_stop a33_1_race_end))
     (>= a33_6_cut (+ a33_4_knit_sleeve 5))
     (<= a33_6_cut (+ a33_4_knit_sleeve 5))
     (<= a33_7_stop a33_6_cut)
     (<= a33_7_stop a33_1_race_end)
     (or (= a33_7_stop a33_6_cut) (= a33_7_stop a33_1_race_end))
     (>= a33_8_knit_sleeve (+ a33_6_cut 30))
     (<= a33_8_knit_sleeve (+ a33_6_cut 30))
     (<= a33_9_stop a33_8_knit_sleeve)
     (<= a33_9_stop a33_1_race_end)
     (or (= a33_9_stop a33_8_knit_sleeve) (= a33_9_stop a33_1_race_end))
     (>= a33_10_cut (+ a33_8_knit_sleeve 5))
     (<= a33_10_cut (+ a33_8_knit_sleeve 5))
     (<= a33_11_stop a33_10_cut)
     (<= a33_11_stop a33_1_race_end)
     (or (= a33_11_stop a33_10_cut) (= a33_11_stop a33_1_race_end))
     (>= a33_12_yarn_body (+ a33_10_cut 10))
     (<= a33_12_yarn_body (+ a33_10_cut 10))
     (<= a33_13_stop a33_12_yarn_body)
     (<= a33_13_stop a33_1_race_end)
     (or (= a33_13_stop a33_12_yarn_body) (= a33_13_stop a33_1_race_end))
     (>= a33_14_knit_body (+ a33_12_yarn_body 50))
     (<= a33_14_knit_body (+ a33_12_yarn_body 50))
     (<= a33_15_stop a33_14_knit_body)
     (<= a33_15_stop a33_1_race_end)
     (or (= a33_15_stop a33_14_knit_body) (= a33_15_stop a33_1_race_end))
     (>= a33_16_cut (+ a33_14_knit_body 5))
     (<= a33_16_cut (+ a33_14_knit_body 5))
     (<= a33_17_stop a33_16_cut)
     (<= a33_17_stop a33_1_race_end)
     (or (= a33_17_stop a33_16_cut) (= a33_17_stop a33_1_race_end))
     (>= a33_18_yarn_collar (+ a33_16_cut 10))
     (<= a33_18_yarn_collar (+ a33_16_cut 10))
     (<= a33_19_stop a33_18_yarn_collar)
     (<= a33_19_stop a33_1_race_end)
     (or (= a33_19_stop a33_18_yarn_collar) (= a33_19_stop a33_1_race_end))
     (>= a33_20_knit_collar (+ a33_18_yarn_collar 20))
     (<= a33_20_knit_collar (+ a33_18_yarn_collar 20))
     (<= a33_21_stop a33_20_knit_collar)
     (<= a33_21_stop a33_1_race_end)
     (or (= a33_21_stop a33_20_knit_collar) (= a33_21_stop a33_1_race_end))
     (>= a33_22_cut (+ a33_20_knit_collar 5))
     (<= a33_22_cut (+ a33_20_knit_collar 5))
     (<= a33_23_stop a33_22_cut)
     (<= a33_23_stop a33_1_race_end)
     (or (= a33_23_stop a33_22_cut) (= a33_23_stop a33_1_race_end))
     (>= a33_24_yarn_body (+ a33_22_cut 10))
     (<= a33_24_yarn_body (+ a33_22_cut 10))
     (<= a33_25_stop a33_24_yarn_body)
     (<= a33_25_stop a33_1_race_end)
     (or (= a33_25_stop a33_24_yarn_body) (= a33_25_stop a33_1_race_end))
     (>= a33_26_knit_body (+ a33_24_yarn_body 50))
     (<= a33_26_knit_body (+ a33_24_yarn_body 50))
     (<= a33_27_stop a33_26_knit_body)
     (<= a33_27_stop a33_1_race_end)
     (or (= a33_27_stop a33_26_knit_body) (= a33_27_stop a33_1_race_end))
     (>= a33_28_cut (+ a33_26_knit_body 5))
     (<= a33_28_cut (+ a33_26_knit_body 5))
     (<= a33_29_stop a33_28_cut)
     (<= a33_29_stop a33_1_race_end)
     (or (= a33_29_stop a33_28_cut) (= a33_29_stop a33_1_race_end))
     (>= a33_30_watch_for_a_piece (+ 0 1))
     (<= a33_31_stop a33_30_watch_for_a_piece)
     (<= a33_31_stop a33_1_race_end)
     (or (= a33_31_stop a33_30_watch_for_a_piece)
         (= a33_31_stop a33_1_race_end))
     (<= a33_32_stop (+ a33_30_watch_for_a_piece 1))
     (<= a33_32_stop (+ a33_1_race_end 1))
     (or (= a33_32_stop (+ a33_30_watch_for_a_piece 1))
         (= a33_32_stop (+ a33_1_race_end 1)))
     (>= a33_33_watch_for_the_cut (+ a33_30_watch_for_a_piece 1))
     (<= a33_34_stop a33_33_watch_for_the_cut)
     (<= a33_34_stop a33_1_race_end)
     (or (= a33_34_stop a33_33_watch_for_the_cut)
         (= a33_34_stop a33_1_race_end))
     (>= a33_35_watch_for_a_piece (+ a33_33_watch_for_the_cut 1))
     (<= a33_36_stop a33_35_watch_for_a_piece)
     (<= a33_36_stop a33_1_race_end)
     (or (= a33_36_stop a33_35_watch_for_a_piece)
         (= a33_36_stop a33_1_race_end))
     (<= a33_37_stop (+ a33_35_watch_for_a_piece 1))
     (<= a33_37_stop (+ a33_1_race_end 1))
     (or (= a33_37_stop (+ a33_35_watch_for_a_piece 1))
         (= a33_37_stop (+ a33_1_race_end 1)))
     (>= a33_38_watch_for_the_cut (+ a33_35_watch_for_a_piece 1))
     (<= a33_39_stop a33_38_watch_for_the_cut)
     (<= a33_39_stop a33_1_race_end)
     (or (= a33_39_stop a33_38_watch_for_the_cut)
         (= a33_39_stop a33_1_race_end))
     (>= a33_40_watch_for_a_piece (+ a33_38_watch_for_the_cut 1))
     (<= a33_41_stop a33_40_watch_for_a_piece)
     (<= a33_41_stop a33_1_race_end)
     (or (= a33_41_stop a33_40_watch_for_a_piece)
         (= a33_41_stop a33_1_race_end))
     (<= a33_42_stop (+ a33_40_watch_for_a_piece 1))
     (<= a33_42_stop (+ a33_1_race_end 1))
     (or (= a33_42_stop (+ a33_40_watch_for_a_piece 1))
         (= a33_42_stop (+ a33_1_race_end 1)))
     (>= a33_43_watch_for_the_cut (+ a33_40_watch_for_a_piece 1))
     (<= a33_44_stop a33_43_watch_for_the_cut)
     (<= a33_44_stop a33_1_race_end)
     (or (= a33_44_stop a33_43_watch_for_the_cut)
         (= a33_44_stop a33_1_race_end))
     (>= a33_45_watch_for_a_piece (+ a33_43_watch_for_the_cut 1))
     (<= a33_46_stop a33_45_watch_for_a_piece)
     (<= a33_46_stop a33_1_race_end)
     (or (= a33_46_stop a33_45_watch_for_a_piece)
         (= a33_46_stop a33_1_race_end))
     (<= a33_47_stop (+ a33_45_watch_for_a_piece 1))
     (<= a33_47_stop (+ a33_1_race_end 1))
     (or (= a33_47_stop (+ a33_45_watch_for_a_piece 1))
         (= a33_47_stop (+ a33_1_race_end 1)))
     (>= a33_48_watch_for_the_cut (+ a33_45_watch_for_a_piece 1))
     (<= a33_49_stop a33_48_watch_for_the_cut)
     (<= a33_49_stop a33_1_race_end)
     (or (= a33_49_stop a33_48_watch_for_the_cut)
         (= a33_49_stop a33_1_race_end))
     (>= a33_50_watch_for_a_piece (+ a33_48_watch_for_the_cut 1))
     (<= a33_51_stop a33_50_watch_for_a_piece)
     (<= a33_51_stop a33_1_race_end)
     (or (= a33_51_stop a33_50_watch_for_a_piece)
         (= a33_51_stop a33_1_race_end))
     (<= a33_52_stop (+ a33_50_watch_for_a_piece 1))
     (<= a33_52_stop (+ a33_1_race_end 1))
     (or (= a33_52_stop (+ a33_50_watch_for_a_piece 1))
         (= a33_52_stop (+ a33_1_race_end 1)))
     (>= a33_53_watch_for_the_cut (+ a33_50_watch_for_a_piece 1))
     (<= a33_54_stop a33_53_watch_for_the_cut)
     (<= a33_54_stop a33_1_race_end)
     (or (= a33_54_stop a33_53_watch_for_the_cut)
         (= a33_54_stop a33_1_race_end))
     (>= a33_55_both_end a33_28_cut)
     (>= a33_55_both_end a33_53_watch_for_the_cut)
     (or (= a33_55_both_end a33_28_cut)
         (= a33_55_both_end a33_53_watch_for_the_cut))
     (>= a33_56_wait (+ 0 1))
     (= a33_1_race_end a33_56_wait)
     (> a33_55_both_end a33_1_race_end)))

; alternative 34 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a34_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a34_2_yarn_sleeve, a34_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a34_3_knit_sleeve, a34_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a34_4_cut, a34_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a34_5_knit_sleeve, a34_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a34_6_cut, a34_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a34_7_yarn_body, a34_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a34_8_knit_body, a34_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a34_9_cut, a34_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a34_10_yarn_collar, a34_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a34_11_knit_collar, a34_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a34_12_cut, a34_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a34_13_yarn_body, a34_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a34_14_knit_body, a34_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a34_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a34_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a34_16_watch_for_a_piece, a34_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a34_17_watch_for_the_cut, a34_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a34_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a34_18_watch_for_a_piece, a34_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a34_19_watch_for_the_cut, a34_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a34_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a34_20_watch_for_a_piece, a34_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a34_21_watch_for_the_cut, a34_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a34_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a34_22_watch_for_a_piece, a34_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a34_23_watch_for_the_cut, a34_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a34_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a34_24_watch_for_a_piece, a34_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a34_27_wait) (active until a34_28_stop), window 1..
;   the task ends at tick a34_1_race_end
(define-fun alt_34 () Bool
 (and (>= a34_2_yarn_sleeve (+ 0 10))
     (<= a34_2_yarn_sleeve (+ 0 10))
     (>= a34_3_knit_sleeve (+ a34_2_yarn_sleeve 30))
     (<= a34_3_knit_sleeve (+ a34_2_yarn_sleeve 30))
     (>= a34_4_cut (+ a34_3_knit_sleeve 5))
     (<= a34_4_cut (+ a34_3_knit_sleeve 5))
     (>= a34_5_knit_sleeve (+ a34_4_cut 30))
     (<= a34_5_knit_sleeve (+ a34_4_cut 30))
     (>= a34_6_cut (+ a34_5_knit_sleeve 5))
     (<= a34_6_cut (+ a34_5_knit_sleeve 5))
     (>= a34_7_yarn_body (+ a34_6_cut 10))
     (<= a34_7_yarn_body (+ a34_6_cut 10))
     (>= a34_8_knit_body (+ a34_7_yarn_body 50))
     (<= a34_8_knit_body (+ a34_7_yarn_body 50))
     (>= a34_9_cut (+ a34_8_knit_body 5))
     (<= a34_9_cut (+ a34_8_knit_body 5))
     (>= a34_10_yarn_collar (+ a34_9_cut 10))
     (<= a34_10_yarn_collar (+ a34_9_cut 10))
     (>= a34_11_knit_collar (+ a34_10_yarn_collar 20))
     (<= a34_11_knit_collar (+ a34_10_yarn_collar 20))
     (>= a34_12_cut (+ a34_11_knit_collar 5))
     (<= a34_12_cut (+ a34_11_knit_collar 5))
     (>= a34_13_yarn_body (+ a34_12_cut 10))
     (<= a34_13_yarn_body (+ a34_12_cut 10))
     (>= a34_14_knit_body (+ a34_13_yarn_body 50))
     (<= a34_14_knit_body (+ a34_13_yarn_body 50))
     (>= a34_15_cut (+ a34_14_knit_body 5))
     (<= a34_15_cut (+ a34_14_knit_body 5))
     (>= a34_16_watch_for_a_piece (+ 0 1))
     (>= a34_17_watch_for_the_cut (+ a34_16_watch_for_a_piece 1))
     (>= a34_18_watch_for_a_piece (+ a34_17_watch_for_the_cut 1))
     (>= a34_19_watch_for_the_cut (+ a34_18_watch_for_a_piece 1))
     (>= a34_20_watch_for_a_piece (+ a34_19_watch_for_the_cut 1))
     (>= a34_21_watch_for_the_cut (+ a34_20_watch_for_a_piece 1))
     (>= a34_22_watch_for_a_piece (+ a34_21_watch_for_the_cut 1))
     (>= a34_23_watch_for_the_cut (+ a34_22_watch_for_a_piece 1))
     (>= a34_24_watch_for_a_piece (+ a34_23_watch_for_the_cut 1))
     (>= a34_25_watch_for_the_cut (+ a34_24_watch_for_a_piece 1))
     (>= a34_26_both_end a34_15_cut)
     (>= a34_26_both_end a34_25_watch_for_the_cut)
     (or (= a34_26_both_end a34_15_cut)
         (= a34_26_both_end a34_25_watch_for_the_cut))
     (>= a34_27_wait (+ 0 1))
     (<= a34_28_stop a34_27_wait)
     (<= a34_28_stop a34_1_race_end)
     (or (= a34_28_stop a34_27_wait) (= a34_28_stop a34_1_race_end))
     (= a34_1_race_end a34_26_both_end)
     (>= a34_27_wait a34_1_race_end)))

; alternative 35 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a35_2_yarn_sleeve) (active until a35_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a35_2_yarn_sleeve, a35_4_knit_sleeve) (active until a35_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a35_4_knit_sleeve, a35_6_cut) (active until a35_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a35_6_cut, a35_8_knit_sleeve) (active until a35_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a35_8_knit_sleeve, a35_10_cut) (active until a35_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a35_10_cut, a35_12_yarn_body) (active until a35_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a35_12_yarn_body, a35_14_knit_body) (active until a35_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a35_14_knit_body, a35_16_cut) (active until a35_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a35_16_cut, a35_18_yarn_collar) (active until a35_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a35_18_yarn_collar, a35_20_knit_collar) (active until a35_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a35_20_knit_collar, a35_22_cut) (active until a35_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a35_22_cut, a35_24_yarn_body) (active until a35_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a35_24_yarn_body, a35_26_knit_body) (active until a35_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a35_26_knit_body, a35_28_cut) (active until a35_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a35_30_watch_for_a_piece) (active until a35_31_stop), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a35_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a35_30_watch_for_a_piece, a35_33_watch_for_the_cut) (active until a35_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a35_33_watch_for_the_cut, a35_35_watch_for_a_piece) (active until a35_36_stop), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a35_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a35_35_watch_for_a_piece, a35_38_watch_for_the_cut) (active until a35_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a35_38_watch_for_the_cut, a35_40_watch_for_a_piece) (active until a35_41_stop), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a35_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a35_40_watch_for_a_piece, a35_43_watch_for_the_cut) (active until a35_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a35_43_watch_for_the_cut, a35_45_watch_for_a_piece) (active until a35_46_stop), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a35_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a35_45_watch_for_a_piece, a35_48_watch_for_the_cut) (active until a35_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a35_48_watch_for_the_cut, a35_50_watch_for_a_piece) (active until a35_51_stop), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a35_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a35_50_watch_for_a_piece, a35_53_watch_for_the_cut) (active until a35_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a35_56_wait), window 1..
;   the task ends at tick a35_1_race_end
(define-fun alt_35 () Bool
 (and (>= a35_2_yarn_sleeve (+ 0 10))
     (<= a35_2_yarn_sleeve (+ 0 10))
     (<= a35_3_stop a35_2_yarn_sleeve)
     (<= a35_3_stop a35_1_race_end)
     (or (= a35_3_stop a35_2_yarn_sleeve) (= a35_3_stop a35_1_race_end))
     (>= a35_4_knit_sleeve (+ a35_2_yarn_sleeve 30))
     (<= a35_4_knit_sleeve (+ a35_2_yarn_sleeve 30))
     (<= a35_5_stop a35_4_knit_sleeve)
     (<= a35_5_stop a35_1_race_end)
     (or (= a35_5_stop a35_4_knit_sleeve) (= a35_5_stop a35_1_race_end))
     (>= a35_6_cut (+ a35_4_knit_sleeve 5))
     (<= a35_6_cut (+ a35_4_knit_sleeve 5))
     (<= a35_7_stop a35_6_cut)
     (<= a35_7_stop a35_1_race_end)
     (or (= a35_7_stop a35_6_cut) (= a35_7_stop a35_1_race_end))
     (>= a35_8_knit_sleeve (+ a35_6_cut 30))
     (<= a35_8_knit_sleeve (+ a35_6_cut 30))
     (<= a35_9_stop a35_8_knit_sleeve)
     (<= a35_9_stop a35_1_race_end)
     (or (= a35_9_stop a35_8_knit_sleeve) (= a35_9_stop a35_1_race_end))
     (>= a35_10_cut (+ a35_8_knit_sleeve 5))
     (<= a35_10_cut (+ a35_8_knit_sleeve 5))
     (<= a35_11_stop a35_10_cut)
     (<= a35_11_stop a35_1_race_end)
     (or (= a35_11_stop a35_10_cut) (= a35_11_stop a35_1_race_end))
     (>= a35_12_yarn_body (+ a35_10_cut 10))
     (<= a35_12_yarn_body (+ a35_10_cut 10))
     (<= a35_13_stop a35_12_yarn_body)
     (<= a35_13_stop a35_1_race_end)
     (or (= a35_13_stop a35_12_yarn_body) (= a35_13_stop a35_1_race_end))
     (>= a35_14_knit_body (+ a35_12_yarn_body 50))
     (<= a35_14_knit_body (+ a35_12_yarn_body 50))
     (<= a35_15_stop a35_14_knit_body)
     (<= a35_15_stop a35_1_race_end)
     (or (= a35_15_stop a35_14_knit_body) (= a35_15_stop a35_1_race_end))
     (>= a35_16_cut (+ a35_14_knit_body 5))
     (<= a35_16_cut (+ a35_14_knit_body 5))
     (<= a35_17_stop a35_16_cut)
     (<= a35_17_stop a35_1_race_end)
     (or (= a35_17_stop a35_16_cut) (= a35_17_stop a35_1_race_end))
     (>= a35_18_yarn_collar (+ a35_16_cut 10))
     (<= a35_18_yarn_collar (+ a35_16_cut 10))
     (<= a35_19_stop a35_18_yarn_collar)
     (<= a35_19_stop a35_1_race_end)
     (or (= a35_19_stop a35_18_yarn_collar) (= a35_19_stop a35_1_race_end))
     (>= a35_20_knit_collar (+ a35_18_yarn_collar 20))
     (<= a35_20_knit_collar (+ a35_18_yarn_collar 20))
     (<= a35_21_stop a35_20_knit_collar)
     (<= a35_21_stop a35_1_race_end)
     (or (= a35_21_stop a35_20_knit_collar) (= a35_21_stop a35_1_race_end))
     (>= a35_22_cut (+ a35_20_knit_collar 5))
     (<= a35_22_cut (+ a35_20_knit_collar 5))
     (<= a35_23_stop a35_22_cut)
     (<= a35_23_stop a35_1_race_end)
     (or (= a35_23_stop a35_22_cut) (= a35_23_stop a35_1_race_end))
     (>= a35_24_yarn_body (+ a35_22_cut 10))
     (<= a35_24_yarn_body (+ a35_22_cut 10))
     (<= a35_25_stop a35_24_yarn_body)
     (<= a35_25_stop a35_1_race_end)
     (or (= a35_25_stop a35_24_yarn_body) (= a35_25_stop a35_1_race_end))
     (>= a35_26_knit_body (+ a35_24_yarn_body 50))
     (<= a35_26_knit_body (+ a35_24_yarn_body 50))
     (<= a35_27_stop a35_26_knit_body)
     (<= a35_27_stop a35_1_race_end)
     (or (= a35_27_stop a35_26_knit_body) (= a35_27_stop a35_1_race_end))
     (>= a35_28_cut (+ a35_26_knit_body 5))
     (<= a35_28_cut (+ a35_26_knit_body 5))
     (<= a35_29_stop a35_28_cut)
     (<= a35_29_stop a35_1_race_end)
     (or (= a35_29_stop a35_28_cut) (= a35_29_stop a35_1_race_end))
     (>= a35_30_watch_for_a_piece (+ 0 1))
     (<= a35_31_stop a35_30_watch_for_a_piece)
     (<= a35_31_stop a35_1_race_end)
     (or (= a35_31_stop a35_30_watch_for_a_piece)
         (= a35_31_stop a35_1_race_end))
     (<= a35_32_stop (+ a35_30_watch_for_a_piece 1))
     (<= a35_32_stop (+ a35_1_race_end 1))
     (or (= a35_32_stop (+ a35_30_watch_for_a_piece 1))
         (= a35_32_stop (+ a35_1_race_end 1)))
     (>= a35_33_watch_for_the_cut (+ a35_30_watch_for_a_piece 1))
     (<= a35_34_stop a35_33_watch_for_the_cut)
     (<= a35_34_stop a35_1_race_end)
     (or (= a35_34_stop a35_33_watch_for_the_cut)
         (= a35_34_stop a35_1_race_end))
     (>= a35_35_watch_for_a_piece (+ a35_33_watch_for_the_cut 1))
     (<= a35_36_stop a35_35_watch_for_a_piece)
     (<= a35_36_stop a35_1_race_end)
     (or (= a35_36_stop a35_35_watch_for_a_piece)
         (= a35_36_stop a35_1_race_end))
     (<= a35_37_stop (+ a35_35_watch_for_a_piece 1))
     (<= a35_37_stop (+ a35_1_race_end 1))
     (or (= a35_37_stop (+ a35_35_watch_for_a_piece 1))
         (= a35_37_stop (+ a35_1_race_end 1)))
     (>= a35_38_watch_for_the_cut (+ a35_35_watch_for_a_piece 1))
     (<= a35_39_stop a35_38_watch_for_the_cut)
     (<= a35_39_stop a35_1_race_end)
     (or (= a35_39_stop a35_38_watch_for_the_cut)
         (= a35_39_stop a35_1_race_end))
     (>= a35_40_watch_for_a_piece (+ a35_38_watch_for_the_cut 1))
     (<= a35_41_stop a35_40_watch_for_a_piece)
     (<= a35_41_stop a35_1_race_end)
     (or (= a35_41_stop a35_40_watch_for_a_piece)
         (= a35_41_stop a35_1_race_end))
     (<= a35_42_stop (+ a35_40_watch_for_a_piece 1))
     (<= a35_42_stop (+ a35_1_race_end 1))
     (or (= a35_42_stop (+ a35_40_watch_for_a_piece 1))
         (= a35_42_stop (+ a35_1_race_end 1)))
     (>= a35_43_watch_for_the_cut (+ a35_40_watch_for_a_piece 1))
     (<= a35_44_stop a35_43_watch_for_the_cut)
     (<= a35_44_stop a35_1_race_end)
     (or (= a35_44_stop a35_43_watch_for_the_cut)
         (= a35_44_stop a35_1_race_end))
     (>= a35_45_watch_for_a_piece (+ a35_43_watch_for_the_cut 1))
     (<= a35_46_stop a35_45_watch_for_a_piece)
     (<= a35_46_stop a35_1_race_end)
     (or (= a35_46_stop a35_45_watch_for_a_piece)
         (= a35_46_stop a35_1_race_end))
     (<= a35_47_stop (+ a35_45_watch_for_a_piece 1))
     (<= a35_47_stop (+ a35_1_race_end 1))
     (or (= a35_47_stop (+ a35_45_watch_for_a_piece 1))
         (= a35_47_stop (+ a35_1_race_end 1)))
     (>= a35_48_watch_for_the_cut (+ a35_45_watch_for_a_piece 1))
     (<= a35_49_stop a35_48_watch_for_the_cut)
     (<= a35_49_stop a35_1_race_end)
     (or (= a35_49_stop a35_48_watch_for_the_cut)
         (= a35_49_stop a35_1_race_end))
     (>= a35_50_watch_for_a_piece (+ a35_48_watch_for_the_cut 1))
     (<= a35_51_stop a35_50_watch_for_a_piece)
     (<= a35_51_stop a35_1_race_end)
     (or (= a35_51_stop a35_50_watch_for_a_piece)
         (= a35_51_stop a35_1_race_end))
     (<= a35_52_stop (+ a35_50_watch_for_a_piece 1))
     (<= a35_52_stop (+ a35_1_race_end 1))
     (or (= a35_52_stop (+ a35_50_watch_for_a_piece 1))
         (= a35_52_stop (+ a35_1_race_end 1)))
     (>= a35_53_watch_for_the_cut (+ a35_50_watch_for_a_piece 1))
     (<= a35_54_stop a35_53_watch_for_the_cut)
     (<= a35_54_stop a35_1_race_end)
     (or (= a35_54_stop a35_53_watch_for_the_cut)
         (= a35_54_stop a35_1_race_end))
     (>= a35_55_both_end a35_28_cut)
     (>= a35_55_both_end a35_53_watch_for_the_cut)
     (or (= a35_55_both_end a35_28_cut)
         (= a35_55_both_end a35_53_watch_for_the_cut))
     (>= a35_56_wait (+ 0 1))
     (= a35_1_race_end a35_56_wait)
     (> a35_55_both_end a35_1_race_end)))

; alternative 36 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a36_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a36_2_yarn_sleeve, a36_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a36_3_knit_sleeve, a36_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a36_4_cut, a36_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a36_5_knit_sleeve, a36_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a36_6_cut, a36_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a36_7_yarn_body, a36_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a36_8_knit_body, a36_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a36_9_cut, a36_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a36_10_yarn_collar, a36_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a36_11_knit_collar, a36_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a36_12_cut, a36_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a36_13_yarn_body, a36_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a36_14_knit_body, a36_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a36_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a36_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a36_16_watch_for_a_piece, a36_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a36_17_watch_for_the_cut, a36_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a36_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a36_18_watch_for_a_piece, a36_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a36_19_watch_for_the_cut, a36_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a36_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a36_20_watch_for_a_piece, a36_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a36_21_watch_for_the_cut, a36_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a36_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a36_22_watch_for_a_piece, a36_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a36_23_watch_for_the_cut, a36_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a36_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a36_24_watch_for_a_piece, a36_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a36_27_wait) (active until a36_28_stop), window 1..
;   the task ends at tick a36_1_race_end
(define-fun alt_36 () Bool
 (and (>= a36_2_yarn_sleeve (+ 0 10))
     (<= a36_2_yarn_sleeve (+ 0 10))
     (>= a36_3_knit_sleeve (+ a36_2_yarn_sleeve 30))
     (<= a36_3_knit_sleeve (+ a36_2_yarn_sleeve 30))
     (>= a36_4_cut (+ a36_3_knit_sleeve 5))
     (<= a36_4_cut (+ a36_3_knit_sleeve 5))
     (>= a36_5_knit_sleeve (+ a36_4_cut 30))
     (<= a36_5_knit_sleeve (+ a36_4_cut 30))
     (>= a36_6_cut (+ a36_5_knit_sleeve 5))
     (<= a36_6_cut (+ a36_5_knit_sleeve 5))
     (>= a36_7_yarn_body (+ a36_6_cut 10))
     (<= a36_7_yarn_body (+ a36_6_cut 10))
     (>= a36_8_knit_body (+ a36_7_yarn_body 50))
     (<= a36_8_knit_body (+ a36_7_yarn_body 50))
     (>= a36_9_cut (+ a36_8_knit_body 5))
     (<= a36_9_cut (+ a36_8_knit_body 5))
     (>= a36_10_yarn_collar (+ a36_9_cut 10))
     (<= a36_10_yarn_collar (+ a36_9_cut 10))
     (>= a36_11_knit_collar (+ a36_10_yarn_collar 20))
     (<= a36_11_knit_collar (+ a36_10_yarn_collar 20))
     (>= a36_12_cut (+ a36_11_knit_collar 5))
     (<= a36_12_cut (+ a36_11_knit_collar 5))
     (>= a36_13_yarn_body (+ a36_12_cut 10))
     (<= a36_13_yarn_body (+ a36_12_cut 10))
     (>= a36_14_knit_body (+ a36_13_yarn_body 50))
     (<= a36_14_knit_body (+ a36_13_yarn_body 50))
     (>= a36_15_cut (+ a36_14_knit_body 5))
     (<= a36_15_cut (+ a36_14_knit_body 5))
     (>= a36_16_watch_for_a_piece (+ 0 1))
     (>= a36_17_watch_for_the_cut (+ a36_16_watch_for_a_piece 1))
     (>= a36_18_watch_for_a_piece (+ a36_17_watch_for_the_cut 1))
     (>= a36_19_watch_for_the_cut (+ a36_18_watch_for_a_piece 1))
     (>= a36_20_watch_for_a_piece (+ a36_19_watch_for_the_cut 1))
     (>= a36_21_watch_for_the_cut (+ a36_20_watch_for_a_piece 1))
     (>= a36_22_watch_for_a_piece (+ a36_21_watch_for_the_cut 1))
     (>= a36_23_watch_for_the_cut (+ a36_22_watch_for_a_piece 1))
     (>= a36_24_watch_for_a_piece (+ a36_23_watch_for_the_cut 1))
     (>= a36_25_watch_for_the_cut (+ a36_24_watch_for_a_piece 1))
     (>= a36_26_both_end a36_15_cut)
     (>= a36_26_both_end a36_25_watch_for_the_cut)
     (or (= a36_26_both_end a36_15_cut)
         (= a36_26_both_end a36_25_watch_for_the_cut))
     (>= a36_27_wait (+ 0 1))
     (<= a36_28_stop a36_27_wait)
     (<= a36_28_stop a36_1_race_end)
     (or (= a36_28_stop a36_27_wait) (= a36_28_stop a36_1_race_end))
     (= a36_1_race_end a36_26_both_end)
     (>= a36_27_wait a36_1_race_end)))

; alternative 37 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a37_2_yarn_sleeve) (active until a37_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a37_2_yarn_sleeve, a37_4_knit_sleeve) (active until a37_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a37_4_knit_sleeve, a37_6_cut) (active until a37_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a37_6_cut, a37_8_knit_sleeve) (active until a37_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a37_8_knit_sleeve, a37_10_cut) (active until a37_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a37_10_cut, a37_12_yarn_body) (active until a37_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a37_12_yarn_body, a37_14_knit_body) (active until a37_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a37_14_knit_body, a37_16_cut) (active until a37_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a37_16_cut, a37_18_yarn_collar) (active until a37_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a37_18_yarn_collar, a37_20_knit_collar) (active until a37_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a37_20_knit_collar, a37_22_cut) (active until a37_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a37_22_cut, a37_24_yarn_body) (active until a37_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a37_24_yarn_body, a37_26_knit_body) (active until a37_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a37_26_knit_body, a37_28_cut) (active until a37_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a37_30_watch_for_a_piece) (active until a37_31_stop), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a37_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a37_30_watch_for_a_piece, a37_33_watch_for_the_cut) (active until a37_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a37_33_watch_for_the_cut, a37_35_watch_for_a_piece) (active until a37_36_stop), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a37_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a37_35_watch_for_a_piece, a37_38_watch_for_the_cut) (active until a37_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a37_38_watch_for_the_cut, a37_40_watch_for_a_piece) (active until a37_41_stop), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a37_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a37_40_watch_for_a_piece, a37_43_watch_for_the_cut) (active until a37_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a37_43_watch_for_the_cut, a37_45_watch_for_a_piece) (active until a37_46_stop), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a37_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a37_45_watch_for_a_piece, a37_48_watch_for_the_cut) (active until a37_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a37_48_watch_for_the_cut, a37_50_watch_for_a_piece) (active until a37_51_stop), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a37_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a37_50_watch_for_a_piece, a37_53_watch_for_the_cut) (active until a37_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a37_56_wait), window 1..
;   the task ends at tick a37_1_race_end
(define-fun alt_37 () Bool
 (and (>= a37_2_yarn_sleeve (+ 0 10))
     (<= a37_2_yarn_sleeve (+ 0 10))
     (<= a37_3_stop a37_2_yarn_sleeve)
     (<= a37_3_stop a37_1_race_end)
     (or (= a37_3_stop a37_2_yarn_sleeve) (= a37_3_stop a37_1_race_end))
     (>= a37_4_knit_sleeve (+ a37_2_yarn_sleeve 30))
     (<= a37_4_knit_sleeve (+ a37_2_yarn_sleeve 30))
     (<= a37_5_stop a37_4_knit_sleeve)
     (<= a37_5_stop a37_1_race_end)
     (or (= a37_5_stop a37_4_knit_sleeve) (= a37_5_stop a37_1_race_end))
     (>= a37_6_cut (+ a37_4_knit_sleeve 5))
     (<= a37_6_cut (+ a37_4_knit_sleeve 5))
     (<= a37_7_stop a37_6_cut)
     (<= a37_7_stop a37_1_race_end)
     (or (= a37_7_stop a37_6_cut) (= a37_7_stop a37_1_race_end))
     (>= a37_8_knit_sleeve (+ a37_6_cut 30))
     (<= a37_8_knit_sleeve (+ a37_6_cut 30))
     (<= a37_9_stop a37_8_knit_sleeve)
     (<= a37_9_stop a37_1_race_end)
     (or (= a37_9_stop a37_8_knit_sleeve) (= a37_9_stop a37_1_race_end))
     (>= a37_10_cut (+ a37_8_knit_sleeve 5))
     (<= a37_10_cut (+ a37_8_knit_sleeve 5))
     (<= a37_11_stop a37_10_cut)
     (<= a37_11_stop a37_1_race_end)
     (or (= a37_11_stop a37_10_cut) (= a37_11_stop a37_1_race_end))
     (>= a37_12_yarn_body (+ a37_10_cut 10))
     (<= a37_12_yarn_body (+ a37_10_cut 10))
     (<= a37_13_stop a37_12_yarn_body)
     (<= a37_13_stop a37_1_race_end)
     (or (= a37_13_stop a37_12_yarn_body) (= a37_13_stop a37_1_race_end))
     (>= a37_14_knit_body (+ a37_12_yarn_body 50))
     (<= a37_14_knit_body (+ a37_12_yarn_body 50))
     (<= a37_15_stop a37_14_knit_body)
     (<= a37_15_stop a37_1_race_end)
     (or (= a37_15_stop a37_14_knit_body) (= a37_15_stop a37_1_race_end))
     (>= a37_16_cut (+ a37_14_knit_body 5))
     (<= a37_16_cut (+ a37_14_knit_body 5))
     (<= a37_17_stop a37_16_cut)
     (<= a37_17_stop a37_1_race_end)
     (or (= a37_17_stop a37_16_cut) (= a37_17_stop a37_1_race_end))
     (>= a37_18_yarn_collar (+ a37_16_cut 10))
     (<= a37_18_yarn_collar (+ a37_16_cut 10))
     (<= a37_19_stop a37_18_yarn_collar)
     (<= a37_19_stop a37_1_race_end)
     (or (= a37_19_stop a37_18_yarn_collar) (= a37_19_stop a37_1_race_end))
     (>= a37_20_knit_collar (+ a37_18_yarn_collar 20))
     (<= a37_20_knit_collar (+ a37_18_yarn_collar 20))
     (<= a37_21_stop a37_20_knit_collar)
     (<= a37_21_stop a37_1_race_end)
     (or (= a37_21_stop a37_20_knit_collar) (= a37_21_stop a37_1_race_end))
     (>= a37_22_cut (+ a37_20_knit_collar 5))
     (<= a37_22_cut (+ a37_20_knit_collar 5))
     (<= a37_23_stop a37_22_cut)
     (<= a37_23_stop a37_1_race_end)
     (or (= a37_23_stop a37_22_cut) (= a37_23_stop a37_1_race_end))
     (>= a37_24_yarn_body (+ a37_22_cut 10))
     (<= a37_24_yarn_body (+ a37_22_cut 10))
     (<= a37_25_stop a37_24_yarn_body)
     (<= a37_25_stop a37_1_race_end)
     (or (= a37_25_stop a37_24_yarn_body) (= a37_25_stop a37_1_race_end))
     (>= a37_26_knit_body (+ a37_24_yarn_body 50))
     (<= a37_26_knit_body (+ a37_24_yarn_body 50))
     (<= a37_27_stop a37_26_knit_body)
     (<= a37_27_stop a37_1_race_end)
     (or (= a37_27_stop a37_26_knit_body) (= a37_27_stop a37_1_race_end))
     (>= a37_28_cut (+ a37_26_knit_body 5))
     (<= a37_28_cut (+ a37_26_knit_body 5))
     (<= a37_29_stop a37_28_cut)
     (<= a37_29_stop a37_1_race_end)
     (or (= a37_29_stop a37_28_cut) (= a37_29_stop a37_1_race_end))
     (>= a37_30_watch_for_a_piece (+ 0 1))
     (<= a37_31_stop a37_30_watch_for_a_piece)
     (<= a37_31_stop a37_1_race_end)
     (or (= a37_31_stop a37_30_watch_for_a_piece)
         (= a37_31_stop a37_1_race_end))
     (<= a37_32_stop (+ a37_30_watch_for_a_piece 1))
     (<= a37_32_stop (+ a37_1_race_end 1))
     (or (= a37_32_stop (+ a37_30_watch_for_a_piece 1))
         (= a37_32_stop (+ a37_1_race_end 1)))
     (>= a37_33_watch_for_the_cut (+ a37_30_watch_for_a_piece 1))
     (<= a37_34_stop a37_33_watch_for_the_cut)
     (<= a37_34_stop a37_1_race_end)
     (or (= a37_34_stop a37_33_watch_for_the_cut)
         (= a37_34_stop a37_1_race_end))
     (>= a37_35_watch_for_a_piece (+ a37_33_watch_for_the_cut 1))
     (<= a37_36_stop a37_35_watch_for_a_piece)
     (<= a37_36_stop a37_1_race_end)
     (or (= a37_36_stop a37_35_watch_for_a_piece)
         (= a37_36_stop a37_1_race_end))
     (<= a37_37_stop (+ a37_35_watch_for_a_piece 1))
     (<= a37_37_stop (+ a37_1_race_end 1))
     (or (= a37_37_stop (+ a37_35_watch_for_a_piece 1))
         (= a37_37_stop (+ a37_1_race_end 1)))
     (>= a37_38_watch_for_the_cut (+ a37_35_watch_for_a_piece 1))
     (<= a37_39_stop a37_38_watch_for_the_cut)
     (<= a37_39_stop a37_1_race_end)
     (or (= a37_39_stop a37_38_watch_for_the_cut)
         (= a37_39_stop a37_1_race_end))
     (>= a37_40_watch_for_a_piece (+ a37_38_watch_for_the_cut 1))
     (<= a37_41_stop a37_40_watch_for_a_piece)
     (<= a37_41_stop a37_1_race_end)
     (or (= a37_41_stop a37_40_watch_for_a_piece)
         (= a37_41_stop a37_1_race_end))
     (<= a37_42_stop (+ a37_40_watch_for_a_piece 1))
     (<= a37_42_stop (+ a37_1_race_end 1))
     (or (= a37_42_stop (+ a37_40_watch_for_a_piece 1))
         (= a37_42_stop (+ a37_1_race_end 1)))
     (>= a37_43_watch_for_the_cut (+ a37_40_watch_for_a_piece 1))
     (<= a37_44_stop a37_43_watch_for_the_cut)
     (<= a37_44_stop a37_1_race_end)
     (or (= a37_44_stop a37_43_watch_for_the_cut)
         (= a37_44_stop a37_1_race_end))
     (>= a37_45_watch_for_a_piece (+ a37_43_watch_for_the_cut 1))
     (<= a37_46_stop a37_45_watch_for_a_piece)
     (<= a37_46_stop a37_1_race_end)
     (or (= a37_46_stop a37_45_watch_for_a_piece)
         (= a37_46_stop a37_1_race_end))
     (<= a37_47_stop (+ a37_45_watch_for_a_piece 1))
     (<= a37_47_stop (+ a37_1_race_end 1))
     (or (= a37_47_stop (+ a37_45_watch_for_a_piece 1))
         (= a37_47_stop (+ a37_1_race_end 1)))
     (>= a37_48_watch_for_the_cut (+ a37_45_watch_for_a_piece 1))
     (<= a37_49_stop a37_48_watch_for_the_cut)
     (<= a37_49_stop a37_1_race_end)
     (or (= a37_49_stop a37_48_watch_for_the_cut)
         (= a37_49_stop a37_1_race_end))
     (>= a37_50_watch_for_a_piece (+ a37_48_watch_for_the_cut 1))
     (<= a37_51_stop a37_50_watch_for_a_piece)
     (<= a37_51_stop a37_1_race_end)
     (or (= a37_51_stop a37_50_watch_for_a_piece)
         (= a37_51_stop a37_1_race_end))
     (<= a37_52_stop (+ a37_50_watch_for_a_piece 1))
     (<= a37_52_stop (+ a37_1_race_end 1))
     (or (= a37_52_stop (+ a37_50_watch_for_a_piece 1))
         (= a37_52_stop (+ a37_1_race_end 1)))
     (>= a37_53_watch_for_the_cut (+ a37_50_watch_for_a_piece 1))
     (<= a37_54_stop a37_53_watch_for_the_cut)
     (<= a37_54_stop a37_1_race_end)
     (or (= a37_54_stop a37_53_watch_for_the_cut)
         (= a37_54_stop a37_1_race_end))
     (>= a37_55_both_end a37_28_cut)
     (>= a37_55_both_end a37_53_watch_for_the_cut)
     (or (= a37_55_both_end a37_28_cut)
         (= a37_55_both_end a37_53_watch_for_the_cut))
     (>= a37_56_wait (+ 0 1))
     (= a37_1_race_end a37_56_wait)
     (> a37_55_both_end a37_1_race_end)))

; alternative 38 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a38_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a38_2_yarn_sleeve, a38_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a38_3_knit_sleeve, a38_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a38_4_cut, a38_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a38_5_knit_sleeve, a38_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a38_6_cut, a38_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a38_7_yarn_body, a38_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a38_8_knit_body, a38_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a38_9_cut, a38_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a38_10_yarn_collar, a38_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a38_11_knit_collar, a38_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a38_12_cut, a38_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a38_13_yarn_body, a38_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a38_14_knit_body, a38_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a38_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a38_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a38_16_watch_for_a_piece, a38_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a38_17_watch_for_the_cut, a38_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a38_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a38_18_watch_for_a_piece, a38_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a38_19_watch_for_the_cut, a38_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a38_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a38_20_watch_for_a_piece, a38_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a38_21_watch_for_the_cut, a38_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a38_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a38_22_watch_for_a_piece, a38_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a38_23_watch_for_the_cut, a38_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a38_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a38_24_watch_for_a_piece, a38_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a38_27_wait) (active until a38_28_stop), window 1..
;   the task ends at tick a38_1_race_end
(define-fun alt_38 () Bool
 (and (>= a38_2_yarn_sleeve (+ 0 10))
     (<= a38_2_yarn_sleeve (+ 0 10))
     (>= a38_3_knit_sleeve (+ a38_2_yarn_sleeve 30))
     (<= a38_3_knit_sleeve (+ a38_2_yarn_sleeve 30))
     (>= a38_4_cut (+ a38_3_knit_sleeve 5))
     (<= a38_4_cut (+ a38_3_knit_sleeve 5))
     (>= a38_5_knit_sleeve (+ a38_4_cut 30))
     (<= a38_5_knit_sleeve (+ a38_4_cut 30))
     (>= a38_6_cut (+ a38_5_knit_sleeve 5))
     (<= a38_6_cut (+ a38_5_knit_sleeve 5))
     (>= a38_7_yarn_body (+ a38_6_cut 10))
     (<= a38_7_yarn_body (+ a38_6_cut 10))
     (>= a38_8_knit_body (+ a38_7_yarn_body 50))
     (<= a38_8_knit_body (+ a38_7_yarn_body 50))
     (>= a38_9_cut (+ a38_8_knit_body 5))
     (<= a38_9_cut (+ a38_8_knit_body 5))
     (>= a38_10_yarn_collar (+ a38_9_cut 10))
     (<= a38_10_yarn_collar (+ a38_9_cut 10))
     (>= a38_11_knit_collar (+ a38_10_yarn_collar 20))
     (<= a38_11_knit_collar (+ a38_10_yarn_collar 20))
     (>= a38_12_cut (+ a38_11_knit_collar 5))
     (<= a38_12_cut (+ a38_11_knit_collar 5))
     (>= a38_13_yarn_body (+ a38_12_cut 10))
     (<= a38_13_yarn_body (+ a38_12_cut 10))
     (>= a38_14_knit_body (+ a38_13_yarn_body 50))
     (<= a38_14_knit_body (+ a38_13_yarn_body 50))
     (>= a38_15_cut (+ a38_14_knit_body 5))
     (<= a38_15_cut (+ a38_14_knit_body 5))
     (>= a38_16_watch_for_a_piece (+ 0 1))
     (>= a38_17_watch_for_the_cut (+ a38_16_watch_for_a_piece 1))
     (>= a38_18_watch_for_a_piece (+ a38_17_watch_for_the_cut 1))
     (>= a38_19_watch_for_the_cut (+ a38_18_watch_for_a_piece 1))
     (>= a38_20_watch_for_a_piece (+ a38_19_watch_for_the_cut 1))
     (>= a38_21_watch_for_the_cut (+ a38_20_watch_for_a_piece 1))
     (>= a38_22_watch_for_a_piece (+ a38_21_watch_for_the_cut 1))
     (>= a38_23_watch_for_the_cut (+ a38_22_watch_for_a_piece 1))
     (>= a38_24_watch_for_a_piece (+ a38_23_watch_for_the_cut 1))
     (>= a38_25_watch_for_the_cut (+ a38_24_watch_for_a_piece 1))
     (>= a38_26_both_end a38_15_cut)
     (>= a38_26_both_end a38_25_watch_for_the_cut)
     (or (= a38_26_both_end a38_15_cut)
         (= a38_26_both_end a38_25_watch_for_the_cut))
     (>= a38_27_wait (+ 0 1))
     (<= a38_28_stop a38_27_wait)
     (<= a38_28_stop a38_1_race_end)
     (or (= a38_28_stop a38_27_wait) (= a38_28_stop a38_1_race_end))
     (= a38_1_race_end a38_26_both_end)
     (>= a38_27_wait a38_1_race_end)))

; alternative 39 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a39_2_yarn_sleeve) (active until a39_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a39_2_yarn_sleeve, a39_4_knit_sleeve) (active until a39_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a39_4_knit_sleeve, a39_6_cut) (active until a39_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a39_6_cut, a39_8_knit_sleeve) (active until a39_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a39_8_knit_sleeve, a39_10_cut) (active until a39_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a39_10_cut, a39_12_yarn_body) (active until a39_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a39_12_yarn_body, a39_14_knit_body) (active until a39_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a39_14_knit_body, a39_16_cut) (active until a39_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a39_16_cut, a39_18_yarn_collar) (active until a39_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a39_18_yarn_collar, a39_20_knit_collar) (active until a39_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a39_20_knit_collar, a39_22_cut) (active until a39_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a39_22_cut, a39_24_yarn_body) (active until a39_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a39_24_yarn_body, a39_26_knit_body) (active until a39_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a39_26_knit_body, a39_28_cut) (active until a39_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a39_30_watch_for_a_piece) (active until a39_31_stop), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a39_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a39_30_watch_for_a_piece, a39_33_watch_for_the_cut) (active until a39_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a39_33_watch_for_the_cut, a39_35_watch_for_a_piece) (active until a39_36_stop), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a39_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a39_35_watch_for_a_piece, a39_38_watch_for_the_cut) (active until a39_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a39_38_watch_for_the_cut, a39_40_watch_for_a_piece) (active until a39_41_stop), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a39_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a39_40_watch_for_a_piece, a39_43_watch_for_the_cut) (active until a39_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a39_43_watch_for_the_cut, a39_45_watch_for_a_piece) (active until a39_46_stop), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a39_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a39_45_watch_for_a_piece, a39_48_watch_for_the_cut) (active until a39_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a39_48_watch_for_the_cut, a39_50_watch_for_a_piece) (active until a39_51_stop), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a39_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a39_50_watch_for_a_piece, a39_53_watch_for_the_cut) (active until a39_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a39_56_wait), window 1..
;   the task ends at tick a39_1_race_end
(define-fun alt_39 () Bool
 (and (>= a39_2_yarn_sleeve (+ 0 10))
     (<= a39_2_yarn_sleeve (+ 0 10))
     (<= a39_3_stop a39_2_yarn_sleeve)
     (<= a39_3_stop a39_1_race_end)
     (or (= a39_3_stop a39_2_yarn_sleeve) (= a39_3_stop a39_1_race_end))
     (>= a39_4_knit_sleeve (+ a39_2_yarn_sleeve 30))
     (<= a39_4_knit_sleeve (+ a39_2_yarn_sleeve 30))
     (<= a39_5_stop a39_4_knit_sleeve)
     (<= a39_5_stop a39_1_race_end)
     (or (= a39_5_stop a39_4_knit_sleeve) (= a39_5_stop a39_1_race_end))
     (>= a39_6_cut (+ a39_4_knit_sleeve 5))
     (<= a39_6_cut (+ a39_4_knit_sleeve 5))
     (<= a39_7_stop a39_6_cut)
     (<= a39_7_stop a39_1_race_end)
     (or (= a39_7_stop a39_6_cut) (= a39_7_stop a39_1_race_end))
     (>= a39_8_knit_sleeve (+ a39_6_cut 30))
     (<= a39_8_knit_sleeve (+ a39_6_cut 30))
     (<= a39_9_stop a39_8_knit_sleeve)
     (<= a39_9_stop a39_1_race_end)
     (or (= a39_9_stop a39_8_knit_sleeve) (= a39_9_stop a39_1_race_end))
     (>= a39_10_cut (+ a39_8_knit_sleeve 5))
     (<= a39_10_cut (+ a39_8_knit_sleeve 5))
     (<= a39_11_stop a39_10_cut)
     (<= a39_11_stop a39_1_race_end)
     (or (= a39_11_stop a39_10_cut) (= a39_11_stop a39_1_race_end))
     (>= a39_12_yarn_body (+ a39_10_cut 10))
     (<= a39_12_yarn_body (+ a39_10_cut 10))
     (<= a39_13_stop a39_12_yarn_body)
     (<= a39_13_stop a39_1_race_end)
     (or (= a39_13_stop a39_12_yarn_body) (= a39_13_stop a39_1_race_end))
     (>= a39_14_knit_body (+ a39_12_yarn_body 50))
     (<= a39_14_knit_body (+ a39_12_yarn_body 50))
     (<= a39_15_stop a39_14_knit_body)
     (<= a39_15_stop a39_1_race_end)
     (or (= a39_15_stop a39_14_knit_body) (= a39_15_stop a39_1_race_end))
     (>= a39_16_cut (+ a39_14_knit_body 5))
     (<= a39_16_cut (+ a39_14_knit_body 5))
     (<= a39_17_stop a39_16_cut)
     (<= a39_17_stop a39_1_race_end)
     (or (= a39_17_stop a39_16_cut) (= a39_17_stop a39_1_race_end))
     (>= a39_18_yarn_collar (+ a39_16_cut 10))
     (<= a39_18_yarn_collar (+ a39_16_cut 10))
     (<= a39_19_stop a39_18_yarn_collar)
     (<= a39_19_stop a39_1_race_end)
     (or (= a39_19_stop a39_18_yarn_collar) (= a39_19_stop a39_1_race_end))
     (>= a39_20_knit_collar (+ a39_18_yarn_collar 20))
     (<= a39_20_knit_collar (+ a39_18_yarn_collar 20))
     (<= a39_21_stop a39_20_knit_collar)
     (<= a39_21_stop a39_1_race_end)
     (or (= a39_21_stop a39_20_knit_collar) (= a39_21_stop a39_1_race_end))
     (>= a39_22_cut (+ a39_20_knit_collar 5))
     (<= a39_22_cut (+ a39_20_knit_collar 5))
     (<= a39_23_stop a39_22_cut)
     (<= a39_23_stop a39_1_race_end)
     (or (= a39_23_stop a39_22_cut) (= a39_23_stop a39_1_race_end))
     (>= a39_24_yarn_body (+ a39_22_cut 10))
     (<= a39_24_yarn_body (+ a39_22_cut 10))
     (<= a39_25_stop a39_24_yarn_body)
     (<= a39_25_stop a39_1_race_end)
     (or (= a39_25_stop a39_24_yarn_body) (= a39_25_stop a39_1_race_end))
     (>= a39_26_knit_body (+ a39_24_yarn_body 50))
     (<= a39_26_knit_body (+ a39_24_yarn_body 50))
     (<= a39_27_stop a39_26_knit_body)
     (<= a39_27_stop a39_1_race_end)
     (or (= a39_27_stop a39_26_knit_body) (= a39_27_stop a39_1_race_end))
     (>= a39_28_cut (+ a39_26_knit_body 5))
     (<= a39_28_cut (+ a39_26_knit_body 5))
     (<= a39_29_stop a39_28_cut)
     (<= a39_29_stop a39_1_race_end)
     (or (= a39_29_stop a39_28_cut) (= a39_29_stop a39_1_race_end))
     (>= a39_30_watch_for_a_piece (+ 0 1))
     (<= a39_31_stop a39_30_watch_for_a_piece)
     (<= a39_31_stop a39_1_race_end)
     (or (= a39_31_stop a39_30_watch_for_a_piece)
         (= a39_31_stop a39_1_race_end))
     (<= a39_32_stop (+ a39_30_watch_for_a_piece 1))
     (<= a39_32_stop (+ a39_1_race_end 1))
     (or (= a39_32_stop (+ a39_30_watch_for_a_piece 1))
         (= a39_32_stop (+ a39_1_race_end 1)))
     (>= a39_33_watch_for_the_cut (+ a39_30_watch_for_a_piece 1))
     (<= a39_34_stop a39_33_watch_for_the_cut)
     (<= a39_34_stop a39_1_race_end)
     (or (= a39_34_stop a39_33_watch_for_the_cut)
         (= a39_34_stop a39_1_race_end))
     (>= a39_35_watch_for_a_piece (+ a39_33_watch_for_the_cut 1))
     (<= a39_36_stop a39_35_watch_for_a_piece)
     (<= a39_36_stop a39_1_race_end)
     (or (= a39_36_stop a39_35_watch_for_a_piece)
         (= a39_36_stop a39_1_race_end))
     (<= a39_37_stop (+ a39_35_watch_for_a_piece 1))
     (<= a39_37_stop (+ a39_1_race_end 1))
     (or (= a39_37_stop (+ a39_35_watch_for_a_piece 1))
         (= a39_37_stop (+ a39_1_race_end 1)))
     (>= a39_38_watch_for_the_cut (+ a39_35_watch_for_a_piece 1))
     (<= a39_39_stop a39_38_watch_for_the_cut)
     (<= a39_39_stop a39_1_race_end)
     (or (= a39_39_stop a39_38_watch_for_the_cut)
         (= a39_39_stop a39_1_race_end))
     (>= a39_40_watch_for_a_piece (+ a39_38_watch_for_the_cut 1))
     (<= a39_41_stop a39_40_watch_for_a_piece)
     (<= a39_41_stop a39_1_race_end)
     (or (= a39_41_stop a39_40_watch_for_a_piece)
         (= a39_41_stop a39_1_race_end))
     (<= a39_42_stop (+ a39_40_watch_for_a_piece 1))
     (<= a39_42_stop (+ a39_1_race_end 1))
     (or (= a39_42_stop (+ a39_40_watch_for_a_piece 1))
         (= a39_42_stop (+ a39_1_race_end 1)))
     (>= a39_43_watch_for_the_cut (+ a39_40_watch_for_a_piece 1))
     (<= a39_44_stop a39_43_watch_for_the_cut)
     (<= a39_44_stop a39_1_race_end)
     (or (= a39_44_stop a39_43_watch_for_the_cut)
         (= a39_44_stop a39_1_race_end))
     (>= a39_45_watch_for_a_piece (+ a39_43_watch_for_the_cut 1))
     (<= a39_46_stop a39_45_watch_for_a_piece)
     (<= a39_46_stop a39_1_race_end)
     (or (= a39_46_stop a39_45_watch_for_a_piece)
         (= a39_46_stop a39_1_race_end))
     (<= a39_47_stop (+ a39_45_watch_for_a_piece 1))
     (<= a39_47_stop (+ a39_1_race_end 1))
     (or (= a39_47_stop (+ a39_45_watch_for_a_piece 1))
         (= a39_47_stop (+ a39_1_race_end 1)))
     (>= a39_48_watch_for_the_cut (+ a39_45_watch_for_a_piece 1))
     (<= a39_49_stop a39_48_watch_for_the_cut)
     (<= a39_49_stop a39_1_race_end)
     (or (= a39_49_stop a39_48_watch_for_the_cut)
         (= a39_49_stop a39_1_race_end))
     (>= a39_50_watch_for_a_piece (+ a39_48_watch_for_the_cut 1))
     (<= a39_51_stop a39_50_watch_for_a_piece)
     (<= a39_51_stop a39_1_race_end)
     (or (= a39_51_stop a39_50_watch_for_a_piece)
         (= a39_51_stop a39_1_race_end))
     (<= a39_52_stop (+ a39_50_watch_for_a_piece 1))
     (<= a39_52_stop (+ a39_1_race_end 1))
     (or (= a39_52_stop (+ a39_50_watch_for_a_piece 1))
         (= a39_52_stop (+ a39_1_race_end 1)))
     (>= a39_53_watch_for_the_cut (+ a39_50_watch_for_a_piece 1))
     (<= a39_54_stop a39_53_watch_for_the_cut)
     (<= a39_54_stop a39_1_race_end)
     (or (= a39_54_stop a39_53_watch_for_the_cut)
         (= a39_54_stop a39_1_race_end))
     (>= a39_55_both_end a39_28_cut)
     (>= a39_55_both_end a39_53_watch_for_the_cut)
     (or (= a39_55_both_end a39_28_cut)
         (= a39_55_both_end a39_53_watch_for_the_cut))
     (>= a39_56_wait (+ 0 1))
     (= a39_1_race_end a39_56_wait)
     (> a39_55_both_end a39_1_race_end)))

; alternative 40 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a40_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a40_2_yarn_sleeve, a40_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a40_3_knit_sleeve, a40_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a40_4_cut, a40_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a40_5_knit_sleeve, a40_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a40_6_cut, a40_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a40_7_yarn_body, a40_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a40_8_knit_body, a40_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a40_9_cut, a40_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a40_10_yarn_collar, a40_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a40_11_knit_collar, a40_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a40_12_cut, a40_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a40_13_yarn_body, a40_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a40_14_knit_body, a40_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a40_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a40_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a40_16_watch_for_a_piece, a40_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a40_17_watch_for_the_cut, a40_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a40_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a40_18_watch_for_a_piece, a40_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a40_19_watch_for_the_cut, a40_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a40_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a40_20_watch_for_a_piece, a40_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a40_21_watch_for_the_cut, a40_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a40_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a40_22_watch_for_a_piece, a40_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a40_23_watch_for_the_cut, a40_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a40_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a40_24_watch_for_a_piece, a40_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a40_27_wait) (active until a40_28_stop), window 1..
;   the task ends at tick a40_1_race_end
(define-fun alt_40 () Bool
 (and (>= a40_2_yarn_sleeve (+ 0 10))
     (<= a40_2_yarn_sleeve (+ 0 10))
     (>= a40_3_knit_sleeve (+ a40_2_yarn_sleeve 30))
     (<= a40_3_knit_sleeve (+ a40_2_yarn_sleeve 30))
     (>= a40_4_cut (+ a40_3_knit_sleeve 5))
     (<= a40_4_cut (+ a40_3_knit_sleeve 5))
     (>= a40_5_knit_sleeve (+ a40_4_cut 30))
     (<= a40_5_knit_sleeve (+ a40_4_cut 30))
     (>= a40_6_cut (+ a40_5_knit_sleeve 5))
     (<= a40_6_cut (+ a40_5_knit_sleeve 5))
     (>= a40_7_yarn_body (+ a40_6_cut 10))
     (<= a40_7_yarn_body (+ a40_6_cut 10))
     (>= a40_8_knit_body (+ a40_7_yarn_body 50))
     (<= a40_8_knit_body (+ a40_7_yarn_body 50))
     (>= a40_9_cut (+ a40_8_knit_body 5))
     (<= a40_9_cut (+ a40_8_knit_body 5))
     (>= a40_10_yarn_collar (+ a40_9_cut 10))
     (<= a40_10_yarn_collar (+ a40_9_cut 10))
     (>= a40_11_knit_collar (+ a40_10_yarn_collar 20))
     (<= a40_11_knit_collar (+ a40_10_yarn_collar 20))
     (>= a40_12_cut (+ a40_11_knit_collar 5))
     (<= a40_12_cut (+ a40_11_knit_collar 5))
     (>= a40_13_yarn_body (+ a40_12_cut 10))
     (<= a40_13_yarn_body (+ a40_12_cut 10))
     (>= a40_14_knit_body (+ a40_13_yarn_body 50))
     (<= a40_14_knit_body (+ a40_13_yarn_body 50))
     (>= a40_15_cut (+ a40_14_knit_body 5))
     (<= a40_15_cut (+ a40_14_knit_body 5))
     (>= a40_16_watch_for_a_piece (+ 0 1))
     (>= a40_17_watch_for_the_cut (+ a40_16_watch_for_a_piece 1))
     (>= a40_18_watch_for_a_piece (+ a40_17_watch_for_the_cut 1))
     (>= a40_19_watch_for_the_cut (+ a40_18_watch_for_a_piece 1))
     (>= a40_20_watch_for_a_piece (+ a40_19_watch_for_the_cut 1))
     (>= a40_21_watch_for_the_cut (+ a40_20_watch_for_a_piece 1))
     (>= a40_22_watch_for_a_piece (+ a40_21_watch_for_the_cut 1))
     (>= a40_23_watch_for_the_cut (+ a40_22_watch_for_a_piece 1))
     (>= a40_24_watch_for_a_piece (+ a40_23_watch_for_the_cut 1))
     (>= a40_25_watch_for_the_cut (+ a40_24_watch_for_a_piece 1))
     (>= a40_26_both_end a40_15_cut)
     (>= a40_26_both_end a40_25_watch_for_the_cut)
     (or (= a40_26_both_end a40_15_cut)
         (= a40_26_both_end a40_25_watch_for_the_cut))
     (>= a40_27_wait (+ 0 1))
     (<= a40_28_stop a40_27_wait)
     (<= a40_28_stop a40_1_race_end)
     (or (= a40_28_stop a40_27_wait) (= a40_28_stop a40_1_race_end))
     (= a40_1_race_end a40_26_both_end)
     (>= a40_27_wait a40_1_race_end)))

; alternative 41 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a41_2_yarn_sleeve) (active until a41_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a41_2_yarn_sleeve, a41_4_knit_sleeve) (active until a41_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a41_4_knit_sleeve, a41_6_cut) (active until a41_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a41_6_cut, a41_8_knit_sleeve) (active until a41_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a41_8_knit_sleeve, a41_10_cut) (active until a41_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a41_10_cut, a41_12_yarn_body) (active until a41_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a41_12_yarn_body, a41_14_knit_body) (active until a41_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a41_14_knit_body, a41_16_cut) (active until a41_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a41_16_cut, a41_18_yarn_collar) (active until a41_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a41_18_yarn_collar, a41_20_knit_collar) (active until a41_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a41_20_knit_collar, a41_22_cut) (active until a41_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a41_22_cut, a41_24_yarn_body) (active until a41_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a41_24_yarn_body, a41_26_knit_body) (active until a41_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a41_26_knit_body, a41_28_cut) (active until a41_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a41_30_watch_for_a_piece) (active until a41_31_stop), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a41_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a41_30_watch_for_a_piece, a41_33_watch_for_the_cut) (active until a41_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a41_33_watch_for_the_cut, a41_35_watch_for_a_piece) (active until a41_36_stop), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a41_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a41_35_watch_for_a_piece, a41_38_watch_for_the_cut) (active until a41_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a41_38_watch_for_the_cut, a41_40_watch_for_a_piece) (active until a41_41_stop), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a41_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a41_40_watch_for_a_piece, a41_43_watch_for_the_cut) (active until a41_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a41_43_watch_for_the_cut, a41_45_watch_for_a_piece) (active until a41_46_stop), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a41_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a41_45_watch_for_a_piece, a41_48_watch_for_the_cut) (active until a41_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a41_48_watch_for_the_cut, a41_50_watch_for_a_piece) (active until a41_51_stop), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a41_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a41_50_watch_for_a_piece, a41_53_watch_for_the_cut) (active until a41_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a41_56_wait), window 1..
;   the task ends at tick a41_1_race_end
(define-fun alt_41 () Bool
 (and (>= a41_2_yarn_sleeve (+ 0 10))
     (<= a41_2_yarn_sleeve (+ 0 10))
     (<= a41_3_stop a41_2_yarn_sleeve)
     (<= a41_3_stop a41_1_race_end)
     (or (= a41_3_stop a41_2_yarn_sleeve) (= a41_3_stop a41_1_race_end))
     (>= a41_4_knit_sleeve (+ a41_2_yarn_sleeve 30))
     (<= a41_4_knit_sleeve (+ a41_2_yarn_sleeve 30))
     (<= a41_5_stop a41_4_knit_sleeve)
     (<= a41_5_stop a41_1_race_end)
     (or (= a41_5_stop a41_4_knit_sleeve) (= a41_5_stop a41_1_race_end))
     (>= a41_6_cut (+ a41_4_knit_sleeve 5))
     (<= a41_6_cut (+ a41_4_knit_sleeve 5))
     (<= a41_7_stop a41_6_cut)
     (<= a41_7_stop a41_1_race_end)
     (or (= a41_7_stop a41_6_cut) (= a41_7_stop a41_1_race_end))
     (>= a41_8_knit_sleeve (+ a41_6_cut 30))
     (<= a41_8_knit_sleeve (+ a41_6_cut 30))
     (<= a41_9_stop a41_8_knit_sleeve)
     (<= a41_9_stop a41_1_race_end)
     (or (= a41_9_stop a41_8_knit_sleeve) (= a41_9_stop a41_1_race_end))
     (>= a41_10_cut (+ a41_8_knit_sleeve 5))
     (<= a41_10_cut (+ a41_8_knit_sleeve 5))
     (<= a41_11_stop a41_10_cut)
     (<= a41_11_stop a41_1_race_end)
     (or (= a41_11_stop a41_10_cut) (= a41_11_stop a41_1_race_end))
     (>= a41_12_yarn_body (+ a41_10_cut 10))
     (<= a41_12_yarn_body (+ a41_10_cut 10))
     (<= a41_13_stop a41_12_yarn_body)
     (<= a41_13_stop a41_1_race_end)
     (or (= a41_13_stop a41_12_yarn_body) (= a41_13_stop a41_1_race_end))
     (>= a41_14_knit_body (+ a41_12_yarn_body 50))
     (<= a41_14_knit_body (+ a41_12_yarn_body 50))
     (<= a41_15_stop a41_14_knit_body)
     (<= a41_15_stop a41_1_race_end)
     (or (= a41_15_stop a41_14_knit_body) (= a41_15_stop a41_1_race_end))
     (>= a41_16_cut (+ a41_14_knit_body 5))
     (<= a41_16_cut (+ a41_14_knit_body 5))
     (<= a41_17_stop a41_16_cut)
     (<= a41_17_stop a41_1_race_end)
     (or (= a41_17_stop a41_16_cut) (= a41_17_stop a41_1_race_end))
     (>= a41_18_yarn_collar (+ a41_16_cut 10))
     (<= a41_18_yarn_collar (+ a41_16_cut 10))
     (<= a41_19_stop a41_18_yarn_collar)
     (<= a41_19_stop a41_1_race_end)
     (or (= a41_19_stop a41_18_yarn_collar) (= a41_19_stop a41_1_race_end))
     (>= a41_20_knit_collar (+ a41_18_yarn_collar 20))
     (<= a41_20_knit_collar (+ a41_18_yarn_collar 20))
     (<= a41_21_stop a41_20_knit_collar)
     (<= a41_21_stop a41_1_race_end)
     (or (= a41_21_stop a41_20_knit_collar) (= a41_21_stop a41_1_race_end))
     (>= a41_22_cut (+ a41_20_knit_collar 5))
     (<= a41_22_cut (+ a41_20_knit_collar 5))
     (<= a41_23_stop a41_22_cut)
     (<= a41_23_stop a41_1_race_end)
     (or (= a41_23_stop a41_22_cut) (= a41_23_stop a41_1_race_end))
     (>= a41_24_yarn_body (+ a41_22_cut 10))
     (<= a41_24_yarn_body (+ a41_22_cut 10))
     (<= a41_25_stop a41_24_yarn_body)
     (<= a41_25_stop a41_1_race_end)
     (or (= a41_25_stop a41_24_yarn_body) (= a41_25_stop a41_1_race_end))
     (>= a41_26_knit_body (+ a41_24_yarn_body 50))
     (<= a41_26_knit_body (+ a41_24_yarn_body 50))
     (<= a41_27_stop a41_26_knit_body)
     (<= a41_27_stop a41_1_race_end)
     (or (= a41_27_stop a41_26_knit_body) (= a41_27_stop a41_1_race_end))
     (>= a41_28_cut (+ a41_26_knit_body 5))
     (<= a41_28_cut (+ a41_26_knit_body 5))
     (<= a41_29_stop a41_28_cut)
     (<= a41_29_stop a41_1_race_end)
     (or (= a41_29_stop a41_28_cut) (= a41_29_stop a41_1_race_end))
     (>= a41_30_watch_for_a_piece (+ 0 1))
     (<= a41_31_stop a41_30_watch_for_a_piece)
     (<= a41_31_stop a41_1_race_end)
     (or (= a41_31_stop a41_30_watch_for_a_piece)
         (= a41_31_stop a41_1_race_end))
     (<= a41_32_stop (+ a41_30_watch_for_a_piece 1))
     (<= a41_32_stop (+ a41_1_race_end 1))
     (or (= a41_32_stop (+ a41_30_watch_for_a_piece 1))
         (= a41_32_stop (+ a41_1_race_end 1)))
     (>= a41_33_watch_for_the_cut (+ a41_30_watch_for_a_piece 1))
     (<= a41_34_stop a41_33_watch_for_the_cut)
     (<= a41_34_stop a41_1_race_end)
     (or (= a41_34_stop a41_33_watch_for_the_cut)
         (= a41_34_stop a41_1_race_end))
     (>= a41_35_watch_for_a_piece (+ a41_33_watch_for_the_cut 1))
     (<= a41_36_stop a41_35_watch_for_a_piece)
     (<= a41_36_stop a41_1_race_end)
     (or (= a41_36_stop a41_35_watch_for_a_piece)
         (= a41_36_stop a41_1_race_end))
     (<= a41_37_stop (+ a41_35_watch_for_a_piece 1))
     (<= a41_37_stop (+ a41_1_race_end 1))
     (or (= a41_37_stop (+ a41_35_watch_for_a_piece 1))
         (= a41_37_stop (+ a41_1_race_end 1)))
     (>= a41_38_watch_for_the_cut (+ a41_35_watch_for_a_piece 1))
     (<= a41_39_stop a41_38_watch_for_the_cut)
     (<= a41_39_stop a41_1_race_end)
     (or (= a41_39_stop a41_38_watch_for_the_cut)
         (= a41_39_stop a41_1_race_end))
     (>= a41_40_watch_for_a_piece (+ a41_38_watch_for_the_cut 1))
     (<= a41_41_stop a41_40_watch_for_a_piece)
     (<= a41_41_stop a41_1_race_end)
     (or (= a41_41_stop a41_40_watch_for_a_piece)
         (= a41_41_stop a41_1_race_end))
     (<= a41_42_stop (+ a41_40_watch_for_a_piece 1))
     (<= a41_42_stop (+ a41_1_race_end 1))
     (or (= a41_42_stop (+ a41_40_watch_for_a_piece 1))
         (= a41_42_stop (+ a41_1_race_end 1)))
     (>= a41_43_watch_for_the_cut (+ a41_40_watch_for_a_piece 1))
     (<= a41_44_stop a41_43_watch_for_the_cut)
     (<= a41_44_stop a41_1_race_end)
     (or (= a41_44_stop a41_43_watch_for_the_cut)
         (= a41_44_stop a41_1_race_end))
     (>= a41_45_watch_for_a_piece (+ a41_43_watch_for_the_cut 1))
     (<= a41_46_stop a41_45_watch_for_a_piece)
     (<= a41_46_stop a41_1_race_end)
     (or (= a41_46_stop a41_45_watch_for_a_piece)
         (= a41_46_stop a41_1_race_end))
     (<= a41_47_stop (+ a41_45_watch_for_a_piece 1))
     (<= a41_47_stop (+ a41_1_race_end 1))
     (or (= a41_47_stop (+ a41_45_watch_for_a_piece 1))
         (= a41_47_stop (+ a41_1_race_end 1)))
     (>= a41_48_watch_for_the_cut (+ a41_45_watch_for_a_piece 1))
     (<= a41_49_stop a41_48_watch_for_the_cut)
     (<= a41_49_stop a41_1_race_end)
     (or (= a41_49_stop a41_48_watch_for_the_cut)
         (= a41_49_stop a41_1_race_end))
     (>= a41_50_watch_for_a_piece (+ a41_48_watch_for_the_cut 1))
     (<= a41_51_stop a41_50_watch_for_a_piece)
     (<= a41_51_stop a41_1_race_end)
     (or (= a41_51_stop a41_50_watch_for_a_piece)
         (= a41_51_stop a41_1_race_end))
     (<= a41_52_stop (+ a41_50_watch_for_a_piece 1))
     (<= a41_52_stop (+ a41_1_race_end 1))
     (or (= a41_52_stop (+ a41_50_watch_for_a_piece 1))
         (= a41_52_stop (+ a41_1_race_end 1)))
     (>= a41_53_watch_for_the_cut (+ a41_50_watch_for_a_piece 1))
     (<= a41_54_stop a41_53_watch_for_the_cut)
     (<= a41_54_stop a41_1_race_end)
     (or (= a41_54_stop a41_53_watch_for_the_cut)
         (= a41_54_stop a41_1_race_end))
     (>= a41_55_both_end a41_28_cut)
     (>= a41_55_both_end a41_53_watch_for_the_cut)
     (or (= a41_55_both_end a41_28_cut)
         (= a41_55_both_end a41_53_watch_for_the_cut))
     (>= a41_56_wait (+ 0 1))
     (= a41_1_race_end a41_56_wait)
     (> a41_55_both_end a41_1_race_end)))

; alternative 42 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a42_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a42_2_yarn_sleeve, a42_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a42_3_knit_sleeve, a42_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a42_4_cut, a42_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a42_5_knit_sleeve, a42_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a42_6_cut, a42_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a42_7_yarn_body, a42_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a42_8_knit_body, a42_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a42_9_cut, a42_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a42_10_yarn_collar, a42_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a42_11_knit_collar, a42_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a42_12_cut, a42_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a42_13_yarn_body, a42_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a42_14_knit_body, a42_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a42_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a42_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a42_16_watch_for_a_piece, a42_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a42_17_watch_for_the_cut, a42_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a42_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a42_18_watch_for_a_piece, a42_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a42_19_watch_for_the_cut, a42_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a42_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a42_20_watch_for_a_piece, a42_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a42_21_watch_for_the_cut, a42_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a42_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a42_22_watch_for_a_piece, a42_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a42_23_watch_for_the_cut, a42_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a42_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a42_24_watch_for_a_piece, a42_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a42_27_wait) (active until a42_28_stop), window 1..
;   the task ends at tick a42_1_race_end
(define-fun alt_42 () Bool
 (and (>= a42_2_yarn_sleeve (+ 0 10))
     (<= a42_2_yarn_sleeve (+ 0 10))
     (>= a42_3_knit_sleeve (+ a42_2_yarn_sleeve 30))
     (<= a42_3_knit_sleeve (+ a42_2_yarn_sleeve 30))
     (>= a42_4_cut (+ a42_3_knit_sleeve 5))
     (<= a42_4_cut (+ a42_3_knit_sleeve 5))
     (>= a42_5_knit_sleeve (+ a42_4_cut 30))
     (<= a42_5_knit_sleeve (+ a42_4_cut 30))
     (>= a42_6_cut (+ a42_5_knit_sleeve 5))
     (<= a42_6_cut (+ a42_5_knit_sleeve 5))
     (>= a42_7_yarn_body (+ a42_6_cut 10))
     (<= a42_7_yarn_body (+ a42_6_cut 10))
     (>= a42_8_knit_body (+ a42_7_yarn_body 50))
     (<= a42_8_knit_body (+ a42_7_yarn_body 50))
     (>= a42_9_cut (+ a42_8_knit_body 5))
     (<= a42_9_cut (+ a42_8_knit_body 5))
     (>= a42_10_yarn_collar (+ a42_9_cut 10))
     (<= a42_10_yarn_collar (+ a42_9_cut 10))
     (>= a42_11_knit_collar (+ a42_10_yarn_collar 20))
     (<= a42_11_knit_collar (+ a42_10_yarn_collar 20))
     (>= a42_12_cut (+ a42_11_knit_collar 5))
     (<= a42_12_cut (+ a42_11_knit_collar 5))
     (>= a42_13_yarn_body (+ a42_12_cut 10))
     (<= a42_13_yarn_body (+ a42_12_cut 10))
     (>= a42_14_knit_body (+ a42_13_yarn_body 50))
     (<= a42_14_knit_body (+ a42_13_yarn_body 50))
     (>= a42_15_cut (+ a42_14_knit_body 5))
     (<= a42_15_cut (+ a42_14_knit_body 5))
     (>= a42_16_watch_for_a_piece (+ 0 1))
     (>= a42_17_watch_for_the_cut (+ a42_16_watch_for_a_piece 1))
     (>= a42_18_watch_for_a_piece (+ a42_17_watch_for_the_cut 1))
     (>= a42_19_watch_for_the_cut (+ a42_18_watch_for_a_piece 1))
     (>= a42_20_watch_for_a_piece (+ a42_19_watch_for_the_cut 1))
     (>= a42_21_watch_for_the_cut (+ a42_20_watch_for_a_piece 1))
     (>= a42_22_watch_for_a_piece (+ a42_21_watch_for_the_cut 1))
     (>= a42_23_watch_for_the_cut (+ a42_22_watch_for_a_piece 1))
     (>= a42_24_watch_for_a_piece (+ a42_23_watch_for_the_cut 1))
     (>= a42_25_watch_for_the_cut (+ a42_24_watch_for_a_piece 1))
     (>= a42_26_both_end a42_15_cut)
     (>= a42_26_both_end a42_25_watch_for_the_cut)
     (or (= a42_26_both_end a42_15_cut)
         (= a42_26_both_end a42_25_watch_for_the_cut))
     (>= a42_27_wait (+ 0 1))
     (<= a42_28_stop a42_27_wait)
     (<= a42_28_stop a42_1_race_end)
     (or (= a42_28_stop a42_27_wait) (= a42_28_stop a42_1_race_end))
     (= a42_1_race_end a42_26_both_end)
     (>= a42_27_wait a42_1_race_end)))

; alternative 43 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a43_2_yarn_sleeve) (active until a43_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a43_2_yarn_sleeve, a43_4_knit_sleeve) (active until a43_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a43_4_knit_sleeve, a43_6_cut) (active until a43_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a43_6_cut, a43_8_knit_sleeve) (active until a43_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a43_8_knit_sleeve, a43_10_cut) (active until a43_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a43_10_cut, a43_12_yarn_body) (active until a43_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a43_12_yarn_body, a43_14_knit_body) (active until a43_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a43_14_knit_body, a43_16_cut) (active until a43_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a43_16_cut, a43_18_yarn_collar) (active until a43_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a43_18_yarn_collar, a43_20_knit_collar) (active until a43_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a43_20_knit_collar, a43_22_cut) (active until a43_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a43_22_cut, a43_24_yarn_body) (active until a43_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a43_24_yarn_body, a43_26_knit_body) (active until a43_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a43_26_knit_body, a43_28_cut) (active until a43_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a43_30_watch_for_a_piece) (active until a43_31_stop), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a43_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a43_30_watch_for_a_piece, a43_33_watch_for_the_cut) (active until a43_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a43_33_watch_for_the_cut, a43_35_watch_for_a_piece) (active until a43_36_stop), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a43_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a43_35_watch_for_a_piece, a43_38_watch_for_the_cut) (active until a43_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a43_38_watch_for_the_cut, a43_40_watch_for_a_piece) (active until a43_41_stop), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a43_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a43_40_watch_for_a_piece, a43_43_watch_for_the_cut) (active until a43_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a43_43_watch_for_the_cut, a43_45_watch_for_a_piece) (active until a43_46_stop), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a43_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a43_45_watch_for_a_piece, a43_48_watch_for_the_cut) (active until a43_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a43_48_watch_for_the_cut, a43_50_watch_for_a_piece) (active until a43_51_stop), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a43_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a43_50_watch_for_a_piece, a43_53_watch_for_the_cut) (active until a43_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a43_56_wait), window 1..
;   the task ends at tick a43_1_race_end
(define-fun alt_43 () Bool
 (and (>= a43_2_yarn_sleeve (+ 0 10))
     (<= a43_2_yarn_sleeve (+ 0 10))
     (<= a43_3_stop a43_2_yarn_sleeve)
     (<= a43_3_stop a43_1_race_end)
     (or (= a43_3_stop a43_2_yarn_sleeve) (= a43_3_stop a43_1_race_end))
     (>= a43_4_knit_sleeve (+ a43_2_yarn_sleeve 30))
     (<= a43_4_knit_sleeve (+ a43_2_yarn_sleeve 30))
     (<= a43_5_stop a43_4_knit_sleeve)
     (<= a43_5_stop a43_1_race_end)
     (or (= a43_5_stop a43_4_knit_sleeve) (= a43_5_stop a43_1_race_end))
     (>= a43_6_cut (+ a43_4_knit_sleeve 5))
     (<= a43_6_cut (+ a43_4_knit_sleeve 5))
     (<= a43_7_stop a43_6_cut)
     (<= a43_7_stop a43_1_race_end)
     (or (= a43_7_stop a43_6_cut) (= a43_7_stop a43_1_race_end))
     (>= a43_8_knit_sleeve (+ a43_6_cut 30))
     (<= a43_8_knit_sleeve (+ a43_6_cut 30))
     (<= a43_9_stop a43_8_knit_sleeve)
     (<= a43_9_stop a43_1_race_end)
     (or (= a43_9_stop a43_8_knit_sleeve) (= a43_9_stop a43_1_race_end))
     (>= a43_10_cut (+ a43_8_knit_sleeve 5))
     (<= a43_10_cut (+ a43_8_knit_sleeve 5))
     (<= a43_11_stop a43_10_cut)
     (<= a43_11_stop a43_1_race_end)
     (or (= a43_11_stop a43_10_cut) (= a43_11_stop a43_1_race_end))
     (>= a43_12_yarn_body (+ a43_10_cut 10))
     (<= a43_12_yarn_body (+ a43_10_cut 10))
     (<= a43_13_stop a43_12_yarn_body)
     (<= a43_13_stop a43_1_race_end)
     (or (= a43_13_stop a43_12_yarn_body) (= a43_13_stop a43_1_race_end))
     (>= a43_14_knit_body (+ a43_12_yarn_body 50))
     (<= a43_14_knit_body (+ a43_12_yarn_body 50))
     (<= a43_15_stop a43_14_knit_body)
     (<= a43_15_stop a43_1_race_end)
     (or (= a43_15_stop a43_14_knit_body) (= a43_15_stop a43_1_race_end))
     (>= a43_16_cut (+ a43_14_knit_body 5))
     (<= a43_16_cut (+ a43_14_knit_body 5))
     (<= a43_17_stop a43_16_cut)
     (<= a43_17_stop a43_1_race_end)
     (or (= a43_17_stop a43_16_cut) (= a43_17_stop a43_1_race_end))
     (>= a43_18_yarn_collar (+ a43_16_cut 10))
     (<= a43_18_yarn_collar (+ a43_16_cut 10))
     (<= a43_19_stop a43_18_yarn_collar)
     (<= a43_19_stop a43_1_race_end)
     (or (= a43_19_stop a43_18_yarn_collar) (= a43_19_stop a43_1_race_end))
     (>= a43_20_knit_collar (+ a43_18_yarn_collar 20))
     (<= a43_20_knit_collar (+ a43_18_yarn_collar 20))
     (<= a43_21_stop a43_20_knit_collar)
     (<= a43_21_stop a43_1_race_end)
     (or (= a43_21_stop a43_20_knit_collar) (= a43_21_stop a43_1_race_end))
     (>= a43_22_cut (+ a43_20_knit_collar 5))
     (<= a43_22_cut (+ a43_20_knit_collar 5))
     (<= a43_23_stop a43_22_cut)
     (<= a43_23_stop a43_1_race_end)
     (or (= a43_23_stop a43_22_cut) (= a43_23_stop a43_1_race_end))
     (>= a43_24_yarn_body (+ a43_22_cut 10))
     (<= a43_24_yarn_body (+ a43_22_cut 10))
     (<= a43_25_stop a43_24_yarn_body)
     (<= a43_25_stop a43_1_race_end)
     (or (= a43_25_stop a43_24_yarn_body) (= a43_25_stop a43_1_race_end))
     (>= a43_26_knit_body (+ a43_24_yarn_body 50))
     (<= a43_26_knit_body (+ a43_24_yarn_body 50))
     (<= a43_27_stop a43_26_knit_body)
     (<= a43_27_stop a43_1_race_end)
     (or (= a43_27_stop a43_26_knit_body) (= a43_27_stop a43_1_race_end))
     (>= a43_28_cut (+ a43_26_knit_body 5))
     (<= a43_28_cut (+ a43_26_knit_body 5))
     (<= a43_29_stop a43_28_cut)
     (<= a43_29_stop a43_1_race_end)
     (or (= a43_29_stop a43_28_cut) (= a43_29_stop a43_1_race_end))
     (>= a43_30_watch_for_a_piece (+ 0 1))
     (<= a43_31_stop a43_30_watch_for_a_piece)
     (<= a43_31_stop a43_1_race_end)
     (or (= a43_31_stop a43_30_watch_for_a_piece)
         (= a43_31_stop a43_1_race_end))
     (<= a43_32_stop (+ a43_30_watch_for_a_piece 1))
     (<= a43_32_stop (+ a43_1_race_end 1))
     (or (= a43_32_stop (+ a43_30_watch_for_a_piece 1))
         (= a43_32_stop (+ a43_1_race_end 1)))
     (>= a43_33_watch_for_the_cut (+ a43_30_watch_for_a_piece 1))
     (<= a43_34_stop a43_33_watch_for_the_cut)
     (<= a43_34_stop a43_1_race_end)
     (or (= a43_34_stop a43_33_watch_for_the_cut)
         (= a43_34_stop a43_1_race_end))
     (>= a43_35_watch_for_a_piece (+ a43_33_watch_for_the_cut 1))
     (<= a43_36_stop a43_35_watch_for_a_piece)
     (<= a43_36_stop a43_1_race_end)
     (or (= a43_36_stop a43_35_watch_for_a_piece)
         (= a43_36_stop a43_1_race_end))
     (<= a43_37_stop (+ a43_35_watch_for_a_piece 1))
     (<= a43_37_stop (+ a43_1_race_end 1))
     (or (= a43_37_stop (+ a43_35_watch_for_a_piece 1))
         (= a43_37_stop (+ a43_1_race_end 1)))
     (>= a43_38_watch_for_the_cut (+ a43_35_watch_for_a_piece 1))
     (<= a43_39_stop a43_38_watch_for_the_cut)
     (<= a43_39_stop a43_1_race_end)
     (or (= a43_39_stop a43_38_watch_for_the_cut)
         (= a43_39_stop a43_1_race_end))
     (>= a43_40_watch_for_a_piece (+ a43_38_watch_for_the_cut 1))
     (<= a43_41_stop a43_40_watch_for_a_piece)
     (<= a43_41_stop a43_1_race_end)
     (or (= a43_41_stop a43_40_watch_for_a_piece)
         (= a43_41_stop a43_1_race_end))
     (<= a43_42_stop (+ a43_40_watch_for_a_piece 1))
     (<= a43_42_stop (+ a43_1_race_end 1))
     (or (= a43_42_stop (+ a43_40_watch_for_a_piece 1))
         (= a43_42_stop (+ a43_1_race_end 1)))
     (>= a43_43_watch_for_the_cut (+ a43_40_watch_for_a_piece 1))
     (<= a43_44_stop a43_43_watch_for_the_cut)
     (<= a43_44_stop a43_1_race_end)
     (or (= a43_44_stop a43_43_watch_for_the_cut)
         (= a43_44_stop a43_1_race_end))
     (>= a43_45_watch_for_a_piece (+ a43_43_watch_for_the_cut 1))
     (<= a43_46_stop a43_45_watch_for_a_piece)
     (<= a43_46_stop a43_1_race_end)
     (or (= a43_46_stop a43_45_watch_for_a_piece)
         (= a43_46_stop a43_1_race_end))
     (<= a43_47_stop (+ a43_45_watch_for_a_piece 1))
     (<= a43_47_stop (+ a43_1_race_end 1))
     (or (= a43_47_stop (+ a43_45_watch_for_a_piece 1))
         (= a43_47_stop (+ a43_1_race_end 1)))
     (>= a43_48_watch_for_the_cut (+ a43_45_watch_for_a_piece 1))
     (<= a43_49_stop a43_48_watch_for_the_cut)
     (<= a43_49_stop a43_1_race_end)
     (or (= a43_49_stop a43_48_watch_for_the_cut)
         (= a43_49_stop a43_1_race_end))
     (>= a43_50_watch_for_a_piece (+ a43_48_watch_for_the_cut 1))
     (<= a43_51_stop a43_50_watch_for_a_piece)
     (<= a43_51_stop a43_1_race_end)
     (or (= a43_51_stop a43_50_watch_for_a_piece)
         (= a43_51_stop a43_1_race_end))
     (<= a43_52_stop (+ a43_50_watch_for_a_piece 1))
     (<= a43_52_stop (+ a43_1_race_end 1))
     (or (= a43_52_stop (+ a43_50_watch_for_a_piece 1))
         (= a43_52_stop (+ a43_1_race_end 1)))
     (>= a43_53_watch_for_the_cut (+ a43_50_watch_for_a_piece 1))
     (<= a43_54_stop a43_53_watch_for_the_cut)
     (<= a43_54_stop a43_1_race_end)
     (or (= a43_54_stop a43_53_watch_for_the_cut)
         (= a43_54_stop a43_1_race_end))
     (>= a43_55_both_end a43_28_cut)
     (>= a43_55_both_end a43_53_watch_for_the_cut)
     (or (= a43_55_both_end a43_28_cut)
         (= a43_55_both_end a43_53_watch_for_the_cut))
     (>= a43_56_wait (+ 0 1))
     (= a43_1_race_end a43_56_wait)
     (> a43_55_both_end a43_1_race_end)))

; alternative 44 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a44_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a44_2_yarn_sleeve, a44_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a44_3_knit_sleeve, a44_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a44_4_cut, a44_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a44_5_knit_sleeve, a44_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a44_6_cut, a44_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a44_7_yarn_body, a44_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a44_8_knit_body, a44_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a44_9_cut, a44_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a44_10_yarn_collar, a44_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a44_11_knit_collar, a44_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a44_12_cut, a44_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a44_13_yarn_body, a44_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a44_14_knit_body, a44_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a44_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a44_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a44_16_watch_for_a_piece, a44_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a44_17_watch_for_the_cut, a44_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a44_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a44_18_watch_for_a_piece, a44_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a44_19_watch_for_the_cut, a44_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a44_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a44_20_watch_for_a_piece, a44_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a44_21_watch_for_the_cut, a44_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a44_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a44_22_watch_for_a_piece, a44_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a44_23_watch_for_the_cut, a44_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a44_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a44_24_watch_for_a_piece, a44_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a44_27_wait) (active until a44_28_stop), window 1..
;   the task ends at tick a44_1_race_end
(define-fun alt_44 () Bool
 (and (>= a44_2_yarn_sleeve (+ 0 10))
     (<= a44_2_yarn_sleeve (+ 0 10))
     (>= a44_3_knit_sleeve (+ a44_2_yarn_sleeve 30))
     (<= a44_3_knit_sleeve (+ a44_2_yarn_sleeve 30))
     (>= a44_4_cut (+ a44_3_knit_sleeve 5))
     (<= a44_4_cut (+ a44_3_knit_sleeve 5))
     (>= a44_5_knit_sleeve (+ a44_4_cut 30))
     (<= a44_5_knit_sleeve (+ a44_4_cut 30))
     (>= a44_6_cut (+ a44_5_knit_sleeve 5))
     (<= a44_6_cut (+ a44_5_knit_sleeve 5))
     (>= a44_7_yarn_body (+ a44_6_cut 10))
     (<= a44_7_yarn_body (+ a44_6_cut 10))
     (>= a44_8_knit_body (+ a44_7_yarn_body 50))
     (<= a44_8_knit_body (+ a44_7_yarn_body 50))
     (>= a44_9_cut (+ a44_8_knit_body 5))
     (<= a44_9_cut (+ a44_8_knit_body 5))
     (>= a44_10_yarn_collar (+ a44_9_cut 10))
     (<= a44_10_yarn_collar (+ a44_9_cut 10))
     (>= a44_11_knit_collar (+ a44_10_yarn_collar 20))
     (<= a44_11_knit_collar (+ a44_10_yarn_collar 20))
     (>= a44_12_cut (+ a44_11_knit_collar 5))
     (<= a44_12_cut (+ a44_11_knit_collar 5))
     (>= a44_13_yarn_body (+ a44_12_cut 10))
     (<= a44_13_yarn_body (+ a44_12_cut 10))
     (>= a44_14_knit_body (+ a44_13_yarn_body 50))
     (<= a44_14_knit_body (+ a44_13_yarn_body 50))
     (>= a44_15_cut (+ a44_14_knit_body 5))
     (<= a44_15_cut (+ a44_14_knit_body 5))
     (>= a44_16_watch_for_a_piece (+ 0 1))
     (>= a44_17_watch_for_the_cut (+ a44_16_watch_for_a_piece 1))
     (>= a44_18_watch_for_a_piece (+ a44_17_watch_for_the_cut 1))
     (>= a44_19_watch_for_the_cut (+ a44_18_watch_for_a_piece 1))
     (>= a44_20_watch_for_a_piece (+ a44_19_watch_for_the_cut 1))
     (>= a44_21_watch_for_the_cut (+ a44_20_watch_for_a_piece 1))
     (>= a44_22_watch_for_a_piece (+ a44_21_watch_for_the_cut 1))
     (>= a44_23_watch_for_the_cut (+ a44_22_watch_for_a_piece 1))
     (>= a44_24_watch_for_a_piece (+ a44_23_watch_for_the_cut 1))
     (>= a44_25_watch_for_the_cut (+ a44_24_watch_for_a_piece 1))
     (>= a44_26_both_end a44_15_cut)
     (>= a44_26_both_end a44_25_watch_for_the_cut)
     (or (= a44_26_both_end a44_15_cut)
         (= a44_26_both_end a44_25_watch_for_the_cut))
     (>= a44_27_wait (+ 0 1))
     (<= a44_28_stop a44_27_wait)
     (<= a44_28_stop a44_1_race_end)
     (or (= a44_28_stop a44_27_wait) (= a44_28_stop a44_1_race_end))
     (= a44_1_race_end a44_26_both_end)
     (>= a44_27_wait a44_1_race_end)))

; alternative 45 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a45_2_yarn_sleeve) (active until a45_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a45_2_yarn_sleeve, a45_4_knit_sleeve) (active until a45_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a45_4_knit_sleeve, a45_6_cut) (active until a45_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a45_6_cut, a45_8_knit_sleeve) (active until a45_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a45_8_knit_sleeve, a45_10_cut) (active until a45_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a45_10_cut, a45_12_yarn_body) (active until a45_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a45_12_yarn_body, a45_14_knit_body) (active until a45_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a45_14_knit_body, a45_16_cut) (active until a45_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a45_16_cut, a45_18_yarn_collar) (active until a45_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a45_18_yarn_collar, a45_20_knit_collar) (active until a45_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a45_20_knit_collar, a45_22_cut) (active until a45_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a45_22_cut, a45_24_yarn_body) (active until a45_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a45_24_yarn_body, a45_26_knit_body) (active until a45_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a45_26_knit_body, a45_28_cut) (active until a45_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a45_30_watch_for_a_piece) (active until a45_31_stop), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a45_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a45_30_watch_for_a_piece, a45_33_watch_for_the_cut) (active until a45_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a45_33_watch_for_the_cut, a45_35_watch_for_a_piece) (active until a45_36_stop), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a45_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a45_35_watch_for_a_piece, a45_38_watch_for_the_cut) (active until a45_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a45_38_watch_for_the_cut, a45_40_watch_for_a_piece) (active until a45_41_stop), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a45_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a45_40_watch_for_a_piece, a45_43_watch_for_the_cut) (active until a45_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a45_43_watch_for_the_cut, a45_45_watch_for_a_piece) (active until a45_46_stop), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a45_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a45_45_watch_for_a_piece, a45_48_watch_for_the_cut) (active until a45_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a45_48_watch_for_the_cut, a45_50_watch_for_a_piece) (active until a45_51_stop), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a45_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a45_50_watch_for_a_piece, a45_53_watch_for_the_cut) (active until a45_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a45_56_wait), window 1..
;   the task ends at tick a45_1_race_end
(define-fun alt_45 () Bool
 (and (>= a45_2_yarn_sleeve (+ 0 10))
     (<= a45_2_yarn_sleeve (+ 0 10))
     (<= a45_3_stop a45_2_yarn_sleeve)
     (<= a45_3_stop a45_1_race_end)
     (or (= a45_3_stop a45_2_yarn_sleeve) (= a45_3_stop a45_1_race_end))
     (>= a45_4_knit_sleeve (+ a45_2_yarn_sleeve 30))
     (<= a45_4_knit_sleeve (+ a45_2_yarn_sleeve 30))
     (<= a45_5_stop a45_4_knit_sleeve)
     (<= a45_5_stop a45_1_race_end)
     (or (= a45_5_stop a45_4_knit_sleeve) (= a45_5_stop a45_1_race_end))
     (>= a45_6_cut (+ a45_4_knit_sleeve 5))
     (<= a45_6_cut (+ a45_4_knit_sleeve 5))
     (<= a45_7_stop a45_6_cut)
     (<= a45_7_stop a45_1_race_end)
     (or (= a45_7_stop a45_6_cut) (= a45_7_stop a45_1_race_end))
     (>= a45_8_knit_sleeve (+ a45_6_cut 30))
     (<= a45_8_knit_sleeve (+ a45_6_cut 30))
     (<= a45_9_stop a45_8_knit_sleeve)
     (<= a45_9_stop a45_1_race_end)
     (or (= a45_9_stop a45_8_knit_sleeve) (= a45_9_stop a45_1_race_end))
     (>= a45_10_cut (+ a45_8_knit_sleeve 5))
     (<= a45_10_cut (+ a45_8_knit_sleeve 5))
     (<= a45_11_stop a45_10_cut)
     (<= a45_11_stop a45_1_race_end)
     (or (= a45_11_stop a45_10_cut) (= a45_11_stop a45_1_race_end))
     (>= a45_12_yarn_body (+ a45_10_cut 10))
     (<= a45_12_yarn_body (+ a45_10_cut 10))
     (<= a45_13_stop a45_12_yarn_body)
     (<= a45_13_stop a45_1_race_end)
     (or (= a45_13_stop a45_12_yarn_body) (= a45_13_stop a45_1_race_end))
     (>= a45_14_knit_body (+ a45_12_yarn_body 50))
     (<= a45_14_knit_body (+ a45_12_yarn_body 50))
     (<= a45_15_stop a45_14_knit_body)
     (<= a45_15_stop a45_1_race_end)
     (or (= a45_15_stop a45_14_knit_body) (= a45_15_stop a45_1_race_end))
     (>= a45_16_cut (+ a45_14_knit_body 5))
     (<= a45_16_cut (+ a45_14_knit_body 5))
     (<= a45_17_stop a45_16_cut)
     (<= a45_17_stop a45_1_race_end)
     (or (= a45_17_stop a45_16_cut) (= a45_17_stop a45_1_race_end))
     (>= a45_18_yarn_collar (+ a45_16_cut 10))
     (<= a45_18_yarn_collar (+ a45_16_cut 10))
     (<= a45_19_stop a45_18_yarn_collar)
     (<= a45_19_stop a45_1_race_end)
     (or (= a45_19_stop a45_18_yarn_collar) (= a45_19_stop a45_1_race_end))
     (>= a45_20_knit_collar (+ a45_18_yarn_collar 20))
     (<= a45_20_knit_collar (+ a45_18_yarn_collar 20))
     (<= a45_21_stop a45_20_knit_collar)
     (<= a45_21_stop a45_1_race_end)
     (or (= a45_21_stop a45_20_knit_collar) (= a45_21_stop a45_1_race_end))
     (>= a45_22_cut (+ a45_20_knit_collar 5))
     (<= a45_22_cut (+ a45_20_knit_collar 5))
     (<= a45_23_stop a45_22_cut)
     (<= a45_23_stop a45_1_race_end)
     (or (= a45_23_stop a45_22_cut) (= a45_23_stop a45_1_race_end))
     (>= a45_24_yarn_body (+ a45_22_cut 10))
     (<= a45_24_yarn_body (+ a45_22_cut 10))
     (<= a45_25_stop a45_24_yarn_body)
     (<= a45_25_stop a45_1_race_end)
     (or (= a45_25_stop a45_24_yarn_body) (= a45_25_stop a45_1_race_end))
     (>= a45_26_knit_body (+ a45_24_yarn_body 50))
     (<= a45_26_knit_body (+ a45_24_yarn_body 50))
     (<= a45_27_stop a45_26_knit_body)
     (<= a45_27_stop a45_1_race_end)
     (or (= a45_27_stop a45_26_knit_body) (= a45_27_stop a45_1_race_end))
     (>= a45_28_cut (+ a45_26_knit_body 5))
     (<= a45_28_cut (+ a45_26_knit_body 5))
     (<= a45_29_stop a45_28_cut)
     (<= a45_29_stop a45_1_race_end)
     (or (= a45_29_stop a45_28_cut) (= a45_29_stop a45_1_race_end))
     (>= a45_30_watch_for_a_piece (+ 0 1))
     (<= a45_31_stop a45_30_watch_for_a_piece)
     (<= a45_31_stop a45_1_race_end)
     (or (= a45_31_stop a45_30_watch_for_a_piece)
         (= a45_31_stop a45_1_race_end))
     (<= a45_32_stop (+ a45_30_watch_for_a_piece 1))
     (<= a45_32_stop (+ a45_1_race_end 1))
     (or (= a45_32_stop (+ a45_30_watch_for_a_piece 1))
         (= a45_32_stop (+ a45_1_race_end 1)))
     (>= a45_33_watch_for_the_cut (+ a45_30_watch_for_a_piece 1))
     (<= a45_34_stop a45_33_watch_for_the_cut)
     (<= a45_34_stop a45_1_race_end)
     (or (= a45_34_stop a45_33_watch_for_the_cut)
         (= a45_34_stop a45_1_race_end))
     (>= a45_35_watch_for_a_piece (+ a45_33_watch_for_the_cut 1))
     (<= a45_36_stop a45_35_watch_for_a_piece)
     (<= a45_36_stop a45_1_race_end)
     (or (= a45_36_stop a45_35_watch_for_a_piece)
         (= a45_36_stop a45_1_race_end))
     (<= a45_37_stop (+ a45_35_watch_for_a_piece 1))
     (<= a45_37_stop (+ a45_1_race_end 1))
     (or (= a45_37_stop (+ a45_35_watch_for_a_piece 1))
         (= a45_37_stop (+ a45_1_race_end 1)))
     (>= a45_38_watch_for_the_cut (+ a45_35_watch_for_a_piece 1))
     (<= a45_39_stop a45_38_watch_for_the_cut)
     (<= a45_39_stop a45_1_race_end)
     (or (= a45_39_stop a45_38_watch_for_the_cut)
         (= a45_39_stop a45_1_race_end))
     (>= a45_40_watch_for_a_piece (+ a45_38_watch_for_the_cut 1))
     (<= a45_41_stop a45_40_watch_for_a_piece)
     (<= a45_41_stop a45_1_race_end)
     (or (= a45_41_stop a45_40_watch_for_a_piece)
         (= a45_41_stop a45_1_race_end))
     (<= a45_42_stop (+ a45_40_watch_for_a_piece 1))
     (<= a45_42_stop (+ a45_1_race_end 1))
     (or (= a45_42_stop (+ a45_40_watch_for_a_piece 1))
         (= a45_42_stop (+ a45_1_race_end 1)))
     (>= a45_43_watch_for_the_cut (+ a45_40_watch_for_a_piece 1))
     (<= a45_44_stop a45_43_watch_for_the_cut)
     (<= a45_44_stop a45_1_race_end)
     (or (= a45_44_stop a45_43_watch_for_the_cut)
         (= a45_44_stop a45_1_race_end))
     (>= a45_45_watch_for_a_piece (+ a45_43_watch_for_the_cut 1))
     (<= a45_46_stop a45_45_watch_for_a_piece)
     (<= a45_46_stop a45_1_race_end)
     (or (= a45_46_stop a45_45_watch_for_a_piece)
         (= a45_46_stop a45_1_race_end))
     (<= a45_47_stop (+ a45_45_watch_for_a_piece 1))
     (<= a45_47_stop (+ a45_1_race_end 1))
     (or (= a45_47_stop (+ a45_45_watch_for_a_piece 1))
         (= a45_47_stop (+ a45_1_race_end 1)))
     (>= a45_48_watch_for_the_cut (+ a45_45_watch_for_a_piece 1))
     (<= a45_49_stop a45_48_watch_for_the_cut)
     (<= a45_49_stop a45_1_race_end)
     (or (= a45_49_stop a45_48_watch_for_the_cut)
         (= a45_49_stop a45_1_race_end))
     (>= a45_50_watch_for_a_piece (+ a45_48_watch_for_the_cut 1))
     (<= a45_51_stop a45_50_watch_for_a_piece)
     (<= a45_51_stop a45_1_race_end)
     (or (= a45_51_stop a45_50_watch_for_a_piece)
         (= a45_51_stop a45_1_race_end))
     (<= a45_52_stop (+ a45_50_watch_for_a_piece 1))
     (<= a45_52_stop (+ a45_1_race_end 1))
     (or (= a45_52_stop (+ a45_50_watch_for_a_piece 1))
         (= a45_52_stop (+ a45_1_race_end 1)))
     (>= a45_53_watch_for_the_cut (+ a45_50_watch_for_a_piece 1))
     (<= a45_54_stop a45_53_watch_for_the_cut)
     (<= a45_54_stop a45_1_race_end)
     (or (= a45_54_stop a45_53_watch_for_the_cut)
         (= a45_54_stop a45_1_race_end))
     (>= a45_55_both_end a45_28_cut)
     (>= a45_55_both_end a45_53_watch_for_the_cut)
     (or (= a45_55_both_end a45_28_cut)
         (= a45_55_both_end a45_53_watch_for_the_cut))
     (>= a45_56_wait (+ 0 1))
     (= a45_1_race_end a45_56_wait)
     (> a45_55_both_end a45_1_race_end)))

; alternative 46 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a46_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a46_2_yarn_sleeve, a46_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a46_3_knit_sleeve, a46_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a46_4_cut, a46_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a46_5_knit_sleeve, a46_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a46_6_cut, a46_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a46_7_yarn_body, a46_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a46_8_knit_body, a46_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a46_9_cut, a46_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a46_10_yarn_collar, a46_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a46_11_knit_collar, a46_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a46_12_cut, a46_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a46_13_yarn_body, a46_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a46_14_knit_body, a46_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a46_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a46_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a46_16_watch_for_a_piece, a46_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a46_17_watch_for_the_cut, a46_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a46_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a46_18_watch_for_a_piece, a46_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a46_19_watch_for_the_cut, a46_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a46_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a46_20_watch_for_a_piece, a46_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a46_21_watch_for_the_cut, a46_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a46_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a46_22_watch_for_a_piece, a46_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a46_23_watch_for_the_cut, a46_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a46_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a46_24_watch_for_a_piece, a46_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a46_27_wait) (active until a46_28_stop), window 1..
;   the task ends at tick a46_1_race_end
(define-fun alt_46 () Bool
 (and (>= a46_2_yarn_sleeve (+ 0 10))
     (<= a46_2_yarn_sleeve (+ 0 10))
     (>= a46_3_knit_sleeve (+ a46_2_yarn_sleeve 30))
     (<= a46_3_knit_sleeve (+ a46_2_yarn_sleeve 30))
     (>= a46_4_cut (+ a46_3_knit_sleeve 5))
     (<= a46_4_cut (+ a46_3_knit_sleeve 5))
     (>= a46_5_knit_sleeve (+ a46_4_cut 30))
     (<= a46_5_knit_sleeve (+ a46_4_cut 30))
     (>= a46_6_cut (+ a46_5_knit_sleeve 5))
     (<= a46_6_cut (+ a46_5_knit_sleeve 5))
     (>= a46_7_yarn_body (+ a46_6_cut 10))
     (<= a46_7_yarn_body (+ a46_6_cut 10))
     (>= a46_8_knit_body (+ a46_7_yarn_body 50))
     (<= a46_8_knit_body (+ a46_7_yarn_body 50))
     (>= a46_9_cut (+ a46_8_knit_body 5))
     (<= a46_9_cut (+ a46_8_knit_body 5))
     (>= a46_10_yarn_collar (+ a46_9_cut 10))
     (<= a46_10_yarn_collar (+ a46_9_cut 10))
     (>= a46_11_knit_collar (+ a46_10_yarn_collar 20))
     (<= a46_11_knit_collar (+ a46_10_yarn_collar 20))
     (>= a46_12_cut (+ a46_11_knit_collar 5))
     (<= a46_12_cut (+ a46_11_knit_collar 5))
     (>= a46_13_yarn_body (+ a46_12_cut 10))
     (<= a46_13_yarn_body (+ a46_12_cut 10))
     (>= a46_14_knit_body (+ a46_13_yarn_body 50))
     (<= a46_14_knit_body (+ a46_13_yarn_body 50))
     (>= a46_15_cut (+ a46_14_knit_body 5))
     (<= a46_15_cut (+ a46_14_knit_body 5))
     (>= a46_16_watch_for_a_piece (+ 0 1))
     (>= a46_17_watch_for_the_cut (+ a46_16_watch_for_a_piece 1))
     (>= a46_18_watch_for_a_piece (+ a46_17_watch_for_the_cut 1))
     (>= a46_19_watch_for_the_cut (+ a46_18_watch_for_a_piece 1))
     (>= a46_20_watch_for_a_piece (+ a46_19_watch_for_the_cut 1))
     (>= a46_21_watch_for_the_cut (+ a46_20_watch_for_a_piece 1))
     (>= a46_22_watch_for_a_piece (+ a46_21_watch_for_the_cut 1))
     (>= a46_23_watch_for_the_cut (+ a46_22_watch_for_a_piece 1))
     (>= a46_24_watch_for_a_piece (+ a46_23_watch_for_the_cut 1))
     (>= a46_25_watch_for_the_cut (+ a46_24_watch_for_a_piece 1))
     (>= a46_26_both_end a46_15_cut)
     (>= a46_26_both_end a46_25_watch_for_the_cut)
     (or (= a46_26_both_end a46_15_cut)
         (= a46_26_both_end a46_25_watch_for_the_cut))
     (>= a46_27_wait (+ 0 1))
     (<= a46_28_stop a46_27_wait)
     (<= a46_28_stop a46_1_race_end)
     (or (= a46_28_stop a46_27_wait) (= a46_28_stop a46_1_race_end))
     (= a46_1_race_end a46_26_both_end)
     (>= a46_27_wait a46_1_race_end)))

; alternative 47 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a47_2_yarn_sleeve) (active until a47_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a47_2_yarn_sleeve, a47_4_knit_sleeve) (active until a47_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a47_4_knit_sleeve, a47_6_cut) (active until a47_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a47_6_cut, a47_8_knit_sleeve) (active until a47_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a47_8_knit_sleeve, a47_10_cut) (active until a47_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a47_10_cut, a47_12_yarn_body) (active until a47_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a47_12_yarn_body, a47_14_knit_body) (active until a47_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a47_14_knit_body, a47_16_cut) (active until a47_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a47_16_cut, a47_18_yarn_collar) (active until a47_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a47_18_yarn_collar, a47_20_knit_collar) (active until a47_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a47_20_knit_collar, a47_22_cut) (active until a47_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a47_22_cut, a47_24_yarn_body) (active until a47_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a47_24_yarn_body, a47_26_knit_body) (active until a47_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a47_26_knit_body, a47_28_cut) (active until a47_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a47_30_watch_for_a_piece) (active until a47_31_stop), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a47_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a47_30_watch_for_a_piece, a47_33_watch_for_the_cut) (active until a47_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a47_33_watch_for_the_cut, a47_35_watch_for_a_piece) (active until a47_36_stop), window 1..
;   #19 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a47_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a47_35_watch_for_a_piece, a47_38_watch_for_the_cut) (active until a47_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a47_38_watch_for_the_cut, a47_40_watch_for_a_piece) (active until a47_41_stop), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a47_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a47_40_watch_for_a_piece, a47_43_watch_for_the_cut) (active until a47_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a47_43_watch_for_the_cut, a47_45_watch_for_a_piece) (active until a47_46_stop), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a47_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a47_45_watch_for_a_piece, a47_48_watch_for_the_cut) (active until a47_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a47_48_watch_for_the_cut, a47_50_watch_for_a_piece) (active until a47_51_stop), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a47_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a47_50_watch_for_a_piece, a47_53_watch_for_the_cut) (active until a47_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a47_56_wait), window 1..
;   the task ends at tick a47_1_race_end
(define-fun alt_47 () Bool
 (and (>= a47_2_yarn_sleeve (+ 0 10))
     (<= a47_2_yarn_sleeve (+ 0 10))
     (<= a47_3_stop a47_2_yarn_sleeve)
     (<= a47_3_stop a47_1_race_end)
     (or (= a47_3_stop a47_2_yarn_sleeve) (= a47_3_stop a47_1_race_end))
     (>= a47_4_knit_sleeve (+ a47_2_yarn_sleeve 30))
     (<= a47_4_knit_sleeve (+ a47_2_yarn_sleeve 30))
     (<= a47_5_stop a47_4_knit_sleeve)
     (<= a47_5_stop a47_1_race_end)
     (or (= a47_5_stop a47_4_knit_sleeve) (= a47_5_stop a47_1_race_end))
     (>= a47_6_cut (+ a47_4_knit_sleeve 5))
     (<= a47_6_cut (+ a47_4_knit_sleeve 5))
     (<= a47_7_stop a47_6_cut)
     (<= a47_7_stop a47_1_race_end)
     (or (= a47_7_stop a47_6_cut) (= a47_7_stop a47_1_race_end))
     (>= a47_8_knit_sleeve (+ a47_6_cut 30))
     (<= a47_8_knit_sleeve (+ a47_6_cut 30))
     (<= a47_9_stop a47_8_knit_sleeve)
     (<= a47_9_stop a47_1_race_end)
     (or (= a47_9_stop a47_8_knit_sleeve) (= a47_9_stop a47_1_race_end))
     (>= a47_10_cut (+ a47_8_knit_sleeve 5))
     (<= a47_10_cut (+ a47_8_knit_sleeve 5))
     (<= a47_11_stop a47_10_cut)
     (<= a47_11_stop a47_1_race_end)
     (or (= a47_11_stop a47_10_cut) (= a47_11_stop a47_1_race_end))
     (>= a47_12_yarn_body (+ a47_10_cut 10))
     (<= a47_12_yarn_body (+ a47_10_cut 10))
     (<= a47_13_stop a47_12_yarn_body)
     (<= a47_13_stop a47_1_race_end)
     (or (= a47_13_stop a47_12_yarn_body) (= a47_13_stop a47_1_race_end))
     (>= a47_14_knit_body (+ a47_12_yarn_body 50))
     (<= a47_14_knit_body (+ a47_12_yarn_body 50))
     (<= a47_15_stop a47_14_knit_body)
     (<= a47_15_stop a47_1_race_end)
     (or (= a47_15_stop a47_14_knit_body) (= a47_15_stop a47_1_race_end))
     (>= a47_16_cut (+ a47_14_knit_body 5))
     (<= a47_16_cut (+ a47_14_knit_body 5))
     (<= a47_17_stop a47_16_cut)
     (<= a47_17_stop a47_1_race_end)
     (or (= a47_17_stop a47_16_cut) (= a47_17_stop a47_1_race_end))
     (>= a47_18_yarn_collar (+ a47_16_cut 10))
     (<= a47_18_yarn_collar (+ a47_16_cut 10))
     (<= a47_19_stop a47_18_yarn_collar)
     (<= a47_19_stop a47_1_race_end)
     (or (= a47_19_stop a47_18_yarn_collar) (= a47_19_stop a47_1_race_end))
     (>= a47_20_knit_collar (+ a47_18_yarn_collar 20))
     (<= a47_20_knit_collar (+ a47_18_yarn_collar 20))
     (<= a47_21_stop a47_20_knit_collar)
     (<= a47_21_stop a47_1_race_end)
     (or (= a47_21_stop a47_20_knit_collar) (= a47_21_stop a47_1_race_end))
     (>= a47_22_cut (+ a47_20_knit_collar 5))
     (<= a47_22_cut (+ a47_20_knit_collar 5))
     (<= a47_23_stop a47_22_cut)
     (<= a47_23_stop a47_1_race_end)
     (or (= a47_23_stop a47_22_cut) (= a47_23_stop a47_1_race_end))
     (>= a47_24_yarn_body (+ a47_22_cut 10))
     (<= a47_24_yarn_body (+ a47_22_cut 10))
     (<= a47_25_stop a47_24_yarn_body)
     (<= a47_25_stop a47_1_race_end)
     (or (= a47_25_stop a47_24_yarn_body) (= a47_25_stop a47_1_race_end))
     (>= a47_26_knit_body (+ a47_24_yarn_body 50))
     (<= a47_26_knit_body (+ a47_24_yarn_body 50))
     (<= a47_27_stop a47_26_knit_body)
     (<= a47_27_stop a47_1_race_end)
     (or (= a47_27_stop a47_26_knit_body) (= a47_27_stop a47_1_race_end))
     (>= a47_28_cut (+ a47_26_knit_body 5))
     (<= a47_28_cut (+ a47_26_knit_body 5))
     (<= a47_29_stop a47_28_cut)
     (<= a47_29_stop a47_1_race_end)
     (or (= a47_29_stop a47_28_cut) (= a47_29_stop a47_1_race_end))
     (>= a47_30_watch_for_a_piece (+ 0 1))
     (<= a47_31_stop a47_30_watch_for_a_piece)
     (<= a47_31_stop a47_1_race_end)
     (or (= a47_31_stop a47_30_watch_for_a_piece)
         (= a47_31_stop a47_1_race_end))
     (<= a47_32_stop (+ a47_30_watch_for_a_piece 1))
     (<= a47_32_stop (+ a47_1_race_end 1))
     (or (= a47_32_stop (+ a47_30_watch_for_a_piece 1))
         (= a47_32_stop (+ a47_1_race_end 1)))
     (>= a47_33_watch_for_the_cut (+ a47_30_watch_for_a_piece 1))
     (<= a47_34_stop a47_33_watch_for_the_cut)
     (<= a47_34_stop a47_1_race_end)
     (or (= a47_34_stop a47_33_watch_for_the_cut)
         (= a47_34_stop a47_1_race_end))
     (>= a47_35_watch_for_a_piece (+ a47_33_watch_for_the_cut 1))
     (<= a47_36_stop a47_35_watch_for_a_piece)
     (<= a47_36_stop a47_1_race_end)
     (or (= a47_36_stop a47_35_watch_for_a_piece)
         (= a47_36_stop a47_1_race_end))
     (<= a47_37_stop (+ a47_35_watch_for_a_piece 1))
     (<= a47_37_stop (+ a47_1_race_end 1))
     (or (= a47_37_stop (+ a47_35_watch_for_a_piece 1))
         (= a47_37_stop (+ a47_1_race_end 1)))
     (>= a47_38_watch_for_the_cut (+ a47_35_watch_for_a_piece 1))
     (<= a47_39_stop a47_38_watch_for_the_cut)
     (<= a47_39_stop a47_1_race_end)
     (or (= a47_39_stop a47_38_watch_for_the_cut)
         (= a47_39_stop a47_1_race_end))
     (>= a47_40_watch_for_a_piece (+ a47_38_watch_for_the_cut 1))
     (<= a47_41_stop a47_40_watch_for_a_piece)
     (<= a47_41_stop a47_1_race_end)
     (or (= a47_41_stop a47_40_watch_for_a_piece)
         (= a47_41_stop a47_1_race_end))
     (<= a47_42_stop (+ a47_40_watch_for_a_piece 1))
     (<= a47_42_stop (+ a47_1_race_end 1))
     (or (= a47_42_stop (+ a47_40_watch_for_a_piece 1))
         (= a47_42_stop (+ a47_1_race_end 1)))
     (>= a47_43_watch_for_the_cut (+ a47_40_watch_for_a_piece 1))
     (<= a47_44_stop a47_43_watch_for_the_cut)
     (<= a47_44_stop a47_1_race_end)
     (or (= a47_44_stop a47_43_watch_for_the_cut)
         (= a47_44_stop a47_1_race_end))
     (>= a47_45_watch_for_a_piece (+ a47_43_watch_for_the_cut 1))
     (<= a47_46_stop a47_45_watch_for_a_piece)
     (<= a47_46_stop a47_1_race_end)
     (or (= a47_46_stop a47_45_watch_for_a_piece)
         (= a47_46_stop a47_1_race_end))
     (<= a47_47_stop (+ a47_45_watch_for_a_piece 1))
     (<= a47_47_stop (+ a47_1_race_end 1))
     (or (= a47_47_stop (+ a47_45_watch_for_a_piece 1))
         (= a47_47_stop (+ a47_1_race_end 1)))
     (>= a47_48_watch_for_the_cut (+ a47_45_watch_for_a_piece 1))
     (<= a47_49_stop a47_48_watch_for_the_cut)
     (<= a47_49_stop a47_1_race_end)
     (or (= a47_49_stop a47_48_watch_for_the_cut)
         (= a47_49_stop a47_1_race_end))
     (>= a47_50_watch_for_a_piece (+ a47_48_watch_for_the_cut 1))
     (<= a47_51_stop a47_50_watch_for_a_piece)
     (<= a47_51_stop a47_1_race_end)
     (or (= a47_51_stop a47_50_watch_for_a_piece)
         (= a47_51_stop a47_1_race_end))
     (<= a47_52_stop (+ a47_50_watch_for_a_piece 1))
     (<= a47_52_stop (+ a47_1_race_end 1))
     (or (= a47_52_stop (+ a47_50_watch_for_a_piece 1))
         (= a47_52_stop (+ a47_1_race_end 1)))
     (>= a47_53_watch_for_the_cut (+ a47_50_watch_for_a_piece 1))
     (<= a47_54_stop a47_53_watch_for_the_cut)
     (<= a47_54_stop a47_1_race_end)
     (or (= a47_54_stop a47_53_watch_for_the_cut)
         (= a47_54_stop a47_1_race_end))
     (>= a47_55_both_end a47_28_cut)
     (>= a47_55_both_end a47_53_watch_for_the_cut)
     (or (= a47_55_both_end a47_28_cut)
         (= a47_55_both_end a47_53_watch_for_the_cut))
     (>= a47_56_wait (+ 0 1))
     (= a47_1_race_end a47_56_wait)
     (> a47_55_both_end a47_1_race_end)))

; alternative 48 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a48_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a48_2_yarn_sleeve, a48_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a48_3_knit_sleeve, a48_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a48_4_cut, a48_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a48_5_knit_sleeve, a48_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a48_6_cut, a48_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a48_7_yarn_body, a48_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a48_8_knit_body, a48_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a48_9_cut, a48_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a48_10_yarn_collar, a48_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a48_11_knit_collar, a48_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a48_12_cut, a48_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a48_13_yarn_body, a48_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a48_14_knit_body, a48_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a48_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a48_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a48_16_watch_for_a_piece, a48_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a48_17_watch_for_the_cut, a48_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a48_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a48_18_watch_for_a_piece, a48_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a48_19_watch_for_the_cut, a48_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a48_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a48_20_watch_for_a_piece, a48_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a48_21_watch_for_the_cut, a48_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a48_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a48_22_watch_for_a_piece, a48_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a48_23_watch_for_the_cut, a48_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a48_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a48_24_watch_for_a_piece, a48_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a48_27_wait) (active until a48_28_stop), window 1..
;   the task ends at tick a48_1_race_end
(define-fun alt_48 () Bool
 (and (>= a48_2_yarn_sleeve (+ 0 10))
     (<= a48_2_yarn_sleeve (+ 0 10))
     (>= a48_3_knit_sleeve (+ a48_2_yarn_sleeve 30))
     (<= a48_3_knit_sleeve (+ a48_2_yarn_sleeve 30))
     (>= a48_4_cut (+ a48_3_knit_sleeve 5))
     (<= a48_4_cut (+ a48_3_knit_sleeve 5))
     (>= a48_5_knit_sleeve (+ a48_4_cut 30))
     (<= a48_5_knit_sleeve (+ a48_4_cut 30))
     (>= a48_6_cut (+ a48_5_knit_sleeve 5))
     (<= a48_6_cut (+ a48_5_knit_sleeve 5))
     (>= a48_7_yarn_body (+ a48_6_cut 10))
     (<= a48_7_yarn_body (+ a48_6_cut 10))
     (>= a48_8_knit_body (+ a48_7_yarn_body 50))
     (<= a48_8_knit_body (+ a48_7_yarn_body 50))
     (>= a48_9_cut (+ a48_8_knit_body 5))
     (<= a48_9_cut (+ a48_8_knit_body 5))
     (>= a48_10_yarn_collar (+ a48_9_cut 10))
     (<= a48_10_yarn_collar (+ a48_9_cut 10))
     (>= a48_11_knit_collar (+ a48_10_yarn_collar 20))
     (<= a48_11_knit_collar (+ a48_10_yarn_collar 20))
     (>= a48_12_cut (+ a48_11_knit_collar 5))
     (<= a48_12_cut (+ a48_11_knit_collar 5))
     (>= a48_13_yarn_body (+ a48_12_cut 10))
     (<= a48_13_yarn_body (+ a48_12_cut 10))
     (>= a48_14_knit_body (+ a48_13_yarn_body 50))
     (<= a48_14_knit_body (+ a48_13_yarn_body 50))
     (>= a48_15_cut (+ a48_14_knit_body 5))
     (<= a48_15_cut (+ a48_14_knit_body 5))
     (>= a48_16_watch_for_a_piece (+ 0 1))
     (>= a48_17_watch_for_the_cut (+ a48_16_watch_for_a_piece 1))
     (>= a48_18_watch_for_a_piece (+ a48_17_watch_for_the_cut 1))
     (>= a48_19_watch_for_the_cut (+ a48_18_watch_for_a_piece 1))
     (>= a48_20_watch_for_a_piece (+ a48_19_watch_for_the_cut 1))
     (>= a48_21_watch_for_the_cut (+ a48_20_watch_for_a_piece 1))
     (>= a48_22_watch_for_a_piece (+ a48_21_watch_for_the_cut 1))
     (>= a48_23_watch_for_the_cut (+ a48_22_watch_for_a_piece 1))
     (>= a48_24_watch_for_a_piece (+ a48_23_watch_for_the_cut 1))
     (>= a48_25_watch_for_the_cut (+ a48_24_watch_for_a_piece 1))
     (>= a48_26_both_end a48_15_cut)
     (>= a48_26_both_end a48_25_watch_for_the_cut)
     (or (= a48_26_both_end a48_15_cut)
         (= a48_26_both_end a48_25_watch_for_the_cut))
     (>= a48_27_wait (+ 0 1))
     (<= a48_28_stop a48_27_wait)
     (<= a48_28_stop a48_1_race_end)
     (or (= a48_28_stop a48_27_wait) (= a48_28_stop a48_1_race_end))
     (= a48_1_race_end a48_26_both_end)
     (>= a48_27_wait a48_1_race_end)))

; alternative 49 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a49_2_yarn_sleeve) (active until a49_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a49_2_yarn_sleeve, a49_4_knit_sleeve) (active until a49_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a49_4_knit_sleeve, a49_6_cut) (active until a49_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a49_6_cut, a49_8_knit_sleeve) (active until a49_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a49_8_knit_sleeve, a49_10_cut) (active until a49_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a49_10_cut, a49_12_yarn_body) (active until a49_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a49_12_yarn_body, a49_14_knit_body) (active until a49_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a49_14_knit_body, a49_16_cut) (active until a49_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a49_16_cut, a49_18_yarn_collar) (active until a49_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a49_18_yarn_collar, a49_20_knit_collar) (active until a49_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a49_20_knit_collar, a49_22_cut) (active until a49_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a49_22_cut, a49_24_yarn_body) (active until a49_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a49_24_yarn_body, a49_26_knit_body) (active until a49_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a49_26_knit_body, a49_28_cut) (active until a49_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a49_30_watch_for_a_piece) (active until a49_31_stop), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a49_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a49_30_watch_for_a_piece, a49_33_watch_for_the_cut) (active until a49_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a49_33_watch_for_the_cut, a49_35_watch_for_a_piece) (active until a49_36_stop), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a49_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a49_35_watch_for_a_piece, a49_38_watch_for_the_cut) (active until a49_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a49_38_watch_for_the_cut, a49_40_watch_for_a_piece) (active until a49_41_stop), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a49_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a49_40_watch_for_a_piece, a49_43_watch_for_the_cut) (active until a49_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a49_43_watch_for_the_cut, a49_45_watch_for_a_piece) (active until a49_46_stop), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a49_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a49_45_watch_for_a_piece, a49_48_watch_for_the_cut) (active until a49_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a49_48_watch_for_the_cut, a49_50_watch_for_a_piece) (active until a49_51_stop), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a49_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a49_50_watch_for_a_piece, a49_53_watch_for_the_cut) (active until a49_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a49_56_wait), window 1..
;   the task ends at tick a49_1_race_end
(define-fun alt_49 () Bool
 (and (>= a49_2_yarn_sleeve (+ 0 10))
     (<= a49_2_yarn_sleeve (+ 0 10))
     (<= a49_3_stop a49_2_yarn_sleeve)
     (<= a49_3_stop a49_1_race_end)
     (or (= a49_3_stop a49_2_yarn_sleeve) (= a49_3_stop a49_1_race_end))
     (>= a49_4_knit_sleeve (+ a49_2_yarn_sleeve 30))
     (<= a49_4_knit_sleeve (+ a49_2_yarn_sleeve 30))
     (<= a49_5_stop a49_4_knit_sleeve)
     (<= a49_5_stop a49_1_race_end)
     (or (= a49_5_stop a49_4_knit_sleeve) (= a49_5_stop a49_1_race_end))
     (>= a49_6_cut (+ a49_4_knit_sleeve 5))
     (<= a49_6_cut (+ a49_4_knit_sleeve 5))
     (<= a49_7_stop a49_6_cut)
     (<= a49_7_stop a49_1_race_end)
     (or (= a49_7_stop a49_6_cut) (= a49_7_stop a49_1_race_end))
     (>= a49_8_knit_sleeve (+ a49_6_cut 30))
     (<= a49_8_knit_sleeve (+ a49_6_cut 30))
     (<= a49_9_stop a49_8_knit_sleeve)
     (<= a49_9_stop a49_1_race_end)
     (or (= a49_9_stop a49_8_knit_sleeve) (= a49_9_stop a49_1_race_end))
     (>= a49_10_cut (+ a49_8_knit_sleeve 5))
     (<= a49_10_cut (+ a49_8_knit_sleeve 5))
     (<= a49_11_stop a49_10_cut)
     (<= a49_11_stop a49_1_race_end)
     (or (= a49_11_stop a49_10_cut) (= a49_11_stop a49_1_race_end))
     (>= a49_12_yarn_body (+ a49_10_cut 10))
     (<= a49_12_yarn_body (+ a49_10_cut 10))
     (<= a49_13_stop a49_12_yarn_body)
     (<= a49_13_stop a49_1_race_end)
     (or (= a49_13_stop a49_12_yarn_body) (= a49_13_stop a49_1_race_end))
     (>= a49_14_knit_body (+ a49_12_yarn_body 50))
     (<= a49_14_knit_body (+ a49_12_yarn_body 50))
     (<= a49_15_stop a49_14_knit_body)
     (<= a49_15_stop a49_1_race_end)
     (or (= a49_15_stop a49_14_knit_body) (= a49_15_stop a49_1_race_end))
     (>= a49_16_cut (+ a49_14_knit_body 5))
     (<= a49_16_cut (+ a49_14_knit_body 5))
     (<= a49_17_stop a49_16_cut)
     (<= a49_17_stop a49_1_race_end)
     (or (= a49_17_stop a49_16_cut) (= a49_17_stop a49_1_race_end))
     (>= a49_18_yarn_collar (+ a49_16_cut 10))
     (<= a49_18_yarn_collar (+ a49_16_cut 10))
     (<= a49_19_stop a49_18_yarn_collar)
     (<= a49_19_stop a49_1_race_end)
     (or (= a49_19_stop a49_18_yarn_collar) (= a49_19_stop a49_1_race_end))
     (>= a49_20_knit_collar (+ a49_18_yarn_collar 20))
     (<= a49_20_knit_collar (+ a49_18_yarn_collar 20))
     (<= a49_21_stop a49_20_knit_collar)
     (<= a49_21_stop a49_1_race_end)
     (or (= a49_21_stop a49_20_knit_collar) (= a49_21_stop a49_1_race_end))
     (>= a49_22_cut (+ a49_20_knit_collar 5))
     (<= a49_22_cut (+ a49_20_knit_collar 5))
     (<= a49_23_stop a49_22_cut)
     (<= a49_23_stop a49_1_race_end)
     (or (= a49_23_stop a49_22_cut) (= a49_23_stop a49_1_race_end))
     (>= a49_24_yarn_body (+ a49_22_cut 10))
     (<= a49_24_yarn_body (+ a49_22_cut 10))
     (<= a49_25_stop a49_24_yarn_body)
     (<= a49_25_stop a49_1_race_end)
     (or (= a49_25_stop a49_24_yarn_body) (= a49_25_stop a49_1_race_end))
     (>= a49_26_knit_body (+ a49_24_yarn_body 50))
     (<= a49_26_knit_body (+ a49_24_yarn_body 50))
     (<= a49_27_stop a49_26_knit_body)
     (<= a49_27_stop a49_1_race_end)
     (or (= a49_27_stop a49_26_knit_body) (= a49_27_stop a49_1_race_end))
     (>= a49_28_cut (+ a49_26_knit_body 5))
     (<= a49_28_cut (+ a49_26_knit_body 5))
     (<= a49_29_stop a49_28_cut)
     (<= a49_29_stop a49_1_race_end)
     (or (= a49_29_stop a49_28_cut) (= a49_29_stop a49_1_race_end))
     (>= a49_30_watch_for_a_piece (+ 0 1))
     (<= a49_31_stop a49_30_watch_for_a_piece)
     (<= a49_31_stop a49_1_race_end)
     (or (= a49_31_stop a49_30_watch_for_a_piece)
         (= a49_31_stop a49_1_race_end))
     (<= a49_32_stop (+ a49_30_watch_for_a_piece 1))
     (<= a49_32_stop (+ a49_1_race_end 1))
     (or (= a49_32_stop (+ a49_30_watch_for_a_piece 1))
         (= a49_32_stop (+ a49_1_race_end 1)))
     (>= a49_33_watch_for_the_cut (+ a49_30_watch_for_a_piece 1))
     (<= a49_34_stop a49_33_watch_for_the_cut)
     (<= a49_34_stop a49_1_race_end)
     (or (= a49_34_stop a49_33_watch_for_the_cut)
         (= a49_34_stop a49_1_race_end))
     (>= a49_35_watch_for_a_piece (+ a49_33_watch_for_the_cut 1))
     (<= a49_36_stop a49_35_watch_for_a_piece)
     (<= a49_36_stop a49_1_race_end)
     (or (= a49_36_stop a49_35_watch_for_a_piece)
         (= a49_36_stop a49_1_race_end))
     (<= a49_37_stop (+ a49_35_watch_for_a_piece 1))
     (<= a49_37_stop (+ a49_1_race_end 1))
     (or (= a49_37_stop (+ a49_35_watch_for_a_piece 1))
         (= a49_37_stop (+ a49_1_race_end 1)))
     (>= a49_38_watch_for_the_cut (+ a49_35_watch_for_a_piece 1))
     (<= a49_39_stop a49_38_watch_for_the_cut)
     (<= a49_39_stop a49_1_race_end)
     (or (= a49_39_stop a49_38_watch_for_the_cut)
         (= a49_39_stop a49_1_race_end))
     (>= a49_40_watch_for_a_piece (+ a49_38_watch_for_the_cut 1))
     (<= a49_41_stop a49_40_watch_for_a_piece)
     (<= a49_41_stop a49_1_race_end)
     (or (= a49_41_stop a49_40_watch_for_a_piece)
         (= a49_41_stop a49_1_race_end))
     (<= a49_42_stop (+ a49_40_watch_for_a_piece 1))
     (<= a49_42_stop (+ a49_1_race_end 1))
     (or (= a49_42_stop (+ a49_40_watch_for_a_piece 1))
         (= a49_42_stop (+ a49_1_race_end 1)))
     (>= a49_43_watch_for_the_cut (+ a49_40_watch_for_a_piece 1))
     (<= a49_44_stop a49_43_watch_for_the_cut)
     (<= a49_44_stop a49_1_race_end)
     (or (= a49_44_stop a49_43_watch_for_the_cut)
         (= a49_44_stop a49_1_race_end))
     (>= a49_45_watch_for_a_piece (+ a49_43_watch_for_the_cut 1))
     (<= a49_46_stop a49_45_watch_for_a_piece)
     (<= a49_46_stop a49_1_race_end)
     (or (= a49_46_stop a49_45_watch_for_a_piece)
         (= a49_46_stop a49_1_race_end))
     (<= a49_47_stop (+ a49_45_watch_for_a_piece 1))
     (<= a49_47_stop (+ a49_1_race_end 1))
     (or (= a49_47_stop (+ a49_45_watch_for_a_piece 1))
         (= a49_47_stop (+ a49_1_race_end 1)))
     (>= a49_48_watch_for_the_cut (+ a49_45_watch_for_a_piece 1))
     (<= a49_49_stop a49_48_watch_for_the_cut)
     (<= a49_49_stop a49_1_race_end)
     (or (= a49_49_stop a49_48_watch_for_the_cut)
         (= a49_49_stop a49_1_race_end))
     (>= a49_50_watch_for_a_piece (+ a49_48_watch_for_the_cut 1))
     (<= a49_51_stop a49_50_watch_for_a_piece)
     (<= a49_51_stop a49_1_race_end)
     (or (= a49_51_stop a49_50_watch_for_a_piece)
         (= a49_51_stop a49_1_race_end))
     (<= a49_52_stop (+ a49_50_watch_for_a_piece 1))
     (<= a49_52_stop (+ a49_1_race_end 1))
     (or (= a49_52_stop (+ a49_50_watch_for_a_piece 1))
         (= a49_52_stop (+ a49_1_race_end 1)))
     (>= a49_53_watch_for_the_cut (+ a49_50_watch_for_a_piece 1))
     (<= a49_54_stop a49_53_watch_for_the_cut)
     (<= a49_54_stop a49_1_race_end)
     (or (= a49_54_stop a49_53_watch_for_the_cut)
         (= a49_54_stop a49_1_race_end))
     (>= a49_55_both_end a49_28_cut)
     (>= a49_55_both_end a49_53_watch_for_the_cut)
     (or (= a49_55_both_end a49_28_cut)
         (= a49_55_both_end a49_53_watch_for_the_cut))
     (>= a49_56_wait (+ 0 1))
     (= a49_1_race_end a49_56_wait)
     (> a49_55_both_end a49_1_race_end)))

; alternative 50 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a50_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a50_2_yarn_sleeve, a50_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a50_3_knit_sleeve, a50_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a50_4_cut, a50_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a50_5_knit_sleeve, a50_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a50_6_cut, a50_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a50_7_yarn_body, a50_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a50_8_knit_body, a50_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a50_9_cut, a50_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a50_10_yarn_collar, a50_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a50_11_knit_collar, a50_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a50_12_cut, a50_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a50_13_yarn_body, a50_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a50_14_knit_body, a50_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a50_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a50_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a50_16_watch_for_a_piece, a50_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a50_17_watch_for_the_cut, a50_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a50_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a50_18_watch_for_a_piece, a50_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a50_19_watch_for_the_cut, a50_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a50_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a50_20_watch_for_a_piece, a50_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a50_21_watch_for_the_cut, a50_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a50_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a50_22_watch_for_a_piece, a50_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a50_23_watch_for_the_cut, a50_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a50_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a50_24_watch_for_a_piece, a50_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a50_27_wait) (active until a50_28_stop), window 1..
;   the task ends at tick a50_1_race_end
(define-fun alt_50 () Bool
 (and (>= a50_2_yarn_sleeve (+ 0 10))
     (<= a50_2_yarn_sleeve (+ 0 10))
     (>= a50_3_knit_sleeve (+ a50_2_yarn_sleeve 30))
     (<= a50_3_knit_sleeve (+ a50_2_yarn_sleeve 30))
     (>= a50_4_cut (+ a50_3_knit_sleeve 5))
     (<= a50_4_cut (+ a50_3_knit_sleeve 5))
     (>= a50_5_knit_sleeve (+ a50_4_cut 30))
     (<= a50_5_knit_sleeve (+ a50_4_cut 30))
     (>= a50_6_cut (+ a50_5_knit_sleeve 5))
     (<= a50_6_cut (+ a50_5_knit_sleeve 5))
     (>= a50_7_yarn_body (+ a50_6_cut 10))
     (<= a50_7_yarn_body (+ a50_6_cut 10))
     (>= a50_8_knit_body (+ a50_7_yarn_body 50))
     (<= a50_8_knit_body (+ a50_7_yarn_body 50))
     (>= a50_9_cut (+ a50_8_knit_body 5))
     (<= a50_9_cut (+ a50_8_knit_body 5))
     (>= a50_10_yarn_collar (+ a50_9_cut 10))
     (<= a50_10_yarn_collar (+ a50_9_cut 10))
     (>= a50_11_knit_collar (+ a50_10_yarn_collar 20))
     (<= a50_11_knit_collar (+ a50_10_yarn_collar 20))
     (>= a50_12_cut (+ a50_11_knit_collar 5))
     (<= a50_12_cut (+ a50_11_knit_collar 5))
     (>= a50_13_yarn_body (+ a50_12_cut 10))
     (<= a50_13_yarn_body (+ a50_12_cut 10))
     (>= a50_14_knit_body (+ a50_13_yarn_body 50))
     (<= a50_14_knit_body (+ a50_13_yarn_body 50))
     (>= a50_15_cut (+ a50_14_knit_body 5))
     (<= a50_15_cut (+ a50_14_knit_body 5))
     (>= a50_16_watch_for_a_piece (+ 0 1))
     (>= a50_17_watch_for_the_cut (+ a50_16_watch_for_a_piece 1))
     (>= a50_18_watch_for_a_piece (+ a50_17_watch_for_the_cut 1))
     (>= a50_19_watch_for_the_cut (+ a50_18_watch_for_a_piece 1))
     (>= a50_20_watch_for_a_piece (+ a50_19_watch_for_the_cut 1))
     (>= a50_21_watch_for_the_cut (+ a50_20_watch_for_a_piece 1))
     (>= a50_22_watch_for_a_piece (+ a50_21_watch_for_the_cut 1))
     (>= a50_23_watch_for_the_cut (+ a50_22_watch_for_a_piece 1))
     (>= a50_24_watch_for_a_piece (+ a50_23_watch_for_the_cut 1))
     (>= a50_25_watch_for_the_cut (+ a50_24_watch_for_a_piece 1))
     (>= a50_26_both_end a50_15_cut)
     (>= a50_26_both_end a50_25_watch_for_the_cut)
     (or (= a50_26_both_end a50_15_cut)
         (= a50_26_both_end a50_25_watch_for_the_cut))
     (>= a50_27_wait (+ 0 1))
     (<= a50_28_stop a50_27_wait)
     (<= a50_28_stop a50_1_race_end)
     (or (= a50_28_stop a50_27_wait) (= a50_28_stop a50_1_race_end))
     (= a50_1_race_end a50_26_both_end)
     (>= a50_27_wait a50_1_race_end)))

; alternative 51 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a51_2_yarn_sleeve) (active until a51_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a51_2_yarn_sleeve, a51_4_knit_sleeve) (active until a51_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a51_4_knit_sleeve, a51_6_cut) (active until a51_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a51_6_cut, a51_8_knit_sleeve) (active until a51_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a51_8_knit_sleeve, a51_10_cut) (active until a51_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a51_10_cut, a51_12_yarn_body) (active until a51_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a51_12_yarn_body, a51_14_knit_body) (active until a51_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a51_14_knit_body, a51_16_cut) (active until a51_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a51_16_cut, a51_18_yarn_collar) (active until a51_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a51_18_yarn_collar, a51_20_knit_collar) (active until a51_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a51_20_knit_collar, a51_22_cut) (active until a51_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a51_22_cut, a51_24_yarn_body) (active until a51_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a51_24_yarn_body, a51_26_knit_body) (active until a51_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a51_26_knit_body, a51_28_cut) (active until a51_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a51_30_watch_for_a_piece) (active until a51_31_stop), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a51_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a51_30_watch_for_a_piece, a51_33_watch_for_the_cut) (active until a51_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a51_33_watch_for_the_cut, a51_35_watch_for_a_piece) (active until a51_36_stop), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a51_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a51_35_watch_for_a_piece, a51_38_watch_for_the_cut) (active until a51_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a51_38_watch_for_the_cut, a51_40_watch_for_a_piece) (active until a51_41_stop), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a51_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a51_40_watch_for_a_piece, a51_43_watch_for_the_cut) (active until a51_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a51_43_watch_for_the_cut, a51_45_watch_for_a_piece) (active until a51_46_stop), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a51_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a51_45_watch_for_a_piece, a51_48_watch_for_the_cut) (active until a51_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a51_48_watch_for_the_cut, a51_50_watch_for_a_piece) (active until a51_51_stop), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a51_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a51_50_watch_for_a_piece, a51_53_watch_for_the_cut) (active until a51_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a51_56_wait), window 1..
;   the task ends at tick a51_1_race_end
(define-fun alt_51 () Bool
 (and (>= a51_2_yarn_sleeve (+ 0 10))
     (<= a51_2_yarn_sleeve (+ 0 10))
     (<= a51_3_stop a51_2_yarn_sleeve)
     (<= a51_3_stop a51_1_race_end)
     (or (= a51_3_stop a51_2_yarn_sleeve) (= a51_3_stop a51_1_race_end))
     (>= a51_4_knit_sleeve (+ a51_2_yarn_sleeve 30))
     (<= a51_4_knit_sleeve (+ a51_2_yarn_sleeve 30))
     (<= a51_5_stop a51_4_knit_sleeve)
     (<= a51_5_stop a51_1_race_end)
     (or (= a51_5_stop a51_4_knit_sleeve) (= a51_5_stop a51_1_race_end))
     (>= a51_6_cut (+ a51_4_knit_sleeve 5))
     (<= a51_6_cut (+ a51_4_knit_sleeve 5))
     (<= a51_7_stop a51_6_cut)
     (<= a51_7_stop a51_1_race_end)
     (or (= a51_7_stop a51_6_cut) (= a51_7_stop a51_1_race_end))
     (>= a51_8_knit_sleeve (+ a51_6_cut 30))
     (<= a51_8_knit_sleeve (+ a51_6_cut 30))
     (<= a51_9_stop a51_8_knit_sleeve)
     (<= a51_9_stop a51_1_race_end)
     (or (= a51_9_stop a51_8_knit_sleeve) (= a51_9_stop a51_1_race_end))
     (>= a51_10_cut (+ a51_8_knit_sleeve 5))
     (<= a51_10_cut (+ a51_8_knit_sleeve 5))
     (<= a51_11_stop a51_10_cut)
     (<= a51_11_stop a51_1_race_end)
     (or (= a51_11_stop a51_10_cut) (= a51_11_stop a51_1_race_end))
     (>= a51_12_yarn_body (+ a51_10_cut 10))
     (<= a51_12_yarn_body (+ a51_10_cut 10))
     (<= a51_13_stop a51_12_yarn_body)
     (<= a51_13_stop a51_1_race_end)
     (or (= a51_13_stop a51_12_yarn_body) (= a51_13_stop a51_1_race_end))
     (>= a51_14_knit_body (+ a51_12_yarn_body 50))
     (<= a51_14_knit_body (+ a51_12_yarn_body 50))
     (<= a51_15_stop a51_14_knit_body)
     (<= a51_15_stop a51_1_race_end)
     (or (= a51_15_stop a51_14_knit_body) (= a51_15_stop a51_1_race_end))
     (>= a51_16_cut (+ a51_14_knit_body 5))
     (<= a51_16_cut (+ a51_14_knit_body 5))
     (<= a51_17_stop a51_16_cut)
     (<= a51_17_stop a51_1_race_end)
     (or (= a51_17_stop a51_16_cut) (= a51_17_stop a51_1_race_end))
     (>= a51_18_yarn_collar (+ a51_16_cut 10))
     (<= a51_18_yarn_collar (+ a51_16_cut 10))
     (<= a51_19_stop a51_18_yarn_collar)
     (<= a51_19_stop a51_1_race_end)
     (or (= a51_19_stop a51_18_yarn_collar) (= a51_19_stop a51_1_race_end))
     (>= a51_20_knit_collar (+ a51_18_yarn_collar 20))
     (<= a51_20_knit_collar (+ a51_18_yarn_collar 20))
     (<= a51_21_stop a51_20_knit_collar)
     (<= a51_21_stop a51_1_race_end)
     (or (= a51_21_stop a51_20_knit_collar) (= a51_21_stop a51_1_race_end))
     (>= a51_22_cut (+ a51_20_knit_collar 5))
     (<= a51_22_cut (+ a51_20_knit_collar 5))
     (<= a51_23_stop a51_22_cut)
     (<= a51_23_stop a51_1_race_end)
     (or (= a51_23_stop a51_22_cut) (= a51_23_stop a51_1_race_end))
     (>= a51_24_yarn_body (+ a51_22_cut 10))
     (<= a51_24_yarn_body (+ a51_22_cut 10))
     (<= a51_25_stop a51_24_yarn_body)
     (<= a51_25_stop a51_1_race_end)
     (or (= a51_25_stop a51_24_yarn_body) (= a51_25_stop a51_1_race_end))
     (>= a51_26_knit_body (+ a51_24_yarn_body 50))
     (<= a51_26_knit_body (+ a51_24_yarn_body 50))
     (<= a51_27_stop a51_26_knit_body)
     (<= a51_27_stop a51_1_race_end)
     (or (= a51_27_stop a51_26_knit_body) (= a51_27_stop a51_1_race_end))
     (>= a51_28_cut (+ a51_26_knit_body 5))
     (<= a51_28_cut (+ a51_26_knit_body 5))
     (<= a51_29_stop a51_28_cut)
     (<= a51_29_stop a51_1_race_end)
     (or (= a51_29_stop a51_28_cut) (= a51_29_stop a51_1_race_end))
     (>= a51_30_watch_for_a_piece (+ 0 1))
     (<= a51_31_stop a51_30_watch_for_a_piece)
     (<= a51_31_stop a51_1_race_end)
     (or (= a51_31_stop a51_30_watch_for_a_piece)
         (= a51_31_stop a51_1_race_end))
     (<= a51_32_stop (+ a51_30_watch_for_a_piece 1))
     (<= a51_32_stop (+ a51_1_race_end 1))
     (or (= a51_32_stop (+ a51_30_watch_for_a_piece 1))
         (= a51_32_stop (+ a51_1_race_end 1)))
     (>= a51_33_watch_for_the_cut (+ a51_30_watch_for_a_piece 1))
     (<= a51_34_stop a51_33_watch_for_the_cut)
     (<= a51_34_stop a51_1_race_end)
     (or (= a51_34_stop a51_33_watch_for_the_cut)
         (= a51_34_stop a51_1_race_end))
     (>= a51_35_watch_for_a_piece (+ a51_33_watch_for_the_cut 1))
     (<= a51_36_stop a51_35_watch_for_a_piece)
     (<= a51_36_stop a51_1_race_end)
     (or (= a51_36_stop a51_35_watch_for_a_piece)
         (= a51_36_stop a51_1_race_end))
     (<= a51_37_stop (+ a51_35_watch_for_a_piece 1))
     (<= a51_37_stop (+ a51_1_race_end 1))
     (or (= a51_37_stop (+ a51_35_watch_for_a_piece 1))
         (= a51_37_stop (+ a51_1_race_end 1)))
     (>= a51_38_watch_for_the_cut (+ a51_35_watch_for_a_piece 1))
     (<= a51_39_stop a51_38_watch_for_the_cut)
     (<= a51_39_stop a51_1_race_end)
     (or (= a51_39_stop a51_38_watch_for_the_cut)
         (= a51_39_stop a51_1_race_end))
     (>= a51_40_watch_for_a_piece (+ a51_38_watch_for_the_cut 1))
     (<= a51_41_stop a51_40_watch_for_a_piece)
     (<= a51_41_stop a51_1_race_end)
     (or (= a51_41_stop a51_40_watch_for_a_piece)
         (= a51_41_stop a51_1_race_end))
     (<= a51_42_stop (+ a51_40_watch_for_a_piece 1))
     (<= a51_42_stop (+ a51_1_race_end 1))
     (or (= a51_42_stop (+ a51_40_watch_for_a_piece 1))
         (= a51_42_stop (+ a51_1_race_end 1)))
     (>= a51_43_watch_for_the_cut (+ a51_40_watch_for_a_piece 1))
     (<= a51_44_stop a51_43_watch_for_the_cut)
     (<= a51_44_stop a51_1_race_end)
     (or (= a51_44_stop a51_43_watch_for_the_cut)
         (= a51_44_stop a51_1_race_end))
     (>= a51_45_watch_for_a_piece (+ a51_43_watch_for_the_cut 1))
     (<= a51_46_stop a51_45_watch_for_a_piece)
     (<= a51_46_stop a51_1_race_end)
     (or (= a51_46_stop a51_45_watch_for_a_piece)
         (= a51_46_stop a51_1_race_end))
     (<= a51_47_stop (+ a51_45_watch_for_a_piece 1))
     (<= a51_47_stop (+ a51_1_race_end 1))
     (or (= a51_47_stop (+ a51_45_watch_for_a_piece 1))
         (= a51_47_stop (+ a51_1_race_end 1)))
     (>= a51_48_watch_for_the_cut (+ a51_45_watch_for_a_piece 1))
     (<= a51_49_stop a51_48_watch_for_the_cut)
     (<= a51_49_stop a51_1_race_end)
     (or (= a51_49_stop a51_48_watch_for_the_cut)
         (= a51_49_stop a51_1_race_end))
     (>= a51_50_watch_for_a_piece (+ a51_48_watch_for_the_cut 1))
     (<= a51_51_stop a51_50_watch_for_a_piece)
     (<= a51_51_stop a51_1_race_end)
     (or (= a51_51_stop a51_50_watch_for_a_piece)
         (= a51_51_stop a51_1_race_end))
     (<= a51_52_stop (+ a51_50_watch_for_a_piece 1))
     (<= a51_52_stop (+ a51_1_race_end 1))
     (or (= a51_52_stop (+ a51_50_watch_for_a_piece 1))
         (= a51_52_stop (+ a51_1_race_end 1)))
     (>= a51_53_watch_for_the_cut (+ a51_50_watch_for_a_piece 1))
     (<= a51_54_stop a51_53_watch_for_the_cut)
     (<= a51_54_stop a51_1_race_end)
     (or (= a51_54_stop a51_53_watch_for_the_cut)
         (= a51_54_stop a51_1_race_end))
     (>= a51_55_both_end a51_28_cut)
     (>= a51_55_both_end a51_53_watch_for_the_cut)
     (or (= a51_55_both_end a51_28_cut)
         (= a51_55_both_end a51_53_watch_for_the_cut))
     (>= a51_56_wait (+ 0 1))
     (= a51_1_race_end a51_56_wait)
     (> a51_55_both_end a51_1_race_end)))

; alternative 52 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a52_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a52_2_yarn_sleeve, a52_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a52_3_knit_sleeve, a52_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a52_4_cut, a52_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a52_5_knit_sleeve, a52_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a52_6_cut, a52_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a52_7_yarn_body, a52_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a52_8_knit_body, a52_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a52_9_cut, a52_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a52_10_yarn_collar, a52_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a52_11_knit_collar, a52_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a52_12_cut, a52_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a52_13_yarn_body, a52_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a52_14_knit_body, a52_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a52_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a52_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a52_16_watch_for_a_piece, a52_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a52_17_watch_for_the_cut, a52_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a52_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a52_18_watch_for_a_piece, a52_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a52_19_watch_for_the_cut, a52_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a52_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a52_20_watch_for_a_piece, a52_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a52_21_watch_for_the_cut, a52_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a52_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a52_22_watch_for_a_piece, a52_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a52_23_watch_for_the_cut, a52_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a52_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a52_24_watch_for_a_piece, a52_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a52_27_wait) (active until a52_28_stop), window 1..
;   the task ends at tick a52_1_race_end
(define-fun alt_52 () Bool
 (and (>= a52_2_yarn_sleeve (+ 0 10))
     (<= a52_2_yarn_sleeve (+ 0 10))
     (>= a52_3_knit_sleeve (+ a52_2_yarn_sleeve 30))
     (<= a52_3_knit_sleeve (+ a52_2_yarn_sleeve 30))
     (>= a52_4_cut (+ a52_3_knit_sleeve 5))
     (<= a52_4_cut (+ a52_3_knit_sleeve 5))
     (>= a52_5_knit_sleeve (+ a52_4_cut 30))
     (<= a52_5_knit_sleeve (+ a52_4_cut 30))
     (>= a52_6_cut (+ a52_5_knit_sleeve 5))
     (<= a52_6_cut (+ a52_5_knit_sleeve 5))
     (>= a52_7_yarn_body (+ a52_6_cut 10))
     (<= a52_7_yarn_body (+ a52_6_cut 10))
     (>= a52_8_knit_body (+ a52_7_yarn_body 50))
     (<= a52_8_knit_body (+ a52_7_yarn_body 50))
     (>= a52_9_cut (+ a52_8_knit_body 5))
     (<= a52_9_cut (+ a52_8_knit_body 5))
     (>= a52_10_yarn_collar (+ a52_9_cut 10))
     (<= a52_10_yarn_collar (+ a52_9_cut 10))
     (>= a52_11_knit_collar (+ a52_10_yarn_collar 20))
     (<= a52_11_knit_collar (+ a52_10_yarn_collar 20))
     (>= a52_12_cut (+ a52_11_knit_collar 5))
     (<= a52_12_cut (+ a52_11_knit_collar 5))
     (>= a52_13_yarn_body (+ a52_12_cut 10))
     (<= a52_13_yarn_body (+ a52_12_cut 10))
     (>= a52_14_knit_body (+ a52_13_yarn_body 50))
     (<= a52_14_knit_body (+ a52_13_yarn_body 50))
     (>= a52_15_cut (+ a52_14_knit_body 5))
     (<= a52_15_cut (+ a52_14_knit_body 5))
     (>= a52_16_watch_for_a_piece (+ 0 1))
     (>= a52_17_watch_for_the_cut (+ a52_16_watch_for_a_piece 1))
     (>= a52_18_watch_for_a_piece (+ a52_17_watch_for_the_cut 1))
     (>= a52_19_watch_for_the_cut (+ a52_18_watch_for_a_piece 1))
     (>= a52_20_watch_for_a_piece (+ a52_19_watch_for_the_cut 1))
     (>= a52_21_watch_for_the_cut (+ a52_20_watch_for_a_piece 1))
     (>= a52_22_watch_for_a_piece (+ a52_21_watch_for_the_cut 1))
     (>= a52_23_watch_for_the_cut (+ a52_22_watch_for_a_piece 1))
     (>= a52_24_watch_for_a_piece (+ a52_23_watch_for_the_cut 1))
     (>= a52_25_watch_for_the_cut (+ a52_24_watch_for_a_piece 1))
     (>= a52_26_both_end a52_15_cut)
     (>= a52_26_both_end a52_25_watch_for_the_cut)
     (or (= a52_26_both_end a52_15_cut)
         (= a52_26_both_end a52_25_watch_for_the_cut))
     (>= a52_27_wait (+ 0 1))
     (<= a52_28_stop a52_27_wait)
     (<= a52_28_stop a52_1_race_end)
     (or (= a52_28_stop a52_27_wait) (= a52_28_stop a52_1_race_end))
     (= a52_1_race_end a52_26_both_end)
     (>= a52_27_wait a52_1_race_end)))

; alternative 53 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a53_2_yarn_sleeve) (active until a53_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a53_2_yarn_sleeve, a53_4_knit_sleeve) (active until a53_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a53_4_knit_sleeve, a53_6_cut) (active until a53_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a53_6_cut, a53_8_knit_sleeve) (active until a53_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a53_8_knit_sleeve, a53_10_cut) (active until a53_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a53_10_cut, a53_12_yarn_body) (active until a53_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a53_12_yarn_body, a53_14_knit_body) (active until a53_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a53_14_knit_body, a53_16_cut) (active until a53_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a53_16_cut, a53_18_yarn_collar) (active until a53_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a53_18_yarn_collar, a53_20_knit_collar) (active until a53_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a53_20_knit_collar, a53_22_cut) (active until a53_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a53_22_cut, a53_24_yarn_body) (active until a53_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a53_24_yarn_body, a53_26_knit_body) (active until a53_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a53_26_knit_body, a53_28_cut) (active until a53_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a53_30_watch_for_a_piece) (active until a53_31_stop), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a53_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a53_30_watch_for_a_piece, a53_33_watch_for_the_cut) (active until a53_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a53_33_watch_for_the_cut, a53_35_watch_for_a_piece) (active until a53_36_stop), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a53_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a53_35_watch_for_a_piece, a53_38_watch_for_the_cut) (active until a53_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a53_38_watch_for_the_cut, a53_40_watch_for_a_piece) (active until a53_41_stop), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a53_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a53_40_watch_for_a_piece, a53_43_watch_for_the_cut) (active until a53_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a53_43_watch_for_the_cut, a53_45_watch_for_a_piece) (active until a53_46_stop), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a53_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a53_45_watch_for_a_piece, a53_48_watch_for_the_cut) (active until a53_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a53_48_watch_for_the_cut, a53_50_watch_for_a_piece) (active until a53_51_stop), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a53_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a53_50_watch_for_a_piece, a53_53_watch_for_the_cut) (active until a53_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a53_56_wait), window 1..
;   the task ends at tick a53_1_race_end
(define-fun alt_53 () Bool
 (and (>= a53_2_yarn_sleeve (+ 0 10))
     (<= a53_2_yarn_sleeve (+ 0 10))
     (<= a53_3_stop a53_2_yarn_sleeve)
     (<= a53_3_stop a53_1_race_end)
     (or (= a53_3_stop a53_2_yarn_sleeve) (= a53_3_stop a53_1_race_end))
     (>= a53_4_knit_sleeve (+ a53_2_yarn_sleeve 30))
     (<= a53_4_knit_sleeve (+ a53_2_yarn_sleeve 30))
     (<= a53_5_stop a53_4_knit_sleeve)
     (<= a53_5_stop a53_1_race_end)
     (or (= a53_5_stop a53_4_knit_sleeve) (= a53_5_stop a53_1_race_end))
     (>= a53_6_cut (+ a53_4_knit_sleeve 5))
     (<= a53_6_cut (+ a53_4_knit_sleeve 5))
     (<= a53_7_stop a53_6_cut)
     (<= a53_7_stop a53_1_race_end)
     (or (= a53_7_stop a53_6_cut) (= a53_7_stop a53_1_race_end))
     (>= a53_8_knit_sleeve (+ a53_6_cut 30))
     (<= a53_8_knit_sleeve (+ a53_6_cut 30))
     (<= a53_9_stop a53_8_knit_sleeve)
     (<= a53_9_stop a53_1_race_end)
     (or (= a53_9_stop a53_8_knit_sleeve) (= a53_9_stop a53_1_race_end))
     (>= a53_10_cut (+ a53_8_knit_sleeve 5))
     (<= a53_10_cut (+ a53_8_knit_sleeve 5))
     (<= a53_11_stop a53_10_cut)
     (<= a53_11_stop a53_1_race_end)
     (or (= a53_11_stop a53_10_cut) (= a53_11_stop a53_1_race_end))
     (>= a53_12_yarn_body (+ a53_10_cut 10))
     (<= a53_12_yarn_body (+ a53_10_cut 10))
     (<= a53_13_stop a53_12_yarn_body)
     (<= a53_13_stop a53_1_race_end)
     (or (= a53_13_stop a53_12_yarn_body) (= a53_13_stop a53_1_race_end))
     (>= a53_14_knit_body (+ a53_12_yarn_body 50))
     (<= a53_14_knit_body (+ a53_12_yarn_body 50))
     (<= a53_15_stop a53_14_knit_body)
     (<= a53_15_stop a53_1_race_end)
     (or (= a53_15_stop a53_14_knit_body) (= a53_15_stop a53_1_race_end))
     (>= a53_16_cut (+ a53_14_knit_body 5))
     (<= a53_16_cut (+ a53_14_knit_body 5))
     (<= a53_17_stop a53_16_cut)
     (<= a53_17_stop a53_1_race_end)
     (or (= a53_17_stop a53_16_cut) (= a53_17_stop a53_1_race_end))
     (>= a53_18_yarn_collar (+ a53_16_cut 10))
     (<= a53_18_yarn_collar (+ a53_16_cut 10))
     (<= a53_19_stop a53_18_yarn_collar)
     (<= a53_19_stop a53_1_race_end)
     (or (= a53_19_stop a53_18_yarn_collar) (= a53_19_stop a53_1_race_end))
     (>= a53_20_knit_collar (+ a53_18_yarn_collar 20))
     (<= a53_20_knit_collar (+ a53_18_yarn_collar 20))
     (<= a53_21_stop a53_20_knit_collar)
     (<= a53_21_stop a53_1_race_end)
     (or (= a53_21_stop a53_20_knit_collar) (= a53_21_stop a53_1_race_end))
     (>= a53_22_cut (+ a53_20_knit_collar 5))
     (<= a53_22_cut (+ a53_20_knit_collar 5))
     (<= a53_23_stop a53_22_cut)
     (<= a53_23_stop a53_1_race_end)
     (or (= a53_23_stop a53_22_cut) (= a53_23_stop a53_1_race_end))
     (>= a53_24_yarn_body (+ a53_22_cut 10))
     (<= a53_24_yarn_body (+ a53_22_cut 10))
     (<= a53_25_stop a53_24_yarn_body)
     (<= a53_25_stop a53_1_race_end)
     (or (= a53_25_stop a53_24_yarn_body) (= a53_25_stop a53_1_race_end))
     (>= a53_26_knit_body (+ a53_24_yarn_body 50))
     (<= a53_26_knit_body (+ a53_24_yarn_body 50))
     (<= a53_27_stop a53_26_knit_body)
     (<= a53_27_stop a53_1_race_end)
     (or (= a53_27_stop a53_26_knit_body) (= a53_27_stop a53_1_race_end))
     (>= a53_28_cut (+ a53_26_knit_body 5))
     (<= a53_28_cut (+ a53_26_knit_body 5))
     (<= a53_29_stop a53_28_cut)
     (<= a53_29_stop a53_1_race_end)
     (or (= a53_29_stop a53_28_cut) (= a53_29_stop a53_1_race_end))
     (>= a53_30_watch_for_a_piece (+ 0 1))
     (<= a53_31_stop a53_30_watch_for_a_piece)
     (<= a53_31_stop a53_1_race_end)
     (or (= a53_31_stop a53_30_watch_for_a_piece)
         (= a53_31_stop a53_1_race_end))
     (<= a53_32_stop (+ a53_30_watch_for_a_piece 1))
     (<= a53_32_stop (+ a53_1_race_end 1))
     (or (= a53_32_stop (+ a53_30_watch_for_a_piece 1))
         (= a53_32_stop (+ a53_1_race_end 1)))
     (>= a53_33_watch_for_the_cut (+ a53_30_watch_for_a_piece 1))
     (<= a53_34_stop a53_33_watch_for_the_cut)
     (<= a53_34_stop a53_1_race_end)
     (or (= a53_34_stop a53_33_watch_for_the_cut)
         (= a53_34_stop a53_1_race_end))
     (>= a53_35_watch_for_a_piece (+ a53_33_watch_for_the_cut 1))
     (<= a53_36_stop a53_35_watch_for_a_piece)
     (<= a53_36_stop a53_1_race_end)
     (or (= a53_36_stop a53_35_watch_for_a_piece)
         (= a53_36_stop a53_1_race_end))
     (<= a53_37_stop (+ a53_35_watch_for_a_piece 1))
     (<= a53_37_stop (+ a53_1_race_end 1))
     (or (= a53_37_stop (+ a53_35_watch_for_a_piece 1))
         (= a53_37_stop (+ a53_1_race_end 1)))
     (>= a53_38_watch_for_the_cut (+ a53_35_watch_for_a_piece 1))
     (<= a53_39_stop a53_38_watch_for_the_cut)
     (<= a53_39_stop a53_1_race_end)
     (or (= a53_39_stop a53_38_watch_for_the_cut)
         (= a53_39_stop a53_1_race_end))
     (>= a53_40_watch_for_a_piece (+ a53_38_watch_for_the_cut 1))
     (<= a53_41_stop a53_40_watch_for_a_piece)
     (<= a53_41_stop a53_1_race_end)
     (or (= a53_41_stop a53_40_watch_for_a_piece)
         (= a53_41_stop a53_1_race_end))
     (<= a53_42_stop (+ a53_40_watch_for_a_piece 1))
     (<= a53_42_stop (+ a53_1_race_end 1))
     (or (= a53_42_stop (+ a53_40_watch_for_a_piece 1))
         (= a53_42_stop (+ a53_1_race_end 1)))
     (>= a53_43_watch_for_the_cut (+ a53_40_watch_for_a_piece 1))
     (<= a53_44_stop a53_43_watch_for_the_cut)
     (<= a53_44_stop a53_1_race_end)
     (or (= a53_44_stop a53_43_watch_for_the_cut)
         (= a53_44_stop a53_1_race_end))
     (>= a53_45_watch_for_a_piece (+ a53_43_watch_for_the_cut 1))
     (<= a53_46_stop a53_45_watch_for_a_piece)
     (<= a53_46_stop a53_1_race_end)
     (or (= a53_46_stop a53_45_watch_for_a_piece)
         (= a53_46_stop a53_1_race_end))
     (<= a53_47_stop (+ a53_45_watch_for_a_piece 1))
     (<= a53_47_stop (+ a53_1_race_end 1))
     (or (= a53_47_stop (+ a53_45_watch_for_a_piece 1))
         (= a53_47_stop (+ a53_1_race_end 1)))
     (>= a53_48_watch_for_the_cut (+ a53_45_watch_for_a_piece 1))
     (<= a53_49_stop a53_48_watch_for_the_cut)
     (<= a53_49_stop a53_1_race_end)
     (or (= a53_49_stop a53_48_watch_for_the_cut)
         (= a53_49_stop a53_1_race_end))
     (>= a53_50_watch_for_a_piece (+ a53_48_watch_for_the_cut 1))
     (<= a53_51_stop a53_50_watch_for_a_piece)
     (<= a53_51_stop a53_1_race_end)
     (or (= a53_51_stop a53_50_watch_for_a_piece)
         (= a53_51_stop a53_1_race_end))
     (<= a53_52_stop (+ a53_50_watch_for_a_piece 1))
     (<= a53_52_stop (+ a53_1_race_end 1))
     (or (= a53_52_stop (+ a53_50_watch_for_a_piece 1))
         (= a53_52_stop (+ a53_1_race_end 1)))
     (>= a53_53_watch_for_the_cut (+ a53_50_watch_for_a_piece 1))
     (<= a53_54_stop a53_53_watch_for_the_cut)
     (<= a53_54_stop a53_1_race_end)
     (or (= a53_54_stop a53_53_watch_for_the_cut)
         (= a53_54_stop a53_1_race_end))
     (>= a53_55_both_end a53_28_cut)
     (>= a53_55_both_end a53_53_watch_for_the_cut)
     (or (= a53_55_both_end a53_28_cut)
         (= a53_55_both_end a53_53_watch_for_the_cut))
     (>= a53_56_wait (+ 0 1))
     (= a53_1_race_end a53_56_wait)
     (> a53_55_both_end a53_1_race_end)))

; alternative 54 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a54_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a54_2_yarn_sleeve, a54_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a54_3_knit_sleeve, a54_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a54_4_cut, a54_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a54_5_knit_sleeve, a54_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a54_6_cut, a54_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a54_7_yarn_body, a54_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a54_8_knit_body, a54_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a54_9_cut, a54_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a54_10_yarn_collar, a54_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a54_11_knit_collar, a54_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a54_12_cut, a54_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a54_13_yarn_body, a54_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a54_14_knit_body, a54_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a54_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a54_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a54_16_watch_for_a_piece, a54_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a54_17_watch_for_the_cut, a54_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a54_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a54_18_watch_for_a_piece, a54_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a54_19_watch_for_the_cut, a54_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a54_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a54_20_watch_for_a_piece, a54_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a54_21_watch_for_the_cut, a54_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a54_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a54_22_watch_for_a_piece, a54_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a54_23_watch_for_the_cut, a54_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a54_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a54_24_watch_for_a_piece, a54_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a54_27_wait) (active until a54_28_stop), window 1..
;   the task ends at tick a54_1_race_end
(define-fun alt_54 () Bool
 (and (>= a54_2_yarn_sleeve (+ 0 10))
     (<= a54_2_yarn_sleeve (+ 0 10))
     (>= a54_3_knit_sleeve (+ a54_2_yarn_sleeve 30))
     (<= a54_3_knit_sleeve (+ a54_2_yarn_sleeve 30))
     (>= a54_4_cut (+ a54_3_knit_sleeve 5))
     (<= a54_4_cut (+ a54_3_knit_sleeve 5))
     (>= a54_5_knit_sleeve (+ a54_4_cut 30))
     (<= a54_5_knit_sleeve (+ a54_4_cut 30))
     (>= a54_6_cut (+ a54_5_knit_sleeve 5))
     (<= a54_6_cut (+ a54_5_knit_sleeve 5))
     (>= a54_7_yarn_body (+ a54_6_cut 10))
     (<= a54_7_yarn_body (+ a54_6_cut 10))
     (>= a54_8_knit_body (+ a54_7_yarn_body 50))
     (<= a54_8_knit_body (+ a54_7_yarn_body 50))
     (>= a54_9_cut (+ a54_8_knit_body 5))
     (<= a54_9_cut (+ a54_8_knit_body 5))
     (>= a54_10_yarn_collar (+ a54_9_cut 10))
     (<= a54_10_yarn_collar (+ a54_9_cut 10))
     (>= a54_11_knit_collar (+ a54_10_yarn_collar 20))
     (<= a54_11_knit_collar (+ a54_10_yarn_collar 20))
     (>= a54_12_cut (+ a54_11_knit_collar 5))
     (<= a54_12_cut (+ a54_11_knit_collar 5))
     (>= a54_13_yarn_body (+ a54_12_cut 10))
     (<= a54_13_yarn_body (+ a54_12_cut 10))
     (>= a54_14_knit_body (+ a54_13_yarn_body 50))
     (<= a54_14_knit_body (+ a54_13_yarn_body 50))
     (>= a54_15_cut (+ a54_14_knit_body 5))
     (<= a54_15_cut (+ a54_14_knit_body 5))
     (>= a54_16_watch_for_a_piece (+ 0 1))
     (>= a54_17_watch_for_the_cut (+ a54_16_watch_for_a_piece 1))
     (>= a54_18_watch_for_a_piece (+ a54_17_watch_for_the_cut 1))
     (>= a54_19_watch_for_the_cut (+ a54_18_watch_for_a_piece 1))
     (>= a54_20_watch_for_a_piece (+ a54_19_watch_for_the_cut 1))
     (>= a54_21_watch_for_the_cut (+ a54_20_watch_for_a_piece 1))
     (>= a54_22_watch_for_a_piece (+ a54_21_watch_for_the_cut 1))
     (>= a54_23_watch_for_the_cut (+ a54_22_watch_for_a_piece 1))
     (>= a54_24_watch_for_a_piece (+ a54_23_watch_for_the_cut 1))
     (>= a54_25_watch_for_the_cut (+ a54_24_watch_for_a_piece 1))
     (>= a54_26_both_end a54_15_cut)
     (>= a54_26_both_end a54_25_watch_for_the_cut)
     (or (= a54_26_both_end a54_15_cut)
         (= a54_26_both_end a54_25_watch_for_the_cut))
     (>= a54_27_wait (+ 0 1))
     (<= a54_28_stop a54_27_wait)
     (<= a54_28_stop a54_1_race_end)
     (or (= a54_28_stop a54_27_wait) (= a54_28_stop a54_1_race_end))
     (= a54_1_race_end a54_26_both_end)
     (>= a54_27_wait a54_1_race_end)))

; alternative 55 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a55_2_yarn_sleeve) (active until a55_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a55_2_yarn_sleeve, a55_4_knit_sleeve) (active until a55_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a55_4_knit_sleeve, a55_6_cut) (active until a55_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a55_6_cut, a55_8_knit_sleeve) (active until a55_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a55_8_knit_sleeve, a55_10_cut) (active until a55_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a55_10_cut, a55_12_yarn_body) (active until a55_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a55_12_yarn_body, a55_14_knit_body) (active until a55_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a55_14_knit_body, a55_16_cut) (active until a55_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a55_16_cut, a55_18_yarn_collar) (active until a55_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a55_18_yarn_collar, a55_20_knit_collar) (active until a55_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a55_20_knit_collar, a55_22_cut) (active until a55_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a55_22_cut, a55_24_yarn_body) (active until a55_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a55_24_yarn_body, a55_26_knit_body) (active until a55_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a55_26_knit_body, a55_28_cut) (active until a55_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a55_30_watch_for_a_piece) (active until a55_31_stop), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a55_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a55_30_watch_for_a_piece, a55_33_watch_for_the_cut) (active until a55_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a55_33_watch_for_the_cut, a55_35_watch_for_a_piece) (active until a55_36_stop), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a55_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a55_35_watch_for_a_piece, a55_38_watch_for_the_cut) (active until a55_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a55_38_watch_for_the_cut, a55_40_watch_for_a_piece) (active until a55_41_stop), window 1..
;   #22 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a55_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a55_40_watch_for_a_piece, a55_43_watch_for_the_cut) (active until a55_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a55_43_watch_for_the_cut, a55_45_watch_for_a_piece) (active until a55_46_stop), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a55_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a55_45_watch_for_a_piece, a55_48_watch_for_the_cut) (active until a55_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a55_48_watch_for_the_cut, a55_50_watch_for_a_piece) (active until a55_51_stop), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a55_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a55_50_watch_for_a_piece, a55_53_watch_for_the_cut) (active until a55_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a55_56_wait), window 1..
;   the task ends at tick a55_1_race_end
(define-fun alt_55 () Bool
 (and (>= a55_2_yarn_sleeve (+ 0 10))
     (<= a55_2_yarn_sleeve (+ 0 10))
     (<= a55_3_stop a55_2_yarn_sleeve)
     (<= a55_3_stop a55_1_race_end)
     (or (= a55_3_stop a55_2_yarn_sleeve) (= a55_3_stop a55_1_race_end))
     (>= a55_4_knit_sleeve (+ a55_2_yarn_sleeve 30))
     (<= a55_4_knit_sleeve (+ a55_2_yarn_sleeve 30))
     (<= a55_5_stop a55_4_knit_sleeve)
     (<= a55_5_stop a55_1_race_end)
     (or (= a55_5_stop a55_4_knit_sleeve) (= a55_5_stop a55_1_race_end))
     (>= a55_6_cut (+ a55_4_knit_sleeve 5))
     (<= a55_6_cut (+ a55_4_knit_sleeve 5))
     (<= a55_7_stop a55_6_cut)
     (<= a55_7_stop a55_1_race_end)
     (or (= a55_7_stop a55_6_cut) (= a55_7_stop a55_1_race_end))
     (>= a55_8_knit_sleeve (+ a55_6_cut 30))
     (<= a55_8_knit_sleeve (+ a55_6_cut 30))
     (<= a55_9_stop a55_8_knit_sleeve)
     (<= a55_9_stop a55_1_race_end)
     (or (= a55_9_stop a55_8_knit_sleeve) (= a55_9_stop a55_1_race_end))
     (>= a55_10_cut (+ a55_8_knit_sleeve 5))
     (<= a55_10_cut (+ a55_8_knit_sleeve 5))
     (<= a55_11_stop a55_10_cut)
     (<= a55_11_stop a55_1_race_end)
     (or (= a55_11_stop a55_10_cut) (= a55_11_stop a55_1_race_end))
     (>= a55_12_yarn_body (+ a55_10_cut 10))
     (<= a55_12_yarn_body (+ a55_10_cut 10))
     (<= a55_13_stop a55_12_yarn_body)
     (<= a55_13_stop a55_1_race_end)
     (or (= a55_13_stop a55_12_yarn_body) (= a55_13_stop a55_1_race_end))
     (>= a55_14_knit_body (+ a55_12_yarn_body 50))
     (<= a55_14_knit_body (+ a55_12_yarn_body 50))
     (<= a55_15_stop a55_14_knit_body)
     (<= a55_15_stop a55_1_race_end)
     (or (= a55_15_stop a55_14_knit_body) (= a55_15_stop a55_1_race_end))
     (>= a55_16_cut (+ a55_14_knit_body 5))
     (<= a55_16_cut (+ a55_14_knit_body 5))
     (<= a55_17_stop a55_16_cut)
     (<= a55_17_stop a55_1_race_end)
     (or (= a55_17_stop a55_16_cut) (= a55_17_stop a55_1_race_end))
     (>= a55_18_yarn_collar (+ a55_16_cut 10))
     (<= a55_18_yarn_collar (+ a55_16_cut 10))
     (<= a55_19_stop a55_18_yarn_collar)
     (<= a55_19_stop a55_1_race_end)
     (or (= a55_19_stop a55_18_yarn_collar) (= a55_19_stop a55_1_race_end))
     (>= a55_20_knit_collar (+ a55_18_yarn_collar 20))
     (<= a55_20_knit_collar (+ a55_18_yarn_collar 20))
     (<= a55_21_stop a55_20_knit_collar)
     (<= a55_21_stop a55_1_race_end)
     (or (= a55_21_stop a55_20_knit_collar) (= a55_21_stop a55_1_race_end))
     (>= a55_22_cut (+ a55_20_knit_collar 5))
     (<= a55_22_cut (+ a55_20_knit_collar 5))
     (<= a55_23_stop a55_22_cut)
     (<= a55_23_stop a55_1_race_end)
     (or (= a55_23_stop a55_22_cut) (= a55_23_stop a55_1_race_end))
     (>= a55_24_yarn_body (+ a55_22_cut 10))
     (<= a55_24_yarn_body (+ a55_22_cut 10))
     (<= a55_25_stop a55_24_yarn_body)
     (<= a55_25_stop a55_1_race_end)
     (or (= a55_25_stop a55_24_yarn_body) (= a55_25_stop a55_1_race_end))
     (>= a55_26_knit_body (+ a55_24_yarn_body 50))
     (<= a55_26_knit_body (+ a55_24_yarn_body 50))
     (<= a55_27_stop a55_26_knit_body)
     (<= a55_27_stop a55_1_race_end)
     (or (= a55_27_stop a55_26_knit_body) (= a55_27_stop a55_1_race_end))
     (>= a55_28_cut (+ a55_26_knit_body 5))
     (<= a55_28_cut (+ a55_26_knit_body 5))
     (<= a55_29_stop a55_28_cut)
     (<= a55_29_stop a55_1_race_end)
     (or (= a55_29_stop a55_28_cut) (= a55_29_stop a55_1_race_end))
     (>= a55_30_watch_for_a_piece (+ 0 1))
     (<= a55_31_stop a55_30_watch_for_a_piece)
     (<= a55_31_stop a55_1_race_end)
     (or (= a55_31_stop a55_30_watch_for_a_piece)
         (= a55_31_stop a55_1_race_end))
     (<= a55_32_stop (+ a55_30_watch_for_a_piece 1))
     (<= a55_32_stop (+ a55_1_race_end 1))
     (or (= a55_32_stop (+ a55_30_watch_for_a_piece 1))
         (= a55_32_stop (+ a55_1_race_end 1)))
     (>= a55_33_watch_for_the_cut (+ a55_30_watch_for_a_piece 1))
     (<= a55_34_stop a55_33_watch_for_the_cut)
     (<= a55_34_stop a55_1_race_end)
     (or (= a55_34_stop a55_33_watch_for_the_cut)
         (= a55_34_stop a55_1_race_end))
     (>= a55_35_watch_for_a_piece (+ a55_33_watch_for_the_cut 1))
     (<= a55_36_stop a55_35_watch_for_a_piece)
     (<= a55_36_stop a55_1_race_end)
     (or (= a55_36_stop a55_35_watch_for_a_piece)
         (= a55_36_stop a55_1_race_end))
     (<= a55_37_stop (+ a55_35_watch_for_a_piece 1))
     (<= a55_37_stop (+ a55_1_race_end 1))
     (or (= a55_37_stop (+ a55_35_watch_for_a_piece 1))
         (= a55_37_stop (+ a55_1_race_end 1)))
     (>= a55_38_watch_for_the_cut (+ a55_35_watch_for_a_piece 1))
     (<= a55_39_stop a55_38_watch_for_the_cut)
     (<= a55_39_stop a55_1_race_end)
     (or (= a55_39_stop a55_38_watch_for_the_cut)
         (= a55_39_stop a55_1_race_end))
     (>= a55_40_watch_for_a_piece (+ a55_38_watch_for_the_cut 1))
     (<= a55_41_stop a55_40_watch_for_a_piece)
     (<= a55_41_stop a55_1_race_end)
     (or (= a55_41_stop a55_40_watch_for_a_piece)
         (= a55_41_stop a55_1_race_end))
     (<= a55_42_stop (+ a55_40_watch_for_a_piece 1))
     (<= a55_42_stop (+ a55_1_race_end 1))
     (or (= a55_42_stop (+ a55_40_watch_for_a_piece 1))
         (= a55_42_stop (+ a55_1_race_end 1)))
     (>= a55_43_watch_for_the_cut (+ a55_40_watch_for_a_piece 1))
     (<= a55_44_stop a55_43_watch_for_the_cut)
     (<= a55_44_stop a55_1_race_end)
     (or (= a55_44_stop a55_43_watch_for_the_cut)
         (= a55_44_stop a55_1_race_end))
     (>= a55_45_watch_for_a_piece (+ a55_43_watch_for_the_cut 1))
     (<= a55_46_stop a55_45_watch_for_a_piece)
     (<= a55_46_stop a55_1_race_end)
     (or (= a55_46_stop a55_45_watch_for_a_piece)
         (= a55_46_stop a55_1_race_end))
     (<= a55_47_stop (+ a55_45_watch_for_a_piece 1))
     (<= a55_47_stop (+ a55_1_race_end 1))
     (or (= a55_47_stop (+ a55_45_watch_for_a_piece 1))
         (= a55_47_stop (+ a55_1_race_end 1)))
     (>= a55_48_watch_for_the_cut (+ a55_45_watch_for_a_piece 1))
     (<= a55_49_stop a55_48_watch_for_the_cut)
     (<= a55_49_stop a55_1_race_end)
     (or (= a55_49_stop a55_48_watch_for_the_cut)
         (= a55_49_stop a55_1_race_end))
     (>= a55_50_watch_for_a_piece (+ a55_48_watch_for_the_cut 1))
     (<= a55_51_stop a55_50_watch_for_a_piece)
     (<= a55_51_stop a55_1_race_end)
     (or (= a55_51_stop a55_50_watch_for_a_piece)
         (= a55_51_stop a55_1_race_end))
     (<= a55_52_stop (+ a55_50_watch_for_a_piece 1))
     (<= a55_52_stop (+ a55_1_race_end 1))
     (or (= a55_52_stop (+ a55_50_watch_for_a_piece 1))
         (= a55_52_stop (+ a55_1_race_end 1)))
     (>= a55_53_watch_for_the_cut (+ a55_50_watch_for_a_piece 1))
     (<= a55_54_stop a55_53_watch_for_the_cut)
     (<= a55_54_stop a55_1_race_end)
     (or (= a55_54_stop a55_53_watch_for_the_cut)
         (= a55_54_stop a55_1_race_end))
     (>= a55_55_both_end a55_28_cut)
     (>= a55_55_both_end a55_53_watch_for_the_cut)
     (or (= a55_55_both_end a55_28_cut)
         (= a55_55_both_end a55_53_watch_for_the_cut))
     (>= a55_56_wait (+ 0 1))
     (= a55_1_race_end a55_56_wait)
     (> a55_55_both_end a55_1_race_end)))

; alternative 56 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a56_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a56_2_yarn_sleeve, a56_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a56_3_knit_sleeve, a56_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a56_4_cut, a56_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a56_5_knit_sleeve, a56_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a56_6_cut, a56_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a56_7_yarn_body, a56_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a56_8_knit_body, a56_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a56_9_cut, a56_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a56_10_yarn_collar, a56_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a56_11_knit_collar, a56_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a56_12_cut, a56_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a56_13_yarn_body, a56_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a56_14_knit_body, a56_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a56_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a56_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a56_16_watch_for_a_piece, a56_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a56_17_watch_for_the_cut, a56_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a56_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a56_18_watch_for_a_piece, a56_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a56_19_watch_for_the_cut, a56_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a56_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a56_20_watch_for_a_piece, a56_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a56_21_watch_for_the_cut, a56_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a56_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a56_22_watch_for_a_piece, a56_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a56_23_watch_for_the_cut, a56_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a56_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a56_24_watch_for_a_piece, a56_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a56_27_wait) (active until a56_28_stop), window 1..
;   the task ends at tick a56_1_race_end
(define-fun alt_56 () Bool
 (and (>= a56_2_yarn_sleeve (+ 0 10))
     (<= a56_2_yarn_sleeve (+ 0 10))
     (>= a56_3_knit_sleeve (+ a56_2_yarn_sleeve 30))
     (<= a56_3_knit_sleeve (+ a56_2_yarn_sleeve 30))
     (>= a56_4_cut (+ a56_3_knit_sleeve 5))
     (<= a56_4_cut (+ a56_3_knit_sleeve 5))
     (>= a56_5_knit_sleeve (+ a56_4_cut 30))
     (<= a56_5_knit_sleeve (+ a56_4_cut 30))
     (>= a56_6_cut (+ a56_5_knit_sleeve 5))
     (<= a56_6_cut (+ a56_5_knit_sleeve 5))
     (>= a56_7_yarn_body (+ a56_6_cut 10))
     (<= a56_7_yarn_body (+ a56_6_cut 10))
     (>= a56_8_knit_body (+ a56_7_yarn_body 50))
     (<= a56_8_knit_body (+ a56_7_yarn_body 50))
     (>= a56_9_cut (+ a56_8_knit_body 5))
     (<= a56_9_cut (+ a56_8_knit_body 5))
     (>= a56_10_yarn_collar (+ a56_9_cut 10))
     (<= a56_10_yarn_collar (+ a56_9_cut 10))
     (>= a56_11_knit_collar (+ a56_10_yarn_collar 20))
     (<= a56_11_knit_collar (+ a56_10_yarn_collar 20))
     (>= a56_12_cut (+ a56_11_knit_collar 5))
     (<= a56_12_cut (+ a56_11_knit_collar 5))
     (>= a56_13_yarn_body (+ a56_12_cut 10))
     (<= a56_13_yarn_body (+ a56_12_cut 10))
     (>= a56_14_knit_body (+ a56_13_yarn_body 50))
     (<= a56_14_knit_body (+ a56_13_yarn_body 50))
     (>= a56_15_cut (+ a56_14_knit_body 5))
     (<= a56_15_cut (+ a56_14_knit_body 5))
     (>= a56_16_watch_for_a_piece (+ 0 1))
     (>= a56_17_watch_for_the_cut (+ a56_16_watch_for_a_piece 1))
     (>= a56_18_watch_for_a_piece (+ a56_17_watch_for_the_cut 1))
     (>= a56_19_watch_for_the_cut (+ a56_18_watch_for_a_piece 1))
     (>= a56_20_watch_for_a_piece (+ a56_19_watch_for_the_cut 1))
     (>= a56_21_watch_for_the_cut (+ a56_20_watch_for_a_piece 1))
     (>= a56_22_watch_for_a_piece (+ a56_21_watch_for_the_cut 1))
     (>= a56_23_watch_for_the_cut (+ a56_22_watch_for_a_piece 1))
     (>= a56_24_watch_for_a_piece (+ a56_23_watch_for_the_cut 1))
     (>= a56_25_watch_for_the_cut (+ a56_24_watch_for_a_piece 1))
     (>= a56_26_both_end a56_15_cut)
     (>= a56_26_both_end a56_25_watch_for_the_cut)
     (or (= a56_26_both_end a56_15_cut)
         (= a56_26_both_end a56_25_watch_for_the_cut))
     (>= a56_27_wait (+ 0 1))
     (<= a56_28_stop a56_27_wait)
     (<= a56_28_stop a56_1_race_end)
     (or (= a56_28_stop a56_27_wait) (= a56_28_stop a56_1_race_end))
     (= a56_1_race_end a56_26_both_end)
     (>= a56_27_wait a56_1_race_end)))

; alternative 57 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a57_2_yarn_sleeve) (active until a57_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a57_2_yarn_sleeve, a57_4_knit_sleeve) (active until a57_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a57_4_knit_sleeve, a57_6_cut) (active until a57_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a57_6_cut, a57_8_knit_sleeve) (active until a57_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a57_8_knit_sleeve, a57_10_cut) (active until a57_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a57_10_cut, a57_12_yarn_body) (active until a57_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a57_12_yarn_body, a57_14_knit_body) (active until a57_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a57_14_knit_body, a57_16_cut) (active until a57_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a57_16_cut, a57_18_yarn_collar) (active until a57_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a57_18_yarn_collar, a57_20_knit_collar) (active until a57_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a57_20_knit_collar, a57_22_cut) (active until a57_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a57_22_cut, a57_24_yarn_body) (active until a57_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a57_24_yarn_body, a57_26_knit_body) (active until a57_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a57_26_knit_body, a57_28_cut) (active until a57_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a57_30_watch_for_a_piece) (active until a57_31_stop), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a57_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a57_30_watch_for_a_piece, a57_33_watch_for_the_cut) (active until a57_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a57_33_watch_for_the_cut, a57_35_watch_for_a_piece) (active until a57_36_stop), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a57_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a57_35_watch_for_a_piece, a57_38_watch_for_the_cut) (active until a57_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a57_38_watch_for_the_cut, a57_40_watch_for_a_piece) (active until a57_41_stop), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a57_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a57_40_watch_for_a_piece, a57_43_watch_for_the_cut) (active until a57_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a57_43_watch_for_the_cut, a57_45_watch_for_a_piece) (active until a57_46_stop), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a57_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a57_45_watch_for_a_piece, a57_48_watch_for_the_cut) (active until a57_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a57_48_watch_for_the_cut, a57_50_watch_for_a_piece) (active until a57_51_stop), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a57_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a57_50_watch_for_a_piece, a57_53_watch_for_the_cut) (active until a57_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a57_56_wait), window 1..
;   the task ends at tick a57_1_race_end
(define-fun alt_57 () Bool
 (and (>= a57_2_yarn_sleeve (+ 0 10))
     (<= a57_2_yarn_sleeve (+ 0 10))
     (<= a57_3_stop a57_2_yarn_sleeve)
     (<= a57_3_stop a57_1_race_end)
     (or (= a57_3_stop a57_2_yarn_sleeve) (= a57_3_stop a57_1_race_end))
     (>= a57_4_knit_sleeve (+ a57_2_yarn_sleeve 30))
     (<= a57_4_knit_sleeve (+ a57_2_yarn_sleeve 30))
     (<= a57_5_stop a57_4_knit_sleeve)
     (<= a57_5_stop a57_1_race_end)
     (or (= a57_5_stop a57_4_knit_sleeve) (= a57_5_stop a57_1_race_end))
     (>= a57_6_cut (+ a57_4_knit_sleeve 5))
     (<= a57_6_cut (+ a57_4_knit_sleeve 5))
     (<= a57_7_stop a57_6_cut)
     (<= a57_7_stop a57_1_race_end)
     (or (= a57_7_stop a57_6_cut) (= a57_7_stop a57_1_race_end))
     (>= a57_8_knit_sleeve (+ a57_6_cut 30))
     (<= a57_8_knit_sleeve (+ a57_6_cut 30))
     (<= a57_9_stop a57_8_knit_sleeve)
     (<= a57_9_stop a57_1_race_end)
     (or (= a57_9_stop a57_8_knit_sleeve) (= a57_9_stop a57_1_race_end))
     (>= a57_10_cut (+ a57_8_knit_sleeve 5))
     (<= a57_10_cut (+ a57_8_knit_sleeve 5))
     (<= a57_11_stop a57_10_cut)
     (<= a57_11_stop a57_1_race_end)
     (or (= a57_11_stop a57_10_cut) (= a57_11_stop a57_1_race_end))
     (>= a57_12_yarn_body (+ a57_10_cut 10))
     (<= a57_12_yarn_body (+ a57_10_cut 10))
     (<= a57_13_stop a57_12_yarn_body)
     (<= a57_13_stop a57_1_race_end)
     (or (= a57_13_stop a57_12_yarn_body) (= a57_13_stop a57_1_race_end))
     (>= a57_14_knit_body (+ a57_12_yarn_body 50))
     (<= a57_14_knit_body (+ a57_12_yarn_body 50))
     (<= a57_15_stop a57_14_knit_body)
     (<= a57_15_stop a57_1_race_end)
     (or (= a57_15_stop a57_14_knit_body) (= a57_15_stop a57_1_race_end))
     (>= a57_16_cut (+ a57_14_knit_body 5))
     (<= a57_16_cut (+ a57_14_knit_body 5))
     (<= a57_17_stop a57_16_cut)
     (<= a57_17_stop a57_1_race_end)
     (or (= a57_17_stop a57_16_cut) (= a57_17_stop a57_1_race_end))
     (>= a57_18_yarn_collar (+ a57_16_cut 10))
     (<= a57_18_yarn_collar (+ a57_16_cut 10))
     (<= a57_19_stop a57_18_yarn_collar)
     (<= a57_19_stop a57_1_race_end)
     (or (= a57_19_stop a57_18_yarn_collar) (= a57_19_stop a57_1_race_end))
     (>= a57_20_knit_collar (+ a57_18_yarn_collar 20))
     (<= a57_20_knit_collar (+ a57_18_yarn_collar 20))
     (<= a57_21_stop a57_20_knit_collar)
     (<= a57_21_stop a57_1_race_end)
     (or (= a57_21_stop a57_20_knit_collar) (= a57_21_stop a57_1_race_end))
     (>= a57_22_cut (+ a57_20_knit_collar 5))
     (<= a57_22_cut (+ a57_20_knit_collar 5))
     (<= a57_23_stop a57_22_cut)
     (<= a57_23_stop a57_1_race_end)
     (or (= a57_23_stop a57_22_cut) (= a57_23_stop a57_1_race_end))
     (>= a57_24_yarn_body (+ a57_22_cut 10))
     (<= a57_24_yarn_body (+ a57_22_cut 10))
     (<= a57_25_stop a57_24_yarn_body)
     (<= a57_25_stop a57_1_race_end)
     (or (= a57_25_stop a57_24_yarn_body) (= a57_25_stop a57_1_race_end))
     (>= a57_26_knit_body (+ a57_24_yarn_body 50))
     (<= a57_26_knit_body (+ a57_24_yarn_body 50))
     (<= a57_27_stop a57_26_knit_body)
     (<= a57_27_stop a57_1_race_end)
     (or (= a57_27_stop a57_26_knit_body) (= a57_27_stop a57_1_race_end))
     (>= a57_28_cut (+ a57_26_knit_body 5))
     (<= a57_28_cut (+ a57_26_knit_body 5))
     (<= a57_29_stop a57_28_cut)
     (<= a57_29_stop a57_1_race_end)
     (or (= a57_29_stop a57_28_cut) (= a57_29_stop a57_1_race_end))
     (>= a57_30_watch_for_a_piece (+ 0 1))
     (<= a57_31_stop a57_30_watch_for_a_piece)
     (<= a57_31_stop a57_1_race_end)
     (or (= a57_31_stop a57_30_watch_for_a_piece)
         (= a57_31_stop a57_1_race_end))
     (<= a57_32_stop (+ a57_30_watch_for_a_piece 1))
     (<= a57_32_stop (+ a57_1_race_end 1))
     (or (= a57_32_stop (+ a57_30_watch_for_a_piece 1))
         (= a57_32_stop (+ a57_1_race_end 1)))
     (>= a57_33_watch_for_the_cut (+ a57_30_watch_for_a_piece 1))
     (<= a57_34_stop a57_33_watch_for_the_cut)
     (<= a57_34_stop a57_1_race_end)
     (or (= a57_34_stop a57_33_watch_for_the_cut)
         (= a57_34_stop a57_1_race_end))
     (>= a57_35_watch_for_a_piece (+ a57_33_watch_for_the_cut 1))
     (<= a57_36_stop a57_35_watch_for_a_piece)
     (<= a57_36_stop a57_1_race_end)
     (or (= a57_36_stop a57_35_watch_for_a_piece)
         (= a57_36_stop a57_1_race_end))
     (<= a57_37_stop (+ a57_35_watch_for_a_piece 1))
     (<= a57_37_stop (+ a57_1_race_end 1))
     (or (= a57_37_stop (+ a57_35_watch_for_a_piece 1))
         (= a57_37_stop (+ a57_1_race_end 1)))
     (>= a57_38_watch_for_the_cut (+ a57_35_watch_for_a_piece 1))
     (<= a57_39_stop a57_38_watch_for_the_cut)
     (<= a57_39_stop a57_1_race_end)
     (or (= a57_39_stop a57_38_watch_for_the_cut)
         (= a57_39_stop a57_1_race_end))
     (>= a57_40_watch_for_a_piece (+ a57_38_watch_for_the_cut 1))
     (<= a57_41_stop a57_40_watch_for_a_piece)
     (<= a57_41_stop a57_1_race_end)
     (or (= a57_41_stop a57_40_watch_for_a_piece)
         (= a57_41_stop a57_1_race_end))
     (<= a57_42_stop (+ a57_40_watch_for_a_piece 1))
     (<= a57_42_stop (+ a57_1_race_end 1))
     (or (= a57_42_stop (+ a57_40_watch_for_a_piece 1))
         (= a57_42_stop (+ a57_1_race_end 1)))
     (>= a57_43_watch_for_the_cut (+ a57_40_watch_for_a_piece 1))
     (<= a57_44_stop a57_43_watch_for_the_cut)
     (<= a57_44_stop a57_1_race_end)
     (or (= a57_44_stop a57_43_watch_for_the_cut)
         (= a57_44_stop a57_1_race_end))
     (>= a57_45_watch_for_a_piece (+ a57_43_watch_for_the_cut 1))
     (<= a57_46_stop a57_45_watch_for_a_piece)
     (<= a57_46_stop a57_1_race_end)
     (or (= a57_46_stop a57_45_watch_for_a_piece)
         (= a57_46_stop a57_1_race_end))
     (<= a57_47_stop (+ a57_45_watch_for_a_piece 1))
     (<= a57_47_stop (+ a57_1_race_end 1))
     (or (= a57_47_stop (+ a57_45_watch_for_a_piece 1))
         (= a57_47_stop (+ a57_1_race_end 1)))
     (>= a57_48_watch_for_the_cut (+ a57_45_watch_for_a_piece 1))
     (<= a57_49_stop a57_48_watch_for_the_cut)
     (<= a57_49_stop a57_1_race_end)
     (or (= a57_49_stop a57_48_watch_for_the_cut)
         (= a57_49_stop a57_1_race_end))
     (>= a57_50_watch_for_a_piece (+ a57_48_watch_for_the_cut 1))
     (<= a57_51_stop a57_50_watch_for_a_piece)
     (<= a57_51_stop a57_1_race_end)
     (or (= a57_51_stop a57_50_watch_for_a_piece)
         (= a57_51_stop a57_1_race_end))
     (<= a57_52_stop (+ a57_50_watch_for_a_piece 1))
     (<= a57_52_stop (+ a57_1_race_end 1))
     (or (= a57_52_stop (+ a57_50_watch_for_a_piece 1))
         (= a57_52_stop (+ a57_1_race_end 1)))
     (>= a57_53_watch_for_the_cut (+ a57_50_watch_for_a_piece 1))
     (<= a57_54_stop a57_53_watch_for_the_cut)
     (<= a57_54_stop a57_1_race_end)
     (or (= a57_54_stop a57_53_watch_for_the_cut)
         (= a57_54_stop a57_1_race_end))
     (>= a57_55_both_end a57_28_cut)
     (>= a57_55_both_end a57_53_watch_for_the_cut)
     (or (= a57_55_both_end a57_28_cut)
         (= a57_55_both_end a57_53_watch_for_the_cut))
     (>= a57_56_wait (+ 0 1))
     (= a57_1_race_end a57_56_wait)
     (> a57_55_both_end a57_1_race_end)))

; alternative 58 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a58_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a58_2_yarn_sleeve, a58_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a58_3_knit_sleeve, a58_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a58_4_cut, a58_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a58_5_knit_sleeve, a58_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a58_6_cut, a58_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a58_7_yarn_body, a58_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a58_8_knit_body, a58_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a58_9_cut, a58_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a58_10_yarn_collar, a58_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a58_11_knit_collar, a58_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a58_12_cut, a58_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a58_13_yarn_body, a58_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a58_14_knit_body, a58_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a58_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a58_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a58_16_watch_for_a_piece, a58_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a58_17_watch_for_the_cut, a58_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a58_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a58_18_watch_for_a_piece, a58_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a58_19_watch_for_the_cut, a58_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a58_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a58_20_watch_for_a_piece, a58_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a58_21_watch_for_the_cut, a58_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a58_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a58_22_watch_for_a_piece, a58_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a58_23_watch_for_the_cut, a58_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a58_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a58_24_watch_for_a_piece, a58_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a58_27_wait) (active until a58_28_stop), window 1..
;   the task ends at tick a58_1_race_end
(define-fun alt_58 () Bool
 (and (>= a58_2_yarn_sleeve (+ 0 10))
     (<= a58_2_yarn_sleeve (+ 0 10))
     (>= a58_3_knit_sleeve (+ a58_2_yarn_sleeve 30))
     (<= a58_3_knit_sleeve (+ a58_2_yarn_sleeve 30))
     (>= a58_4_cut (+ a58_3_knit_sleeve 5))
     (<= a58_4_cut (+ a58_3_knit_sleeve 5))
     (>= a58_5_knit_sleeve (+ a58_4_cut 30))
     (<= a58_5_knit_sleeve (+ a58_4_cut 30))
     (>= a58_6_cut (+ a58_5_knit_sleeve 5))
     (<= a58_6_cut (+ a58_5_knit_sleeve 5))
     (>= a58_7_yarn_body (+ a58_6_cut 10))
     (<= a58_7_yarn_body (+ a58_6_cut 10))
     (>= a58_8_knit_body (+ a58_7_yarn_body 50))
     (<= a58_8_knit_body (+ a58_7_yarn_body 50))
     (>= a58_9_cut (+ a58_8_knit_body 5))
     (<= a58_9_cut (+ a58_8_knit_body 5))
     (>= a58_10_yarn_collar (+ a58_9_cut 10))
     (<= a58_10_yarn_collar (+ a58_9_cut 10))
     (>= a58_11_knit_collar (+ a58_10_yarn_collar 20))
     (<= a58_11_knit_collar (+ a58_10_yarn_collar 20))
     (>= a58_12_cut (+ a58_11_knit_collar 5))
     (<= a58_12_cut (+ a58_11_knit_collar 5))
     (>= a58_13_yarn_body (+ a58_12_cut 10))
     (<= a58_13_yarn_body (+ a58_12_cut 10))
     (>= a58_14_knit_body (+ a58_13_yarn_body 50))
     (<= a58_14_knit_body (+ a58_13_yarn_body 50))
     (>= a58_15_cut (+ a58_14_knit_body 5))
     (<= a58_15_cut (+ a58_14_knit_body 5))
     (>= a58_16_watch_for_a_piece (+ 0 1))
     (>= a58_17_watch_for_the_cut (+ a58_16_watch_for_a_piece 1))
     (>= a58_18_watch_for_a_piece (+ a58_17_watch_for_the_cut 1))
     (>= a58_19_watch_for_the_cut (+ a58_18_watch_for_a_piece 1))
     (>= a58_20_watch_for_a_piece (+ a58_19_watch_for_the_cut 1))
     (>= a58_21_watch_for_the_cut (+ a58_20_watch_for_a_piece 1))
     (>= a58_22_watch_for_a_piece (+ a58_21_watch_for_the_cut 1))
     (>= a58_23_watch_for_the_cut (+ a58_22_watch_for_a_piece 1))
     (>= a58_24_watch_for_a_piece (+ a58_23_watch_for_the_cut 1))
     (>= a58_25_watch_for_the_cut (+ a58_24_watch_for_a_piece 1))
     (>= a58_26_both_end a58_15_cut)
     (>= a58_26_both_end a58_25_watch_for_the_cut)
     (or (= a58_26_both_end a58_15_cut)
         (= a58_26_both_end a58_25_watch_for_the_cut))
     (>= a58_27_wait (+ 0 1))
     (<= a58_28_stop a58_27_wait)
     (<= a58_28_stop a58_1_race_end)
     (or (= a58_28_stop a58_27_wait) (= a58_28_stop a58_1_race_end))
     (= a58_1_race_end a58_26_both_end)
     (>= a58_27_wait a58_1_race_end)))

; alternative 59 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a59_2_yarn_sleeve) (active until a59_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a59_2_yarn_sleeve, a59_4_knit_sleeve) (active until a59_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a59_4_knit_sleeve, a59_6_cut) (active until a59_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a59_6_cut, a59_8_knit_sleeve) (active until a59_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a59_8_knit_sleeve, a59_10_cut) (active until a59_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a59_10_cut, a59_12_yarn_body) (active until a59_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a59_12_yarn_body, a59_14_knit_body) (active until a59_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a59_14_knit_body, a59_16_cut) (active until a59_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a59_16_cut, a59_18_yarn_collar) (active until a59_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a59_18_yarn_collar, a59_20_knit_collar) (active until a59_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a59_20_knit_collar, a59_22_cut) (active until a59_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a59_22_cut, a59_24_yarn_body) (active until a59_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a59_24_yarn_body, a59_26_knit_body) (active until a59_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a59_26_knit_body, a59_28_cut) (active until a59_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a59_30_watch_for_a_piece) (active until a59_31_stop), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a59_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a59_30_watch_for_a_piece, a59_33_watch_for_the_cut) (active until a59_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a59_33_watch_for_the_cut, a59_35_watch_for_a_piece) (active until a59_36_stop), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a59_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a59_35_watch_for_a_piece, a59_38_watch_for_the_cut) (active until a59_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a59_38_watch_for_the_cut, a59_40_watch_for_a_piece) (active until a59_41_stop), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a59_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a59_40_watch_for_a_piece, a59_43_watch_for_the_cut) (active until a59_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a59_43_watch_for_the_cut, a59_45_watch_for_a_piece) (active until a59_46_stop), window 1..
;   #25 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a59_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a59_45_watch_for_a_piece, a59_48_watch_for_the_cut) (active until a59_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a59_48_watch_for_the_cut, a59_50_watch_for_a_piece) (active until a59_51_stop), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a59_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a59_50_watch_for_a_piece, a59_53_watch_for_the_cut) (active until a59_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a59_56_wait), window 1..
;   the task ends at tick a59_1_race_end
(define-fun alt_59 () Bool
 (and (>= a59_2_yarn_sleeve (+ 0 10))
     (<= a59_2_yarn_sleeve (+ 0 10))
     (<= a59_3_stop a59_2_yarn_sleeve)
     (<= a59_3_stop a59_1_race_end)
     (or (= a59_3_stop a59_2_yarn_sleeve) (= a59_3_stop a59_1_race_end))
     (>= a59_4_knit_sleeve (+ a59_2_yarn_sleeve 30))
     (<= a59_4_knit_sleeve (+ a59_2_yarn_sleeve 30))
     (<= a59_5_stop a59_4_knit_sleeve)
     (<= a59_5_stop a59_1_race_end)
     (or (= a59_5_stop a59_4_knit_sleeve) (= a59_5_stop a59_1_race_end))
     (>= a59_6_cut (+ a59_4_knit_sleeve 5))
     (<= a59_6_cut (+ a59_4_knit_sleeve 5))
     (<= a59_7_stop a59_6_cut)
     (<= a59_7_stop a59_1_race_end)
     (or (= a59_7_stop a59_6_cut) (= a59_7_stop a59_1_race_end))
     (>= a59_8_knit_sleeve (+ a59_6_cut 30))
     (<= a59_8_knit_sleeve (+ a59_6_cut 30))
     (<= a59_9_stop a59_8_knit_sleeve)
     (<= a59_9_stop a59_1_race_end)
     (or (= a59_9_stop a59_8_knit_sleeve) (= a59_9_stop a59_1_race_end))
     (>= a59_10_cut (+ a59_8_knit_sleeve 5))
     (<= a59_10_cut (+ a59_8_knit_sleeve 5))
     (<= a59_11_stop a59_10_cut)
     (<= a59_11_stop a59_1_race_end)
     (or (= a59_11_stop a59_10_cut) (= a59_11_stop a59_1_race_end))
     (>= a59_12_yarn_body (+ a59_10_cut 10))
     (<= a59_12_yarn_body (+ a59_10_cut 10))
     (<= a59_13_stop a59_12_yarn_body)
     (<= a59_13_stop a59_1_race_end)
     (or (= a59_13_stop a59_12_yarn_body) (= a59_13_stop a59_1_race_end))
     (>= a59_14_knit_body (+ a59_12_yarn_body 50))
     (<= a59_14_knit_body (+ a59_12_yarn_body 50))
     (<= a59_15_stop a59_14_knit_body)
     (<= a59_15_stop a59_1_race_end)
     (or (= a59_15_stop a59_14_knit_body) (= a59_15_stop a59_1_race_end))
     (>= a59_16_cut (+ a59_14_knit_body 5))
     (<= a59_16_cut (+ a59_14_knit_body 5))
     (<= a59_17_stop a59_16_cut)
     (<= a59_17_stop a59_1_race_end)
     (or (= a59_17_stop a59_16_cut) (= a59_17_stop a59_1_race_end))
     (>= a59_18_yarn_collar (+ a59_16_cut 10))
     (<= a59_18_yarn_collar (+ a59_16_cut 10))
     (<= a59_19_stop a59_18_yarn_collar)
     (<= a59_19_stop a59_1_race_end)
     (or (= a59_19_stop a59_18_yarn_collar) (= a59_19_stop a59_1_race_end))
     (>= a59_20_knit_collar (+ a59_18_yarn_collar 20))
     (<= a59_20_knit_collar (+ a59_18_yarn_collar 20))
     (<= a59_21_stop a59_20_knit_collar)
     (<= a59_21_stop a59_1_race_end)
     (or (= a59_21_stop a59_20_knit_collar) (= a59_21_stop a59_1_race_end))
     (>= a59_22_cut (+ a59_20_knit_collar 5))
     (<= a59_22_cut (+ a59_20_knit_collar 5))
     (<= a59_23_stop a59_22_cut)
     (<= a59_23_stop a59_1_race_end)
     (or (= a59_23_stop a59_22_cut) (= a59_23_stop a59_1_race_end))
     (>= a59_24_yarn_body (+ a59_22_cut 10))
     (<= a59_24_yarn_body (+ a59_22_cut 10))
     (<= a59_25_stop a59_24_yarn_body)
     (<= a59_25_stop a59_1_race_end)
     (or (= a59_25_stop a59_24_yarn_body) (= a59_25_stop a59_1_race_end))
     (>= a59_26_knit_body (+ a59_24_yarn_body 50))
     (<= a59_26_knit_body (+ a59_24_yarn_body 50))
     (<= a59_27_stop a59_26_knit_body)
     (<= a59_27_stop a59_1_race_end)
     (or (= a59_27_stop a59_26_knit_body) (= a59_27_stop a59_1_race_end))
     (>= a59_28_cut (+ a59_26_knit_body 5))
     (<= a59_28_cut (+ a59_26_knit_body 5))
     (<= a59_29_stop a59_28_cut)
     (<= a59_29_stop a59_1_race_end)
     (or (= a59_29_stop a59_28_cut) (= a59_29_stop a59_1_race_end))
     (>= a59_30_watch_for_a_piece (+ 0 1))
     (<= a59_31_stop a59_30_watch_for_a_piece)
     (<= a59_31_stop a59_1_race_end)
     (or (= a59_31_stop a59_30_watch_for_a_piece)
         (= a59_31_stop a59_1_race_end))
     (<= a59_32_stop (+ a59_30_watch_for_a_piece 1))
     (<= a59_32_stop (+ a59_1_race_end 1))
     (or (= a59_32_stop (+ a59_30_watch_for_a_piece 1))
         (= a59_32_stop (+ a59_1_race_end 1)))
     (>= a59_33_watch_for_the_cut (+ a59_30_watch_for_a_piece 1))
     (<= a59_34_stop a59_33_watch_for_the_cut)
     (<= a59_34_stop a59_1_race_end)
     (or (= a59_34_stop a59_33_watch_for_the_cut)
         (= a59_34_stop a59_1_race_end))
     (>= a59_35_watch_for_a_piece (+ a59_33_watch_for_the_cut 1))
     (<= a59_36_stop a59_35_watch_for_a_piece)
     (<= a59_36_stop a59_1_race_end)
     (or (= a59_36_stop a59_35_watch_for_a_piece)
         (= a59_36_stop a59_1_race_end))
     (<= a59_37_stop (+ a59_35_watch_for_a_piece 1))
     (<= a59_37_stop (+ a59_1_race_end 1))
     (or (= a59_37_stop (+ a59_35_watch_for_a_piece 1))
         (= a59_37_stop (+ a59_1_race_end 1)))
     (>= a59_38_watch_for_the_cut (+ a59_35_watch_for_a_piece 1))
     (<= a59_39_stop a59_38_watch_for_the_cut)
     (<= a59_39_stop a59_1_race_end)
     (or (= a59_39_stop a59_38_watch_for_the_cut)
         (= a59_39_stop a59_1_race_end))
     (>= a59_40_watch_for_a_piece (+ a59_38_watch_for_the_cut 1))
     (<= a59_41_stop a59_40_watch_for_a_piece)
     (<= a59_41_stop a59_1_race_end)
     (or (= a59_41_stop a59_40_watch_for_a_piece)
         (= a59_41_stop a59_1_race_end))
     (<= a59_42_stop (+ a59_40_watch_for_a_piece 1))
     (<= a59_42_stop (+ a59_1_race_end 1))
     (or (= a59_42_stop (+ a59_40_watch_for_a_piece 1))
         (= a59_42_stop (+ a59_1_race_end 1)))
     (>= a59_43_watch_for_the_cut (+ a59_40_watch_for_a_piece 1))
     (<= a59_44_stop a59_43_watch_for_the_cut)
     (<= a59_44_stop a59_1_race_end)
     (or (= a59_44_stop a59_43_watch_for_the_cut)
         (= a59_44_stop a59_1_race_end))
     (>= a59_45_watch_for_a_piece (+ a59_43_watch_for_the_cut 1))
     (<= a59_46_stop a59_45_watch_for_a_piece)
     (<= a59_46_stop a59_1_race_end)
     (or (= a59_46_stop a59_45_watch_for_a_piece)
         (= a59_46_stop a59_1_race_end))
     (<= a59_47_stop (+ a59_45_watch_for_a_piece 1))
     (<= a59_47_stop (+ a59_1_race_end 1))
     (or (= a59_47_stop (+ a59_45_watch_for_a_piece 1))
         (= a59_47_stop (+ a59_1_race_end 1)))
     (>= a59_48_watch_for_the_cut (+ a59_45_watch_for_a_piece 1))
     (<= a59_49_stop a59_48_watch_for_the_cut)
     (<= a59_49_stop a59_1_race_end)
     (or (= a59_49_stop a59_48_watch_for_the_cut)
         (= a59_49_stop a59_1_race_end))
     (>= a59_50_watch_for_a_piece (+ a59_48_watch_for_the_cut 1))
     (<= a59_51_stop a59_50_watch_for_a_piece)
     (<= a59_51_stop a59_1_race_end)
     (or (= a59_51_stop a59_50_watch_for_a_piece)
         (= a59_51_stop a59_1_race_end))
     (<= a59_52_stop (+ a59_50_watch_for_a_piece 1))
     (<= a59_52_stop (+ a59_1_race_end 1))
     (or (= a59_52_stop (+ a59_50_watch_for_a_piece 1))
         (= a59_52_stop (+ a59_1_race_end 1)))
     (>= a59_53_watch_for_the_cut (+ a59_50_watch_for_a_piece 1))
     (<= a59_54_stop a59_53_watch_for_the_cut)
     (<= a59_54_stop a59_1_race_end)
     (or (= a59_54_stop a59_53_watch_for_the_cut)
         (= a59_54_stop a59_1_race_end))
     (>= a59_55_both_end a59_28_cut)
     (>= a59_55_both_end a59_53_watch_for_the_cut)
     (or (= a59_55_both_end a59_28_cut)
         (= a59_55_both_end a59_53_watch_for_the_cut))
     (>= a59_56_wait (+ 0 1))
     (= a59_1_race_end a59_56_wait)
     (> a59_55_both_end a59_1_race_end)))

; alternative 60 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a60_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a60_2_yarn_sleeve, a60_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a60_3_knit_sleeve, a60_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a60_4_cut, a60_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a60_5_knit_sleeve, a60_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a60_6_cut, a60_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a60_7_yarn_body, a60_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a60_8_knit_body, a60_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a60_9_cut, a60_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a60_10_yarn_collar, a60_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a60_11_knit_collar, a60_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a60_12_cut, a60_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a60_13_yarn_body, a60_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a60_14_knit_body, a60_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a60_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a60_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a60_16_watch_for_a_piece, a60_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a60_17_watch_for_the_cut, a60_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a60_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a60_18_watch_for_a_piece, a60_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a60_19_watch_for_the_cut, a60_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a60_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a60_20_watch_for_a_piece, a60_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a60_21_watch_for_the_cut, a60_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a60_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a60_22_watch_for_a_piece, a60_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a60_23_watch_for_the_cut, a60_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a60_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a60_24_watch_for_a_piece, a60_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a60_27_wait) (active until a60_28_stop), window 1..
;   the task ends at tick a60_1_race_end
(define-fun alt_60 () Bool
 (and (>= a60_2_yarn_sleeve (+ 0 10))
     (<= a60_2_yarn_sleeve (+ 0 10))
     (>= a60_3_knit_sleeve (+ a60_2_yarn_sleeve 30))
     (<= a60_3_knit_sleeve (+ a60_2_yarn_sleeve 30))
     (>= a60_4_cut (+ a60_3_knit_sleeve 5))
     (<= a60_4_cut (+ a60_3_knit_sleeve 5))
     (>= a60_5_knit_sleeve (+ a60_4_cut 30))
     (<= a60_5_knit_sleeve (+ a60_4_cut 30))
     (>= a60_6_cut (+ a60_5_knit_sleeve 5))
     (<= a60_6_cut (+ a60_5_knit_sleeve 5))
     (>= a60_7_yarn_body (+ a60_6_cut 10))
     (<= a60_7_yarn_body (+ a60_6_cut 10))
     (>= a60_8_knit_body (+ a60_7_yarn_body 50))
     (<= a60_8_knit_body (+ a60_7_yarn_body 50))
     (>= a60_9_cut (+ a60_8_knit_body 5))
     (<= a60_9_cut (+ a60_8_knit_body 5))
     (>= a60_10_yarn_collar (+ a60_9_cut 10))
     (<= a60_10_yarn_collar (+ a60_9_cut 10))
     (>= a60_11_knit_collar (+ a60_10_yarn_collar 20))
     (<= a60_11_knit_collar (+ a60_10_yarn_collar 20))
     (>= a60_12_cut (+ a60_11_knit_collar 5))
     (<= a60_12_cut (+ a60_11_knit_collar 5))
     (>= a60_13_yarn_body (+ a60_12_cut 10))
     (<= a60_13_yarn_body (+ a60_12_cut 10))
     (>= a60_14_knit_body (+ a60_13_yarn_body 50))
     (<= a60_14_knit_body (+ a60_13_yarn_body 50))
     (>= a60_15_cut (+ a60_14_knit_body 5))
     (<= a60_15_cut (+ a60_14_knit_body 5))
     (>= a60_16_watch_for_a_piece (+ 0 1))
     (>= a60_17_watch_for_the_cut (+ a60_16_watch_for_a_piece 1))
     (>= a60_18_watch_for_a_piece (+ a60_17_watch_for_the_cut 1))
     (>= a60_19_watch_for_the_cut (+ a60_18_watch_for_a_piece 1))
     (>= a60_20_watch_for_a_piece (+ a60_19_watch_for_the_cut 1))
     (>= a60_21_watch_for_the_cut (+ a60_20_watch_for_a_piece 1))
     (>= a60_22_watch_for_a_piece (+ a60_21_watch_for_the_cut 1))
     (>= a60_23_watch_for_the_cut (+ a60_22_watch_for_a_piece 1))
     (>= a60_24_watch_for_a_piece (+ a60_23_watch_for_the_cut 1))
     (>= a60_25_watch_for_the_cut (+ a60_24_watch_for_a_piece 1))
     (>= a60_26_both_end a60_15_cut)
     (>= a60_26_both_end a60_25_watch_for_the_cut)
     (or (= a60_26_both_end a60_15_cut)
         (= a60_26_both_end a60_25_watch_for_the_cut))
     (>= a60_27_wait (+ 0 1))
     (<= a60_28_stop a60_27_wait)
     (<= a60_28_stop a60_1_race_end)
     (or (= a60_28_stop a60_27_wait) (= a60_28_stop a60_1_race_end))
     (= a60_1_race_end a60_26_both_end)
     (>= a60_27_wait a60_1_race_end)))

; alternative 61 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a61_2_yarn_sleeve) (active until a61_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a61_2_yarn_sleeve, a61_4_knit_sleeve) (active until a61_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a61_4_knit_sleeve, a61_6_cut) (active until a61_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a61_6_cut, a61_8_knit_sleeve) (active until a61_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a61_8_knit_sleeve, a61_10_cut) (active until a61_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a61_10_cut, a61_12_yarn_body) (active until a61_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a61_12_yarn_body, a61_14_knit_body) (active until a61_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a61_14_knit_body, a61_16_cut) (active until a61_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a61_16_cut, a61_18_yarn_collar) (active until a61_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a61_18_yarn_collar, a61_20_knit_collar) (active until a61_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a61_20_knit_collar, a61_22_cut) (active until a61_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a61_22_cut, a61_24_yarn_body) (active until a61_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a61_24_yarn_body, a61_26_knit_body) (active until a61_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a61_26_knit_body, a61_28_cut) (active until a61_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a61_30_watch_for_a_piece) (active until a61_31_stop), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a61_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a61_30_watch_for_a_piece, a61_33_watch_for_the_cut) (active until a61_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a61_33_watch_for_the_cut, a61_35_watch_for_a_piece) (active until a61_36_stop), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a61_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a61_35_watch_for_a_piece, a61_38_watch_for_the_cut) (active until a61_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a61_38_watch_for_the_cut, a61_40_watch_for_a_piece) (active until a61_41_stop), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a61_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a61_40_watch_for_a_piece, a61_43_watch_for_the_cut) (active until a61_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a61_43_watch_for_the_cut, a61_45_watch_for_a_piece) (active until a61_46_stop), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a61_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a61_45_watch_for_a_piece, a61_48_watch_for_the_cut) (active until a61_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a61_48_watch_for_the_cut, a61_50_watch_for_a_piece) (active until a61_51_stop), window 1..
;   #28 speaker := 'knitting ?' (line 240, branch p1.body > p2.0 > p3.1): an instant at a61_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a61_50_watch_for_a_piece, a61_53_watch_for_the_cut) (active until a61_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a61_56_wait), window 1..
;   the task ends at tick a61_1_race_end
(define-fun alt_61 () Bool
 (and (>= a61_2_yarn_sleeve (+ 0 10))
     (<= a61_2_yarn_sleeve (+ 0 10))
     (<= a61_3_stop a61_2_yarn_sleeve)
     (<= a61_3_stop a61_1_race_end)
     (or (= a61_3_stop a61_2_yarn_sleeve) (= a61_3_stop a61_1_race_end))
     (>= a61_4_knit_sleeve (+ a61_2_yarn_sleeve 30))
     (<= a61_4_knit_sleeve (+ a61_2_yarn_sleeve 30))
     (<= a61_5_stop a61_4_knit_sleeve)
     (<= a61_5_stop a61_1_race_end)
     (or (= a61_5_stop a61_4_knit_sleeve) (= a61_5_stop a61_1_race_end))
     (>= a61_6_cut (+ a61_4_knit_sleeve 5))
     (<= a61_6_cut (+ a61_4_knit_sleeve 5))
     (<= a61_7_stop a61_6_cut)
     (<= a61_7_stop a61_1_race_end)
     (or (= a61_7_stop a61_6_cut) (= a61_7_stop a61_1_race_end))
     (>= a61_8_knit_sleeve (+ a61_6_cut 30))
     (<= a61_8_knit_sleeve (+ a61_6_cut 30))
     (<= a61_9_stop a61_8_knit_sleeve)
     (<= a61_9_stop a61_1_race_end)
     (or (= a61_9_stop a61_8_knit_sleeve) (= a61_9_stop a61_1_race_end))
     (>= a61_10_cut (+ a61_8_knit_sleeve 5))
     (<= a61_10_cut (+ a61_8_knit_sleeve 5))
     (<= a61_11_stop a61_10_cut)
     (<= a61_11_stop a61_1_race_end)
     (or (= a61_11_stop a61_10_cut) (= a61_11_stop a61_1_race_end))
     (>= a61_12_yarn_body (+ a61_10_cut 10))
     (<= a61_12_yarn_body (+ a61_10_cut 10))
     (<= a61_13_stop a61_12_yarn_body)
     (<= a61_13_stop a61_1_race_end)
     (or (= a61_13_stop a61_12_yarn_body) (= a61_13_stop a61_1_race_end))
     (>= a61_14_knit_body (+ a61_12_yarn_body 50))
     (<= a61_14_knit_body (+ a61_12_yarn_body 50))
     (<= a61_15_stop a61_14_knit_body)
     (<= a61_15_stop a61_1_race_end)
     (or (= a61_15_stop a61_14_knit_body) (= a61_15_stop a61_1_race_end))
     (>= a61_16_cut (+ a61_14_knit_body 5))
     (<= a61_16_cut (+ a61_14_knit_body 5))
     (<= a61_17_stop a61_16_cut)
     (<= a61_17_stop a61_1_race_end)
     (or (= a61_17_stop a61_16_cut) (= a61_17_stop a61_1_race_end))
     (>= a61_18_yarn_collar (+ a61_16_cut 10))
     (<= a61_18_yarn_collar (+ a61_16_cut 10))
     (<= a61_19_stop a61_18_yarn_collar)
     (<= a61_19_stop a61_1_race_end)
     (or (= a61_19_stop a61_18_yarn_collar) (= a61_19_stop a61_1_race_end))
     (>= a61_20_knit_collar (+ a61_18_yarn_collar 20))
     (<= a61_20_knit_collar (+ a61_18_yarn_collar 20))
     (<= a61_21_stop a61_20_knit_collar)
     (<= a61_21_stop a61_1_race_end)
     (or (= a61_21_stop a61_20_knit_collar) (= a61_21_stop a61_1_race_end))
     (>= a61_22_cut (+ a61_20_knit_collar 5))
     (<= a61_22_cut (+ a61_20_knit_collar 5))
     (<= a61_23_stop a61_22_cut)
     (<= a61_23_stop a61_1_race_end)
     (or (= a61_23_stop a61_22_cut) (= a61_23_stop a61_1_race_end))
     (>= a61_24_yarn_body (+ a61_22_cut 10))
     (<= a61_24_yarn_body (+ a61_22_cut 10))
     (<= a61_25_stop a61_24_yarn_body)
     (<= a61_25_stop a61_1_race_end)
     (or (= a61_25_stop a61_24_yarn_body) (= a61_25_stop a61_1_race_end))
     (>= a61_26_knit_body (+ a61_24_yarn_body 50))
     (<= a61_26_knit_body (+ a61_24_yarn_body 50))
     (<= a61_27_stop a61_26_knit_body)
     (<= a61_27_stop a61_1_race_end)
     (or (= a61_27_stop a61_26_knit_body) (= a61_27_stop a61_1_race_end))
     (>= a61_28_cut (+ a61_26_knit_body 5))
     (<= a61_28_cut (+ a61_26_knit_body 5))
     (<= a61_29_stop a61_28_cut)
     (<= a61_29_stop a61_1_race_end)
     (or (= a61_29_stop a61_28_cut) (= a61_29_stop a61_1_race_end))
     (>= a61_30_watch_for_a_piece (+ 0 1))
     (<= a61_31_stop a61_30_watch_for_a_piece)
     (<= a61_31_stop a61_1_race_end)
     (or (= a61_31_stop a61_30_watch_for_a_piece)
         (= a61_31_stop a61_1_race_end))
     (<= a61_32_stop (+ a61_30_watch_for_a_piece 1))
     (<= a61_32_stop (+ a61_1_race_end 1))
     (or (= a61_32_stop (+ a61_30_watch_for_a_piece 1))
         (= a61_32_stop (+ a61_1_race_end 1)))
     (>= a61_33_watch_for_the_cut (+ a61_30_watch_for_a_piece 1))
     (<= a61_34_stop a61_33_watch_for_the_cut)
     (<= a61_34_stop a61_1_race_end)
     (or (= a61_34_stop a61_33_watch_for_the_cut)
         (= a61_34_stop a61_1_race_end))
     (>= a61_35_watch_for_a_piece (+ a61_33_watch_for_the_cut 1))
     (<= a61_36_stop a61_35_watch_for_a_piece)
     (<= a61_36_stop a61_1_race_end)
     (or (= a61_36_stop a61_35_watch_for_a_piece)
         (= a61_36_stop a61_1_race_end))
     (<= a61_37_stop (+ a61_35_watch_for_a_piece 1))
     (<= a61_37_stop (+ a61_1_race_end 1))
     (or (= a61_37_stop (+ a61_35_watch_for_a_piece 1))
         (= a61_37_stop (+ a61_1_race_end 1)))
     (>= a61_38_watch_for_the_cut (+ a61_35_watch_for_a_piece 1))
     (<= a61_39_stop a61_38_watch_for_the_cut)
     (<= a61_39_stop a61_1_race_end)
     (or (= a61_39_stop a61_38_watch_for_the_cut)
         (= a61_39_stop a61_1_race_end))
     (>= a61_40_watch_for_a_piece (+ a61_38_watch_for_the_cut 1))
     (<= a61_41_stop a61_40_watch_for_a_piece)
     (<= a61_41_stop a61_1_race_end)
     (or (= a61_41_stop a61_40_watch_for_a_piece)
         (= a61_41_stop a61_1_race_end))
     (<= a61_42_stop (+ a61_40_watch_for_a_piece 1))
     (<= a61_42_stop (+ a61_1_race_end 1))
     (or (= a61_42_stop (+ a61_40_watch_for_a_piece 1))
         (= a61_42_stop (+ a61_1_race_end 1)))
     (>= a61_43_watch_for_the_cut (+ a61_40_watch_for_a_piece 1))
     (<= a61_44_stop a61_43_watch_for_the_cut)
     (<= a61_44_stop a61_1_race_end)
     (or (= a61_44_stop a61_43_watch_for_the_cut)
         (= a61_44_stop a61_1_race_end))
     (>= a61_45_watch_for_a_piece (+ a61_43_watch_for_the_cut 1))
     (<= a61_46_stop a61_45_watch_for_a_piece)
     (<= a61_46_stop a61_1_race_end)
     (or (= a61_46_stop a61_45_watch_for_a_piece)
         (= a61_46_stop a61_1_race_end))
     (<= a61_47_stop (+ a61_45_watch_for_a_piece 1))
     (<= a61_47_stop (+ a61_1_race_end 1))
     (or (= a61_47_stop (+ a61_45_watch_for_a_piece 1))
         (= a61_47_stop (+ a61_1_race_end 1)))
     (>= a61_48_watch_for_the_cut (+ a61_45_watch_for_a_piece 1))
     (<= a61_49_stop a61_48_watch_for_the_cut)
     (<= a61_49_stop a61_1_race_end)
     (or (= a61_49_stop a61_48_watch_for_the_cut)
         (= a61_49_stop a61_1_race_end))
     (>= a61_50_watch_for_a_piece (+ a61_48_watch_for_the_cut 1))
     (<= a61_51_stop a61_50_watch_for_a_piece)
     (<= a61_51_stop a61_1_race_end)
     (or (= a61_51_stop a61_50_watch_for_a_piece)
         (= a61_51_stop a61_1_race_end))
     (<= a61_52_stop (+ a61_50_watch_for_a_piece 1))
     (<= a61_52_stop (+ a61_1_race_end 1))
     (or (= a61_52_stop (+ a61_50_watch_for_a_piece 1))
         (= a61_52_stop (+ a61_1_race_end 1)))
     (>= a61_53_watch_for_the_cut (+ a61_50_watch_for_a_piece 1))
     (<= a61_54_stop a61_53_watch_for_the_cut)
     (<= a61_54_stop a61_1_race_end)
     (or (= a61_54_stop a61_53_watch_for_the_cut)
         (= a61_54_stop a61_1_race_end))
     (>= a61_55_both_end a61_28_cut)
     (>= a61_55_both_end a61_53_watch_for_the_cut)
     (or (= a61_55_both_end a61_28_cut)
         (= a61_55_both_end a61_53_watch_for_the_cut))
     (>= a61_56_wait (+ 0 1))
     (= a61_1_race_end a61_56_wait)
     (> a61_55_both_end a61_1_race_end)))

; alternative 62 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a62_2_yarn_sleeve), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a62_2_yarn_sleeve, a62_3_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a62_3_knit_sleeve, a62_4_cut), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a62_4_cut, a62_5_knit_sleeve), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a62_5_knit_sleeve, a62_6_cut), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a62_6_cut, a62_7_yarn_body), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a62_7_yarn_body, a62_8_knit_body), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a62_8_knit_body, a62_9_cut), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a62_9_cut, a62_10_yarn_collar), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a62_10_yarn_collar, a62_11_knit_collar), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a62_11_knit_collar, a62_12_cut), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a62_12_cut, a62_13_yarn_body), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a62_13_yarn_body, a62_14_knit_body), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a62_14_knit_body, a62_15_cut), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a62_16_watch_for_a_piece), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a62_16_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a62_16_watch_for_a_piece, a62_17_watch_for_the_cut), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a62_17_watch_for_the_cut, a62_18_watch_for_a_piece), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a62_18_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a62_18_watch_for_a_piece, a62_19_watch_for_the_cut), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a62_19_watch_for_the_cut, a62_20_watch_for_a_piece), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a62_20_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a62_20_watch_for_a_piece, a62_21_watch_for_the_cut), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a62_21_watch_for_the_cut, a62_22_watch_for_a_piece), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a62_22_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a62_22_watch_for_a_piece, a62_23_watch_for_the_cut), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a62_23_watch_for_the_cut, a62_24_watch_for_a_piece), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a62_24_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a62_24_watch_for_a_piece, a62_25_watch_for_the_cut), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a62_27_wait) (active until a62_28_stop), window 1..
;   the task ends at tick a62_1_race_end
(define-fun alt_62 () Bool
 (and (>= a62_2_yarn_sleeve (+ 0 10))
     (<= a62_2_yarn_sleeve (+ 0 10))
     (>= a62_3_knit_sleeve (+ a62_2_yarn_sleeve 30))
     (<= a62_3_knit_sleeve (+ a62_2_yarn_sleeve 30))
     (>= a62_4_cut (+ a62_3_knit_sleeve 5))
     (<= a62_4_cut (+ a62_3_knit_sleeve 5))
     (>= a62_5_knit_sleeve (+ a62_4_cut 30))
     (<= a62_5_knit_sleeve (+ a62_4_cut 30))
     (>= a62_6_cut (+ a62_5_knit_sleeve 5))
     (<= a62_6_cut (+ a62_5_knit_sleeve 5))
     (>= a62_7_yarn_body (+ a62_6_cut 10))
     (<= a62_7_yarn_body (+ a62_6_cut 10))
     (>= a62_8_knit_body (+ a62_7_yarn_body 50))
     (<= a62_8_knit_body (+ a62_7_yarn_body 50))
     (>= a62_9_cut (+ a62_8_knit_body 5))
     (<= a62_9_cut (+ a62_8_knit_body 5))
     (>= a62_10_yarn_collar (+ a62_9_cut 10))
     (<= a62_10_yarn_collar (+ a62_9_cut 10))
     (>= a62_11_knit_collar (+ a62_10_yarn_collar 20))
     (<= a62_11_knit_collar (+ a62_10_yarn_collar 20))
     (>= a62_12_cut (+ a62_11_knit_collar 5))
     (<= a62_12_cut (+ a62_11_knit_collar 5))
     (>= a62_13_yarn_body (+ a62_12_cut 10))
     (<= a62_13_yarn_body (+ a62_12_cut 10))
     (>= a62_14_knit_body (+ a62_13_yarn_body 50))
     (<= a62_14_knit_body (+ a62_13_yarn_body 50))
     (>= a62_15_cut (+ a62_14_knit_body 5))
     (<= a62_15_cut (+ a62_14_knit_body 5))
     (>= a62_16_watch_for_a_piece (+ 0 1))
     (>= a62_17_watch_for_the_cut (+ a62_16_watch_for_a_piece 1))
     (>= a62_18_watch_for_a_piece (+ a62_17_watch_for_the_cut 1))
     (>= a62_19_watch_for_the_cut (+ a62_18_watch_for_a_piece 1))
     (>= a62_20_watch_for_a_piece (+ a62_19_watch_for_the_cut 1))
     (>= a62_21_watch_for_the_cut (+ a62_20_watch_for_a_piece 1))
     (>= a62_22_watch_for_a_piece (+ a62_21_watch_for_the_cut 1))
     (>= a62_23_watch_for_the_cut (+ a62_22_watch_for_a_piece 1))
     (>= a62_24_watch_for_a_piece (+ a62_23_watch_for_the_cut 1))
     (>= a62_25_watch_for_the_cut (+ a62_24_watch_for_a_piece 1))
     (>= a62_26_both_end a62_15_cut)
     (>= a62_26_both_end a62_25_watch_for_the_cut)
     (or (= a62_26_both_end a62_15_cut)
         (= a62_26_both_end a62_25_watch_for_the_cut))
     (>= a62_27_wait (+ 0 1))
     (<= a62_28_stop a62_27_wait)
     (<= a62_28_stop a62_1_race_end)
     (or (= a62_28_stop a62_27_wait) (= a62_28_stop a62_1_race_end))
     (= a62_1_race_end a62_26_both_end)
     (>= a62_27_wait a62_1_race_end)))

; alternative 63 of 64
;   #1 yarn sleeve (line 211, branch p1.body > p2.0 > p3.0): [0, a63_2_yarn_sleeve) (active until a63_3_stop), window 10..10, claims base.steer+base.throttle
;   #2 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a63_2_yarn_sleeve, a63_4_knit_sleeve) (active until a63_5_stop), window 30..30, claims base.steer+base.throttle
;   #3 cut (line 207, branch p1.body > p2.0 > p3.0): [a63_4_knit_sleeve, a63_6_cut) (active until a63_7_stop), window 5..5, claims base.steer+base.throttle
;   #4 knit sleeve (line 202, branch p1.body > p2.0 > p3.0): [a63_6_cut, a63_8_knit_sleeve) (active until a63_9_stop), window 30..30, claims base.steer+base.throttle
;   #5 cut (line 207, branch p1.body > p2.0 > p3.0): [a63_8_knit_sleeve, a63_10_cut) (active until a63_11_stop), window 5..5, claims base.steer+base.throttle
;   #6 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a63_10_cut, a63_12_yarn_body) (active until a63_13_stop), window 10..10, claims base.steer+base.throttle
;   #7 knit body (line 202, branch p1.body > p2.0 > p3.0): [a63_12_yarn_body, a63_14_knit_body) (active until a63_15_stop), window 50..50, claims base.steer+base.throttle
;   #8 cut (line 207, branch p1.body > p2.0 > p3.0): [a63_14_knit_body, a63_16_cut) (active until a63_17_stop), window 5..5, claims base.steer+base.throttle
;   #9 yarn collar (line 211, branch p1.body > p2.0 > p3.0): [a63_16_cut, a63_18_yarn_collar) (active until a63_19_stop), window 10..10, claims base.steer+base.throttle
;   #10 knit collar (line 202, branch p1.body > p2.0 > p3.0): [a63_18_yarn_collar, a63_20_knit_collar) (active until a63_21_stop), window 20..20, claims base.steer+base.throttle
;   #11 cut (line 207, branch p1.body > p2.0 > p3.0): [a63_20_knit_collar, a63_22_cut) (active until a63_23_stop), window 5..5, claims base.steer+base.throttle
;   #12 yarn body (line 211, branch p1.body > p2.0 > p3.0): [a63_22_cut, a63_24_yarn_body) (active until a63_25_stop), window 10..10, claims base.steer+base.throttle
;   #13 knit body (line 202, branch p1.body > p2.0 > p3.0): [a63_24_yarn_body, a63_26_knit_body) (active until a63_27_stop), window 50..50, claims base.steer+base.throttle
;   #14 cut (line 207, branch p1.body > p2.0 > p3.0): [a63_26_knit_body, a63_28_cut) (active until a63_29_stop), window 5..5, claims base.steer+base.throttle
;   #15 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [0, a63_30_watch_for_a_piece) (active until a63_31_stop), window 1..
;   #16 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a63_30_watch_for_a_piece, claims speaker
;   #17 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a63_30_watch_for_a_piece, a63_33_watch_for_the_cut) (active until a63_34_stop), window 1..
;   #18 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a63_33_watch_for_the_cut, a63_35_watch_for_a_piece) (active until a63_36_stop), window 1..
;   #19 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a63_35_watch_for_a_piece, claims speaker
;   #20 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a63_35_watch_for_a_piece, a63_38_watch_for_the_cut) (active until a63_39_stop), window 1..
;   #21 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a63_38_watch_for_the_cut, a63_40_watch_for_a_piece) (active until a63_41_stop), window 1..
;   #22 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a63_40_watch_for_a_piece, claims speaker
;   #23 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a63_40_watch_for_a_piece, a63_43_watch_for_the_cut) (active until a63_44_stop), window 1..
;   #24 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a63_43_watch_for_the_cut, a63_45_watch_for_a_piece) (active until a63_46_stop), window 1..
;   #25 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a63_45_watch_for_a_piece, claims speaker
;   #26 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a63_45_watch_for_a_piece, a63_48_watch_for_the_cut) (active until a63_49_stop), window 1..
;   #27 watch for a piece (line 239, branch p1.body > p2.0 > p3.1): [a63_48_watch_for_the_cut, a63_50_watch_for_a_piece) (active until a63_51_stop), window 1..
;   #28 speaker := 'knitting None' (line 240, branch p1.body > p2.0 > p3.1): an instant at a63_50_watch_for_a_piece, claims speaker
;   #29 watch for the cut (line 241, branch p1.body > p2.0 > p3.1): [a63_50_watch_for_a_piece, a63_53_watch_for_the_cut) (active until a63_54_stop), window 1..
;   #30 wait (line 251, branch p1.body > p2.1): [0, a63_56_wait), window 1..
;   the task ends at tick a63_1_race_end
(define-fun alt_63 () Bool
 (and (>= a63_2_yarn_sleeve (+ 0 10))
     (<= a63_2_yarn_sleeve (+ 0 10))
     (<= a63_3_stop a63_2_yarn_sleeve)
     (<= a63_3_stop a63_1_race_end)
     (or (= a63_3_stop a63_2_yarn_sleeve) (= a63_3_stop a63_1_race_end))
     (>= a63_4_knit_sleeve (+ a63_2_yarn_sleeve 30))
     (<= a63_4_knit_sleeve (+ a63_2_yarn_sleeve 30))
     (<= a63_5_stop a63_4_knit_sleeve)
     (<= a63_5_stop a63_1_race_end)
     (or (= a63_5_stop a63_4_knit_sleeve) (= a63_5_stop a63_1_race_end))
     (>= a63_6_cut (+ a63_4_knit_sleeve 5))
     (<= a63_6_cut (+ a63_4_knit_sleeve 5))
     (<= a63_7_stop a63_6_cut)
     (<= a63_7_stop a63_1_race_end)
     (or (= a63_7_stop a63_6_cut) (= a63_7_stop a63_1_race_end))
     (>= a63_8_knit_sleeve (+ a63_6_cut 30))
     (<= a63_8_knit_sleeve (+ a63_6_cut 30))
     (<= a63_9_stop a63_8_knit_sleeve)
     (<= a63_9_stop a63_1_race_end)
     (or (= a63_9_stop a63_8_knit_sleeve) (= a63_9_stop a63_1_race_end))
     (>= a63_10_cut (+ a63_8_knit_sleeve 5))
     (<= a63_10_cut (+ a63_8_knit_sleeve 5))
     (<= a63_11_stop a63_10_cut)
     (<= a63_11_stop a63_1_race_end)
     (or (= a63_11_stop a63_10_cut) (= a63_11_stop a63_1_race_end))
     (>= a63_12_yarn_body (+ a63_10_cut 10))
     (<= a63_12_yarn_body (+ a63_10_cut 10))
     (<= a63_13_stop a63_12_yarn_body)
     (<= a63_13_stop a63_1_race_end)
     (or (= a63_13_stop a63_12_yarn_body) (= a63_13_stop a63_1_race_end))
     (>= a63_14_knit_body (+ a63_12_yarn_body 50))
     (<= a63_14_knit_body (+ a63_12_yarn_body 50))
     (<= a63_15_stop a63_14_knit_body)
     (<= a63_15_stop a63_1_race_end)
     (or (= a63_15_stop a63_14_knit_body) (= a63_15_stop a63_1_race_end))
     (>= a63_16_cut (+ a63_14_knit_body 5))
     (<= a63_16_cut (+ a63_14_knit_body 5))
     (<= a63_17_stop a63_16_cut)
     (<= a63_17_stop a63_1_race_end)
     (or (= a63_17_stop a63_16_cut) (= a63_17_stop a63_1_race_end))
     (>= a63_18_yarn_collar (+ a63_16_cut 10))
     (<= a63_18_yarn_collar (+ a63_16_cut 10))
     (<= a63_19_stop a63_18_yarn_collar)
     (<= a63_19_stop a63_1_race_end)
     (or (= a63_19_stop a63_18_yarn_collar) (= a63_19_stop a63_1_race_end))
     (>= a63_20_knit_collar (+ a63_18_yarn_collar 20))
     (<= a63_20_knit_collar (+ a63_18_yarn_collar 20))
     (<= a63_21_stop a63_20_knit_collar)
     (<= a63_21_stop a63_1_race_end)
     (or (= a63_21_stop a63_20_knit_collar) (= a63_21_stop a63_1_race_end))
     (>= a63_22_cut (+ a63_20_knit_collar 5))
     (<= a63_22_cut (+ a63_20_knit_collar 5))
     (<= a63_23_stop a63_22_cut)
     (<= a63_23_stop a63_1_race_end)
     (or (= a63_23_stop a63_22_cut) (= a63_23_stop a63_1_race_end))
     (>= a63_24_yarn_body (+ a63_22_cut 10))
     (<= a63_24_yarn_body (+ a63_22_cut 10))
     (<= a63_25_stop a63_24_yarn_body)
     (<= a63_25_stop a63_1_race_end)
     (or (= a63_25_stop a63_24_yarn_body) (= a63_25_stop a63_1_race_end))
     (>= a63_26_knit_body (+ a63_24_yarn_body 50))
     (<= a63_26_knit_body (+ a63_24_yarn_body 50))
     (<= a63_27_stop a63_26_knit_body)
     (<= a63_27_stop a63_1_race_end)
     (or (= a63_27_stop a63_26_knit_body) (= a63_27_stop a63_1_race_end))
     (>= a63_28_cut (+ a63_26_knit_body 5))
     (<= a63_28_cut (+ a63_26_knit_body 5))
     (<= a63_29_stop a63_28_cut)
     (<= a63_29_stop a63_1_race_end)
     (or (= a63_29_stop a63_28_cut) (= a63_29_stop a63_1_race_end))
     (>= a63_30_watch_for_a_piece (+ 0 1))
     (<= a63_31_stop a63_30_watch_for_a_piece)
     (<= a63_31_stop a63_1_race_end)
     (or (= a63_31_stop a63_30_watch_for_a_piece)
         (= a63_31_stop a63_1_race_end))
     (<= a63_32_stop (+ a63_30_watch_for_a_piece 1))
     (<= a63_32_stop (+ a63_1_race_end 1))
     (or (= a63_32_stop (+ a63_30_watch_for_a_piece 1))
         (= a63_32_stop (+ a63_1_race_end 1)))
     (>= a63_33_watch_for_the_cut (+ a63_30_watch_for_a_piece 1))
     (<= a63_34_stop a63_33_watch_for_the_cut)
     (<= a63_34_stop a63_1_race_end)
     (or (= a63_34_stop a63_33_watch_for_the_cut)
         (= a63_34_stop a63_1_race_end))
     (>= a63_35_watch_for_a_piece (+ a63_33_watch_for_the_cut 1))
     (<= a63_36_stop a63_35_watch_for_a_piece)
     (<= a63_36_stop a63_1_race_end)
     (or (= a63_36_stop a63_35_watch_for_a_piece)
         (= a63_36_stop a63_1_race_end))
     (<= a63_37_stop (+ a63_35_watch_for_a_piece 1))
     (<= a63_37_stop (+ a63_1_race_end 1))
     (or (= a63_37_stop (+ a63_35_watch_for_a_piece 1))
         (= a63_37_stop (+ a63_1_race_end 1)))
     (>= a63_38_watch_for_the_cut (+ a63_35_watch_for_a_piece 1))
     (<= a63_39_stop a63_38_watch_for_the_cut)
     (<= a63_39_stop a63_1_race_end)
     (or (= a63_39_stop a63_38_watch_for_the_cut)
         (= a63_39_stop a63_1_race_end))
     (>= a63_40_watch_for_a_piece (+ a63_38_watch_for_the_cut 1))
     (<= a63_41_stop a63_40_watch_for_a_piece)
     (<= a63_41_stop a63_1_race_end)
     (or (= a63_41_stop a63_40_watch_for_a_piece)
         (= a63_41_stop a63_1_race_end))
     (<= a63_42_stop (+ a63_40_watch_for_a_piece 1))
     (<= a63_42_stop (+ a63_1_race_end 1))
     (or (= a63_42_stop (+ a63_40_watch_for_a_piece 1))
         (= a63_42_stop (+ a63_1_race_end 1)))
     (>= a63_43_watch_for_the_cut (+ a63_40_watch_for_a_piece 1))
     (<= a63_44_stop a63_43_watch_for_the_cut)
     (<= a63_44_stop a63_1_race_end)
     (or (= a63_44_stop a63_43_watch_for_the_cut)
         (= a63_44_stop a63_1_race_end))
     (>= a63_45_watch_for_a_piece (+ a63_43_watch_for_the_cut 1))
     (<= a63_46_stop a63_45_watch_for_a_piece)
     (<= a63_46_stop a63_1_race_end)
     (or (= a63_46_stop a63_45_watch_for_a_piece)
         (= a63_46_stop a63_1_race_end))
     (<= a63_47_stop (+ a63_45_watch_for_a_piece 1))
     (<= a63_47_stop (+ a63_1_race_end 1))
     (or (= a63_47_stop (+ a63_45_watch_for_a_piece 1))
         (= a63_47_stop (+ a63_1_race_end 1)))
     (>= a63_48_watch_for_the_cut (+ a63_45_watch_for_a_piece 1))
     (<= a63_49_stop a63_48_watch_for_the_cut)
     (<= a63_49_stop a63_1_race_end)
     (or (= a63_49_stop a63_48_watch_for_the_cut)
         (= a63_49_stop a63_1_race_end))
     (>= a63_50_watch_for_a_piece (+ a63_48_watch_for_the_cut 1))
     (<= a63_51_stop a63_50_watch_for_a_piece)
     (<= a63_51_stop a63_1_race_end)
     (or (= a63_51_stop a63_50_watch_for_a_piece)
         (= a63_51_stop a63_1_race_end))
     (<= a63_52_stop (+ a63_50_watch_for_a_piece 1))
     (<= a63_52_stop (+ a63_1_race_end 1))
     (or (= a63_52_stop (+ a63_50_watch_for_a_piece 1))
         (= a63_52_stop (+ a63_1_race_end 1)))
     (>= a63_53_watch_for_the_cut (+ a63_50_watch_for_a_piece 1))
     (<= a63_54_stop a63_53_watch_for_the_cut)
     (<= a63_54_stop a63_1_race_end)
     (or (= a63_54_stop a63_53_watch_for_the_cut)
         (= a63_54_stop a63_1_race_end))
     (>= a63_55_both_end a63_28_cut)
     (>= a63_55_both_end a63_53_watch_for_the_cut)
     (or (= a63_55_both_end a63_28_cut)
         (= a63_55_both_end a63_53_watch_for_the_cut))
     (>= a63_56_wait (+ 0 1))
     (= a63_1_race_end a63_56_wait)
     (> a63_55_both_end a63_1_race_end)))

; pairs of alternative 0 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9 #1-#10
;    #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11 #2-#12
;    #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14 #4-#5
;    #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9 #5-#10
;    #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8 #7-#9
;    #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10 #9-#11
;    #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13 #12-#14
;    #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28 #25-#28
(define-fun alt_0_one_branch () Bool
 false)

; pairs of alternative 1 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9 #1-#10
;    #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11 #2-#12
;    #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14 #4-#5
;    #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9 #5-#10
;    #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8 #7-#9
;    #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10 #9-#11
;    #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13 #12-#14
;    #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28 #25-#28
(define-fun alt_1_one_branch () Bool
 false)

; pairs of alternative 2 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9 #1-#10
;    #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11 #2-#12
;    #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14 #4-#5
;    #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9 #5-#10
;    #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8 #7-#9
;    #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10 #9-#11
;    #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13 #12-#14
;    #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28 #25-#28
(define-fun alt_2_one_branch () Bool
 false)

; pairs of alternative 3 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9 #1-#10
;    #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11 #2-#12
;    #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14 #4-#5
;    #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9 #5-#10
;    #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8 #7-#9
;    #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10 #9-#11
;    #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13 #12-#14
;    #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28 #25-#28
(define-fun alt_3_one_branch () Bool
 false)

; pairs of alternative 4 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9 #1-#10
;    #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11 #2-#12
;    #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14 #4-#5
;    #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9 #5-#10
;    #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8 #7-#9
;    #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10 #9-#11
;    #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13 #12-#14
;    #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28 #25-#28
(define-fun alt_4_one_branch () Bool
 false)

; pairs of alternative 5 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9 #1-#10
;    #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11 #2-#12
;    #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14 #4-#5
;    #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9 #5-#10
;    #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8 #7-#9
;    #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10 #9-#11
;    #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13 #12-#14
;    #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28 #25-#28
(define-fun alt_5_one_branch () Bool
 false)

; pairs of alternative 6 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9 #1-#10
;    #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11 #2-#12
;    #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14 #4-#5
;    #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9 #5-#10
;    #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8 #7-#9
;    #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10 #9-#11
;    #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13 #12-#14
;    #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28 #25-#28
(define-fun alt_6_one_branch () Bool
 false)

; pairs of alternative 7 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9 #1-#10
;    #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11 #2-#12
;    #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14 #4-#5
;    #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9 #5-#10
;    #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8 #7-#9
;    #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10 #9-#11
;    #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13 #12-#14
;    #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28 #25-#28
(define-fun alt_7_one_branch () Bool
 false)

; pairs of alternative 8 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9 #1-#10
;    #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11 #2-#12
;    #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14 #4-#5
;    #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9 #5-#10
;    #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8 #7-#9
;    #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10 #9-#11
;    #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13 #12-#14
;    #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28 #25-#28
(define-fun alt_8_one_branch () Bool
 false)

; pairs of alternative 9 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9 #1-#10
;    #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11 #2-#12
;    #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14 #4-#5
;    #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9 #5-#10
;    #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8 #7-#9
;    #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10 #9-#11
;    #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13 #12-#14
;    #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28 #25-#28
(define-fun alt_9_one_branch () Bool
 false)

; pairs of alternative 10 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_10_one_branch () Bool
 false)

; pairs of alternative 11 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_11_one_branch () Bool
 false)

; pairs of alternative 12 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_12_one_branch () Bool
 false)

; pairs of alternative 13 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_13_one_branch () Bool
 false)

; pairs of alternative 14 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_14_one_branch () Bool
 false)

; pairs of alternative 15 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_15_one_branch () Bool
 false)

; pairs of alternative 16 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_16_one_branch () Bool
 false)

; pairs of alternative 17 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_17_one_branch () Bool
 false)

; pairs of alternative 18 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_18_one_branch () Bool
 false)

; pairs of alternative 19 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_19_one_branch () Bool
 false)

; pairs of alternative 20 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_20_one_branch () Bool
 false)

; pairs of alternative 21 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_21_one_branch () Bool
 false)

; pairs of alternative 22 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_22_one_branch () Bool
 false)

; pairs of alternative 23 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_23_one_branch () Bool
 false)

; pairs of alternative 24 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_24_one_branch () Bool
 false)

; pairs of alternative 25 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_25_one_branch () Bool
 false)

; pairs of alternative 26 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_26_one_branch () Bool
 false)

; pairs of alternative 27 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_27_one_branch () Bool
 false)

; pairs of alternative 28 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_28_one_branch () Bool
 false)

; pairs of alternative 29 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_29_one_branch () Bool
 false)

; pairs of alternative 30 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_30_one_branch () Bool
 false)

; pairs of alternative 31 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_31_one_branch () Bool
 false)

; pairs of alternative 32 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_32_one_branch () Bool
 false)

; pairs of alternative 33 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_33_one_branch () Bool
 false)

; pairs of alternative 34 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_34_one_branch () Bool
 false)

; pairs of alternative 35 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_35_one_branch () Bool
 false)

; pairs of alternative 36 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_36_one_branch () Bool
 false)

; pairs of alternative 37 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_37_one_branch () Bool
 false)

; pairs of alternative 38 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_38_one_branch () Bool
 false)

; pairs of alternative 39 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_39_one_branch () Bool
 false)

; pairs of alternative 40 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_40_one_branch () Bool
 false)

; pairs of alternative 41 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_41_one_branch () Bool
 false)

; pairs of alternative 42 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_42_one_branch () Bool
 false)

; pairs of alternative 43 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_43_one_branch () Bool
 false)

; pairs of alternative 44 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_44_one_branch () Bool
 false)

; pairs of alternative 45 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_45_one_branch () Bool
 false)

; pairs of alternative 46 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_46_one_branch () Bool
 false)

; pairs of alternative 47 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_47_one_branch () Bool
 false)

; pairs of alternative 48 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_48_one_branch () Bool
 false)

; pairs of alternative 49 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_49_one_branch () Bool
 false)

; pairs of alternative 50 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_50_one_branch () Bool
 false)

; pairs of alternative 51 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_51_one_branch () Bool
 false)

; pairs of alternative 52 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_52_one_branch () Bool
 false)

; pairs of alternative 53 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_53_one_branch () Bool
 false)

; pairs of alternative 54 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_54_one_branch () Bool
 false)

; pairs of alternative 55 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_55_one_branch () Bool
 false)

; pairs of alternative 56 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_56_one_branch () Bool
 false)

; pairs of alternative 57 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_57_one_branch () Bool
 false)

; pairs of alternative 58 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_58_one_branch () Bool
 false)

; pairs of alternative 59 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_59_one_branch () Bool
 false)

; pairs of alternative 60 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_60_one_branch () Bool
 false)

; pairs of alternative 61 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_61_one_branch () Bool
 false)

; pairs of alternative 62 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_62_one_branch () Bool
 false)

; pairs of alternative 63 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9
;    #1-#10 #1-#11 #1-#12 #1-#13 #1-#14 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11
;    #2-#12 #2-#13 #2-#14 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #3-#13 #3-#14
;    #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13 #4-#14 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #7-#8
;    #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #9-#10
;    #9-#11 #9-#12 #9-#13 #9-#14 #10-#11 #10-#12 #10-#13 #10-#14 #11-#12 #11-#13 #11-#14 #12-#13
;    #12-#14 #13-#14 #16-#19 #16-#22 #16-#25 #16-#28 #19-#22 #19-#25 #19-#28 #22-#25 #22-#28
;    #25-#28
(define-fun alt_63_one_branch () Bool
 false)

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (or (and alt_0 alt_0_one_branch)
    (and alt_1 alt_1_one_branch)
    (and alt_2 alt_2_one_branch)
    (and alt_3 alt_3_one_branch)
    (and alt_4 alt_4_one_branch)
    (and alt_5 alt_5_one_branch)
    (and alt_6 alt_6_one_branch)
    (and alt_7 alt_7_one_branch)
    (and alt_8 alt_8_one_branch)
    (and alt_9 alt_9_one_branch)
    (and alt_10 alt_10_one_branch)
    (and alt_11 alt_11_one_branch)
    (and alt_12 alt_12_one_branch)
    (and alt_13 alt_13_one_branch)
    (and alt_14 alt_14_one_branch)
    (and alt_15 alt_15_one_branch)
    (and alt_16 alt_16_one_branch)
    (and alt_17 alt_17_one_branch)
    (and alt_18 alt_18_one_branch)
    (and alt_19 alt_19_one_branch)
    (and alt_20 alt_20_one_branch)
    (and alt_21 alt_21_one_branch)
    (and alt_22 alt_22_one_branch)
    (and alt_23 alt_23_one_branch)
    (and alt_24 alt_24_one_branch)
    (and alt_25 alt_25_one_branch)
    (and alt_26 alt_26_one_branch)
    (and alt_27 alt_27_one_branch)
    (and alt_28 alt_28_one_branch)
    (and alt_29 alt_29_one_branch)
    (and alt_30 alt_30_one_branch)
    (and alt_31 alt_31_one_branch)
    (and alt_32 alt_32_one_branch)
    (and alt_33 alt_33_one_branch)
    (and alt_34 alt_34_one_branch)
    (and alt_35 alt_35_one_branch)
    (and alt_36 alt_36_one_branch)
    (and alt_37 alt_37_one_branch)
    (and alt_38 alt_38_one_branch)
    (and alt_39 alt_39_one_branch)
    (and alt_40 alt_40_one_branch)
    (and alt_41 alt_41_one_branch)
    (and alt_42 alt_42_one_branch)
    (and alt_43 alt_43_one_branch)
    (and alt_44 alt_44_one_branch)
    (and alt_45 alt_45_one_branch)
    (and alt_46 alt_46_one_branch)
    (and alt_47 alt_47_one_branch)
    (and alt_48 alt_48_one_branch)
    (and alt_49 alt_49_one_branch)
    (and alt_50 alt_50_one_branch)
    (and alt_51 alt_51_one_branch)
    (and alt_52 alt_52_one_branch)
    (and alt_53 alt_53_one_branch)
    (and alt_54 alt_54_one_branch)
    (and alt_55 alt_55_one_branch)
    (and alt_56 alt_56_one_branch)
    (and alt_57 alt_57_one_branch)
    (and alt_58 alt_58_one_branch)
    (and alt_59 alt_59_one_branch)
    (and alt_60 alt_60_one_branch)
    (and alt_61 alt_61_one_branch)
    (and alt_62 alt_62_one_branch)
    (and alt_63 alt_63_one_branch)))
(assert violation)
(check-sat)
