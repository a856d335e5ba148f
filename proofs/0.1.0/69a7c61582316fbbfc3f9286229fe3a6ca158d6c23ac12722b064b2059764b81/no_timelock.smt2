; double_click: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; frob-obligation-1: property 'no timelock' (timelock) of double_click (signal_click.py:124)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_10_wait () Int)
(declare-fun a0_11_race_end () Int)
(declare-fun a0_12_wait () Int)
(declare-fun a0_13_wait () Int)
(declare-fun a0_14_stop () Int)
(declare-fun a0_15_both_end () Int)
(declare-fun a0_1_wait () Int)
(declare-fun a0_2_wait () Int)
(declare-fun a0_3_race_end () Int)
(declare-fun a0_4_wait () Int)
(declare-fun a0_5_wait () Int)
(declare-fun a0_6_stop () Int)
(declare-fun a0_7_both_end () Int)
(declare-fun a0_8_iteration () Int)
(declare-fun a0_9_wait () Int)
(declare-fun a10_10_race_end () Int)
(declare-fun a10_11_wait () Int)
(declare-fun a10_12_wait () Int)
(declare-fun a10_13_stop () Int)
(declare-fun a10_14_both_end () Int)
(declare-fun a10_15_iteration () Int)
(declare-fun a10_16_wait () Int)
(declare-fun a10_17_wait () Int)
(declare-fun a10_18_race_end () Int)
(declare-fun a10_19_wait () Int)
(declare-fun a10_1_wait () Int)
(declare-fun a10_20_stop () Int)
(declare-fun a10_21_wait () Int)
(declare-fun a10_22_both_end () Int)
(declare-fun a10_23_wait () Int)
(declare-fun a10_24_wait () Int)
(declare-fun a10_25_race_end () Int)
(declare-fun a10_26_wait () Int)
(declare-fun a10_27_wait () Int)
(declare-fun a10_28_stop () Int)
(declare-fun a10_29_both_end () Int)
(declare-fun a10_2_wait () Int)
(declare-fun a10_3_race_end () Int)
(declare-fun a10_4_wait () Int)
(declare-fun a10_5_stop () Int)
(declare-fun a10_6_wait () Int)
(declare-fun a10_7_both_end () Int)
(declare-fun a10_8_wait () Int)
(declare-fun a10_9_wait () Int)
(declare-fun a11_10_race_end () Int)
(declare-fun a11_11_wait () Int)
(declare-fun a11_12_wait () Int)
(declare-fun a11_13_stop () Int)
(declare-fun a11_14_both_end () Int)
(declare-fun a11_15_iteration () Int)
(declare-fun a11_16_wait () Int)
(declare-fun a11_17_wait () Int)
(declare-fun a11_18_race_end () Int)
(declare-fun a11_19_wait () Int)
(declare-fun a11_1_wait () Int)
(declare-fun a11_20_wait () Int)
(declare-fun a11_21_stop () Int)
(declare-fun a11_22_both_end () Int)
(declare-fun a11_2_wait () Int)
(declare-fun a11_3_race_end () Int)
(declare-fun a11_4_wait () Int)
(declare-fun a11_5_stop () Int)
(declare-fun a11_6_wait () Int)
(declare-fun a11_7_both_end () Int)
(declare-fun a11_8_wait () Int)
(declare-fun a11_9_wait () Int)
(declare-fun a12_10_wait () Int)
(declare-fun a12_11_race_end () Int)
(declare-fun a12_12_wait () Int)
(declare-fun a12_13_stop () Int)
(declare-fun a12_14_wait () Int)
(declare-fun a12_15_both_end () Int)
(declare-fun a12_1_wait () Int)
(declare-fun a12_2_wait () Int)
(declare-fun a12_3_race_end () Int)
(declare-fun a12_4_wait () Int)
(declare-fun a12_5_stop () Int)
(declare-fun a12_6_wait () Int)
(declare-fun a12_7_both_end () Int)
(declare-fun a12_8_iteration () Int)
(declare-fun a12_9_wait () Int)
(declare-fun a13_10_wait () Int)
(declare-fun a13_11_race_end () Int)
(declare-fun a13_12_wait () Int)
(declare-fun a13_13_wait () Int)
(declare-fun a13_14_stop () Int)
(declare-fun a13_15_both_end () Int)
(declare-fun a13_16_wait () Int)
(declare-fun a13_17_wait () Int)
(declare-fun a13_18_race_end () Int)
(declare-fun a13_19_wait () Int)
(declare-fun a13_1_wait () Int)
(declare-fun a13_20_stop () Int)
(declare-fun a13_21_wait () Int)
(declare-fun a13_22_both_end () Int)
(declare-fun a13_2_wait () Int)
(declare-fun a13_3_race_end () Int)
(declare-fun a13_4_wait () Int)
(declare-fun a13_5_stop () Int)
(declare-fun a13_6_wait () Int)
(declare-fun a13_7_both_end () Int)
(declare-fun a13_8_iteration () Int)
(declare-fun a13_9_wait () Int)
(declare-fun a14_10_wait () Int)
(declare-fun a14_11_race_end () Int)
(declare-fun a14_12_wait () Int)
(declare-fun a14_13_stop () Int)
(declare-fun a14_14_wait () Int)
(declare-fun a14_15_both_end () Int)
(declare-fun a14_1_wait () Int)
(declare-fun a14_2_wait () Int)
(declare-fun a14_3_race_end () Int)
(declare-fun a14_4_wait () Int)
(declare-fun a14_5_stop () Int)
(declare-fun a14_6_wait () Int)
(declare-fun a14_7_both_end () Int)
(declare-fun a14_8_iteration () Int)
(declare-fun a14_9_wait () Int)
(declare-fun a15_10_wait () Int)
(declare-fun a15_11_race_end () Int)
(declare-fun a15_12_wait () Int)
(declare-fun a15_13_stop () Int)
(declare-fun a15_14_wait () Int)
(declare-fun a15_15_both_end () Int)
(declare-fun a15_1_wait () Int)
(declare-fun a15_2_wait () Int)
(declare-fun a15_3_race_end () Int)
(declare-fun a15_4_wait () Int)
(declare-fun a15_5_stop () Int)
(declare-fun a15_6_wait () Int)
(declare-fun a15_7_both_end () Int)
(declare-fun a15_8_iteration () Int)
(declare-fun a15_9_wait () Int)
(declare-fun a16_10_wait () Int)
(declare-fun a16_11_race_end () Int)
(declare-fun a16_12_wait () Int)
(declare-fun a16_13_wait () Int)
(declare-fun a16_14_stop () Int)
(declare-fun a16_15_both_end () Int)
(declare-fun a16_16_wait () Int)
(declare-fun a16_17_wait () Int)
(declare-fun a16_18_race_end () Int)
(declare-fun a16_19_wait () Int)
(declare-fun a16_1_wait () Int)
(declare-fun a16_20_stop () Int)
(declare-fun a16_21_wait () Int)
(declare-fun a16_22_both_end () Int)
(declare-fun a16_2_wait () Int)
(declare-fun a16_3_race_end () Int)
(declare-fun a16_4_wait () Int)
(declare-fun a16_5_stop () Int)
(declare-fun a16_6_wait () Int)
(declare-fun a16_7_both_end () Int)
(declare-fun a16_8_iteration () Int)
(declare-fun a16_9_wait () Int)
(declare-fun a17_10_wait () Int)
(declare-fun a17_11_race_end () Int)
(declare-fun a17_12_wait () Int)
(declare-fun a17_13_stop () Int)
(declare-fun a17_14_wait () Int)
(declare-fun a17_15_both_end () Int)
(declare-fun a17_1_wait () Int)
(declare-fun a17_2_wait () Int)
(declare-fun a17_3_race_end () Int)
(declare-fun a17_4_wait () Int)
(declare-fun a17_5_stop () Int)
(declare-fun a17_6_wait () Int)
(declare-fun a17_7_both_end () Int)
(declare-fun a17_8_iteration () Int)
(declare-fun a17_9_wait () Int)
(declare-fun a1_10_wait () Int)
(declare-fun a1_11_race_end () Int)
(declare-fun a1_12_wait () Int)
(declare-fun a1_13_stop () Int)
(declare-fun a1_14_wait () Int)
(declare-fun a1_15_both_end () Int)
(declare-fun a1_16_wait () Int)
(declare-fun a1_17_wait () Int)
(declare-fun a1_18_race_end () Int)
(declare-fun a1_19_wait () Int)
(declare-fun a1_1_wait () Int)
(declare-fun a1_20_wait () Int)
(declare-fun a1_21_stop () Int)
(declare-fun a1_22_both_end () Int)
(declare-fun a1_2_wait () Int)
(declare-fun a1_3_race_end () Int)
(declare-fun a1_4_wait () Int)
(declare-fun a1_5_wait () Int)
(declare-fun a1_6_stop () Int)
(declare-fun a1_7_both_end () Int)
(declare-fun a1_8_iteration () Int)
(declare-fun a1_9_wait () Int)
(declare-fun a2_10_wait () Int)
(declare-fun a2_11_race_end () Int)
(declare-fun a2_12_wait () Int)
(declare-fun a2_13_wait () Int)
(declare-fun a2_14_stop () Int)
(declare-fun a2_15_both_end () Int)
(declare-fun a2_1_wait () Int)
(declare-fun a2_2_wait () Int)
(declare-fun a2_3_race_end () Int)
(declare-fun a2_4_wait () Int)
(declare-fun a2_5_wait () Int)
(declare-fun a2_6_stop () Int)
(declare-fun a2_7_both_end () Int)
(declare-fun a2_8_iteration () Int)
(declare-fun a2_9_wait () Int)
(declare-fun a3_10_wait () Int)
(declare-fun a3_11_race_end () Int)
(declare-fun a3_12_wait () Int)
(declare-fun a3_13_wait () Int)
(declare-fun a3_14_stop () Int)
(declare-fun a3_15_both_end () Int)
(declare-fun a3_1_wait () Int)
(declare-fun a3_2_wait () Int)
(declare-fun a3_3_race_end () Int)
(declare-fun a3_4_wait () Int)
(declare-fun a3_5_wait () Int)
(declare-fun a3_6_stop () Int)
(declare-fun a3_7_both_end () Int)
(declare-fun a3_8_iteration () Int)
(declare-fun a3_9_wait () Int)
(declare-fun a4_10_wait () Int)
(declare-fun a4_11_race_end () Int)
(declare-fun a4_12_wait () Int)
(declare-fun a4_13_stop () Int)
(declare-fun a4_14_wait () Int)
(declare-fun a4_15_both_end () Int)
(declare-fun a4_16_wait () Int)
(declare-fun a4_17_wait () Int)
(declare-fun a4_18_race_end () Int)
(declare-fun a4_19_wait () Int)
(declare-fun a4_1_wait () Int)
(declare-fun a4_20_wait () Int)
(declare-fun a4_21_stop () Int)
(declare-fun a4_22_both_end () Int)
(declare-fun a4_2_wait () Int)
(declare-fun a4_3_race_end () Int)
(declare-fun a4_4_wait () Int)
(declare-fun a4_5_wait () Int)
(declare-fun a4_6_stop () Int)
(declare-fun a4_7_both_end () Int)
(declare-fun a4_8_iteration () Int)
(declare-fun a4_9_wait () Int)
(declare-fun a5_10_wait () Int)
(declare-fun a5_11_race_end () Int)
(declare-fun a5_12_wait () Int)
(declare-fun a5_13_wait () Int)
(declare-fun a5_14_stop () Int)
(declare-fun a5_15_both_end () Int)
(declare-fun a5_1_wait () Int)
(declare-fun a5_2_wait () Int)
(declare-fun a5_3_race_end () Int)
(declare-fun a5_4_wait () Int)
(declare-fun a5_5_wait () Int)
(declare-fun a5_6_stop () Int)
(declare-fun a5_7_both_end () Int)
(declare-fun a5_8_iteration () Int)
(declare-fun a5_9_wait () Int)
(declare-fun a6_10_race_end () Int)
(declare-fun a6_11_wait () Int)
(declare-fun a6_12_stop () Int)
(declare-fun a6_13_wait () Int)
(declare-fun a6_14_both_end () Int)
(declare-fun a6_15_iteration () Int)
(declare-fun a6_16_wait () Int)
(declare-fun a6_17_wait () Int)
(declare-fun a6_18_race_end () Int)
(declare-fun a6_19_wait () Int)
(declare-fun a6_1_wait () Int)
(declare-fun a6_20_stop () Int)
(declare-fun a6_21_wait () Int)
(declare-fun a6_22_both_end () Int)
(declare-fun a6_2_wait () Int)
(declare-fun a6_3_race_end () Int)
(declare-fun a6_4_wait () Int)
(declare-fun a6_5_wait () Int)
(declare-fun a6_6_stop () Int)
(declare-fun a6_7_both_end () Int)
(declare-fun a6_8_wait () Int)
(declare-fun a6_9_wait () Int)
(declare-fun a7_10_race_end () Int)
(declare-fun a7_11_wait () Int)
(declare-fun a7_12_stop () Int)
(declare-fun a7_13_wait () Int)
(declare-fun a7_14_both_end () Int)
(declare-fun a7_15_iteration () Int)
(declare-fun a7_16_wait () Int)
(declare-fun a7_17_wait () Int)
(declare-fun a7_18_race_end () Int)
(declare-fun a7_19_wait () Int)
(declare-fun a7_1_wait () Int)
(declare-fun a7_20_wait () Int)
(declare-fun a7_21_stop () Int)
(declare-fun a7_22_both_end () Int)
(declare-fun a7_23_wait () Int)
(declare-fun a7_24_wait () Int)
(declare-fun a7_25_race_end () Int)
(declare-fun a7_26_wait () Int)
(declare-fun a7_27_stop () Int)
(declare-fun a7_28_wait () Int)
(declare-fun a7_29_both_end () Int)
(declare-fun a7_2_wait () Int)
(declare-fun a7_3_race_end () Int)
(declare-fun a7_4_wait () Int)
(declare-fun a7_5_wait () Int)
(declare-fun a7_6_stop () Int)
(declare-fun a7_7_both_end () Int)
(declare-fun a7_8_wait () Int)
(declare-fun a7_9_wait () Int)
(declare-fun a8_10_race_end () Int)
(declare-fun a8_11_wait () Int)
(declare-fun a8_12_stop () Int)
(declare-fun a8_13_wait () Int)
(declare-fun a8_14_both_end () Int)
(declare-fun a8_15_iteration () Int)
(declare-fun a8_16_wait () Int)
(declare-fun a8_17_wait () Int)
(declare-fun a8_18_race_end () Int)
(declare-fun a8_19_wait () Int)
(declare-fun a8_1_wait () Int)
(declare-fun a8_20_stop () Int)
(declare-fun a8_21_wait () Int)
(declare-fun a8_22_both_end () Int)
(declare-fun a8_2_wait () Int)
(declare-fun a8_3_race_end () Int)
(declare-fun a8_4_wait () Int)
(declare-fun a8_5_wait () Int)
(declare-fun a8_6_stop () Int)
(declare-fun a8_7_both_end () Int)
(declare-fun a8_8_wait () Int)
(declare-fun a8_9_wait () Int)
(declare-fun a9_10_race_end () Int)
(declare-fun a9_11_wait () Int)
(declare-fun a9_12_wait () Int)
(declare-fun a9_13_stop () Int)
(declare-fun a9_14_both_end () Int)
(declare-fun a9_15_iteration () Int)
(declare-fun a9_16_wait () Int)
(declare-fun a9_17_wait () Int)
(declare-fun a9_18_race_end () Int)
(declare-fun a9_19_wait () Int)
(declare-fun a9_1_wait () Int)
(declare-fun a9_20_wait () Int)
(declare-fun a9_21_stop () Int)
(declare-fun a9_22_both_end () Int)
(declare-fun a9_2_wait () Int)
(declare-fun a9_3_race_end () Int)
(declare-fun a9_4_wait () Int)
(declare-fun a9_5_stop () Int)
(declare-fun a9_6_wait () Int)
(declare-fun a9_7_both_end () Int)
(declare-fun a9_8_wait () Int)
(declare-fun a9_9_wait () Int)

; alternative 0 of 18
;   #1 wait (line 104, branch p1.body): [0, a0_1_wait), window 1..
;   #2 wait (line 97, branch p1.body > p2.0): [a0_1_wait, a0_2_wait), window 10..10
;   #3 wait (line 95, branch p1.body > p2.1 > p3.0): [a0_1_wait, a0_4_wait), window 1..
;   #4 wait (line 96, branch p1.body > p2.1 > p3.1): [a0_1_wait, a0_5_wait) (active until a0_6_stop), window 10..10
;   #5 send(click) (line 106, branch p1.body): an instant at a0_8_iteration
;   #6 wait (line 104, branch p1.body): [a0_8_iteration, a0_9_wait), window 1..
;   #7 wait (line 97, branch p1.body > p4.0): [a0_9_wait, a0_10_wait), window 10..10
;   #8 wait (line 95, branch p1.body > p4.1 > p5.0): [a0_9_wait, a0_12_wait), window 1..
;   #9 wait (line 96, branch p1.body > p4.1 > p5.1): [a0_9_wait, a0_13_wait) (active until a0_14_stop), window 10..10
(define-fun alt_0 () Bool
 (and (>= a0_1_wait (+ 0 1))
     (>= a0_2_wait (+ a0_1_wait 10))
     (<= a0_2_wait (+ a0_1_wait 10))
     (>= a0_4_wait (+ a0_1_wait 1))
     (>= a0_5_wait (+ a0_1_wait 10))
     (<= a0_5_wait (+ a0_1_wait 10))
     (<= a0_6_stop a0_5_wait)
     (<= a0_6_stop a0_3_race_end)
     (or (= a0_6_stop a0_5_wait) (= a0_6_stop a0_3_race_end))
     (= a0_3_race_end a0_4_wait)
     (>= a0_5_wait a0_3_race_end)
     (>= a0_7_both_end a0_2_wait)
     (>= a0_7_both_end a0_3_race_end)
     (or (= a0_7_both_end a0_2_wait) (= a0_7_both_end a0_3_race_end))
     (>= a0_8_iteration a0_7_both_end)
     (>= a0_9_wait (+ a0_8_iteration 1))
     (>= a0_10_wait (+ a0_9_wait 10))
     (<= a0_10_wait (+ a0_9_wait 10))
     (>= a0_12_wait (+ a0_9_wait 1))
     (>= a0_13_wait (+ a0_9_wait 10))
     (<= a0_13_wait (+ a0_9_wait 10))
     (<= a0_14_stop a0_13_wait)
     (<= a0_14_stop a0_11_race_end)
     (or (= a0_14_stop a0_13_wait) (= a0_14_stop a0_11_race_end))
     (= a0_11_race_end a0_12_wait)
     (>= a0_13_wait a0_11_race_end)
     (>= a0_15_both_end a0_10_wait)
     (>= a0_15_both_end a0_11_race_end)
     (or (= a0_15_both_end a0_10_wait) (= a0_15_both_end a0_11_race_end))))

; alternative 1 of 18
;   #1 wait (line 104, branch p1.body): [0, a1_1_wait), window 1..
;   #2 wait (line 97, branch p1.body > p2.0): [a1_1_wait, a1_2_wait), window 10..10
;   #3 wait (line 95, branch p1.body > p2.1 > p3.0): [a1_1_wait, a1_4_wait), window 1..
;   #4 wait (line 96, branch p1.body > p2.1 > p3.1): [a1_1_wait, a1_5_wait) (active until a1_6_stop), window 10..10
;   #5 send(click) (line 106, branch p1.body): an instant at a1_8_iteration
;   #6 wait (line 104, branch p1.body): [a1_8_iteration, a1_9_wait), window 1..
;   #7 wait (line 97, branch p1.body > p4.0): [a1_9_wait, a1_10_wait), window 10..10
;   #8 wait (line 95, branch p1.body > p4.1 > p5.0): [a1_9_wait, a1_12_wait) (active until a1_13_stop), window 1..
;   #9 wait (line 96, branch p1.body > p4.1 > p5.1): [a1_9_wait, a1_14_wait), window 10..10
;   #10 send(click) (line 106, branch p1.body): an instant at a1_15_both_end
;   #11 wait (line 104, branch p1.body): [a1_15_both_end, a1_16_wait), window 1..
;   #12 wait (line 97, branch p1.body > p6.0): [a1_16_wait, a1_17_wait), window 10..10
;   #13 wait (line 95, branch p1.body > p6.1 > p7.0): [a1_16_wait, a1_19_wait), window 1..
;   #14 wait (line 96, branch p1.body > p6.1 > p7.1): [a1_16_wait, a1_20_wait) (active until a1_21_stop), window 10..10
(define-fun alt_1 () Bool
 (and (>= a1_1_wait (+ 0 1))
     (>= a1_2_wait (+ a1_1_wait 10))
     (<= a1_2_wait (+ a1_1_wait 10))
     (>= a1_4_wait (+ a1_1_wait 1))
     (>= a1_5_wait (+ a1_1_wait 10))
     (<= a1_5_wait (+ a1_1_wait 10))
     (<= a1_6_stop a1_5_wait)
     (<= a1_6_stop a1_3_race_end)
     (or (= a1_6_stop a1_5_wait) (= a1_6_stop a1_3_race_end))
     (= a1_3_race_end a1_4_wait)
     (>= a1_5_wait a1_3_race_end)
     (>= a1_7_both_end a1_2_wait)
     (>= a1_7_both_end a1_3_race_end)
     (or (= a1_7_both_end a1_2_wait) (= a1_7_both_end a1_3_race_end))
     (>= a1_8_iteration a1_7_both_end)
     (>= a1_9_wait (+ a1_8_iteration 1))
     (>= a1_10_wait (+ a1_9_wait 10))
     (<= a1_10_wait (+ a1_9_wait 10))
     (>= a1_12_wait (+ a1_9_wait 1))
     (<= a1_13_stop a1_12_wait)
     (<= a1_13_stop a1_11_race_end)
     (or (= a1_13_stop a1_12_wait) (= a1_13_stop a1_11_race_end))
     (>= a1_14_wait (+ a1_9_wait 10))
     (<= a1_14_wait (+ a1_9_wait 10))
     (= a1_11_race_end a1_14_wait)
     (> a1_12_wait a1_11_race_end)
     (>= a1_15_both_end a1_10_wait)
     (>= a1_15_both_end a1_11_race_end)
     (or (= a1_15_both_end a1_10_wait) (= a1_15_both_end a1_11_race_end))
     (>= a1_16_wait (+ a1_15_both_end 1))
     (>= a1_17_wait (+ a1_16_wait 10))
     (<= a1_17_wait (+ a1_16_wait 10))
     (>= a1_19_wait (+ a1_16_wait 1))
     (>= a1_20_wait (+ a1_16_wait 10))
     (<= a1_20_wait (+ a1_16_wait 10))
     (<= a1_21_stop a1_20_wait)
     (<= a1_21_stop a1_18_race_end)
     (or (= a1_21_stop a1_20_wait) (= a1_21_stop a1_18_race_end))
     (= a1_18_race_end a1_19_wait)
     (>= a1_20_wait a1_18_race_end)
     (>= a1_22_both_end a1_17_wait)
     (>= a1_22_both_end a1_18_race_end)
     (or (= a1_22_both_end a1_17_wait) (= a1_22_both_end a1_18_race_end))))

; alternative 2 of 18
;   #1 wait (line 104, branch p1.body): [0, a2_1_wait), window 1..
;   #2 wait (line 97, branch p1.body > p2.0): [a2_1_wait, a2_2_wait), window 10..10
;   #3 wait (line 95, branch p1.body > p2.1 > p3.0): [a2_1_wait, a2_4_wait), window 1..
;   #4 wait (line 96, branch p1.body > p2.1 > p3.1): [a2_1_wait, a2_5_wait) (active until a2_6_stop), window 10..10
;   #5 send(click) (line 106, branch p1.body): an instant at a2_8_iteration
;   #6 wait (line 104, branch p1.body): [a2_8_iteration, a2_9_wait), window 1..
;   #7 wait (line 97, branch p1.body > p4.0): [a2_9_wait, a2_10_wait), window 10..10
;   #8 wait (line 95, branch p1.body > p4.1 > p5.0): [a2_9_wait, a2_12_wait), window 1..
;   #9 wait (line 96, branch p1.body > p4.1 > p5.1): [a2_9_wait, a2_13_wait) (active until a2_14_stop), window 10..10
(define-fun alt_2 () Bool
 (and (>= a2_1_wait (+ 0 1))
     (>= a2_2_wait (+ a2_1_wait 10))
     (<= a2_2_wait (+ a2_1_wait 10))
     (>= a2_4_wait (+ a2_1_wait 1))
     (>= a2_5_wait (+ a2_1_wait 10))
     (<= a2_5_wait (+ a2_1_wait 10))
     (<= a2_6_stop a2_5_wait)
     (<= a2_6_stop a2_3_race_end)
     (or (= a2_6_stop a2_5_wait) (= a2_6_stop a2_3_race_end))
     (= a2_3_race_end a2_4_wait)
     (>= a2_5_wait a2_3_race_end)
     (>= a2_7_both_end a2_2_wait)
     (>= a2_7_both_end a2_3_race_end)
     (or (= a2_7_both_end a2_2_wait) (= a2_7_both_end a2_3_race_end))
     (>= a2_8_iteration a2_7_both_end)
     (>= a2_9_wait (+ a2_8_iteration 1))
     (>= a2_10_wait (+ a2_9_wait 10))
     (<= a2_10_wait (+ a2_9_wait 10))
     (>= a2_12_wait (+ a2_9_wait 1))
     (>= a2_13_wait (+ a2_9_wait 10))
     (<= a2_13_wait (+ a2_9_wait 10))
     (<= a2_14_stop a2_13_wait)
     (<= a2_14_stop a2_11_race_end)
     (or (= a2_14_stop a2_13_wait) (= a2_14_stop a2_11_race_end))
     (= a2_11_race_end a2_12_wait)
     (>= a2_13_wait a2_11_race_end)
     (>= a2_15_both_end a2_10_wait)
     (>= a2_15_both_end a2_11_race_end)
     (or (= a2_15_both_end a2_10_wait) (= a2_15_both_end a2_11_race_end))))

; alternative 3 of 18
;   #1 wait (line 104, branch p1.body): [0, a3_1_wait), window 1..
;   #2 wait (line 97, branch p1.body > p2.0): [a3_1_wait, a3_2_wait), window 10..10
;   #3 wait (line 95, branch p1.body > p2.1 > p3.0): [a3_1_wait, a3_4_wait), window 1..
;   #4 wait (line 96, branch p1.body > p2.1 > p3.1): [a3_1_wait, a3_5_wait) (active until a3_6_stop), window 10..10
;   #5 send(click) (line 106, branch p1.body): an instant at a3_8_iteration
;   #6 wait (line 104, branch p1.body): [a3_8_iteration, a3_9_wait), window 1..
;   #7 wait (line 97, branch p1.body > p4.0): [a3_9_wait, a3_10_wait), window 10..10
;   #8 wait (line 95, branch p1.body > p4.1 > p5.0): [a3_9_wait, a3_12_wait), window 1..
;   #9 wait (line 96, branch p1.body > p4.1 > p5.1): [a3_9_wait, a3_13_wait) (active until a3_14_stop), window 10..10
(define-fun alt_3 () Bool
 (and (>= a3_1_wait (+ 0 1))
     (>= a3_2_wait (+ a3_1_wait 10))
     (<= a3_2_wait (+ a3_1_wait 10))
     (>= a3_4_wait (+ a3_1_wait 1))
     (>= a3_5_wait (+ a3_1_wait 10))
     (<= a3_5_wait (+ a3_1_wait 10))
     (<= a3_6_stop a3_5_wait)
     (<= a3_6_stop a3_3_race_end)
     (or (= a3_6_stop a3_5_wait) (= a3_6_stop a3_3_race_end))
     (= a3_3_race_end a3_4_wait)
     (>= a3_5_wait a3_3_race_end)
     (>= a3_7_both_end a3_2_wait)
     (>= a3_7_both_end a3_3_race_end)
     (or (= a3_7_both_end a3_2_wait) (= a3_7_both_end a3_3_race_end))
     (>= a3_8_iteration a3_7_both_end)
     (>= a3_9_wait (+ a3_8_iteration 1))
     (>= a3_10_wait (+ a3_9_wait 10))
     (<= a3_10_wait (+ a3_9_wait 10))
     (>= a3_12_wait (+ a3_9_wait 1))
     (>= a3_13_wait (+ a3_9_wait 10))
     (<= a3_13_wait (+ a3_9_wait 10))
     (<= a3_14_stop a3_13_wait)
     (<= a3_14_stop a3_11_race_end)
     (or (= a3_14_stop a3_13_wait) (= a3_14_stop a3_11_race_end))
     (= a3_11_race_end a3_12_wait)
     (>= a3_13_wait a3_11_race_end)
     (>= a3_15_both_end a3_10_wait)
     (>= a3_15_both_end a3_11_race_end)
     (or (= a3_15_both_end a3_10_wait) (= a3_15_both_end a3_11_race_end))))

; alternative 4 of 18
;   #1 wait (line 104, branch p1.body): [0, a4_1_wait), window 1..
;   #2 wait (line 97, branch p1.body > p2.0): [a4_1_wait, a4_2_wait), window 10..10
;   #3 wait (line 95, branch p1.body > p2.1 > p3.0): [a4_1_wait, a4_4_wait), window 1..
;   #4 wait (line 96, branch p1.body > p2.1 > p3.1): [a4_1_wait, a4_5_wait) (active until a4_6_stop), window 10..10
;   #5 send(click) (line 106, branch p1.body): an instant at a4_8_iteration
;   #6 wait (line 104, branch p1.body): [a4_8_iteration, a4_9_wait), window 1..
;   #7 wait (line 97, branch p1.body > p4.0): [a4_9_wait, a4_10_wait), window 10..10
;   #8 wait (line 95, branch p1.body > p4.1 > p5.0): [a4_9_wait, a4_12_wait) (active until a4_13_stop), window 1..
;   #9 wait (line 96, branch p1.body > p4.1 > p5.1): [a4_9_wait, a4_14_wait), window 10..10
;   #10 send(click) (line 106, branch p1.body): an instant at a4_15_both_end
;   #11 wait (line 104, branch p1.body): [a4_15_both_end, a4_16_wait), window 1..
;   #12 wait (line 97, branch p1.body > p6.0): [a4_16_wait, a4_17_wait), window 10..10
;   #13 wait (line 95, branch p1.body > p6.1 > p7.0): [a4_16_wait, a4_19_wait), window 1..
;   #14 wait (line 96, branch p1.body > p6.1 > p7.1): [a4_16_wait, a4_20_wait) (active until a4_21_stop), window 10..10
(define-fun alt_4 () Bool
 (and (>= a4_1_wait (+ 0 1))
     (>= a4_2_wait (+ a4_1_wait 10))
     (<= a4_2_wait (+ a4_1_wait 10))
     (>= a4_4_wait (+ a4_1_wait 1))
     (>= a4_5_wait (+ a4_1_wait 10))
     (<= a4_5_wait (+ a4_1_wait 10))
     (<= a4_6_stop a4_5_wait)
     (<= a4_6_stop a4_3_race_end)
     (or (= a4_6_stop a4_5_wait) (= a4_6_stop a4_3_race_end))
     (= a4_3_race_end a4_4_wait)
     (>= a4_5_wait a4_3_race_end)
     (>= a4_7_both_end a4_2_wait)
     (>= a4_7_both_end a4_3_race_end)
     (or (= a4_7_both_end a4_2_wait) (= a4_7_both_end a4_3_race_end))
     (>= a4_8_iteration a4_7_both_end)
     (>= a4_9_wait (+ a4_8_iteration 1))
     (>= a4_10_wait (+ a4_9_wait 10))
     (<= a4_10_wait (+ a4_9_wait 10))
     (>= a4_12_wait (+ a4_9_wait 1))
     (<= a4_13_stop a4_12_wait)
     (<= a4_13_stop a4_11_race_end)
     (or (= a4_13_stop a4_12_wait) (= a4_13_stop a4_11_race_end))
     (>= a4_14_wait (+ a4_9_wait 10))
     (<= a4_14_wait (+ a4_9_wait 10))
     (= a4_11_race_end a4_14_wait)
     (> a4_12_wait a4_11_race_end)
     (>= a4_15_both_end a4_10_wait)
     (>= a4_15_both_end a4_11_race_end)
     (or (= a4_15_both_end a4_10_wait) (= a4_15_both_end a4_11_race_end))
     (>= a4_16_wait (+ a4_15_both_end 1))
     (>= a4_17_wait (+ a4_16_wait 10))
     (<= a4_17_wait (+ a4_16_wait 10))
     (>= a4_19_wait (+ a4_16_wait 1))
     (>= a4_20_wait (+ a4_16_wait 10))
     (<= a4_20_wait (+ a4_16_wait 10))
     (<= a4_21_stop a4_20_wait)
     (<= a4_21_stop a4_18_race_end)
     (or (= a4_21_stop a4_20_wait) (= a4_21_stop a4_18_race_end))
     (= a4_18_race_end a4_19_wait)
     (>= a4_20_wait a4_18_race_end)
     (>= a4_22_both_end a4_17_wait)
     (>= a4_22_both_end a4_18_race_end)
     (or (= a4_22_both_end a4_17_wait) (= a4_22_both_end a4_18_race_end))))

; alternative 5 of 18
;   #1 wait (line 104, branch p1.body): [0, a5_1_wait), window 1..
;   #2 wait (line 97, branch p1.body > p2.0): [a5_1_wait, a5_2_wait), window 10..10
;   #3 wait (line 95, branch p1.body > p2.1 > p3.0): [a5_1_wait, a5_4_wait), window 1..
;   #4 wait (line 96, branch p1.body > p2.1 > p3.1): [a5_1_wait, a5_5_wait) (active until a5_6_stop), window 10..10
;   #5 send(click) (line 106, branch p1.body): an instant at a5_8_iteration
;   #6 wait (line 104, branch p1.body): [a5_8_iteration, a5_9_wait), window 1..
;   #7 wait (line 97, branch p1.body > p4.0): [a5_9_wait, a5_10_wait), window 10..10
;   #8 wait (line 95, branch p1.body > p4.1 > p5.0): [a5_9_wait, a5_12_wait), window 1..
;   #9 wait (line 96, branch p1.body > p4.1 > p5.1): [a5_9_wait, a5_13_wait) (active until a5_14_stop), window 10..10
(define-fun alt_5 () Bool
 (and (>= a5_1_wait (+ 0 1))
     (>= a5_2_wait (+ a5_1_wait 10))
     (<= a5_2_wait (+ a5_1_wait 10))
     (>= a5_4_wait (+ a5_1_wait 1))
     (>= a5_5_wait (+ a5_1_wait 10))
     (<= a5_5_wait (+ a5_1_wait 10))
     (<= a5_6_stop a5_5_wait)
     (<= a5_6_stop a5_3_race_end)
     (or (= a5_6_stop a5_5_wait) (= a5_6_stop a5_3_race_end))
     (= a5_3_race_end a5_4_wait)
     (>= a5_5_wait a5_3_race_end)
     (>= a5_7_both_end a5_2_wait)
     (>= a5_7_both_end a5_3_race_end)
     (or (= a5_7_both_end a5_2_wait) (= a5_7_both_end a5_3_race_end))
     (>= a5_8_iteration a5_7_both_end)
     (>= a5_9_wait (+ a5_8_iteration 1))
     (>= a5_10_wait (+ a5_9_wait 10))
     (<= a5_10_wait (+ a5_9_wait 10))
     (>= a5_12_wait (+ a5_9_wait 1))
     (>= a5_13_wait (+ a5_9_wait 10))
     (<= a5_13_wait (+ a5_9_wait 10))
     (<= a5_14_stop a5_13_wait)
     (<= a5_14_stop a5_11_race_end)
     (or (= a5_14_stop a5_13_wait) (= a5_14_stop a5_11_race_end))
     (= a5_11_race_end a5_12_wait)
     (>= a5_13_wait a5_11_race_end)
     (>= a5_15_both_end a5_10_wait)
     (>= a5_15_both_end a5_11_race_end)
     (or (= a5_15_both_end a5_10_wait) (= a5_15_both_end a5_11_race_end))))

; alternative 6 of 18
;   #1 wait (line 104, branch p1.body): [0, a6_1_wait), window 1..
;   #2 wait (line 97, branch p1.body > p2.0): [a6_1_wait, a6_2_wait), window 10..10
;   #3 wait (line 95, branch p1.body > p2.1 > p3.0): [a6_1_wait, a6_4_wait), window 1..
;   #4 wait (line 96, branch p1.body > p2.1 > p3.1): [a6_1_wait, a6_5_wait) (active until a6_6_stop), window 10..10
;   #5 send(click) (line 106, branch p1.body): an instant at a6_7_both_end
;   #6 wait (line 104, branch p1.body): [a6_7_both_end, a6_8_wait), window 1..
;   #7 wait (line 97, branch p1.body > p4.0): [a6_8_wait, a6_9_wait), window 10..10
;   #8 wait (line 95, branch p1.body > p4.1 > p5.0): [a6_8_wait, a6_11_wait) (active until a6_12_stop), window 1..
;   #9 wait (line 96, branch p1.body > p4.1 > p5.1): [a6_8_wait, a6_13_wait), window 10..10
;   #10 send(click) (line 106, branch p1.body): an instant at a6_15_iteration
;   #11 wait (line 104, branch p1.body): [a6_15_iteration, a6_16_wait), window 1..
;   #12 wait (line 97, branch p1.body > p6.0): [a6_16_wait, a6_17_wait), window 10..10
;   #13 wait (line 95, branch p1.body > p6.1 > p7.0): [a6_16_wait, a6_19_wait) (active until a6_20_stop), window 1..
;   #14 wait (line 96, branch p1.body > p6.1 > p7.1): [a6_16_wait, a6_21_wait), window 10..10
(define-fun alt_6 () Bool
 (and (>= a6_1_wait (+ 0 1))
     (>= a6_2_wait (+ a6_1_wait 10))
     (<= a6_2_wait (+ a6_1_wait 10))
     (>= a6_4_wait (+ a6_1_wait 1))
     (>= a6_5_wait (+ a6_1_wait 10))
     (<= a6_5_wait (+ a6_1_wait 10))
     (<= a6_6_stop a6_5_wait)
     (<= a6_6_stop a6_3_race_end)
     (or (= a6_6_stop a6_5_wait) (= a6_6_stop a6_3_race_end))
     (= a6_3_race_end a6_4_wait)
     (>= a6_5_wait a6_3_race_end)
     (>= a6_7_both_end a6_2_wait)
     (>= a6_7_both_end a6_3_race_end)
     (or (= a6_7_both_end a6_2_wait) (= a6_7_both_end a6_3_race_end))
     (>= a6_8_wait (+ a6_7_both_end 1))
     (>= a6_9_wait (+ a6_8_wait 10))
     (<= a6_9_wait (+ a6_8_wait 10))
     (>= a6_11_wait (+ a6_8_wait 1))
     (<= a6_12_stop a6_11_wait)
     (<= a6_12_stop a6_10_race_end)
     (or (= a6_12_stop a6_11_wait) (= a6_12_stop a6_10_race_end))
     (>= a6_13_wait (+ a6_8_wait 10))
     (<= a6_13_wait (+ a6_8_wait 10))
     (= a6_10_race_end a6_13_wait)
     (> a6_11_wait a6_10_race_end)
     (>= a6_14_both_end a6_9_wait)
     (>= a6_14_both_end a6_10_race_end)
     (or (= a6_14_both_end a6_9_wait) (= a6_14_both_end a6_10_race_end))
     (>= a6_15_iteration a6_14_both_end)
     (>= a6_16_wait (+ a6_15_iteration 1))
     (>= a6_17_wait (+ a6_16_wait 10))
     (<= a6_17_wait (+ a6_16_wait 10))
     (>= a6_19_wait (+ a6_16_wait 1))
     (<= a6_20_stop a6_19_wait)
     (<= a6_20_stop a6_18_race_end)
     (or (= a6_20_stop a6_19_wait) (= a6_20_stop a6_18_race_end))
     (>= a6_21_wait (+ a6_16_wait 10))
     (<= a6_21_wait (+ a6_16_wait 10))
     (= a6_18_race_end a6_21_wait)
     (> a6_19_wait a6_18_race_end)
     (>= a6_22_both_end a6_17_wait)
     (>= a6_22_both_end a6_18_race_end)
     (or (= a6_22_both_end a6_17_wait) (= a6_22_both_end a6_18_race_end))))

; alternative 7 of 18
;   #1 wait (line 104, branch p1.body): [0, a7_1_wait), window 1..
;   #2 wait (line 97, branch p1.body > p2.0): [a7_1_wait, a7_2_wait), window 10..10
;   #3 wait (line 95, branch p1.body > p2.1 > p3.0): [a7_1_wait, a7_4_wait), window 1..
;   #4 wait (line 96, branch p1.body > p2.1 > p3.1): [a7_1_wait, a7_5_wait) (active until a7_6_stop), window 10..10
;   #5 send(click) (line 106, branch p1.body): an instant at a7_7_both_end
;   #6 wait (line 104, branch p1.body): [a7_7_both_end, a7_8_wait), window 1..
;   #7 wait (line 97, branch p1.body > p4.0): [a7_8_wait, a7_9_wait), window 10..10
;   #8 wait (line 95, branch p1.body > p4.1 > p5.0): [a7_8_wait, a7_11_wait) (active until a7_12_stop), window 1..
;   #9 wait (line 96, branch p1.body > p4.1 > p5.1): [a7_8_wait, a7_13_wait), window 10..10
;   #10 send(click) (line 106, branch p1.body): an instant at a7_15_iteration
;   #11 wait (line 104, branch p1.body): [a7_15_iteration, a7_16_wait), window 1..
;   #12 wait (line 97, branch p1.body > p6.0): [a7_16_wait, a7_17_wait), window 10..10
;   #13 wait (line 95, branch p1.body > p6.1 > p7.0): [a7_16_wait, a7_19_wait), window 1..
;   #14 wait (line 96, branch p1.body > p6.1 > p7.1): [a7_16_wait, a7_20_wait) (active until a7_21_stop), window 10..10
;   #15 send(click) (line 106, branch p1.body): an instant at a7_22_both_end
;   #16 wait (line 104, branch p1.body): [a7_22_both_end, a7_23_wait), window 1..
;   #17 wait (line 97, branch p1.body > p8.0): [a7_23_wait, a7_24_wait), window 10..10
;   #18 wait (line 95, branch p1.body > p8.1 > p9.0): [a7_23_wait, a7_26_wait) (active until a7_27_stop), window 1..
;   #19 wait (line 96, branch p1.body > p8.1 > p9.1): [a7_23_wait, a7_28_wait), window 10..10
(define-fun alt_7 () Bool
 (and (>= a7_1_wait (+ 0 1))
     (>= a7_2_wait (+ a7_1_wait 10))
     (<= a7_2_wait (+ a7_1_wait 10))
     (>= a7_4_wait (+ a7_1_wait 1))
     (>= a7_5_wait (+ a7_1_wait 10))
     (<= a7_5_wait (+ a7_1_wait 10))
     (<= a7_6_stop a7_5_wait)
     (<= a7_6_stop a7_3_race_end)
     (or (= a7_6_stop a7_5_wait) (= a7_6_stop a7_3_race_end))
     (= a7_3_race_end a7_4_wait)
     (>= a7_5_wait a7_3_race_end)
     (>= a7_7_both_end a7_2_wait)
     (>= a7_7_both_end a7_3_race_end)
     (or (= a7_7_both_end a7_2_wait) (= a7_7_both_end a7_3_race_end))
     (>= a7_8_wait (+ a7_7_both_end 1))
     (>= a7_9_wait (+ a7_8_wait 10))
     (<= a7_9_wait (+ a7_8_wait 10))
     (>= a7_11_wait (+ a7_8_wait 1))
     (<= a7_12_stop a7_11_wait)
     (<= a7_12_stop a7_10_race_end)
     (or (= a7_12_stop a7_11_wait) (= a7_12_stop a7_10_race_end))
     (>= a7_13_wait (+ a7_8_wait 10))
     (<= a7_13_wait (+ a7_8_wait 10))
     (= a7_10_race_end a7_13_wait)
     (> a7_11_wait a7_10_race_end)
     (>= a7_14_both_end a7_9_wait)
     (>= a7_14_both_end a7_10_race_end)
     (or (= a7_14_both_end a7_9_wait) (= a7_14_both_end a7_10_race_end))
     (>= a7_15_iteration a7_14_both_end)
     (>= a7_16_wait (+ a7_15_iteration 1))
     (>= a7_17_wait (+ a7_16_wait 10))
     (<= a7_17_wait (+ a7_16_wait 10))
     (>= a7_19_wait (+ a7_16_wait 1))
     (>= a7_20_wait (+ a7_16_wait 10))
     (<= a7_20_wait (+ a7_16_wait 10))
     (<= a7_21_stop a7_20_wait)
     (<= a7_21_stop a7_18_race_end)
     (or (= a7_21_stop a7_20_wait) (= a7_21_stop a7_18_race_end))
     (= a7_18_race_end a7_19_wait)
     (>= a7_20_wait a7_18_race_end)
     (>= a7_22_both_end a7_17_wait)
     (>= a7_22_both_end a7_18_race_end)
     (or (= a7_22_both_end a7_17_wait) (= a7_22_both_end a7_18_race_end))
     (>= a7_23_wait (+ a7_22_both_end 1))
     (>= a7_24_wait (+ a7_23_wait 10))
     (<= a7_24_wait (+ a7_23_wait 10))
     (>= a7_26_wait (+ a7_23_wait 1))
     (<= a7_27_stop a7_26_wait)
     (<= a7_27_stop a7_25_race_end)
     (or (= a7_27_stop a7_26_wait) (= a7_27_stop a7_25_race_end))
     (>= a7_28_wait (+ a7_23_wait 10))
     (<= a7_28_wait (+ a7_23_wait 10))
     (= a7_25_race_end a7_28_wait)
     (> a7_26_wait a7_25_race_end)
     (>= a7_29_both_end a7_24_wait)
     (>= a7_29_both_end a7_25_race_end)
     (or (= a7_29_both_end a7_24_wait) (= a7_29_both_end a7_25_race_end))))

; alternative 8 of 18
;   #1 wait (line 104, branch p1.body): [0, a8_1_wait), window 1..
;   #2 wait (line 97, branch p1.body > p2.0): [a8_1_wait, a8_2_wait), window 10..10
;   #3 wait (line 95, branch p1.body > p2.1 > p3.0): [a8_1_wait, a8_4_wait), window 1..
;   #4 wait (line 96, branch p1.body > p2.1 > p3.1): [a8_1_wait, a8_5_wait) (active until a8_6_stop), window 10..10
;   #5 send(click) (line 106, branch p1.body): an instant at a8_7_both_end
;   #6 wait (line 104, branch p1.body): [a8_7_both_end, a8_8_wait), window 1..
;   #7 wait (line 97, branch p1.body > p4.0): [a8_8_wait, a8_9_wait), window 10..10
;   #8 wait (line 95, branch p1.body > p4.1 > p5.0): [a8_8_wait, a8_11_wait) (active until a8_12_stop), window 1..
;   #9 wait (line 96, branch p1.body > p4.1 > p5.1): [a8_8_wait, a8_13_wait), window 10..10
;   #10 send(click) (line 106, branch p1.body): an instant at a8_15_iteration
;   #11 wait (line 104, branch p1.body): [a8_15_iteration, a8_16_wait), window 1..
;   #12 wait (line 97, branch p1.body > p6.0): [a8_16_wait, a8_17_wait), window 10..10
;   #13 wait (line 95, branch p1.body > p6.1 > p7.0): [a8_16_wait, a8_19_wait) (active until a8_20_stop), window 1..
;   #14 wait (line 96, branch p1.body > p6.1 > p7.1): [a8_16_wait, a8_21_wait), window 10..10
(define-fun alt_8 () Bool
 (and (>= a8_1_wait (+ 0 1))
     (>= a8_2_wait (+ a8_1_wait 10))
     (<= a8_2_wait (+ a8_1_wait 10))
     (>= a8_4_wait (+ a8_1_wait 1))
     (>= a8_5_wait (+ a8_1_wait 10))
     (<= a8_5_wait (+ a8_1_wait 10))
     (<= a8_6_stop a8_5_wait)
     (<= a8_6_stop a8_3_race_end)
     (or (= a8_6_stop a8_5_wait) (= a8_6_stop a8_3_race_end))
     (= a8_3_race_end a8_4_wait)
     (>= a8_5_wait a8_3_race_end)
     (>= a8_7_both_end a8_2_wait)
     (>= a8_7_both_end a8_3_race_end)
     (or (= a8_7_both_end a8_2_wait) (= a8_7_both_end a8_3_race_end))
     (>= a8_8_wait (+ a8_7_both_end 1))
     (>= a8_9_wait (+ a8_8_wait 10))
     (<= a8_9_wait (+ a8_8_wait 10))
     (>= a8_11_wait (+ a8_8_wait 1))
     (<= a8_12_stop a8_11_wait)
     (<= a8_12_stop a8_10_race_end)
     (or (= a8_12_stop a8_11_wait) (= a8_12_stop a8_10_race_end))
     (>= a8_13_wait (+ a8_8_wait 10))
     (<= a8_13_wait (+ a8_8_wait 10))
     (= a8_10_race_end a8_13_wait)
     (> a8_11_wait a8_10_race_end)
     (>= a8_14_both_end a8_9_wait)
     (>= a8_14_both_end a8_10_race_end)
     (or (= a8_14_both_end a8_9_wait) (= a8_14_both_end a8_10_race_end))
     (>= a8_15_iteration a8_14_both_end)
     (>= a8_16_wait (+ a8_15_iteration 1))
     (>= a8_17_wait (+ a8_16_wait 10))
     (<= a8_17_wait (+ a8_16_wait 10))
     (>= a8_19_wait (+ a8_16_wait 1))
     (<= a8_20_stop a8_19_wait)
     (<= a8_20_stop a8_18_race_end)
     (or (= a8_20_stop a8_19_wait) (= a8_20_stop a8_18_race_end))
     (>= a8_21_wait (+ a8_16_wait 10))
     (<= a8_21_wait (+ a8_16_wait 10))
     (= a8_18_race_end a8_21_wait)
     (> a8_19_wait a8_18_race_end)
     (>= a8_22_both_end a8_17_wait)
     (>= a8_22_both_end a8_18_race_end)
     (or (= a8_22_both_end a8_17_wait) (= a8_22_both_end a8_18_race_end))))

; alternative 9 of 18
;   #1 wait (line 104, branch p1.body): [0, a9_1_wait), window 1..
;   #2 wait (line 97, branch p1.body > p2.0): [a9_1_wait, a9_2_wait), window 10..10
;   #3 wait (line 95, branch p1.body > p2.1 > p3.0): [a9_1_wait, a9_4_wait) (active until a9_5_stop), window 1..
;   #4 wait (line 96, branch p1.body > p2.1 > p3.1): [a9_1_wait, a9_6_wait), window 10..10
;   #5 send(click) (line 106, branch p1.body): an instant at a9_7_both_end
;   #6 wait (line 104, branch p1.body): [a9_7_both_end, a9_8_wait), window 1..
;   #7 wait (line 97, branch p1.body > p4.0): [a9_8_wait, a9_9_wait), window 10..10
;   #8 wait (line 95, branch p1.body > p4.1 > p5.0): [a9_8_wait, a9_11_wait), window 1..
;   #9 wait (line 96, branch p1.body > p4.1 > p5.1): [a9_8_wait, a9_12_wait) (active until a9_13_stop), window 10..10
;   #10 send(click) (line 106, branch p1.body): an instant at a9_15_iteration
;   #11 wait (line 104, branch p1.body): [a9_15_iteration, a9_16_wait), window 1..
;   #12 wait (line 97, branch p1.body > p6.0): [a9_16_wait, a9_17_wait), window 10..10
;   #13 wait (line 95, branch p1.body > p6.1 > p7.0): [a9_16_wait, a9_19_wait), window 1..
;   #14 wait (line 96, branch p1.body > p6.1 > p7.1): [a9_16_wait, a9_20_wait) (active until a9_21_stop), window 10..10
(define-fun alt_9 () Bool
 (and (>= a9_1_wait (+ 0 1))
     (>= a9_2_wait (+ a9_1_wait 10))
     (<= a9_2_wait (+ a9_1_wait 10))
     (>= a9_4_wait (+ a9_1_wait 1))
     (<= a9_5_stop a9_4_wait)
     (<= a9_5_stop a9_3_race_end)
     (or (= a9_5_stop a9_4_wait) (= a9_5_stop a9_3_race_end))
     (>= a9_6_wait (+ a9_1_wait 10))
     (<= a9_6_wait (+ a9_1_wait 10))
     (= a9_3_race_end a9_6_wait)
     (> a9_4_wait a9_3_race_end)
     (>= a9_7_both_end a9_2_wait)
     (>= a9_7_both_end a9_3_race_end)
     (or (= a9_7_both_end a9_2_wait) (= a9_7_both_end a9_3_race_end))
     (>= a9_8_wait (+ a9_7_both_end 1))
     (>= a9_9_wait (+ a9_8_wait 10))
     (<= a9_9_wait (+ a9_8_wait 10))
     (>= a9_11_wait (+ a9_8_wait 1))
     (>= a9_12_wait (+ a9_8_wait 10))
     (<= a9_12_wait (+ a9_8_wait 10))
     (<= a9_13_stop a9_12_wait)
     (<= a9_13_stop a9_10_race_end)
     (or (= a9_13_stop a9_12_wait) (= a9_13_stop a9_10_race_end))
     (= a9_10_race_end a9_11_wait)
     (>= a9_12_wait a9_10_race_end)
     (>= a9_14_both_end a9_9_wait)
     (>= a9_14_both_end a9_10_race_end)
     (or (= a9_14_both_end a9_9_wait) (= a9_14_both_end a9_10_race_end))
     (>= a9_15_iteration a9_14_both_end)
     (>= a9_16_wait (+ a9_15_iteration 1))
     (>= a9_17_wait (+ a9_16_wait 10))
     (<= a9_17_wait (+ a9_16_wait 10))
     (>= a9_19_wait (+ a9_16_wait 1))
     (>= a9_20_wait (+ a9_16_wait 10))
     (<= a9_20_wait (+ a9_16_wait 10))
     (<= a9_21_stop a9_20_wait)
     (<= a9_21_stop a9_18_race_end)
     (or (= a9_21_stop a9_20_wait) (= a9_21_stop a9_18_race_end))
     (= a9_18_race_end a9_19_wait)
     (>= a9_20_wait a9_18_race_end)
     (>= a9_22_both_end a9_17_wait)
     (>= a9_22_both_end a9_18_race_end)
     (or (= a9_22_both_end a9_17_wait) (= a9_22_both_end a9_18_race_end))))

; alternative 10 of 18
;   #1 wait (line 104, branch p1.body): [0, a10_1_wait), window 1..
;   #2 wait (line 97, branch p1.body > p2.0): [a10_1_wait, a10_2_wait), window 10..10
;   #3 wait (line 95, branch p1.body > p2.1 > p3.0): [a10_1_wait, a10_4_wait) (active until a10_5_stop), window 1..
;   #4 wait (line 96, branch p1.body > p2.1 > p3.1): [a10_1_wait, a10_6_wait), window 10..10
;   #5 send(click) (line 106, branch p1.body): an instant at a10_7_both_end
;   #6 wait (line 104, branch p1.body): [a10_7_both_end, a10_8_wait), window 1..
;   #7 wait (line 97, branch p1.body > p4.0): [a10_8_wait, a10_9_wait), window 10..10
;   #8 wait (line 95, branch p1.body > p4.1 > p5.0): [a10_8_wait, a10_11_wait), window 1..
;   #9 wait (line 96, branch p1.body > p4.1 > p5.1): [a10_8_wait, a10_12_wait) (active until a10_13_stop), window 10..10
;   #10 send(click) (line 106, branch p1.body): an instant at a10_15_iteration
;   #11 wait (line 104, branch p1.body): [a10_15_iteration, a10_16_wait), window 1..
;   #12 wait (line 97, branch p1.body > p6.0): [a10_16_wait, a10_17_wait), window 10..10
;   #13 wait (line 95, branch p1.body > p6.1 > p7.0): [a10_16_wait, a10_19_wait) (active until a10_20_stop), window 1..
;   #14 wait (line 96, branch p1.body > p6.1 > p7.1): [a10_16_wait, a10_21_wait), window 10..10
;   #15 send(click) (line 106, branch p1.body): an instant at a10_22_both_end
;   #16 wait (line 104, branch p1.body): [a10_22_both_end, a10_23_wait), window 1..
;   #17 wait (line 97, branch p1.body > p8.0): [a10_23_wait, a10_24_wait), window 10..10
;   #18 wait (line 95, branch p1.body > p8.1 > p9.0): [a10_23_wait, a10_26_wait), window 1..
;   #19 wait (line 96, branch p1.body > p8.1 > p9.1): [a10_23_wait, a10_27_wait) (active until a10_28_stop), window 10..10
(define-fun alt_10 () Bool
 (and (>= a10_1_wait (+ 0 1))
     (>= a10_2_wait (+ a10_1_wait 10))
     (<= a10_2_wait (+ a10_1_wait 10))
     (>= a10_4_wait (+ a10_1_wait 1))
     (<= a10_5_stop a10_4_wait)
     (<= a10_5_stop a10_3_race_end)
     (or (= a10_5_stop a10_4_wait) (= a10_5_stop a10_3_race_end))
     (>= a10_6_wait (+ a10_1_wait 10))
     (<= a10_6_wait (+ a10_1_wait 10))
     (= a10_3_race_end a10_6_wait)
     (> a10_4_wait a10_3_race_end)
     (>= a10_7_both_end a10_2_wait)
     (>= a10_7_both_end a10_3_race_end)
     (or (= a10_7_both_end a10_2_wait) (= a10_7_both_end a10_3_race_end))
     (>= a10_8_wait (+ a10_7_both_end 1))
     (>= a10_9_wait (+ a10_8_wait 10))
     (<= a10_9_wait (+ a10_8_wait 10))
     (>= a10_11_wait (+ a10_8_wait 1))
     (>= a10_12_wait (+ a10_8_wait 10))
     (<= a10_12_wait (+ a10_8_wait 10))
     (<= a10_13_stop a10_12_wait)
     (<= a10_13_stop a10_10_race_end)
     (or (= a10_13_stop a10_12_wait) (= a10_13_stop a10_10_race_end))
     (= a10_10_race_end a10_11_wait)
     (>= a10_12_wait a10_10_race_end)
     (>= a10_14_both_end a10_9_wait)
     (>= a10_14_both_end a10_10_race_end)
     (or (= a10_14_both_end a10_9_wait) (= a10_14_both_end a10_10_race_end))
     (>= a10_15_iteration a10_14_both_end)
     (>= a10_16_wait (+ a10_15_iteration 1))
     (>= a10_17_wait (+ a10_16_wait 10))
     (<= a10_17_wait (+ a10_16_wait 10))
     (>= a10_19_wait (+ a10_16_wait 1))
     (<= a10_20_stop a10_19_wait)
     (<= a10_20_stop a10_18_race_end)
     (or (= a10_20_stop a10_19_wait) (= a10_20_stop a10_18_race_end))
     (>= a10_21_wait (+ a10_16_wait 10))
     (<= a10_21_wait (+ a10_16_wait 10))
     (= a10_18_race_end a10_21_wait)
     (> a10_19_wait a10_18_race_end)
     (>= a10_22_both_end a10_17_wait)
     (>= a10_22_both_end a10_18_race_end)
     (or (= a10_22_both_end a10_17_wait) (= a10_22_both_end a10_18_race_end))
     (>= a10_23_wait (+ a10_22_both_end 1))
     (>= a10_24_wait (+ a10_23_wait 10))
     (<= a10_24_wait (+ a10_23_wait 10))
     (>= a10_26_wait (+ a10_23_wait 1))
     (>= a10_27_wait (+ a10_23_wait 10))
     (<= a10_27_wait (+ a10_23_wait 10))
     (<= a10_28_stop a10_27_wait)
     (<= a10_28_stop a10_25_race_end)
     (or (= a10_28_stop a10_27_wait) (= a10_28_stop a10_25_race_end))
     (= a10_25_race_end a10_26_wait)
     (>= a10_27_wait a10_25_race_end)
     (>= a10_29_both_end a10_24_wait)
     (>= a10_29_both_end a10_25_race_end)
     (or (= a10_29_both_end a10_24_wait) (= a10_29_both_end a10_25_race_end))))

; alternative 11 of 18
;   #1 wait (line 104, branch p1.body): [0, a11_1_wait), window 1..
;   #2 wait (line 97, branch p1.body > p2.0): [a11_1_wait, a11_2_wait), window 10..10
;   #3 wait (line 95, branch p1.body > p2.1 > p3.0): [a11_1_wait, a11_4_wait) (active until a11_5_stop), window 1..
;   #4 wait (line 96, branch p1.body > p2.1 > p3.1): [a11_1_wait, a11_6_wait), window 10..10
;   #5 send(click) (line 106, branch p1.body): an instant at a11_7_both_end
;   #6 wait (line 104, branch p1.body): [a11_7_both_end, a11_8_wait), window 1..
;   #7 wait (line 97, branch p1.body > p4.0): [a11_8_wait, a11_9_wait), window 10..10
;   #8 wait (line 95, branch p1.body > p4.1 > p5.0): [a11_8_wait, a11_11_wait), window 1..
;   #9 wait (line 96, branch p1.body > p4.1 > p5.1): [a11_8_wait, a11_12_wait) (active until a11_13_stop), window 10..10
;   #10 send(click) (line 106, branch p1.body): an instant at a11_15_iteration
;   #11 wait (line 104, branch p1.body): [a11_15_iteration, a11_16_wait), window 1..
;   #12 wait (line 97, branch p1.body > p6.0): [a11_16_wait, a11_17_wait), window 10..10
;   #13 wait (line 95, branch p1.body > p6.1 > p7.0): [a11_16_wait, a11_19_wait), window 1..
;   #14 wait (line 96, branch p1.body > p6.1 > p7.1): [a11_16_wait, a11_20_wait) (active until a11_21_stop), window 10..10
(define-fun alt_11 () Bool
 (and (>= a11_1_wait (+ 0 1))
     (>= a11_2_wait (+ a11_1_wait 10))
     (<= a11_2_wait (+ a11_1_wait 10))
     (>= a11_4_wait (+ a11_1_wait 1))
     (<= a11_5_stop a11_4_wait)
     (<= a11_5_stop a11_3_race_end)
     (or (= a11_5_stop a11_4_wait) (= a11_5_stop a11_3_race_end))
     (>= a11_6_wait (+ a11_1_wait 10))
     (<= a11_6_wait (+ a11_1_wait 10))
     (= a11_3_race_end a11_6_wait)
     (> a11_4_wait a11_3_race_end)
     (>= a11_7_both_end a11_2_wait)
     (>= a11_7_both_end a11_3_race_end)
     (or (= a11_7_both_end a11_2_wait) (= a11_7_both_end a11_3_race_end))
     (>= a11_8_wait (+ a11_7_both_end 1))
     (>= a11_9_wait (+ a11_8_wait 10))
     (<= a11_9_wait (+ a11_8_wait 10))
     (>= a11_11_wait (+ a11_8_wait 1))
     (>= a11_12_wait (+ a11_8_wait 10))
     (<= a11_12_wait (+ a11_8_wait 10))
     (<= a11_13_stop a11_12_wait)
     (<= a11_13_stop a11_10_race_end)
     (or (= a11_13_stop a11_12_wait) (= a11_13_stop a11_10_race_end))
     (= a11_10_race_end a11_11_wait)
     (>= a11_12_wait a11_10_race_end)
     (>= a11_14_both_end a11_9_wait)
     (>= a11_14_both_end a11_10_race_end)
     (or (= a11_14_both_end a11_9_wait) (= a11_14_both_end a11_10_race_end))
     (>= a11_15_iteration a11_14_both_end)
     (>= a11_16_wait (+ a11_15_iteration 1))
     (>= a11_17_wait (+ a11_16_wait 10))
     (<= a11_17_wait (+ a11_16_wait 10))
     (>= a11_19_wait (+ a11_16_wait 1))
     (>= a11_20_wait (+ a11_16_wait 10))
     (<= a11_20_wait (+ a11_16_wait 10))
     (<= a11_21_stop a11_20_wait)
     (<= a11_21_stop a11_18_race_end)
     (or (= a11_21_stop a11_20_wait) (= a11_21_stop a11_18_race_end))
     (= a11_18_race_end a11_19_wait)
     (>= a11_20_wait a11_18_race_end)
     (>= a11_22_both_end a11_17_wait)
     (>= a11_22_both_end a11_18_race_end)
     (or (= a11_22_both_end a11_17_wait) (= a11_22_both_end a11_18_race_end))))

; alternative 12 of 18
;   #1 wait (line 104, branch p1.body): [0, a12_1_wait), window 1..
;   #2 wait (line 97, branch p1.body > p2.0): [a12_1_wait, a12_2_wait), window 10..10
;   #3 wait (line 95, branch p1.body > p2.1 > p3.0): [a12_1_wait, a12_4_wait) (active until a12_5_stop), window 1..
;   #4 wait (line 96, branch p1.body > p2.1 > p3.1): [a12_1_wait, a12_6_wait), window 10..10
;   #5 send(click) (line 106, branch p1.body): an instant at a12_8_iteration
;   #6 wait (line 104, branch p1.body): [a12_8_iteration, a12_9_wait), window 1..
;   #7 wait (line 97, branch p1.body > p4.0): [a12_9_wait, a12_10_wait), window 10..10
;   #8 wait (line 95, branch p1.body > p4.1 > p5.0): [a12_9_wait, a12_12_wait) (active until a12_13_stop), window 1..
;   #9 wait (line 96, branch p1.body > p4.1 > p5.1): [a12_9_wait, a12_14_wait), window 10..10
(define-fun alt_12 () Bool
 (and (>= a12_1_wait (+ 0 1))
     (>= a12_2_wait (+ a12_1_wait 10))
     (<= a12_2_wait (+ a12_1_wait 10))
     (>= a12_4_wait (+ a12_1_wait 1))
     (<= a12_5_stop a12_4_wait)
     (<= a12_5_stop a12_3_race_end)
     (or (= a12_5_stop a12_4_wait) (= a12_5_stop a12_3_race_end))
     (>= a12_6_wait (+ a12_1_wait 10))
     (<= a12_6_wait (+ a12_1_wait 10))
     (= a12_3_race_end a12_6_wait)
     (> a12_4_wait a12_3_race_end)
     (>= a12_7_both_end a12_2_wait)
     (>= a12_7_both_end a12_3_race_end)
     (or (= a12_7_both_end a12_2_wait) (= a12_7_both_end a12_3_race_end))
     (>= a12_8_iteration a12_7_both_end)
     (>= a12_9_wait (+ a12_8_iteration 1))
     (>= a12_10_wait (+ a12_9_wait 10))
     (<= a12_10_wait (+ a12_9_wait 10))
     (>= a12_12_wait (+ a12_9_wait 1))
     (<= a12_13_stop a12_12_wait)
     (<= a12_13_stop a12_11_race_end)
     (or (= a12_13_stop a12_12_wait) (= a12_13_stop a12_11_race_end))
     (>= a12_14_wait (+ a12_9_wait 10))
     (<= a12_14_wait (+ a12_9_wait 10))
     (= a12_11_race_end a12_14_wait)
     (> a12_12_wait a12_11_race_end)
     (>= a12_15_both_end a12_10_wait)
     (>= a12_15_both_end a12_11_race_end)
     (or (= a12_15_both_end a12_10_wait) (= a12_15_both_end a12_11_race_end))))

; alternative 13 of 18
;   #1 wait (line 104, branch p1.body): [0, a13_1_wait), window 1..
;   #2 wait (line 97, branch p1.body > p2.0): [a13_1_wait, a13_2_wait), window 10..10
;   #3 wait (line 95, branch p1.body > p2.1 > p3.0): [a13_1_wait, a13_4_wait) (active until a13_5_stop), window 1..
;   #4 wait (line 96, branch p1.body > p2.1 > p3.1): [a13_1_wait, a13_6_wait), window 10..10
;   #5 send(click) (line 106, branch p1.body): an instant at a13_8_iteration
;   #6 wait (line 104, branch p1.body): [a13_8_iteration, a13_9_wait), window 1..
;   #7 wait (line 97, branch p1.body > p4.0): [a13_9_wait, a13_10_wait), window 10..10
;   #8 wait (line 95, branch p1.body > p4.1 > p5.0): [a13_9_wait, a13_12_wait), window 1..
;   #9 wait (line 96, branch p1.body > p4.1 > p5.1): [a13_9_wait, a13_13_wait) (active until a13_14_stop), window 10..10
;   #10 send(click) (line 106, branch p1.body): an instant at a13_15_both_end
;   #11 wait (line 104, branch p1.body): [a13_15_both_end, a13_16_wait), window 1..
;   #12 wait (line 97, branch p1.body > p6.0): [a13_16_wait, a13_17_wait), window 10..10
;   #13 wait (line 95, branch p1.body > p6.1 > p7.0): [a13_16_wait, a13_19_wait) (active until a13_20_stop), window 1..
;   #14 wait (line 96, branch p1.body > p6.1 > p7.1): [a13_16_wait, a13_21_wait), window 10..10
(define-fun alt_13 () Bool
 (and (>= a13_1_wait (+ 0 1))
     (>= a13_2_wait (+ a13_1_wait 10))
     (<= a13_2_wait (+ a13_1_wait 10))
     (>= a13_4_wait (+ a13_1_wait 1))
     (<= a13_5_stop a13_4_wait)
     (<= a13_5_stop a13_3_race_end)
     (or (= a13_5_stop a13_4_wait) (= a13_5_stop a13_3_race_end))
     (>= a13_6_wait (+ a13_1_wait 10))
     (<= a13_6_wait (+ a13_1_wait 10))
     (= a13_3_race_end a13_6_wait)
     (> a13_4_wait a13_3_race_end)
     (>= a13_7_both_end a13_2_wait)
     (>= a13_7_both_end a13_3_race_end)
     (or (= a13_7_both_end a13_2_wait) (= a13_7_both_end a13_3_race_end))
     (>= a13_8_iteration a13_7_both_end)
     (>= a13_9_wait (+ a13_8_iteration 1))
     (>= a13_10_wait (+ a13_9_wait 10))
     (<= a13_10_wait (+ a13_9_wait 10))
     (>= a13_12_wait (+ a13_9_wait 1))
     (>= a13_13_wait (+ a13_9_wait 10))
     (<= a13_13_wait (+ a13_9_wait 10))
     (<= a13_14_stop a13_13_wait)
     (<= a13_14_stop a13_11_race_end)
     (or (= a13_14_stop a13_13_wait) (= a13_14_stop a13_11_race_end))
     (= a13_11_race_end a13_12_wait)
     (>= a13_13_wait a13_11_race_end)
     (>= a13_15_both_end a13_10_wait)
     (>= a13_15_both_end a13_11_race_end)
     (or (= a13_15_both_end a13_10_wait) (= a13_15_both_end a13_11_race_end))
     (>= a13_16_wait (+ a13_15_both_end 1))
     (>= a13_17_wait (+ a13_16_wait 10))
     (<= a13_17_wait (+ a13_16_wait 10))
     (>= a13_19_wait (+ a13_16_wait 1))
     (<= a13_20_stop a13_19_wait)
     (<= a13_20_stop a13_18_race_end)
     (or (= a13_20_stop a13_19_wait) (= a13_20_stop a13_18_race_end))
     (>= a13_21_wait (+ a13_16_wait 10))
     (<= a13_21_wait (+ a13_16_wait 10))
     (= a13_18_race_end a13_21_wait)
     (> a13_19_wait a13_18_race_end)
     (>= a13_22_both_end a13_17_wait)
     (>= a13_22_both_end a13_18_race_end)
     (or (= a13_22_both_end a13_17_wait) (= a13_22_both_end a13_18_race_end))))

; alternative 14 of 18
;   #1 wait (line 104, branch p1.body): [0, a14_1_wait), window 1..
;   #2 wait (line 97, branch p1.body > p2.0): [a14_1_wait, a14_2_wait), window 10..10
;   #3 wait (line 95, branch p1.body > p2.1 > p3.0): [a14_1_wait, a14_4_wait) (active until a14_5_stop), window 1..
;   #4 wait (line 96, branch p1.body > p2.1 > p3.1): [a14_1_wait, a14_6_wait), window 10..10
;   #5 send(click) (line 106, branch p1.body): an instant at a14_8_iteration
;   #6 wait (line 104, branch p1.body): [a14_8_iteration, a14_9_wait), window 1..
;   #7 wait (line 97, branch p1.body > p4.0): [a14_9_wait, a14_10_wait), window 10..10
;   #8 wait (line 95, branch p1.body > p4.1 > p5.0): [a14_9_wait, a14_12_wait) (active until a14_13_stop), window 1..
;   #9 wait (line 96, branch p1.body > p4.1 > p5.1): [a14_9_wait, a14_14_wait), window 10..10
(define-fun alt_14 () Bool
 (and (>= a14_1_wait (+ 0 1))
     (>= a14_2_wait (+ a14_1_wait 10))
     (<= a14_2_wait (+ a14_1_wait 10))
     (>= a14_4_wait (+ a14_1_wait 1))
     (<= a14_5_stop a14_4_wait)
     (<= a14_5_stop a14_3_race_end)
     (or (= a14_5_stop a14_4_wait) (= a14_5_stop a14_3_race_end))
     (>= a14_6_wait (+ a14_1_wait 10))
     (<= a14_6_wait (+ a14_1_wait 10))
     (= a14_3_race_end a14_6_wait)
     (> a14_4_wait a14_3_race_end)
     (>= a14_7_both_end a14_2_wait)
     (>= a14_7_both_end a14_3_race_end)
     (or (= a14_7_both_end a14_2_wait) (= a14_7_both_end a14_3_race_end))
     (>= a14_8_iteration a14_7_both_end)
     (>= a14_9_wait (+ a14_8_iteration 1))
     (>= a14_10_wait (+ a14_9_wait 10))
     (<= a14_10_wait (+ a14_9_wait 10))
     (>= a14_12_wait (+ a14_9_wait 1))
     (<= a14_13_stop a14_12_wait)
     (<= a14_13_stop a14_11_race_end)
     (or (= a14_13_stop a14_12_wait) (= a14_13_stop a14_11_race_end))
     (>= a14_14_wait (+ a14_9_wait 10))
     (<= a14_14_wait (+ a14_9_wait 10))
     (= a14_11_race_end a14_14_wait)
     (> a14_12_wait a14_11_race_end)
     (>= a14_15_both_end a14_10_wait)
     (>= a14_15_both_end a14_11_race_end)
     (or (= a14_15_both_end a14_10_wait) (= a14_15_both_end a14_11_race_end))))

; alternative 15 of 18
;   #1 wait (line 104, branch p1.body): [0, a15_1_wait), window 1..
;   #2 wait (line 97, branch p1.body > p2.0): [a15_1_wait, a15_2_wait), window 10..10
;   #3 wait (line 95, branch p1.body > p2.1 > p3.0): [a15_1_wait, a15_4_wait) (active until a15_5_stop), window 1..
;   #4 wait (line 96, branch p1.body > p2.1 > p3.1): [a15_1_wait, a15_6_wait), window 10..10
;   #5 send(click) (line 106, branch p1.body): an instant at a15_8_iteration
;   #6 wait (line 104, branch p1.body): [a15_8_iteration, a15_9_wait), window 1..
;   #7 wait (line 97, branch p1.body > p4.0): [a15_9_wait, a15_10_wait), window 10..10
;   #8 wait (line 95, branch p1.body > p4.1 > p5.0): [a15_9_wait, a15_12_wait) (active until a15_13_stop), window 1..
;   #9 wait (line 96, branch p1.body > p4.1 > p5.1): [a15_9_wait, a15_14_wait), window 10..10
(define-fun alt_15 () Bool
 (and (>= a15_1_wait (+ 0 1))
     (>= a15_2_wait (+ a15_1_wait 10))
     (<= a15_2_wait (+ a15_1_wait 10))
     (>= a15_4_wait (+ a15_1_wait 1))
     (<= a15_5_stop a15_4_wait)
     (<= a15_5_stop a15_3_race_end)
     (or (= a15_5_stop a15_4_wait) (= a15_5_stop a15_3_race_end))
     (>= a15_6_wait (+ a15_1_wait 10))
     (<= a15_6_wait (+ a15_1_wait 10))
     (= a15_3_race_end a15_6_wait)
     (> a15_4_wait a15_3_race_end)
     (>= a15_7_both_end a15_2_wait)
     (>= a15_7_both_end a15_3_race_end)
     (or (= a15_7_both_end a15_2_wait) (= a15_7_both_end a15_3_race_end))
     (>= a15_8_iteration a15_7_both_end)
     (>= a15_9_wait (+ a15_8_iteration 1))
     (>= a15_10_wait (+ a15_9_wait 10))
     (<= a15_10_wait (+ a15_9_wait 10))
     (>= a15_12_wait (+ a15_9_wait 1))
     (<= a15_13_stop a15_12_wait)
     (<= a15_13_stop a15_11_race_end)
     (or (= a15_13_stop a15_12_wait) (= a15_13_stop a15_11_race_end))
     (>= a15_14_wait (+ a15_9_wait 10))
     (<= a15_14_wait (+ a15_9_wait 10))
     (= a15_11_race_end a15_14_wait)
     (> a15_12_wait a15_11_race_end)
     (>= a15_15_both_end a15_10_wait)
     (>= a15_15_both_end a15_11_race_end)
     (or (= a15_15_both_end a15_10_wait) (= a15_15_both_end a15_11_race_end))))

; alternative 16 of 18
;   #1 wait (line 104, branch p1.body): [0, a16_1_wait), window 1..
;   #2 wait (line 97, branch p1.body > p2.0): [a16_1_wait, a16_2_wait), window 10..10
;   #3 wait (line 95, branch p1.body > p2.1 > p3.0): [a16_1_wait, a16_4_wait) (active until a16_5_stop), window 1..
;   #4 wait (line 96, branch p1.body > p2.1 > p3.1): [a16_1_wait, a16_6_wait), window 10..10
;   #5 send(click) (line 106, branch p1.body): an instant at a16_8_iteration
;   #6 wait (line 104, branch p1.body): [a16_8_iteration, a16_9_wait), window 1..
;   #7 wait (line 97, branch p1.body > p4.0): [a16_9_wait, a16_10_wait), window 10..10
;   #8 wait (line 95, branch p1.body > p4.1 > p5.0): [a16_9_wait, a16_12_wait), window 1..
;   #9 wait (line 96, branch p1.body > p4.1 > p5.1): [a16_9_wait, a16_13_wait) (active until a16_14_stop), window 10..10
;   #10 send(click) (line 106, branch p1.body): an instant at a16_15_both_end
;   #11 wait (line 104, branch p1.body): [a16_15_both_end, a16_16_wait), window 1..
;   #12 wait (line 97, branch p1.body > p6.0): [a16_16_wait, a16_17_wait), window 10..10
;   #13 wait (line 95, branch p1.body > p6.1 > p7.0): [a16_16_wait, a16_19_wait) (active until a16_20_stop), window 1..
;   #14 wait (line 96, branch p1.body > p6.1 > p7.1): [a16_16_wait, a16_21_wait), window 10..10
(define-fun alt_16 () Bool
 (and (>= a16_1_wait (+ 0 1))
     (>= a16_2_wait (+ a16_1_wait 10))
     (<= a16_2_wait (+ a16_1_wait 10))
     (>= a16_4_wait (+ a16_1_wait 1))
     (<= a16_5_stop a16_4_wait)
     (<= a16_5_stop a16_3_race_end)
     (or (= a16_5_stop a16_4_wait) (= a16_5_stop a16_3_race_end))
     (>= a16_6_wait (+ a16_1_wait 10))
     (<= a16_6_wait (+ a16_1_wait 10))
     (= a16_3_race_end a16_6_wait)
     (> a16_4_wait a16_3_race_end)
     (>= a16_7_both_end a16_2_wait)
     (>= a16_7_both_end a16_3_race_end)
     (or (= a16_7_both_end a16_2_wait) (= a16_7_both_end a16_3_race_end))
     (>= a16_8_iteration a16_7_both_end)
     (>= a16_9_wait (+ a16_8_iteration 1))
     (>= a16_10_wait (+ a16_9_wait 10))
     (<= a16_10_wait (+ a16_9_wait 10))
     (>= a16_12_wait (+ a16_9_wait 1))
     (>= a16_13_wait (+ a16_9_wait 10))
     (<= a16_13_wait (+ a16_9_wait 10))
     (<= a16_14_stop a16_13_wait)
     (<= a16_14_stop a16_11_race_end)
     (or (= a16_14_stop a16_13_wait) (= a16_14_stop a16_11_race_end))
     (= a16_11_race_end a16_12_wait)
     (>= a16_13_wait a16_11_race_end)
     (>= a16_15_both_end a16_10_wait)
     (>= a16_15_both_end a16_11_race_end)
     (or (= a16_15_both_end a16_10_wait) (= a16_15_both_end a16_11_race_end))
     (>= a16_16_wait (+ a16_15_both_end 1))
     (>= a16_17_wait (+ a16_16_wait 10))
     (<= a16_17_wait (+ a16_16_wait 10))
     (>= a16_19_wait (+ a16_16_wait 1))
     (<= a16_20_stop a16_19_wait)
     (<= a16_20_stop a16_18_race_end)
     (or (= a16_20_stop a16_19_wait) (= a16_20_stop a16_18_race_end))
     (>= a16_21_wait (+ a16_16_wait 10))
     (<= a16_21_wait (+ a16_16_wait 10))
     (= a16_18_race_end a16_21_wait)
     (> a16_19_wait a16_18_race_end)
     (>= a16_22_both_end a16_17_wait)
     (>= a16_22_both_end a16_18_race_end)
     (or (= a16_22_both_end a16_17_wait) (= a16_22_both_end a16_18_race_end))))

; alternative 17 of 18
;   #1 wait (line 104, branch p1.body): [0, a17_1_wait), window 1..
;   #2 wait (line 97, branch p1.body > p2.0): [a17_1_wait, a17_2_wait), window 10..10
;   #3 wait (line 95, branch p1.body > p2.1 > p3.0): [a17_1_wait, a17_4_wait) (active until a17_5_stop), window 1..
;   #4 wait (line 96, branch p1.body > p2.1 > p3.1): [a17_1_wait, a17_6_wait), window 10..10
;   #5 send(click) (line 106, branch p1.body): an instant at a17_8_iteration
;   #6 wait (line 104, branch p1.body): [a17_8_iteration, a17_9_wait), window 1..
;   #7 wait (line 97, branch p1.body > p4.0): [a17_9_wait, a17_10_wait), window 10..10
;   #8 wait (line 95, branch p1.body > p4.1 > p5.0): [a17_9_wait, a17_12_wait) (active until a17_13_stop), window 1..
;   #9 wait (line 96, branch p1.body > p4.1 > p5.1): [a17_9_wait, a17_14_wait), window 10..10
(define-fun alt_17 () Bool
 (and (>= a17_1_wait (+ 0 1))
     (>= a17_2_wait (+ a17_1_wait 10))
     (<= a17_2_wait (+ a17_1_wait 10))
     (>= a17_4_wait (+ a17_1_wait 1))
     (<= a17_5_stop a17_4_wait)
     (<= a17_5_stop a17_3_race_end)
     (or (= a17_5_stop a17_4_wait) (= a17_5_stop a17_3_race_end))
     (>= a17_6_wait (+ a17_1_wait 10))
     (<= a17_6_wait (+ a17_1_wait 10))
     (= a17_3_race_end a17_6_wait)
     (> a17_4_wait a17_3_race_end)
     (>= a17_7_both_end a17_2_wait)
     (>= a17_7_both_end a17_3_race_end)
     (or (= a17_7_both_end a17_2_wait) (= a17_7_both_end a17_3_race_end))
     (>= a17_8_iteration a17_7_both_end)
     (>= a17_9_wait (+ a17_8_iteration 1))
     (>= a17_10_wait (+ a17_9_wait 10))
     (<= a17_10_wait (+ a17_9_wait 10))
     (>= a17_12_wait (+ a17_9_wait 1))
     (<= a17_13_stop a17_12_wait)
     (<= a17_13_stop a17_11_race_end)
     (or (= a17_13_stop a17_12_wait) (= a17_13_stop a17_11_race_end))
     (>= a17_14_wait (+ a17_9_wait 10))
     (<= a17_14_wait (+ a17_9_wait 10))
     (= a17_11_race_end a17_14_wait)
     (> a17_12_wait a17_11_race_end)
     (>= a17_15_both_end a17_10_wait)
     (>= a17_15_both_end a17_11_race_end)
     (or (= a17_15_both_end a17_10_wait) (= a17_15_both_end a17_11_race_end))))

; a phase of alternative 0 ends on the tick it starts, although its window (in alt_0) makes it
;    take at least its lower bound: #1 1.., #2 10.., #3 1.., #4 10.., #6 1.., #7 10.., #8 1.., #9
;    10..
(define-fun alt_0_instant () Bool
 (or (and (>= a0_1_wait (+ 0 1)) (>= 0 a0_1_wait))
    (and (>= a0_2_wait (+ a0_1_wait 10)) (<= a0_2_wait a0_1_wait))
    (and (>= a0_4_wait (+ a0_1_wait 1)) (<= a0_4_wait a0_1_wait))
    (and (>= a0_5_wait (+ a0_1_wait 10)) (<= a0_5_wait a0_1_wait))
    (and (>= a0_9_wait (+ a0_8_iteration 1)) (<= a0_9_wait a0_8_iteration))
    (and (>= a0_10_wait (+ a0_9_wait 10)) (<= a0_10_wait a0_9_wait))
    (and (>= a0_12_wait (+ a0_9_wait 1)) (<= a0_12_wait a0_9_wait))
    (and (>= a0_13_wait (+ a0_9_wait 10)) (<= a0_13_wait a0_9_wait))))

; a phase of alternative 1 ends on the tick it starts, although its window (in alt_1) makes it
;    take at least its lower bound: #1 1.., #2 10.., #3 1.., #4 10.., #6 1.., #7 10.., #8 1.., #9
;    10.., #11 1.., #12 10.., #13 1.., #14 10..
(define-fun alt_1_instant () Bool
 (or (and (>= a1_1_wait (+ 0 1)) (>= 0 a1_1_wait))
    (and (>= a1_2_wait (+ a1_1_wait 10)) (<= a1_2_wait a1_1_wait))
    (and (>= a1_4_wait (+ a1_1_wait 1)) (<= a1_4_wait a1_1_wait))
    (and (>= a1_5_wait (+ a1_1_wait 10)) (<= a1_5_wait a1_1_wait))
    (and (>= a1_9_wait (+ a1_8_iteration 1)) (<= a1_9_wait a1_8_iteration))
    (and (>= a1_10_wait (+ a1_9_wait 10)) (<= a1_10_wait a1_9_wait))
    (and (>= a1_12_wait (+ a1_9_wait 1)) (<= a1_12_wait a1_9_wait))
    (and (>= a1_14_wait (+ a1_9_wait 10)) (<= a1_14_wait a1_9_wait))
    (and (>= a1_16_wait (+ a1_15_both_end 1)) (<= a1_16_wait a1_15_both_end))
    (and (>= a1_17_wait (+ a1_16_wait 10)) (<= a1_17_wait a1_16_wait))
    (and (>= a1_19_wait (+ a1_16_wait 1)) (<= a1_19_wait a1_16_wait))
    (and (>= a1_20_wait (+ a1_16_wait 10)) (<= a1_20_wait a1_16_wait))))

; a phase of alternative 2 ends on the tick it starts, although its window (in alt_2) makes it
;    take at least its lower bound: #1 1.., #2 10.., #3 1.., #4 10.., #6 1.., #7 10.., #8 1.., #9
;    10..
(define-fun alt_2_instant () Bool
 (or (and (>= a2_1_wait (+ 0 1)) (>= 0 a2_1_wait))
    (and (>= a2_2_wait (+ a2_1_wait 10)) (<= a2_2_wait a2_1_wait))
    (and (>= a2_4_wait (+ a2_1_wait 1)) (<= a2_4_wait a2_1_wait))
    (and (>= a2_5_wait (+ a2_1_wait 10)) (<= a2_5_wait a2_1_wait))
    (and (>= a2_9_wait (+ a2_8_iteration 1)) (<= a2_9_wait a2_8_iteration))
    (and (>= a2_10_wait (+ a2_9_wait 10)) (<= a2_10_wait a2_9_wait))
    (and (>= a2_12_wait (+ a2_9_wait 1)) (<= a2_12_wait a2_9_wait))
    (and (>= a2_13_wait (+ a2_9_wait 10)) (<= a2_13_wait a2_9_wait))))

; a phase of alternative 3 ends on the tick it starts, although its window (in alt_3) makes it
;    take at least its lower bound: #1 1.., #2 10.., #3 1.., #4 10.., #6 1.., #7 10.., #8 1.., #9
;    10..
(define-fun alt_3_instant () Bool
 (or (and (>= a3_1_wait (+ 0 1)) (>= 0 a3_1_wait))
    (and (>= a3_2_wait (+ a3_1_wait 10)) (<= a3_2_wait a3_1_wait))
    (and (>= a3_4_wait (+ a3_1_wait 1)) (<= a3_4_wait a3_1_wait))
    (and (>= a3_5_wait (+ a3_1_wait 10)) (<= a3_5_wait a3_1_wait))
    (and (>= a3_9_wait (+ a3_8_iteration 1)) (<= a3_9_wait a3_8_iteration))
    (and (>= a3_10_wait (+ a3_9_wait 10)) (<= a3_10_wait a3_9_wait))
    (and (>= a3_12_wait (+ a3_9_wait 1)) (<= a3_12_wait a3_9_wait))
    (and (>= a3_13_wait (+ a3_9_wait 10)) (<= a3_13_wait a3_9_wait))))

; a phase of alternative 4 ends on the tick it starts, although its window (in alt_4) makes it
;    take at least its lower bound: #1 1.., #2 10.., #3 1.., #4 10.., #6 1.., #7 10.., #8 1.., #9
;    10.., #11 1.., #12 10.., #13 1.., #14 10..
(define-fun alt_4_instant () Bool
 (or (and (>= a4_1_wait (+ 0 1)) (>= 0 a4_1_wait))
    (and (>= a4_2_wait (+ a4_1_wait 10)) (<= a4_2_wait a4_1_wait))
    (and (>= a4_4_wait (+ a4_1_wait 1)) (<= a4_4_wait a4_1_wait))
    (and (>= a4_5_wait (+ a4_1_wait 10)) (<= a4_5_wait a4_1_wait))
    (and (>= a4_9_wait (+ a4_8_iteration 1)) (<= a4_9_wait a4_8_iteration))
    (and (>= a4_10_wait (+ a4_9_wait 10)) (<= a4_10_wait a4_9_wait))
    (and (>= a4_12_wait (+ a4_9_wait 1)) (<= a4_12_wait a4_9_wait))
    (and (>= a4_14_wait (+ a4_9_wait 10)) (<= a4_14_wait a4_9_wait))
    (and (>= a4_16_wait (+ a4_15_both_end 1)) (<= a4_16_wait a4_15_both_end))
    (and (>= a4_17_wait (+ a4_16_wait 10)) (<= a4_17_wait a4_16_wait))
    (and (>= a4_19_wait (+ a4_16_wait 1)) (<= a4_19_wait a4_16_wait))
    (and (>= a4_20_wait (+ a4_16_wait 10)) (<= a4_20_wait a4_16_wait))))

; a phase of alternative 5 ends on the tick it starts, although its window (in alt_5) makes it
;    take at least its lower bound: #1 1.., #2 10.., #3 1.., #4 10.., #6 1.., #7 10.., #8 1.., #9
;    10..
(define-fun alt_5_instant () Bool
 (or (and (>= a5_1_wait (+ 0 1)) (>= 0 a5_1_wait))
    (and (>= a5_2_wait (+ a5_1_wait 10)) (<= a5_2_wait a5_1_wait))
    (and (>= a5_4_wait (+ a5_1_wait 1)) (<= a5_4_wait a5_1_wait))
    (and (>= a5_5_wait (+ a5_1_wait 10)) (<= a5_5_wait a5_1_wait))
    (and (>= a5_9_wait (+ a5_8_iteration 1)) (<= a5_9_wait a5_8_iteration))
    (and (>= a5_10_wait (+ a5_9_wait 10)) (<= a5_10_wait a5_9_wait))
    (and (>= a5_12_wait (+ a5_9_wait 1)) (<= a5_12_wait a5_9_wait))
    (and (>= a5_13_wait (+ a5_9_wait 10)) (<= a5_13_wait a5_9_wait))))

; a phase of alternative 6 ends on the tick it starts, although its window (in alt_6) makes it
;    take at least its lower bound: #1 1.., #2 10.., #3 1.., #4 10.., #6 1.., #7 10.., #8 1.., #9
;    10.., #11 1.., #12 10.., #13 1.., #14 10..
(define-fun alt_6_instant () Bool
 (or (and (>= a6_1_wait (+ 0 1)) (>= 0 a6_1_wait))
    (and (>= a6_2_wait (+ a6_1_wait 10)) (<= a6_2_wait a6_1_wait))
    (and (>= a6_4_wait (+ a6_1_wait 1)) (<= a6_4_wait a6_1_wait))
    (and (>= a6_5_wait (+ a6_1_wait 10)) (<= a6_5_wait a6_1_wait))
    (and (>= a6_8_wait (+ a6_7_both_end 1)) (<= a6_8_wait a6_7_both_end))
    (and (>= a6_9_wait (+ a6_8_wait 10)) (<= a6_9_wait a6_8_wait))
    (and (>= a6_11_wait (+ a6_8_wait 1)) (<= a6_11_wait a6_8_wait))
    (and (>= a6_13_wait (+ a6_8_wait 10)) (<= a6_13_wait a6_8_wait))
    (and (>= a6_16_wait (+ a6_15_iteration 1)) (<= a6_16_wait a6_15_iteration))
    (and (>= a6_17_wait (+ a6_16_wait 10)) (<= a6_17_wait a6_16_wait))
    (and (>= a6_19_wait (+ a6_16_wait 1)) (<= a6_19_wait a6_16_wait))
    (and (>= a6_21_wait (+ a6_16_wait 10)) (<= a6_21_wait a6_16_wait))))

; a phase of alternative 7 ends on the tick it starts, although its window (in alt_7) makes it
;    take at least its lower bound: #1 1.., #2 10.., #3 1.., #4 10.., #6 1.., #7 10.., #8 1.., #9
;    10.., #11 1.., #12 10.., #13 1.., #14 10.., #16 1.., #17 10.., #18 1.., #19 10..
(define-fun alt_7_instant () Bool
 (or (and (>= a7_1_wait (+ 0 1)) (>= 0 a7_1_wait))
    (and (>= a7_2_wait (+ a7_1_wait 10)) (<= a7_2_wait a7_1_wait))
    (and (>= a7_4_wait (+ a7_1_wait 1)) (<= a7_4_wait a7_1_wait))
    (and (>= a7_5_wait (+ a7_1_wait 10)) (<= a7_5_wait a7_1_wait))
    (and (>= a7_8_wait (+ a7_7_both_end 1)) (<= a7_8_wait a7_7_both_end))
    (and (>= a7_9_wait (+ a7_8_wait 10)) (<= a7_9_wait a7_8_wait))
    (and (>= a7_11_wait (+ a7_8_wait 1)) (<= a7_11_wait a7_8_wait))
    (and (>= a7_13_wait (+ a7_8_wait 10)) (<= a7_13_wait a7_8_wait))
    (and (>= a7_16_wait (+ a7_15_iteration 1)) (<= a7_16_wait a7_15_iteration))
    (and (>= a7_17_wait (+ a7_16_wait 10)) (<= a7_17_wait a7_16_wait))
    (and (>= a7_19_wait (+ a7_16_wait 1)) (<= a7_19_wait a7_16_wait))
    (and (>= a7_20_wait (+ a7_16_wait 10)) (<= a7_20_wait a7_16_wait))
    (and (>= a7_23_wait (+ a7_22_both_end 1)) (<= a7_23_wait a7_22_both_end))
    (and (>= a7_24_wait (+ a7_23_wait 10)) (<= a7_24_wait a7_23_wait))
    (and (>= a7_26_wait (+ a7_23_wait 1)) (<= a7_26_wait a7_23_wait))
    (and (>= a7_28_wait (+ a7_23_wait 10)) (<= a7_28_wait a7_23_wait))))

; a phase of alternative 8 ends on the tick it starts, although its window (in alt_8) makes it
;    take at least its lower bound: #1 1.., #2 10.., #3 1.., #4 10.., #6 1.., #7 10.., #8 1.., #9
;    10.., #11 1.., #12 10.., #13 1.., #14 10..
(define-fun alt_8_instant () Bool
 (or (and (>= a8_1_wait (+ 0 1)) (>= 0 a8_1_wait))
    (and (>= a8_2_wait (+ a8_1_wait 10)) (<= a8_2_wait a8_1_wait))
    (and (>= a8_4_wait (+ a8_1_wait 1)) (<= a8_4_wait a8_1_wait))
    (and (>= a8_5_wait (+ a8_1_wait 10)) (<= a8_5_wait a8_1_wait))
    (and (>= a8_8_wait (+ a8_7_both_end 1)) (<= a8_8_wait a8_7_both_end))
    (and (>= a8_9_wait (+ a8_8_wait 10)) (<= a8_9_wait a8_8_wait))
    (and (>= a8_11_wait (+ a8_8_wait 1)) (<= a8_11_wait a8_8_wait))
    (and (>= a8_13_wait (+ a8_8_wait 10)) (<= a8_13_wait a8_8_wait))
    (and (>= a8_16_wait (+ a8_15_iteration 1)) (<= a8_16_wait a8_15_iteration))
    (and (>= a8_17_wait (+ a8_16_wait 10)) (<= a8_17_wait a8_16_wait))
    (and (>= a8_19_wait (+ a8_16_wait 1)) (<= a8_19_wait a8_16_wait))
    (and (>= a8_21_wait (+ a8_16_wait 10)) (<= a8_21_wait a8_16_wait))))

; a phase of alternative 9 ends on the tick it starts, although its window (in alt_9) makes it
;    take at least its lower bound: #1 1.., #2 10.., #3 1.., #4 10.., #6 1.., #7 10.., #8 1.., #9
;    10.., #11 1.., #12 10.., #13 1.., #14 10..
(define-fun alt_9_instant () Bool
 (or (and (>= a9_1_wait (+ 0 1)) (>= 0 a9_1_wait))
    (and (>= a9_2_wait (+ a9_1_wait 10)) (<= a9_2_wait a9_1_wait))
    (and (>= a9_4_wait (+ a9_1_wait 1)) (<= a9_4_wait a9_1_wait))
    (and (>= a9_6_wait (+ a9_1_wait 10)) (<= a9_6_wait a9_1_wait))
    (and (>= a9_8_wait (+ a9_7_both_end 1)) (<= a9_8_wait a9_7_both_end))
    (and (>= a9_9_wait (+ a9_8_wait 10)) (<= a9_9_wait a9_8_wait))
    (and (>= a9_11_wait (+ a9_8_wait 1)) (<= a9_11_wait a9_8_wait))
    (and (>= a9_12_wait (+ a9_8_wait 10)) (<= a9_12_wait a9_8_wait))
    (and (>= a9_16_wait (+ a9_15_iteration 1)) (<= a9_16_wait a9_15_iteration))
    (and (>= a9_17_wait (+ a9_16_wait 10)) (<= a9_17_wait a9_16_wait))
    (and (>= a9_19_wait (+ a9_16_wait 1)) (<= a9_19_wait a9_16_wait))
    (and (>= a9_20_wait (+ a9_16_wait 10)) (<= a9_20_wait a9_16_wait))))

; a phase of alternative 10 ends on the tick it starts, although its window (in alt_10) makes it
;    take at least its lower bound: #1 1.., #2 10.., #3 1.., #4 10.., #6 1.., #7 10.., #8 1.., #9
;    10.., #11 1.., #12 10.., #13 1.., #14 10.., #16 1.., #17 10.., #18 1.., #19 10..
(define-fun alt_10_instant () Bool
 (or (and (>= a10_1_wait (+ 0 1)) (>= 0 a10_1_wait))
    (and (>= a10_2_wait (+ a10_1_wait 10)) (<= a10_2_wait a10_1_wait))
    (and (>= a10_4_wait (+ a10_1_wait 1)) (<= a10_4_wait a10_1_wait))
    (and (>= a10_6_wait (+ a10_1_wait 10)) (<= a10_6_wait a10_1_wait))
    (and (>= a10_8_wait (+ a10_7_both_end 1)) (<= a10_8_wait a10_7_both_end))
    (and (>= a10_9_wait (+ a10_8_wait 10)) (<= a10_9_wait a10_8_wait))
    (and (>= a10_11_wait (+ a10_8_wait 1)) (<= a10_11_wait a10_8_wait))
    (and (>= a10_12_wait (+ a10_8_wait 10)) (<= a10_12_wait a10_8_wait))
    (and (>= a10_16_wait (+ a10_15_iteration 1))
         (<= a10_16_wait a10_15_iteration))
    (and (>= a10_17_wait (+ a10_16_wait 10)) (<= a10_17_wait a10_16_wait))
    (and (>= a10_19_wait (+ a10_16_wait 1)) (<= a10_19_wait a10_16_wait))
    (and (>= a10_21_wait (+ a10_16_wait 10)) (<= a10_21_wait a10_16_wait))
    (and (>= a10_23_wait (+ a10_22_both_end 1))
         (<= a10_23_wait a10_22_both_end))
    (and (>= a10_24_wait (+ a10_23_wait 10)) (<= a10_24_wait a10_23_wait))
    (and (>= a10_26_wait (+ a10_23_wait 1)) (<= a10_26_wait a10_23_wait))
    (and (>= a10_27_wait (+ a10_23_wait 10)) (<= a10_27_wait a10_23_wait))))

; a phase of alternative 11 ends on the tick it starts, although its window (in alt_11) makes it
;    take at least its lower bound: #1 1.., #2 10.., #3 1.., #4 10.., #6 1.., #7 10.., #8 1.., #9
;    10.., #11 1.., #12 10.., #13 1.., #14 10..
(define-fun alt_11_instant () Bool
 (or (and (>= a11_1_wait (+ 0 1)) (>= 0 a11_1_wait))
    (and (>= a11_2_wait (+ a11_1_wait 10)) (<= a11_2_wait a11_1_wait))
    (and (>= a11_4_wait (+ a11_1_wait 1)) (<= a11_4_wait a11_1_wait))
    (and (>= a11_6_wait (+ a11_1_wait 10)) (<= a11_6_wait a11_1_wait))
    (and (>= a11_8_wait (+ a11_7_both_end 1)) (<= a11_8_wait a11_7_both_end))
    (and (>= a11_9_wait (+ a11_8_wait 10)) (<= a11_9_wait a11_8_wait))
    (and (>= a11_11_wait (+ a11_8_wait 1)) (<= a11_11_wait a11_8_wait))
    (and (>= a11_12_wait (+ a11_8_wait 10)) (<= a11_12_wait a11_8_wait))
    (and (>= a11_16_wait (+ a11_15_iteration 1))
         (<= a11_16_wait a11_15_iteration))
    (and (>= a11_17_wait (+ a11_16_wait 10)) (<= a11_17_wait a11_16_wait))
    (and (>= a11_19_wait (+ a11_16_wait 1)) (<= a11_19_wait a11_16_wait))
    (and (>= a11_20_wait (+ a11_16_wait 10)) (<= a11_20_wait a11_16_wait))))

; a phase of alternative 12 ends on the tick it starts, although its window (in alt_12) makes it
;    take at least its lower bound: #1 1.., #2 10.., #3 1.., #4 10.., #6 1.., #7 10.., #8 1.., #9
;    10..
(define-fun alt_12_instant () Bool
 (or (and (>= a12_1_wait (+ 0 1)) (>= 0 a12_1_wait))
    (and (>= a12_2_wait (+ a12_1_wait 10)) (<= a12_2_wait a12_1_wait))
    (and (>= a12_4_wait (+ a12_1_wait 1)) (<= a12_4_wait a12_1_wait))
    (and (>= a12_6_wait (+ a12_1_wait 10)) (<= a12_6_wait a12_1_wait))
    (and (>= a12_9_wait (+ a12_8_iteration 1)) (<= a12_9_wait a12_8_iteration))
    (and (>= a12_10_wait (+ a12_9_wait 10)) (<= a12_10_wait a12_9_wait))
    (and (>= a12_12_wait (+ a12_9_wait 1)) (<= a12_12_wait a12_9_wait))
    (and (>= a12_14_wait (+ a12_9_wait 10)) (<= a12_14_wait a12_9_wait))))

; a phase of alternative 13 ends on the tick it starts, although its window (in alt_13) makes it
;    take at least its lower bound: #1 1.., #2 10.., #3 1.., #4 10.., #6 1.., #7 10.., #8 1.., #9
;    10.., #11 1.., #12 10.., #13 1.., #14 10..
(define-fun alt_13_instant () Bool
 (or (and (>= a13_1_wait (+ 0 1)) (>= 0 a13_1_wait))
    (and (>= a13_2_wait (+ a13_1_wait 10)) (<= a13_2_wait a13_1_wait))
    (and (>= a13_4_wait (+ a13_1_wait 1)) (<= a13_4_wait a13_1_wait))
    (and (>= a13_6_wait (+ a13_1_wait 10)) (<= a13_6_wait a13_1_wait))
    (and (>= a13_9_wait (+ a13_8_iteration 1)) (<= a13_9_wait a13_8_iteration))
    (and (>= a13_10_wait (+ a13_9_wait 10)) (<= a13_10_wait a13_9_wait))
    (and (>= a13_12_wait (+ a13_9_wait 1)) (<= a13_12_wait a13_9_wait))
    (and (>= a13_13_wait (+ a13_9_wait 10)) (<= a13_13_wait a13_9_wait))
    (and (>= a13_16_wait (+ a13_15_both_end 1))
         (<= a13_16_wait a13_15_both_end))
    (and (>= a13_17_wait (+ a13_16_wait 10)) (<= a13_17_wait a13_16_wait))
    (and (>= a13_19_wait (+ a13_16_wait 1)) (<= a13_19_wait a13_16_wait))
    (and (>= a13_21_wait (+ a13_16_wait 10)) (<= a13_21_wait a13_16_wait))))

; a phase of alternative 14 ends on the tick it starts, although its window (in alt_14) makes it
;    take at least its lower bound: #1 1.., #2 10.., #3 1.., #4 10.., #6 1.., #7 10.., #8 1.., #9
;    10..
(define-fun alt_14_instant () Bool
 (or (and (>= a14_1_wait (+ 0 1)) (>= 0 a14_1_wait))
    (and (>= a14_2_wait (+ a14_1_wait 10)) (<= a14_2_wait a14_1_wait))
    (and (>= a14_4_wait (+ a14_1_wait 1)) (<= a14_4_wait a14_1_wait))
    (and (>= a14_6_wait (+ a14_1_wait 10)) (<= a14_6_wait a14_1_wait))
    (and (>= a14_9_wait (+ a14_8_iteration 1)) (<= a14_9_wait a14_8_iteration))
    (and (>= a14_10_wait (+ a14_9_wait 10)) (<= a14_10_wait a14_9_wait))
    (and (>= a14_12_wait (+ a14_9_wait 1)) (<= a14_12_wait a14_9_wait))
    (and (>= a14_14_wait (+ a14_9_wait 10)) (<= a14_14_wait a14_9_wait))))

; a phase of alternative 15 ends on the tick it starts, although its window (in alt_15) makes it
;    take at least its lower bound: #1 1.., #2 10.., #3 1.., #4 10.., #6 1.., #7 10.., #8 1.., #9
;    10..
(define-fun alt_15_instant () Bool
 (or (and (>= a15_1_wait (+ 0 1)) (>= 0 a15_1_wait))
    (and (>= a15_2_wait (+ a15_1_wait 10)) (<= a15_2_wait a15_1_wait))
    (and (>= a15_4_wait (+ a15_1_wait 1)) (<= a15_4_wait a15_1_wait))
    (and (>= a15_6_wait (+ a15_1_wait 10)) (<= a15_6_wait a15_1_wait))
    (and (>= a15_9_wait (+ a15_8_iteration 1)) (<= a15_9_wait a15_8_iteration))
    (and (>= a15_10_wait (+ a15_9_wait 10)) (<= a15_10_wait a15_9_wait))
    (and (>= a15_12_wait (+ a15_9_wait 1)) (<= a15_12_wait a15_9_wait))
    (and (>= a15_14_wait (+ a15_9_wait 10)) (<= a15_14_wait a15_9_wait))))

; a phase of alternative 16 ends on the tick it starts, although its window (in alt_16) makes it
;    take at least its lower bound: #1 1.., #2 10.., #3 1.., #4 10.., #6 1.., #7 10.., #8 1.., #9
;    10.., #11 1.., #12 10.., #13 1.., #14 10..
(define-fun alt_16_instant () Bool
 (or (and (>= a16_1_wait (+ 0 1)) (>= 0 a16_1_wait))
    (and (>= a16_2_wait (+ a16_1_wait 10)) (<= a16_2_wait a16_1_wait))
    (and (>= a16_4_wait (+ a16_1_wait 1)) (<= a16_4_wait a16_1_wait))
    (and (>= a16_6_wait (+ a16_1_wait 10)) (<= a16_6_wait a16_1_wait))
    (and (>= a16_9_wait (+ a16_8_iteration 1)) (<= a16_9_wait a16_8_iteration))
    (and (>= a16_10_wait (+ a16_9_wait 10)) (<= a16_10_wait a16_9_wait))
    (and (>= a16_12_wait (+ a16_9_wait 1)) (<= a16_12_wait a16_9_wait))
    (and (>= a16_13_wait (+ a16_9_wait 10)) (<= a16_13_wait a16_9_wait))
    (and (>= a16_16_wait (+ a16_15_both_end 1))
         (<= a16_16_wait a16_15_both_end))
    (and (>= a16_17_wait (+ a16_16_wait 10)) (<= a16_17_wait a16_16_wait))
    (and (>= a16_19_wait (+ a16_16_wait 1)) (<= a16_19_wait a16_16_wait))
    (and (>= a16_21_wait (+ a16_16_wait 10)) (<= a16_21_wait a16_16_wait))))

; a phase of alternative 17 ends on the tick it starts, although its window (in alt_17) makes it
;    take at least its lower bound: #1 1.., #2 10.., #3 1.., #4 10.., #6 1.., #7 10.., #8 1.., #9
;    10..
(define-fun alt_17_instant () Bool
 (or (and (>= a17_1_wait (+ 0 1)) (>= 0 a17_1_wait))
    (and (>= a17_2_wait (+ a17_1_wait 10)) (<= a17_2_wait a17_1_wait))
    (and (>= a17_4_wait (+ a17_1_wait 1)) (<= a17_4_wait a17_1_wait))
    (and (>= a17_6_wait (+ a17_1_wait 10)) (<= a17_6_wait a17_1_wait))
    (and (>= a17_9_wait (+ a17_8_iteration 1)) (<= a17_9_wait a17_8_iteration))
    (and (>= a17_10_wait (+ a17_9_wait 10)) (<= a17_10_wait a17_9_wait))
    (and (>= a17_12_wait (+ a17_9_wait 1)) (<= a17_12_wait a17_9_wait))
    (and (>= a17_14_wait (+ a17_9_wait 10)) (<= a17_14_wait a17_9_wait))))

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
    (and alt_13 alt_13_instant)
    (and alt_14 alt_14_instant)
    (and alt_15 alt_15_instant)
    (and alt_16 alt_16_instant)
    (and alt_17 alt_17_instant)))
(assert violation)
(check-sat)
