; fsa: no alternative reaches a wait that can never end (0 candidate wait(s) of 125 over 29 alternative(s)); a receive blocks only if every message on its topic was taken by another
; frob-obligation-1: property 'no deadlock' (deadlock) of fsa (fsa.py:204)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_t1 () Int)
(declare-fun a0_2_race_end () Int)
(declare-fun a0_3_till () Int)
(declare-fun a0_4_t2 () Int)
(declare-fun a0_5_stop () Int)
(declare-fun a0_6_t4 () Int)
(declare-fun a0_7_t5 () Int)
(declare-fun a0_8_t6 () Int)
(declare-fun a10_10_stop () Int)
(declare-fun a10_11_t4 () Int)
(declare-fun a10_12_t5 () Int)
(declare-fun a10_13_after_rounds () Int)
(declare-fun a10_14_t1 () Int)
(declare-fun a10_15_race_end () Int)
(declare-fun a10_16_till () Int)
(declare-fun a10_17_stop () Int)
(declare-fun a10_18_t2 () Int)
(declare-fun a10_19_race_end () Int)
(declare-fun a10_1_round () Int)
(declare-fun a10_20_till () Int)
(declare-fun a10_21_t3 () Int)
(declare-fun a10_22_stop () Int)
(declare-fun a10_23_t4 () Int)
(declare-fun a10_24_t5 () Int)
(declare-fun a10_25_t6 () Int)
(declare-fun a10_2_t1 () Int)
(declare-fun a10_3_race_end () Int)
(declare-fun a10_4_till () Int)
(declare-fun a10_5_stop () Int)
(declare-fun a10_6_t2 () Int)
(declare-fun a10_7_race_end () Int)
(declare-fun a10_8_till () Int)
(declare-fun a10_9_t3 () Int)
(declare-fun a11_10_t3 () Int)
(declare-fun a11_11_after_rounds () Int)
(declare-fun a11_12_t1 () Int)
(declare-fun a11_13_race_end () Int)
(declare-fun a11_14_till () Int)
(declare-fun a11_15_stop () Int)
(declare-fun a11_16_t2 () Int)
(declare-fun a11_17_race_end () Int)
(declare-fun a11_18_till () Int)
(declare-fun a11_19_t3 () Int)
(declare-fun a11_1_round () Int)
(declare-fun a11_20_stop () Int)
(declare-fun a11_21_t4 () Int)
(declare-fun a11_22_t5 () Int)
(declare-fun a11_23_t6 () Int)
(declare-fun a11_2_t1 () Int)
(declare-fun a11_3_race_end () Int)
(declare-fun a11_4_till () Int)
(declare-fun a11_5_stop () Int)
(declare-fun a11_6_t2 () Int)
(declare-fun a11_7_race_end () Int)
(declare-fun a11_8_till () Int)
(declare-fun a11_9_stop () Int)
(declare-fun a12_10_stop () Int)
(declare-fun a12_11_t4 () Int)
(declare-fun a12_12_t5 () Int)
(declare-fun a12_13_after_rounds () Int)
(declare-fun a12_14_t1 () Int)
(declare-fun a12_15_race_end () Int)
(declare-fun a12_16_till () Int)
(declare-fun a12_17_stop () Int)
(declare-fun a12_18_t2 () Int)
(declare-fun a12_19_race_end () Int)
(declare-fun a12_1_round () Int)
(declare-fun a12_20_till () Int)
(declare-fun a12_21_t3 () Int)
(declare-fun a12_22_stop () Int)
(declare-fun a12_23_t4 () Int)
(declare-fun a12_24_t5 () Int)
(declare-fun a12_25_t6 () Int)
(declare-fun a12_2_t1 () Int)
(declare-fun a12_3_race_end () Int)
(declare-fun a12_4_till () Int)
(declare-fun a12_5_stop () Int)
(declare-fun a12_6_t2 () Int)
(declare-fun a12_7_race_end () Int)
(declare-fun a12_8_till () Int)
(declare-fun a12_9_t3 () Int)
(declare-fun a13_10_t3 () Int)
(declare-fun a13_11_after_rounds () Int)
(declare-fun a13_12_t1 () Int)
(declare-fun a13_13_race_end () Int)
(declare-fun a13_14_till () Int)
(declare-fun a13_15_stop () Int)
(declare-fun a13_16_t2 () Int)
(declare-fun a13_17_race_end () Int)
(declare-fun a13_18_till () Int)
(declare-fun a13_19_t3 () Int)
(declare-fun a13_1_round () Int)
(declare-fun a13_20_stop () Int)
(declare-fun a13_21_t4 () Int)
(declare-fun a13_22_t5 () Int)
(declare-fun a13_23_t6 () Int)
(declare-fun a13_2_t1 () Int)
(declare-fun a13_3_race_end () Int)
(declare-fun a13_4_till () Int)
(declare-fun a13_5_stop () Int)
(declare-fun a13_6_t2 () Int)
(declare-fun a13_7_race_end () Int)
(declare-fun a13_8_till () Int)
(declare-fun a13_9_stop () Int)
(declare-fun a14_10_t1 () Int)
(declare-fun a14_11_race_end () Int)
(declare-fun a14_12_till () Int)
(declare-fun a14_13_stop () Int)
(declare-fun a14_14_t2 () Int)
(declare-fun a14_15_race_end () Int)
(declare-fun a14_16_till () Int)
(declare-fun a14_17_t3 () Int)
(declare-fun a14_18_stop () Int)
(declare-fun a14_19_t4 () Int)
(declare-fun a14_1_round () Int)
(declare-fun a14_20_t5 () Int)
(declare-fun a14_21_t6 () Int)
(declare-fun a14_2_t1 () Int)
(declare-fun a14_3_race_end () Int)
(declare-fun a14_4_till () Int)
(declare-fun a14_5_t2 () Int)
(declare-fun a14_6_stop () Int)
(declare-fun a14_7_t4 () Int)
(declare-fun a14_8_t5 () Int)
(declare-fun a14_9_after_rounds () Int)
(declare-fun a15_10_stop () Int)
(declare-fun a15_11_t4 () Int)
(declare-fun a15_12_t5 () Int)
(declare-fun a15_13_after_rounds () Int)
(declare-fun a15_14_t1 () Int)
(declare-fun a15_15_race_end () Int)
(declare-fun a15_16_till () Int)
(declare-fun a15_17_stop () Int)
(declare-fun a15_18_t2 () Int)
(declare-fun a15_19_race_end () Int)
(declare-fun a15_1_round () Int)
(declare-fun a15_20_till () Int)
(declare-fun a15_21_t3 () Int)
(declare-fun a15_22_stop () Int)
(declare-fun a15_23_t4 () Int)
(declare-fun a15_24_t5 () Int)
(declare-fun a15_25_t6 () Int)
(declare-fun a15_2_t1 () Int)
(declare-fun a15_3_race_end () Int)
(declare-fun a15_4_till () Int)
(declare-fun a15_5_stop () Int)
(declare-fun a15_6_t2 () Int)
(declare-fun a15_7_race_end () Int)
(declare-fun a15_8_till () Int)
(declare-fun a15_9_t3 () Int)
(declare-fun a16_10_t3 () Int)
(declare-fun a16_11_after_rounds () Int)
(declare-fun a16_12_t1 () Int)
(declare-fun a16_13_race_end () Int)
(declare-fun a16_14_till () Int)
(declare-fun a16_15_stop () Int)
(declare-fun a16_16_t2 () Int)
(declare-fun a16_17_race_end () Int)
(declare-fun a16_18_till () Int)
(declare-fun a16_19_t3 () Int)
(declare-fun a16_1_round () Int)
(declare-fun a16_20_stop () Int)
(declare-fun a16_21_t4 () Int)
(declare-fun a16_22_t5 () Int)
(declare-fun a16_23_t6 () Int)
(declare-fun a16_2_t1 () Int)
(declare-fun a16_3_race_end () Int)
(declare-fun a16_4_till () Int)
(declare-fun a16_5_stop () Int)
(declare-fun a16_6_t2 () Int)
(declare-fun a16_7_race_end () Int)
(declare-fun a16_8_till () Int)
(declare-fun a16_9_stop () Int)
(declare-fun a17_10_stop () Int)
(declare-fun a17_11_t4 () Int)
(declare-fun a17_12_t5 () Int)
(declare-fun a17_13_after_rounds () Int)
(declare-fun a17_14_t1 () Int)
(declare-fun a17_15_race_end () Int)
(declare-fun a17_16_till () Int)
(declare-fun a17_17_stop () Int)
(declare-fun a17_18_t2 () Int)
(declare-fun a17_19_race_end () Int)
(declare-fun a17_1_round () Int)
(declare-fun a17_20_till () Int)
(declare-fun a17_21_t3 () Int)
(declare-fun a17_22_stop () Int)
(declare-fun a17_23_t4 () Int)
(declare-fun a17_24_t5 () Int)
(declare-fun a17_25_t6 () Int)
(declare-fun a17_2_t1 () Int)
(declare-fun a17_3_race_end () Int)
(declare-fun a17_4_till () Int)
(declare-fun a17_5_stop () Int)
(declare-fun a17_6_t2 () Int)
(declare-fun a17_7_race_end () Int)
(declare-fun a17_8_till () Int)
(declare-fun a17_9_t3 () Int)
(declare-fun a18_10_t3 () Int)
(declare-fun a18_11_after_rounds () Int)
(declare-fun a18_12_t1 () Int)
(declare-fun a18_13_race_end () Int)
(declare-fun a18_14_till () Int)
(declare-fun a18_15_stop () Int)
(declare-fun a18_16_t2 () Int)
(declare-fun a18_17_race_end () Int)
(declare-fun a18_18_till () Int)
(declare-fun a18_19_t3 () Int)
(declare-fun a18_1_round () Int)
(declare-fun a18_20_stop () Int)
(declare-fun a18_21_t4 () Int)
(declare-fun a18_22_t5 () Int)
(declare-fun a18_23_t6 () Int)
(declare-fun a18_2_t1 () Int)
(declare-fun a18_3_race_end () Int)
(declare-fun a18_4_till () Int)
(declare-fun a18_5_stop () Int)
(declare-fun a18_6_t2 () Int)
(declare-fun a18_7_race_end () Int)
(declare-fun a18_8_till () Int)
(declare-fun a18_9_stop () Int)
(declare-fun a19_10_t1 () Int)
(declare-fun a19_11_race_end () Int)
(declare-fun a19_12_till () Int)
(declare-fun a19_13_stop () Int)
(declare-fun a19_14_t2 () Int)
(declare-fun a19_15_race_end () Int)
(declare-fun a19_16_till () Int)
(declare-fun a19_17_stop () Int)
(declare-fun a19_18_t3 () Int)
(declare-fun a19_19_t6 () Int)
(declare-fun a19_1_round () Int)
(declare-fun a19_2_t1 () Int)
(declare-fun a19_3_race_end () Int)
(declare-fun a19_4_till () Int)
(declare-fun a19_5_t2 () Int)
(declare-fun a19_6_stop () Int)
(declare-fun a19_7_t4 () Int)
(declare-fun a19_8_t5 () Int)
(declare-fun a19_9_after_rounds () Int)
(declare-fun a1_10_t4 () Int)
(declare-fun a1_11_t5 () Int)
(declare-fun a1_12_t6 () Int)
(declare-fun a1_1_t1 () Int)
(declare-fun a1_2_race_end () Int)
(declare-fun a1_3_till () Int)
(declare-fun a1_4_stop () Int)
(declare-fun a1_5_t2 () Int)
(declare-fun a1_6_race_end () Int)
(declare-fun a1_7_till () Int)
(declare-fun a1_8_t3 () Int)
(declare-fun a1_9_stop () Int)
(declare-fun a20_10_stop () Int)
(declare-fun a20_11_t4 () Int)
(declare-fun a20_12_t5 () Int)
(declare-fun a20_13_after_rounds () Int)
(declare-fun a20_14_t1 () Int)
(declare-fun a20_15_race_end () Int)
(declare-fun a20_16_till () Int)
(declare-fun a20_17_stop () Int)
(declare-fun a20_18_t2 () Int)
(declare-fun a20_19_race_end () Int)
(declare-fun a20_1_round () Int)
(declare-fun a20_20_till () Int)
(declare-fun a20_21_stop () Int)
(declare-fun a20_22_t3 () Int)
(declare-fun a20_23_t6 () Int)
(declare-fun a20_2_t1 () Int)
(declare-fun a20_3_race_end () Int)
(declare-fun a20_4_till () Int)
(declare-fun a20_5_stop () Int)
(declare-fun a20_6_t2 () Int)
(declare-fun a20_7_race_end () Int)
(declare-fun a20_8_till () Int)
(declare-fun a20_9_t3 () Int)
(declare-fun a21_10_t3 () Int)
(declare-fun a21_11_after_rounds () Int)
(declare-fun a21_12_t1 () Int)
(declare-fun a21_13_race_end () Int)
(declare-fun a21_14_till () Int)
(declare-fun a21_15_stop () Int)
(declare-fun a21_16_t2 () Int)
(declare-fun a21_17_race_end () Int)
(declare-fun a21_18_till () Int)
(declare-fun a21_19_stop () Int)
(declare-fun a21_1_round () Int)
(declare-fun a21_20_t3 () Int)
(declare-fun a21_21_t6 () Int)
(declare-fun a21_2_t1 () Int)
(declare-fun a21_3_race_end () Int)
(declare-fun a21_4_till () Int)
(declare-fun a21_5_stop () Int)
(declare-fun a21_6_t2 () Int)
(declare-fun a21_7_race_end () Int)
(declare-fun a21_8_till () Int)
(declare-fun a21_9_stop () Int)
(declare-fun a22_10_stop () Int)
(declare-fun a22_11_t4 () Int)
(declare-fun a22_12_t5 () Int)
(declare-fun a22_13_after_rounds () Int)
(declare-fun a22_14_t1 () Int)
(declare-fun a22_15_race_end () Int)
(declare-fun a22_16_till () Int)
(declare-fun a22_17_stop () Int)
(declare-fun a22_18_t2 () Int)
(declare-fun a22_19_race_end () Int)
(declare-fun a22_1_round () Int)
(declare-fun a22_20_till () Int)
(declare-fun a22_21_stop () Int)
(declare-fun a22_22_t3 () Int)
(declare-fun a22_23_t6 () Int)
(declare-fun a22_2_t1 () Int)
(declare-fun a22_3_race_end () Int)
(declare-fun a22_4_till () Int)
(declare-fun a22_5_stop () Int)
(declare-fun a22_6_t2 () Int)
(declare-fun a22_7_race_end () Int)
(declare-fun a22_8_till () Int)
(declare-fun a22_9_t3 () Int)
(declare-fun a23_10_t3 () Int)
(declare-fun a23_11_after_rounds () Int)
(declare-fun a23_12_t1 () Int)
(declare-fun a23_13_race_end () Int)
(declare-fun a23_14_till () Int)
(declare-fun a23_15_stop () Int)
(declare-fun a23_16_t2 () Int)
(declare-fun a23_17_race_end () Int)
(declare-fun a23_18_till () Int)
(declare-fun a23_19_stop () Int)
(declare-fun a23_1_round () Int)
(declare-fun a23_20_t3 () Int)
(declare-fun a23_21_t6 () Int)
(declare-fun a23_2_t1 () Int)
(declare-fun a23_3_race_end () Int)
(declare-fun a23_4_till () Int)
(declare-fun a23_5_stop () Int)
(declare-fun a23_6_t2 () Int)
(declare-fun a23_7_race_end () Int)
(declare-fun a23_8_till () Int)
(declare-fun a23_9_stop () Int)
(declare-fun a24_1_iteration () Int)
(declare-fun a24_2_t1 () Int)
(declare-fun a24_3_race_end () Int)
(declare-fun a24_4_till () Int)
(declare-fun a24_5_t2 () Int)
(declare-fun a24_6_stop () Int)
(declare-fun a24_7_t4 () Int)
(declare-fun a24_8_t5 () Int)
(declare-fun a25_10_stop () Int)
(declare-fun a25_11_t4 () Int)
(declare-fun a25_12_t5 () Int)
(declare-fun a25_1_iteration () Int)
(declare-fun a25_2_t1 () Int)
(declare-fun a25_3_race_end () Int)
(declare-fun a25_4_till () Int)
(declare-fun a25_5_stop () Int)
(declare-fun a25_6_t2 () Int)
(declare-fun a25_7_race_end () Int)
(declare-fun a25_8_till () Int)
(declare-fun a25_9_t3 () Int)
(declare-fun a26_10_t3 () Int)
(declare-fun a26_1_iteration () Int)
(declare-fun a26_2_t1 () Int)
(declare-fun a26_3_race_end () Int)
(declare-fun a26_4_till () Int)
(declare-fun a26_5_stop () Int)
(declare-fun a26_6_t2 () Int)
(declare-fun a26_7_race_end () Int)
(declare-fun a26_8_till () Int)
(declare-fun a26_9_stop () Int)
(declare-fun a27_10_stop () Int)
(declare-fun a27_11_t4 () Int)
(declare-fun a27_12_t5 () Int)
(declare-fun a27_1_iteration () Int)
(declare-fun a27_2_t1 () Int)
(declare-fun a27_3_race_end () Int)
(declare-fun a27_4_till () Int)
(declare-fun a27_5_stop () Int)
(declare-fun a27_6_t2 () Int)
(declare-fun a27_7_race_end () Int)
(declare-fun a27_8_till () Int)
(declare-fun a27_9_t3 () Int)
(declare-fun a28_10_t3 () Int)
(declare-fun a28_1_iteration () Int)
(declare-fun a28_2_t1 () Int)
(declare-fun a28_3_race_end () Int)
(declare-fun a28_4_till () Int)
(declare-fun a28_5_stop () Int)
(declare-fun a28_6_t2 () Int)
(declare-fun a28_7_race_end () Int)
(declare-fun a28_8_till () Int)
(declare-fun a28_9_stop () Int)
(declare-fun a2_10_t4 () Int)
(declare-fun a2_11_t5 () Int)
(declare-fun a2_12_t6 () Int)
(declare-fun a2_1_t1 () Int)
(declare-fun a2_2_race_end () Int)
(declare-fun a2_3_till () Int)
(declare-fun a2_4_stop () Int)
(declare-fun a2_5_t2 () Int)
(declare-fun a2_6_race_end () Int)
(declare-fun a2_7_till () Int)
(declare-fun a2_8_t3 () Int)
(declare-fun a2_9_stop () Int)
(declare-fun a3_10_t6 () Int)
(declare-fun a3_1_t1 () Int)
(declare-fun a3_2_race_end () Int)
(declare-fun a3_3_till () Int)
(declare-fun a3_4_stop () Int)
(declare-fun a3_5_t2 () Int)
(declare-fun a3_6_race_end () Int)
(declare-fun a3_7_till () Int)
(declare-fun a3_8_stop () Int)
(declare-fun a3_9_t3 () Int)
(declare-fun a4_10_t1 () Int)
(declare-fun a4_11_race_end () Int)
(declare-fun a4_12_till () Int)
(declare-fun a4_13_t2 () Int)
(declare-fun a4_14_stop () Int)
(declare-fun a4_15_t4 () Int)
(declare-fun a4_16_t5 () Int)
(declare-fun a4_17_t6 () Int)
(declare-fun a4_1_round () Int)
(declare-fun a4_2_t1 () Int)
(declare-fun a4_3_race_end () Int)
(declare-fun a4_4_till () Int)
(declare-fun a4_5_t2 () Int)
(declare-fun a4_6_stop () Int)
(declare-fun a4_7_t4 () Int)
(declare-fun a4_8_t5 () Int)
(declare-fun a4_9_after_rounds () Int)
(declare-fun a5_10_stop () Int)
(declare-fun a5_11_t4 () Int)
(declare-fun a5_12_t5 () Int)
(declare-fun a5_13_after_rounds () Int)
(declare-fun a5_14_t1 () Int)
(declare-fun a5_15_race_end () Int)
(declare-fun a5_16_till () Int)
(declare-fun a5_17_t2 () Int)
(declare-fun a5_18_stop () Int)
(declare-fun a5_19_t4 () Int)
(declare-fun a5_1_round () Int)
(declare-fun a5_20_t5 () Int)
(declare-fun a5_21_t6 () Int)
(declare-fun a5_2_t1 () Int)
(declare-fun a5_3_race_end () Int)
(declare-fun a5_4_till () Int)
(declare-fun a5_5_stop () Int)
(declare-fun a5_6_t2 () Int)
(declare-fun a5_7_race_end () Int)
(declare-fun a5_8_till () Int)
(declare-fun a5_9_t3 () Int)
(declare-fun a6_10_t3 () Int)
(declare-fun a6_11_after_rounds () Int)
(declare-fun a6_12_t1 () Int)
(declare-fun a6_13_race_end () Int)
(declare-fun a6_14_till () Int)
(declare-fun a6_15_t2 () Int)
(declare-fun a6_16_stop () Int)
(declare-fun a6_17_t4 () Int)
(declare-fun a6_18_t5 () Int)
(declare-fun a6_19_t6 () Int)
(declare-fun a6_1_round () Int)
(declare-fun a6_2_t1 () Int)
(declare-fun a6_3_race_end () Int)
(declare-fun a6_4_till () Int)
(declare-fun a6_5_stop () Int)
(declare-fun a6_6_t2 () Int)
(declare-fun a6_7_race_end () Int)
(declare-fun a6_8_till () Int)
(declare-fun a6_9_stop () Int)
(declare-fun a7_10_stop () Int)
(declare-fun a7_11_t4 () Int)
(declare-fun a7_12_t5 () Int)
(declare-fun a7_13_after_rounds () Int)
(declare-fun a7_14_t1 () Int)
(declare-fun a7_15_race_end () Int)
(declare-fun a7_16_till () Int)
(declare-fun a7_17_t2 () Int)
(declare-fun a7_18_stop () Int)
(declare-fun a7_19_t4 () Int)
(declare-fun a7_1_round () Int)
(declare-fun a7_20_t5 () Int)
(declare-fun a7_21_t6 () Int)
(declare-fun a7_2_t1 () Int)
(declare-fun a7_3_race_end () Int)
(declare-fun a7_4_till () Int)
(declare-fun a7_5_stop () Int)
(declare-fun a7_6_t2 () Int)
(declare-fun a7_7_race_end () Int)
(declare-fun a7_8_till () Int)
(declare-fun a7_9_t3 () Int)
(declare-fun a8_10_t3 () Int)
(declare-fun a8_11_after_rounds () Int)
(declare-fun a8_12_t1 () Int)
(declare-fun a8_13_race_end () Int)
(declare-fun a8_14_till () Int)
(declare-fun a8_15_t2 () Int)
(declare-fun a8_16_stop () Int)
(declare-fun a8_17_t4 () Int)
(declare-fun a8_18_t5 () Int)
(declare-fun a8_19_t6 () Int)
(declare-fun a8_1_round () Int)
(declare-fun a8_2_t1 () Int)
(declare-fun a8_3_race_end () Int)
(declare-fun a8_4_till () Int)
(declare-fun a8_5_stop () Int)
(declare-fun a8_6_t2 () Int)
(declare-fun a8_7_race_end () Int)
(declare-fun a8_8_till () Int)
(declare-fun a8_9_stop () Int)
(declare-fun a9_10_t1 () Int)
(declare-fun a9_11_race_end () Int)
(declare-fun a9_12_till () Int)
(declare-fun a9_13_stop () Int)
(declare-fun a9_14_t2 () Int)
(declare-fun a9_15_race_end () Int)
(declare-fun a9_16_till () Int)
(declare-fun a9_17_t3 () Int)
(declare-fun a9_18_stop () Int)
(declare-fun a9_19_t4 () Int)
(declare-fun a9_1_round () Int)
(declare-fun a9_20_t5 () Int)
(declare-fun a9_21_t6 () Int)
(declare-fun a9_2_t1 () Int)
(declare-fun a9_3_race_end () Int)
(declare-fun a9_4_till () Int)
(declare-fun a9_5_t2 () Int)
(declare-fun a9_6_stop () Int)
(declare-fun a9_7_t4 () Int)
(declare-fun a9_8_t5 () Int)
(declare-fun a9_9_after_rounds () Int)

; alternative 0 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [0, a0_1_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a0_1_t1, a0_3_till), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a0_1_t1, a0_4_t2) (active until a0_5_stop), window 20..20, claims base.steer+base.throttle
;   #4 t4 (line 107, branch p1.body): [a0_2_race_end, a0_6_t4), window 10..10, claims base.steer+base.throttle
;   #5 t5 (line 112, branch p1.body): [a0_6_t4, a0_7_t5), window 5..5, claims base.steer+base.throttle
;   #6 t6 (line 118, branch p1.body): [a0_7_t5, a0_8_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a0_8_t6
(define-fun alt_0 () Bool
 (and (>= a0_1_t1 (+ 0 5))
     (<= a0_1_t1 (+ 0 5))
     (>= a0_3_till (+ a0_1_t1 1))
     (>= a0_4_t2 (+ a0_1_t1 20))
     (<= a0_4_t2 (+ a0_1_t1 20))
     (<= a0_5_stop a0_4_t2)
     (<= a0_5_stop a0_2_race_end)
     (or (= a0_5_stop a0_4_t2) (= a0_5_stop a0_2_race_end))
     (= a0_2_race_end a0_3_till)
     (>= a0_4_t2 a0_2_race_end)
     (>= a0_6_t4 (+ a0_2_race_end 10))
     (<= a0_6_t4 (+ a0_2_race_end 10))
     (>= a0_7_t5 (+ a0_6_t4 5))
     (<= a0_7_t5 (+ a0_6_t4 5))
     (>= a0_8_t6 (+ a0_7_t5 5))
     (<= a0_8_t6 (+ a0_7_t5 5))))

; alternative 1 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [0, a1_1_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a1_1_t1, a1_3_till) (active until a1_4_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a1_1_t1, a1_5_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a1_2_race_end, a1_7_till), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a1_2_race_end, a1_8_t3) (active until a1_9_stop), window 1..20, claims base.steer+base.throttle
;   #6 t4 (line 107, branch p1.body): [a1_6_race_end, a1_10_t4), window 10..10, claims base.steer+base.throttle
;   #7 t5 (line 112, branch p1.body): [a1_10_t4, a1_11_t5), window 5..5, claims base.steer+base.throttle
;   #8 t6 (line 118, branch p1.body): [a1_11_t5, a1_12_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a1_12_t6
(define-fun alt_1 () Bool
 (and (>= a1_1_t1 (+ 0 5))
     (<= a1_1_t1 (+ 0 5))
     (>= a1_3_till (+ a1_1_t1 1))
     (<= a1_4_stop a1_3_till)
     (<= a1_4_stop a1_2_race_end)
     (or (= a1_4_stop a1_3_till) (= a1_4_stop a1_2_race_end))
     (>= a1_5_t2 (+ a1_1_t1 20))
     (<= a1_5_t2 (+ a1_1_t1 20))
     (= a1_2_race_end a1_5_t2)
     (> a1_3_till a1_2_race_end)
     (>= a1_7_till (+ a1_2_race_end 1))
     (>= a1_8_t3 (+ a1_2_race_end 1))
     (<= a1_8_t3 (+ a1_2_race_end 20))
     (<= a1_9_stop a1_8_t3)
     (<= a1_9_stop a1_6_race_end)
     (or (= a1_9_stop a1_8_t3) (= a1_9_stop a1_6_race_end))
     (= a1_6_race_end a1_7_till)
     (>= a1_8_t3 a1_6_race_end)
     (>= a1_10_t4 (+ a1_6_race_end 10))
     (<= a1_10_t4 (+ a1_6_race_end 10))
     (>= a1_11_t5 (+ a1_10_t4 5))
     (<= a1_11_t5 (+ a1_10_t4 5))
     (>= a1_12_t6 (+ a1_11_t5 5))
     (<= a1_12_t6 (+ a1_11_t5 5))))

; alternative 2 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [0, a2_1_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a2_1_t1, a2_3_till) (active until a2_4_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a2_1_t1, a2_5_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a2_2_race_end, a2_7_till), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a2_2_race_end, a2_8_t3) (active until a2_9_stop), window 20..20, claims base.steer+base.throttle
;   #6 t4 (line 107, branch p1.body): [a2_6_race_end, a2_10_t4), window 10..10, claims base.steer+base.throttle
;   #7 t5 (line 112, branch p1.body): [a2_10_t4, a2_11_t5), window 5..5, claims base.steer+base.throttle
;   #8 t6 (line 118, branch p1.body): [a2_11_t5, a2_12_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a2_12_t6
(define-fun alt_2 () Bool
 (and (>= a2_1_t1 (+ 0 5))
     (<= a2_1_t1 (+ 0 5))
     (>= a2_3_till (+ a2_1_t1 1))
     (<= a2_4_stop a2_3_till)
     (<= a2_4_stop a2_2_race_end)
     (or (= a2_4_stop a2_3_till) (= a2_4_stop a2_2_race_end))
     (>= a2_5_t2 (+ a2_1_t1 20))
     (<= a2_5_t2 (+ a2_1_t1 20))
     (= a2_2_race_end a2_5_t2)
     (> a2_3_till a2_2_race_end)
     (>= a2_7_till (+ a2_2_race_end 1))
     (>= a2_8_t3 (+ a2_2_race_end 20))
     (<= a2_8_t3 (+ a2_2_race_end 20))
     (<= a2_9_stop a2_8_t3)
     (<= a2_9_stop a2_6_race_end)
     (or (= a2_9_stop a2_8_t3) (= a2_9_stop a2_6_race_end))
     (= a2_6_race_end a2_7_till)
     (>= a2_8_t3 a2_6_race_end)
     (>= a2_10_t4 (+ a2_6_race_end 10))
     (<= a2_10_t4 (+ a2_6_race_end 10))
     (>= a2_11_t5 (+ a2_10_t4 5))
     (<= a2_11_t5 (+ a2_10_t4 5))
     (>= a2_12_t6 (+ a2_11_t5 5))
     (<= a2_12_t6 (+ a2_11_t5 5))))

; alternative 3 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [0, a3_1_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a3_1_t1, a3_3_till) (active until a3_4_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a3_1_t1, a3_5_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a3_2_race_end, a3_7_till) (active until a3_8_stop), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a3_2_race_end, a3_9_t3), window 1..20, claims base.steer+base.throttle
;   #6 t6 (line 118, branch p1.body): [a3_6_race_end, a3_10_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a3_10_t6
(define-fun alt_3 () Bool
 (and (>= a3_1_t1 (+ 0 5))
     (<= a3_1_t1 (+ 0 5))
     (>= a3_3_till (+ a3_1_t1 1))
     (<= a3_4_stop a3_3_till)
     (<= a3_4_stop a3_2_race_end)
     (or (= a3_4_stop a3_3_till) (= a3_4_stop a3_2_race_end))
     (>= a3_5_t2 (+ a3_1_t1 20))
     (<= a3_5_t2 (+ a3_1_t1 20))
     (= a3_2_race_end a3_5_t2)
     (> a3_3_till a3_2_race_end)
     (>= a3_7_till (+ a3_2_race_end 1))
     (<= a3_8_stop a3_7_till)
     (<= a3_8_stop a3_6_race_end)
     (or (= a3_8_stop a3_7_till) (= a3_8_stop a3_6_race_end))
     (>= a3_9_t3 (+ a3_2_race_end 1))
     (<= a3_9_t3 (+ a3_2_race_end 20))
     (= a3_6_race_end a3_9_t3)
     (> a3_7_till a3_6_race_end)
     (>= a3_10_t6 (+ a3_6_race_end 5))
     (<= a3_10_t6 (+ a3_6_race_end 5))))

; alternative 4 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a4_1_round, a4_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a4_2_t1, a4_4_till), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a4_2_t1, a4_5_t2) (active until a4_6_stop), window 20..20, claims base.steer+base.throttle
;   #4 t4 (line 107, branch p1.body): [a4_3_race_end, a4_7_t4), window 10..10, claims base.steer+base.throttle
;   #5 t5 (line 112, branch p1.body): [a4_7_t4, a4_8_t5), window 5..5, claims base.steer+base.throttle
;   #6 t1 (line 91, branch p1.body): [a4_9_after_rounds, a4_10_t1), window 5..5, claims base.steer+base.throttle
;   #7 till (line 127, branch p1.body > p3.0): [a4_10_t1, a4_12_till), window 1..
;   #8 t2 (line 96, branch p1.body > p3.1): [a4_10_t1, a4_13_t2) (active until a4_14_stop), window 20..20, claims base.steer+base.throttle
;   #9 t4 (line 107, branch p1.body): [a4_11_race_end, a4_15_t4), window 10..10, claims base.steer+base.throttle
;   #10 t5 (line 112, branch p1.body): [a4_15_t4, a4_16_t5), window 5..5, claims base.steer+base.throttle
;   #11 t6 (line 118, branch p1.body): [a4_16_t5, a4_17_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a4_17_t6
(define-fun alt_4 () Bool
 (and (<= 0 a4_1_round)
     (>= a4_2_t1 (+ a4_1_round 5))
     (<= a4_2_t1 (+ a4_1_round 5))
     (>= a4_4_till (+ a4_2_t1 1))
     (>= a4_5_t2 (+ a4_2_t1 20))
     (<= a4_5_t2 (+ a4_2_t1 20))
     (<= a4_6_stop a4_5_t2)
     (<= a4_6_stop a4_3_race_end)
     (or (= a4_6_stop a4_5_t2) (= a4_6_stop a4_3_race_end))
     (= a4_3_race_end a4_4_till)
     (>= a4_5_t2 a4_3_race_end)
     (>= a4_7_t4 (+ a4_3_race_end 10))
     (<= a4_7_t4 (+ a4_3_race_end 10))
     (>= a4_8_t5 (+ a4_7_t4 5))
     (<= a4_8_t5 (+ a4_7_t4 5))
     (>= a4_9_after_rounds a4_8_t5)
     (>= a4_10_t1 (+ a4_9_after_rounds 5))
     (<= a4_10_t1 (+ a4_9_after_rounds 5))
     (>= a4_12_till (+ a4_10_t1 1))
     (>= a4_13_t2 (+ a4_10_t1 20))
     (<= a4_13_t2 (+ a4_10_t1 20))
     (<= a4_14_stop a4_13_t2)
     (<= a4_14_stop a4_11_race_end)
     (or (= a4_14_stop a4_13_t2) (= a4_14_stop a4_11_race_end))
     (= a4_11_race_end a4_12_till)
     (>= a4_13_t2 a4_11_race_end)
     (>= a4_15_t4 (+ a4_11_race_end 10))
     (<= a4_15_t4 (+ a4_11_race_end 10))
     (>= a4_16_t5 (+ a4_15_t4 5))
     (<= a4_16_t5 (+ a4_15_t4 5))
     (>= a4_17_t6 (+ a4_16_t5 5))
     (<= a4_17_t6 (+ a4_16_t5 5))))

; alternative 5 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a5_1_round, a5_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a5_2_t1, a5_4_till) (active until a5_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a5_2_t1, a5_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a5_3_race_end, a5_8_till), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a5_3_race_end, a5_9_t3) (active until a5_10_stop), window 1..20, claims base.steer+base.throttle
;   #6 t4 (line 107, branch p1.body): [a5_7_race_end, a5_11_t4), window 10..10, claims base.steer+base.throttle
;   #7 t5 (line 112, branch p1.body): [a5_11_t4, a5_12_t5), window 5..5, claims base.steer+base.throttle
;   #8 t1 (line 91, branch p1.body): [a5_13_after_rounds, a5_14_t1), window 5..5, claims base.steer+base.throttle
;   #9 till (line 127, branch p1.body > p4.0): [a5_14_t1, a5_16_till), window 1..
;   #10 t2 (line 96, branch p1.body > p4.1): [a5_14_t1, a5_17_t2) (active until a5_18_stop), window 20..20, claims base.steer+base.throttle
;   #11 t4 (line 107, branch p1.body): [a5_15_race_end, a5_19_t4), window 10..10, claims base.steer+base.throttle
;   #12 t5 (line 112, branch p1.body): [a5_19_t4, a5_20_t5), window 5..5, claims base.steer+base.throttle
;   #13 t6 (line 118, branch p1.body): [a5_20_t5, a5_21_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a5_21_t6
(define-fun alt_5 () Bool
 (and (<= 0 a5_1_round)
     (>= a5_2_t1 (+ a5_1_round 5))
     (<= a5_2_t1 (+ a5_1_round 5))
     (>= a5_4_till (+ a5_2_t1 1))
     (<= a5_5_stop a5_4_till)
     (<= a5_5_stop a5_3_race_end)
     (or (= a5_5_stop a5_4_till) (= a5_5_stop a5_3_race_end))
     (>= a5_6_t2 (+ a5_2_t1 20))
     (<= a5_6_t2 (+ a5_2_t1 20))
     (= a5_3_race_end a5_6_t2)
     (> a5_4_till a5_3_race_end)
     (>= a5_8_till (+ a5_3_race_end 1))
     (>= a5_9_t3 (+ a5_3_race_end 1))
     (<= a5_9_t3 (+ a5_3_race_end 20))
     (<= a5_10_stop a5_9_t3)
     (<= a5_10_stop a5_7_race_end)
     (or (= a5_10_stop a5_9_t3) (= a5_10_stop a5_7_race_end))
     (= a5_7_race_end a5_8_till)
     (>= a5_9_t3 a5_7_race_end)
     (>= a5_11_t4 (+ a5_7_race_end 10))
     (<= a5_11_t4 (+ a5_7_race_end 10))
     (>= a5_12_t5 (+ a5_11_t4 5))
     (<= a5_12_t5 (+ a5_11_t4 5))
     (>= a5_13_after_rounds a5_12_t5)
     (>= a5_14_t1 (+ a5_13_after_rounds 5))
     (<= a5_14_t1 (+ a5_13_after_rounds 5))
     (>= a5_16_till (+ a5_14_t1 1))
     (>= a5_17_t2 (+ a5_14_t1 20))
     (<= a5_17_t2 (+ a5_14_t1 20))
     (<= a5_18_stop a5_17_t2)
     (<= a5_18_stop a5_15_race_end)
     (or (= a5_18_stop a5_17_t2) (= a5_18_stop a5_15_race_end))
     (= a5_15_race_end a5_16_till)
     (>= a5_17_t2 a5_15_race_end)
     (>= a5_19_t4 (+ a5_15_race_end 10))
     (<= a5_19_t4 (+ a5_15_race_end 10))
     (>= a5_20_t5 (+ a5_19_t4 5))
     (<= a5_20_t5 (+ a5_19_t4 5))
     (>= a5_21_t6 (+ a5_20_t5 5))
     (<= a5_21_t6 (+ a5_20_t5 5))))

; alternative 6 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a6_1_round, a6_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a6_2_t1, a6_4_till) (active until a6_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a6_2_t1, a6_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a6_3_race_end, a6_8_till) (active until a6_9_stop), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a6_3_race_end, a6_10_t3), window 20..20, claims base.steer+base.throttle
;   #6 t1 (line 91, branch p1.body): [a6_11_after_rounds, a6_12_t1), window 5..5, claims base.steer+base.throttle
;   #7 till (line 127, branch p1.body > p4.0): [a6_12_t1, a6_14_till), window 1..
;   #8 t2 (line 96, branch p1.body > p4.1): [a6_12_t1, a6_15_t2) (active until a6_16_stop), window 20..20, claims base.steer+base.throttle
;   #9 t4 (line 107, branch p1.body): [a6_13_race_end, a6_17_t4), window 10..10, claims base.steer+base.throttle
;   #10 t5 (line 112, branch p1.body): [a6_17_t4, a6_18_t5), window 5..5, claims base.steer+base.throttle
;   #11 t6 (line 118, branch p1.body): [a6_18_t5, a6_19_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a6_19_t6
(define-fun alt_6 () Bool
 (and (<= 0 a6_1_round)
     (>= a6_2_t1 (+ a6_1_round 5))
     (<= a6_2_t1 (+ a6_1_round 5))
     (>= a6_4_till (+ a6_2_t1 1))
     (<= a6_5_stop a6_4_till)
     (<= a6_5_stop a6_3_race_end)
     (or (= a6_5_stop a6_4_till) (= a6_5_stop a6_3_race_end))
     (>= a6_6_t2 (+ a6_2_t1 20))
     (<= a6_6_t2 (+ a6_2_t1 20))
     (= a6_3_race_end a6_6_t2)
     (> a6_4_till a6_3_race_end)
     (>= a6_8_till (+ a6_3_race_end 1))
     (<= a6_9_stop a6_8_till)
     (<= a6_9_stop a6_7_race_end)
     (or (= a6_9_stop a6_8_till) (= a6_9_stop a6_7_race_end))
     (>= a6_10_t3 (+ a6_3_race_end 20))
     (<= a6_10_t3 (+ a6_3_race_end 20))
     (= a6_7_race_end a6_10_t3)
     (> a6_8_till a6_7_race_end)
     (>= a6_11_after_rounds a6_7_race_end)
     (>= a6_12_t1 (+ a6_11_after_rounds 5))
     (<= a6_12_t1 (+ a6_11_after_rounds 5))
     (>= a6_14_till (+ a6_12_t1 1))
     (>= a6_15_t2 (+ a6_12_t1 20))
     (<= a6_15_t2 (+ a6_12_t1 20))
     (<= a6_16_stop a6_15_t2)
     (<= a6_16_stop a6_13_race_end)
     (or (= a6_16_stop a6_15_t2) (= a6_16_stop a6_13_race_end))
     (= a6_13_race_end a6_14_till)
     (>= a6_15_t2 a6_13_race_end)
     (>= a6_17_t4 (+ a6_13_race_end 10))
     (<= a6_17_t4 (+ a6_13_race_end 10))
     (>= a6_18_t5 (+ a6_17_t4 5))
     (<= a6_18_t5 (+ a6_17_t4 5))
     (>= a6_19_t6 (+ a6_18_t5 5))
     (<= a6_19_t6 (+ a6_18_t5 5))))

; alternative 7 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a7_1_round, a7_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a7_2_t1, a7_4_till) (active until a7_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a7_2_t1, a7_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a7_3_race_end, a7_8_till), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a7_3_race_end, a7_9_t3) (active until a7_10_stop), window 20..20, claims base.steer+base.throttle
;   #6 t4 (line 107, branch p1.body): [a7_7_race_end, a7_11_t4), window 10..10, claims base.steer+base.throttle
;   #7 t5 (line 112, branch p1.body): [a7_11_t4, a7_12_t5), window 5..5, claims base.steer+base.throttle
;   #8 t1 (line 91, branch p1.body): [a7_13_after_rounds, a7_14_t1), window 5..5, claims base.steer+base.throttle
;   #9 till (line 127, branch p1.body > p4.0): [a7_14_t1, a7_16_till), window 1..
;   #10 t2 (line 96, branch p1.body > p4.1): [a7_14_t1, a7_17_t2) (active until a7_18_stop), window 20..20, claims base.steer+base.throttle
;   #11 t4 (line 107, branch p1.body): [a7_15_race_end, a7_19_t4), window 10..10, claims base.steer+base.throttle
;   #12 t5 (line 112, branch p1.body): [a7_19_t4, a7_20_t5), window 5..5, claims base.steer+base.throttle
;   #13 t6 (line 118, branch p1.body): [a7_20_t5, a7_21_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a7_21_t6
(define-fun alt_7 () Bool
 (and (<= 0 a7_1_round)
     (>= a7_2_t1 (+ a7_1_round 5))
     (<= a7_2_t1 (+ a7_1_round 5))
     (>= a7_4_till (+ a7_2_t1 1))
     (<= a7_5_stop a7_4_till)
     (<= a7_5_stop a7_3_race_end)
     (or (= a7_5_stop a7_4_till) (= a7_5_stop a7_3_race_end))
     (>= a7_6_t2 (+ a7_2_t1 20))
     (<= a7_6_t2 (+ a7_2_t1 20))
     (= a7_3_race_end a7_6_t2)
     (> a7_4_till a7_3_race_end)
     (>= a7_8_till (+ a7_3_race_end 1))
     (>= a7_9_t3 (+ a7_3_race_end 20))
     (<= a7_9_t3 (+ a7_3_race_end 20))
     (<= a7_10_stop a7_9_t3)
     (<= a7_10_stop a7_7_race_end)
     (or (= a7_10_stop a7_9_t3) (= a7_10_stop a7_7_race_end))
     (= a7_7_race_end a7_8_till)
     (>= a7_9_t3 a7_7_race_end)
     (>= a7_11_t4 (+ a7_7_race_end 10))
     (<= a7_11_t4 (+ a7_7_race_end 10))
     (>= a7_12_t5 (+ a7_11_t4 5))
     (<= a7_12_t5 (+ a7_11_t4 5))
     (>= a7_13_after_rounds a7_12_t5)
     (>= a7_14_t1 (+ a7_13_after_rounds 5))
     (<= a7_14_t1 (+ a7_13_after_rounds 5))
     (>= a7_16_till (+ a7_14_t1 1))
     (>= a7_17_t2 (+ a7_14_t1 20))
     (<= a7_17_t2 (+ a7_14_t1 20))
     (<= a7_18_stop a7_17_t2)
     (<= a7_18_stop a7_15_race_end)
     (or (= a7_18_stop a7_17_t2) (= a7_18_stop a7_15_race_end))
     (= a7_15_race_end a7_16_till)
     (>= a7_17_t2 a7_15_race_end)
     (>= a7_19_t4 (+ a7_15_race_end 10))
     (<= a7_19_t4 (+ a7_15_race_end 10))
     (>= a7_20_t5 (+ a7_19_t4 5))
     (<= a7_20_t5 (+ a7_19_t4 5))
     (>= a7_21_t6 (+ a7_20_t5 5))
     (<= a7_21_t6 (+ a7_20_t5 5))))

; alternative 8 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a8_1_round, a8_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a8_2_t1, a8_4_till) (active until a8_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a8_2_t1, a8_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a8_3_race_end, a8_8_till) (active until a8_9_stop), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a8_3_race_end, a8_10_t3), window 1..20, claims base.steer+base.throttle
;   #6 t1 (line 91, branch p1.body): [a8_11_after_rounds, a8_12_t1), window 5..5, claims base.steer+base.throttle
;   #7 till (line 127, branch p1.body > p4.0): [a8_12_t1, a8_14_till), window 1..
;   #8 t2 (line 96, branch p1.body > p4.1): [a8_12_t1, a8_15_t2) (active until a8_16_stop), window 20..20, claims base.steer+base.throttle
;   #9 t4 (line 107, branch p1.body): [a8_13_race_end, a8_17_t4), window 10..10, claims base.steer+base.throttle
;   #10 t5 (line 112, branch p1.body): [a8_17_t4, a8_18_t5), window 5..5, claims base.steer+base.throttle
;   #11 t6 (line 118, branch p1.body): [a8_18_t5, a8_19_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a8_19_t6
(define-fun alt_8 () Bool
 (and (<= 0 a8_1_round)
     (>= a8_2_t1 (+ a8_1_round 5))
     (<= a8_2_t1 (+ a8_1_round 5))
     (>= a8_4_till (+ a8_2_t1 1))
     (<= a8_5_stop a8_4_till)
     (<= a8_5_stop a8_3_race_end)
     (or (= a8_5_stop a8_4_till) (= a8_5_stop a8_3_race_end))
     (>= a8_6_t2 (+ a8_2_t1 20))
     (<= a8_6_t2 (+ a8_2_t1 20))
     (= a8_3_race_end a8_6_t2)
     (> a8_4_till a8_3_race_end)
     (>= a8_8_till (+ a8_3_race_end 1))
     (<= a8_9_stop a8_8_till)
     (<= a8_9_stop a8_7_race_end)
     (or (= a8_9_stop a8_8_till) (= a8_9_stop a8_7_race_end))
     (>= a8_10_t3 (+ a8_3_race_end 1))
     (<= a8_10_t3 (+ a8_3_race_end 20))
     (= a8_7_race_end a8_10_t3)
     (> a8_8_till a8_7_race_end)
     (>= a8_11_after_rounds a8_7_race_end)
     (>= a8_12_t1 (+ a8_11_after_rounds 5))
     (<= a8_12_t1 (+ a8_11_after_rounds 5))
     (>= a8_14_till (+ a8_12_t1 1))
     (>= a8_15_t2 (+ a8_12_t1 20))
     (<= a8_15_t2 (+ a8_12_t1 20))
     (<= a8_16_stop a8_15_t2)
     (<= a8_16_stop a8_13_race_end)
     (or (= a8_16_stop a8_15_t2) (= a8_16_stop a8_13_race_end))
     (= a8_13_race_end a8_14_till)
     (>= a8_15_t2 a8_13_race_end)
     (>= a8_17_t4 (+ a8_13_race_end 10))
     (<= a8_17_t4 (+ a8_13_race_end 10))
     (>= a8_18_t5 (+ a8_17_t4 5))
     (<= a8_18_t5 (+ a8_17_t4 5))
     (>= a8_19_t6 (+ a8_18_t5 5))
     (<= a8_19_t6 (+ a8_18_t5 5))))

; alternative 9 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a9_1_round, a9_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a9_2_t1, a9_4_till), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a9_2_t1, a9_5_t2) (active until a9_6_stop), window 20..20, claims base.steer+base.throttle
;   #4 t4 (line 107, branch p1.body): [a9_3_race_end, a9_7_t4), window 10..10, claims base.steer+base.throttle
;   #5 t5 (line 112, branch p1.body): [a9_7_t4, a9_8_t5), window 5..5, claims base.steer+base.throttle
;   #6 t1 (line 91, branch p1.body): [a9_9_after_rounds, a9_10_t1), window 5..5, claims base.steer+base.throttle
;   #7 till (line 127, branch p1.body > p3.0): [a9_10_t1, a9_12_till) (active until a9_13_stop), window 1..
;   #8 t2 (line 96, branch p1.body > p3.1): [a9_10_t1, a9_14_t2), window 20..20, claims base.steer+base.throttle
;   #9 till (line 130, branch p1.body > p4.0): [a9_11_race_end, a9_16_till), window 1..
;   #10 t3 (line 102, branch p1.body > p4.1): [a9_11_race_end, a9_17_t3) (active until a9_18_stop), window 1..20, claims base.steer+base.throttle
;   #11 t4 (line 107, branch p1.body): [a9_15_race_end, a9_19_t4), window 10..10, claims base.steer+base.throttle
;   #12 t5 (line 112, branch p1.body): [a9_19_t4, a9_20_t5), window 5..5, claims base.steer+base.throttle
;   #13 t6 (line 118, branch p1.body): [a9_20_t5, a9_21_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a9_21_t6
(define-fun alt_9 () Bool
 (and (<= 0 a9_1_round)
     (>= a9_2_t1 (+ a9_1_round 5))
     (<= a9_2_t1 (+ a9_1_round 5))
     (>= a9_4_till (+ a9_2_t1 1))
     (>= a9_5_t2 (+ a9_2_t1 20))
     (<= a9_5_t2 (+ a9_2_t1 20))
     (<= a9_6_stop a9_5_t2)
     (<= a9_6_stop a9_3_race_end)
     (or (= a9_6_stop a9_5_t2) (= a9_6_stop a9_3_race_end))
     (= a9_3_race_end a9_4_till)
     (>= a9_5_t2 a9_3_race_end)
     (>= a9_7_t4 (+ a9_3_race_end 10))
     (<= a9_7_t4 (+ a9_3_race_end 10))
     (>= a9_8_t5 (+ a9_7_t4 5))
     (<= a9_8_t5 (+ a9_7_t4 5))
     (>= a9_9_after_rounds a9_8_t5)
     (>= a9_10_t1 (+ a9_9_after_rounds 5))
     (<= a9_10_t1 (+ a9_9_after_rounds 5))
     (>= a9_12_till (+ a9_10_t1 1))
     (<= a9_13_stop a9_12_till)
     (<= a9_13_stop a9_11_race_end)
     (or (= a9_13_stop a9_12_till) (= a9_13_stop a9_11_race_end))
     (>= a9_14_t2 (+ a9_10_t1 20))
     (<= a9_14_t2 (+ a9_10_t1 20))
     (= a9_11_race_end a9_14_t2)
     (> a9_12_till a9_11_race_end)
     (>= a9_16_till (+ a9_11_race_end 1))
     (>= a9_17_t3 (+ a9_11_race_end 1))
     (<= a9_17_t3 (+ a9_11_race_end 20))
     (<= a9_18_stop a9_17_t3)
     (<= a9_18_stop a9_15_race_end)
     (or (= a9_18_stop a9_17_t3) (= a9_18_stop a9_15_race_end))
     (= a9_15_race_end a9_16_till)
     (>= a9_17_t3 a9_15_race_end)
     (>= a9_19_t4 (+ a9_15_race_end 10))
     (<= a9_19_t4 (+ a9_15_race_end 10))
     (>= a9_20_t5 (+ a9_19_t4 5))
     (<= a9_20_t5 (+ a9_19_t4 5))
     (>= a9_21_t6 (+ a9_20_t5 5))
     (<= a9_21_t6 (+ a9_20_t5 5))))

; alternative 10 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a10_1_round, a10_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a10_2_t1, a10_4_till) (active until a10_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a10_2_t1, a10_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a10_3_race_end, a10_8_till), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a10_3_race_end, a10_9_t3) (active until a10_10_stop), window 1..20, claims base.steer+base.throttle
;   #6 t4 (line 107, branch p1.body): [a10_7_race_end, a10_11_t4), window 10..10, claims base.steer+base.throttle
;   #7 t5 (line 112, branch p1.body): [a10_11_t4, a10_12_t5), window 5..5, claims base.steer+base.throttle
;   #8 t1 (line 91, branch p1.body): [a10_13_after_rounds, a10_14_t1), window 5..5, claims base.steer+base.throttle
;   #9 till (line 127, branch p1.body > p4.0): [a10_14_t1, a10_16_till) (active until a10_17_stop), window 1..
;   #10 t2 (line 96, branch p1.body > p4.1): [a10_14_t1, a10_18_t2), window 20..20, claims base.steer+base.throttle
;   #11 till (line 130, branch p1.body > p5.0): [a10_15_race_end, a10_20_till), window 1..
;   #12 t3 (line 102, branch p1.body > p5.1): [a10_15_race_end, a10_21_t3) (active until a10_22_stop), window 1..20, claims base.steer+base.throttle
;   #13 t4 (line 107, branch p1.body): [a10_19_race_end, a10_23_t4), window 10..10, claims base.steer+base.throttle
;   #14 t5 (line 112, branch p1.body): [a10_23_t4, a10_24_t5), window 5..5, claims base.steer+base.throttle
;   #15 t6 (line 118, branch p1.body): [a10_24_t5, a10_25_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a10_25_t6
(define-fun alt_10 () Bool
 (and (<= 0 a10_1_round)
     (>= a10_2_t1 (+ a10_1_round 5))
     (<= a10_2_t1 (+ a10_1_round 5))
     (>= a10_4_till (+ a10_2_t1 1))
     (<= a10_5_stop a10_4_till)
     (<= a10_5_stop a10_3_race_end)
     (or (= a10_5_stop a10_4_till) (= a10_5_stop a10_3_race_end))
     (>= a10_6_t2 (+ a10_2_t1 20))
     (<= a10_6_t2 (+ a10_2_t1 20))
     (= a10_3_race_end a10_6_t2)
     (> a10_4_till a10_3_race_end)
     (>= a10_8_till (+ a10_3_race_end 1))
     (>= a10_9_t3 (+ a10_3_race_end 1))
     (<= a10_9_t3 (+ a10_3_race_end 20))
     (<= a10_10_stop a10_9_t3)
     (<= a10_10_stop a10_7_race_end)
     (or (= a10_10_stop a10_9_t3) (= a10_10_stop a10_7_race_end))
     (= a10_7_race_end a10_8_till)
     (>= a10_9_t3 a10_7_race_end)
     (>= a10_11_t4 (+ a10_7_race_end 10))
     (<= a10_11_t4 (+ a10_7_race_end 10))
     (>= a10_12_t5 (+ a10_11_t4 5))
     (<= a10_12_t5 (+ a10_11_t4 5))
     (>= a10_13_after_rounds a10_12_t5)
     (>= a10_14_t1 (+ a10_13_after_rounds 5))
     (<= a10_14_t1 (+ a10_13_after_rounds 5))
     (>= a10_16_till (+ a10_14_t1 1))
     (<= a10_17_stop a10_16_till)
     (<= a10_17_stop a10_15_race_end)
     (or (= a10_17_stop a10_16_till) (= a10_17_stop a10_15_race_end))
     (>= a10_18_t2 (+ a10_14_t1 20))
     (<= a10_18_t2 (+ a10_14_t1 20))
     (= a10_15_race_end a10_18_t2)
     (> a10_16_till a10_15_race_end)
     (>= a10_20_till (+ a10_15_race_end 1))
     (>= a10_21_t3 (+ a10_15_race_end 1))
     (<= a10_21_t3 (+ a10_15_race_end 20))
     (<= a10_22_stop a10_21_t3)
     (<= a10_22_stop a10_19_race_end)
     (or (= a10_22_stop a10_21_t3) (= a10_22_stop a10_19_race_end))
     (= a10_19_race_end a10_20_till)
     (>= a10_21_t3 a10_19_race_end)
     (>= a10_23_t4 (+ a10_19_race_end 10))
     (<= a10_23_t4 (+ a10_19_race_end 10))
     (>= a10_24_t5 (+ a10_23_t4 5))
     (<= a10_24_t5 (+ a10_23_t4 5))
     (>= a10_25_t6 (+ a10_24_t5 5))
     (<= a10_25_t6 (+ a10_24_t5 5))))

; alternative 11 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a11_1_round, a11_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a11_2_t1, a11_4_till) (active until a11_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a11_2_t1, a11_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a11_3_race_end, a11_8_till) (active until a11_9_stop), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a11_3_race_end, a11_10_t3), window 20..20, claims base.steer+base.throttle
;   #6 t1 (line 91, branch p1.body): [a11_11_after_rounds, a11_12_t1), window 5..5, claims base.steer+base.throttle
;   #7 till (line 127, branch p1.body > p4.0): [a11_12_t1, a11_14_till) (active until a11_15_stop), window 1..
;   #8 t2 (line 96, branch p1.body > p4.1): [a11_12_t1, a11_16_t2), window 20..20, claims base.steer+base.throttle
;   #9 till (line 130, branch p1.body > p5.0): [a11_13_race_end, a11_18_till), window 1..
;   #10 t3 (line 102, branch p1.body > p5.1): [a11_13_race_end, a11_19_t3) (active until a11_20_stop), window 1..20, claims base.steer+base.throttle
;   #11 t4 (line 107, branch p1.body): [a11_17_race_end, a11_21_t4), window 10..10, claims base.steer+base.throttle
;   #12 t5 (line 112, branch p1.body): [a11_21_t4, a11_22_t5), window 5..5, claims base.steer+base.throttle
;   #13 t6 (line 118, branch p1.body): [a11_22_t5, a11_23_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a11_23_t6
(define-fun alt_11 () Bool
 (and (<= 0 a11_1_round)
     (>= a11_2_t1 (+ a11_1_round 5))
     (<= a11_2_t1 (+ a11_1_round 5))
     (>= a11_4_till (+ a11_2_t1 1))
     (<= a11_5_stop a11_4_till)
     (<= a11_5_stop a11_3_race_end)
     (or (= a11_5_stop a11_4_till) (= a11_5_stop a11_3_race_end))
     (>= a11_6_t2 (+ a11_2_t1 20))
     (<= a11_6_t2 (+ a11_2_t1 20))
     (= a11_3_race_end a11_6_t2)
     (> a11_4_till a11_3_race_end)
     (>= a11_8_till (+ a11_3_race_end 1))
     (<= a11_9_stop a11_8_till)
     (<= a11_9_stop a11_7_race_end)
     (or (= a11_9_stop a11_8_till) (= a11_9_stop a11_7_race_end))
     (>= a11_10_t3 (+ a11_3_race_end 20))
     (<= a11_10_t3 (+ a11_3_race_end 20))
     (= a11_7_race_end a11_10_t3)
     (> a11_8_till a11_7_race_end)
     (>= a11_11_after_rounds a11_7_race_end)
     (>= a11_12_t1 (+ a11_11_after_rounds 5))
     (<= a11_12_t1 (+ a11_11_after_rounds 5))
     (>= a11_14_till (+ a11_12_t1 1))
     (<= a11_15_stop a11_14_till)
     (<= a11_15_stop a11_13_race_end)
     (or (= a11_15_stop a11_14_till) (= a11_15_stop a11_13_race_end))
     (>= a11_16_t2 (+ a11_12_t1 20))
     (<= a11_16_t2 (+ a11_12_t1 20))
     (= a11_13_race_end a11_16_t2)
     (> a11_14_till a11_13_race_end)
     (>= a11_18_till (+ a11_13_race_end 1))
     (>= a11_19_t3 (+ a11_13_race_end 1))
     (<= a11_19_t3 (+ a11_13_race_end 20))
     (<= a11_20_stop a11_19_t3)
     (<= a11_20_stop a11_17_race_end)
     (or (= a11_20_stop a11_19_t3) (= a11_20_stop a11_17_race_end))
     (= a11_17_race_end a11_18_till)
     (>= a11_19_t3 a11_17_race_end)
     (>= a11_21_t4 (+ a11_17_race_end 10))
     (<= a11_21_t4 (+ a11_17_race_end 10))
     (>= a11_22_t5 (+ a11_21_t4 5))
     (<= a11_22_t5 (+ a11_21_t4 5))
     (>= a11_23_t6 (+ a11_22_t5 5))
     (<= a11_23_t6 (+ a11_22_t5 5))))

; alternative 12 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a12_1_round, a12_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a12_2_t1, a12_4_till) (active until a12_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a12_2_t1, a12_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a12_3_race_end, a12_8_till), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a12_3_race_end, a12_9_t3) (active until a12_10_stop), window 20..20, claims base.steer+base.throttle
;   #6 t4 (line 107, branch p1.body): [a12_7_race_end, a12_11_t4), window 10..10, claims base.steer+base.throttle
;   #7 t5 (line 112, branch p1.body): [a12_11_t4, a12_12_t5), window 5..5, claims base.steer+base.throttle
;   #8 t1 (line 91, branch p1.body): [a12_13_after_rounds, a12_14_t1), window 5..5, claims base.steer+base.throttle
;   #9 till (line 127, branch p1.body > p4.0): [a12_14_t1, a12_16_till) (active until a12_17_stop), window 1..
;   #10 t2 (line 96, branch p1.body > p4.1): [a12_14_t1, a12_18_t2), window 20..20, claims base.steer+base.throttle
;   #11 till (line 130, branch p1.body > p5.0): [a12_15_race_end, a12_20_till), window 1..
;   #12 t3 (line 102, branch p1.body > p5.1): [a12_15_race_end, a12_21_t3) (active until a12_22_stop), window 1..20, claims base.steer+base.throttle
;   #13 t4 (line 107, branch p1.body): [a12_19_race_end, a12_23_t4), window 10..10, claims base.steer+base.throttle
;   #14 t5 (line 112, branch p1.body): [a12_23_t4, a12_24_t5), window 5..5, claims base.steer+base.throttle
;   #15 t6 (line 118, branch p1.body): [a12_24_t5, a12_25_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a12_25_t6
(define-fun alt_12 () Bool
 (and (<= 0 a12_1_round)
     (>= a12_2_t1 (+ a12_1_round 5))
     (<= a12_2_t1 (+ a12_1_round 5))
     (>= a12_4_till (+ a12_2_t1 1))
     (<= a12_5_stop a12_4_till)
     (<= a12_5_stop a12_3_race_end)
     (or (= a12_5_stop a12_4_till) (= a12_5_stop a12_3_race_end))
     (>= a12_6_t2 (+ a12_2_t1 20))
     (<= a12_6_t2 (+ a12_2_t1 20))
     (= a12_3_race_end a12_6_t2)
     (> a12_4_till a12_3_race_end)
     (>= a12_8_till (+ a12_3_race_end 1))
     (>= a12_9_t3 (+ a12_3_race_end 20))
     (<= a12_9_t3 (+ a12_3_race_end 20))
     (<= a12_10_stop a12_9_t3)
     (<= a12_10_stop a12_7_race_end)
     (or (= a12_10_stop a12_9_t3) (= a12_10_stop a12_7_race_end))
     (= a12_7_race_end a12_8_till)
     (>= a12_9_t3 a12_7_race_end)
     (>= a12_11_t4 (+ a12_7_race_end 10))
     (<= a12_11_t4 (+ a12_7_race_end 10))
     (>= a12_12_t5 (+ a12_11_t4 5))
     (<= a12_12_t5 (+ a12_11_t4 5))
     (>= a12_13_after_rounds a12_12_t5)
     (>= a12_14_t1 (+ a12_13_after_rounds 5))
     (<= a12_14_t1 (+ a12_13_after_rounds 5))
     (>= a12_16_till (+ a12_14_t1 1))
     (<= a12_17_stop a12_16_till)
     (<= a12_17_stop a12_15_race_end)
     (or (= a12_17_stop a12_16_till) (= a12_17_stop a12_15_race_end))
     (>= a12_18_t2 (+ a12_14_t1 20))
     (<= a12_18_t2 (+ a12_14_t1 20))
     (= a12_15_race_end a12_18_t2)
     (> a12_16_till a12_15_race_end)
     (>= a12_20_till (+ a12_15_race_end 1))
     (>= a12_21_t3 (+ a12_15_race_end 1))
     (<= a12_21_t3 (+ a12_15_race_end 20))
     (<= a12_22_stop a12_21_t3)
     (<= a12_22_stop a12_19_race_end)
     (or (= a12_22_stop a12_21_t3) (= a12_22_stop a12_19_race_end))
     (= a12_19_race_end a12_20_till)
     (>= a12_21_t3 a12_19_race_end)
     (>= a12_23_t4 (+ a12_19_race_end 10))
     (<= a12_23_t4 (+ a12_19_race_end 10))
     (>= a12_24_t5 (+ a12_23_t4 5))
     (<= a12_24_t5 (+ a12_23_t4 5))
     (>= a12_25_t6 (+ a12_24_t5 5))
     (<= a12_25_t6 (+ a12_24_t5 5))))

; alternative 13 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a13_1_round, a13_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a13_2_t1, a13_4_till) (active until a13_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a13_2_t1, a13_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a13_3_race_end, a13_8_till) (active until a13_9_stop), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a13_3_race_end, a13_10_t3), window 1..20, claims base.steer+base.throttle
;   #6 t1 (line 91, branch p1.body): [a13_11_after_rounds, a13_12_t1), window 5..5, claims base.steer+base.throttle
;   #7 till (line 127, branch p1.body > p4.0): [a13_12_t1, a13_14_till) (active until a13_15_stop), window 1..
;   #8 t2 (line 96, branch p1.body > p4.1): [a13_12_t1, a13_16_t2), window 20..20, claims base.steer+base.throttle
;   #9 till (line 130, branch p1.body > p5.0): [a13_13_race_end, a13_18_till), window 1..
;   #10 t3 (line 102, branch p1.body > p5.1): [a13_13_race_end, a13_19_t3) (active until a13_20_stop), window 1..20, claims base.steer+base.throttle
;   #11 t4 (line 107, branch p1.body): [a13_17_race_end, a13_21_t4), window 10..10, claims base.steer+base.throttle
;   #12 t5 (line 112, branch p1.body): [a13_21_t4, a13_22_t5), window 5..5, claims base.steer+base.throttle
;   #13 t6 (line 118, branch p1.body): [a13_22_t5, a13_23_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a13_23_t6
(define-fun alt_13 () Bool
 (and (<= 0 a13_1_round)
     (>= a13_2_t1 (+ a13_1_round 5))
     (<= a13_2_t1 (+ a13_1_round 5))
     (>= a13_4_till (+ a13_2_t1 1))
     (<= a13_5_stop a13_4_till)
     (<= a13_5_stop a13_3_race_end)
     (or (= a13_5_stop a13_4_till) (= a13_5_stop a13_3_race_end))
     (>= a13_6_t2 (+ a13_2_t1 20))
     (<= a13_6_t2 (+ a13_2_t1 20))
     (= a13_3_race_end a13_6_t2)
     (> a13_4_till a13_3_race_end)
     (>= a13_8_till (+ a13_3_race_end 1))
     (<= a13_9_stop a13_8_till)
     (<= a13_9_stop a13_7_race_end)
     (or (= a13_9_stop a13_8_till) (= a13_9_stop a13_7_race_end))
     (>= a13_10_t3 (+ a13_3_race_end 1))
     (<= a13_10_t3 (+ a13_3_race_end 20))
     (= a13_7_race_end a13_10_t3)
     (> a13_8_till a13_7_race_end)
     (>= a13_11_after_rounds a13_7_race_end)
     (>= a13_12_t1 (+ a13_11_after_rounds 5))
     (<= a13_12_t1 (+ a13_11_after_rounds 5))
     (>= a13_14_till (+ a13_12_t1 1))
     (<= a13_15_stop a13_14_till)
     (<= a13_15_stop a13_13_race_end)
     (or (= a13_15_stop a13_14_till) (= a13_15_stop a13_13_race_end))
     (>= a13_16_t2 (+ a13_12_t1 20))
     (<= a13_16_t2 (+ a13_12_t1 20))
     (= a13_13_race_end a13_16_t2)
     (> a13_14_till a13_13_race_end)
     (>= a13_18_till (+ a13_13_race_end 1))
     (>= a13_19_t3 (+ a13_13_race_end 1))
     (<= a13_19_t3 (+ a13_13_race_end 20))
     (<= a13_20_stop a13_19_t3)
     (<= a13_20_stop a13_17_race_end)
     (or (= a13_20_stop a13_19_t3) (= a13_20_stop a13_17_race_end))
     (= a13_17_race_end a13_18_till)
     (>= a13_19_t3 a13_17_race_end)
     (>= a13_21_t4 (+ a13_17_race_end 10))
     (<= a13_21_t4 (+ a13_17_race_end 10))
     (>= a13_22_t5 (+ a13_21_t4 5))
     (<= a13_22_t5 (+ a13_21_t4 5))
     (>= a13_23_t6 (+ a13_22_t5 5))
     (<= a13_23_t6 (+ a13_22_t5 5))))

; alternative 14 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a14_1_round, a14_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a14_2_t1, a14_4_till), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a14_2_t1, a14_5_t2) (active until a14_6_stop), window 20..20, claims base.steer+base.throttle
;   #4 t4 (line 107, branch p1.body): [a14_3_race_end, a14_7_t4), window 10..10, claims base.steer+base.throttle
;   #5 t5 (line 112, branch p1.body): [a14_7_t4, a14_8_t5), window 5..5, claims base.steer+base.throttle
;   #6 t1 (line 91, branch p1.body): [a14_9_after_rounds, a14_10_t1), window 5..5, claims base.steer+base.throttle
;   #7 till (line 127, branch p1.body > p3.0): [a14_10_t1, a14_12_till) (active until a14_13_stop), window 1..
;   #8 t2 (line 96, branch p1.body > p3.1): [a14_10_t1, a14_14_t2), window 20..20, claims base.steer+base.throttle
;   #9 till (line 130, branch p1.body > p4.0): [a14_11_race_end, a14_16_till), window 1..
;   #10 t3 (line 102, branch p1.body > p4.1): [a14_11_race_end, a14_17_t3) (active until a14_18_stop), window 20..20, claims base.steer+base.throttle
;   #11 t4 (line 107, branch p1.body): [a14_15_race_end, a14_19_t4), window 10..10, claims base.steer+base.throttle
;   #12 t5 (line 112, branch p1.body): [a14_19_t4, a14_20_t5), window 5..5, claims base.steer+base.throttle
;   #13 t6 (line 118, branch p1.body): [a14_20_t5, a14_21_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a14_21_t6
(define-fun alt_14 () Bool
 (and (<= 0 a14_1_round)
     (>= a14_2_t1 (+ a14_1_round 5))
     (<= a14_2_t1 (+ a14_1_round 5))
     (>= a14_4_till (+ a14_2_t1 1))
     (>= a14_5_t2 (+ a14_2_t1 20))
     (<= a14_5_t2 (+ a14_2_t1 20))
     (<= a14_6_stop a14_5_t2)
     (<= a14_6_stop a14_3_race_end)
     (or (= a14_6_stop a14_5_t2) (= a14_6_stop a14_3_race_end))
     (= a14_3_race_end a14_4_till)
     (>= a14_5_t2 a14_3_race_end)
     (>= a14_7_t4 (+ a14_3_race_end 10))
     (<= a14_7_t4 (+ a14_3_race_end 10))
     (>= a14_8_t5 (+ a14_7_t4 5))
     (<= a14_8_t5 (+ a14_7_t4 5))
     (>= a14_9_after_rounds a14_8_t5)
     (>= a14_10_t1 (+ a14_9_after_rounds 5))
     (<= a14_10_t1 (+ a14_9_after_rounds 5))
     (>= a14_12_till (+ a14_10_t1 1))
     (<= a14_13_stop a14_12_till)
     (<= a14_13_stop a14_11_race_end)
     (or (= a14_13_stop a14_12_till) (= a14_13_stop a14_11_race_end))
     (>= a14_14_t2 (+ a14_10_t1 20))
     (<= a14_14_t2 (+ a14_10_t1 20))
     (= a14_11_race_end a14_14_t2)
     (> a14_12_till a14_11_race_end)
     (>= a14_16_till (+ a14_11_race_end 1))
     (>= a14_17_t3 (+ a14_11_race_end 20))
     (<= a14_17_t3 (+ a14_11_race_end 20))
     (<= a14_18_stop a14_17_t3)
     (<= a14_18_stop a14_15_race_end)
     (or (= a14_18_stop a14_17_t3) (= a14_18_stop a14_15_race_end))
     (= a14_15_race_end a14_16_till)
     (>= a14_17_t3 a14_15_race_end)
     (>= a14_19_t4 (+ a14_15_race_end 10))
     (<= a14_19_t4 (+ a14_15_race_end 10))
     (>= a14_20_t5 (+ a14_19_t4 5))
     (<= a14_20_t5 (+ a14_19_t4 5))
     (>= a14_21_t6 (+ a14_20_t5 5))
     (<= a14_21_t6 (+ a14_20_t5 5))))

; alternative 15 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a15_1_round, a15_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a15_2_t1, a15_4_till) (active until a15_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a15_2_t1, a15_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a15_3_race_end, a15_8_till), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a15_3_race_end, a15_9_t3) (active until a15_10_stop), window 1..20, claims base.steer+base.throttle
;   #6 t4 (line 107, branch p1.body): [a15_7_race_end, a15_11_t4), window 10..10, claims base.steer+base.throttle
;   #7 t5 (line 112, branch p1.body): [a15_11_t4, a15_12_t5), window 5..5, claims base.steer+base.throttle
;   #8 t1 (line 91, branch p1.body): [a15_13_after_rounds, a15_14_t1), window 5..5, claims base.steer+base.throttle
;   #9 till (line 127, branch p1.body > p4.0): [a15_14_t1, a15_16_till) (active until a15_17_stop), window 1..
;   #10 t2 (line 96, branch p1.body > p4.1): [a15_14_t1, a15_18_t2), window 20..20, claims base.steer+base.throttle
;   #11 till (line 130, branch p1.body > p5.0): [a15_15_race_end, a15_20_till), window 1..
;   #12 t3 (line 102, branch p1.body > p5.1): [a15_15_race_end, a15_21_t3) (active until a15_22_stop), window 20..20, claims base.steer+base.throttle
;   #13 t4 (line 107, branch p1.body): [a15_19_race_end, a15_23_t4), window 10..10, claims base.steer+base.throttle
;   #14 t5 (line 112, branch p1.body): [a15_23_t4, a15_24_t5), window 5..5, claims base.steer+base.throttle
;   #15 t6 (line 118, branch p1.body): [a15_24_t5, a15_25_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a15_25_t6
(define-fun alt_15 () Bool
 (and (<= 0 a15_1_round)
     (>= a15_2_t1 (+ a15_1_round 5))
     (<= a15_2_t1 (+ a15_1_round 5))
     (>= a15_4_till (+ a15_2_t1 1))
     (<= a15_5_stop a15_4_till)
     (<= a15_5_stop a15_3_race_end)
     (or (= a15_5_stop a15_4_till) (= a15_5_stop a15_3_race_end))
     (>= a15_6_t2 (+ a15_2_t1 20))
     (<= a15_6_t2 (+ a15_2_t1 20))
     (= a15_3_race_end a15_6_t2)
     (> a15_4_till a15_3_race_end)
     (>= a15_8_till (+ a15_3_race_end 1))
     (>= a15_9_t3 (+ a15_3_race_end 1))
     (<= a15_9_t3 (+ a15_3_race_end 20))
     (<= a15_10_stop a15_9_t3)
     (<= a15_10_stop a15_7_race_end)
     (or (= a15_10_stop a15_9_t3) (= a15_10_stop a15_7_race_end))
     (= a15_7_race_end a15_8_till)
     (>= a15_9_t3 a15_7_race_end)
     (>= a15_11_t4 (+ a15_7_race_end 10))
     (<= a15_11_t4 (+ a15_7_race_end 10))
     (>= a15_12_t5 (+ a15_11_t4 5))
     (<= a15_12_t5 (+ a15_11_t4 5))
     (>= a15_13_after_rounds a15_12_t5)
     (>= a15_14_t1 (+ a15_13_after_rounds 5))
     (<= a15_14_t1 (+ a15_13_after_rounds 5))
     (>= a15_16_till (+ a15_14_t1 1))
     (<= a15_17_stop a15_16_till)
     (<= a15_17_stop a15_15_race_end)
     (or (= a15_17_stop a15_16_till) (= a15_17_stop a15_15_race_end))
     (>= a15_18_t2 (+ a15_14_t1 20))
     (<= a15_18_t2 (+ a15_14_t1 20))
     (= a15_15_race_end a15_18_t2)
     (> a15_16_till a15_15_race_end)
     (>= a15_20_till (+ a15_15_race_end 1))
     (>= a15_21_t3 (+ a15_15_race_end 20))
     (<= a15_21_t3 (+ a15_15_race_end 20))
     (<= a15_22_stop a15_21_t3)
     (<= a15_22_stop a15_19_race_end)
     (or (= a15_22_stop a15_21_t3) (= a15_22_stop a15_19_race_end))
     (= a15_19_race_end a15_20_till)
     (>= a15_21_t3 a15_19_race_end)
     (>= a15_23_t4 (+ a15_19_race_end 10))
     (<= a15_23_t4 (+ a15_19_race_end 10))
     (>= a15_24_t5 (+ a15_23_t4 5))
     (<= a15_24_t5 (+ a15_23_t4 5))
     (>= a15_25_t6 (+ a15_24_t5 5))
     (<= a15_25_t6 (+ a15_24_t5 5))))

; alternative 16 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a16_1_round, a16_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a16_2_t1, a16_4_till) (active until a16_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a16_2_t1, a16_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a16_3_race_end, a16_8_till) (active until a16_9_stop), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a16_3_race_end, a16_10_t3), window 20..20, claims base.steer+base.throttle
;   #6 t1 (line 91, branch p1.body): [a16_11_after_rounds, a16_12_t1), window 5..5, claims base.steer+base.throttle
;   #7 till (line 127, branch p1.body > p4.0): [a16_12_t1, a16_14_till) (active until a16_15_stop), window 1..
;   #8 t2 (line 96, branch p1.body > p4.1): [a16_12_t1, a16_16_t2), window 20..20, claims base.steer+base.throttle
;   #9 till (line 130, branch p1.body > p5.0): [a16_13_race_end, a16_18_till), window 1..
;   #10 t3 (line 102, branch p1.body > p5.1): [a16_13_race_end, a16_19_t3) (active until a16_20_stop), window 20..20, claims base.steer+base.throttle
;   #11 t4 (line 107, branch p1.body): [a16_17_race_end, a16_21_t4), window 10..10, claims base.steer+base.throttle
;   #12 t5 (line 112, branch p1.body): [a16_21_t4, a16_22_t5), window 5..5, claims base.steer+base.throttle
;   #13 t6 (line 118, branch p1.body): [a16_22_t5, a16_23_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a16_23_t6
(define-fun alt_16 () Bool
 (and (<= 0 a16_1_round)
     (>= a16_2_t1 (+ a16_1_round 5))
     (<= a16_2_t1 (+ a16_1_round 5))
     (>= a16_4_till (+ a16_2_t1 1))
     (<= a16_5_stop a16_4_till)
     (<= a16_5_stop a16_3_race_end)
     (or (= a16_5_stop a16_4_till) (= a16_5_stop a16_3_race_end))
     (>= a16_6_t2 (+ a16_2_t1 20))
     (<= a16_6_t2 (+ a16_2_t1 20))
     (= a16_3_race_end a16_6_t2)
     (> a16_4_till a16_3_race_end)
     (>= a16_8_till (+ a16_3_race_end 1))
     (<= a16_9_stop a16_8_till)
     (<= a16_9_stop a16_7_race_end)
     (or (= a16_9_stop a16_8_till) (= a16_9_stop a16_7_race_end))
     (>= a16_10_t3 (+ a16_3_race_end 20))
     (<= a16_10_t3 (+ a16_3_race_end 20))
     (= a16_7_race_end a16_10_t3)
     (> a16_8_till a16_7_race_end)
     (>= a16_11_after_rounds a16_7_race_end)
     (>= a16_12_t1 (+ a16_11_after_rounds 5))
     (<= a16_12_t1 (+ a16_11_after_rounds 5))
     (>= a16_14_till (+ a16_12_t1 1))
     (<= a16_15_stop a16_14_till)
     (<= a16_15_stop a16_13_race_end)
     (or (= a16_15_stop a16_14_till) (= a16_15_stop a16_13_race_end))
     (>= a16_16_t2 (+ a16_12_t1 20))
     (<= a16_16_t2 (+ a16_12_t1 20))
     (= a16_13_race_end a16_16_t2)
     (> a16_14_till a16_13_race_end)
     (>= a16_18_till (+ a16_13_race_end 1))
     (>= a16_19_t3 (+ a16_13_race_end 20))
     (<= a16_19_t3 (+ a16_13_race_end 20))
     (<= a16_20_stop a16_19_t3)
     (<= a16_20_stop a16_17_race_end)
     (or (= a16_20_stop a16_19_t3) (= a16_20_stop a16_17_race_end))
     (= a16_17_race_end a16_18_till)
     (>= a16_19_t3 a16_17_race_end)
     (>= a16_21_t4 (+ a16_17_race_end 10))
     (<= a16_21_t4 (+ a16_17_race_end 10))
     (>= a16_22_t5 (+ a16_21_t4 5))
     (<= a16_22_t5 (+ a16_21_t4 5))
     (>= a16_23_t6 (+ a16_22_t5 5))
     (<= a16_23_t6 (+ a16_22_t5 5))))

; alternative 17 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a17_1_round, a17_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a17_2_t1, a17_4_till) (active until a17_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a17_2_t1, a17_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a17_3_race_end, a17_8_till), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a17_3_race_end, a17_9_t3) (active until a17_10_stop), window 20..20, claims base.steer+base.throttle
;   #6 t4 (line 107, branch p1.body): [a17_7_race_end, a17_11_t4), window 10..10, claims base.steer+base.throttle
;   #7 t5 (line 112, branch p1.body): [a17_11_t4, a17_12_t5), window 5..5, claims base.steer+base.throttle
;   #8 t1 (line 91, branch p1.body): [a17_13_after_rounds, a17_14_t1), window 5..5, claims base.steer+base.throttle
;   #9 till (line 127, branch p1.body > p4.0): [a17_14_t1, a17_16_till) (active until a17_17_stop), window 1..
;   #10 t2 (line 96, branch p1.body > p4.1): [a17_14_t1, a17_18_t2), window 20..20, claims base.steer+base.throttle
;   #11 till (line 130, branch p1.body > p5.0): [a17_15_race_end, a17_20_till), window 1..
;   #12 t3 (line 102, branch p1.body > p5.1): [a17_15_race_end, a17_21_t3) (active until a17_22_stop), window 20..20, claims base.steer+base.throttle
;   #13 t4 (line 107, branch p1.body): [a17_19_race_end, a17_23_t4), window 10..10, claims base.steer+base.throttle
;   #14 t5 (line 112, branch p1.body): [a17_23_t4, a17_24_t5), window 5..5, claims base.steer+base.throttle
;   #15 t6 (line 118, branch p1.body): [a17_24_t5, a17_25_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a17_25_t6
(define-fun alt_17 () Bool
 (and (<= 0 a17_1_round)
     (>= a17_2_t1 (+ a17_1_round 5))
     (<= a17_2_t1 (+ a17_1_round 5))
     (>= a17_4_till (+ a17_2_t1 1))
     (<= a17_5_stop a17_4_till)
     (<= a17_5_stop a17_3_race_end)
     (or (= a17_5_stop a17_4_till) (= a17_5_stop a17_3_race_end))
     (>= a17_6_t2 (+ a17_2_t1 20))
     (<= a17_6_t2 (+ a17_2_t1 20))
     (= a17_3_race_end a17_6_t2)
     (> a17_4_till a17_3_race_end)
     (>= a17_8_till (+ a17_3_race_end 1))
     (>= a17_9_t3 (+ a17_3_race_end 20))
     (<= a17_9_t3 (+ a17_3_race_end 20))
     (<= a17_10_stop a17_9_t3)
     (<= a17_10_stop a17_7_race_end)
     (or (= a17_10_stop a17_9_t3) (= a17_10_stop a17_7_race_end))
     (= a17_7_race_end a17_8_till)
     (>= a17_9_t3 a17_7_race_end)
     (>= a17_11_t4 (+ a17_7_race_end 10))
     (<= a17_11_t4 (+ a17_7_race_end 10))
     (>= a17_12_t5 (+ a17_11_t4 5))
     (<= a17_12_t5 (+ a17_11_t4 5))
     (>= a17_13_after_rounds a17_12_t5)
     (>= a17_14_t1 (+ a17_13_after_rounds 5))
     (<= a17_14_t1 (+ a17_13_after_rounds 5))
     (>= a17_16_till (+ a17_14_t1 1))
     (<= a17_17_stop a17_16_till)
     (<= a17_17_stop a17_15_race_end)
     (or (= a17_17_stop a17_16_till) (= a17_17_stop a17_15_race_end))
     (>= a17_18_t2 (+ a17_14_t1 20))
     (<= a17_18_t2 (+ a17_14_t1 20))
     (= a17_15_race_end a17_18_t2)
     (> a17_16_till a17_15_race_end)
     (>= a17_20_till (+ a17_15_race_end 1))
     (>= a17_21_t3 (+ a17_15_race_end 20))
     (<= a17_21_t3 (+ a17_15_race_end 20))
     (<= a17_22_stop a17_21_t3)
     (<= a17_22_stop a17_19_race_end)
     (or (= a17_22_stop a17_21_t3) (= a17_22_stop a17_19_race_end))
     (= a17_19_race_end a17_20_till)
     (>= a17_21_t3 a17_19_race_end)
     (>= a17_23_t4 (+ a17_19_race_end 10))
     (<= a17_23_t4 (+ a17_19_race_end 10))
     (>= a17_24_t5 (+ a17_23_t4 5))
     (<= a17_24_t5 (+ a17_23_t4 5))
     (>= a17_25_t6 (+ a17_24_t5 5))
     (<= a17_25_t6 (+ a17_24_t5 5))))

; alternative 18 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a18_1_round, a18_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a18_2_t1, a18_4_till) (active until a18_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a18_2_t1, a18_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a18_3_race_end, a18_8_till) (active until a18_9_stop), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a18_3_race_end, a18_10_t3), window 1..20, claims base.steer+base.throttle
;   #6 t1 (line 91, branch p1.body): [a18_11_after_rounds, a18_12_t1), window 5..5, claims base.steer+base.throttle
;   #7 till (line 127, branch p1.body > p4.0): [a18_12_t1, a18_14_till) (active until a18_15_stop), window 1..
;   #8 t2 (line 96, branch p1.body > p4.1): [a18_12_t1, a18_16_t2), window 20..20, claims base.steer+base.throttle
;   #9 till (line 130, branch p1.body > p5.0): [a18_13_race_end, a18_18_till), window 1..
;   #10 t3 (line 102, branch p1.body > p5.1): [a18_13_race_end, a18_19_t3) (active until a18_20_stop), window 20..20, claims base.steer+base.throttle
;   #11 t4 (line 107, branch p1.body): [a18_17_race_end, a18_21_t4), window 10..10, claims base.steer+base.throttle
;   #12 t5 (line 112, branch p1.body): [a18_21_t4, a18_22_t5), window 5..5, claims base.steer+base.throttle
;   #13 t6 (line 118, branch p1.body): [a18_22_t5, a18_23_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a18_23_t6
(define-fun alt_18 () Bool
 (and (<= 0 a18_1_round)
     (>= a18_2_t1 (+ a18_1_round 5))
     (<= a18_2_t1 (+ a18_1_round 5))
     (>= a18_4_till (+ a18_2_t1 1))
     (<= a18_5_stop a18_4_till)
     (<= a18_5_stop a18_3_race_end)
     (or (= a18_5_stop a18_4_till) (= a18_5_stop a18_3_race_end))
     (>= a18_6_t2 (+ a18_2_t1 20))
     (<= a18_6_t2 (+ a18_2_t1 20))
     (= a18_3_race_end a18_6_t2)
     (> a18_4_till a18_3_race_end)
     (>= a18_8_till (+ a18_3_race_end 1))
     (<= a18_9_stop a18_8_till)
     (<= a18_9_stop a18_7_race_end)
     (or (= a18_9_stop a18_8_till) (= a18_9_stop a18_7_race_end))
     (>= a18_10_t3 (+ a18_3_race_end 1))
     (<= a18_10_t3 (+ a18_3_race_end 20))
     (= a18_7_race_end a18_10_t3)
     (> a18_8_till a18_7_race_end)
     (>= a18_11_after_rounds a18_7_race_end)
     (>= a18_12_t1 (+ a18_11_after_rounds 5))
     (<= a18_12_t1 (+ a18_11_after_rounds 5))
     (>= a18_14_till (+ a18_12_t1 1))
     (<= a18_15_stop a18_14_till)
     (<= a18_15_stop a18_13_race_end)
     (or (= a18_15_stop a18_14_till) (= a18_15_stop a18_13_race_end))
     (>= a18_16_t2 (+ a18_12_t1 20))
     (<= a18_16_t2 (+ a18_12_t1 20))
     (= a18_13_race_end a18_16_t2)
     (> a18_14_till a18_13_race_end)
     (>= a18_18_till (+ a18_13_race_end 1))
     (>= a18_19_t3 (+ a18_13_race_end 20))
     (<= a18_19_t3 (+ a18_13_race_end 20))
     (<= a18_20_stop a18_19_t3)
     (<= a18_20_stop a18_17_race_end)
     (or (= a18_20_stop a18_19_t3) (= a18_20_stop a18_17_race_end))
     (= a18_17_race_end a18_18_till)
     (>= a18_19_t3 a18_17_race_end)
     (>= a18_21_t4 (+ a18_17_race_end 10))
     (<= a18_21_t4 (+ a18_17_race_end 10))
     (>= a18_22_t5 (+ a18_21_t4 5))
     (<= a18_22_t5 (+ a18_21_t4 5))
     (>= a18_23_t6 (+ a18_22_t5 5))
     (<= a18_23_t6 (+ a18_22_t5 5))))

; alternative 19 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a19_1_round, a19_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a19_2_t1, a19_4_till), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a19_2_t1, a19_5_t2) (active until a19_6_stop), window 20..20, claims base.steer+base.throttle
;   #4 t4 (line 107, branch p1.body): [a19_3_race_end, a19_7_t4), window 10..10, claims base.steer+base.throttle
;   #5 t5 (line 112, branch p1.body): [a19_7_t4, a19_8_t5), window 5..5, claims base.steer+base.throttle
;   #6 t1 (line 91, branch p1.body): [a19_9_after_rounds, a19_10_t1), window 5..5, claims base.steer+base.throttle
;   #7 till (line 127, branch p1.body > p3.0): [a19_10_t1, a19_12_till) (active until a19_13_stop), window 1..
;   #8 t2 (line 96, branch p1.body > p3.1): [a19_10_t1, a19_14_t2), window 20..20, claims base.steer+base.throttle
;   #9 till (line 130, branch p1.body > p4.0): [a19_11_race_end, a19_16_till) (active until a19_17_stop), window 1..
;   #10 t3 (line 102, branch p1.body > p4.1): [a19_11_race_end, a19_18_t3), window 1..20, claims base.steer+base.throttle
;   #11 t6 (line 118, branch p1.body): [a19_15_race_end, a19_19_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a19_19_t6
(define-fun alt_19 () Bool
 (and (<= 0 a19_1_round)
     (>= a19_2_t1 (+ a19_1_round 5))
     (<= a19_2_t1 (+ a19_1_round 5))
     (>= a19_4_till (+ a19_2_t1 1))
     (>= a19_5_t2 (+ a19_2_t1 20))
     (<= a19_5_t2 (+ a19_2_t1 20))
     (<= a19_6_stop a19_5_t2)
     (<= a19_6_stop a19_3_race_end)
     (or (= a19_6_stop a19_5_t2) (= a19_6_stop a19_3_race_end))
     (= a19_3_race_end a19_4_till)
     (>= a19_5_t2 a19_3_race_end)
     (>= a19_7_t4 (+ a19_3_race_end 10))
     (<= a19_7_t4 (+ a19_3_race_end 10))
     (>= a19_8_t5 (+ a19_7_t4 5))
     (<= a19_8_t5 (+ a19_7_t4 5))
     (>= a19_9_after_rounds a19_8_t5)
     (>= a19_10_t1 (+ a19_9_after_rounds 5))
     (<= a19_10_t1 (+ a19_9_after_rounds 5))
     (>= a19_12_till (+ a19_10_t1 1))
     (<= a19_13_stop a19_12_till)
     (<= a19_13_stop a19_11_race_end)
     (or (= a19_13_stop a19_12_till) (= a19_13_stop a19_11_race_end))
     (>= a19_14_t2 (+ a19_10_t1 20))
     (<= a19_14_t2 (+ a19_10_t1 20))
     (= a19_11_race_end a19_14_t2)
     (> a19_12_till a19_11_race_end)
     (>= a19_16_till (+ a19_11_race_end 1))
     (<= a19_17_stop a19_16_till)
     (<= a19_17_stop a19_15_race_end)
     (or (= a19_17_stop a19_16_till) (= a19_17_stop a19_15_race_end))
     (>= a19_18_t3 (+ a19_11_race_end 1))
     (<= a19_18_t3 (+ a19_11_race_end 20))
     (= a19_15_race_end a19_18_t3)
     (> a19_16_till a19_15_race_end)
     (>= a19_19_t6 (+ a19_15_race_end 5))
     (<= a19_19_t6 (+ a19_15_race_end 5))))

; alternative 20 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a20_1_round, a20_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a20_2_t1, a20_4_till) (active until a20_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a20_2_t1, a20_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a20_3_race_end, a20_8_till), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a20_3_race_end, a20_9_t3) (active until a20_10_stop), window 1..20, claims base.steer+base.throttle
;   #6 t4 (line 107, branch p1.body): [a20_7_race_end, a20_11_t4), window 10..10, claims base.steer+base.throttle
;   #7 t5 (line 112, branch p1.body): [a20_11_t4, a20_12_t5), window 5..5, claims base.steer+base.throttle
;   #8 t1 (line 91, branch p1.body): [a20_13_after_rounds, a20_14_t1), window 5..5, claims base.steer+base.throttle
;   #9 till (line 127, branch p1.body > p4.0): [a20_14_t1, a20_16_till) (active until a20_17_stop), window 1..
;   #10 t2 (line 96, branch p1.body > p4.1): [a20_14_t1, a20_18_t2), window 20..20, claims base.steer+base.throttle
;   #11 till (line 130, branch p1.body > p5.0): [a20_15_race_end, a20_20_till) (active until a20_21_stop), window 1..
;   #12 t3 (line 102, branch p1.body > p5.1): [a20_15_race_end, a20_22_t3), window 1..20, claims base.steer+base.throttle
;   #13 t6 (line 118, branch p1.body): [a20_19_race_end, a20_23_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a20_23_t6
(define-fun alt_20 () Bool
 (and (<= 0 a20_1_round)
     (>= a20_2_t1 (+ a20_1_round 5))
     (<= a20_2_t1 (+ a20_1_round 5))
     (>= a20_4_till (+ a20_2_t1 1))
     (<= a20_5_stop a20_4_till)
     (<= a20_5_stop a20_3_race_end)
     (or (= a20_5_stop a20_4_till) (= a20_5_stop a20_3_race_end))
     (>= a20_6_t2 (+ a20_2_t1 20))
     (<= a20_6_t2 (+ a20_2_t1 20))
     (= a20_3_race_end a20_6_t2)
     (> a20_4_till a20_3_race_end)
     (>= a20_8_till (+ a20_3_race_end 1))
     (>= a20_9_t3 (+ a20_3_race_end 1))
     (<= a20_9_t3 (+ a20_3_race_end 20))
     (<= a20_10_stop a20_9_t3)
     (<= a20_10_stop a20_7_race_end)
     (or (= a20_10_stop a20_9_t3) (= a20_10_stop a20_7_race_end))
     (= a20_7_race_end a20_8_till)
     (>= a20_9_t3 a20_7_race_end)
     (>= a20_11_t4 (+ a20_7_race_end 10))
     (<= a20_11_t4 (+ a20_7_race_end 10))
     (>= a20_12_t5 (+ a20_11_t4 5))
     (<= a20_12_t5 (+ a20_11_t4 5))
     (>= a20_13_after_rounds a20_12_t5)
     (>= a20_14_t1 (+ a20_13_after_rounds 5))
     (<= a20_14_t1 (+ a20_13_after_rounds 5))
     (>= a20_16_till (+ a20_14_t1 1))
     (<= a20_17_stop a20_16_till)
     (<= a20_17_stop a20_15_race_end)
     (or (= a20_17_stop a20_16_till) (= a20_17_stop a20_15_race_end))
     (>= a20_18_t2 (+ a20_14_t1 20))
     (<= a20_18_t2 (+ a20_14_t1 20))
     (= a20_15_race_end a20_18_t2)
     (> a20_16_till a20_15_race_end)
     (>= a20_20_till (+ a20_15_race_end 1))
     (<= a20_21_stop a20_20_till)
     (<= a20_21_stop a20_19_race_end)
     (or (= a20_21_stop a20_20_till) (= a20_21_stop a20_19_race_end))
     (>= a20_22_t3 (+ a20_15_race_end 1))
     (<= a20_22_t3 (+ a20_15_race_end 20))
     (= a20_19_race_end a20_22_t3)
     (> a20_20_till a20_19_race_end)
     (>= a20_23_t6 (+ a20_19_race_end 5))
     (<= a20_23_t6 (+ a20_19_race_end 5))))

; alternative 21 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a21_1_round, a21_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a21_2_t1, a21_4_till) (active until a21_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a21_2_t1, a21_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a21_3_race_end, a21_8_till) (active until a21_9_stop), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a21_3_race_end, a21_10_t3), window 20..20, claims base.steer+base.throttle
;   #6 t1 (line 91, branch p1.body): [a21_11_after_rounds, a21_12_t1), window 5..5, claims base.steer+base.throttle
;   #7 till (line 127, branch p1.body > p4.0): [a21_12_t1, a21_14_till) (active until a21_15_stop), window 1..
;   #8 t2 (line 96, branch p1.body > p4.1): [a21_12_t1, a21_16_t2), window 20..20, claims base.steer+base.throttle
;   #9 till (line 130, branch p1.body > p5.0): [a21_13_race_end, a21_18_till) (active until a21_19_stop), window 1..
;   #10 t3 (line 102, branch p1.body > p5.1): [a21_13_race_end, a21_20_t3), window 1..20, claims base.steer+base.throttle
;   #11 t6 (line 118, branch p1.body): [a21_17_race_end, a21_21_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a21_21_t6
(define-fun alt_21 () Bool
 (and (<= 0 a21_1_round)
     (>= a21_2_t1 (+ a21_1_round 5))
     (<= a21_2_t1 (+ a21_1_round 5))
     (>= a21_4_till (+ a21_2_t1 1))
     (<= a21_5_stop a21_4_till)
     (<= a21_5_stop a21_3_race_end)
     (or (= a21_5_stop a21_4_till) (= a21_5_stop a21_3_race_end))
     (>= a21_6_t2 (+ a21_2_t1 20))
     (<= a21_6_t2 (+ a21_2_t1 20))
     (= a21_3_race_end a21_6_t2)
     (> a21_4_till a21_3_race_end)
     (>= a21_8_till (+ a21_3_race_end 1))
     (<= a21_9_stop a21_8_till)
     (<= a21_9_stop a21_7_race_end)
     (or (= a21_9_stop a21_8_till) (= a21_9_stop a21_7_race_end))
     (>= a21_10_t3 (+ a21_3_race_end 20))
     (<= a21_10_t3 (+ a21_3_race_end 20))
     (= a21_7_race_end a21_10_t3)
     (> a21_8_till a21_7_race_end)
     (>= a21_11_after_rounds a21_7_race_end)
     (>= a21_12_t1 (+ a21_11_after_rounds 5))
     (<= a21_12_t1 (+ a21_11_after_rounds 5))
     (>= a21_14_till (+ a21_12_t1 1))
     (<= a21_15_stop a21_14_till)
     (<= a21_15_stop a21_13_race_end)
     (or (= a21_15_stop a21_14_till) (= a21_15_stop a21_13_race_end))
     (>= a21_16_t2 (+ a21_12_t1 20))
     (<= a21_16_t2 (+ a21_12_t1 20))
     (= a21_13_race_end a21_16_t2)
     (> a21_14_till a21_13_race_end)
     (>= a21_18_till (+ a21_13_race_end 1))
     (<= a21_19_stop a21_18_till)
     (<= a21_19_stop a21_17_race_end)
     (or (= a21_19_stop a21_18_till) (= a21_19_stop a21_17_race_end))
     (>= a21_20_t3 (+ a21_13_race_end 1))
     (<= a21_20_t3 (+ a21_13_race_end 20))
     (= a21_17_race_end a21_20_t3)
     (> a21_18_till a21_17_race_end)
     (>= a21_21_t6 (+ a21_17_race_end 5))
     (<= a21_21_t6 (+ a21_17_race_end 5))))

; alternative 22 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a22_1_round, a22_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a22_2_t1, a22_4_till) (active until a22_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a22_2_t1, a22_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a22_3_race_end, a22_8_till), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a22_3_race_end, a22_9_t3) (active until a22_10_stop), window 20..20, claims base.steer+base.throttle
;   #6 t4 (line 107, branch p1.body): [a22_7_race_end, a22_11_t4), window 10..10, claims base.steer+base.throttle
;   #7 t5 (line 112, branch p1.body): [a22_11_t4, a22_12_t5), window 5..5, claims base.steer+base.throttle
;   #8 t1 (line 91, branch p1.body): [a22_13_after_rounds, a22_14_t1), window 5..5, claims base.steer+base.throttle
;   #9 till (line 127, branch p1.body > p4.0): [a22_14_t1, a22_16_till) (active until a22_17_stop), window 1..
;   #10 t2 (line 96, branch p1.body > p4.1): [a22_14_t1, a22_18_t2), window 20..20, claims base.steer+base.throttle
;   #11 till (line 130, branch p1.body > p5.0): [a22_15_race_end, a22_20_till) (active until a22_21_stop), window 1..
;   #12 t3 (line 102, branch p1.body > p5.1): [a22_15_race_end, a22_22_t3), window 1..20, claims base.steer+base.throttle
;   #13 t6 (line 118, branch p1.body): [a22_19_race_end, a22_23_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a22_23_t6
(define-fun alt_22 () Bool
 (and (<= 0 a22_1_round)
     (>= a22_2_t1 (+ a22_1_round 5))
     (<= a22_2_t1 (+ a22_1_round 5))
     (>= a22_4_till (+ a22_2_t1 1))
     (<= a22_5_stop a22_4_till)
     (<= a22_5_stop a22_3_race_end)
     (or (= a22_5_stop a22_4_till) (= a22_5_stop a22_3_race_end))
     (>= a22_6_t2 (+ a22_2_t1 20))
     (<= a22_6_t2 (+ a22_2_t1 20))
     (= a22_3_race_end a22_6_t2)
     (> a22_4_till a22_3_race_end)
     (>= a22_8_till (+ a22_3_race_end 1))
     (>= a22_9_t3 (+ a22_3_race_end 20))
     (<= a22_9_t3 (+ a22_3_race_end 20))
     (<= a22_10_stop a22_9_t3)
     (<= a22_10_stop a22_7_race_end)
     (or (= a22_10_stop a22_9_t3) (= a22_10_stop a22_7_race_end))
     (= a22_7_race_end a22_8_till)
     (>= a22_9_t3 a22_7_race_end)
     (>= a22_11_t4 (+ a22_7_race_end 10))
     (<= a22_11_t4 (+ a22_7_race_end 10))
     (>= a22_12_t5 (+ a22_11_t4 5))
     (<= a22_12_t5 (+ a22_11_t4 5))
     (>= a22_13_after_rounds a22_12_t5)
     (>= a22_14_t1 (+ a22_13_after_rounds 5))
     (<= a22_14_t1 (+ a22_13_after_rounds 5))
     (>= a22_16_till (+ a22_14_t1 1))
     (<= a22_17_stop a22_16_till)
     (<= a22_17_stop a22_15_race_end)
     (or (= a22_17_stop a22_16_till) (= a22_17_stop a22_15_race_end))
     (>= a22_18_t2 (+ a22_14_t1 20))
     (<= a22_18_t2 (+ a22_14_t1 20))
     (= a22_15_race_end a22_18_t2)
     (> a22_16_till a22_15_race_end)
     (>= a22_20_till (+ a22_15_race_end 1))
     (<= a22_21_stop a22_20_till)
     (<= a22_21_stop a22_19_race_end)
     (or (= a22_21_stop a22_20_till) (= a22_21_stop a22_19_race_end))
     (>= a22_22_t3 (+ a22_15_race_end 1))
     (<= a22_22_t3 (+ a22_15_race_end 20))
     (= a22_19_race_end a22_22_t3)
     (> a22_20_till a22_19_race_end)
     (>= a22_23_t6 (+ a22_19_race_end 5))
     (<= a22_23_t6 (+ a22_19_race_end 5))))

; alternative 23 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a23_1_round, a23_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a23_2_t1, a23_4_till) (active until a23_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a23_2_t1, a23_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a23_3_race_end, a23_8_till) (active until a23_9_stop), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a23_3_race_end, a23_10_t3), window 1..20, claims base.steer+base.throttle
;   #6 t1 (line 91, branch p1.body): [a23_11_after_rounds, a23_12_t1), window 5..5, claims base.steer+base.throttle
;   #7 till (line 127, branch p1.body > p4.0): [a23_12_t1, a23_14_till) (active until a23_15_stop), window 1..
;   #8 t2 (line 96, branch p1.body > p4.1): [a23_12_t1, a23_16_t2), window 20..20, claims base.steer+base.throttle
;   #9 till (line 130, branch p1.body > p5.0): [a23_13_race_end, a23_18_till) (active until a23_19_stop), window 1..
;   #10 t3 (line 102, branch p1.body > p5.1): [a23_13_race_end, a23_20_t3), window 1..20, claims base.steer+base.throttle
;   #11 t6 (line 118, branch p1.body): [a23_17_race_end, a23_21_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a23_21_t6
(define-fun alt_23 () Bool
 (and (<= 0 a23_1_round)
     (>= a23_2_t1 (+ a23_1_round 5))
     (<= a23_2_t1 (+ a23_1_round 5))
     (>= a23_4_till (+ a23_2_t1 1))
     (<= a23_5_stop a23_4_till)
     (<= a23_5_stop a23_3_race_end)
     (or (= a23_5_stop a23_4_till) (= a23_5_stop a23_3_race_end))
     (>= a23_6_t2 (+ a23_2_t1 20))
     (<= a23_6_t2 (+ a23_2_t1 20))
     (= a23_3_race_end a23_6_t2)
     (> a23_4_till a23_3_race_end)
     (>= a23_8_till (+ a23_3_race_end 1))
     (<= a23_9_stop a23_8_till)
     (<= a23_9_stop a23_7_race_end)
     (or (= a23_9_stop a23_8_till) (= a23_9_stop a23_7_race_end))
     (>= a23_10_t3 (+ a23_3_race_end 1))
     (<= a23_10_t3 (+ a23_3_race_end 20))
     (= a23_7_race_end a23_10_t3)
     (> a23_8_till a23_7_race_end)
     (>= a23_11_after_rounds a23_7_race_end)
     (>= a23_12_t1 (+ a23_11_after_rounds 5))
     (<= a23_12_t1 (+ a23_11_after_rounds 5))
     (>= a23_14_till (+ a23_12_t1 1))
     (<= a23_15_stop a23_14_till)
     (<= a23_15_stop a23_13_race_end)
     (or (= a23_15_stop a23_14_till) (= a23_15_stop a23_13_race_end))
     (>= a23_16_t2 (+ a23_12_t1 20))
     (<= a23_16_t2 (+ a23_12_t1 20))
     (= a23_13_race_end a23_16_t2)
     (> a23_14_till a23_13_race_end)
     (>= a23_18_till (+ a23_13_race_end 1))
     (<= a23_19_stop a23_18_till)
     (<= a23_19_stop a23_17_race_end)
     (or (= a23_19_stop a23_18_till) (= a23_19_stop a23_17_race_end))
     (>= a23_20_t3 (+ a23_13_race_end 1))
     (<= a23_20_t3 (+ a23_13_race_end 20))
     (= a23_17_race_end a23_20_t3)
     (> a23_18_till a23_17_race_end)
     (>= a23_21_t6 (+ a23_17_race_end 5))
     (<= a23_21_t6 (+ a23_17_race_end 5))))

; alternative 24 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a24_1_iteration, a24_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a24_2_t1, a24_4_till), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a24_2_t1, a24_5_t2) (active until a24_6_stop), window 20..20, claims base.steer+base.throttle
;   #4 t4 (line 107, branch p1.body): [a24_3_race_end, a24_7_t4), window 10..10, claims base.steer+base.throttle
;   #5 t5 (line 112, branch p1.body): [a24_7_t4, a24_8_t5), window 5..5, claims base.steer+base.throttle
(define-fun alt_24 () Bool
 (and (<= 0 a24_1_iteration)
     (>= a24_2_t1 (+ a24_1_iteration 5))
     (<= a24_2_t1 (+ a24_1_iteration 5))
     (>= a24_4_till (+ a24_2_t1 1))
     (>= a24_5_t2 (+ a24_2_t1 20))
     (<= a24_5_t2 (+ a24_2_t1 20))
     (<= a24_6_stop a24_5_t2)
     (<= a24_6_stop a24_3_race_end)
     (or (= a24_6_stop a24_5_t2) (= a24_6_stop a24_3_race_end))
     (= a24_3_race_end a24_4_till)
     (>= a24_5_t2 a24_3_race_end)
     (>= a24_7_t4 (+ a24_3_race_end 10))
     (<= a24_7_t4 (+ a24_3_race_end 10))
     (>= a24_8_t5 (+ a24_7_t4 5))
     (<= a24_8_t5 (+ a24_7_t4 5))))

; alternative 25 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a25_1_iteration, a25_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a25_2_t1, a25_4_till) (active until a25_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a25_2_t1, a25_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a25_3_race_end, a25_8_till), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a25_3_race_end, a25_9_t3) (active until a25_10_stop), window 1..20, claims base.steer+base.throttle
;   #6 t4 (line 107, branch p1.body): [a25_7_race_end, a25_11_t4), window 10..10, claims base.steer+base.throttle
;   #7 t5 (line 112, branch p1.body): [a25_11_t4, a25_12_t5), window 5..5, claims base.steer+base.throttle
(define-fun alt_25 () Bool
 (and (<= 0 a25_1_iteration)
     (>= a25_2_t1 (+ a25_1_iteration 5))
     (<= a25_2_t1 (+ a25_1_iteration 5))
     (>= a25_4_till (+ a25_2_t1 1))
     (<= a25_5_stop a25_4_till)
     (<= a25_5_stop a25_3_race_end)
     (or (= a25_5_stop a25_4_till) (= a25_5_stop a25_3_race_end))
     (>= a25_6_t2 (+ a25_2_t1 20))
     (<= a25_6_t2 (+ a25_2_t1 20))
     (= a25_3_race_end a25_6_t2)
     (> a25_4_till a25_3_race_end)
     (>= a25_8_till (+ a25_3_race_end 1))
     (>= a25_9_t3 (+ a25_3_race_end 1))
     (<= a25_9_t3 (+ a25_3_race_end 20))
     (<= a25_10_stop a25_9_t3)
     (<= a25_10_stop a25_7_race_end)
     (or (= a25_10_stop a25_9_t3) (= a25_10_stop a25_7_race_end))
     (= a25_7_race_end a25_8_till)
     (>= a25_9_t3 a25_7_race_end)
     (>= a25_11_t4 (+ a25_7_race_end 10))
     (<= a25_11_t4 (+ a25_7_race_end 10))
     (>= a25_12_t5 (+ a25_11_t4 5))
     (<= a25_12_t5 (+ a25_11_t4 5))))

; alternative 26 of 29
;   #1 t1 (line 91, branch p1.body): [a26_1_iteration, a26_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a26_2_t1, a26_4_till) (active until a26_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a26_2_t1, a26_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a26_3_race_end, a26_8_till) (active until a26_9_stop), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a26_3_race_end, a26_10_t3), window 20..20, claims base.steer+base.throttle
(define-fun alt_26 () Bool
 (and (<= 0 a26_1_iteration)
     (>= a26_2_t1 (+ a26_1_iteration 5))
     (<= a26_2_t1 (+ a26_1_iteration 5))
     (>= a26_4_till (+ a26_2_t1 1))
     (<= a26_5_stop a26_4_till)
     (<= a26_5_stop a26_3_race_end)
     (or (= a26_5_stop a26_4_till) (= a26_5_stop a26_3_race_end))
     (>= a26_6_t2 (+ a26_2_t1 20))
     (<= a26_6_t2 (+ a26_2_t1 20))
     (= a26_3_race_end a26_6_t2)
     (> a26_4_till a26_3_race_end)
     (>= a26_8_till (+ a26_3_race_end 1))
     (<= a26_9_stop a26_8_till)
     (<= a26_9_stop a26_7_race_end)
     (or (= a26_9_stop a26_8_till) (= a26_9_stop a26_7_race_end))
     (>= a26_10_t3 (+ a26_3_race_end 20))
     (<= a26_10_t3 (+ a26_3_race_end 20))
     (= a26_7_race_end a26_10_t3)
     (> a26_8_till a26_7_race_end)))

; alternative 27 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a27_1_iteration, a27_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a27_2_t1, a27_4_till) (active until a27_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a27_2_t1, a27_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a27_3_race_end, a27_8_till), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a27_3_race_end, a27_9_t3) (active until a27_10_stop), window 20..20, claims base.steer+base.throttle
;   #6 t4 (line 107, branch p1.body): [a27_7_race_end, a27_11_t4), window 10..10, claims base.steer+base.throttle
;   #7 t5 (line 112, branch p1.body): [a27_11_t4, a27_12_t5), window 5..5, claims base.steer+base.throttle
(define-fun alt_27 () Bool
 (and (<= 0 a27_1_iteration)
     (>= a27_2_t1 (+ a27_1_iteration 5))
     (<= a27_2_t1 (+ a27_1_iteration 5))
     (>= a27_4_till (+ a27_2_t1 1))
     (<= a27_5_stop a27_4_till)
     (<= a27_5_stop a27_3_race_end)
     (or (= a27_5_stop a27_4_till) (= a27_5_stop a27_3_race_end))
     (>= a27_6_t2 (+ a27_2_t1 20))
     (<= a27_6_t2 (+ a27_2_t1 20))
     (= a27_3_race_end a27_6_t2)
     (> a27_4_till a27_3_race_end)
     (>= a27_8_till (+ a27_3_race_end 1))
     (>= a27_9_t3 (+ a27_3_race_end 20))
     (<= a27_9_t3 (+ a27_3_race_end 20))
     (<= a27_10_stop a27_9_t3)
     (<= a27_10_stop a27_7_race_end)
     (or (= a27_10_stop a27_9_t3) (= a27_10_stop a27_7_race_end))
     (= a27_7_race_end a27_8_till)
     (>= a27_9_t3 a27_7_race_end)
     (>= a27_11_t4 (+ a27_7_race_end 10))
     (<= a27_11_t4 (+ a27_7_race_end 10))
     (>= a27_12_t5 (+ a27_11_t4 5))
     (<= a27_12_t5 (+ a27_11_t4 5))))

; alternative 28 of 29 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a28_1_iteration, a28_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 127, branch p1.body > p2.0): [a28_2_t1, a28_4_till) (active until a28_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a28_2_t1, a28_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 till (line 130, branch p1.body > p3.0): [a28_3_race_end, a28_8_till) (active until a28_9_stop), window 1..
;   #5 t3 (line 102, branch p1.body > p3.1): [a28_3_race_end, a28_10_t3), window 1..20, claims base.steer+base.throttle
(define-fun alt_28 () Bool
 (and (<= 0 a28_1_iteration)
     (>= a28_2_t1 (+ a28_1_iteration 5))
     (<= a28_2_t1 (+ a28_1_iteration 5))
     (>= a28_4_till (+ a28_2_t1 1))
     (<= a28_5_stop a28_4_till)
     (<= a28_5_stop a28_3_race_end)
     (or (= a28_5_stop a28_4_till) (= a28_5_stop a28_3_race_end))
     (>= a28_6_t2 (+ a28_2_t1 20))
     (<= a28_6_t2 (+ a28_2_t1 20))
     (= a28_3_race_end a28_6_t2)
     (> a28_4_till a28_3_race_end)
     (>= a28_8_till (+ a28_3_race_end 1))
     (<= a28_9_stop a28_8_till)
     (<= a28_9_stop a28_7_race_end)
     (or (= a28_9_stop a28_8_till) (= a28_9_stop a28_7_race_end))
     (>= a28_10_t3 (+ a28_3_race_end 1))
     (<= a28_10_t3 (+ a28_3_race_end 20))
     (= a28_7_race_end a28_10_t3)
     (> a28_8_till a28_7_race_end)))

; the waits of alternative 0 that an event or a message may always end (they cannot block): #2
(define-fun alt_0_waits_end () Bool
 false)

; the waits of alternative 1 that an event or a message may always end (they cannot block): #2,
;    #4, #5
(define-fun alt_1_waits_end () Bool
 false)

; the waits of alternative 2 that an event or a message may always end (they cannot block): #2,
;    #4, #5
(define-fun alt_2_waits_end () Bool
 false)

; the waits of alternative 3 that an event or a message may always end (they cannot block): #2,
;    #4, #5
(define-fun alt_3_waits_end () Bool
 false)

; the waits of alternative 4 that an event or a message may always end (they cannot block): #2, #7
(define-fun alt_4_waits_end () Bool
 false)

; the waits of alternative 5 that an event or a message may always end (they cannot block): #2,
;    #4, #5, #9
(define-fun alt_5_waits_end () Bool
 false)

; the waits of alternative 6 that an event or a message may always end (they cannot block): #2,
;    #4, #5, #7
(define-fun alt_6_waits_end () Bool
 false)

; the waits of alternative 7 that an event or a message may always end (they cannot block): #2,
;    #4, #5, #9
(define-fun alt_7_waits_end () Bool
 false)

; the waits of alternative 8 that an event or a message may always end (they cannot block): #2,
;    #4, #5, #7
(define-fun alt_8_waits_end () Bool
 false)

; the waits of alternative 9 that an event or a message may always end (they cannot block): #2,
;    #7, #9, #10
(define-fun alt_9_waits_end () Bool
 false)

; the waits of alternative 10 that an event or a message may always end (they cannot block): #2,
;    #4, #5, #9, #11, #12
(define-fun alt_10_waits_end () Bool
 false)

; the waits of alternative 11 that an event or a message may always end (they cannot block): #2,
;    #4, #5, #7, #9, #10
(define-fun alt_11_waits_end () Bool
 false)

; the waits of alternative 12 that an event or a message may always end (they cannot block): #2,
;    #4, #5, #9, #11, #12
(define-fun alt_12_waits_end () Bool
 false)

; the waits of alternative 13 that an event or a message may always end (they cannot block): #2,
;    #4, #5, #7, #9, #10
(define-fun alt_13_waits_end () Bool
 false)

; the waits of alternative 14 that an event or a message may always end (they cannot block): #2,
;    #7, #9, #10
(define-fun alt_14_waits_end () Bool
 false)

; the waits of alternative 15 that an event or a message may always end (they cannot block): #2,
;    #4, #5, #9, #11, #12
(define-fun alt_15_waits_end () Bool
 false)

; the waits of alternative 16 that an event or a message may always end (they cannot block): #2,
;    #4, #5, #7, #9, #10
(define-fun alt_16_waits_end () Bool
 false)

; the waits of alternative 17 that an event or a message may always end (they cannot block): #2,
;    #4, #5, #9, #11, #12
(define-fun alt_17_waits_end () Bool
 false)

; the waits of alternative 18 that an event or a message may always end (they cannot block): #2,
;    #4, #5, #7, #9, #10
(define-fun alt_18_waits_end () Bool
 false)

; the waits of alternative 19 that an event or a message may always end (they cannot block): #2,
;    #7, #9, #10
(define-fun alt_19_waits_end () Bool
 false)

; the waits of alternative 20 that an event or a message may always end (they cannot block): #2,
;    #4, #5, #9, #11, #12
(define-fun alt_20_waits_end () Bool
 false)

; the waits of alternative 21 that an event or a message may always end (they cannot block): #2,
;    #4, #5, #7, #9, #10
(define-fun alt_21_waits_end () Bool
 false)

; the waits of alternative 22 that an event or a message may always end (they cannot block): #2,
;    #4, #5, #9, #11, #12
(define-fun alt_22_waits_end () Bool
 false)

; the waits of alternative 23 that an event or a message may always end (they cannot block): #2,
;    #4, #5, #7, #9, #10
(define-fun alt_23_waits_end () Bool
 false)

; the waits of alternative 24 that an event or a message may always end (they cannot block): #2
(define-fun alt_24_waits_end () Bool
 false)

; the waits of alternative 25 that an event or a message may always end (they cannot block): #2,
;    #4, #5
(define-fun alt_25_waits_end () Bool
 false)

; the waits of alternative 26 that an event or a message may always end (they cannot block): #2,
;    #4, #5
(define-fun alt_26_waits_end () Bool
 false)

; the waits of alternative 27 that an event or a message may always end (they cannot block): #2,
;    #4, #5
(define-fun alt_27_waits_end () Bool
 false)

; the waits of alternative 28 that an event or a message may always end (they cannot block): #2,
;    #4, #5
(define-fun alt_28_waits_end () Bool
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
    (and alt_28 alt_28_waits_end)))
(assert violation)
(check-sat)
