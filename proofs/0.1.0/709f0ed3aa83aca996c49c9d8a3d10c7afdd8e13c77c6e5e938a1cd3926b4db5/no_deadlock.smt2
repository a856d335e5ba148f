; fsa_alt: no alternative reaches a wait that can never end (0 candidate wait(s) of 62 over 19 alternative(s)); a receive blocks only if every message on its topic was taken by another
; frob-obligation-1: property 'no deadlock' (deadlock) of fsa_alt (fsa.py:205)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_10_t6 () Int)
(declare-fun a0_1_t1 () Int)
(declare-fun a0_2_race_end () Int)
(declare-fun a0_3_till () Int)
(declare-fun a0_4_t2 () Int)
(declare-fun a0_5_stop () Int)
(declare-fun a0_6_t3 () Int)
(declare-fun a0_7_stop () Int)
(declare-fun a0_8_t4 () Int)
(declare-fun a0_9_t5 () Int)
(declare-fun a10_10_race_end () Int)
(declare-fun a10_11_till () Int)
(declare-fun a10_12_t2 () Int)
(declare-fun a10_13_stop () Int)
(declare-fun a10_14_t3 () Int)
(declare-fun a10_15_stop () Int)
(declare-fun a10_16_t4 () Int)
(declare-fun a10_17_t5 () Int)
(declare-fun a10_18_t6 () Int)
(declare-fun a10_1_round () Int)
(declare-fun a10_2_t1 () Int)
(declare-fun a10_3_race_end () Int)
(declare-fun a10_4_till () Int)
(declare-fun a10_5_stop () Int)
(declare-fun a10_6_t2 () Int)
(declare-fun a10_7_t3 () Int)
(declare-fun a10_8_after_rounds () Int)
(declare-fun a10_9_t1 () Int)
(declare-fun a11_10_t5 () Int)
(declare-fun a11_11_after_rounds () Int)
(declare-fun a11_12_t1 () Int)
(declare-fun a11_13_race_end () Int)
(declare-fun a11_14_till () Int)
(declare-fun a11_15_stop () Int)
(declare-fun a11_16_t2 () Int)
(declare-fun a11_17_t3 () Int)
(declare-fun a11_18_t6 () Int)
(declare-fun a11_1_round () Int)
(declare-fun a11_2_t1 () Int)
(declare-fun a11_3_race_end () Int)
(declare-fun a11_4_till () Int)
(declare-fun a11_5_t2 () Int)
(declare-fun a11_6_stop () Int)
(declare-fun a11_7_t3 () Int)
(declare-fun a11_8_stop () Int)
(declare-fun a11_9_t4 () Int)
(declare-fun a12_10_race_end () Int)
(declare-fun a12_11_till () Int)
(declare-fun a12_12_stop () Int)
(declare-fun a12_13_t2 () Int)
(declare-fun a12_14_t3 () Int)
(declare-fun a12_15_t6 () Int)
(declare-fun a12_1_round () Int)
(declare-fun a12_2_t1 () Int)
(declare-fun a12_3_race_end () Int)
(declare-fun a12_4_till () Int)
(declare-fun a12_5_stop () Int)
(declare-fun a12_6_t2 () Int)
(declare-fun a12_7_t3 () Int)
(declare-fun a12_8_after_rounds () Int)
(declare-fun a12_9_t1 () Int)
(declare-fun a13_10_t5 () Int)
(declare-fun a13_11_after_rounds () Int)
(declare-fun a13_12_t1 () Int)
(declare-fun a13_13_race_end () Int)
(declare-fun a13_14_till () Int)
(declare-fun a13_15_stop () Int)
(declare-fun a13_16_t2 () Int)
(declare-fun a13_17_t3 () Int)
(declare-fun a13_18_t6 () Int)
(declare-fun a13_1_round () Int)
(declare-fun a13_2_t1 () Int)
(declare-fun a13_3_race_end () Int)
(declare-fun a13_4_till () Int)
(declare-fun a13_5_t2 () Int)
(declare-fun a13_6_stop () Int)
(declare-fun a13_7_t3 () Int)
(declare-fun a13_8_stop () Int)
(declare-fun a13_9_t4 () Int)
(declare-fun a14_10_race_end () Int)
(declare-fun a14_11_till () Int)
(declare-fun a14_12_stop () Int)
(declare-fun a14_13_t2 () Int)
(declare-fun a14_14_t3 () Int)
(declare-fun a14_15_t6 () Int)
(declare-fun a14_1_round () Int)
(declare-fun a14_2_t1 () Int)
(declare-fun a14_3_race_end () Int)
(declare-fun a14_4_till () Int)
(declare-fun a14_5_stop () Int)
(declare-fun a14_6_t2 () Int)
(declare-fun a14_7_t3 () Int)
(declare-fun a14_8_after_rounds () Int)
(declare-fun a14_9_t1 () Int)
(declare-fun a15_10_t5 () Int)
(declare-fun a15_1_iteration () Int)
(declare-fun a15_2_t1 () Int)
(declare-fun a15_3_race_end () Int)
(declare-fun a15_4_till () Int)
(declare-fun a15_5_t2 () Int)
(declare-fun a15_6_stop () Int)
(declare-fun a15_7_t3 () Int)
(declare-fun a15_8_stop () Int)
(declare-fun a15_9_t4 () Int)
(declare-fun a16_1_iteration () Int)
(declare-fun a16_2_t1 () Int)
(declare-fun a16_3_race_end () Int)
(declare-fun a16_4_till () Int)
(declare-fun a16_5_stop () Int)
(declare-fun a16_6_t2 () Int)
(declare-fun a16_7_t3 () Int)
(declare-fun a17_10_t5 () Int)
(declare-fun a17_1_iteration () Int)
(declare-fun a17_2_t1 () Int)
(declare-fun a17_3_race_end () Int)
(declare-fun a17_4_till () Int)
(declare-fun a17_5_t2 () Int)
(declare-fun a17_6_stop () Int)
(declare-fun a17_7_t3 () Int)
(declare-fun a17_8_stop () Int)
(declare-fun a17_9_t4 () Int)
(declare-fun a18_1_iteration () Int)
(declare-fun a18_2_t1 () Int)
(declare-fun a18_3_race_end () Int)
(declare-fun a18_4_till () Int)
(declare-fun a18_5_stop () Int)
(declare-fun a18_6_t2 () Int)
(declare-fun a18_7_t3 () Int)
(declare-fun a1_10_t6 () Int)
(declare-fun a1_1_t1 () Int)
(declare-fun a1_2_race_end () Int)
(declare-fun a1_3_till () Int)
(declare-fun a1_4_t2 () Int)
(declare-fun a1_5_stop () Int)
(declare-fun a1_6_t3 () Int)
(declare-fun a1_7_stop () Int)
(declare-fun a1_8_t4 () Int)
(declare-fun a1_9_t5 () Int)
(declare-fun a2_1_t1 () Int)
(declare-fun a2_2_race_end () Int)
(declare-fun a2_3_till () Int)
(declare-fun a2_4_stop () Int)
(declare-fun a2_5_t2 () Int)
(declare-fun a2_6_t3 () Int)
(declare-fun a2_7_t6 () Int)
(declare-fun a3_10_t5 () Int)
(declare-fun a3_11_after_rounds () Int)
(declare-fun a3_12_t1 () Int)
(declare-fun a3_13_race_end () Int)
(declare-fun a3_14_till () Int)
(declare-fun a3_15_t2 () Int)
(declare-fun a3_16_stop () Int)
(declare-fun a3_17_t3 () Int)
(declare-fun a3_18_stop () Int)
(declare-fun a3_19_t4 () Int)
(declare-fun a3_1_round () Int)
(declare-fun a3_20_t5 () Int)
(declare-fun a3_21_t6 () Int)
(declare-fun a3_2_t1 () Int)
(declare-fun a3_3_race_end () Int)
(declare-fun a3_4_till () Int)
(declare-fun a3_5_t2 () Int)
(declare-fun a3_6_stop () Int)
(declare-fun a3_7_t3 () Int)
(declare-fun a3_8_stop () Int)
(declare-fun a3_9_t4 () Int)
(declare-fun a4_10_race_end () Int)
(declare-fun a4_11_till () Int)
(declare-fun a4_12_t2 () Int)
(declare-fun a4_13_stop () Int)
(declare-fun a4_14_t3 () Int)
(declare-fun a4_15_stop () Int)
(declare-fun a4_16_t4 () Int)
(declare-fun a4_17_t5 () Int)
(declare-fun a4_18_t6 () Int)
(declare-fun a4_1_round () Int)
(declare-fun a4_2_t1 () Int)
(declare-fun a4_3_race_end () Int)
(declare-fun a4_4_till () Int)
(declare-fun a4_5_stop () Int)
(declare-fun a4_6_t2 () Int)
(declare-fun a4_7_t3 () Int)
(declare-fun a4_8_after_rounds () Int)
(declare-fun a4_9_t1 () Int)
(declare-fun a5_10_t5 () Int)
(declare-fun a5_11_after_rounds () Int)
(declare-fun a5_12_t1 () Int)
(declare-fun a5_13_race_end () Int)
(declare-fun a5_14_till () Int)
(declare-fun a5_15_t2 () Int)
(declare-fun a5_16_stop () Int)
(declare-fun a5_17_t3 () Int)
(declare-fun a5_18_stop () Int)
(declare-fun a5_19_t4 () Int)
(declare-fun a5_1_round () Int)
(declare-fun a5_20_t5 () Int)
(declare-fun a5_21_t6 () Int)
(declare-fun a5_2_t1 () Int)
(declare-fun a5_3_race_end () Int)
(declare-fun a5_4_till () Int)
(declare-fun a5_5_t2 () Int)
(declare-fun a5_6_stop () Int)
(declare-fun a5_7_t3 () Int)
(declare-fun a5_8_stop () Int)
(declare-fun a5_9_t4 () Int)
(declare-fun a6_10_race_end () Int)
(declare-fun a6_11_till () Int)
(declare-fun a6_12_t2 () Int)
(declare-fun a6_13_stop () Int)
(declare-fun a6_14_t3 () Int)
(declare-fun a6_15_stop () Int)
(declare-fun a6_16_t4 () Int)
(declare-fun a6_17_t5 () Int)
(declare-fun a6_18_t6 () Int)
(declare-fun a6_1_round () Int)
(declare-fun a6_2_t1 () Int)
(declare-fun a6_3_race_end () Int)
(declare-fun a6_4_till () Int)
(declare-fun a6_5_stop () Int)
(declare-fun a6_6_t2 () Int)
(declare-fun a6_7_t3 () Int)
(declare-fun a6_8_after_rounds () Int)
(declare-fun a6_9_t1 () Int)
(declare-fun a7_10_t5 () Int)
(declare-fun a7_11_after_rounds () Int)
(declare-fun a7_12_t1 () Int)
(declare-fun a7_13_race_end () Int)
(declare-fun a7_14_till () Int)
(declare-fun a7_15_t2 () Int)
(declare-fun a7_16_stop () Int)
(declare-fun a7_17_t3 () Int)
(declare-fun a7_18_stop () Int)
(declare-fun a7_19_t4 () Int)
(declare-fun a7_1_round () Int)
(declare-fun a7_20_t5 () Int)
(declare-fun a7_21_t6 () Int)
(declare-fun a7_2_t1 () Int)
(declare-fun a7_3_race_end () Int)
(declare-fun a7_4_till () Int)
(declare-fun a7_5_t2 () Int)
(declare-fun a7_6_stop () Int)
(declare-fun a7_7_t3 () Int)
(declare-fun a7_8_stop () Int)
(declare-fun a7_9_t4 () Int)
(declare-fun a8_10_race_end () Int)
(declare-fun a8_11_till () Int)
(declare-fun a8_12_t2 () Int)
(declare-fun a8_13_stop () Int)
(declare-fun a8_14_t3 () Int)
(declare-fun a8_15_stop () Int)
(declare-fun a8_16_t4 () Int)
(declare-fun a8_17_t5 () Int)
(declare-fun a8_18_t6 () Int)
(declare-fun a8_1_round () Int)
(declare-fun a8_2_t1 () Int)
(declare-fun a8_3_race_end () Int)
(declare-fun a8_4_till () Int)
(declare-fun a8_5_stop () Int)
(declare-fun a8_6_t2 () Int)
(declare-fun a8_7_t3 () Int)
(declare-fun a8_8_after_rounds () Int)
(declare-fun a8_9_t1 () Int)
(declare-fun a9_10_t5 () Int)
(declare-fun a9_11_after_rounds () Int)
(declare-fun a9_12_t1 () Int)
(declare-fun a9_13_race_end () Int)
(declare-fun a9_14_till () Int)
(declare-fun a9_15_t2 () Int)
(declare-fun a9_16_stop () Int)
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
(declare-fun a9_7_t3 () Int)
(declare-fun a9_8_stop () Int)
(declare-fun a9_9_t4 () Int)

; alternative 0 of 19 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [0, a0_1_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 161, branch p1.body > p2.0): [a0_1_t1, a0_3_till), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a0_1_t1, a0_4_t2) (active until a0_5_stop), window 20..20, claims base.steer+base.throttle
;   #4 t3 (line 102, branch p1.body > p2.1): [a0_4_t2, a0_6_t3) (active until a0_7_stop), window 1..20, claims base.steer+base.throttle
;   #5 t4 (line 107, branch p1.body): [a0_2_race_end, a0_8_t4), window 10..10, claims base.steer+base.throttle
;   #6 t5 (line 112, branch p1.body): [a0_8_t4, a0_9_t5), window 5..5, claims base.steer+base.throttle
;   #7 t6 (line 118, branch p1.body): [a0_9_t5, a0_10_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a0_10_t6
(define-fun alt_0 () Bool
 (and (>= a0_1_t1 (+ 0 5))
     (<= a0_1_t1 (+ 0 5))
     (>= a0_3_till (+ a0_1_t1 1))
     (>= a0_4_t2 (+ a0_1_t1 20))
     (<= a0_4_t2 (+ a0_1_t1 20))
     (<= a0_5_stop a0_4_t2)
     (<= a0_5_stop a0_2_race_end)
     (or (= a0_5_stop a0_4_t2) (= a0_5_stop a0_2_race_end))
     (>= a0_6_t3 (+ a0_4_t2 1))
     (<= a0_6_t3 (+ a0_4_t2 20))
     (<= a0_7_stop a0_6_t3)
     (<= a0_7_stop a0_2_race_end)
     (or (= a0_7_stop a0_6_t3) (= a0_7_stop a0_2_race_end))
     (= a0_2_race_end a0_3_till)
     (>= a0_6_t3 a0_2_race_end)
     (>= a0_8_t4 (+ a0_2_race_end 10))
     (<= a0_8_t4 (+ a0_2_race_end 10))
     (>= a0_9_t5 (+ a0_8_t4 5))
     (<= a0_9_t5 (+ a0_8_t4 5))
     (>= a0_10_t6 (+ a0_9_t5 5))
     (<= a0_10_t6 (+ a0_9_t5 5))))

; alternative 1 of 19 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [0, a1_1_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 161, branch p1.body > p2.0): [a1_1_t1, a1_3_till), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a1_1_t1, a1_4_t2) (active until a1_5_stop), window 20..20, claims base.steer+base.throttle
;   #4 t3 (line 102, branch p1.body > p2.1): [a1_4_t2, a1_6_t3) (active until a1_7_stop), window 20..20, claims base.steer+base.throttle
;   #5 t4 (line 107, branch p1.body): [a1_2_race_end, a1_8_t4), window 10..10, claims base.steer+base.throttle
;   #6 t5 (line 112, branch p1.body): [a1_8_t4, a1_9_t5), window 5..5, claims base.steer+base.throttle
;   #7 t6 (line 118, branch p1.body): [a1_9_t5, a1_10_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a1_10_t6
(define-fun alt_1 () Bool
 (and (>= a1_1_t1 (+ 0 5))
     (<= a1_1_t1 (+ 0 5))
     (>= a1_3_till (+ a1_1_t1 1))
     (>= a1_4_t2 (+ a1_1_t1 20))
     (<= a1_4_t2 (+ a1_1_t1 20))
     (<= a1_5_stop a1_4_t2)
     (<= a1_5_stop a1_2_race_end)
     (or (= a1_5_stop a1_4_t2) (= a1_5_stop a1_2_race_end))
     (>= a1_6_t3 (+ a1_4_t2 20))
     (<= a1_6_t3 (+ a1_4_t2 20))
     (<= a1_7_stop a1_6_t3)
     (<= a1_7_stop a1_2_race_end)
     (or (= a1_7_stop a1_6_t3) (= a1_7_stop a1_2_race_end))
     (= a1_2_race_end a1_3_till)
     (>= a1_6_t3 a1_2_race_end)
     (>= a1_8_t4 (+ a1_2_race_end 10))
     (<= a1_8_t4 (+ a1_2_race_end 10))
     (>= a1_9_t5 (+ a1_8_t4 5))
     (<= a1_9_t5 (+ a1_8_t4 5))
     (>= a1_10_t6 (+ a1_9_t5 5))
     (<= a1_10_t6 (+ a1_9_t5 5))))

; alternative 2 of 19 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [0, a2_1_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 161, branch p1.body > p2.0): [a2_1_t1, a2_3_till) (active until a2_4_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a2_1_t1, a2_5_t2), window 20..20, claims base.steer+base.throttle
;   #4 t3 (line 102, branch p1.body > p2.1): [a2_5_t2, a2_6_t3), window 1..20, claims base.steer+base.throttle
;   #5 t6 (line 118, branch p1.body): [a2_2_race_end, a2_7_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a2_7_t6
(define-fun alt_2 () Bool
 (and (>= a2_1_t1 (+ 0 5))
     (<= a2_1_t1 (+ 0 5))
     (>= a2_3_till (+ a2_1_t1 1))
     (<= a2_4_stop a2_3_till)
     (<= a2_4_stop a2_2_race_end)
     (or (= a2_4_stop a2_3_till) (= a2_4_stop a2_2_race_end))
     (>= a2_5_t2 (+ a2_1_t1 20))
     (<= a2_5_t2 (+ a2_1_t1 20))
     (>= a2_6_t3 (+ a2_5_t2 1))
     (<= a2_6_t3 (+ a2_5_t2 20))
     (= a2_2_race_end a2_6_t3)
     (> a2_3_till a2_2_race_end)
     (>= a2_7_t6 (+ a2_2_race_end 5))
     (<= a2_7_t6 (+ a2_2_race_end 5))))

; alternative 3 of 19 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a3_1_round, a3_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 161, branch p1.body > p2.0): [a3_2_t1, a3_4_till), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a3_2_t1, a3_5_t2) (active until a3_6_stop), window 20..20, claims base.steer+base.throttle
;   #4 t3 (line 102, branch p1.body > p2.1): [a3_5_t2, a3_7_t3) (active until a3_8_stop), window 1..20, claims base.steer+base.throttle
;   #5 t4 (line 107, branch p1.body): [a3_3_race_end, a3_9_t4), window 10..10, claims base.steer+base.throttle
;   #6 t5 (line 112, branch p1.body): [a3_9_t4, a3_10_t5), window 5..5, claims base.steer+base.throttle
;   #7 t1 (line 91, branch p1.body): [a3_11_after_rounds, a3_12_t1), window 5..5, claims base.steer+base.throttle
;   #8 till (line 161, branch p1.body > p3.0): [a3_12_t1, a3_14_till), window 1..
;   #9 t2 (line 96, branch p1.body > p3.1): [a3_12_t1, a3_15_t2) (active until a3_16_stop), window 20..20, claims base.steer+base.throttle
;   #10 t3 (line 102, branch p1.body > p3.1): [a3_15_t2, a3_17_t3) (active until a3_18_stop), window 1..20, claims base.steer+base.throttle
;   #11 t4 (line 107, branch p1.body): [a3_13_race_end, a3_19_t4), window 10..10, claims base.steer+base.throttle
;   #12 t5 (line 112, branch p1.body): [a3_19_t4, a3_20_t5), window 5..5, claims base.steer+base.throttle
;   #13 t6 (line 118, branch p1.body): [a3_20_t5, a3_21_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a3_21_t6
(define-fun alt_3 () Bool
 (and (<= 0 a3_1_round)
     (>= a3_2_t1 (+ a3_1_round 5))
     (<= a3_2_t1 (+ a3_1_round 5))
     (>= a3_4_till (+ a3_2_t1 1))
     (>= a3_5_t2 (+ a3_2_t1 20))
     (<= a3_5_t2 (+ a3_2_t1 20))
     (<= a3_6_stop a3_5_t2)
     (<= a3_6_stop a3_3_race_end)
     (or (= a3_6_stop a3_5_t2) (= a3_6_stop a3_3_race_end))
     (>= a3_7_t3 (+ a3_5_t2 1))
     (<= a3_7_t3 (+ a3_5_t2 20))
     (<= a3_8_stop a3_7_t3)
     (<= a3_8_stop a3_3_race_end)
     (or (= a3_8_stop a3_7_t3) (= a3_8_stop a3_3_race_end))
     (= a3_3_race_end a3_4_till)
     (>= a3_7_t3 a3_3_race_end)
     (>= a3_9_t4 (+ a3_3_race_end 10))
     (<= a3_9_t4 (+ a3_3_race_end 10))
     (>= a3_10_t5 (+ a3_9_t4 5))
     (<= a3_10_t5 (+ a3_9_t4 5))
     (>= a3_11_after_rounds a3_10_t5)
     (>= a3_12_t1 (+ a3_11_after_rounds 5))
     (<= a3_12_t1 (+ a3_11_after_rounds 5))
     (>= a3_14_till (+ a3_12_t1 1))
     (>= a3_15_t2 (+ a3_12_t1 20))
     (<= a3_15_t2 (+ a3_12_t1 20))
     (<= a3_16_stop a3_15_t2)
     (<= a3_16_stop a3_13_race_end)
     (or (= a3_16_stop a3_15_t2) (= a3_16_stop a3_13_race_end))
     (>= a3_17_t3 (+ a3_15_t2 1))
     (<= a3_17_t3 (+ a3_15_t2 20))
     (<= a3_18_stop a3_17_t3)
     (<= a3_18_stop a3_13_race_end)
     (or (= a3_18_stop a3_17_t3) (= a3_18_stop a3_13_race_end))
     (= a3_13_race_end a3_14_till)
     (>= a3_17_t3 a3_13_race_end)
     (>= a3_19_t4 (+ a3_13_race_end 10))
     (<= a3_19_t4 (+ a3_13_race_end 10))
     (>= a3_20_t5 (+ a3_19_t4 5))
     (<= a3_20_t5 (+ a3_19_t4 5))
     (>= a3_21_t6 (+ a3_20_t5 5))
     (<= a3_21_t6 (+ a3_20_t5 5))))

; alternative 4 of 19 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a4_1_round, a4_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 161, branch p1.body > p2.0): [a4_2_t1, a4_4_till) (active until a4_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a4_2_t1, a4_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 t3 (line 102, branch p1.body > p2.1): [a4_6_t2, a4_7_t3), window 20..20, claims base.steer+base.throttle
;   #5 t1 (line 91, branch p1.body): [a4_8_after_rounds, a4_9_t1), window 5..5, claims base.steer+base.throttle
;   #6 till (line 161, branch p1.body > p3.0): [a4_9_t1, a4_11_till), window 1..
;   #7 t2 (line 96, branch p1.body > p3.1): [a4_9_t1, a4_12_t2) (active until a4_13_stop), window 20..20, claims base.steer+base.throttle
;   #8 t3 (line 102, branch p1.body > p3.1): [a4_12_t2, a4_14_t3) (active until a4_15_stop), window 1..20, claims base.steer+base.throttle
;   #9 t4 (line 107, branch p1.body): [a4_10_race_end, a4_16_t4), window 10..10, claims base.steer+base.throttle
;   #10 t5 (line 112, branch p1.body): [a4_16_t4, a4_17_t5), window 5..5, claims base.steer+base.throttle
;   #11 t6 (line 118, branch p1.body): [a4_17_t5, a4_18_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a4_18_t6
(define-fun alt_4 () Bool
 (and (<= 0 a4_1_round)
     (>= a4_2_t1 (+ a4_1_round 5))
     (<= a4_2_t1 (+ a4_1_round 5))
     (>= a4_4_till (+ a4_2_t1 1))
     (<= a4_5_stop a4_4_till)
     (<= a4_5_stop a4_3_race_end)
     (or (= a4_5_stop a4_4_till) (= a4_5_stop a4_3_race_end))
     (>= a4_6_t2 (+ a4_2_t1 20))
     (<= a4_6_t2 (+ a4_2_t1 20))
     (>= a4_7_t3 (+ a4_6_t2 20))
     (<= a4_7_t3 (+ a4_6_t2 20))
     (= a4_3_race_end a4_7_t3)
     (> a4_4_till a4_3_race_end)
     (>= a4_8_after_rounds a4_3_race_end)
     (>= a4_9_t1 (+ a4_8_after_rounds 5))
     (<= a4_9_t1 (+ a4_8_after_rounds 5))
     (>= a4_11_till (+ a4_9_t1 1))
     (>= a4_12_t2 (+ a4_9_t1 20))
     (<= a4_12_t2 (+ a4_9_t1 20))
     (<= a4_13_stop a4_12_t2)
     (<= a4_13_stop a4_10_race_end)
     (or (= a4_13_stop a4_12_t2) (= a4_13_stop a4_10_race_end))
     (>= a4_14_t3 (+ a4_12_t2 1))
     (<= a4_14_t3 (+ a4_12_t2 20))
     (<= a4_15_stop a4_14_t3)
     (<= a4_15_stop a4_10_race_end)
     (or (= a4_15_stop a4_14_t3) (= a4_15_stop a4_10_race_end))
     (= a4_10_race_end a4_11_till)
     (>= a4_14_t3 a4_10_race_end)
     (>= a4_16_t4 (+ a4_10_race_end 10))
     (<= a4_16_t4 (+ a4_10_race_end 10))
     (>= a4_17_t5 (+ a4_16_t4 5))
     (<= a4_17_t5 (+ a4_16_t4 5))
     (>= a4_18_t6 (+ a4_17_t5 5))
     (<= a4_18_t6 (+ a4_17_t5 5))))

; alternative 5 of 19 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a5_1_round, a5_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 161, branch p1.body > p2.0): [a5_2_t1, a5_4_till), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a5_2_t1, a5_5_t2) (active until a5_6_stop), window 20..20, claims base.steer+base.throttle
;   #4 t3 (line 102, branch p1.body > p2.1): [a5_5_t2, a5_7_t3) (active until a5_8_stop), window 20..20, claims base.steer+base.throttle
;   #5 t4 (line 107, branch p1.body): [a5_3_race_end, a5_9_t4), window 10..10, claims base.steer+base.throttle
;   #6 t5 (line 112, branch p1.body): [a5_9_t4, a5_10_t5), window 5..5, claims base.steer+base.throttle
;   #7 t1 (line 91, branch p1.body): [a5_11_after_rounds, a5_12_t1), window 5..5, claims base.steer+base.throttle
;   #8 till (line 161, branch p1.body > p3.0): [a5_12_t1, a5_14_till), window 1..
;   #9 t2 (line 96, branch p1.body > p3.1): [a5_12_t1, a5_15_t2) (active until a5_16_stop), window 20..20, claims base.steer+base.throttle
;   #10 t3 (line 102, branch p1.body > p3.1): [a5_15_t2, a5_17_t3) (active until a5_18_stop), window 1..20, claims base.steer+base.throttle
;   #11 t4 (line 107, branch p1.body): [a5_13_race_end, a5_19_t4), window 10..10, claims base.steer+base.throttle
;   #12 t5 (line 112, branch p1.body): [a5_19_t4, a5_20_t5), window 5..5, claims base.steer+base.throttle
;   #13 t6 (line 118, branch p1.body): [a5_20_t5, a5_21_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a5_21_t6
(define-fun alt_5 () Bool
 (and (<= 0 a5_1_round)
     (>= a5_2_t1 (+ a5_1_round 5))
     (<= a5_2_t1 (+ a5_1_round 5))
     (>= a5_4_till (+ a5_2_t1 1))
     (>= a5_5_t2 (+ a5_2_t1 20))
     (<= a5_5_t2 (+ a5_2_t1 20))
     (<= a5_6_stop a5_5_t2)
     (<= a5_6_stop a5_3_race_end)
     (or (= a5_6_stop a5_5_t2) (= a5_6_stop a5_3_race_end))
     (>= a5_7_t3 (+ a5_5_t2 20))
     (<= a5_7_t3 (+ a5_5_t2 20))
     (<= a5_8_stop a5_7_t3)
     (<= a5_8_stop a5_3_race_end)
     (or (= a5_8_stop a5_7_t3) (= a5_8_stop a5_3_race_end))
     (= a5_3_race_end a5_4_till)
     (>= a5_7_t3 a5_3_race_end)
     (>= a5_9_t4 (+ a5_3_race_end 10))
     (<= a5_9_t4 (+ a5_3_race_end 10))
     (>= a5_10_t5 (+ a5_9_t4 5))
     (<= a5_10_t5 (+ a5_9_t4 5))
     (>= a5_11_after_rounds a5_10_t5)
     (>= a5_12_t1 (+ a5_11_after_rounds 5))
     (<= a5_12_t1 (+ a5_11_after_rounds 5))
     (>= a5_14_till (+ a5_12_t1 1))
     (>= a5_15_t2 (+ a5_12_t1 20))
     (<= a5_15_t2 (+ a5_12_t1 20))
     (<= a5_16_stop a5_15_t2)
     (<= a5_16_stop a5_13_race_end)
     (or (= a5_16_stop a5_15_t2) (= a5_16_stop a5_13_race_end))
     (>= a5_17_t3 (+ a5_15_t2 1))
     (<= a5_17_t3 (+ a5_15_t2 20))
     (<= a5_18_stop a5_17_t3)
     (<= a5_18_stop a5_13_race_end)
     (or (= a5_18_stop a5_17_t3) (= a5_18_stop a5_13_race_end))
     (= a5_13_race_end a5_14_till)
     (>= a5_17_t3 a5_13_race_end)
     (>= a5_19_t4 (+ a5_13_race_end 10))
     (<= a5_19_t4 (+ a5_13_race_end 10))
     (>= a5_20_t5 (+ a5_19_t4 5))
     (<= a5_20_t5 (+ a5_19_t4 5))
     (>= a5_21_t6 (+ a5_20_t5 5))
     (<= a5_21_t6 (+ a5_20_t5 5))))

; alternative 6 of 19 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a6_1_round, a6_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 161, branch p1.body > p2.0): [a6_2_t1, a6_4_till) (active until a6_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a6_2_t1, a6_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 t3 (line 102, branch p1.body > p2.1): [a6_6_t2, a6_7_t3), window 1..20, claims base.steer+base.throttle
;   #5 t1 (line 91, branch p1.body): [a6_8_after_rounds, a6_9_t1), window 5..5, claims base.steer+base.throttle
;   #6 till (line 161, branch p1.body > p3.0): [a6_9_t1, a6_11_till), window 1..
;   #7 t2 (line 96, branch p1.body > p3.1): [a6_9_t1, a6_12_t2) (active until a6_13_stop), window 20..20, claims base.steer+base.throttle
;   #8 t3 (line 102, branch p1.body > p3.1): [a6_12_t2, a6_14_t3) (active until a6_15_stop), window 1..20, claims base.steer+base.throttle
;   #9 t4 (line 107, branch p1.body): [a6_10_race_end, a6_16_t4), window 10..10, claims base.steer+base.throttle
;   #10 t5 (line 112, branch p1.body): [a6_16_t4, a6_17_t5), window 5..5, claims base.steer+base.throttle
;   #11 t6 (line 118, branch p1.body): [a6_17_t5, a6_18_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a6_18_t6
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
     (>= a6_7_t3 (+ a6_6_t2 1))
     (<= a6_7_t3 (+ a6_6_t2 20))
     (= a6_3_race_end a6_7_t3)
     (> a6_4_till a6_3_race_end)
     (>= a6_8_after_rounds a6_3_race_end)
     (>= a6_9_t1 (+ a6_8_after_rounds 5))
     (<= a6_9_t1 (+ a6_8_after_rounds 5))
     (>= a6_11_till (+ a6_9_t1 1))
     (>= a6_12_t2 (+ a6_9_t1 20))
     (<= a6_12_t2 (+ a6_9_t1 20))
     (<= a6_13_stop a6_12_t2)
     (<= a6_13_stop a6_10_race_end)
     (or (= a6_13_stop a6_12_t2) (= a6_13_stop a6_10_race_end))
     (>= a6_14_t3 (+ a6_12_t2 1))
     (<= a6_14_t3 (+ a6_12_t2 20))
     (<= a6_15_stop a6_14_t3)
     (<= a6_15_stop a6_10_race_end)
     (or (= a6_15_stop a6_14_t3) (= a6_15_stop a6_10_race_end))
     (= a6_10_race_end a6_11_till)
     (>= a6_14_t3 a6_10_race_end)
     (>= a6_16_t4 (+ a6_10_race_end 10))
     (<= a6_16_t4 (+ a6_10_race_end 10))
     (>= a6_17_t5 (+ a6_16_t4 5))
     (<= a6_17_t5 (+ a6_16_t4 5))
     (>= a6_18_t6 (+ a6_17_t5 5))
     (<= a6_18_t6 (+ a6_17_t5 5))))

; alternative 7 of 19 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a7_1_round, a7_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 161, branch p1.body > p2.0): [a7_2_t1, a7_4_till), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a7_2_t1, a7_5_t2) (active until a7_6_stop), window 20..20, claims base.steer+base.throttle
;   #4 t3 (line 102, branch p1.body > p2.1): [a7_5_t2, a7_7_t3) (active until a7_8_stop), window 1..20, claims base.steer+base.throttle
;   #5 t4 (line 107, branch p1.body): [a7_3_race_end, a7_9_t4), window 10..10, claims base.steer+base.throttle
;   #6 t5 (line 112, branch p1.body): [a7_9_t4, a7_10_t5), window 5..5, claims base.steer+base.throttle
;   #7 t1 (line 91, branch p1.body): [a7_11_after_rounds, a7_12_t1), window 5..5, claims base.steer+base.throttle
;   #8 till (line 161, branch p1.body > p3.0): [a7_12_t1, a7_14_till), window 1..
;   #9 t2 (line 96, branch p1.body > p3.1): [a7_12_t1, a7_15_t2) (active until a7_16_stop), window 20..20, claims base.steer+base.throttle
;   #10 t3 (line 102, branch p1.body > p3.1): [a7_15_t2, a7_17_t3) (active until a7_18_stop), window 20..20, claims base.steer+base.throttle
;   #11 t4 (line 107, branch p1.body): [a7_13_race_end, a7_19_t4), window 10..10, claims base.steer+base.throttle
;   #12 t5 (line 112, branch p1.body): [a7_19_t4, a7_20_t5), window 5..5, claims base.steer+base.throttle
;   #13 t6 (line 118, branch p1.body): [a7_20_t5, a7_21_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a7_21_t6
(define-fun alt_7 () Bool
 (and (<= 0 a7_1_round)
     (>= a7_2_t1 (+ a7_1_round 5))
     (<= a7_2_t1 (+ a7_1_round 5))
     (>= a7_4_till (+ a7_2_t1 1))
     (>= a7_5_t2 (+ a7_2_t1 20))
     (<= a7_5_t2 (+ a7_2_t1 20))
     (<= a7_6_stop a7_5_t2)
     (<= a7_6_stop a7_3_race_end)
     (or (= a7_6_stop a7_5_t2) (= a7_6_stop a7_3_race_end))
     (>= a7_7_t3 (+ a7_5_t2 1))
     (<= a7_7_t3 (+ a7_5_t2 20))
     (<= a7_8_stop a7_7_t3)
     (<= a7_8_stop a7_3_race_end)
     (or (= a7_8_stop a7_7_t3) (= a7_8_stop a7_3_race_end))
     (= a7_3_race_end a7_4_till)
     (>= a7_7_t3 a7_3_race_end)
     (>= a7_9_t4 (+ a7_3_race_end 10))
     (<= a7_9_t4 (+ a7_3_race_end 10))
     (>= a7_10_t5 (+ a7_9_t4 5))
     (<= a7_10_t5 (+ a7_9_t4 5))
     (>= a7_11_after_rounds a7_10_t5)
     (>= a7_12_t1 (+ a7_11_after_rounds 5))
     (<= a7_12_t1 (+ a7_11_after_rounds 5))
     (>= a7_14_till (+ a7_12_t1 1))
     (>= a7_15_t2 (+ a7_12_t1 20))
     (<= a7_15_t2 (+ a7_12_t1 20))
     (<= a7_16_stop a7_15_t2)
     (<= a7_16_stop a7_13_race_end)
     (or (= a7_16_stop a7_15_t2) (= a7_16_stop a7_13_race_end))
     (>= a7_17_t3 (+ a7_15_t2 20))
     (<= a7_17_t3 (+ a7_15_t2 20))
     (<= a7_18_stop a7_17_t3)
     (<= a7_18_stop a7_13_race_end)
     (or (= a7_18_stop a7_17_t3) (= a7_18_stop a7_13_race_end))
     (= a7_13_race_end a7_14_till)
     (>= a7_17_t3 a7_13_race_end)
     (>= a7_19_t4 (+ a7_13_race_end 10))
     (<= a7_19_t4 (+ a7_13_race_end 10))
     (>= a7_20_t5 (+ a7_19_t4 5))
     (<= a7_20_t5 (+ a7_19_t4 5))
     (>= a7_21_t6 (+ a7_20_t5 5))
     (<= a7_21_t6 (+ a7_20_t5 5))))

; alternative 8 of 19 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a8_1_round, a8_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 161, branch p1.body > p2.0): [a8_2_t1, a8_4_till) (active until a8_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a8_2_t1, a8_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 t3 (line 102, branch p1.body > p2.1): [a8_6_t2, a8_7_t3), window 20..20, claims base.steer+base.throttle
;   #5 t1 (line 91, branch p1.body): [a8_8_after_rounds, a8_9_t1), window 5..5, claims base.steer+base.throttle
;   #6 till (line 161, branch p1.body > p3.0): [a8_9_t1, a8_11_till), window 1..
;   #7 t2 (line 96, branch p1.body > p3.1): [a8_9_t1, a8_12_t2) (active until a8_13_stop), window 20..20, claims base.steer+base.throttle
;   #8 t3 (line 102, branch p1.body > p3.1): [a8_12_t2, a8_14_t3) (active until a8_15_stop), window 20..20, claims base.steer+base.throttle
;   #9 t4 (line 107, branch p1.body): [a8_10_race_end, a8_16_t4), window 10..10, claims base.steer+base.throttle
;   #10 t5 (line 112, branch p1.body): [a8_16_t4, a8_17_t5), window 5..5, claims base.steer+base.throttle
;   #11 t6 (line 118, branch p1.body): [a8_17_t5, a8_18_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a8_18_t6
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
     (>= a8_7_t3 (+ a8_6_t2 20))
     (<= a8_7_t3 (+ a8_6_t2 20))
     (= a8_3_race_end a8_7_t3)
     (> a8_4_till a8_3_race_end)
     (>= a8_8_after_rounds a8_3_race_end)
     (>= a8_9_t1 (+ a8_8_after_rounds 5))
     (<= a8_9_t1 (+ a8_8_after_rounds 5))
     (>= a8_11_till (+ a8_9_t1 1))
     (>= a8_12_t2 (+ a8_9_t1 20))
     (<= a8_12_t2 (+ a8_9_t1 20))
     (<= a8_13_stop a8_12_t2)
     (<= a8_13_stop a8_10_race_end)
     (or (= a8_13_stop a8_12_t2) (= a8_13_stop a8_10_race_end))
     (>= a8_14_t3 (+ a8_12_t2 20))
     (<= a8_14_t3 (+ a8_12_t2 20))
     (<= a8_15_stop a8_14_t3)
     (<= a8_15_stop a8_10_race_end)
     (or (= a8_15_stop a8_14_t3) (= a8_15_stop a8_10_race_end))
     (= a8_10_race_end a8_11_till)
     (>= a8_14_t3 a8_10_race_end)
     (>= a8_16_t4 (+ a8_10_race_end 10))
     (<= a8_16_t4 (+ a8_10_race_end 10))
     (>= a8_17_t5 (+ a8_16_t4 5))
     (<= a8_17_t5 (+ a8_16_t4 5))
     (>= a8_18_t6 (+ a8_17_t5 5))
     (<= a8_18_t6 (+ a8_17_t5 5))))

; alternative 9 of 19 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a9_1_round, a9_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 161, branch p1.body > p2.0): [a9_2_t1, a9_4_till), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a9_2_t1, a9_5_t2) (active until a9_6_stop), window 20..20, claims base.steer+base.throttle
;   #4 t3 (line 102, branch p1.body > p2.1): [a9_5_t2, a9_7_t3) (active until a9_8_stop), window 20..20, claims base.steer+base.throttle
;   #5 t4 (line 107, branch p1.body): [a9_3_race_end, a9_9_t4), window 10..10, claims base.steer+base.throttle
;   #6 t5 (line 112, branch p1.body): [a9_9_t4, a9_10_t5), window 5..5, claims base.steer+base.throttle
;   #7 t1 (line 91, branch p1.body): [a9_11_after_rounds, a9_12_t1), window 5..5, claims base.steer+base.throttle
;   #8 till (line 161, branch p1.body > p3.0): [a9_12_t1, a9_14_till), window 1..
;   #9 t2 (line 96, branch p1.body > p3.1): [a9_12_t1, a9_15_t2) (active until a9_16_stop), window 20..20, claims base.steer+base.throttle
;   #10 t3 (line 102, branch p1.body > p3.1): [a9_15_t2, a9_17_t3) (active until a9_18_stop), window 20..20, claims base.steer+base.throttle
;   #11 t4 (line 107, branch p1.body): [a9_13_race_end, a9_19_t4), window 10..10, claims base.steer+base.throttle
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
     (>= a9_7_t3 (+ a9_5_t2 20))
     (<= a9_7_t3 (+ a9_5_t2 20))
     (<= a9_8_stop a9_7_t3)
     (<= a9_8_stop a9_3_race_end)
     (or (= a9_8_stop a9_7_t3) (= a9_8_stop a9_3_race_end))
     (= a9_3_race_end a9_4_till)
     (>= a9_7_t3 a9_3_race_end)
     (>= a9_9_t4 (+ a9_3_race_end 10))
     (<= a9_9_t4 (+ a9_3_race_end 10))
     (>= a9_10_t5 (+ a9_9_t4 5))
     (<= a9_10_t5 (+ a9_9_t4 5))
     (>= a9_11_after_rounds a9_10_t5)
     (>= a9_12_t1 (+ a9_11_after_rounds 5))
     (<= a9_12_t1 (+ a9_11_after_rounds 5))
     (>= a9_14_till (+ a9_12_t1 1))
     (>= a9_15_t2 (+ a9_12_t1 20))
     (<= a9_15_t2 (+ a9_12_t1 20))
     (<= a9_16_stop a9_15_t2)
     (<= a9_16_stop a9_13_race_end)
     (or (= a9_16_stop a9_15_t2) (= a9_16_stop a9_13_race_end))
     (>= a9_17_t3 (+ a9_15_t2 20))
     (<= a9_17_t3 (+ a9_15_t2 20))
     (<= a9_18_stop a9_17_t3)
     (<= a9_18_stop a9_13_race_end)
     (or (= a9_18_stop a9_17_t3) (= a9_18_stop a9_13_race_end))
     (= a9_13_race_end a9_14_till)
     (>= a9_17_t3 a9_13_race_end)
     (>= a9_19_t4 (+ a9_13_race_end 10))
     (<= a9_19_t4 (+ a9_13_race_end 10))
     (>= a9_20_t5 (+ a9_19_t4 5))
     (<= a9_20_t5 (+ a9_19_t4 5))
     (>= a9_21_t6 (+ a9_20_t5 5))
     (<= a9_21_t6 (+ a9_20_t5 5))))

; alternative 10 of 19 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a10_1_round, a10_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 161, branch p1.body > p2.0): [a10_2_t1, a10_4_till) (active until a10_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a10_2_t1, a10_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 t3 (line 102, branch p1.body > p2.1): [a10_6_t2, a10_7_t3), window 1..20, claims base.steer+base.throttle
;   #5 t1 (line 91, branch p1.body): [a10_8_after_rounds, a10_9_t1), window 5..5, claims base.steer+base.throttle
;   #6 till (line 161, branch p1.body > p3.0): [a10_9_t1, a10_11_till), window 1..
;   #7 t2 (line 96, branch p1.body > p3.1): [a10_9_t1, a10_12_t2) (active until a10_13_stop), window 20..20, claims base.steer+base.throttle
;   #8 t3 (line 102, branch p1.body > p3.1): [a10_12_t2, a10_14_t3) (active until a10_15_stop), window 20..20, claims base.steer+base.throttle
;   #9 t4 (line 107, branch p1.body): [a10_10_race_end, a10_16_t4), window 10..10, claims base.steer+base.throttle
;   #10 t5 (line 112, branch p1.body): [a10_16_t4, a10_17_t5), window 5..5, claims base.steer+base.throttle
;   #11 t6 (line 118, branch p1.body): [a10_17_t5, a10_18_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a10_18_t6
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
     (>= a10_7_t3 (+ a10_6_t2 1))
     (<= a10_7_t3 (+ a10_6_t2 20))
     (= a10_3_race_end a10_7_t3)
     (> a10_4_till a10_3_race_end)
     (>= a10_8_after_rounds a10_3_race_end)
     (>= a10_9_t1 (+ a10_8_after_rounds 5))
     (<= a10_9_t1 (+ a10_8_after_rounds 5))
     (>= a10_11_till (+ a10_9_t1 1))
     (>= a10_12_t2 (+ a10_9_t1 20))
     (<= a10_12_t2 (+ a10_9_t1 20))
     (<= a10_13_stop a10_12_t2)
     (<= a10_13_stop a10_10_race_end)
     (or (= a10_13_stop a10_12_t2) (= a10_13_stop a10_10_race_end))
     (>= a10_14_t3 (+ a10_12_t2 20))
     (<= a10_14_t3 (+ a10_12_t2 20))
     (<= a10_15_stop a10_14_t3)
     (<= a10_15_stop a10_10_race_end)
     (or (= a10_15_stop a10_14_t3) (= a10_15_stop a10_10_race_end))
     (= a10_10_race_end a10_11_till)
     (>= a10_14_t3 a10_10_race_end)
     (>= a10_16_t4 (+ a10_10_race_end 10))
     (<= a10_16_t4 (+ a10_10_race_end 10))
     (>= a10_17_t5 (+ a10_16_t4 5))
     (<= a10_17_t5 (+ a10_16_t4 5))
     (>= a10_18_t6 (+ a10_17_t5 5))
     (<= a10_18_t6 (+ a10_17_t5 5))))

; alternative 11 of 19 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a11_1_round, a11_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 161, branch p1.body > p2.0): [a11_2_t1, a11_4_till), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a11_2_t1, a11_5_t2) (active until a11_6_stop), window 20..20, claims base.steer+base.throttle
;   #4 t3 (line 102, branch p1.body > p2.1): [a11_5_t2, a11_7_t3) (active until a11_8_stop), window 1..20, claims base.steer+base.throttle
;   #5 t4 (line 107, branch p1.body): [a11_3_race_end, a11_9_t4), window 10..10, claims base.steer+base.throttle
;   #6 t5 (line 112, branch p1.body): [a11_9_t4, a11_10_t5), window 5..5, claims base.steer+base.throttle
;   #7 t1 (line 91, branch p1.body): [a11_11_after_rounds, a11_12_t1), window 5..5, claims base.steer+base.throttle
;   #8 till (line 161, branch p1.body > p3.0): [a11_12_t1, a11_14_till) (active until a11_15_stop), window 1..
;   #9 t2 (line 96, branch p1.body > p3.1): [a11_12_t1, a11_16_t2), window 20..20, claims base.steer+base.throttle
;   #10 t3 (line 102, branch p1.body > p3.1): [a11_16_t2, a11_17_t3), window 1..20, claims base.steer+base.throttle
;   #11 t6 (line 118, branch p1.body): [a11_13_race_end, a11_18_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a11_18_t6
(define-fun alt_11 () Bool
 (and (<= 0 a11_1_round)
     (>= a11_2_t1 (+ a11_1_round 5))
     (<= a11_2_t1 (+ a11_1_round 5))
     (>= a11_4_till (+ a11_2_t1 1))
     (>= a11_5_t2 (+ a11_2_t1 20))
     (<= a11_5_t2 (+ a11_2_t1 20))
     (<= a11_6_stop a11_5_t2)
     (<= a11_6_stop a11_3_race_end)
     (or (= a11_6_stop a11_5_t2) (= a11_6_stop a11_3_race_end))
     (>= a11_7_t3 (+ a11_5_t2 1))
     (<= a11_7_t3 (+ a11_5_t2 20))
     (<= a11_8_stop a11_7_t3)
     (<= a11_8_stop a11_3_race_end)
     (or (= a11_8_stop a11_7_t3) (= a11_8_stop a11_3_race_end))
     (= a11_3_race_end a11_4_till)
     (>= a11_7_t3 a11_3_race_end)
     (>= a11_9_t4 (+ a11_3_race_end 10))
     (<= a11_9_t4 (+ a11_3_race_end 10))
     (>= a11_10_t5 (+ a11_9_t4 5))
     (<= a11_10_t5 (+ a11_9_t4 5))
     (>= a11_11_after_rounds a11_10_t5)
     (>= a11_12_t1 (+ a11_11_after_rounds 5))
     (<= a11_12_t1 (+ a11_11_after_rounds 5))
     (>= a11_14_till (+ a11_12_t1 1))
     (<= a11_15_stop a11_14_till)
     (<= a11_15_stop a11_13_race_end)
     (or (= a11_15_stop a11_14_till) (= a11_15_stop a11_13_race_end))
     (>= a11_16_t2 (+ a11_12_t1 20))
     (<= a11_16_t2 (+ a11_12_t1 20))
     (>= a11_17_t3 (+ a11_16_t2 1))
     (<= a11_17_t3 (+ a11_16_t2 20))
     (= a11_13_race_end a11_17_t3)
     (> a11_14_till a11_13_race_end)
     (>= a11_18_t6 (+ a11_13_race_end 5))
     (<= a11_18_t6 (+ a11_13_race_end 5))))

; alternative 12 of 19 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a12_1_round, a12_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 161, branch p1.body > p2.0): [a12_2_t1, a12_4_till) (active until a12_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a12_2_t1, a12_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 t3 (line 102, branch p1.body > p2.1): [a12_6_t2, a12_7_t3), window 20..20, claims base.steer+base.throttle
;   #5 t1 (line 91, branch p1.body): [a12_8_after_rounds, a12_9_t1), window 5..5, claims base.steer+base.throttle
;   #6 till (line 161, branch p1.body > p3.0): [a12_9_t1, a12_11_till) (active until a12_12_stop), window 1..
;   #7 t2 (line 96, branch p1.body > p3.1): [a12_9_t1, a12_13_t2), window 20..20, claims base.steer+base.throttle
;   #8 t3 (line 102, branch p1.body > p3.1): [a12_13_t2, a12_14_t3), window 1..20, claims base.steer+base.throttle
;   #9 t6 (line 118, branch p1.body): [a12_10_race_end, a12_15_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a12_15_t6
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
     (>= a12_7_t3 (+ a12_6_t2 20))
     (<= a12_7_t3 (+ a12_6_t2 20))
     (= a12_3_race_end a12_7_t3)
     (> a12_4_till a12_3_race_end)
     (>= a12_8_after_rounds a12_3_race_end)
     (>= a12_9_t1 (+ a12_8_after_rounds 5))
     (<= a12_9_t1 (+ a12_8_after_rounds 5))
     (>= a12_11_till (+ a12_9_t1 1))
     (<= a12_12_stop a12_11_till)
     (<= a12_12_stop a12_10_race_end)
     (or (= a12_12_stop a12_11_till) (= a12_12_stop a12_10_race_end))
     (>= a12_13_t2 (+ a12_9_t1 20))
     (<= a12_13_t2 (+ a12_9_t1 20))
     (>= a12_14_t3 (+ a12_13_t2 1))
     (<= a12_14_t3 (+ a12_13_t2 20))
     (= a12_10_race_end a12_14_t3)
     (> a12_11_till a12_10_race_end)
     (>= a12_15_t6 (+ a12_10_race_end 5))
     (<= a12_15_t6 (+ a12_10_race_end 5))))

; alternative 13 of 19 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a13_1_round, a13_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 161, branch p1.body > p2.0): [a13_2_t1, a13_4_till), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a13_2_t1, a13_5_t2) (active until a13_6_stop), window 20..20, claims base.steer+base.throttle
;   #4 t3 (line 102, branch p1.body > p2.1): [a13_5_t2, a13_7_t3) (active until a13_8_stop), window 20..20, claims base.steer+base.throttle
;   #5 t4 (line 107, branch p1.body): [a13_3_race_end, a13_9_t4), window 10..10, claims base.steer+base.throttle
;   #6 t5 (line 112, branch p1.body): [a13_9_t4, a13_10_t5), window 5..5, claims base.steer+base.throttle
;   #7 t1 (line 91, branch p1.body): [a13_11_after_rounds, a13_12_t1), window 5..5, claims base.steer+base.throttle
;   #8 till (line 161, branch p1.body > p3.0): [a13_12_t1, a13_14_till) (active until a13_15_stop), window 1..
;   #9 t2 (line 96, branch p1.body > p3.1): [a13_12_t1, a13_16_t2), window 20..20, claims base.steer+base.throttle
;   #10 t3 (line 102, branch p1.body > p3.1): [a13_16_t2, a13_17_t3), window 1..20, claims base.steer+base.throttle
;   #11 t6 (line 118, branch p1.body): [a13_13_race_end, a13_18_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a13_18_t6
(define-fun alt_13 () Bool
 (and (<= 0 a13_1_round)
     (>= a13_2_t1 (+ a13_1_round 5))
     (<= a13_2_t1 (+ a13_1_round 5))
     (>= a13_4_till (+ a13_2_t1 1))
     (>= a13_5_t2 (+ a13_2_t1 20))
     (<= a13_5_t2 (+ a13_2_t1 20))
     (<= a13_6_stop a13_5_t2)
     (<= a13_6_stop a13_3_race_end)
     (or (= a13_6_stop a13_5_t2) (= a13_6_stop a13_3_race_end))
     (>= a13_7_t3 (+ a13_5_t2 20))
     (<= a13_7_t3 (+ a13_5_t2 20))
     (<= a13_8_stop a13_7_t3)
     (<= a13_8_stop a13_3_race_end)
     (or (= a13_8_stop a13_7_t3) (= a13_8_stop a13_3_race_end))
     (= a13_3_race_end a13_4_till)
     (>= a13_7_t3 a13_3_race_end)
     (>= a13_9_t4 (+ a13_3_race_end 10))
     (<= a13_9_t4 (+ a13_3_race_end 10))
     (>= a13_10_t5 (+ a13_9_t4 5))
     (<= a13_10_t5 (+ a13_9_t4 5))
     (>= a13_11_after_rounds a13_10_t5)
     (>= a13_12_t1 (+ a13_11_after_rounds 5))
     (<= a13_12_t1 (+ a13_11_after_rounds 5))
     (>= a13_14_till (+ a13_12_t1 1))
     (<= a13_15_stop a13_14_till)
     (<= a13_15_stop a13_13_race_end)
     (or (= a13_15_stop a13_14_till) (= a13_15_stop a13_13_race_end))
     (>= a13_16_t2 (+ a13_12_t1 20))
     (<= a13_16_t2 (+ a13_12_t1 20))
     (>= a13_17_t3 (+ a13_16_t2 1))
     (<= a13_17_t3 (+ a13_16_t2 20))
     (= a13_13_race_end a13_17_t3)
     (> a13_14_till a13_13_race_end)
     (>= a13_18_t6 (+ a13_13_race_end 5))
     (<= a13_18_t6 (+ a13_13_race_end 5))))

; alternative 14 of 19 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a14_1_round, a14_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 161, branch p1.body > p2.0): [a14_2_t1, a14_4_till) (active until a14_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a14_2_t1, a14_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 t3 (line 102, branch p1.body > p2.1): [a14_6_t2, a14_7_t3), window 1..20, claims base.steer+base.throttle
;   #5 t1 (line 91, branch p1.body): [a14_8_after_rounds, a14_9_t1), window 5..5, claims base.steer+base.throttle
;   #6 till (line 161, branch p1.body > p3.0): [a14_9_t1, a14_11_till) (active until a14_12_stop), window 1..
;   #7 t2 (line 96, branch p1.body > p3.1): [a14_9_t1, a14_13_t2), window 20..20, claims base.steer+base.throttle
;   #8 t3 (line 102, branch p1.body > p3.1): [a14_13_t2, a14_14_t3), window 1..20, claims base.steer+base.throttle
;   #9 t6 (line 118, branch p1.body): [a14_10_race_end, a14_15_t6), window 5..5, claims base.steer+base.throttle
;   the task ends at tick a14_15_t6
(define-fun alt_14 () Bool
 (and (<= 0 a14_1_round)
     (>= a14_2_t1 (+ a14_1_round 5))
     (<= a14_2_t1 (+ a14_1_round 5))
     (>= a14_4_till (+ a14_2_t1 1))
     (<= a14_5_stop a14_4_till)
     (<= a14_5_stop a14_3_race_end)
     (or (= a14_5_stop a14_4_till) (= a14_5_stop a14_3_race_end))
     (>= a14_6_t2 (+ a14_2_t1 20))
     (<= a14_6_t2 (+ a14_2_t1 20))
     (>= a14_7_t3 (+ a14_6_t2 1))
     (<= a14_7_t3 (+ a14_6_t2 20))
     (= a14_3_race_end a14_7_t3)
     (> a14_4_till a14_3_race_end)
     (>= a14_8_after_rounds a14_3_race_end)
     (>= a14_9_t1 (+ a14_8_after_rounds 5))
     (<= a14_9_t1 (+ a14_8_after_rounds 5))
     (>= a14_11_till (+ a14_9_t1 1))
     (<= a14_12_stop a14_11_till)
     (<= a14_12_stop a14_10_race_end)
     (or (= a14_12_stop a14_11_till) (= a14_12_stop a14_10_race_end))
     (>= a14_13_t2 (+ a14_9_t1 20))
     (<= a14_13_t2 (+ a14_9_t1 20))
     (>= a14_14_t3 (+ a14_13_t2 1))
     (<= a14_14_t3 (+ a14_13_t2 20))
     (= a14_10_race_end a14_14_t3)
     (> a14_11_till a14_10_race_end)
     (>= a14_15_t6 (+ a14_10_race_end 5))
     (<= a14_15_t6 (+ a14_10_race_end 5))))

; alternative 15 of 19 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a15_1_iteration, a15_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 161, branch p1.body > p2.0): [a15_2_t1, a15_4_till), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a15_2_t1, a15_5_t2) (active until a15_6_stop), window 20..20, claims base.steer+base.throttle
;   #4 t3 (line 102, branch p1.body > p2.1): [a15_5_t2, a15_7_t3) (active until a15_8_stop), window 1..20, claims base.steer+base.throttle
;   #5 t4 (line 107, branch p1.body): [a15_3_race_end, a15_9_t4), window 10..10, claims base.steer+base.throttle
;   #6 t5 (line 112, branch p1.body): [a15_9_t4, a15_10_t5), window 5..5, claims base.steer+base.throttle
(define-fun alt_15 () Bool
 (and (<= 0 a15_1_iteration)
     (>= a15_2_t1 (+ a15_1_iteration 5))
     (<= a15_2_t1 (+ a15_1_iteration 5))
     (>= a15_4_till (+ a15_2_t1 1))
     (>= a15_5_t2 (+ a15_2_t1 20))
     (<= a15_5_t2 (+ a15_2_t1 20))
     (<= a15_6_stop a15_5_t2)
     (<= a15_6_stop a15_3_race_end)
     (or (= a15_6_stop a15_5_t2) (= a15_6_stop a15_3_race_end))
     (>= a15_7_t3 (+ a15_5_t2 1))
     (<= a15_7_t3 (+ a15_5_t2 20))
     (<= a15_8_stop a15_7_t3)
     (<= a15_8_stop a15_3_race_end)
     (or (= a15_8_stop a15_7_t3) (= a15_8_stop a15_3_race_end))
     (= a15_3_race_end a15_4_till)
     (>= a15_7_t3 a15_3_race_end)
     (>= a15_9_t4 (+ a15_3_race_end 10))
     (<= a15_9_t4 (+ a15_3_race_end 10))
     (>= a15_10_t5 (+ a15_9_t4 5))
     (<= a15_10_t5 (+ a15_9_t4 5))))

; alternative 16 of 19
;   #1 t1 (line 91, branch p1.body): [a16_1_iteration, a16_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 161, branch p1.body > p2.0): [a16_2_t1, a16_4_till) (active until a16_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a16_2_t1, a16_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 t3 (line 102, branch p1.body > p2.1): [a16_6_t2, a16_7_t3), window 20..20, claims base.steer+base.throttle
(define-fun alt_16 () Bool
 (and (<= 0 a16_1_iteration)
     (>= a16_2_t1 (+ a16_1_iteration 5))
     (<= a16_2_t1 (+ a16_1_iteration 5))
     (>= a16_4_till (+ a16_2_t1 1))
     (<= a16_5_stop a16_4_till)
     (<= a16_5_stop a16_3_race_end)
     (or (= a16_5_stop a16_4_till) (= a16_5_stop a16_3_race_end))
     (>= a16_6_t2 (+ a16_2_t1 20))
     (<= a16_6_t2 (+ a16_2_t1 20))
     (>= a16_7_t3 (+ a16_6_t2 20))
     (<= a16_7_t3 (+ a16_6_t2 20))
     (= a16_3_race_end a16_7_t3)
     (> a16_4_till a16_3_race_end)))

; alternative 17 of 19 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a17_1_iteration, a17_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 161, branch p1.body > p2.0): [a17_2_t1, a17_4_till), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a17_2_t1, a17_5_t2) (active until a17_6_stop), window 20..20, claims base.steer+base.throttle
;   #4 t3 (line 102, branch p1.body > p2.1): [a17_5_t2, a17_7_t3) (active until a17_8_stop), window 20..20, claims base.steer+base.throttle
;   #5 t4 (line 107, branch p1.body): [a17_3_race_end, a17_9_t4), window 10..10, claims base.steer+base.throttle
;   #6 t5 (line 112, branch p1.body): [a17_9_t4, a17_10_t5), window 5..5, claims base.steer+base.throttle
(define-fun alt_17 () Bool
 (and (<= 0 a17_1_iteration)
     (>= a17_2_t1 (+ a17_1_iteration 5))
     (<= a17_2_t1 (+ a17_1_iteration 5))
     (>= a17_4_till (+ a17_2_t1 1))
     (>= a17_5_t2 (+ a17_2_t1 20))
     (<= a17_5_t2 (+ a17_2_t1 20))
     (<= a17_6_stop a17_5_t2)
     (<= a17_6_stop a17_3_race_end)
     (or (= a17_6_stop a17_5_t2) (= a17_6_stop a17_3_race_end))
     (>= a17_7_t3 (+ a17_5_t2 20))
     (<= a17_7_t3 (+ a17_5_t2 20))
     (<= a17_8_stop a17_7_t3)
     (<= a17_8_stop a17_3_race_end)
     (or (= a17_8_stop a17_7_t3) (= a17_8_stop a17_3_race_end))
     (= a17_3_race_end a17_4_till)
     (>= a17_7_t3 a17_3_race_end)
     (>= a17_9_t4 (+ a17_3_race_end 10))
     (<= a17_9_t4 (+ a17_3_race_end 10))
     (>= a17_10_t5 (+ a17_9_t4 5))
     (<= a17_10_t5 (+ a17_9_t4 5))))

; alternative 18 of 19 (it depends on data the checker does not track)
;   #1 t1 (line 91, branch p1.body): [a18_1_iteration, a18_2_t1), window 5..5, claims base.steer+base.throttle
;   #2 till (line 161, branch p1.body > p2.0): [a18_2_t1, a18_4_till) (active until a18_5_stop), window 1..
;   #3 t2 (line 96, branch p1.body > p2.1): [a18_2_t1, a18_6_t2), window 20..20, claims base.steer+base.throttle
;   #4 t3 (line 102, branch p1.body > p2.1): [a18_6_t2, a18_7_t3), window 1..20, claims base.steer+base.throttle
(define-fun alt_18 () Bool
 (and (<= 0 a18_1_iteration)
     (>= a18_2_t1 (+ a18_1_iteration 5))
     (<= a18_2_t1 (+ a18_1_iteration 5))
     (>= a18_4_till (+ a18_2_t1 1))
     (<= a18_5_stop a18_4_till)
     (<= a18_5_stop a18_3_race_end)
     (or (= a18_5_stop a18_4_till) (= a18_5_stop a18_3_race_end))
     (>= a18_6_t2 (+ a18_2_t1 20))
     (<= a18_6_t2 (+ a18_2_t1 20))
     (>= a18_7_t3 (+ a18_6_t2 1))
     (<= a18_7_t3 (+ a18_6_t2 20))
     (= a18_3_race_end a18_7_t3)
     (> a18_4_till a18_3_race_end)))

; the waits of alternative 0 that an event or a message may always end (they cannot block): #2, #4
(define-fun alt_0_waits_end () Bool
 false)

; the waits of alternative 1 that an event or a message may always end (they cannot block): #2, #4
(define-fun alt_1_waits_end () Bool
 false)

; the waits of alternative 2 that an event or a message may always end (they cannot block): #2, #4
(define-fun alt_2_waits_end () Bool
 false)

; the waits of alternative 3 that an event or a message may always end (they cannot block): #2,
;    #4, #8, #10
(define-fun alt_3_waits_end () Bool
 false)

; the waits of alternative 4 that an event or a message may always end (they cannot block): #2,
;    #4, #6, #8
(define-fun alt_4_waits_end () Bool
 false)

; the waits of alternative 5 that an event or a message may always end (they cannot block): #2,
;    #4, #8, #10
(define-fun alt_5_waits_end () Bool
 false)

; the waits of alternative 6 that an event or a message may always end (they cannot block): #2,
;    #4, #6, #8
(define-fun alt_6_waits_end () Bool
 false)

; the waits of alternative 7 that an event or a message may always end (they cannot block): #2,
;    #4, #8, #10
(define-fun alt_7_waits_end () Bool
 false)

; the waits of alternative 8 that an event or a message may always end (they cannot block): #2,
;    #4, #6, #8
(define-fun alt_8_waits_end () Bool
 false)

; the waits of alternative 9 that an event or a message may always end (they cannot block): #2,
;    #4, #8, #10
(define-fun alt_9_waits_end () Bool
 false)

; the waits of alternative 10 that an event or a message may always end (they cannot block): #2,
;    #4, #6, #8
(define-fun alt_10_waits_end () Bool
 false)

; the waits of alternative 11 that an event or a message may always end (they cannot block): #2,
;    #4, #8, #10
(define-fun alt_11_waits_end () Bool
 false)

; the waits of alternative 12 that an event or a message may always end (they cannot block): #2,
;    #4, #6, #8
(define-fun alt_12_waits_end () Bool
 false)

; the waits of alternative 13 that an event or a message may always end (they cannot block): #2,
;    #4, #8, #10
(define-fun alt_13_waits_end () Bool
 false)

; the waits of alternative 14 that an event or a message may always end (they cannot block): #2,
;    #4, #6, #8
(define-fun alt_14_waits_end () Bool
 false)

; the waits of alternative 15 that an event or a message may always end (they cannot block): #2,
;    #4
(define-fun alt_15_waits_end () Bool
 false)

; the waits of alternative 16 that an event or a message may always end (they cannot block): #2,
;    #4
(define-fun alt_16_waits_end () Bool
 false)

; the waits of alternative 17 that an event or a message may always end (they cannot block): #2,
;    #4
(define-fun alt_17_waits_end () Bool
 false)

; the waits of alternative 18 that an event or a message may always end (they cannot block): #2,
;    #4
(define-fun alt_18_waits_end () Bool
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
    (and alt_18 alt_18_waits_end)))
(assert violation)
(check-sat)
