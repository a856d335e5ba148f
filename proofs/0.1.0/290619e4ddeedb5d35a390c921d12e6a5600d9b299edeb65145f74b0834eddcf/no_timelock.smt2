; mixed_batch: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; frob-obligation-1: property 'no timelock' (timelock) of mixed_batch (lyons.py:320)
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

; alternative 0 of 2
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

; alternative 1 of 2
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

; a phase of alternative 0 ends on the tick it starts, although its window (in alt_0) makes it
;    take at least its lower bound: #1 10.., #2 30.., #3 5.., #4 30.., #5 5.., #6 10.., #7 50..,
;    #8 5.., #9 10.., #10 20.., #11 5.., #12 10.., #13 50.., #14 5.., #15 1.., #17 1.., #18 1..,
;    #20 1.., #21 1.., #23 1.., #24 1.., #26 1.., #27 1.., #29 1.., #30 1..
(define-fun alt_0_instant () Bool
 (or (>= 0 a0_2_yarn_sleeve)
    (<= a0_3_knit_sleeve a0_2_yarn_sleeve)
    (<= a0_4_cut a0_3_knit_sleeve)
    (<= a0_5_knit_sleeve a0_4_cut)
    (<= a0_6_cut a0_5_knit_sleeve)
    (<= a0_7_yarn_body a0_6_cut)
    (<= a0_8_knit_body a0_7_yarn_body)
    (<= a0_9_cut a0_8_knit_body)
    (<= a0_10_yarn_collar a0_9_cut)
    (<= a0_11_knit_collar a0_10_yarn_collar)
    (<= a0_12_cut a0_11_knit_collar)
    (<= a0_13_yarn_body a0_12_cut)
    (<= a0_14_knit_body a0_13_yarn_body)
    (<= a0_15_cut a0_14_knit_body)
    (>= 0 a0_16_watch_for_a_piece)
    (<= a0_17_watch_for_the_cut a0_16_watch_for_a_piece)
    (<= a0_18_watch_for_a_piece a0_17_watch_for_the_cut)
    (<= a0_19_watch_for_the_cut a0_18_watch_for_a_piece)
    (<= a0_20_watch_for_a_piece a0_19_watch_for_the_cut)
    (<= a0_21_watch_for_the_cut a0_20_watch_for_a_piece)
    (<= a0_22_watch_for_a_piece a0_21_watch_for_the_cut)
    (<= a0_23_watch_for_the_cut a0_22_watch_for_a_piece)
    (<= a0_24_watch_for_a_piece a0_23_watch_for_the_cut)
    (<= a0_25_watch_for_the_cut a0_24_watch_for_a_piece)
    (>= 0 a0_27_wait)))

; a phase of alternative 1 ends on the tick it starts, although its window (in alt_1) makes it
;    take at least its lower bound: #1 10.., #2 30.., #3 5.., #4 30.., #5 5.., #6 10.., #7 50..,
;    #8 5.., #9 10.., #10 20.., #11 5.., #12 10.., #13 50.., #14 5.., #15 1.., #17 1.., #18 1..,
;    #20 1.., #21 1.., #23 1.., #24 1.., #26 1.., #27 1.., #29 1.., #30 1..
(define-fun alt_1_instant () Bool
 (or (>= 0 a1_2_yarn_sleeve)
    (<= a1_4_knit_sleeve a1_2_yarn_sleeve)
    (<= a1_6_cut a1_4_knit_sleeve)
    (<= a1_8_knit_sleeve a1_6_cut)
    (<= a1_10_cut a1_8_knit_sleeve)
    (<= a1_12_yarn_body a1_10_cut)
    (<= a1_14_knit_body a1_12_yarn_body)
    (<= a1_16_cut a1_14_knit_body)
    (<= a1_18_yarn_collar a1_16_cut)
    (<= a1_20_knit_collar a1_18_yarn_collar)
    (<= a1_22_cut a1_20_knit_collar)
    (<= a1_24_yarn_body a1_22_cut)
    (<= a1_26_knit_body a1_24_yarn_body)
    (<= a1_28_cut a1_26_knit_body)
    (>= 0 a1_30_watch_for_a_piece)
    (<= a1_33_watch_for_the_cut a1_30_watch_for_a_piece)
    (<= a1_35_watch_for_a_piece a1_33_watch_for_the_cut)
    (<= a1_38_watch_for_the_cut a1_35_watch_for_a_piece)
    (<= a1_40_watch_for_a_piece a1_38_watch_for_the_cut)
    (<= a1_43_watch_for_the_cut a1_40_watch_for_a_piece)
    (<= a1_45_watch_for_a_piece a1_43_watch_for_the_cut)
    (<= a1_48_watch_for_the_cut a1_45_watch_for_a_piece)
    (<= a1_50_watch_for_a_piece a1_48_watch_for_the_cut)
    (<= a1_53_watch_for_the_cut a1_50_watch_for_a_piece)
    (>= 0 a1_56_wait)))

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (or (and alt_0 alt_0_instant) (and alt_1 alt_1_instant)))
(assert violation)
(check-sat)
