; approach: no two phases in different parallel branches that drive one actuator are active on a common tick (0 candidate pair(s) in different branches of 2048 sharing an actuator, over 4 alternative(s))
; frob-obligation-1: property 'no effector conflict' (conflict) of approach (colbert_patrol.py:94)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_10_stop () Int)
(declare-fun a0_11_move_1_ () Int)
(declare-fun a0_12_stop () Int)
(declare-fun a0_13_turn_to_0_ () Int)
(declare-fun a0_14_stop () Int)
(declare-fun a0_15_move_1_ () Int)
(declare-fun a0_16_stop () Int)
(declare-fun a0_17_turn_to_180_ () Int)
(declare-fun a0_18_stop () Int)
(declare-fun a0_19_move_1_ () Int)
(declare-fun a0_1_race_end () Int)
(declare-fun a0_20_stop () Int)
(declare-fun a0_21_turn_to_0_ () Int)
(declare-fun a0_22_stop () Int)
(declare-fun a0_23_move_1_ () Int)
(declare-fun a0_24_stop () Int)
(declare-fun a0_25_turn_to_180_ () Int)
(declare-fun a0_26_stop () Int)
(declare-fun a0_27_move_1_ () Int)
(declare-fun a0_28_stop () Int)
(declare-fun a0_29_turn_to_0_ () Int)
(declare-fun a0_2_till () Int)
(declare-fun a0_30_stop () Int)
(declare-fun a0_31_move_1_ () Int)
(declare-fun a0_32_stop () Int)
(declare-fun a0_33_turn_to_180_ () Int)
(declare-fun a0_34_stop () Int)
(declare-fun a0_35_move_1_ () Int)
(declare-fun a0_36_stop () Int)
(declare-fun a0_37_turn_to_0_ () Int)
(declare-fun a0_38_stop () Int)
(declare-fun a0_39_move_1_ () Int)
(declare-fun a0_3_race_end () Int)
(declare-fun a0_40_stop () Int)
(declare-fun a0_41_turn_to_180_ () Int)
(declare-fun a0_42_stop () Int)
(declare-fun a0_43_move_1_ () Int)
(declare-fun a0_44_stop () Int)
(declare-fun a0_45_turn_to_0_ () Int)
(declare-fun a0_46_stop () Int)
(declare-fun a0_47_move_1_ () Int)
(declare-fun a0_48_stop () Int)
(declare-fun a0_49_turn_to_180_ () Int)
(declare-fun a0_4_time_limit_30_ () Int)
(declare-fun a0_50_stop () Int)
(declare-fun a0_51_move_1_ () Int)
(declare-fun a0_52_stop () Int)
(declare-fun a0_53_turn_to_0_ () Int)
(declare-fun a0_54_stop () Int)
(declare-fun a0_55_move_1_ () Int)
(declare-fun a0_56_stop () Int)
(declare-fun a0_57_turn_to_180_ () Int)
(declare-fun a0_58_stop () Int)
(declare-fun a0_59_move_1_ () Int)
(declare-fun a0_5_stop () Int)
(declare-fun a0_60_stop () Int)
(declare-fun a0_61_turn_to_0_ () Int)
(declare-fun a0_62_stop () Int)
(declare-fun a0_63_move_1_ () Int)
(declare-fun a0_64_stop () Int)
(declare-fun a0_65_turn_to_180_ () Int)
(declare-fun a0_66_stop () Int)
(declare-fun a0_67_move_1_ () Int)
(declare-fun a0_68_stop () Int)
(declare-fun a0_69_turn_to_0_ () Int)
(declare-fun a0_6_race_end () Int)
(declare-fun a0_70_stop () Int)
(declare-fun a0_71_move_1_ () Int)
(declare-fun a0_72_stop () Int)
(declare-fun a0_7_till () Int)
(declare-fun a0_8_stop () Int)
(declare-fun a0_9_turn_to_180_ () Int)
(declare-fun a1_10_stop () Int)
(declare-fun a1_11_move_1_ () Int)
(declare-fun a1_12_stop () Int)
(declare-fun a1_13_turn_to_0_ () Int)
(declare-fun a1_14_stop () Int)
(declare-fun a1_15_move_1_ () Int)
(declare-fun a1_16_stop () Int)
(declare-fun a1_17_turn_to_180_ () Int)
(declare-fun a1_18_stop () Int)
(declare-fun a1_19_move_1_ () Int)
(declare-fun a1_1_race_end () Int)
(declare-fun a1_20_stop () Int)
(declare-fun a1_21_turn_to_0_ () Int)
(declare-fun a1_22_stop () Int)
(declare-fun a1_23_move_1_ () Int)
(declare-fun a1_24_stop () Int)
(declare-fun a1_25_turn_to_180_ () Int)
(declare-fun a1_26_stop () Int)
(declare-fun a1_27_move_1_ () Int)
(declare-fun a1_28_stop () Int)
(declare-fun a1_29_turn_to_0_ () Int)
(declare-fun a1_2_till () Int)
(declare-fun a1_30_stop () Int)
(declare-fun a1_31_move_1_ () Int)
(declare-fun a1_32_stop () Int)
(declare-fun a1_33_turn_to_180_ () Int)
(declare-fun a1_34_stop () Int)
(declare-fun a1_35_move_1_ () Int)
(declare-fun a1_36_stop () Int)
(declare-fun a1_37_turn_to_0_ () Int)
(declare-fun a1_38_stop () Int)
(declare-fun a1_39_move_1_ () Int)
(declare-fun a1_3_stop () Int)
(declare-fun a1_40_stop () Int)
(declare-fun a1_41_turn_to_180_ () Int)
(declare-fun a1_42_stop () Int)
(declare-fun a1_43_move_1_ () Int)
(declare-fun a1_44_stop () Int)
(declare-fun a1_45_turn_to_0_ () Int)
(declare-fun a1_46_stop () Int)
(declare-fun a1_47_move_1_ () Int)
(declare-fun a1_48_stop () Int)
(declare-fun a1_49_turn_to_180_ () Int)
(declare-fun a1_4_race_end () Int)
(declare-fun a1_50_stop () Int)
(declare-fun a1_51_move_1_ () Int)
(declare-fun a1_52_stop () Int)
(declare-fun a1_53_turn_to_0_ () Int)
(declare-fun a1_54_stop () Int)
(declare-fun a1_55_move_1_ () Int)
(declare-fun a1_56_stop () Int)
(declare-fun a1_57_turn_to_180_ () Int)
(declare-fun a1_58_stop () Int)
(declare-fun a1_59_move_1_ () Int)
(declare-fun a1_5_time_limit_30_ () Int)
(declare-fun a1_60_stop () Int)
(declare-fun a1_61_turn_to_0_ () Int)
(declare-fun a1_62_stop () Int)
(declare-fun a1_63_move_1_ () Int)
(declare-fun a1_64_stop () Int)
(declare-fun a1_65_turn_to_180_ () Int)
(declare-fun a1_66_stop () Int)
(declare-fun a1_67_move_1_ () Int)
(declare-fun a1_68_stop () Int)
(declare-fun a1_69_turn_to_0_ () Int)
(declare-fun a1_6_race_end () Int)
(declare-fun a1_70_stop () Int)
(declare-fun a1_71_move_1_ () Int)
(declare-fun a1_72_stop () Int)
(declare-fun a1_7_till () Int)
(declare-fun a1_8_stop () Int)
(declare-fun a1_9_turn_to_180_ () Int)
(declare-fun a2_10_stop () Int)
(declare-fun a2_11_move_1_ () Int)
(declare-fun a2_12_stop () Int)
(declare-fun a2_13_turn_to_0_ () Int)
(declare-fun a2_14_stop () Int)
(declare-fun a2_15_move_1_ () Int)
(declare-fun a2_16_stop () Int)
(declare-fun a2_17_turn_to_180_ () Int)
(declare-fun a2_18_stop () Int)
(declare-fun a2_19_move_1_ () Int)
(declare-fun a2_1_race_end () Int)
(declare-fun a2_20_stop () Int)
(declare-fun a2_21_turn_to_0_ () Int)
(declare-fun a2_22_stop () Int)
(declare-fun a2_23_move_1_ () Int)
(declare-fun a2_24_stop () Int)
(declare-fun a2_25_turn_to_180_ () Int)
(declare-fun a2_26_stop () Int)
(declare-fun a2_27_move_1_ () Int)
(declare-fun a2_28_stop () Int)
(declare-fun a2_29_turn_to_0_ () Int)
(declare-fun a2_2_till () Int)
(declare-fun a2_30_stop () Int)
(declare-fun a2_31_move_1_ () Int)
(declare-fun a2_32_stop () Int)
(declare-fun a2_33_turn_to_180_ () Int)
(declare-fun a2_34_stop () Int)
(declare-fun a2_35_move_1_ () Int)
(declare-fun a2_36_stop () Int)
(declare-fun a2_37_turn_to_0_ () Int)
(declare-fun a2_38_stop () Int)
(declare-fun a2_39_move_1_ () Int)
(declare-fun a2_3_race_end () Int)
(declare-fun a2_40_stop () Int)
(declare-fun a2_41_turn_to_180_ () Int)
(declare-fun a2_42_stop () Int)
(declare-fun a2_43_move_1_ () Int)
(declare-fun a2_44_stop () Int)
(declare-fun a2_45_turn_to_0_ () Int)
(declare-fun a2_46_stop () Int)
(declare-fun a2_47_move_1_ () Int)
(declare-fun a2_48_stop () Int)
(declare-fun a2_49_turn_to_180_ () Int)
(declare-fun a2_4_time_limit_30_ () Int)
(declare-fun a2_50_stop () Int)
(declare-fun a2_51_move_1_ () Int)
(declare-fun a2_52_stop () Int)
(declare-fun a2_53_turn_to_0_ () Int)
(declare-fun a2_54_stop () Int)
(declare-fun a2_55_move_1_ () Int)
(declare-fun a2_56_stop () Int)
(declare-fun a2_57_turn_to_180_ () Int)
(declare-fun a2_58_stop () Int)
(declare-fun a2_59_move_1_ () Int)
(declare-fun a2_5_stop () Int)
(declare-fun a2_60_stop () Int)
(declare-fun a2_61_turn_to_0_ () Int)
(declare-fun a2_62_stop () Int)
(declare-fun a2_63_move_1_ () Int)
(declare-fun a2_64_stop () Int)
(declare-fun a2_65_turn_to_180_ () Int)
(declare-fun a2_66_stop () Int)
(declare-fun a2_67_move_1_ () Int)
(declare-fun a2_68_stop () Int)
(declare-fun a2_69_turn_to_0_ () Int)
(declare-fun a2_6_race_end () Int)
(declare-fun a2_70_stop () Int)
(declare-fun a2_71_move_1_ () Int)
(declare-fun a2_72_stop () Int)
(declare-fun a2_73_move__result_in___0_2__1 () Int)
(declare-fun a2_74_stop () Int)
(declare-fun a2_7_till () Int)
(declare-fun a2_8_stop () Int)
(declare-fun a2_9_turn_to_180_ () Int)
(declare-fun a3_10_stop () Int)
(declare-fun a3_11_move_1_ () Int)
(declare-fun a3_12_stop () Int)
(declare-fun a3_13_turn_to_0_ () Int)
(declare-fun a3_14_stop () Int)
(declare-fun a3_15_move_1_ () Int)
(declare-fun a3_16_stop () Int)
(declare-fun a3_17_turn_to_180_ () Int)
(declare-fun a3_18_stop () Int)
(declare-fun a3_19_move_1_ () Int)
(declare-fun a3_1_race_end () Int)
(declare-fun a3_20_stop () Int)
(declare-fun a3_21_turn_to_0_ () Int)
(declare-fun a3_22_stop () Int)
(declare-fun a3_23_move_1_ () Int)
(declare-fun a3_24_stop () Int)
(declare-fun a3_25_turn_to_180_ () Int)
(declare-fun a3_26_stop () Int)
(declare-fun a3_27_move_1_ () Int)
(declare-fun a3_28_stop () Int)
(declare-fun a3_29_turn_to_0_ () Int)
(declare-fun a3_2_till () Int)
(declare-fun a3_30_stop () Int)
(declare-fun a3_31_move_1_ () Int)
(declare-fun a3_32_stop () Int)
(declare-fun a3_33_turn_to_180_ () Int)
(declare-fun a3_34_stop () Int)
(declare-fun a3_35_move_1_ () Int)
(declare-fun a3_36_stop () Int)
(declare-fun a3_37_turn_to_0_ () Int)
(declare-fun a3_38_stop () Int)
(declare-fun a3_39_move_1_ () Int)
(declare-fun a3_3_stop () Int)
(declare-fun a3_40_stop () Int)
(declare-fun a3_41_turn_to_180_ () Int)
(declare-fun a3_42_stop () Int)
(declare-fun a3_43_move_1_ () Int)
(declare-fun a3_44_stop () Int)
(declare-fun a3_45_turn_to_0_ () Int)
(declare-fun a3_46_stop () Int)
(declare-fun a3_47_move_1_ () Int)
(declare-fun a3_48_stop () Int)
(declare-fun a3_49_turn_to_180_ () Int)
(declare-fun a3_4_race_end () Int)
(declare-fun a3_50_stop () Int)
(declare-fun a3_51_move_1_ () Int)
(declare-fun a3_52_stop () Int)
(declare-fun a3_53_turn_to_0_ () Int)
(declare-fun a3_54_stop () Int)
(declare-fun a3_55_move_1_ () Int)
(declare-fun a3_56_stop () Int)
(declare-fun a3_57_turn_to_180_ () Int)
(declare-fun a3_58_stop () Int)
(declare-fun a3_59_move_1_ () Int)
(declare-fun a3_5_time_limit_30_ () Int)
(declare-fun a3_60_stop () Int)
(declare-fun a3_61_turn_to_0_ () Int)
(declare-fun a3_62_stop () Int)
(declare-fun a3_63_move_1_ () Int)
(declare-fun a3_64_stop () Int)
(declare-fun a3_65_turn_to_180_ () Int)
(declare-fun a3_66_stop () Int)
(declare-fun a3_67_move_1_ () Int)
(declare-fun a3_68_stop () Int)
(declare-fun a3_69_turn_to_0_ () Int)
(declare-fun a3_6_stop () Int)
(declare-fun a3_70_stop () Int)
(declare-fun a3_71_move_1_ () Int)
(declare-fun a3_72_stop () Int)
(declare-fun a3_73_move__result_in___0_2__1 () Int)
(declare-fun a3_7_race_end () Int)
(declare-fun a3_8_till () Int)
(declare-fun a3_9_turn_to_180_ () Int)

; alternative 0 of 4
;   #1 till (line 80, branch p1.body > p2.0): [0, a0_2_till), window 1..
;   #2 time_limit(30) (line 71, branch p1.body > p2.1 > p3.0): [0, a0_4_time_limit_30_) (active until a0_5_stop), window 3000..3000
;   #3 till (line 69, branch p1.body > p2.1 > p3.1 > p4.0): [0, a0_7_till) (active until a0_8_stop), window 1..
;   #4 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [0, a0_9_turn_to_180_) (active until a0_10_stop), window 1..217, claims base.steer+base.throttle
;   #5 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a0_9_turn_to_180_, a0_11_move_1_) (active until a0_12_stop), window 195..290, claims base.steer+base.throttle
;   #6 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a0_11_move_1_, a0_13_turn_to_0_) (active until a0_14_stop), window 1..217, claims base.steer+base.throttle
;   #7 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a0_13_turn_to_0_, a0_15_move_1_) (active until a0_16_stop), window 195..290, claims base.steer+base.throttle
;   #8 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a0_15_move_1_, a0_17_turn_to_180_) (active until a0_18_stop), window 1..217, claims base.steer+base.throttle
;   #9 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a0_17_turn_to_180_, a0_19_move_1_) (active until a0_20_stop), window 195..290, claims base.steer+base.throttle
;   #10 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a0_19_move_1_, a0_21_turn_to_0_) (active until a0_22_stop), window 1..217, claims base.steer+base.throttle
;   #11 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a0_21_turn_to_0_, a0_23_move_1_) (active until a0_24_stop), window 195..290, claims base.steer+base.throttle
;   #12 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a0_23_move_1_, a0_25_turn_to_180_) (active until a0_26_stop), window 1..217, claims base.steer+base.throttle
;   #13 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a0_25_turn_to_180_, a0_27_move_1_) (active until a0_28_stop), window 195..290, claims base.steer+base.throttle
;   #14 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a0_27_move_1_, a0_29_turn_to_0_) (active until a0_30_stop), window 1..217, claims base.steer+base.throttle
;   #15 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a0_29_turn_to_0_, a0_31_move_1_) (active until a0_32_stop), window 195..290, claims base.steer+base.throttle
;   #16 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a0_31_move_1_, a0_33_turn_to_180_) (active until a0_34_stop), window 1..217, claims base.steer+base.throttle
;   #17 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a0_33_turn_to_180_, a0_35_move_1_) (active until a0_36_stop), window 195..290, claims base.steer+base.throttle
;   #18 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a0_35_move_1_, a0_37_turn_to_0_) (active until a0_38_stop), window 1..217, claims base.steer+base.throttle
;   #19 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a0_37_turn_to_0_, a0_39_move_1_) (active until a0_40_stop), window 195..290, claims base.steer+base.throttle
;   #20 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a0_39_move_1_, a0_41_turn_to_180_) (active until a0_42_stop), window 1..217, claims base.steer+base.throttle
;   #21 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a0_41_turn_to_180_, a0_43_move_1_) (active until a0_44_stop), window 195..290, claims base.steer+base.throttle
;   #22 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a0_43_move_1_, a0_45_turn_to_0_) (active until a0_46_stop), window 1..217, claims base.steer+base.throttle
;   #23 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a0_45_turn_to_0_, a0_47_move_1_) (active until a0_48_stop), window 195..290, claims base.steer+base.throttle
;   #24 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a0_47_move_1_, a0_49_turn_to_180_) (active until a0_50_stop), window 1..217, claims base.steer+base.throttle
;   #25 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a0_49_turn_to_180_, a0_51_move_1_) (active until a0_52_stop), window 195..290, claims base.steer+base.throttle
;   #26 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a0_51_move_1_, a0_53_turn_to_0_) (active until a0_54_stop), window 1..217, claims base.steer+base.throttle
;   #27 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a0_53_turn_to_0_, a0_55_move_1_) (active until a0_56_stop), window 195..290, claims base.steer+base.throttle
;   #28 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a0_55_move_1_, a0_57_turn_to_180_) (active until a0_58_stop), window 1..217, claims base.steer+base.throttle
;   #29 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a0_57_turn_to_180_, a0_59_move_1_) (active until a0_60_stop), window 195..290, claims base.steer+base.throttle
;   #30 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a0_59_move_1_, a0_61_turn_to_0_) (active until a0_62_stop), window 1..217, claims base.steer+base.throttle
;   #31 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a0_61_turn_to_0_, a0_63_move_1_) (active until a0_64_stop), window 195..290, claims base.steer+base.throttle
;   #32 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a0_63_move_1_, a0_65_turn_to_180_) (active until a0_66_stop), window 1..217, claims base.steer+base.throttle
;   #33 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a0_65_turn_to_180_, a0_67_move_1_) (active until a0_68_stop), window 195..290, claims base.steer+base.throttle
;   #34 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a0_67_move_1_, a0_69_turn_to_0_) (active until a0_70_stop), window 1..217, claims base.steer+base.throttle
;   #35 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a0_69_turn_to_0_, a0_71_move_1_) (active until a0_72_stop), window 195..290, claims base.steer+base.throttle
;   the task ends at tick a0_1_race_end
(define-fun alt_0 () Bool
 (and (>= a0_2_till (+ 0 1))
     (>= a0_4_time_limit_30_ (+ 0 3000))
     (<= a0_4_time_limit_30_ (+ 0 3000))
     (<= a0_5_stop a0_4_time_limit_30_)
     (<= a0_5_stop a0_1_race_end)
     (or (= a0_5_stop a0_4_time_limit_30_) (= a0_5_stop a0_1_race_end))
     (>= a0_7_till (+ 0 1))
     (<= a0_8_stop a0_7_till)
     (<= a0_8_stop a0_1_race_end)
     (<= a0_8_stop a0_3_race_end)
     (or (= a0_8_stop a0_7_till)
         (= a0_8_stop a0_1_race_end)
         (= a0_8_stop a0_3_race_end))
     (>= a0_9_turn_to_180_ (+ 0 1))
     (<= a0_9_turn_to_180_ (+ 0 217))
     (<= a0_10_stop a0_9_turn_to_180_)
     (<= a0_10_stop a0_1_race_end)
     (<= a0_10_stop a0_3_race_end)
     (<= a0_10_stop a0_6_race_end)
     (or (= a0_10_stop a0_9_turn_to_180_)
         (= a0_10_stop a0_1_race_end)
         (= a0_10_stop a0_3_race_end)
         (= a0_10_stop a0_6_race_end))
     (>= a0_11_move_1_ (+ a0_9_turn_to_180_ 195))
     (<= a0_11_move_1_ (+ a0_9_turn_to_180_ 290))
     (<= a0_12_stop a0_11_move_1_)
     (<= a0_12_stop a0_1_race_end)
     (<= a0_12_stop a0_3_race_end)
     (<= a0_12_stop a0_6_race_end)
     (or (= a0_12_stop a0_11_move_1_)
         (= a0_12_stop a0_1_race_end)
         (= a0_12_stop a0_3_race_end)
         (= a0_12_stop a0_6_race_end))
     (>= a0_13_turn_to_0_ (+ a0_11_move_1_ 1))
     (<= a0_13_turn_to_0_ (+ a0_11_move_1_ 217))
     (<= a0_14_stop a0_13_turn_to_0_)
     (<= a0_14_stop a0_1_race_end)
     (<= a0_14_stop a0_3_race_end)
     (<= a0_14_stop a0_6_race_end)
     (or (= a0_14_stop a0_13_turn_to_0_)
         (= a0_14_stop a0_1_race_end)
         (= a0_14_stop a0_3_race_end)
         (= a0_14_stop a0_6_race_end))
     (>= a0_15_move_1_ (+ a0_13_turn_to_0_ 195))
     (<= a0_15_move_1_ (+ a0_13_turn_to_0_ 290))
     (<= a0_16_stop a0_15_move_1_)
     (<= a0_16_stop a0_1_race_end)
     (<= a0_16_stop a0_3_race_end)
     (<= a0_16_stop a0_6_race_end)
     (or (= a0_16_stop a0_15_move_1_)
         (= a0_16_stop a0_1_race_end)
         (= a0_16_stop a0_3_race_end)
         (= a0_16_stop a0_6_race_end))
     (>= a0_17_turn_to_180_ (+ a0_15_move_1_ 1))
     (<= a0_17_turn_to_180_ (+ a0_15_move_1_ 217))
     (<= a0_18_stop a0_17_turn_to_180_)
     (<= a0_18_stop a0_1_race_end)
     (<= a0_18_stop a0_3_race_end)
     (<= a0_18_stop a0_6_race_end)
     (or (= a0_18_stop a0_17_turn_to_180_)
         (= a0_18_stop a0_1_race_end)
         (= a0_18_stop a0_3_race_end)
         (= a0_18_stop a0_6_race_end))
     (>= a0_19_move_1_ (+ a0_17_turn_to_180_ 195))
     (<= a0_19_move_1_ (+ a0_17_turn_to_180_ 290))
     (<= a0_20_stop a0_19_move_1_)
     (<= a0_20_stop a0_1_race_end)
     (<= a0_20_stop a0_3_race_end)
     (<= a0_20_stop a0_6_race_end)
     (or (= a0_20_stop a0_19_move_1_)
         (= a0_20_stop a0_1_race_end)
         (= a0_20_stop a0_3_race_end)
         (= a0_20_stop a0_6_race_end))
     (>= a0_21_turn_to_0_ (+ a0_19_move_1_ 1))
     (<= a0_21_turn_to_0_ (+ a0_19_move_1_ 217))
     (<= a0_22_stop a0_21_turn_to_0_)
     (<= a0_22_stop a0_1_race_end)
     (<= a0_22_stop a0_3_race_end)
     (<= a0_22_stop a0_6_race_end)
     (or (= a0_22_stop a0_21_turn_to_0_)
         (= a0_22_stop a0_1_race_end)
         (= a0_22_stop a0_3_race_end)
         (= a0_22_stop a0_6_race_end))
     (>= a0_23_move_1_ (+ a0_21_turn_to_0_ 195))
     (<= a0_23_move_1_ (+ a0_21_turn_to_0_ 290))
     (<= a0_24_stop a0_23_move_1_)
     (<= a0_24_stop a0_1_race_end)
     (<= a0_24_stop a0_3_race_end)
     (<= a0_24_stop a0_6_race_end)
     (or (= a0_24_stop a0_23_move_1_)
         (= a0_24_stop a0_1_race_end)
         (= a0_24_stop a0_3_race_end)
         (= a0_24_stop a0_6_race_end))
     (>= a0_25_turn_to_180_ (+ a0_23_move_1_ 1))
     (<= a0_25_turn_to_180_ (+ a0_23_move_1_ 217))
     (<= a0_26_stop a0_25_turn_to_180_)
     (<= a0_26_stop a0_1_race_end)
     (<= a0_26_stop a0_3_race_end)
     (<= a0_26_stop a0_6_race_end)
     (or (= a0_26_stop a0_25_turn_to_180_)
         (= a0_26_stop a0_1_race_end)
         (= a0_26_stop a0_3_race_end)
         (= a0_26_stop a0_6_race_end))
     (>= a0_27_move_1_ (+ a0_25_turn_to_180_ 195))
     (<= a0_27_move_1_ (+ a0_25_turn_to_180_ 290))
     (<= a0_28_stop a0_27_move_1_)
     (<= a0_28_stop a0_1_race_end)
     (<= a0_28_stop a0_3_race_end)
     (<= a0_28_stop a0_6_race_end)
     (or (= a0_28_stop a0_27_move_1_)
         (= a0_28_stop a0_1_race_end)
         (= a0_28_stop a0_3_race_end)
         (= a0_28_stop a0_6_race_end))
     (>= a0_29_turn_to_0_ (+ a0_27_move_1_ 1))
     (<= a0_29_turn_to_0_ (+ a0_27_move_1_ 217))
     (<= a0_30_stop a0_29_turn_to_0_)
     (<= a0_30_stop a0_1_race_end)
     (<= a0_30_stop a0_3_race_end)
     (<= a0_30_stop a0_6_race_end)
     (or (= a0_30_stop a0_29_turn_to_0_)
         (= a0_30_stop a0_1_race_end)
         (= a0_30_stop a0_3_race_end)
         (= a0_30_stop a0_6_race_end))
     (>= a0_31_move_1_ (+ a0_29_turn_to_0_ 195))
     (<= a0_31_move_1_ (+ a0_29_turn_to_0_ 290))
     (<= a0_32_stop a0_31_move_1_)
     (<= a0_32_stop a0_1_race_end)
     (<= a0_32_stop a0_3_race_end)
     (<= a0_32_stop a0_6_race_end)
     (or (= a0_32_stop a0_31_move_1_)
         (= a0_32_stop a0_1_race_end)
         (= a0_32_stop a0_3_race_end)
         (= a0_32_stop a0_6_race_end))
     (>= a0_33_turn_to_180_ (+ a0_31_move_1_ 1))
     (<= a0_33_turn_to_180_ (+ a0_31_move_1_ 217))
     (<= a0_34_stop a0_33_turn_to_180_)
     (<= a0_34_stop a0_1_race_end)
     (<= a0_34_stop a0_3_race_end)
     (<= a0_34_stop a0_6_race_end)
     (or (= a0_34_stop a0_33_turn_to_180_)
         (= a0_34_stop a0_1_race_end)
         (= a0_34_stop a0_3_race_end)
         (= a0_34_stop a0_6_race_end))
     (>= a0_35_move_1_ (+ a0_33_turn_to_180_ 195))
     (<= a0_35_move_1_ (+ a0_33_turn_to_180_ 290))
     (<= a0_36_stop a0_35_move_1_)
     (<= a0_36_stop a0_1_race_end)
     (<= a0_36_stop a0_3_race_end)
     (<= a0_36_stop a0_6_race_end)
     (or (= a0_36_stop a0_35_move_1_)
         (= a0_36_stop a0_1_race_end)
         (= a0_36_stop a0_3_race_end)
         (= a0_36_stop a0_6_race_end))
     (>= a0_37_turn_to_0_ (+ a0_35_move_1_ 1))
     (<= a0_37_turn_to_0_ (+ a0_35_move_1_ 217))
     (<= a0_38_stop a0_37_turn_to_0_)
     (<= a0_38_stop a0_1_race_end)
     (<= a0_38_stop a0_3_race_end)
     (<= a0_38_stop a0_6_race_end)
     (or (= a0_38_stop a0_37_turn_to_0_)
         (= a0_38_stop a0_1_race_end)
         (= a0_38_stop a0_3_race_end)
         (= a0_38_stop a0_6_race_end))
     (>= a0_39_move_1_ (+ a0_37_turn_to_0_ 195))
     (<= a0_39_move_1_ (+ a0_37_turn_to_0_ 290))
     (<= a0_40_stop a0_39_move_1_)
     (<= a0_40_stop a0_1_race_end)
     (<= a0_40_stop a0_3_race_end)
     (<= a0_40_stop a0_6_race_end)
     (or (= a0_40_stop a0_39_move_1_)
         (= a0_40_stop a0_1_race_end)
         (= a0_40_stop a0_3_race_end)
         (= a0_40_stop a0_6_race_end))
     (>= a0_41_turn_to_180_ (+ a0_39_move_1_ 1))
     (<= a0_41_turn_to_180_ (+ a0_39_move_1_ 217))
     (<= a0_42_stop a0_41_turn_to_180_)
     (<= a0_42_stop a0_1_race_end)
     (<= a0_42_stop a0_3_race_end)
     (<= a0_42_stop a0_6_race_end)
     (or (= a0_42_stop a0_41_turn_to_180_)
         (= a0_42_stop a0_1_race_end)
         (= a0_42_stop a0_3_race_end)
         (= a0_42_stop a0_6_race_end))
     (>= a0_43_move_1_ (+ a0_41_turn_to_180_ 195))
     (<= a0_43_move_1_ (+ a0_41_turn_to_180_ 290))
     (<= a0_44_stop a0_43_move_1_)
     (<= a0_44_stop a0_1_race_end)
     (<= a0_44_stop a0_3_race_end)
     (<= a0_44_stop a0_6_race_end)
     (or (= a0_44_stop a0_43_move_1_)
         (= a0_44_stop a0_1_race_end)
         (= a0_44_stop a0_3_race_end)
         (= a0_44_stop a0_6_race_end))
     (>= a0_45_turn_to_0_ (+ a0_43_move_1_ 1))
     (<= a0_45_turn_to_0_ (+ a0_43_move_1_ 217))
     (<= a0_46_stop a0_45_turn_to_0_)
     (<= a0_46_stop a0_1_race_end)
     (<= a0_46_stop a0_3_race_end)
     (<= a0_46_stop a0_6_race_end)
     (or (= a0_46_stop a0_45_turn_to_0_)
         (= a0_46_stop a0_1_race_end)
         (= a0_46_stop a0_3_race_end)
         (= a0_46_stop a0_6_race_end))
     (>= a0_47_move_1_ (+ a0_45_turn_to_0_ 195))
     (<= a0_47_move_1_ (+ a0_45_turn_to_0_ 290))
     (<= a0_48_stop a0_47_move_1_)
     (<= a0_48_stop a0_1_race_end)
     (<= a0_48_stop a0_3_race_end)
     (<= a0_48_stop a0_6_race_end)
     (or (= a0_48_stop a0_47_move_1_)
         (= a0_48_stop a0_1_race_end)
         (= a0_48_stop a0_3_race_end)
         (= a0_48_stop a0_6_race_end))
     (>= a0_49_turn_to_180_ (+ a0_47_move_1_ 1))
     (<= a0_49_turn_to_180_ (+ a0_47_move_1_ 217))
     (<= a0_50_stop a0_49_turn_to_180_)
     (<= a0_50_stop a0_1_race_end)
     (<= a0_50_stop a0_3_race_end)
     (<= a0_50_stop a0_6_race_end)
     (or (= a0_50_stop a0_49_turn_to_180_)
         (= a0_50_stop a0_1_race_end)
         (= a0_50_stop a0_3_race_end)
         (= a0_50_stop a0_6_race_end))
     (>= a0_51_move_1_ (+ a0_49_turn_to_180_ 195))
     (<= a0_51_move_1_ (+ a0_49_turn_to_180_ 290))
     (<= a0_52_stop a0_51_move_1_)
     (<= a0_52_stop a0_1_race_end)
     (<= a0_52_stop a0_3_race_end)
     (<= a0_52_stop a0_6_race_end)
     (or (= a0_52_stop a0_51_move_1_)
         (= a0_52_stop a0_1_race_end)
         (= a0_52_stop a0_3_race_end)
         (= a0_52_stop a0_6_race_end))
     (>= a0_53_turn_to_0_ (+ a0_51_move_1_ 1))
     (<= a0_53_turn_to_0_ (+ a0_51_move_1_ 217))
     (<= a0_54_stop a0_53_turn_to_0_)
     (<= a0_54_stop a0_1_race_end)
     (<= a0_54_stop a0_3_race_end)
     (<= a0_54_stop a0_6_race_end)
     (or (= a0_54_stop a0_53_turn_to_0_)
         (= a0_54_stop a0_1_race_end)
         (= a0_54_stop a0_3_race_end)
         (= a0_54_stop a0_6_race_end))
     (>= a0_55_move_1_ (+ a0_53_turn_to_0_ 195))
     (<= a0_55_move_1_ (+ a0_53_turn_to_0_ 290))
     (<= a0_56_stop a0_55_move_1_)
     (<= a0_56_stop a0_1_race_end)
     (<= a0_56_stop a0_3_race_end)
     (<= a0_56_stop a0_6_race_end)
     (or (= a0_56_stop a0_55_move_1_)
         (= a0_56_stop a0_1_race_end)
         (= a0_56_stop a0_3_race_end)
         (= a0_56_stop a0_6_race_end))
     (>= a0_57_turn_to_180_ (+ a0_55_move_1_ 1))
     (<= a0_57_turn_to_180_ (+ a0_55_move_1_ 217))
     (<= a0_58_stop a0_57_turn_to_180_)
     (<= a0_58_stop a0_1_race_end)
     (<= a0_58_stop a0_3_race_end)
     (<= a0_58_stop a0_6_race_end)
     (or (= a0_58_stop a0_57_turn_to_180_)
         (= a0_58_stop a0_1_race_end)
         (= a0_58_stop a0_3_race_end)
         (= a0_58_stop a0_6_race_end))
     (>= a0_59_move_1_ (+ a0_57_turn_to_180_ 195))
     (<= a0_59_move_1_ (+ a0_57_turn_to_180_ 290))
     (<= a0_60_stop a0_59_move_1_)
     (<= a0_60_stop a0_1_race_end)
     (<= a0_60_stop a0_3_race_end)
     (<= a0_60_stop a0_6_race_end)
     (or (= a0_60_stop a0_59_move_1_)
         (= a0_60_stop a0_1_race_end)
         (= a0_60_stop a0_3_race_end)
         (= a0_60_stop a0_6_race_end))
     (>= a0_61_turn_to_0_ (+ a0_59_move_1_ 1))
     (<= a0_61_turn_to_0_ (+ a0_59_move_1_ 217))
     (<= a0_62_stop a0_61_turn_to_0_)
     (<= a0_62_stop a0_1_race_end)
     (<= a0_62_stop a0_3_race_end)
     (<= a0_62_stop a0_6_race_end)
     (or (= a0_62_stop a0_61_turn_to_0_)
         (= a0_62_stop a0_1_race_end)
         (= a0_62_stop a0_3_race_end)
         (= a0_62_stop a0_6_race_end))
     (>= a0_63_move_1_ (+ a0_61_turn_to_0_ 195))
     (<= a0_63_move_1_ (+ a0_61_turn_to_0_ 290))
     (<= a0_64_stop a0_63_move_1_)
     (<= a0_64_stop a0_1_race_end)
     (<= a0_64_stop a0_3_race_end)
     (<= a0_64_stop a0_6_race_end)
     (or (= a0_64_stop a0_63_move_1_)
         (= a0_64_stop a0_1_race_end)
         (= a0_64_stop a0_3_race_end)
         (= a0_64_stop a0_6_race_end))
     (>= a0_65_turn_to_180_ (+ a0_63_move_1_ 1))
     (<= a0_65_turn_to_180_ (+ a0_63_move_1_ 217))
     (<= a0_66_stop a0_65_turn_to_180_)
     (<= a0_66_stop a0_1_race_end)
     (<= a0_66_stop a0_3_race_end)
     (<= a0_66_stop a0_6_race_end)
     (or (= a0_66_stop a0_65_turn_to_180_)
         (= a0_66_stop a0_1_race_end)
         (= a0_66_stop a0_3_race_end)
         (= a0_66_stop a0_6_race_end))
     (>= a0_67_move_1_ (+ a0_65_turn_to_180_ 195))
     (<= a0_67_move_1_ (+ a0_65_turn_to_180_ 290))
     (<= a0_68_stop a0_67_move_1_)
     (<= a0_68_stop a0_1_race_end)
     (<= a0_68_stop a0_3_race_end)
     (<= a0_68_stop a0_6_race_end)
     (or (= a0_68_stop a0_67_move_1_)
         (= a0_68_stop a0_1_race_end)
         (= a0_68_stop a0_3_race_end)
         (= a0_68_stop a0_6_race_end))
     (>= a0_69_turn_to_0_ (+ a0_67_move_1_ 1))
     (<= a0_69_turn_to_0_ (+ a0_67_move_1_ 217))
     (<= a0_70_stop a0_69_turn_to_0_)
     (<= a0_70_stop a0_1_race_end)
     (<= a0_70_stop a0_3_race_end)
     (<= a0_70_stop a0_6_race_end)
     (or (= a0_70_stop a0_69_turn_to_0_)
         (= a0_70_stop a0_1_race_end)
         (= a0_70_stop a0_3_race_end)
         (= a0_70_stop a0_6_race_end))
     (>= a0_71_move_1_ (+ a0_69_turn_to_0_ 195))
     (<= a0_71_move_1_ (+ a0_69_turn_to_0_ 290))
     (<= a0_72_stop a0_71_move_1_)
     (<= a0_72_stop a0_1_race_end)
     (<= a0_72_stop a0_3_race_end)
     (<= a0_72_stop a0_6_race_end)
     (or (= a0_72_stop a0_71_move_1_)
         (= a0_72_stop a0_1_race_end)
         (= a0_72_stop a0_3_race_end)
         (= a0_72_stop a0_6_race_end))
     (= a0_6_race_end a0_7_till)
     (= a0_3_race_end a0_4_time_limit_30_)
     (>= a0_6_race_end a0_3_race_end)
     (= a0_1_race_end a0_2_till)
     (>= a0_3_race_end a0_1_race_end)))

; alternative 1 of 4
;   #1 till (line 80, branch p1.body > p2.0): [0, a1_2_till) (active until a1_3_stop), window 1..
;   #2 time_limit(30) (line 71, branch p1.body > p2.1 > p3.0): [0, a1_5_time_limit_30_), window 3000..3000
;   #3 till (line 69, branch p1.body > p2.1 > p3.1 > p4.0): [0, a1_7_till) (active until a1_8_stop), window 1..
;   #4 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [0, a1_9_turn_to_180_) (active until a1_10_stop), window 1..217, claims base.steer+base.throttle
;   #5 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a1_9_turn_to_180_, a1_11_move_1_) (active until a1_12_stop), window 195..290, claims base.steer+base.throttle
;   #6 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a1_11_move_1_, a1_13_turn_to_0_) (active until a1_14_stop), window 1..217, claims base.steer+base.throttle
;   #7 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a1_13_turn_to_0_, a1_15_move_1_) (active until a1_16_stop), window 195..290, claims base.steer+base.throttle
;   #8 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a1_15_move_1_, a1_17_turn_to_180_) (active until a1_18_stop), window 1..217, claims base.steer+base.throttle
;   #9 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a1_17_turn_to_180_, a1_19_move_1_) (active until a1_20_stop), window 195..290, claims base.steer+base.throttle
;   #10 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a1_19_move_1_, a1_21_turn_to_0_) (active until a1_22_stop), window 1..217, claims base.steer+base.throttle
;   #11 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a1_21_turn_to_0_, a1_23_move_1_) (active until a1_24_stop), window 195..290, claims base.steer+base.throttle
;   #12 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a1_23_move_1_, a1_25_turn_to_180_) (active until a1_26_stop), window 1..217, claims base.steer+base.throttle
;   #13 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a1_25_turn_to_180_, a1_27_move_1_) (active until a1_28_stop), window 195..290, claims base.steer+base.throttle
;   #14 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a1_27_move_1_, a1_29_turn_to_0_) (active until a1_30_stop), window 1..217, claims base.steer+base.throttle
;   #15 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a1_29_turn_to_0_, a1_31_move_1_) (active until a1_32_stop), window 195..290, claims base.steer+base.throttle
;   #16 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a1_31_move_1_, a1_33_turn_to_180_) (active until a1_34_stop), window 1..217, claims base.steer+base.throttle
;   #17 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a1_33_turn_to_180_, a1_35_move_1_) (active until a1_36_stop), window 195..290, claims base.steer+base.throttle
;   #18 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a1_35_move_1_, a1_37_turn_to_0_) (active until a1_38_stop), window 1..217, claims base.steer+base.throttle
;   #19 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a1_37_turn_to_0_, a1_39_move_1_) (active until a1_40_stop), window 195..290, claims base.steer+base.throttle
;   #20 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a1_39_move_1_, a1_41_turn_to_180_) (active until a1_42_stop), window 1..217, claims base.steer+base.throttle
;   #21 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a1_41_turn_to_180_, a1_43_move_1_) (active until a1_44_stop), window 195..290, claims base.steer+base.throttle
;   #22 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a1_43_move_1_, a1_45_turn_to_0_) (active until a1_46_stop), window 1..217, claims base.steer+base.throttle
;   #23 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a1_45_turn_to_0_, a1_47_move_1_) (active until a1_48_stop), window 195..290, claims base.steer+base.throttle
;   #24 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a1_47_move_1_, a1_49_turn_to_180_) (active until a1_50_stop), window 1..217, claims base.steer+base.throttle
;   #25 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a1_49_turn_to_180_, a1_51_move_1_) (active until a1_52_stop), window 195..290, claims base.steer+base.throttle
;   #26 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a1_51_move_1_, a1_53_turn_to_0_) (active until a1_54_stop), window 1..217, claims base.steer+base.throttle
;   #27 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a1_53_turn_to_0_, a1_55_move_1_) (active until a1_56_stop), window 195..290, claims base.steer+base.throttle
;   #28 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a1_55_move_1_, a1_57_turn_to_180_) (active until a1_58_stop), window 1..217, claims base.steer+base.throttle
;   #29 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a1_57_turn_to_180_, a1_59_move_1_) (active until a1_60_stop), window 195..290, claims base.steer+base.throttle
;   #30 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a1_59_move_1_, a1_61_turn_to_0_) (active until a1_62_stop), window 1..217, claims base.steer+base.throttle
;   #31 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a1_61_turn_to_0_, a1_63_move_1_) (active until a1_64_stop), window 195..290, claims base.steer+base.throttle
;   #32 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a1_63_move_1_, a1_65_turn_to_180_) (active until a1_66_stop), window 1..217, claims base.steer+base.throttle
;   #33 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a1_65_turn_to_180_, a1_67_move_1_) (active until a1_68_stop), window 195..290, claims base.steer+base.throttle
;   #34 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a1_67_move_1_, a1_69_turn_to_0_) (active until a1_70_stop), window 1..217, claims base.steer+base.throttle
;   #35 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a1_69_turn_to_0_, a1_71_move_1_) (active until a1_72_stop), window 195..290, claims base.steer+base.throttle
;   the task ends at tick a1_1_race_end
(define-fun alt_1 () Bool
 (and (>= a1_2_till (+ 0 1))
     (<= a1_3_stop a1_2_till)
     (<= a1_3_stop a1_1_race_end)
     (or (= a1_3_stop a1_2_till) (= a1_3_stop a1_1_race_end))
     (>= a1_5_time_limit_30_ (+ 0 3000))
     (<= a1_5_time_limit_30_ (+ 0 3000))
     (>= a1_7_till (+ 0 1))
     (<= a1_8_stop a1_7_till)
     (<= a1_8_stop a1_4_race_end)
     (or (= a1_8_stop a1_7_till) (= a1_8_stop a1_4_race_end))
     (>= a1_9_turn_to_180_ (+ 0 1))
     (<= a1_9_turn_to_180_ (+ 0 217))
     (<= a1_10_stop a1_9_turn_to_180_)
     (<= a1_10_stop a1_4_race_end)
     (<= a1_10_stop a1_6_race_end)
     (or (= a1_10_stop a1_9_turn_to_180_)
         (= a1_10_stop a1_4_race_end)
         (= a1_10_stop a1_6_race_end))
     (>= a1_11_move_1_ (+ a1_9_turn_to_180_ 195))
     (<= a1_11_move_1_ (+ a1_9_turn_to_180_ 290))
     (<= a1_12_stop a1_11_move_1_)
     (<= a1_12_stop a1_4_race_end)
     (<= a1_12_stop a1_6_race_end)
     (or (= a1_12_stop a1_11_move_1_)
         (= a1_12_stop a1_4_race_end)
         (= a1_12_stop a1_6_race_end))
     (>= a1_13_turn_to_0_ (+ a1_11_move_1_ 1))
     (<= a1_13_turn_to_0_ (+ a1_11_move_1_ 217))
     (<= a1_14_stop a1_13_turn_to_0_)
     (<= a1_14_stop a1_4_race_end)
     (<= a1_14_stop a1_6_race_end)
     (or (= a1_14_stop a1_13_turn_to_0_)
         (= a1_14_stop a1_4_race_end)
         (= a1_14_stop a1_6_race_end))
     (>= a1_15_move_1_ (+ a1_13_turn_to_0_ 195))
     (<= a1_15_move_1_ (+ a1_13_turn_to_0_ 290))
     (<= a1_16_stop a1_15_move_1_)
     (<= a1_16_stop a1_4_race_end)
     (<= a1_16_stop a1_6_race_end)
     (or (= a1_16_stop a1_15_move_1_)
         (= a1_16_stop a1_4_race_end)
         (= a1_16_stop a1_6_race_end))
     (>= a1_17_turn_to_180_ (+ a1_15_move_1_ 1))
     (<= a1_17_turn_to_180_ (+ a1_15_move_1_ 217))
     (<= a1_18_stop a1_17_turn_to_180_)
     (<= a1_18_stop a1_4_race_end)
     (<= a1_18_stop a1_6_race_end)
     (or (= a1_18_stop a1_17_turn_to_180_)
         (= a1_18_stop a1_4_race_end)
         (= a1_18_stop a1_6_race_end))
     (>= a1_19_move_1_ (+ a1_17_turn_to_180_ 195))
     (<= a1_19_move_1_ (+ a1_17_turn_to_180_ 290))
     (<= a1_20_stop a1_19_move_1_)
     (<= a1_20_stop a1_4_race_end)
     (<= a1_20_stop a1_6_race_end)
     (or (= a1_20_stop a1_19_move_1_)
         (= a1_20_stop a1_4_race_end)
         (= a1_20_stop a1_6_race_end))
     (>= a1_21_turn_to_0_ (+ a1_19_move_1_ 1))
     (<= a1_21_turn_to_0_ (+ a1_19_move_1_ 217))
     (<= a1_22_stop a1_21_turn_to_0_)
     (<= a1_22_stop a1_4_race_end)
     (<= a1_22_stop a1_6_race_end)
     (or (= a1_22_stop a1_21_turn_to_0_)
         (= a1_22_stop a1_4_race_end)
         (= a1_22_stop a1_6_race_end))
     (>= a1_23_move_1_ (+ a1_21_turn_to_0_ 195))
     (<= a1_23_move_1_ (+ a1_21_turn_to_0_ 290))
     (<= a1_24_stop a1_23_move_1_)
     (<= a1_24_stop a1_4_race_end)
     (<= a1_24_stop a1_6_race_end)
     (or (= a1_24_stop a1_23_move_1_)
         (= a1_24_stop a1_4_race_end)
         (= a1_24_stop a1_6_race_end))
     (>= a1_25_turn_to_180_ (+ a1_23_move_1_ 1))
     (<= a1_25_turn_to_180_ (+ a1_23_move_1_ 217))
     (<= a1_26_stop a1_25_turn_to_180_)
     (<= a1_26_stop a1_4_race_end)
     (<= a1_26_stop a1_6_race_end)
     (or (= a1_26_stop a1_25_turn_to_180_)
         (= a1_26_stop a1_4_race_end)
         (= a1_26_stop a1_6_race_end))
     (>= a1_27_move_1_ (+ a1_25_turn_to_180_ 195))
     (<= a1_27_move_1_ (+ a1_25_turn_to_180_ 290))
     (<= a1_28_stop a1_27_move_1_)
     (<= a1_28_stop a1_4_race_end)
     (<= a1_28_stop a1_6_race_end)
     (or (= a1_28_stop a1_27_move_1_)
         (= a1_28_stop a1_4_race_end)
         (= a1_28_stop a1_6_race_end))
     (>= a1_29_turn_to_0_ (+ a1_27_move_1_ 1))
     (<= a1_29_turn_to_0_ (+ a1_27_move_1_ 217))
     (<= a1_30_stop a1_29_turn_to_0_)
     (<= a1_30_stop a1_4_race_end)
     (<= a1_30_stop a1_6_race_end)
     (or (= a1_30_stop a1_29_turn_to_0_)
         (= a1_30_stop a1_4_race_end)
         (= a1_30_stop a1_6_race_end))
     (>= a1_31_move_1_ (+ a1_29_turn_to_0_ 195))
     (<= a1_31_move_1_ (+ a1_29_turn_to_0_ 290))
     (<= a1_32_stop a1_31_move_1_)
     (<= a1_32_stop a1_4_race_end)
     (<= a1_32_stop a1_6_race_end)
     (or (= a1_32_stop a1_31_move_1_)
         (= a1_32_stop a1_4_race_end)
         (= a1_32_stop a1_6_race_end))
     (>= a1_33_turn_to_180_ (+ a1_31_move_1_ 1))
     (<= a1_33_turn_to_180_ (+ a1_31_move_1_ 217))
     (<= a1_34_stop a1_33_turn_to_180_)
     (<= a1_34_stop a1_4_race_end)
     (<= a1_34_stop a1_6_race_end)
     (or (= a1_34_stop a1_33_turn_to_180_)
         (= a1_34_stop a1_4_race_end)
         (= a1_34_stop a1_6_race_end))
     (>= a1_35_move_1_ (+ a1_33_turn_to_180_ 195))
     (<= a1_35_move_1_ (+ a1_33_turn_to_180_ 290))
     (<= a1_36_stop a1_35_move_1_)
     (<= a1_36_stop a1_4_race_end)
     (<= a1_36_stop a1_6_race_end)
     (or (= a1_36_stop a1_35_move_1_)
         (= a1_36_stop a1_4_race_end)
         (= a1_36_stop a1_6_race_end))
     (>= a1_37_turn_to_0_ (+ a1_35_move_1_ 1))
     (<= a1_37_turn_to_0_ (+ a1_35_move_1_ 217))
     (<= a1_38_stop a1_37_turn_to_0_)
     (<= a1_38_stop a1_4_race_end)
     (<= a1_38_stop a1_6_race_end)
     (or (= a1_38_stop a1_37_turn_to_0_)
         (= a1_38_stop a1_4_race_end)
         (= a1_38_stop a1_6_race_end))
     (>= a1_39_move_1_ (+ a1_37_turn_to_0_ 195))
     (<= a1_39_move_1_ (+ a1_37_turn_to_0_ 290))
     (<= a1_40_stop a1_39_move_1_)
     (<= a1_40_stop a1_4_race_end)
     (<= a1_40_stop a1_6_race_end)
     (or (= a1_40_stop a1_39_move_1_)
         (= a1_40_stop a1_4_race_end)
         (= a1_40_stop a1_6_race_end))
     (>= a1_41_turn_to_180_ (+ a1_39_move_1_ 1))
     (<= a1_41_turn_to_180_ (+ a1_39_move_1_ 217))
     (<= a1_42_stop a1_41_turn_to_180_)
     (<= a1_42_stop a1_4_race_end)
     (<= a1_42_stop a1_6_race_end)
     (or (= a1_42_stop a1_41_turn_to_180_)
         (= a1_42_stop a1_4_race_end)
         (= a1_42_stop a1_6_race_end))
     (>= a1_43_move_1_ (+ a1_41_turn_to_180_ 195))
     (<= a1_43_move_1_ (+ a1_41_turn_to_180_ 290))
     (<= a1_44_stop a1_43_move_1_)
     (<= a1_44_stop a1_4_race_end)
     (<= a1_44_stop a1_6_race_end)
     (or (= a1_44_stop a1_43_move_1_)
         (= a1_44_stop a1_4_race_end)
         (= a1_44_stop a1_6_race_end))
     (>= a1_45_turn_to_0_ (+ a1_43_move_1_ 1))
     (<= a1_45_turn_to_0_ (+ a1_43_move_1_ 217))
     (<= a1_46_stop a1_45_turn_to_0_)
     (<= a1_46_stop a1_4_race_end)
     (<= a1_46_stop a1_6_race_end)
     (or (= a1_46_stop a1_45_turn_to_0_)
         (= a1_46_stop a1_4_race_end)
         (= a1_46_stop a1_6_race_end))
     (>= a1_47_move_1_ (+ a1_45_turn_to_0_ 195))
     (<= a1_47_move_1_ (+ a1_45_turn_to_0_ 290))
     (<= a1_48_stop a1_47_move_1_)
     (<= a1_48_stop a1_4_race_end)
     (<= a1_48_stop a1_6_race_end)
     (or (= a1_48_stop a1_47_move_1_)
         (= a1_48_stop a1_4_race_end)
         (= a1_48_stop a1_6_race_end))
     (>= a1_49_turn_to_180_ (+ a1_47_move_1_ 1))
     (<= a1_49_turn_to_180_ (+ a1_47_move_1_ 217))
     (<= a1_50_stop a1_49_turn_to_180_)
     (<= a1_50_stop a1_4_race_end)
     (<= a1_50_stop a1_6_race_end)
     (or (= a1_50_stop a1_49_turn_to_180_)
         (= a1_50_stop a1_4_race_end)
         (= a1_50_stop a1_6_race_end))
     (>= a1_51_move_1_ (+ a1_49_turn_to_180_ 195))
     (<= a1_51_move_1_ (+ a1_49_turn_to_180_ 290))
     (<= a1_52_stop a1_51_move_1_)
     (<= a1_52_stop a1_4_race_end)
     (<= a1_52_stop a1_6_race_end)
     (or (= a1_52_stop a1_51_move_1_)
         (= a1_52_stop a1_4_race_end)
         (= a1_52_stop a1_6_race_end))
     (>= a1_53_turn_to_0_ (+ a1_51_move_1_ 1))
     (<= a1_53_turn_to_0_ (+ a1_51_move_1_ 217))
     (<= a1_54_stop a1_53_turn_to_0_)
     (<= a1_54_stop a1_4_race_end)
     (<= a1_54_stop a1_6_race_end)
     (or (= a1_54_stop a1_53_turn_to_0_)
         (= a1_54_stop a1_4_race_end)
         (= a1_54_stop a1_6_race_end))
     (>= a1_55_move_1_ (+ a1_53_turn_to_0_ 195))
     (<= a1_55_move_1_ (+ a1_53_turn_to_0_ 290))
     (<= a1_56_stop a1_55_move_1_)
     (<= a1_56_stop a1_4_race_end)
     (<= a1_56_stop a1_6_race_end)
     (or (= a1_56_stop a1_55_move_1_)
         (= a1_56_stop a1_4_race_end)
         (= a1_56_stop a1_6_race_end))
     (>= a1_57_turn_to_180_ (+ a1_55_move_1_ 1))
     (<= a1_57_turn_to_180_ (+ a1_55_move_1_ 217))
     (<= a1_58_stop a1_57_turn_to_180_)
     (<= a1_58_stop a1_4_race_end)
     (<= a1_58_stop a1_6_race_end)
     (or (= a1_58_stop a1_57_turn_to_180_)
         (= a1_58_stop a1_4_race_end)
         (= a1_58_stop a1_6_race_end))
     (>= a1_59_move_1_ (+ a1_57_turn_to_180_ 195))
     (<= a1_59_move_1_ (+ a1_57_turn_to_180_ 290))
     (<= a1_60_stop a1_59_move_1_)
     (<= a1_60_stop a1_4_race_end)
     (<= a1_60_stop a1_6_race_end)
     (or (= a1_60_stop a1_59_move_1_)
         (= a1_60_stop a1_4_race_end)
         (= a1_60_stop a1_6_race_end))
     (>= a1_61_turn_to_0_ (+ a1_59_move_1_ 1))
     (<= a1_61_turn_to_0_ (+ a1_59_move_1_ 217))
     (<= a1_62_stop a1_61_turn_to_0_)
     (<= a1_62_stop a1_4_race_end)
     (<= a1_62_stop a1_6_race_end)
     (or (= a1_62_stop a1_61_turn_to_0_)
         (= a1_62_stop a1_4_race_end)
         (= a1_62_stop a1_6_race_end))
     (>= a1_63_move_1_ (+ a1_61_turn_to_0_ 195))
     (<= a1_63_move_1_ (+ a1_61_turn_to_0_ 290))
     (<= a1_64_stop a1_63_move_1_)
     (<= a1_64_stop a1_4_race_end)
     (<= a1_64_stop a1_6_race_end)
     (or (= a1_64_stop a1_63_move_1_)
         (= a1_64_stop a1_4_race_end)
         (= a1_64_stop a1_6_race_end))
     (>= a1_65_turn_to_180_ (+ a1_63_move_1_ 1))
     (<= a1_65_turn_to_180_ (+ a1_63_move_1_ 217))
     (<= a1_66_stop a1_65_turn_to_180_)
     (<= a1_66_stop a1_4_race_end)
     (<= a1_66_stop a1_6_race_end)
     (or (= a1_66_stop a1_65_turn_to_180_)
         (= a1_66_stop a1_4_race_end)
         (= a1_66_stop a1_6_race_end))
     (>= a1_67_move_1_ (+ a1_65_turn_to_180_ 195))
     (<= a1_67_move_1_ (+ a1_65_turn_to_180_ 290))
     (<= a1_68_stop a1_67_move_1_)
     (<= a1_68_stop a1_4_race_end)
     (<= a1_68_stop a1_6_race_end)
     (or (= a1_68_stop a1_67_move_1_)
         (= a1_68_stop a1_4_race_end)
         (= a1_68_stop a1_6_race_end))
     (>= a1_69_turn_to_0_ (+ a1_67_move_1_ 1))
     (<= a1_69_turn_to_0_ (+ a1_67_move_1_ 217))
     (<= a1_70_stop a1_69_turn_to_0_)
     (<= a1_70_stop a1_4_race_end)
     (<= a1_70_stop a1_6_race_end)
     (or (= a1_70_stop a1_69_turn_to_0_)
         (= a1_70_stop a1_4_race_end)
         (= a1_70_stop a1_6_race_end))
     (>= a1_71_move_1_ (+ a1_69_turn_to_0_ 195))
     (<= a1_71_move_1_ (+ a1_69_turn_to_0_ 290))
     (<= a1_72_stop a1_71_move_1_)
     (<= a1_72_stop a1_4_race_end)
     (<= a1_72_stop a1_6_race_end)
     (or (= a1_72_stop a1_71_move_1_)
         (= a1_72_stop a1_4_race_end)
         (= a1_72_stop a1_6_race_end))
     (= a1_6_race_end a1_7_till)
     (= a1_4_race_end a1_5_time_limit_30_)
     (>= a1_6_race_end a1_4_race_end)
     (= a1_1_race_end a1_4_race_end)
     (> a1_2_till a1_1_race_end)))

; alternative 2 of 4
;   #1 till (line 80, branch p1.body > p2.0): [0, a2_2_till), window 1..
;   #2 time_limit(30) (line 71, branch p1.body > p2.1 > p3.0): [0, a2_4_time_limit_30_) (active until a2_5_stop), window 3000..3000
;   #3 till (line 69, branch p1.body > p2.1 > p3.1 > p4.0): [0, a2_7_till) (active until a2_8_stop), window 1..
;   #4 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [0, a2_9_turn_to_180_) (active until a2_10_stop), window 1..217, claims base.steer+base.throttle
;   #5 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a2_9_turn_to_180_, a2_11_move_1_) (active until a2_12_stop), window 195..290, claims base.steer+base.throttle
;   #6 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a2_11_move_1_, a2_13_turn_to_0_) (active until a2_14_stop), window 1..217, claims base.steer+base.throttle
;   #7 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a2_13_turn_to_0_, a2_15_move_1_) (active until a2_16_stop), window 195..290, claims base.steer+base.throttle
;   #8 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a2_15_move_1_, a2_17_turn_to_180_) (active until a2_18_stop), window 1..217, claims base.steer+base.throttle
;   #9 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a2_17_turn_to_180_, a2_19_move_1_) (active until a2_20_stop), window 195..290, claims base.steer+base.throttle
;   #10 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a2_19_move_1_, a2_21_turn_to_0_) (active until a2_22_stop), window 1..217, claims base.steer+base.throttle
;   #11 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a2_21_turn_to_0_, a2_23_move_1_) (active until a2_24_stop), window 195..290, claims base.steer+base.throttle
;   #12 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a2_23_move_1_, a2_25_turn_to_180_) (active until a2_26_stop), window 1..217, claims base.steer+base.throttle
;   #13 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a2_25_turn_to_180_, a2_27_move_1_) (active until a2_28_stop), window 195..290, claims base.steer+base.throttle
;   #14 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a2_27_move_1_, a2_29_turn_to_0_) (active until a2_30_stop), window 1..217, claims base.steer+base.throttle
;   #15 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a2_29_turn_to_0_, a2_31_move_1_) (active until a2_32_stop), window 195..290, claims base.steer+base.throttle
;   #16 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a2_31_move_1_, a2_33_turn_to_180_) (active until a2_34_stop), window 1..217, claims base.steer+base.throttle
;   #17 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a2_33_turn_to_180_, a2_35_move_1_) (active until a2_36_stop), window 195..290, claims base.steer+base.throttle
;   #18 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a2_35_move_1_, a2_37_turn_to_0_) (active until a2_38_stop), window 1..217, claims base.steer+base.throttle
;   #19 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a2_37_turn_to_0_, a2_39_move_1_) (active until a2_40_stop), window 195..290, claims base.steer+base.throttle
;   #20 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a2_39_move_1_, a2_41_turn_to_180_) (active until a2_42_stop), window 1..217, claims base.steer+base.throttle
;   #21 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a2_41_turn_to_180_, a2_43_move_1_) (active until a2_44_stop), window 195..290, claims base.steer+base.throttle
;   #22 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a2_43_move_1_, a2_45_turn_to_0_) (active until a2_46_stop), window 1..217, claims base.steer+base.throttle
;   #23 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a2_45_turn_to_0_, a2_47_move_1_) (active until a2_48_stop), window 195..290, claims base.steer+base.throttle
;   #24 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a2_47_move_1_, a2_49_turn_to_180_) (active until a2_50_stop), window 1..217, claims base.steer+base.throttle
;   #25 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a2_49_turn_to_180_, a2_51_move_1_) (active until a2_52_stop), window 195..290, claims base.steer+base.throttle
;   #26 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a2_51_move_1_, a2_53_turn_to_0_) (active until a2_54_stop), window 1..217, claims base.steer+base.throttle
;   #27 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a2_53_turn_to_0_, a2_55_move_1_) (active until a2_56_stop), window 195..290, claims base.steer+base.throttle
;   #28 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a2_55_move_1_, a2_57_turn_to_180_) (active until a2_58_stop), window 1..217, claims base.steer+base.throttle
;   #29 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a2_57_turn_to_180_, a2_59_move_1_) (active until a2_60_stop), window 195..290, claims base.steer+base.throttle
;   #30 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a2_59_move_1_, a2_61_turn_to_0_) (active until a2_62_stop), window 1..217, claims base.steer+base.throttle
;   #31 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a2_61_turn_to_0_, a2_63_move_1_) (active until a2_64_stop), window 195..290, claims base.steer+base.throttle
;   #32 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a2_63_move_1_, a2_65_turn_to_180_) (active until a2_66_stop), window 1..217, claims base.steer+base.throttle
;   #33 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a2_65_turn_to_180_, a2_67_move_1_) (active until a2_68_stop), window 195..290, claims base.steer+base.throttle
;   #34 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a2_67_move_1_, a2_69_turn_to_0_) (active until a2_70_stop), window 1..217, claims base.steer+base.throttle
;   #35 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a2_69_turn_to_0_, a2_71_move_1_) (active until a2_72_stop), window 195..290, claims base.steer+base.throttle
;   #36 move(<result in [-0.2, 1.8]>) (line 74, branch p1.body > p2.1): [a2_3_race_end, a2_73_move__result_in___0_2__1) (active until a2_74_stop), window 1..450, claims base.steer+base.throttle
;   the task ends at tick a2_1_race_end
(define-fun alt_2 () Bool
 (and (>= a2_2_till (+ 0 1))
     (>= a2_4_time_limit_30_ (+ 0 3000))
     (<= a2_4_time_limit_30_ (+ 0 3000))
     (<= a2_5_stop a2_4_time_limit_30_)
     (<= a2_5_stop a2_1_race_end)
     (<= a2_5_stop a2_3_race_end)
     (or (= a2_5_stop a2_4_time_limit_30_)
         (= a2_5_stop a2_1_race_end)
         (= a2_5_stop a2_3_race_end))
     (>= a2_7_till (+ 0 1))
     (<= a2_8_stop a2_7_till)
     (<= a2_8_stop a2_1_race_end)
     (or (= a2_8_stop a2_7_till) (= a2_8_stop a2_1_race_end))
     (>= a2_9_turn_to_180_ (+ 0 1))
     (<= a2_9_turn_to_180_ (+ 0 217))
     (<= a2_10_stop a2_9_turn_to_180_)
     (<= a2_10_stop a2_1_race_end)
     (<= a2_10_stop a2_6_race_end)
     (or (= a2_10_stop a2_9_turn_to_180_)
         (= a2_10_stop a2_1_race_end)
         (= a2_10_stop a2_6_race_end))
     (>= a2_11_move_1_ (+ a2_9_turn_to_180_ 195))
     (<= a2_11_move_1_ (+ a2_9_turn_to_180_ 290))
     (<= a2_12_stop a2_11_move_1_)
     (<= a2_12_stop a2_1_race_end)
     (<= a2_12_stop a2_6_race_end)
     (or (= a2_12_stop a2_11_move_1_)
         (= a2_12_stop a2_1_race_end)
         (= a2_12_stop a2_6_race_end))
     (>= a2_13_turn_to_0_ (+ a2_11_move_1_ 1))
     (<= a2_13_turn_to_0_ (+ a2_11_move_1_ 217))
     (<= a2_14_stop a2_13_turn_to_0_)
     (<= a2_14_stop a2_1_race_end)
     (<= a2_14_stop a2_6_race_end)
     (or (= a2_14_stop a2_13_turn_to_0_)
         (= a2_14_stop a2_1_race_end)
         (= a2_14_stop a2_6_race_end))
     (>= a2_15_move_1_ (+ a2_13_turn_to_0_ 195))
     (<= a2_15_move_1_ (+ a2_13_turn_to_0_ 290))
     (<= a2_16_stop a2_15_move_1_)
     (<= a2_16_stop a2_1_race_end)
     (<= a2_16_stop a2_6_race_end)
     (or (= a2_16_stop a2_15_move_1_)
         (= a2_16_stop a2_1_race_end)
         (= a2_16_stop a2_6_race_end))
     (>= a2_17_turn_to_180_ (+ a2_15_move_1_ 1))
     (<= a2_17_turn_to_180_ (+ a2_15_move_1_ 217))
     (<= a2_18_stop a2_17_turn_to_180_)
     (<= a2_18_stop a2_1_race_end)
     (<= a2_18_stop a2_6_race_end)
     (or (= a2_18_stop a2_17_turn_to_180_)
         (= a2_18_stop a2_1_race_end)
         (= a2_18_stop a2_6_race_end))
     (>= a2_19_move_1_ (+ a2_17_turn_to_180_ 195))
     (<= a2_19_move_1_ (+ a2_17_turn_to_180_ 290))
     (<= a2_20_stop a2_19_move_1_)
     (<= a2_20_stop a2_1_race_end)
     (<= a2_20_stop a2_6_race_end)
     (or (= a2_20_stop a2_19_move_1_)
         (= a2_20_stop a2_1_race_end)
         (= a2_20_stop a2_6_race_end))
     (>= a2_21_turn_to_0_ (+ a2_19_move_1_ 1))
     (<= a2_21_turn_to_0_ (+ a2_19_move_1_ 217))
     (<= a2_22_stop a2_21_turn_to_0_)
     (<= a2_22_stop a2_1_race_end)
     (<= a2_22_stop a2_6_race_end)
     (or (= a2_22_stop a2_21_turn_to_0_)
         (= a2_22_stop a2_1_race_end)
         (= a2_22_stop a2_6_race_end))
     (>= a2_23_move_1_ (+ a2_21_turn_to_0_ 195))
     (<= a2_23_move_1_ (+ a2_21_turn_to_0_ 290))
     (<= a2_24_stop a2_23_move_1_)
     (<= a2_24_stop a2_1_race_end)
     (<= a2_24_stop a2_6_race_end)
     (or (= a2_24_stop a2_23_move_1_)
         (= a2_24_stop a2_1_race_end)
         (= a2_24_stop a2_6_race_end))
     (>= a2_25_turn_to_180_ (+ a2_23_move_1_ 1))
     (<= a2_25_turn_to_180_ (+ a2_23_move_1_ 217))
     (<= a2_26_stop a2_25_turn_to_180_)
     (<= a2_26_stop a2_1_race_end)
     (<= a2_26_stop a2_6_race_end)
     (or (= a2_26_stop a2_25_turn_to_180_)
         (= a2_26_stop a2_1_race_end)
         (= a2_26_stop a2_6_race_end))
     (>= a2_27_move_1_ (+ a2_25_turn_to_180_ 195))
     (<= a2_27_move_1_ (+ a2_25_turn_to_180_ 290))
     (<= a2_28_stop a2_27_move_1_)
     (<= a2_28_stop a2_1_race_end)
     (<= a2_28_stop a2_6_race_end)
     (or (= a2_28_stop a2_27_move_1_)
         (= a2_28_stop a2_1_race_end)
         (= a2_28_stop a2_6_race_end))
     (>= a2_29_turn_to_0_ (+ a2_27_move_1_ 1))
     (<= a2_29_turn_to_0_ (+ a2_27_move_1_ 217))
     (<= a2_30_stop a2_29_turn_to_0_)
     (<= a2_30_stop a2_1_race_end)
     (<= a2_30_stop a2_6_race_end)
     (or (= a2_30_stop a2_29_turn_to_0_)
         (= a2_30_stop a2_1_race_end)
         (= a2_30_stop a2_6_race_end))
     (>= a2_31_move_1_ (+ a2_29_turn_to_0_ 195))
     (<= a2_31_move_1_ (+ a2_29_turn_to_0_ 290))
     (<= a2_32_stop a2_31_move_1_)
     (<= a2_32_stop a2_1_race_end)
     (<= a2_32_stop a2_6_race_end)
     (or (= a2_32_stop a2_31_move_1_)
         (= a2_32_stop a2_1_race_end)
         (= a2_32_stop a2_6_race_end))
     (>= a2_33_turn_to_180_ (+ a2_31_move_1_ 1))
     (<= a2_33_turn_to_180_ (+ a2_31_move_1_ 217))
     (<= a2_34_stop a2_33_turn_to_180_)
     (<= a2_34_stop a2_1_race_end)
     (<= a2_34_stop a2_6_race_end)
     (or (= a2_34_stop a2_33_turn_to_180_)
         (= a2_34_stop a2_1_race_end)
         (= a2_34_stop a2_6_race_end))
     (>= a2_35_move_1_ (+ a2_33_turn_to_180_ 195))
     (<= a2_35_move_1_ (+ a2_33_turn_to_180_ 290))
     (<= a2_36_stop a2_35_move_1_)
     (<= a2_36_stop a2_1_race_end)
     (<= a2_36_stop a2_6_race_end)
     (or (= a2_36_stop a2_35_move_1_)
         (= a2_36_stop a2_1_race_end)
         (= a2_36_stop a2_6_race_end))
     (>= a2_37_turn_to_0_ (+ a2_35_move_1_ 1))
     (<= a2_37_turn_to_0_ (+ a2_35_move_1_ 217))
     (<= a2_38_stop a2_37_turn_to_0_)
     (<= a2_38_stop a2_1_race_end)
     (<= a2_38_stop a2_6_race_end)
     (or (= a2_38_stop a2_37_turn_to_0_)
         (= a2_38_stop a2_1_race_end)
         (= a2_38_stop a2_6_race_end))
     (>= a2_39_move_1_ (+ a2_37_turn_to_0_ 195))
     (<= a2_39_move_1_ (+ a2_37_turn_to_0_ 290))
     (<= a2_40_stop a2_39_move_1_)
     (<= a2_40_stop a2_1_race_end)
     (<= a2_40_stop a2_6_race_end)
     (or (= a2_40_stop a2_39_move_1_)
         (= a2_40_stop a2_1_race_end)
         (= a2_40_stop a2_6_race_end))
     (>= a2_41_turn_to_180_ (+ a2_39_move_1_ 1))
     (<= a2_41_turn_to_180_ (+ a2_39_move_1_ 217))
     (<= a2_42_stop a2_41_turn_to_180_)
     (<= a2_42_stop a2_1_race_end)
     (<= a2_42_stop a2_6_race_end)
     (or (= a2_42_stop a2_41_turn_to_180_)
         (= a2_42_stop a2_1_race_end)
         (= a2_42_stop a2_6_race_end))
     (>= a2_43_move_1_ (+ a2_41_turn_to_180_ 195))
     (<= a2_43_move_1_ (+ a2_41_turn_to_180_ 290))
     (<= a2_44_stop a2_43_move_1_)
     (<= a2_44_stop a2_1_race_end)
     (<= a2_44_stop a2_6_race_end)
     (or (= a2_44_stop a2_43_move_1_)
         (= a2_44_stop a2_1_race_end)
         (= a2_44_stop a2_6_race_end))
     (>= a2_45_turn_to_0_ (+ a2_43_move_1_ 1))
     (<= a2_45_turn_to_0_ (+ a2_43_move_1_ 217))
     (<= a2_46_stop a2_45_turn_to_0_)
     (<= a2_46_stop a2_1_race_end)
     (<= a2_46_stop a2_6_race_end)
     (or (= a2_46_stop a2_45_turn_to_0_)
         (= a2_46_stop a2_1_race_end)
         (= a2_46_stop a2_6_race_end))
     (>= a2_47_move_1_ (+ a2_45_turn_to_0_ 195))
     (<= a2_47_move_1_ (+ a2_45_turn_to_0_ 290))
     (<= a2_48_stop a2_47_move_1_)
     (<= a2_48_stop a2_1_race_end)
     (<= a2_48_stop a2_6_race_end)
     (or (= a2_48_stop a2_47_move_1_)
         (= a2_48_stop a2_1_race_end)
         (= a2_48_stop a2_6_race_end))
     (>= a2_49_turn_to_180_ (+ a2_47_move_1_ 1))
     (<= a2_49_turn_to_180_ (+ a2_47_move_1_ 217))
     (<= a2_50_stop a2_49_turn_to_180_)
     (<= a2_50_stop a2_1_race_end)
     (<= a2_50_stop a2_6_race_end)
     (or (= a2_50_stop a2_49_turn_to_180_)
         (= a2_50_stop a2_1_race_end)
         (= a2_50_stop a2_6_race_end))
     (>= a2_51_move_1_ (+ a2_49_turn_to_180_ 195))
     (<= a2_51_move_1_ (+ a2_49_turn_to_180_ 290))
     (<= a2_52_stop a2_51_move_1_)
     (<= a2_52_stop a2_1_race_end)
     (<= a2_52_stop a2_6_race_end)
     (or (= a2_52_stop a2_51_move_1_)
         (= a2_52_stop a2_1_race_end)
         (= a2_52_stop a2_6_race_end))
     (>= a2_53_turn_to_0_ (+ a2_51_move_1_ 1))
     (<= a2_53_turn_to_0_ (+ a2_51_move_1_ 217))
     (<= a2_54_stop a2_53_turn_to_0_)
     (<= a2_54_stop a2_1_race_end)
     (<= a2_54_stop a2_6_race_end)
     (or (= a2_54_stop a2_53_turn_to_0_)
         (= a2_54_stop a2_1_race_end)
         (= a2_54_stop a2_6_race_end))
     (>= a2_55_move_1_ (+ a2_53_turn_to_0_ 195))
     (<= a2_55_move_1_ (+ a2_53_turn_to_0_ 290))
     (<= a2_56_stop a2_55_move_1_)
     (<= a2_56_stop a2_1_race_end)
     (<= a2_56_stop a2_6_race_end)
     (or (= a2_56_stop a2_55_move_1_)
         (= a2_56_stop a2_1_race_end)
         (= a2_56_stop a2_6_race_end))
     (>= a2_57_turn_to_180_ (+ a2_55_move_1_ 1))
     (<= a2_57_turn_to_180_ (+ a2_55_move_1_ 217))
     (<= a2_58_stop a2_57_turn_to_180_)
     (<= a2_58_stop a2_1_race_end)
     (<= a2_58_stop a2_6_race_end)
     (or (= a2_58_stop a2_57_turn_to_180_)
         (= a2_58_stop a2_1_race_end)
         (= a2_58_stop a2_6_race_end))
     (>= a2_59_move_1_ (+ a2_57_turn_to_180_ 195))
     (<= a2_59_move_1_ (+ a2_57_turn_to_180_ 290))
     (<= a2_60_stop a2_59_move_1_)
     (<= a2_60_stop a2_1_race_end)
     (<= a2_60_stop a2_6_race_end)
     (or (= a2_60_stop a2_59_move_1_)
         (= a2_60_stop a2_1_race_end)
         (= a2_60_stop a2_6_race_end))
     (>= a2_61_turn_to_0_ (+ a2_59_move_1_ 1))
     (<= a2_61_turn_to_0_ (+ a2_59_move_1_ 217))
     (<= a2_62_stop a2_61_turn_to_0_)
     (<= a2_62_stop a2_1_race_end)
     (<= a2_62_stop a2_6_race_end)
     (or (= a2_62_stop a2_61_turn_to_0_)
         (= a2_62_stop a2_1_race_end)
         (= a2_62_stop a2_6_race_end))
     (>= a2_63_move_1_ (+ a2_61_turn_to_0_ 195))
     (<= a2_63_move_1_ (+ a2_61_turn_to_0_ 290))
     (<= a2_64_stop a2_63_move_1_)
     (<= a2_64_stop a2_1_race_end)
     (<= a2_64_stop a2_6_race_end)
     (or (= a2_64_stop a2_63_move_1_)
         (= a2_64_stop a2_1_race_end)
         (= a2_64_stop a2_6_race_end))
     (>= a2_65_turn_to_180_ (+ a2_63_move_1_ 1))
     (<= a2_65_turn_to_180_ (+ a2_63_move_1_ 217))
     (<= a2_66_stop a2_65_turn_to_180_)
     (<= a2_66_stop a2_1_race_end)
     (<= a2_66_stop a2_6_race_end)
     (or (= a2_66_stop a2_65_turn_to_180_)
         (= a2_66_stop a2_1_race_end)
         (= a2_66_stop a2_6_race_end))
     (>= a2_67_move_1_ (+ a2_65_turn_to_180_ 195))
     (<= a2_67_move_1_ (+ a2_65_turn_to_180_ 290))
     (<= a2_68_stop a2_67_move_1_)
     (<= a2_68_stop a2_1_race_end)
     (<= a2_68_stop a2_6_race_end)
     (or (= a2_68_stop a2_67_move_1_)
         (= a2_68_stop a2_1_race_end)
         (= a2_68_stop a2_6_race_end))
     (>= a2_69_turn_to_0_ (+ a2_67_move_1_ 1))
     (<= a2_69_turn_to_0_ (+ a2_67_move_1_ 217))
     (<= a2_70_stop a2_69_turn_to_0_)
     (<= a2_70_stop a2_1_race_end)
     (<= a2_70_stop a2_6_race_end)
     (or (= a2_70_stop a2_69_turn_to_0_)
         (= a2_70_stop a2_1_race_end)
         (= a2_70_stop a2_6_race_end))
     (>= a2_71_move_1_ (+ a2_69_turn_to_0_ 195))
     (<= a2_71_move_1_ (+ a2_69_turn_to_0_ 290))
     (<= a2_72_stop a2_71_move_1_)
     (<= a2_72_stop a2_1_race_end)
     (<= a2_72_stop a2_6_race_end)
     (or (= a2_72_stop a2_71_move_1_)
         (= a2_72_stop a2_1_race_end)
         (= a2_72_stop a2_6_race_end))
     (= a2_6_race_end a2_7_till)
     (= a2_3_race_end a2_6_race_end)
     (> a2_4_time_limit_30_ a2_3_race_end)
     (>= a2_73_move__result_in___0_2__1 (+ a2_3_race_end 1))
     (<= a2_73_move__result_in___0_2__1 (+ a2_3_race_end 450))
     (<= a2_74_stop a2_73_move__result_in___0_2__1)
     (<= a2_74_stop a2_1_race_end)
     (or (= a2_74_stop a2_73_move__result_in___0_2__1)
         (= a2_74_stop a2_1_race_end))
     (= a2_1_race_end a2_2_till)
     (>= a2_73_move__result_in___0_2__1 a2_1_race_end)))

; alternative 3 of 4
;   #1 till (line 80, branch p1.body > p2.0): [0, a3_2_till) (active until a3_3_stop), window 1..
;   #2 time_limit(30) (line 71, branch p1.body > p2.1 > p3.0): [0, a3_5_time_limit_30_) (active until a3_6_stop), window 3000..3000
;   #3 till (line 69, branch p1.body > p2.1 > p3.1 > p4.0): [0, a3_8_till), window 1..
;   #4 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [0, a3_9_turn_to_180_) (active until a3_10_stop), window 1..217, claims base.steer+base.throttle
;   #5 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a3_9_turn_to_180_, a3_11_move_1_) (active until a3_12_stop), window 195..290, claims base.steer+base.throttle
;   #6 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a3_11_move_1_, a3_13_turn_to_0_) (active until a3_14_stop), window 1..217, claims base.steer+base.throttle
;   #7 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a3_13_turn_to_0_, a3_15_move_1_) (active until a3_16_stop), window 195..290, claims base.steer+base.throttle
;   #8 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a3_15_move_1_, a3_17_turn_to_180_) (active until a3_18_stop), window 1..217, claims base.steer+base.throttle
;   #9 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a3_17_turn_to_180_, a3_19_move_1_) (active until a3_20_stop), window 195..290, claims base.steer+base.throttle
;   #10 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a3_19_move_1_, a3_21_turn_to_0_) (active until a3_22_stop), window 1..217, claims base.steer+base.throttle
;   #11 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a3_21_turn_to_0_, a3_23_move_1_) (active until a3_24_stop), window 195..290, claims base.steer+base.throttle
;   #12 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a3_23_move_1_, a3_25_turn_to_180_) (active until a3_26_stop), window 1..217, claims base.steer+base.throttle
;   #13 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a3_25_turn_to_180_, a3_27_move_1_) (active until a3_28_stop), window 195..290, claims base.steer+base.throttle
;   #14 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a3_27_move_1_, a3_29_turn_to_0_) (active until a3_30_stop), window 1..217, claims base.steer+base.throttle
;   #15 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a3_29_turn_to_0_, a3_31_move_1_) (active until a3_32_stop), window 195..290, claims base.steer+base.throttle
;   #16 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a3_31_move_1_, a3_33_turn_to_180_) (active until a3_34_stop), window 1..217, claims base.steer+base.throttle
;   #17 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a3_33_turn_to_180_, a3_35_move_1_) (active until a3_36_stop), window 195..290, claims base.steer+base.throttle
;   #18 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a3_35_move_1_, a3_37_turn_to_0_) (active until a3_38_stop), window 1..217, claims base.steer+base.throttle
;   #19 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a3_37_turn_to_0_, a3_39_move_1_) (active until a3_40_stop), window 195..290, claims base.steer+base.throttle
;   #20 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a3_39_move_1_, a3_41_turn_to_180_) (active until a3_42_stop), window 1..217, claims base.steer+base.throttle
;   #21 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a3_41_turn_to_180_, a3_43_move_1_) (active until a3_44_stop), window 195..290, claims base.steer+base.throttle
;   #22 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a3_43_move_1_, a3_45_turn_to_0_) (active until a3_46_stop), window 1..217, claims base.steer+base.throttle
;   #23 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a3_45_turn_to_0_, a3_47_move_1_) (active until a3_48_stop), window 195..290, claims base.steer+base.throttle
;   #24 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a3_47_move_1_, a3_49_turn_to_180_) (active until a3_50_stop), window 1..217, claims base.steer+base.throttle
;   #25 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a3_49_turn_to_180_, a3_51_move_1_) (active until a3_52_stop), window 195..290, claims base.steer+base.throttle
;   #26 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a3_51_move_1_, a3_53_turn_to_0_) (active until a3_54_stop), window 1..217, claims base.steer+base.throttle
;   #27 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a3_53_turn_to_0_, a3_55_move_1_) (active until a3_56_stop), window 195..290, claims base.steer+base.throttle
;   #28 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a3_55_move_1_, a3_57_turn_to_180_) (active until a3_58_stop), window 1..217, claims base.steer+base.throttle
;   #29 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a3_57_turn_to_180_, a3_59_move_1_) (active until a3_60_stop), window 195..290, claims base.steer+base.throttle
;   #30 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a3_59_move_1_, a3_61_turn_to_0_) (active until a3_62_stop), window 1..217, claims base.steer+base.throttle
;   #31 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a3_61_turn_to_0_, a3_63_move_1_) (active until a3_64_stop), window 195..290, claims base.steer+base.throttle
;   #32 turn_to(180) (line 59, branch p1.body > p2.1 > p3.1 > p4.1): [a3_63_move_1_, a3_65_turn_to_180_) (active until a3_66_stop), window 1..217, claims base.steer+base.throttle
;   #33 move(1) (line 60, branch p1.body > p2.1 > p3.1 > p4.1): [a3_65_turn_to_180_, a3_67_move_1_) (active until a3_68_stop), window 195..290, claims base.steer+base.throttle
;   #34 turn_to(0) (line 61, branch p1.body > p2.1 > p3.1 > p4.1): [a3_67_move_1_, a3_69_turn_to_0_) (active until a3_70_stop), window 1..217, claims base.steer+base.throttle
;   #35 move(1) (line 62, branch p1.body > p2.1 > p3.1 > p4.1): [a3_69_turn_to_0_, a3_71_move_1_) (active until a3_72_stop), window 195..290, claims base.steer+base.throttle
;   #36 move(<result in [-0.2, 1.8]>) (line 74, branch p1.body > p2.1): [a3_4_race_end, a3_73_move__result_in___0_2__1), window 1..450, claims base.steer+base.throttle
;   the task ends at tick a3_1_race_end
(define-fun alt_3 () Bool
 (and (>= a3_2_till (+ 0 1))
     (<= a3_3_stop a3_2_till)
     (<= a3_3_stop a3_1_race_end)
     (or (= a3_3_stop a3_2_till) (= a3_3_stop a3_1_race_end))
     (>= a3_5_time_limit_30_ (+ 0 3000))
     (<= a3_5_time_limit_30_ (+ 0 3000))
     (<= a3_6_stop a3_5_time_limit_30_)
     (<= a3_6_stop a3_4_race_end)
     (or (= a3_6_stop a3_5_time_limit_30_) (= a3_6_stop a3_4_race_end))
     (>= a3_8_till (+ 0 1))
     (>= a3_9_turn_to_180_ (+ 0 1))
     (<= a3_9_turn_to_180_ (+ 0 217))
     (<= a3_10_stop a3_9_turn_to_180_)
     (<= a3_10_stop a3_7_race_end)
     (or (= a3_10_stop a3_9_turn_to_180_) (= a3_10_stop a3_7_race_end))
     (>= a3_11_move_1_ (+ a3_9_turn_to_180_ 195))
     (<= a3_11_move_1_ (+ a3_9_turn_to_180_ 290))
     (<= a3_12_stop a3_11_move_1_)
     (<= a3_12_stop a3_7_race_end)
     (or (= a3_12_stop a3_11_move_1_) (= a3_12_stop a3_7_race_end))
     (>= a3_13_turn_to_0_ (+ a3_11_move_1_ 1))
     (<= a3_13_turn_to_0_ (+ a3_11_move_1_ 217))
     (<= a3_14_stop a3_13_turn_to_0_)
     (<= a3_14_stop a3_7_race_end)
     (or (= a3_14_stop a3_13_turn_to_0_) (= a3_14_stop a3_7_race_end))
     (>= a3_15_move_1_ (+ a3_13_turn_to_0_ 195))
     (<= a3_15_move_1_ (+ a3_13_turn_to_0_ 290))
     (<= a3_16_stop a3_15_move_1_)
     (<= a3_16_stop a3_7_race_end)
     (or (= a3_16_stop a3_15_move_1_) (= a3_16_stop a3_7_race_end))
     (>= a3_17_turn_to_180_ (+ a3_15_move_1_ 1))
     (<= a3_17_turn_to_180_ (+ a3_15_move_1_ 217))
     (<= a3_18_stop a3_17_turn_to_180_)
     (<= a3_18_stop a3_7_race_end)
     (or (= a3_18_stop a3_17_turn_to_180_) (= a3_18_stop a3_7_race_end))
     (>= a3_19_move_1_ (+ a3_17_turn_to_180_ 195))
     (<= a3_19_move_1_ (+ a3_17_turn_to_180_ 290))
     (<= a3_20_stop a3_19_move_1_)
     (<= a3_20_stop a3_7_race_end)
     (or (= a3_20_stop a3_19_move_1_) (= a3_20_stop a3_7_race_end))
     (>= a3_21_turn_to_0_ (+ a3_19_move_1_ 1))
     (<= a3_21_turn_to_0_ (+ a3_19_move_1_ 217))
     (<= a3_22_stop a3_21_turn_to_0_)
     (<= a3_22_stop a3_7_race_end)
     (or (= a3_22_stop a3_21_turn_to_0_) (= a3_22_stop a3_7_race_end))
     (>= a3_23_move_1_ (+ a3_21_turn_to_0_ 195))
     (<= a3_23_move_1_ (+ a3_21_turn_to_0_ 290))
     (<= a3_24_stop a3_23_move_1_)
     (<= a3_24_stop a3_7_race_end)
     (or (= a3_24_stop a3_23_move_1_) (= a3_24_stop a3_7_race_end))
     (>= a3_25_turn_to_180_ (+ a3_23_move_1_ 1))
     (<= a3_25_turn_to_180_ (+ a3_23_move_1_ 217))
     (<= a3_26_stop a3_25_turn_to_180_)
     (<= a3_26_stop a3_7_race_end)
     (or (= a3_26_stop a3_25_turn_to_180_) (= a3_26_stop a3_7_race_end))
     (>= a3_27_move_1_ (+ a3_25_turn_to_180_ 195))
     (<= a3_27_move_1_ (+ a3_25_turn_to_180_ 290))
     (<= a3_28_stop a3_27_move_1_)
     (<= a3_28_stop a3_7_race_end)
     (or (= a3_28_stop a3_27_move_1_) (= a3_28_stop a3_7_race_end))
     (>= a3_29_turn_to_0_ (+ a3_27_move_1_ 1))
     (<= a3_29_turn_to_0_ (+ a3_27_move_1_ 217))
     (<= a3_30_stop a3_29_turn_to_0_)
     (<= a3_30_stop a3_7_race_end)
     (or (= a3_30_stop a3_29_turn_to_0_) (= a3_30_stop a3_7_race_end))
     (>= a3_31_move_1_ (+ a3_29_turn_to_0_ 195))
     (<= a3_31_move_1_ (+ a3_29_turn_to_0_ 290))
     (<= a3_32_stop a3_31_move_1_)
     (<= a3_32_stop a3_7_race_end)
     (or (= a3_32_stop a3_31_move_1_) (= a3_32_stop a3_7_race_end))
     (>= a3_33_turn_to_180_ (+ a3_31_move_1_ 1))
     (<= a3_33_turn_to_180_ (+ a3_31_move_1_ 217))
     (<= a3_34_stop a3_33_turn_to_180_)
     (<= a3_34_stop a3_7_race_end)
     (or (= a3_34_stop a3_33_turn_to_180_) (= a3_34_stop a3_7_race_end))
     (>= a3_35_move_1_ (+ a3_33_turn_to_180_ 195))
     (<= a3_35_move_1_ (+ a3_33_turn_to_180_ 290))
     (<= a3_36_stop a3_35_move_1_)
     (<= a3_36_stop a3_7_race_end)
     (or (= a3_36_stop a3_35_move_1_) (= a3_36_stop a3_7_race_end))
     (>= a3_37_turn_to_0_ (+ a3_35_move_1_ 1))
     (<= a3_37_turn_to_0_ (+ a3_35_move_1_ 217))
     (<= a3_38_stop a3_37_turn_to_0_)
     (<= a3_38_stop a3_7_race_end)
     (or (= a3_38_stop a3_37_turn_to_0_) (= a3_38_stop a3_7_race_end))
     (>= a3_39_move_1_ (+ a3_37_turn_to_0_ 195))
     (<= a3_39_move_1_ (+ a3_37_turn_to_0_ 290))
     (<= a3_40_stop a3_39_move_1_)
     (<= a3_40_stop a3_7_race_end)
     (or (= a3_40_stop a3_39_move_1_) (= a3_40_stop a3_7_race_end))
     (>= a3_41_turn_to_180_ (+ a3_39_move_1_ 1))
     (<= a3_41_turn_to_180_ (+ a3_39_move_1_ 217))
     (<= a3_42_stop a3_41_turn_to_180_)
     (<= a3_42_stop a3_7_race_end)
     (or (= a3_42_stop a3_41_turn_to_180_) (= a3_42_stop a3_7_race_end))
     (>= a3_43_move_1_ (+ a3_41_turn_to_180_ 195))
     (<= a3_43_move_1_ (+ a3_41_turn_to_180_ 290))
     (<= a3_44_stop a3_43_move_1_)
     (<= a3_44_stop a3_7_race_end)
     (or (= a3_44_stop a3_43_move_1_) (= a3_44_stop a3_7_race_end))
     (>= a3_45_turn_to_0_ (+ a3_43_move_1_ 1))
     (<= a3_45_turn_to_0_ (+ a3_43_move_1_ 217))
     (<= a3_46_stop a3_45_turn_to_0_)
     (<= a3_46_stop a3_7_race_end)
     (or (= a3_46_stop a3_45_turn_to_0_) (= a3_46_stop a3_7_race_end))
     (>= a3_47_move_1_ (+ a3_45_turn_to_0_ 195))
     (<= a3_47_move_1_ (+ a3_45_turn_to_0_ 290))
     (<= a3_48_stop a3_47_move_1_)
     (<= a3_48_stop a3_7_race_end)
     (or (= a3_48_stop a3_47_move_1_) (= a3_48_stop a3_7_race_end))
     (>= a3_49_turn_to_180_ (+ a3_47_move_1_ 1))
     (<= a3_49_turn_to_180_ (+ a3_47_move_1_ 217))
     (<= a3_50_stop a3_49_turn_to_180_)
     (<= a3_50_stop a3_7_race_end)
     (or (= a3_50_stop a3_49_turn_to_180_) (= a3_50_stop a3_7_race_end))
     (>= a3_51_move_1_ (+ a3_49_turn_to_180_ 195))
     (<= a3_51_move_1_ (+ a3_49_turn_to_180_ 290))
     (<= a3_52_stop a3_51_move_1_)
     (<= a3_52_stop a3_7_race_end)
     (or (= a3_52_stop a3_51_move_1_) (= a3_52_stop a3_7_race_end))
     (>= a3_53_turn_to_0_ (+ a3_51_move_1_ 1))
     (<= a3_53_turn_to_0_ (+ a3_51_move_1_ 217))
     (<= a3_54_stop a3_53_turn_to_0_)
     (<= a3_54_stop a3_7_race_end)
     (or (= a3_54_stop a3_53_turn_to_0_) (= a3_54_stop a3_7_race_end))
     (>= a3_55_move_1_ (+ a3_53_turn_to_0_ 195))
     (<= a3_55_move_1_ (+ a3_53_turn_to_0_ 290))
     (<= a3_56_stop a3_55_move_1_)
     (<= a3_56_stop a3_7_race_end)
     (or (= a3_56_stop a3_55_move_1_) (= a3_56_stop a3_7_race_end))
     (>= a3_57_turn_to_180_ (+ a3_55_move_1_ 1))
     (<= a3_57_turn_to_180_ (+ a3_55_move_1_ 217))
     (<= a3_58_stop a3_57_turn_to_180_)
     (<= a3_58_stop a3_7_race_end)
     (or (= a3_58_stop a3_57_turn_to_180_) (= a3_58_stop a3_7_race_end))
     (>= a3_59_move_1_ (+ a3_57_turn_to_180_ 195))
     (<= a3_59_move_1_ (+ a3_57_turn_to_180_ 290))
     (<= a3_60_stop a3_59_move_1_)
     (<= a3_60_stop a3_7_race_end)
     (or (= a3_60_stop a3_59_move_1_) (= a3_60_stop a3_7_race_end))
     (>= a3_61_turn_to_0_ (+ a3_59_move_1_ 1))
     (<= a3_61_turn_to_0_ (+ a3_59_move_1_ 217))
     (<= a3_62_stop a3_61_turn_to_0_)
     (<= a3_62_stop a3_7_race_end)
     (or (= a3_62_stop a3_61_turn_to_0_) (= a3_62_stop a3_7_race_end))
     (>= a3_63_move_1_ (+ a3_61_turn_to_0_ 195))
     (<= a3_63_move_1_ (+ a3_61_turn_to_0_ 290))
     (<= a3_64_stop a3_63_move_1_)
     (<= a3_64_stop a3_7_race_end)
     (or (= a3_64_stop a3_63_move_1_) (= a3_64_stop a3_7_race_end))
     (>= a3_65_turn_to_180_ (+ a3_63_move_1_ 1))
     (<= a3_65_turn_to_180_ (+ a3_63_move_1_ 217))
     (<= a3_66_stop a3_65_turn_to_180_)
     (<= a3_66_stop a3_7_race_end)
     (or (= a3_66_stop a3_65_turn_to_180_) (= a3_66_stop a3_7_race_end))
     (>= a3_67_move_1_ (+ a3_65_turn_to_180_ 195))
     (<= a3_67_move_1_ (+ a3_65_turn_to_180_ 290))
     (<= a3_68_stop a3_67_move_1_)
     (<= a3_68_stop a3_7_race_end)
     (or (= a3_68_stop a3_67_move_1_) (= a3_68_stop a3_7_race_end))
     (>= a3_69_turn_to_0_ (+ a3_67_move_1_ 1))
     (<= a3_69_turn_to_0_ (+ a3_67_move_1_ 217))
     (<= a3_70_stop a3_69_turn_to_0_)
     (<= a3_70_stop a3_7_race_end)
     (or (= a3_70_stop a3_69_turn_to_0_) (= a3_70_stop a3_7_race_end))
     (>= a3_71_move_1_ (+ a3_69_turn_to_0_ 195))
     (<= a3_71_move_1_ (+ a3_69_turn_to_0_ 290))
     (<= a3_72_stop a3_71_move_1_)
     (<= a3_72_stop a3_7_race_end)
     (or (= a3_72_stop a3_71_move_1_) (= a3_72_stop a3_7_race_end))
     (= a3_7_race_end a3_8_till)
     (= a3_4_race_end a3_7_race_end)
     (> a3_5_time_limit_30_ a3_4_race_end)
     (>= a3_73_move__result_in___0_2__1 (+ a3_4_race_end 1))
     (<= a3_73_move__result_in___0_2__1 (+ a3_4_race_end 450))
     (= a3_1_race_end a3_73_move__result_in___0_2__1)
     (> a3_2_till a3_1_race_end)))

; pairs of alternative 0 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13
;    #4-#14 #4-#15 #4-#16 #4-#17 #4-#18 #4-#19 #4-#20 #4-#21 #4-#22 #4-#23 #4-#24 #4-#25 #4-#26
;    #4-#27 #4-#28 #4-#29 #4-#30 #4-#31 #4-#32 #4-#33 #4-#34 #4-#35 #5-#6 #5-#7 #5-#8 #5-#9 #5-#10
;    #5-#11 #5-#12 #5-#13 #5-#14 #5-#15 #5-#16 #5-#17 #5-#18 #5-#19 #5-#20 #5-#21 #5-#22 #5-#23
;    #5-#24 #5-#25 #5-#26 #5-#27 #5-#28 #5-#29 #5-#30 #5-#31 #5-#32 #5-#33 #5-#34 #5-#35 #6-#7
;    #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #6-#15 #6-#16 #6-#17 #6-#18 #6-#19 #6-#20
;    #6-#21 #6-#22 #6-#23 #6-#24 #6-#25 #6-#26 #6-#27 #6-#28 #6-#29 #6-#30 #6-#31 #6-#32 #6-#33
;    #6-#34 #6-#35 #7-#8 #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #7-#15 #7-#16 #7-#17 #7-#18
;    #7-#19 #7-#20 #7-#21 #7-#22 #7-#23 #7-#24 #7-#25 #7-#26 #7-#27 #7-#28 #7-#29 #7-#30 #7-#31
;    #7-#32 #7-#33 #7-#34 #7-#35 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #8-#15 #8-#16 #8-#17
;    #8-#18 #8-#19 #8-#20 #8-#21 #8-#22 #8-#23 #8-#24 #8-#25 #8-#26 #8-#27 #8-#28 #8-#29 #8-#30
;    #8-#31 #8-#32 #8-#33 #8-#34 #8-#35 #9-#10 #9-#11 #9-#12 #9-#13 #9-#14 #9-#15 #9-#16 #9-#17
;    #9-#18 #9-#19 #9-#20 #9-#21 #9-#22 #9-#23 #9-#24 #9-#25 #9-#26 #9-#27 #9-#28 #9-#29 #9-#30
;    #9-#31 #9-#32 #9-#33 #9-#34 #9-#35 #10-#11 #10-#12 #10-#13 #10-#14 #10-#15 #10-#16 #10-#17
;    #10-#18 #10-#19 #10-#20 #10-#21 #10-#22 #10-#23 #10-#24 #10-#25 #10-#26 #10-#27 #10-#28
;    #10-#29 #10-#30 #10-#31 #10-#32 #10-#33 #10-#34 #10-#35 #11-#12 #11-#13 #11-#14 #11-#15
;    #11-#16 #11-#17 #11-#18 #11-#19 #11-#20 #11-#21 #11-#22 #11-#23 #11-#24 #11-#25 #11-#26
;    #11-#27 #11-#28 #11-#29 #11-#30 #11-#31 #11-#32 #11-#33 #11-#34 #11-#35 #12-#13 #12-#14
;    #12-#15 #12-#16 #12-#17 #12-#18 #12-#19 #12-#20 #12-#21 #12-#22 #12-#23 #12-#24 #12-#25
;    #12-#26 #12-#27 #12-#28 #12-#29 #12-#30 #12-#31 #12-#32 #12-#33 #12-#34 #12-#35 #13-#14
;    #13-#15 #13-#16 #13-#17 #13-#18 #13-#19 #13-#20 #13-#21 #13-#22 #13-#23 #13-#24 #13-#25
;    #13-#26 #13-#27 #13-#28 #13-#29 #13-#30 #13-#31 #13-#32 #13-#33 #13-#34 #13-#35 #14-#15
;    #14-#16 #14-#17 #14-#18 #14-#19 #14-#20 #14-#21 #14-#22 #14-#23 #14-#24 #14-#25 #14-#26
;    #14-#27 #14-#28 #14-#29 #14-#30 #14-#31 #14-#32 #14-#33 #14-#34 #14-#35 #15-#16 #15-#17
;    #15-#18 #15-#19 #15-#20 #15-#21 #15-#22 #15-#23 #15-#24 #15-#25 #15-#26 #15-#27 #15-#28
;    #15-#29 #15-#30 #15-#31 #15-#32 #15-#33 #15-#34 #15-#35 #16-#17 #16-#18 #16-#19 #16-#20
;    #16-#21 #16-#22 #16-#23 #16-#24 #16-#25 #16-#26 #16-#27 #16-#28 #16-#29 #16-#30 #16-#31
;    #16-#32 #16-#33 #16-#34 #16-#35 #17-#18 #17-#19 #17-#20 #17-#21 #17-#22 #17-#23 #17-#24
;    #17-#25 #17-#26 #17-#27 #17-#28 #17-#29 #17-#30 #17-#31 #17-#32 #17-#33 #17-#34 #17-#35
;    #18-#19 #18-#20 #18-#21 #18-#22 #18-#23 #18-#24 #18-#25 #18-#26 #18-#27 #18-#28 #18-#29
;    #18-#30 #18-#31 #18-#32 #18-#33 #18-#34 #18-#35 #19-#20 #19-#21 #19-#22 #19-#23 #19-#24
;    #19-#25 #19-#26 #19-#27 #19-#28 #19-#29 #19-#30 #19-#31 #19-#32 #19-#33 #19-#34 #19-#35
;    #20-#21 #20-#22 #20-#23 #20-#24 #20-#25 #20-#26 #20-#27 #20-#28 #20-#29 #20-#30 #20-#31
;    #20-#32 #20-#33 #20-#34 #20-#35 #21-#22 #21-#23 #21-#24 #21-#25 #21-#26 #21-#27 #21-#28
;    #21-#29 #21-#30 #21-#31 #21-#32 #21-#33 #21-#34 #21-#35 #22-#23 #22-#24 #22-#25 #22-#26
;    #22-#27 #22-#28 #22-#29 #22-#30 #22-#31 #22-#32 #22-#33 #22-#34 #22-#35 #23-#24 #23-#25
;    #23-#26 #23-#27 #23-#28 #23-#29 #23-#30 #23-#31 #23-#32 #23-#33 #23-#34 #23-#35 #24-#25
;    #24-#26 #24-#27 #24-#28 #24-#29 #24-#30 #24-#31 #24-#32 #24-#33 #24-#34 #24-#35 #25-#26
;    #25-#27 #25-#28 #25-#29 #25-#30 #25-#31 #25-#32 #25-#33 #25-#34 #25-#35 #26-#27 #26-#28
;    #26-#29 #26-#30 #26-#31 #26-#32 #26-#33 #26-#34 #26-#35 #27-#28 #27-#29 #27-#30 #27-#31
;    #27-#32 #27-#33 #27-#34 #27-#35 #28-#29 #28-#30 #28-#31 #28-#32 #28-#33 #28-#34 #28-#35
;    #29-#30 #29-#31 #29-#32 #29-#33 #29-#34 #29-#35 #30-#31 #30-#32 #30-#33 #30-#34 #30-#35
;    #31-#32 #31-#33 #31-#34 #31-#35 #32-#33 #32-#34 #32-#35 #33-#34 #33-#35 #34-#35
(define-fun alt_0_one_branch () Bool
 false)

; pairs of alternative 1 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13
;    #4-#14 #4-#15 #4-#16 #4-#17 #4-#18 #4-#19 #4-#20 #4-#21 #4-#22 #4-#23 #4-#24 #4-#25 #4-#26
;    #4-#27 #4-#28 #4-#29 #4-#30 #4-#31 #4-#32 #4-#33 #4-#34 #4-#35 #5-#6 #5-#7 #5-#8 #5-#9 #5-#10
;    #5-#11 #5-#12 #5-#13 #5-#14 #5-#15 #5-#16 #5-#17 #5-#18 #5-#19 #5-#20 #5-#21 #5-#22 #5-#23
;    #5-#24 #5-#25 #5-#26 #5-#27 #5-#28 #5-#29 #5-#30 #5-#31 #5-#32 #5-#33 #5-#34 #5-#35 #6-#7
;    #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #6-#15 #6-#16 #6-#17 #6-#18 #6-#19 #6-#20
;    #6-#21 #6-#22 #6-#23 #6-#24 #6-#25 #6-#26 #6-#27 #6-#28 #6-#29 #6-#30 #6-#31 #6-#32 #6-#33
;    #6-#34 #6-#35 #7-#8 #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #7-#15 #7-#16 #7-#17 #7-#18
;    #7-#19 #7-#20 #7-#21 #7-#22 #7-#23 #7-#24 #7-#25 #7-#26 #7-#27 #7-#28 #7-#29 #7-#30 #7-#31
;    #7-#32 #7-#33 #7-#34 #7-#35 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13 #8-#14 #8-#15 #8-#16 #8-#17
;    #8-#18 #8-#19 #8-#20 #8-#21 #8-#22 #8-#23 #8-#24 #8-#25 #8-#26 #8-#27 #8-#28 #8-#29 #8-#30
;    #8-#31 #8-#32 #8-#33 #8-#34 #8-#35 #9-#10 #9-#11 #9-#12 #9-#13 #9-#14 #9-#15 #9-#16 #9-#17
;    #9-#18 #9-#19 #9-#20 #9-#21 #9-#22 #9-#23 #9-#24 #9-#25 #9-#26 #9-#27 #9-#28 #9-#29 #9-#30
;    #9-#31 #9-#32 #9-#33 #9-#34 #9-#35 #10-#11 #10-#12 #10-#13 #10-#14 #10-#15 #10-#16 #10-#17
;    #10-#18 #10-#19 #10-#20 #10-#21 #10-#22 #10-#23 #10-#24 #10-#25 #10-#26 #10-#27 #10-#28
;    #10-#29 #10-#30 #10-#31 #10-#32 #10-#33 #10-#34 #10-#35 #11-#12 #11-#13 #11-#14 #11-#15
;    #11-#16 #11-#17 #11-#18 #11-#19 #11-#20 #11-#21 #11-#22 #11-#23 #11-#24 #11-#25 #11-#26
;    #11-#27 #11-#28 #11-#29 #11-#30 #11-#31 #11-#32 #11-#33 #11-#34 #11-#35 #12-#13 #12-#14
;    #12-#15 #12-#16 #12-#17 #12-#18 #12-#19 #12-#20 #12-#21 #12-#22 #12-#23 #12-#24 #12-#25
;    #12-#26 #12-#27 #12-#28 #12-#29 #12-#30 #12-#31 #12-#32 #12-#33 #12-#34 #12-#35 #13-#14
;    #13-#15 #13-#16 #13-#17 #13-#18 #13-#19 #13-#20 #13-#21 #13-#22 #13-#23 #13-#24 #13-#25
;    #13-#26 #13-#27 #13-#28 #13-#29 #13-#30 #13-#31 #13-#32 #13-#33 #13-#34 #13-#35 #14-#15
;    #14-#16 #14-#17 #14-#18 #14-#19 #14-#20 #14-#21 #14-#22 #14-#23 #14-#24 #14-#25 #14-#26
;    #14-#27 #14-#28 #14-#29 #14-#30 #14-#31 #14-#32 #14-#33 #14-#34 #14-#35 #15-#16 #15-#17
;    #15-#18 #15-#19 #15-#20 #15-#21 #15-#22 #15-#23 #15-#24 #15-#25 #15-#26 #15-#27 #15-#28
;    #15-#29 #15-#30 #15-#31 #15-#32 #15-#33 #15-#34 #15-#35 #16-#17 #16-#18 #16-#19 #16-#20
;    #16-#21 #16-#22 #16-#23 #16-#24 #16-#25 #16-#26 #16-#27 #16-#28 #16-#29 #16-#30 #16-#31
;    #16-#32 #16-#33 #16-#34 #16-#35 #17-#18 #17-#19 #17-#20 #17-#21 #17-#22 #17-#23 #17-#24
;    #17-#25 #17-#26 #17-#27 #17-#28 #17-#29 #17-#30 #17-#31 #17-#32 #17-#33 #17-#34 #17-#35
;    #18-#19 #18-#20 #18-#21 #18-#22 #18-#23 #18-#24 #18-#25 #18-#26 #18-#27 #18-#28 #18-#29
;    #18-#30 #18-#31 #18-#32 #18-#33 #18-#34 #18-#35 #19-#20 #19-#21 #19-#22 #19-#23 #19-#24
;    #19-#25 #19-#26 #19-#27 #19-#28 #19-#29 #19-#30 #19-#31 #19-#32 #19-#33 #19-#34 #19-#35
;    #20-#21 #20-#22 #20-#23 #20-#24 #20-#25 #20-#26 #20-#27 #20-#28 #20-#29 #20-#30 #20-#31
;    #20-#32 #20-#33 #20-#34 #20-#35 #21-#22 #21-#23 #21-#24 #21-#25 #21-#26 #21-#27 #21-#28
;    #21-#29 #21-#30 #21-#31 #21-#32 #21-#33 #21-#34 #21-#35 #22-#23 #22-#24 #22-#25 #22-#26
;    #22-#27 #22-#28 #22-#29 #22-#30 #22-#31 #22-#32 #22-#33 #22-#34 #22-#35 #23-#24 #23-#25
;    #23-#26 #23-#27 #23-#28 #23-#29 #23-#30 #23-#31 #23-#32 #23-#33 #23-#34 #23-#35 #24-#25
;    #24-#26 #24-#27 #24-#28 #24-#29 #24-#30 #24-#31 #24-#32 #24-#33 #24-#34 #24-#35 #25-#26
;    #25-#27 #25-#28 #25-#29 #25-#30 #25-#31 #25-#32 #25-#33 #25-#34 #25-#35 #26-#27 #26-#28
;    #26-#29 #26-#30 #26-#31 #26-#32 #26-#33 #26-#34 #26-#35 #27-#28 #27-#29 #27-#30 #27-#31
;    #27-#32 #27-#33 #27-#34 #27-#35 #28-#29 #28-#30 #28-#31 #28-#32 #28-#33 #28-#34 #28-#35
;    #29-#30 #29-#31 #29-#32 #29-#33 #29-#34 #29-#35 #30-#31 #30-#32 #30-#33 #30-#34 #30-#35
;    #31-#32 #31-#33 #31-#34 #31-#35 #32-#33 #32-#34 #32-#35 #33-#34 #33-#35 #34-#35
(define-fun alt_1_one_branch () Bool
 false)

; pairs of alternative 2 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13
;    #4-#14 #4-#15 #4-#16 #4-#17 #4-#18 #4-#19 #4-#20 #4-#21 #4-#22 #4-#23 #4-#24 #4-#25 #4-#26
;    #4-#27 #4-#28 #4-#29 #4-#30 #4-#31 #4-#32 #4-#33 #4-#34 #4-#35 #4-#36 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #5-#15 #5-#16 #5-#17 #5-#18 #5-#19 #5-#20 #5-#21 #5-#22
;    #5-#23 #5-#24 #5-#25 #5-#26 #5-#27 #5-#28 #5-#29 #5-#30 #5-#31 #5-#32 #5-#33 #5-#34 #5-#35
;    #5-#36 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #6-#15 #6-#16 #6-#17 #6-#18
;    #6-#19 #6-#20 #6-#21 #6-#22 #6-#23 #6-#24 #6-#25 #6-#26 #6-#27 #6-#28 #6-#29 #6-#30 #6-#31
;    #6-#32 #6-#33 #6-#34 #6-#35 #6-#36 #7-#8 #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #7-#15
;    #7-#16 #7-#17 #7-#18 #7-#19 #7-#20 #7-#21 #7-#22 #7-#23 #7-#24 #7-#25 #7-#26 #7-#27 #7-#28
;    #7-#29 #7-#30 #7-#31 #7-#32 #7-#33 #7-#34 #7-#35 #7-#36 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13
;    #8-#14 #8-#15 #8-#16 #8-#17 #8-#18 #8-#19 #8-#20 #8-#21 #8-#22 #8-#23 #8-#24 #8-#25 #8-#26
;    #8-#27 #8-#28 #8-#29 #8-#30 #8-#31 #8-#32 #8-#33 #8-#34 #8-#35 #8-#36 #9-#10 #9-#11 #9-#12
;    #9-#13 #9-#14 #9-#15 #9-#16 #9-#17 #9-#18 #9-#19 #9-#20 #9-#21 #9-#22 #9-#23 #9-#24 #9-#25
;    #9-#26 #9-#27 #9-#28 #9-#29 #9-#30 #9-#31 #9-#32 #9-#33 #9-#34 #9-#35 #9-#36 #10-#11 #10-#12
;    #10-#13 #10-#14 #10-#15 #10-#16 #10-#17 #10-#18 #10-#19 #10-#20 #10-#21 #10-#22 #10-#23
;    #10-#24 #10-#25 #10-#26 #10-#27 #10-#28 #10-#29 #10-#30 #10-#31 #10-#32 #10-#33 #10-#34
;    #10-#35 #10-#36 #11-#12 #11-#13 #11-#14 #11-#15 #11-#16 #11-#17 #11-#18 #11-#19 #11-#20
;    #11-#21 #11-#22 #11-#23 #11-#24 #11-#25 #11-#26 #11-#27 #11-#28 #11-#29 #11-#30 #11-#31
;    #11-#32 #11-#33 #11-#34 #11-#35 #11-#36 #12-#13 #12-#14 #12-#15 #12-#16 #12-#17 #12-#18
;    #12-#19 #12-#20 #12-#21 #12-#22 #12-#23 #12-#24 #12-#25 #12-#26 #12-#27 #12-#28 #12-#29
;    #12-#30 #12-#31 #12-#32 #12-#33 #12-#34 #12-#35 #12-#36 #13-#14 #13-#15 #13-#16 #13-#17
;    #13-#18 #13-#19 #13-#20 #13-#21 #13-#22 #13-#23 #13-#24 #13-#25 #13-#26 #13-#27 #13-#28
;    #13-#29 #13-#30 #13-#31 #13-#32 #13-#33 #13-#34 #13-#35 #13-#36 #14-#15 #14-#16 #14-#17
;    #14-#18 #14-#19 #14-#20 #14-#21 #14-#22 #14-#23 #14-#24 #14-#25 #14-#26 #14-#27 #14-#28
;    #14-#29 #14-#30 #14-#31 #14-#32 #14-#33 #14-#34 #14-#35 #14-#36 #15-#16 #15-#17 #15-#18
;    #15-#19 #15-#20 #15-#21 #15-#22 #15-#23 #15-#24 #15-#25 #15-#26 #15-#27 #15-#28 #15-#29
;    #15-#30 #15-#31 #15-#32 #15-#33 #15-#34 #15-#35 #15-#36 #16-#17 #16-#18 #16-#19 #16-#20
;    #16-#21 #16-#22 #16-#23 #16-#24 #16-#25 #16-#26 #16-#27 #16-#28 #16-#29 #16-#30 #16-#31
;    #16-#32 #16-#33 #16-#34 #16-#35 #16-#36 #17-#18 #17-#19 #17-#20 #17-#21 #17-#22 #17-#23
;    #17-#24 #17-#25 #17-#26 #17-#27 #17-#28 #17-#29 #17-#30 #17-#31 #17-#32 #17-#33 #17-#34
;    #17-#35 #17-#36 #18-#19 #18-#20 #18-#21 #18-#22 #18-#23 #18-#24 #18-#25 #18-#26 #18-#27
;    #18-#28 #18-#29 #18-#30 #18-#31 #18-#32 #18-#33 #18-#34 #18-#35 #18-#36 #19-#20 #19-#21
;    #19-#22 #19-#23 #19-#24 #19-#25 #19-#26 #19-#27 #19-#28 #19-#29 #19-#30 #19-#31 #19-#32
;    #19-#33 #19-#34 #19-#35 #19-#36 #20-#21 #20-#22 #20-#23 #20-#24 #20-#25 #20-#26 #20-#27
;    #20-#28 #20-#29 #20-#30 #20-#31 #20-#32 #20-#33 #20-#34 #20-#35 #20-#36 #21-#22 #21-#23
;    #21-#24 #21-#25 #21-#26 #21-#27 #21-#28 #21-#29 #21-#30 #21-#31 #21-#32 #21-#33 #21-#34
;    #21-#35 #21-#36 #22-#23 #22-#24 #22-#25 #22-#26 #22-#27 #22-#28 #22-#29 #22-#30 #22-#31
;    #22-#32 #22-#33 #22-#34 #22-#35 #22-#36 #23-#24 #23-#25 #23-#26 #23-#27 #23-#28 #23-#29
;    #23-#30 #23-#31 #23-#32 #23-#33 #23-#34 #23-#35 #23-#36 #24-#25 #24-#26 #24-#27 #24-#28
;    #24-#29 #24-#30 #24-#31 #24-#32 #24-#33 #24-#34 #24-#35 #24-#36 #25-#26 #25-#27 #25-#28
;    #25-#29 #25-#30 #25-#31 #25-#32 #25-#33 #25-#34 #25-#35 #25-#36 #26-#27 #26-#28 #26-#29
;    #26-#30 #26-#31 #26-#32 #26-#33 #26-#34 #26-#35 #26-#36 #27-#28 #27-#29 #27-#30 #27-#31
;    #27-#32 #27-#33 #27-#34 #27-#35 #27-#36 #28-#29 #28-#30 #28-#31 #28-#32 #28-#33 #28-#34
;    #28-#35 #28-#36 #29-#30 #29-#31 #29-#32 #29-#33 #29-#34 #29-#35 #29-#36 #30-#31 #30-#32
;    #30-#33 #30-#34 #30-#35 #30-#36 #31-#32 #31-#33 #31-#34 #31-#35 #31-#36 #32-#33 #32-#34
;    #32-#35 #32-#36 #33-#34 #33-#35 #33-#36 #34-#35 #34-#36 #35-#36
(define-fun alt_2_one_branch () Bool
 false)

; pairs of alternative 3 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11 #4-#12 #4-#13
;    #4-#14 #4-#15 #4-#16 #4-#17 #4-#18 #4-#19 #4-#20 #4-#21 #4-#22 #4-#23 #4-#24 #4-#25 #4-#26
;    #4-#27 #4-#28 #4-#29 #4-#30 #4-#31 #4-#32 #4-#33 #4-#34 #4-#35 #4-#36 #5-#6 #5-#7 #5-#8 #5-#9
;    #5-#10 #5-#11 #5-#12 #5-#13 #5-#14 #5-#15 #5-#16 #5-#17 #5-#18 #5-#19 #5-#20 #5-#21 #5-#22
;    #5-#23 #5-#24 #5-#25 #5-#26 #5-#27 #5-#28 #5-#29 #5-#30 #5-#31 #5-#32 #5-#33 #5-#34 #5-#35
;    #5-#36 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12 #6-#13 #6-#14 #6-#15 #6-#16 #6-#17 #6-#18
;    #6-#19 #6-#20 #6-#21 #6-#22 #6-#23 #6-#24 #6-#25 #6-#26 #6-#27 #6-#28 #6-#29 #6-#30 #6-#31
;    #6-#32 #6-#33 #6-#34 #6-#35 #6-#36 #7-#8 #7-#9 #7-#10 #7-#11 #7-#12 #7-#13 #7-#14 #7-#15
;    #7-#16 #7-#17 #7-#18 #7-#19 #7-#20 #7-#21 #7-#22 #7-#23 #7-#24 #7-#25 #7-#26 #7-#27 #7-#28
;    #7-#29 #7-#30 #7-#31 #7-#32 #7-#33 #7-#34 #7-#35 #7-#36 #8-#9 #8-#10 #8-#11 #8-#12 #8-#13
;    #8-#14 #8-#15 #8-#16 #8-#17 #8-#18 #8-#19 #8-#20 #8-#21 #8-#22 #8-#23 #8-#24 #8-#25 #8-#26
;    #8-#27 #8-#28 #8-#29 #8-#30 #8-#31 #8-#32 #8-#33 #8-#34 #8-#35 #8-#36 #9-#10 #9-#11 #9-#12
;    #9-#13 #9-#14 #9-#15 #9-#16 #9-#17 #9-#18 #9-#19 #9-#20 #9-#21 #9-#22 #9-#23 #9-#24 #9-#25
;    #9-#26 #9-#27 #9-#28 #9-#29 #9-#30 #9-#31 #9-#32 #9-#33 #9-#34 #9-#35 #9-#36 #10-#11 #10-#12
;    #10-#13 #10-#14 #10-#15 #10-#16 #10-#17 #10-#18 #10-#19 #10-#20 #10-#21 #10-#22 #10-#23
;    #10-#24 #10-#25 #10-#26 #10-#27 #10-#28 #10-#29 #10-#30 #10-#31 #10-#32 #10-#33 #10-#34
;    #10-#35 #10-#36 #11-#12 #11-#13 #11-#14 #11-#15 #11-#16 #11-#17 #11-#18 #11-#19 #11-#20
;    #11-#21 #11-#22 #11-#23 #11-#24 #11-#25 #11-#26 #11-#27 #11-#28 #11-#29 #11-#30 #11-#31
;    #11-#32 #11-#33 #11-#34 #11-#35 #11-#36 #12-#13 #12-#14 #12-#15 #12-#16 #12-#17 #12-#18
;    #12-#19 #12-#20 #12-#21 #12-#22 #12-#23 #12-#24 #12-#25 #12-#26 #12-#27 #12-#28 #12-#29
;    #12-#30 #12-#31 #12-#32 #12-#33 #12-#34 #12-#35 #12-#36 #13-#14 #13-#15 #13-#16 #13-#17
;    #13-#18 #13-#19 #13-#20 #13-#21 #13-#22 #13-#23 #13-#24 #13-#25 #13-#26 #13-#27 #13-#28
;    #13-#29 #13-#30 #13-#31 #13-#32 #13-#33 #13-#34 #13-#35 #13-#36 #14-#15 #14-#16 #14-#17
;    #14-#18 #14-#19 #14-#20 #14-#21 #14-#22 #14-#23 #14-#24 #14-#25 #14-#26 #14-#27 #14-#28
;    #14-#29 #14-#30 #14-#31 #14-#32 #14-#33 #14-#34 #14-#35 #14-#36 #15-#16 #15-#17 #15-#18
;    #15-#19 #15-#20 #15-#21 #15-#22 #15-#23 #15-#24 #15-#25 #15-#26 #15-#27 #15-#28 #15-#29
;    #15-#30 #15-#31 #15-#32 #15-#33 #15-#34 #15-#35 #15-#36 #16-#17 #16-#18 #16-#19 #16-#20
;    #16-#21 #16-#22 #16-#23 #16-#24 #16-#25 #16-#26 #16-#27 #16-#28 #16-#29 #16-#30 #16-#31
;    #16-#32 #16-#33 #16-#34 #16-#35 #16-#36 #17-#18 #17-#19 #17-#20 #17-#21 #17-#22 #17-#23
;    #17-#24 #17-#25 #17-#26 #17-#27 #17-#28 #17-#29 #17-#30 #17-#31 #17-#32 #17-#33 #17-#34
;    #17-#35 #17-#36 #18-#19 #18-#20 #18-#21 #18-#22 #18-#23 #18-#24 #18-#25 #18-#26 #18-#27
;    #18-#28 #18-#29 #18-#30 #18-#31 #18-#32 #18-#33 #18-#34 #18-#35 #18-#36 #19-#20 #19-#21
;    #19-#22 #19-#23 #19-#24 #19-#25 #19-#26 #19-#27 #19-#28 #19-#29 #19-#30 #19-#31 #19-#32
;    #19-#33 #19-#34 #19-#35 #19-#36 #20-#21 #20-#22 #20-#23 #20-#24 #20-#25 #20-#26 #20-#27
;    #20-#28 #20-#29 #20-#30 #20-#31 #20-#32 #20-#33 #20-#34 #20-#35 #20-#36 #21-#22 #21-#23
;    #21-#24 #21-#25 #21-#26 #21-#27 #21-#28 #21-#29 #21-#30 #21-#31 #21-#32 #21-#33 #21-#34
;    #21-#35 #21-#36 #22-#23 #22-#24 #22-#25 #22-#26 #22-#27 #22-#28 #22-#29 #22-#30 #22-#31
;    #22-#32 #22-#33 #22-#34 #22-#35 #22-#36 #23-#24 #23-#25 #23-#26 #23-#27 #23-#28 #23-#29
;    #23-#30 #23-#31 #23-#32 #23-#33 #23-#34 #23-#35 #23-#36 #24-#25 #24-#26 #24-#27 #24-#28
;    #24-#29 #24-#30 #24-#31 #24-#32 #24-#33 #24-#34 #24-#35 #24-#36 #25-#26 #25-#27 #25-#28
;    #25-#29 #25-#30 #25-#31 #25-#32 #25-#33 #25-#34 #25-#35 #25-#36 #26-#27 #26-#28 #26-#29
;    #26-#30 #26-#31 #26-#32 #26-#33 #26-#34 #26-#35 #26-#36 #27-#28 #27-#29 #27-#30 #27-#31
;    #27-#32 #27-#33 #27-#34 #27-#35 #27-#36 #28-#29 #28-#30 #28-#31 #28-#32 #28-#33 #28-#34
;    #28-#35 #28-#36 #29-#30 #29-#31 #29-#32 #29-#33 #29-#34 #29-#35 #29-#36 #30-#31 #30-#32
;    #30-#33 #30-#34 #30-#35 #30-#36 #31-#32 #31-#33 #31-#34 #31-#35 #31-#36 #32-#33 #32-#34
;    #32-#35 #32-#36 #33-#34 #33-#35 #33-#36 #34-#35 #34-#36 #35-#36
(define-fun alt_3_one_branch () Bool
 false)

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (or (and alt_0 alt_0_one_branch)
    (and alt_1 alt_1_one_branch)
    (and alt_2 alt_2_one_branch)
    (and alt_3 alt_3_one_branch)))
(assert violation)
(check-sat)
