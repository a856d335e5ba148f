; center_on_door: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; frob-obligation-1: property 'no timelock' (timelock) of center_on_door (tdl_deliver_mail.py:179)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_10_stop () Int)
(declare-fun a0_11_look_for_door () Int)
(declare-fun a0_12_stop () Int)
(declare-fun a0_1_race_end () Int)
(declare-fun a0_2_time_limit_30_ () Int)
(declare-fun a0_3_look_for_door () Int)
(declare-fun a0_4_stop () Int)
(declare-fun a0_5_turn_to () Int)
(declare-fun a0_6_stop () Int)
(declare-fun a0_7_move () Int)
(declare-fun a0_8_stop () Int)
(declare-fun a0_9_turn_to () Int)
(declare-fun a10_10_stop () Int)
(declare-fun a10_11_round () Int)
(declare-fun a10_12_look_for_door () Int)
(declare-fun a10_13_stop () Int)
(declare-fun a10_14_turn_to () Int)
(declare-fun a10_15_stop () Int)
(declare-fun a10_16_move () Int)
(declare-fun a10_17_stop () Int)
(declare-fun a10_18_turn_to () Int)
(declare-fun a10_19_stop () Int)
(declare-fun a10_1_race_end () Int)
(declare-fun a10_20_after_rounds () Int)
(declare-fun a10_21_look_for_door () Int)
(declare-fun a10_22_stop () Int)
(declare-fun a10_2_time_limit_30_ () Int)
(declare-fun a10_3_look_for_door () Int)
(declare-fun a10_4_stop () Int)
(declare-fun a10_5_turn_to () Int)
(declare-fun a10_6_stop () Int)
(declare-fun a10_7_move () Int)
(declare-fun a10_8_stop () Int)
(declare-fun a10_9_turn_to () Int)
(declare-fun a11_10_turn_to () Int)
(declare-fun a11_11_move () Int)
(declare-fun a11_12_turn_to () Int)
(declare-fun a11_13_after_rounds () Int)
(declare-fun a11_14_look_for_door () Int)
(declare-fun a11_1_race_end () Int)
(declare-fun a11_2_time_limit_30_ () Int)
(declare-fun a11_3_stop () Int)
(declare-fun a11_4_look_for_door () Int)
(declare-fun a11_5_turn_to () Int)
(declare-fun a11_6_move () Int)
(declare-fun a11_7_turn_to () Int)
(declare-fun a11_8_round () Int)
(declare-fun a11_9_look_for_door () Int)
(declare-fun a12_10_stop () Int)
(declare-fun a12_11_round () Int)
(declare-fun a12_12_look_for_door () Int)
(declare-fun a12_13_stop () Int)
(declare-fun a12_14_turn_to () Int)
(declare-fun a12_15_stop () Int)
(declare-fun a12_16_move () Int)
(declare-fun a12_17_stop () Int)
(declare-fun a12_18_turn_to () Int)
(declare-fun a12_19_stop () Int)
(declare-fun a12_1_race_end () Int)
(declare-fun a12_20_after_rounds () Int)
(declare-fun a12_21_look_for_door () Int)
(declare-fun a12_22_stop () Int)
(declare-fun a12_2_time_limit_30_ () Int)
(declare-fun a12_3_look_for_door () Int)
(declare-fun a12_4_stop () Int)
(declare-fun a12_5_turn_to () Int)
(declare-fun a12_6_stop () Int)
(declare-fun a12_7_move () Int)
(declare-fun a12_8_stop () Int)
(declare-fun a12_9_turn_to () Int)
(declare-fun a13_10_turn_to () Int)
(declare-fun a13_11_move () Int)
(declare-fun a13_12_turn_to () Int)
(declare-fun a13_13_after_rounds () Int)
(declare-fun a13_14_look_for_door () Int)
(declare-fun a13_1_race_end () Int)
(declare-fun a13_2_time_limit_30_ () Int)
(declare-fun a13_3_stop () Int)
(declare-fun a13_4_look_for_door () Int)
(declare-fun a13_5_turn_to () Int)
(declare-fun a13_6_move () Int)
(declare-fun a13_7_turn_to () Int)
(declare-fun a13_8_round () Int)
(declare-fun a13_9_look_for_door () Int)
(declare-fun a14_10_stop () Int)
(declare-fun a14_11_iteration () Int)
(declare-fun a14_12_look_for_door () Int)
(declare-fun a14_13_stop () Int)
(declare-fun a14_14_turn_to () Int)
(declare-fun a14_15_stop () Int)
(declare-fun a14_16_move () Int)
(declare-fun a14_17_stop () Int)
(declare-fun a14_18_turn_to () Int)
(declare-fun a14_19_stop () Int)
(declare-fun a14_1_race_end () Int)
(declare-fun a14_2_time_limit_30_ () Int)
(declare-fun a14_3_look_for_door () Int)
(declare-fun a14_4_stop () Int)
(declare-fun a14_5_turn_to () Int)
(declare-fun a14_6_stop () Int)
(declare-fun a14_7_move () Int)
(declare-fun a14_8_stop () Int)
(declare-fun a14_9_turn_to () Int)
(declare-fun a15_10_stop () Int)
(declare-fun a15_11_iteration () Int)
(declare-fun a15_12_look_for_door () Int)
(declare-fun a15_13_stop () Int)
(declare-fun a15_14_turn_to () Int)
(declare-fun a15_15_stop () Int)
(declare-fun a15_16_move () Int)
(declare-fun a15_17_stop () Int)
(declare-fun a15_18_turn_to () Int)
(declare-fun a15_19_stop () Int)
(declare-fun a15_1_race_end () Int)
(declare-fun a15_2_time_limit_30_ () Int)
(declare-fun a15_3_look_for_door () Int)
(declare-fun a15_4_stop () Int)
(declare-fun a15_5_turn_to () Int)
(declare-fun a15_6_stop () Int)
(declare-fun a15_7_move () Int)
(declare-fun a15_8_stop () Int)
(declare-fun a15_9_turn_to () Int)
(declare-fun a16_1_race_end () Int)
(declare-fun a16_2_time_limit_30_ () Int)
(declare-fun a16_3_look_for_door () Int)
(declare-fun a16_4_stop () Int)
(declare-fun a17_1_race_end () Int)
(declare-fun a17_2_time_limit_30_ () Int)
(declare-fun a17_3_stop () Int)
(declare-fun a17_4_look_for_door () Int)
(declare-fun a1_1_race_end () Int)
(declare-fun a1_2_time_limit_30_ () Int)
(declare-fun a1_3_stop () Int)
(declare-fun a1_4_look_for_door () Int)
(declare-fun a1_5_turn_to () Int)
(declare-fun a1_6_move () Int)
(declare-fun a1_7_turn_to () Int)
(declare-fun a1_8_look_for_door () Int)
(declare-fun a2_10_stop () Int)
(declare-fun a2_11_round () Int)
(declare-fun a2_12_look_for_door () Int)
(declare-fun a2_13_stop () Int)
(declare-fun a2_14_turn_to () Int)
(declare-fun a2_15_stop () Int)
(declare-fun a2_16_move () Int)
(declare-fun a2_17_stop () Int)
(declare-fun a2_18_turn_to () Int)
(declare-fun a2_19_stop () Int)
(declare-fun a2_1_race_end () Int)
(declare-fun a2_20_after_rounds () Int)
(declare-fun a2_21_look_for_door () Int)
(declare-fun a2_22_stop () Int)
(declare-fun a2_2_time_limit_30_ () Int)
(declare-fun a2_3_look_for_door () Int)
(declare-fun a2_4_stop () Int)
(declare-fun a2_5_turn_to () Int)
(declare-fun a2_6_stop () Int)
(declare-fun a2_7_move () Int)
(declare-fun a2_8_stop () Int)
(declare-fun a2_9_turn_to () Int)
(declare-fun a3_10_turn_to () Int)
(declare-fun a3_11_move () Int)
(declare-fun a3_12_turn_to () Int)
(declare-fun a3_13_after_rounds () Int)
(declare-fun a3_14_look_for_door () Int)
(declare-fun a3_1_race_end () Int)
(declare-fun a3_2_time_limit_30_ () Int)
(declare-fun a3_3_stop () Int)
(declare-fun a3_4_look_for_door () Int)
(declare-fun a3_5_turn_to () Int)
(declare-fun a3_6_move () Int)
(declare-fun a3_7_turn_to () Int)
(declare-fun a3_8_round () Int)
(declare-fun a3_9_look_for_door () Int)
(declare-fun a4_10_stop () Int)
(declare-fun a4_11_round () Int)
(declare-fun a4_12_look_for_door () Int)
(declare-fun a4_13_stop () Int)
(declare-fun a4_14_turn_to () Int)
(declare-fun a4_15_stop () Int)
(declare-fun a4_16_move () Int)
(declare-fun a4_17_stop () Int)
(declare-fun a4_18_turn_to () Int)
(declare-fun a4_19_stop () Int)
(declare-fun a4_1_race_end () Int)
(declare-fun a4_20_after_rounds () Int)
(declare-fun a4_21_look_for_door () Int)
(declare-fun a4_22_stop () Int)
(declare-fun a4_2_time_limit_30_ () Int)
(declare-fun a4_3_look_for_door () Int)
(declare-fun a4_4_stop () Int)
(declare-fun a4_5_turn_to () Int)
(declare-fun a4_6_stop () Int)
(declare-fun a4_7_move () Int)
(declare-fun a4_8_stop () Int)
(declare-fun a4_9_turn_to () Int)
(declare-fun a5_10_turn_to () Int)
(declare-fun a5_11_move () Int)
(declare-fun a5_12_turn_to () Int)
(declare-fun a5_13_after_rounds () Int)
(declare-fun a5_14_look_for_door () Int)
(declare-fun a5_1_race_end () Int)
(declare-fun a5_2_time_limit_30_ () Int)
(declare-fun a5_3_stop () Int)
(declare-fun a5_4_look_for_door () Int)
(declare-fun a5_5_turn_to () Int)
(declare-fun a5_6_move () Int)
(declare-fun a5_7_turn_to () Int)
(declare-fun a5_8_round () Int)
(declare-fun a5_9_look_for_door () Int)
(declare-fun a6_10_stop () Int)
(declare-fun a6_11_iteration () Int)
(declare-fun a6_12_look_for_door () Int)
(declare-fun a6_13_stop () Int)
(declare-fun a6_14_turn_to () Int)
(declare-fun a6_15_stop () Int)
(declare-fun a6_16_move () Int)
(declare-fun a6_17_stop () Int)
(declare-fun a6_18_turn_to () Int)
(declare-fun a6_19_stop () Int)
(declare-fun a6_1_race_end () Int)
(declare-fun a6_2_time_limit_30_ () Int)
(declare-fun a6_3_look_for_door () Int)
(declare-fun a6_4_stop () Int)
(declare-fun a6_5_turn_to () Int)
(declare-fun a6_6_stop () Int)
(declare-fun a6_7_move () Int)
(declare-fun a6_8_stop () Int)
(declare-fun a6_9_turn_to () Int)
(declare-fun a7_10_stop () Int)
(declare-fun a7_11_iteration () Int)
(declare-fun a7_12_look_for_door () Int)
(declare-fun a7_13_stop () Int)
(declare-fun a7_14_turn_to () Int)
(declare-fun a7_15_stop () Int)
(declare-fun a7_16_move () Int)
(declare-fun a7_17_stop () Int)
(declare-fun a7_18_turn_to () Int)
(declare-fun a7_19_stop () Int)
(declare-fun a7_1_race_end () Int)
(declare-fun a7_2_time_limit_30_ () Int)
(declare-fun a7_3_look_for_door () Int)
(declare-fun a7_4_stop () Int)
(declare-fun a7_5_turn_to () Int)
(declare-fun a7_6_stop () Int)
(declare-fun a7_7_move () Int)
(declare-fun a7_8_stop () Int)
(declare-fun a7_9_turn_to () Int)
(declare-fun a8_10_stop () Int)
(declare-fun a8_11_look_for_door () Int)
(declare-fun a8_12_stop () Int)
(declare-fun a8_1_race_end () Int)
(declare-fun a8_2_time_limit_30_ () Int)
(declare-fun a8_3_look_for_door () Int)
(declare-fun a8_4_stop () Int)
(declare-fun a8_5_turn_to () Int)
(declare-fun a8_6_stop () Int)
(declare-fun a8_7_move () Int)
(declare-fun a8_8_stop () Int)
(declare-fun a8_9_turn_to () Int)
(declare-fun a9_1_race_end () Int)
(declare-fun a9_2_time_limit_30_ () Int)
(declare-fun a9_3_stop () Int)
(declare-fun a9_4_look_for_door () Int)
(declare-fun a9_5_turn_to () Int)
(declare-fun a9_6_move () Int)
(declare-fun a9_7_turn_to () Int)
(declare-fun a9_8_look_for_door () Int)

; alternative 0 of 18 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a0_2_time_limit_30_), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a0_3_look_for_door) (active until a0_4_stop), window 1..
;   #3 turn_to (line 120, branch p1.body > p2.1): [a0_3_look_for_door, a0_5_turn_to) (active until a0_6_stop), window 1.., claims base.steer+base.throttle
;   #4 move (line 121, branch p1.body > p2.1): [a0_5_turn_to, a0_7_move) (active until a0_8_stop), window 1.., claims base.steer+base.throttle
;   #5 turn_to (line 122, branch p1.body > p2.1): [a0_7_move, a0_9_turn_to) (active until a0_10_stop), window 1.., claims base.steer+base.throttle
;   #6 look_for_door (line 107, branch p1.body > p2.1): [a0_9_turn_to, a0_11_look_for_door) (active until a0_12_stop), window 1..
;   the task ends at tick a0_1_race_end
(define-fun alt_0 () Bool
 (and (>= a0_2_time_limit_30_ (+ 0 3000))
     (<= a0_2_time_limit_30_ (+ 0 3000))
     (>= a0_3_look_for_door (+ 0 1))
     (<= a0_4_stop a0_3_look_for_door)
     (<= a0_4_stop a0_1_race_end)
     (or (= a0_4_stop a0_3_look_for_door) (= a0_4_stop a0_1_race_end))
     (>= a0_5_turn_to (+ a0_3_look_for_door 1))
     (<= a0_6_stop a0_5_turn_to)
     (<= a0_6_stop a0_1_race_end)
     (or (= a0_6_stop a0_5_turn_to) (= a0_6_stop a0_1_race_end))
     (>= a0_7_move (+ a0_5_turn_to 1))
     (<= a0_8_stop a0_7_move)
     (<= a0_8_stop a0_1_race_end)
     (or (= a0_8_stop a0_7_move) (= a0_8_stop a0_1_race_end))
     (>= a0_9_turn_to (+ a0_7_move 1))
     (<= a0_10_stop a0_9_turn_to)
     (<= a0_10_stop a0_1_race_end)
     (or (= a0_10_stop a0_9_turn_to) (= a0_10_stop a0_1_race_end))
     (>= a0_11_look_for_door (+ a0_9_turn_to 1))
     (<= a0_12_stop a0_11_look_for_door)
     (<= a0_12_stop a0_1_race_end)
     (or (= a0_12_stop a0_11_look_for_door) (= a0_12_stop a0_1_race_end))
     (= a0_1_race_end a0_2_time_limit_30_)
     (>= a0_11_look_for_door a0_1_race_end)))

; alternative 1 of 18 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a1_2_time_limit_30_) (active until a1_3_stop), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a1_4_look_for_door), window 1..
;   #3 turn_to (line 120, branch p1.body > p2.1): [a1_4_look_for_door, a1_5_turn_to), window 1.., claims base.steer+base.throttle
;   #4 move (line 121, branch p1.body > p2.1): [a1_5_turn_to, a1_6_move), window 1.., claims base.steer+base.throttle
;   #5 turn_to (line 122, branch p1.body > p2.1): [a1_6_move, a1_7_turn_to), window 1.., claims base.steer+base.throttle
;   #6 look_for_door (line 107, branch p1.body > p2.1): [a1_7_turn_to, a1_8_look_for_door), window 1..
;   the task ends at tick a1_1_race_end
(define-fun alt_1 () Bool
 (and (>= a1_2_time_limit_30_ (+ 0 3000))
     (<= a1_2_time_limit_30_ (+ 0 3000))
     (<= a1_3_stop a1_2_time_limit_30_)
     (<= a1_3_stop a1_1_race_end)
     (or (= a1_3_stop a1_2_time_limit_30_) (= a1_3_stop a1_1_race_end))
     (>= a1_4_look_for_door (+ 0 1))
     (>= a1_5_turn_to (+ a1_4_look_for_door 1))
     (>= a1_6_move (+ a1_5_turn_to 1))
     (>= a1_7_turn_to (+ a1_6_move 1))
     (>= a1_8_look_for_door (+ a1_7_turn_to 1))
     (= a1_1_race_end a1_8_look_for_door)
     (> a1_2_time_limit_30_ a1_1_race_end)))

; alternative 2 of 18 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a2_2_time_limit_30_), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a2_3_look_for_door) (active until a2_4_stop), window 1..
;   #3 turn_to (line 120, branch p1.body > p2.1): [a2_3_look_for_door, a2_5_turn_to) (active until a2_6_stop), window 1.., claims base.steer+base.throttle
;   #4 move (line 121, branch p1.body > p2.1): [a2_5_turn_to, a2_7_move) (active until a2_8_stop), window 1.., claims base.steer+base.throttle
;   #5 turn_to (line 122, branch p1.body > p2.1): [a2_7_move, a2_9_turn_to) (active until a2_10_stop), window 1.., claims base.steer+base.throttle
;   #6 look_for_door (line 107, branch p1.body > p2.1): [a2_11_round, a2_12_look_for_door) (active until a2_13_stop), window 1..
;   #7 turn_to (line 120, branch p1.body > p2.1): [a2_12_look_for_door, a2_14_turn_to) (active until a2_15_stop), window 1.., claims base.steer+base.throttle
;   #8 move (line 121, branch p1.body > p2.1): [a2_14_turn_to, a2_16_move) (active until a2_17_stop), window 1.., claims base.steer+base.throttle
;   #9 turn_to (line 122, branch p1.body > p2.1): [a2_16_move, a2_18_turn_to) (active until a2_19_stop), window 1.., claims base.steer+base.throttle
;   #10 look_for_door (line 107, branch p1.body > p2.1): [a2_20_after_rounds, a2_21_look_for_door) (active until a2_22_stop), window 1..
;   the task ends at tick a2_1_race_end
(define-fun alt_2 () Bool
 (and (>= a2_2_time_limit_30_ (+ 0 3000))
     (<= a2_2_time_limit_30_ (+ 0 3000))
     (>= a2_3_look_for_door (+ 0 1))
     (<= a2_4_stop a2_3_look_for_door)
     (<= a2_4_stop a2_1_race_end)
     (or (= a2_4_stop a2_3_look_for_door) (= a2_4_stop a2_1_race_end))
     (>= a2_5_turn_to (+ a2_3_look_for_door 1))
     (<= a2_6_stop a2_5_turn_to)
     (<= a2_6_stop a2_1_race_end)
     (or (= a2_6_stop a2_5_turn_to) (= a2_6_stop a2_1_race_end))
     (>= a2_7_move (+ a2_5_turn_to 1))
     (<= a2_8_stop a2_7_move)
     (<= a2_8_stop a2_1_race_end)
     (or (= a2_8_stop a2_7_move) (= a2_8_stop a2_1_race_end))
     (>= a2_9_turn_to (+ a2_7_move 1))
     (<= a2_10_stop a2_9_turn_to)
     (<= a2_10_stop a2_1_race_end)
     (or (= a2_10_stop a2_9_turn_to) (= a2_10_stop a2_1_race_end))
     (>= a2_11_round a2_9_turn_to)
     (>= a2_12_look_for_door (+ a2_11_round 1))
     (<= a2_13_stop a2_12_look_for_door)
     (<= a2_13_stop a2_1_race_end)
     (or (= a2_13_stop a2_12_look_for_door) (= a2_13_stop a2_1_race_end))
     (>= a2_14_turn_to (+ a2_12_look_for_door 1))
     (<= a2_15_stop a2_14_turn_to)
     (<= a2_15_stop a2_1_race_end)
     (or (= a2_15_stop a2_14_turn_to) (= a2_15_stop a2_1_race_end))
     (>= a2_16_move (+ a2_14_turn_to 1))
     (<= a2_17_stop a2_16_move)
     (<= a2_17_stop a2_1_race_end)
     (or (= a2_17_stop a2_16_move) (= a2_17_stop a2_1_race_end))
     (>= a2_18_turn_to (+ a2_16_move 1))
     (<= a2_19_stop a2_18_turn_to)
     (<= a2_19_stop a2_1_race_end)
     (or (= a2_19_stop a2_18_turn_to) (= a2_19_stop a2_1_race_end))
     (>= a2_20_after_rounds a2_18_turn_to)
     (>= a2_21_look_for_door (+ a2_20_after_rounds 1))
     (<= a2_22_stop a2_21_look_for_door)
     (<= a2_22_stop a2_1_race_end)
     (or (= a2_22_stop a2_21_look_for_door) (= a2_22_stop a2_1_race_end))
     (= a2_1_race_end a2_2_time_limit_30_)
     (>= a2_21_look_for_door a2_1_race_end)))

; alternative 3 of 18 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a3_2_time_limit_30_) (active until a3_3_stop), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a3_4_look_for_door), window 1..
;   #3 turn_to (line 120, branch p1.body > p2.1): [a3_4_look_for_door, a3_5_turn_to), window 1.., claims base.steer+base.throttle
;   #4 move (line 121, branch p1.body > p2.1): [a3_5_turn_to, a3_6_move), window 1.., claims base.steer+base.throttle
;   #5 turn_to (line 122, branch p1.body > p2.1): [a3_6_move, a3_7_turn_to), window 1.., claims base.steer+base.throttle
;   #6 look_for_door (line 107, branch p1.body > p2.1): [a3_8_round, a3_9_look_for_door), window 1..
;   #7 turn_to (line 120, branch p1.body > p2.1): [a3_9_look_for_door, a3_10_turn_to), window 1.., claims base.steer+base.throttle
;   #8 move (line 121, branch p1.body > p2.1): [a3_10_turn_to, a3_11_move), window 1.., claims base.steer+base.throttle
;   #9 turn_to (line 122, branch p1.body > p2.1): [a3_11_move, a3_12_turn_to), window 1.., claims base.steer+base.throttle
;   #10 look_for_door (line 107, branch p1.body > p2.1): [a3_13_after_rounds, a3_14_look_for_door), window 1..
;   the task ends at tick a3_1_race_end
(define-fun alt_3 () Bool
 (and (>= a3_2_time_limit_30_ (+ 0 3000))
     (<= a3_2_time_limit_30_ (+ 0 3000))
     (<= a3_3_stop a3_2_time_limit_30_)
     (<= a3_3_stop a3_1_race_end)
     (or (= a3_3_stop a3_2_time_limit_30_) (= a3_3_stop a3_1_race_end))
     (>= a3_4_look_for_door (+ 0 1))
     (>= a3_5_turn_to (+ a3_4_look_for_door 1))
     (>= a3_6_move (+ a3_5_turn_to 1))
     (>= a3_7_turn_to (+ a3_6_move 1))
     (>= a3_8_round a3_7_turn_to)
     (>= a3_9_look_for_door (+ a3_8_round 1))
     (>= a3_10_turn_to (+ a3_9_look_for_door 1))
     (>= a3_11_move (+ a3_10_turn_to 1))
     (>= a3_12_turn_to (+ a3_11_move 1))
     (>= a3_13_after_rounds a3_12_turn_to)
     (>= a3_14_look_for_door (+ a3_13_after_rounds 1))
     (= a3_1_race_end a3_14_look_for_door)
     (> a3_2_time_limit_30_ a3_1_race_end)))

; alternative 4 of 18 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a4_2_time_limit_30_), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a4_3_look_for_door) (active until a4_4_stop), window 1..
;   #3 turn_to (line 120, branch p1.body > p2.1): [a4_3_look_for_door, a4_5_turn_to) (active until a4_6_stop), window 1.., claims base.steer+base.throttle
;   #4 move (line 121, branch p1.body > p2.1): [a4_5_turn_to, a4_7_move) (active until a4_8_stop), window 1.., claims base.steer+base.throttle
;   #5 turn_to (line 122, branch p1.body > p2.1): [a4_7_move, a4_9_turn_to) (active until a4_10_stop), window 1.., claims base.steer+base.throttle
;   #6 look_for_door (line 107, branch p1.body > p2.1): [a4_11_round, a4_12_look_for_door) (active until a4_13_stop), window 1..
;   #7 turn_to (line 120, branch p1.body > p2.1): [a4_12_look_for_door, a4_14_turn_to) (active until a4_15_stop), window 1.., claims base.steer+base.throttle
;   #8 move (line 121, branch p1.body > p2.1): [a4_14_turn_to, a4_16_move) (active until a4_17_stop), window 1.., claims base.steer+base.throttle
;   #9 turn_to (line 122, branch p1.body > p2.1): [a4_16_move, a4_18_turn_to) (active until a4_19_stop), window 1.., claims base.steer+base.throttle
;   #10 look_for_door (line 107, branch p1.body > p2.1): [a4_20_after_rounds, a4_21_look_for_door) (active until a4_22_stop), window 1..
;   the task ends at tick a4_1_race_end
(define-fun alt_4 () Bool
 (and (>= a4_2_time_limit_30_ (+ 0 3000))
     (<= a4_2_time_limit_30_ (+ 0 3000))
     (>= a4_3_look_for_door (+ 0 1))
     (<= a4_4_stop a4_3_look_for_door)
     (<= a4_4_stop a4_1_race_end)
     (or (= a4_4_stop a4_3_look_for_door) (= a4_4_stop a4_1_race_end))
     (>= a4_5_turn_to (+ a4_3_look_for_door 1))
     (<= a4_6_stop a4_5_turn_to)
     (<= a4_6_stop a4_1_race_end)
     (or (= a4_6_stop a4_5_turn_to) (= a4_6_stop a4_1_race_end))
     (>= a4_7_move (+ a4_5_turn_to 1))
     (<= a4_8_stop a4_7_move)
     (<= a4_8_stop a4_1_race_end)
     (or (= a4_8_stop a4_7_move) (= a4_8_stop a4_1_race_end))
     (>= a4_9_turn_to (+ a4_7_move 1))
     (<= a4_10_stop a4_9_turn_to)
     (<= a4_10_stop a4_1_race_end)
     (or (= a4_10_stop a4_9_turn_to) (= a4_10_stop a4_1_race_end))
     (>= a4_11_round a4_9_turn_to)
     (>= a4_12_look_for_door (+ a4_11_round 1))
     (<= a4_13_stop a4_12_look_for_door)
     (<= a4_13_stop a4_1_race_end)
     (or (= a4_13_stop a4_12_look_for_door) (= a4_13_stop a4_1_race_end))
     (>= a4_14_turn_to (+ a4_12_look_for_door 1))
     (<= a4_15_stop a4_14_turn_to)
     (<= a4_15_stop a4_1_race_end)
     (or (= a4_15_stop a4_14_turn_to) (= a4_15_stop a4_1_race_end))
     (>= a4_16_move (+ a4_14_turn_to 1))
     (<= a4_17_stop a4_16_move)
     (<= a4_17_stop a4_1_race_end)
     (or (= a4_17_stop a4_16_move) (= a4_17_stop a4_1_race_end))
     (>= a4_18_turn_to (+ a4_16_move 1))
     (<= a4_19_stop a4_18_turn_to)
     (<= a4_19_stop a4_1_race_end)
     (or (= a4_19_stop a4_18_turn_to) (= a4_19_stop a4_1_race_end))
     (>= a4_20_after_rounds a4_18_turn_to)
     (>= a4_21_look_for_door (+ a4_20_after_rounds 1))
     (<= a4_22_stop a4_21_look_for_door)
     (<= a4_22_stop a4_1_race_end)
     (or (= a4_22_stop a4_21_look_for_door) (= a4_22_stop a4_1_race_end))
     (= a4_1_race_end a4_2_time_limit_30_)
     (>= a4_21_look_for_door a4_1_race_end)))

; alternative 5 of 18 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a5_2_time_limit_30_) (active until a5_3_stop), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a5_4_look_for_door), window 1..
;   #3 turn_to (line 120, branch p1.body > p2.1): [a5_4_look_for_door, a5_5_turn_to), window 1.., claims base.steer+base.throttle
;   #4 move (line 121, branch p1.body > p2.1): [a5_5_turn_to, a5_6_move), window 1.., claims base.steer+base.throttle
;   #5 turn_to (line 122, branch p1.body > p2.1): [a5_6_move, a5_7_turn_to), window 1.., claims base.steer+base.throttle
;   #6 look_for_door (line 107, branch p1.body > p2.1): [a5_8_round, a5_9_look_for_door), window 1..
;   #7 turn_to (line 120, branch p1.body > p2.1): [a5_9_look_for_door, a5_10_turn_to), window 1.., claims base.steer+base.throttle
;   #8 move (line 121, branch p1.body > p2.1): [a5_10_turn_to, a5_11_move), window 1.., claims base.steer+base.throttle
;   #9 turn_to (line 122, branch p1.body > p2.1): [a5_11_move, a5_12_turn_to), window 1.., claims base.steer+base.throttle
;   #10 look_for_door (line 107, branch p1.body > p2.1): [a5_13_after_rounds, a5_14_look_for_door), window 1..
;   the task ends at tick a5_1_race_end
(define-fun alt_5 () Bool
 (and (>= a5_2_time_limit_30_ (+ 0 3000))
     (<= a5_2_time_limit_30_ (+ 0 3000))
     (<= a5_3_stop a5_2_time_limit_30_)
     (<= a5_3_stop a5_1_race_end)
     (or (= a5_3_stop a5_2_time_limit_30_) (= a5_3_stop a5_1_race_end))
     (>= a5_4_look_for_door (+ 0 1))
     (>= a5_5_turn_to (+ a5_4_look_for_door 1))
     (>= a5_6_move (+ a5_5_turn_to 1))
     (>= a5_7_turn_to (+ a5_6_move 1))
     (>= a5_8_round a5_7_turn_to)
     (>= a5_9_look_for_door (+ a5_8_round 1))
     (>= a5_10_turn_to (+ a5_9_look_for_door 1))
     (>= a5_11_move (+ a5_10_turn_to 1))
     (>= a5_12_turn_to (+ a5_11_move 1))
     (>= a5_13_after_rounds a5_12_turn_to)
     (>= a5_14_look_for_door (+ a5_13_after_rounds 1))
     (= a5_1_race_end a5_14_look_for_door)
     (> a5_2_time_limit_30_ a5_1_race_end)))

; alternative 6 of 18 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a6_2_time_limit_30_), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a6_3_look_for_door) (active until a6_4_stop), window 1..
;   #3 turn_to (line 120, branch p1.body > p2.1): [a6_3_look_for_door, a6_5_turn_to) (active until a6_6_stop), window 1.., claims base.steer+base.throttle
;   #4 move (line 121, branch p1.body > p2.1): [a6_5_turn_to, a6_7_move) (active until a6_8_stop), window 1.., claims base.steer+base.throttle
;   #5 turn_to (line 122, branch p1.body > p2.1): [a6_7_move, a6_9_turn_to) (active until a6_10_stop), window 1.., claims base.steer+base.throttle
;   #6 look_for_door (line 107, branch p1.body > p2.1): [a6_11_iteration, a6_12_look_for_door) (active until a6_13_stop), window 1..
;   #7 turn_to (line 120, branch p1.body > p2.1): [a6_12_look_for_door, a6_14_turn_to) (active until a6_15_stop), window 1.., claims base.steer+base.throttle
;   #8 move (line 121, branch p1.body > p2.1): [a6_14_turn_to, a6_16_move) (active until a6_17_stop), window 1.., claims base.steer+base.throttle
;   #9 turn_to (line 122, branch p1.body > p2.1): [a6_16_move, a6_18_turn_to) (active until a6_19_stop), window 1.., claims base.steer+base.throttle
;   the task ends at tick a6_1_race_end
(define-fun alt_6 () Bool
 (and (>= a6_2_time_limit_30_ (+ 0 3000))
     (<= a6_2_time_limit_30_ (+ 0 3000))
     (>= a6_3_look_for_door (+ 0 1))
     (<= a6_4_stop a6_3_look_for_door)
     (<= a6_4_stop a6_1_race_end)
     (or (= a6_4_stop a6_3_look_for_door) (= a6_4_stop a6_1_race_end))
     (>= a6_5_turn_to (+ a6_3_look_for_door 1))
     (<= a6_6_stop a6_5_turn_to)
     (<= a6_6_stop a6_1_race_end)
     (or (= a6_6_stop a6_5_turn_to) (= a6_6_stop a6_1_race_end))
     (>= a6_7_move (+ a6_5_turn_to 1))
     (<= a6_8_stop a6_7_move)
     (<= a6_8_stop a6_1_race_end)
     (or (= a6_8_stop a6_7_move) (= a6_8_stop a6_1_race_end))
     (>= a6_9_turn_to (+ a6_7_move 1))
     (<= a6_10_stop a6_9_turn_to)
     (<= a6_10_stop a6_1_race_end)
     (or (= a6_10_stop a6_9_turn_to) (= a6_10_stop a6_1_race_end))
     (>= a6_11_iteration a6_9_turn_to)
     (>= a6_12_look_for_door (+ a6_11_iteration 1))
     (<= a6_13_stop a6_12_look_for_door)
     (<= a6_13_stop a6_1_race_end)
     (or (= a6_13_stop a6_12_look_for_door) (= a6_13_stop a6_1_race_end))
     (>= a6_14_turn_to (+ a6_12_look_for_door 1))
     (<= a6_15_stop a6_14_turn_to)
     (<= a6_15_stop a6_1_race_end)
     (or (= a6_15_stop a6_14_turn_to) (= a6_15_stop a6_1_race_end))
     (>= a6_16_move (+ a6_14_turn_to 1))
     (<= a6_17_stop a6_16_move)
     (<= a6_17_stop a6_1_race_end)
     (or (= a6_17_stop a6_16_move) (= a6_17_stop a6_1_race_end))
     (>= a6_18_turn_to (+ a6_16_move 1))
     (<= a6_19_stop a6_18_turn_to)
     (<= a6_19_stop a6_1_race_end)
     (or (= a6_19_stop a6_18_turn_to) (= a6_19_stop a6_1_race_end))
     (= a6_1_race_end a6_2_time_limit_30_)))

; alternative 7 of 18 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a7_2_time_limit_30_), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a7_3_look_for_door) (active until a7_4_stop), window 1..
;   #3 turn_to (line 120, branch p1.body > p2.1): [a7_3_look_for_door, a7_5_turn_to) (active until a7_6_stop), window 1.., claims base.steer+base.throttle
;   #4 move (line 121, branch p1.body > p2.1): [a7_5_turn_to, a7_7_move) (active until a7_8_stop), window 1.., claims base.steer+base.throttle
;   #5 turn_to (line 122, branch p1.body > p2.1): [a7_7_move, a7_9_turn_to) (active until a7_10_stop), window 1.., claims base.steer+base.throttle
;   #6 look_for_door (line 107, branch p1.body > p2.1): [a7_11_iteration, a7_12_look_for_door) (active until a7_13_stop), window 1..
;   #7 turn_to (line 120, branch p1.body > p2.1): [a7_12_look_for_door, a7_14_turn_to) (active until a7_15_stop), window 1.., claims base.steer+base.throttle
;   #8 move (line 121, branch p1.body > p2.1): [a7_14_turn_to, a7_16_move) (active until a7_17_stop), window 1.., claims base.steer+base.throttle
;   #9 turn_to (line 122, branch p1.body > p2.1): [a7_16_move, a7_18_turn_to) (active until a7_19_stop), window 1.., claims base.steer+base.throttle
;   the task ends at tick a7_1_race_end
(define-fun alt_7 () Bool
 (and (>= a7_2_time_limit_30_ (+ 0 3000))
     (<= a7_2_time_limit_30_ (+ 0 3000))
     (>= a7_3_look_for_door (+ 0 1))
     (<= a7_4_stop a7_3_look_for_door)
     (<= a7_4_stop a7_1_race_end)
     (or (= a7_4_stop a7_3_look_for_door) (= a7_4_stop a7_1_race_end))
     (>= a7_5_turn_to (+ a7_3_look_for_door 1))
     (<= a7_6_stop a7_5_turn_to)
     (<= a7_6_stop a7_1_race_end)
     (or (= a7_6_stop a7_5_turn_to) (= a7_6_stop a7_1_race_end))
     (>= a7_7_move (+ a7_5_turn_to 1))
     (<= a7_8_stop a7_7_move)
     (<= a7_8_stop a7_1_race_end)
     (or (= a7_8_stop a7_7_move) (= a7_8_stop a7_1_race_end))
     (>= a7_9_turn_to (+ a7_7_move 1))
     (<= a7_10_stop a7_9_turn_to)
     (<= a7_10_stop a7_1_race_end)
     (or (= a7_10_stop a7_9_turn_to) (= a7_10_stop a7_1_race_end))
     (>= a7_11_iteration a7_9_turn_to)
     (>= a7_12_look_for_door (+ a7_11_iteration 1))
     (<= a7_13_stop a7_12_look_for_door)
     (<= a7_13_stop a7_1_race_end)
     (or (= a7_13_stop a7_12_look_for_door) (= a7_13_stop a7_1_race_end))
     (>= a7_14_turn_to (+ a7_12_look_for_door 1))
     (<= a7_15_stop a7_14_turn_to)
     (<= a7_15_stop a7_1_race_end)
     (or (= a7_15_stop a7_14_turn_to) (= a7_15_stop a7_1_race_end))
     (>= a7_16_move (+ a7_14_turn_to 1))
     (<= a7_17_stop a7_16_move)
     (<= a7_17_stop a7_1_race_end)
     (or (= a7_17_stop a7_16_move) (= a7_17_stop a7_1_race_end))
     (>= a7_18_turn_to (+ a7_16_move 1))
     (<= a7_19_stop a7_18_turn_to)
     (<= a7_19_stop a7_1_race_end)
     (or (= a7_19_stop a7_18_turn_to) (= a7_19_stop a7_1_race_end))
     (= a7_1_race_end a7_2_time_limit_30_)))

; alternative 8 of 18 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a8_2_time_limit_30_), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a8_3_look_for_door) (active until a8_4_stop), window 1..
;   #3 turn_to (line 120, branch p1.body > p2.1): [a8_3_look_for_door, a8_5_turn_to) (active until a8_6_stop), window 1.., claims base.steer+base.throttle
;   #4 move (line 121, branch p1.body > p2.1): [a8_5_turn_to, a8_7_move) (active until a8_8_stop), window 1.., claims base.steer+base.throttle
;   #5 turn_to (line 122, branch p1.body > p2.1): [a8_7_move, a8_9_turn_to) (active until a8_10_stop), window 1.., claims base.steer+base.throttle
;   #6 look_for_door (line 107, branch p1.body > p2.1): [a8_9_turn_to, a8_11_look_for_door) (active until a8_12_stop), window 1..
;   the task ends at tick a8_1_race_end
(define-fun alt_8 () Bool
 (and (>= a8_2_time_limit_30_ (+ 0 3000))
     (<= a8_2_time_limit_30_ (+ 0 3000))
     (>= a8_3_look_for_door (+ 0 1))
     (<= a8_4_stop a8_3_look_for_door)
     (<= a8_4_stop a8_1_race_end)
     (or (= a8_4_stop a8_3_look_for_door) (= a8_4_stop a8_1_race_end))
     (>= a8_5_turn_to (+ a8_3_look_for_door 1))
     (<= a8_6_stop a8_5_turn_to)
     (<= a8_6_stop a8_1_race_end)
     (or (= a8_6_stop a8_5_turn_to) (= a8_6_stop a8_1_race_end))
     (>= a8_7_move (+ a8_5_turn_to 1))
     (<= a8_8_stop a8_7_move)
     (<= a8_8_stop a8_1_race_end)
     (or (= a8_8_stop a8_7_move) (= a8_8_stop a8_1_race_end))
     (>= a8_9_turn_to (+ a8_7_move 1))
     (<= a8_10_stop a8_9_turn_to)
     (<= a8_10_stop a8_1_race_end)
     (or (= a8_10_stop a8_9_turn_to) (= a8_10_stop a8_1_race_end))
     (>= a8_11_look_for_door (+ a8_9_turn_to 1))
     (<= a8_12_stop a8_11_look_for_door)
     (<= a8_12_stop a8_1_race_end)
     (or (= a8_12_stop a8_11_look_for_door) (= a8_12_stop a8_1_race_end))
     (= a8_1_race_end a8_2_time_limit_30_)
     (>= a8_11_look_for_door a8_1_race_end)))

; alternative 9 of 18 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a9_2_time_limit_30_) (active until a9_3_stop), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a9_4_look_for_door), window 1..
;   #3 turn_to (line 120, branch p1.body > p2.1): [a9_4_look_for_door, a9_5_turn_to), window 1.., claims base.steer+base.throttle
;   #4 move (line 121, branch p1.body > p2.1): [a9_5_turn_to, a9_6_move), window 1.., claims base.steer+base.throttle
;   #5 turn_to (line 122, branch p1.body > p2.1): [a9_6_move, a9_7_turn_to), window 1.., claims base.steer+base.throttle
;   #6 look_for_door (line 107, branch p1.body > p2.1): [a9_7_turn_to, a9_8_look_for_door), window 1..
;   the task ends at tick a9_1_race_end
(define-fun alt_9 () Bool
 (and (>= a9_2_time_limit_30_ (+ 0 3000))
     (<= a9_2_time_limit_30_ (+ 0 3000))
     (<= a9_3_stop a9_2_time_limit_30_)
     (<= a9_3_stop a9_1_race_end)
     (or (= a9_3_stop a9_2_time_limit_30_) (= a9_3_stop a9_1_race_end))
     (>= a9_4_look_for_door (+ 0 1))
     (>= a9_5_turn_to (+ a9_4_look_for_door 1))
     (>= a9_6_move (+ a9_5_turn_to 1))
     (>= a9_7_turn_to (+ a9_6_move 1))
     (>= a9_8_look_for_door (+ a9_7_turn_to 1))
     (= a9_1_race_end a9_8_look_for_door)
     (> a9_2_time_limit_30_ a9_1_race_end)))

; alternative 10 of 18 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a10_2_time_limit_30_), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a10_3_look_for_door) (active until a10_4_stop), window 1..
;   #3 turn_to (line 120, branch p1.body > p2.1): [a10_3_look_for_door, a10_5_turn_to) (active until a10_6_stop), window 1.., claims base.steer+base.throttle
;   #4 move (line 121, branch p1.body > p2.1): [a10_5_turn_to, a10_7_move) (active until a10_8_stop), window 1.., claims base.steer+base.throttle
;   #5 turn_to (line 122, branch p1.body > p2.1): [a10_7_move, a10_9_turn_to) (active until a10_10_stop), window 1.., claims base.steer+base.throttle
;   #6 look_for_door (line 107, branch p1.body > p2.1): [a10_11_round, a10_12_look_for_door) (active until a10_13_stop), window 1..
;   #7 turn_to (line 120, branch p1.body > p2.1): [a10_12_look_for_door, a10_14_turn_to) (active until a10_15_stop), window 1.., claims base.steer+base.throttle
;   #8 move (line 121, branch p1.body > p2.1): [a10_14_turn_to, a10_16_move) (active until a10_17_stop), window 1.., claims base.steer+base.throttle
;   #9 turn_to (line 122, branch p1.body > p2.1): [a10_16_move, a10_18_turn_to) (active until a10_19_stop), window 1.., claims base.steer+base.throttle
;   #10 look_for_door (line 107, branch p1.body > p2.1): [a10_20_after_rounds, a10_21_look_for_door) (active until a10_22_stop), window 1..
;   the task ends at tick a10_1_race_end
(define-fun alt_10 () Bool
 (and (>= a10_2_time_limit_30_ (+ 0 3000))
     (<= a10_2_time_limit_30_ (+ 0 3000))
     (>= a10_3_look_for_door (+ 0 1))
     (<= a10_4_stop a10_3_look_for_door)
     (<= a10_4_stop a10_1_race_end)
     (or (= a10_4_stop a10_3_look_for_door) (= a10_4_stop a10_1_race_end))
     (>= a10_5_turn_to (+ a10_3_look_for_door 1))
     (<= a10_6_stop a10_5_turn_to)
     (<= a10_6_stop a10_1_race_end)
     (or (= a10_6_stop a10_5_turn_to) (= a10_6_stop a10_1_race_end))
     (>= a10_7_move (+ a10_5_turn_to 1))
     (<= a10_8_stop a10_7_move)
     (<= a10_8_stop a10_1_race_end)
     (or (= a10_8_stop a10_7_move) (= a10_8_stop a10_1_race_end))
     (>= a10_9_turn_to (+ a10_7_move 1))
     (<= a10_10_stop a10_9_turn_to)
     (<= a10_10_stop a10_1_race_end)
     (or (= a10_10_stop a10_9_turn_to) (= a10_10_stop a10_1_race_end))
     (>= a10_11_round a10_9_turn_to)
     (>= a10_12_look_for_door (+ a10_11_round 1))
     (<= a10_13_stop a10_12_look_for_door)
     (<= a10_13_stop a10_1_race_end)
     (or (= a10_13_stop a10_12_look_for_door) (= a10_13_stop a10_1_race_end))
     (>= a10_14_turn_to (+ a10_12_look_for_door 1))
     (<= a10_15_stop a10_14_turn_to)
     (<= a10_15_stop a10_1_race_end)
     (or (= a10_15_stop a10_14_turn_to) (= a10_15_stop a10_1_race_end))
     (>= a10_16_move (+ a10_14_turn_to 1))
     (<= a10_17_stop a10_16_move)
     (<= a10_17_stop a10_1_race_end)
     (or (= a10_17_stop a10_16_move) (= a10_17_stop a10_1_race_end))
     (>= a10_18_turn_to (+ a10_16_move 1))
     (<= a10_19_stop a10_18_turn_to)
     (<= a10_19_stop a10_1_race_end)
     (or (= a10_19_stop a10_18_turn_to) (= a10_19_stop a10_1_race_end))
     (>= a10_20_after_rounds a10_18_turn_to)
     (>= a10_21_look_for_door (+ a10_20_after_rounds 1))
     (<= a10_22_stop a10_21_look_for_door)
     (<= a10_22_stop a10_1_race_end)
     (or (= a10_22_stop a10_21_look_for_door) (= a10_22_stop a10_1_race_end))
     (= a10_1_race_end a10_2_time_limit_30_)
     (>= a10_21_look_for_door a10_1_race_end)))

; alternative 11 of 18 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a11_2_time_limit_30_) (active until a11_3_stop), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a11_4_look_for_door), window 1..
;   #3 turn_to (line 120, branch p1.body > p2.1): [a11_4_look_for_door, a11_5_turn_to), window 1.., claims base.steer+base.throttle
;   #4 move (line 121, branch p1.body > p2.1): [a11_5_turn_to, a11_6_move), window 1.., claims base.steer+base.throttle
;   #5 turn_to (line 122, branch p1.body > p2.1): [a11_6_move, a11_7_turn_to), window 1.., claims base.steer+base.throttle
;   #6 look_for_door (line 107, branch p1.body > p2.1): [a11_8_round, a11_9_look_for_door), window 1..
;   #7 turn_to (line 120, branch p1.body > p2.1): [a11_9_look_for_door, a11_10_turn_to), window 1.., claims base.steer+base.throttle
;   #8 move (line 121, branch p1.body > p2.1): [a11_10_turn_to, a11_11_move), window 1.., claims base.steer+base.throttle
;   #9 turn_to (line 122, branch p1.body > p2.1): [a11_11_move, a11_12_turn_to), window 1.., claims base.steer+base.throttle
;   #10 look_for_door (line 107, branch p1.body > p2.1): [a11_13_after_rounds, a11_14_look_for_door), window 1..
;   the task ends at tick a11_1_race_end
(define-fun alt_11 () Bool
 (and (>= a11_2_time_limit_30_ (+ 0 3000))
     (<= a11_2_time_limit_30_ (+ 0 3000))
     (<= a11_3_stop a11_2_time_limit_30_)
     (<= a11_3_stop a11_1_race_end)
     (or (= a11_3_stop a11_2_time_limit_30_) (= a11_3_stop a11_1_race_end))
     (>= a11_4_look_for_door (+ 0 1))
     (>= a11_5_turn_to (+ a11_4_look_for_door 1))
     (>= a11_6_move (+ a11_5_turn_to 1))
     (>= a11_7_turn_to (+ a11_6_move 1))
     (>= a11_8_round a11_7_turn_to)
     (>= a11_9_look_for_door (+ a11_8_round 1))
     (>= a11_10_turn_to (+ a11_9_look_for_door 1))
     (>= a11_11_move (+ a11_10_turn_to 1))
     (>= a11_12_turn_to (+ a11_11_move 1))
     (>= a11_13_after_rounds a11_12_turn_to)
     (>= a11_14_look_for_door (+ a11_13_after_rounds 1))
     (= a11_1_race_end a11_14_look_for_door)
     (> a11_2_time_limit_30_ a11_1_race_end)))

; alternative 12 of 18 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a12_2_time_limit_30_), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a12_3_look_for_door) (active until a12_4_stop), window 1..
;   #3 turn_to (line 120, branch p1.body > p2.1): [a12_3_look_for_door, a12_5_turn_to) (active until a12_6_stop), window 1.., claims base.steer+base.throttle
;   #4 move (line 121, branch p1.body > p2.1): [a12_5_turn_to, a12_7_move) (active until a12_8_stop), window 1.., claims base.steer+base.throttle
;   #5 turn_to (line 122, branch p1.body > p2.1): [a12_7_move, a12_9_turn_to) (active until a12_10_stop), window 1.., claims base.steer+base.throttle
;   #6 look_for_door (line 107, branch p1.body > p2.1): [a12_11_round, a12_12_look_for_door) (active until a12_13_stop), window 1..
;   #7 turn_to (line 120, branch p1.body > p2.1): [a12_12_look_for_door, a12_14_turn_to) (active until a12_15_stop), window 1.., claims base.steer+base.throttle
;   #8 move (line 121, branch p1.body > p2.1): [a12_14_turn_to, a12_16_move) (active until a12_17_stop), window 1.., claims base.steer+base.throttle
;   #9 turn_to (line 122, branch p1.body > p2.1): [a12_16_move, a12_18_turn_to) (active until a12_19_stop), window 1.., claims base.steer+base.throttle
;   #10 look_for_door (line 107, branch p1.body > p2.1): [a12_20_after_rounds, a12_21_look_for_door) (active until a12_22_stop), window 1..
;   the task ends at tick a12_1_race_end
(define-fun alt_12 () Bool
 (and (>= a12_2_time_limit_30_ (+ 0 3000))
     (<= a12_2_time_limit_30_ (+ 0 3000))
     (>= a12_3_look_for_door (+ 0 1))
     (<= a12_4_stop a12_3_look_for_door)
     (<= a12_4_stop a12_1_race_end)
     (or (= a12_4_stop a12_3_look_for_door) (= a12_4_stop a12_1_race_end))
     (>= a12_5_turn_to (+ a12_3_look_for_door 1))
     (<= a12_6_stop a12_5_turn_to)
     (<= a12_6_stop a12_1_race_end)
     (or (= a12_6_stop a12_5_turn_to) (= a12_6_stop a12_1_race_end))
     (>= a12_7_move (+ a12_5_turn_to 1))
     (<= a12_8_stop a12_7_move)
     (<= a12_8_stop a12_1_race_end)
     (or (= a12_8_stop a12_7_move) (= a12_8_stop a12_1_race_end))
     (>= a12_9_turn_to (+ a12_7_move 1))
     (<= a12_10_stop a12_9_turn_to)
     (<= a12_10_stop a12_1_race_end)
     (or (= a12_10_stop a12_9_turn_to) (= a12_10_stop a12_1_race_end))
     (>= a12_11_round a12_9_turn_to)
     (>= a12_12_look_for_door (+ a12_11_round 1))
     (<= a12_13_stop a12_12_look_for_door)
     (<= a12_13_stop a12_1_race_end)
     (or (= a12_13_stop a12_12_look_for_door) (= a12_13_stop a12_1_race_end))
     (>= a12_14_turn_to (+ a12_12_look_for_door 1))
     (<= a12_15_stop a12_14_turn_to)
     (<= a12_15_stop a12_1_race_end)
     (or (= a12_15_stop a12_14_turn_to) (= a12_15_stop a12_1_race_end))
     (>= a12_16_move (+ a12_14_turn_to 1))
     (<= a12_17_stop a12_16_move)
     (<= a12_17_stop a12_1_race_end)
     (or (= a12_17_stop a12_16_move) (= a12_17_stop a12_1_race_end))
     (>= a12_18_turn_to (+ a12_16_move 1))
     (<= a12_19_stop a12_18_turn_to)
     (<= a12_19_stop a12_1_race_end)
     (or (= a12_19_stop a12_18_turn_to) (= a12_19_stop a12_1_race_end))
     (>= a12_20_after_rounds a12_18_turn_to)
     (>= a12_21_look_for_door (+ a12_20_after_rounds 1))
     (<= a12_22_stop a12_21_look_for_door)
     (<= a12_22_stop a12_1_race_end)
     (or (= a12_22_stop a12_21_look_for_door) (= a12_22_stop a12_1_race_end))
     (= a12_1_race_end a12_2_time_limit_30_)
     (>= a12_21_look_for_door a12_1_race_end)))

; alternative 13 of 18 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a13_2_time_limit_30_) (active until a13_3_stop), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a13_4_look_for_door), window 1..
;   #3 turn_to (line 120, branch p1.body > p2.1): [a13_4_look_for_door, a13_5_turn_to), window 1.., claims base.steer+base.throttle
;   #4 move (line 121, branch p1.body > p2.1): [a13_5_turn_to, a13_6_move), window 1.., claims base.steer+base.throttle
;   #5 turn_to (line 122, branch p1.body > p2.1): [a13_6_move, a13_7_turn_to), window 1.., claims base.steer+base.throttle
;   #6 look_for_door (line 107, branch p1.body > p2.1): [a13_8_round, a13_9_look_for_door), window 1..
;   #7 turn_to (line 120, branch p1.body > p2.1): [a13_9_look_for_door, a13_10_turn_to), window 1.., claims base.steer+base.throttle
;   #8 move (line 121, branch p1.body > p2.1): [a13_10_turn_to, a13_11_move), window 1.., claims base.steer+base.throttle
;   #9 turn_to (line 122, branch p1.body > p2.1): [a13_11_move, a13_12_turn_to), window 1.., claims base.steer+base.throttle
;   #10 look_for_door (line 107, branch p1.body > p2.1): [a13_13_after_rounds, a13_14_look_for_door), window 1..
;   the task ends at tick a13_1_race_end
(define-fun alt_13 () Bool
 (and (>= a13_2_time_limit_30_ (+ 0 3000))
     (<= a13_2_time_limit_30_ (+ 0 3000))
     (<= a13_3_stop a13_2_time_limit_30_)
     (<= a13_3_stop a13_1_race_end)
     (or (= a13_3_stop a13_2_time_limit_30_) (= a13_3_stop a13_1_race_end))
     (>= a13_4_look_for_door (+ 0 1))
     (>= a13_5_turn_to (+ a13_4_look_for_door 1))
     (>= a13_6_move (+ a13_5_turn_to 1))
     (>= a13_7_turn_to (+ a13_6_move 1))
     (>= a13_8_round a13_7_turn_to)
     (>= a13_9_look_for_door (+ a13_8_round 1))
     (>= a13_10_turn_to (+ a13_9_look_for_door 1))
     (>= a13_11_move (+ a13_10_turn_to 1))
     (>= a13_12_turn_to (+ a13_11_move 1))
     (>= a13_13_after_rounds a13_12_turn_to)
     (>= a13_14_look_for_door (+ a13_13_after_rounds 1))
     (= a13_1_race_end a13_14_look_for_door)
     (> a13_2_time_limit_30_ a13_1_race_end)))

; alternative 14 of 18 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a14_2_time_limit_30_), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a14_3_look_for_door) (active until a14_4_stop), window 1..
;   #3 turn_to (line 120, branch p1.body > p2.1): [a14_3_look_for_door, a14_5_turn_to) (active until a14_6_stop), window 1.., claims base.steer+base.throttle
;   #4 move (line 121, branch p1.body > p2.1): [a14_5_turn_to, a14_7_move) (active until a14_8_stop), window 1.., claims base.steer+base.throttle
;   #5 turn_to (line 122, branch p1.body > p2.1): [a14_7_move, a14_9_turn_to) (active until a14_10_stop), window 1.., claims base.steer+base.throttle
;   #6 look_for_door (line 107, branch p1.body > p2.1): [a14_11_iteration, a14_12_look_for_door) (active until a14_13_stop), window 1..
;   #7 turn_to (line 120, branch p1.body > p2.1): [a14_12_look_for_door, a14_14_turn_to) (active until a14_15_stop), window 1.., claims base.steer+base.throttle
;   #8 move (line 121, branch p1.body > p2.1): [a14_14_turn_to, a14_16_move) (active until a14_17_stop), window 1.., claims base.steer+base.throttle
;   #9 turn_to (line 122, branch p1.body > p2.1): [a14_16_move, a14_18_turn_to) (active until a14_19_stop), window 1.., claims base.steer+base.throttle
;   the task ends at tick a14_1_race_end
(define-fun alt_14 () Bool
 (and (>= a14_2_time_limit_30_ (+ 0 3000))
     (<= a14_2_time_limit_30_ (+ 0 3000))
     (>= a14_3_look_for_door (+ 0 1))
     (<= a14_4_stop a14_3_look_for_door)
     (<= a14_4_stop a14_1_race_end)
     (or (= a14_4_stop a14_3_look_for_door) (= a14_4_stop a14_1_race_end))
     (>= a14_5_turn_to (+ a14_3_look_for_door 1))
     (<= a14_6_stop a14_5_turn_to)
     (<= a14_6_stop a14_1_race_end)
     (or (= a14_6_stop a14_5_turn_to) (= a14_6_stop a14_1_race_end))
     (>= a14_7_move (+ a14_5_turn_to 1))
     (<= a14_8_stop a14_7_move)
     (<= a14_8_stop a14_1_race_end)
     (or (= a14_8_stop a14_7_move) (= a14_8_stop a14_1_race_end))
     (>= a14_9_turn_to (+ a14_7_move 1))
     (<= a14_10_stop a14_9_turn_to)
     (<= a14_10_stop a14_1_race_end)
     (or (= a14_10_stop a14_9_turn_to) (= a14_10_stop a14_1_race_end))
     (>= a14_11_iteration a14_9_turn_to)
     (>= a14_12_look_for_door (+ a14_11_iteration 1))
     (<= a14_13_stop a14_12_look_for_door)
     (<= a14_13_stop a14_1_race_end)
     (or (= a14_13_stop a14_12_look_for_door) (= a14_13_stop a14_1_race_end))
     (>= a14_14_turn_to (+ a14_12_look_for_door 1))
     (<= a14_15_stop a14_14_turn_to)
     (<= a14_15_stop a14_1_race_end)
     (or (= a14_15_stop a14_14_turn_to) (= a14_15_stop a14_1_race_end))
     (>= a14_16_move (+ a14_14_turn_to 1))
     (<= a14_17_stop a14_16_move)
     (<= a14_17_stop a14_1_race_end)
     (or (= a14_17_stop a14_16_move) (= a14_17_stop a14_1_race_end))
     (>= a14_18_turn_to (+ a14_16_move 1))
     (<= a14_19_stop a14_18_turn_to)
     (<= a14_19_stop a14_1_race_end)
     (or (= a14_19_stop a14_18_turn_to) (= a14_19_stop a14_1_race_end))
     (= a14_1_race_end a14_2_time_limit_30_)))

; alternative 15 of 18 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a15_2_time_limit_30_), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a15_3_look_for_door) (active until a15_4_stop), window 1..
;   #3 turn_to (line 120, branch p1.body > p2.1): [a15_3_look_for_door, a15_5_turn_to) (active until a15_6_stop), window 1.., claims base.steer+base.throttle
;   #4 move (line 121, branch p1.body > p2.1): [a15_5_turn_to, a15_7_move) (active until a15_8_stop), window 1.., claims base.steer+base.throttle
;   #5 turn_to (line 122, branch p1.body > p2.1): [a15_7_move, a15_9_turn_to) (active until a15_10_stop), window 1.., claims base.steer+base.throttle
;   #6 look_for_door (line 107, branch p1.body > p2.1): [a15_11_iteration, a15_12_look_for_door) (active until a15_13_stop), window 1..
;   #7 turn_to (line 120, branch p1.body > p2.1): [a15_12_look_for_door, a15_14_turn_to) (active until a15_15_stop), window 1.., claims base.steer+base.throttle
;   #8 move (line 121, branch p1.body > p2.1): [a15_14_turn_to, a15_16_move) (active until a15_17_stop), window 1.., claims base.steer+base.throttle
;   #9 turn_to (line 122, branch p1.body > p2.1): [a15_16_move, a15_18_turn_to) (active until a15_19_stop), window 1.., claims base.steer+base.throttle
;   the task ends at tick a15_1_race_end
(define-fun alt_15 () Bool
 (and (>= a15_2_time_limit_30_ (+ 0 3000))
     (<= a15_2_time_limit_30_ (+ 0 3000))
     (>= a15_3_look_for_door (+ 0 1))
     (<= a15_4_stop a15_3_look_for_door)
     (<= a15_4_stop a15_1_race_end)
     (or (= a15_4_stop a15_3_look_for_door) (= a15_4_stop a15_1_race_end))
     (>= a15_5_turn_to (+ a15_3_look_for_door 1))
     (<= a15_6_stop a15_5_turn_to)
     (<= a15_6_stop a15_1_race_end)
     (or (= a15_6_stop a15_5_turn_to) (= a15_6_stop a15_1_race_end))
     (>= a15_7_move (+ a15_5_turn_to 1))
     (<= a15_8_stop a15_7_move)
     (<= a15_8_stop a15_1_race_end)
     (or (= a15_8_stop a15_7_move) (= a15_8_stop a15_1_race_end))
     (>= a15_9_turn_to (+ a15_7_move 1))
     (<= a15_10_stop a15_9_turn_to)
     (<= a15_10_stop a15_1_race_end)
     (or (= a15_10_stop a15_9_turn_to) (= a15_10_stop a15_1_race_end))
     (>= a15_11_iteration a15_9_turn_to)
     (>= a15_12_look_for_door (+ a15_11_iteration 1))
     (<= a15_13_stop a15_12_look_for_door)
     (<= a15_13_stop a15_1_race_end)
     (or (= a15_13_stop a15_12_look_for_door) (= a15_13_stop a15_1_race_end))
     (>= a15_14_turn_to (+ a15_12_look_for_door 1))
     (<= a15_15_stop a15_14_turn_to)
     (<= a15_15_stop a15_1_race_end)
     (or (= a15_15_stop a15_14_turn_to) (= a15_15_stop a15_1_race_end))
     (>= a15_16_move (+ a15_14_turn_to 1))
     (<= a15_17_stop a15_16_move)
     (<= a15_17_stop a15_1_race_end)
     (or (= a15_17_stop a15_16_move) (= a15_17_stop a15_1_race_end))
     (>= a15_18_turn_to (+ a15_16_move 1))
     (<= a15_19_stop a15_18_turn_to)
     (<= a15_19_stop a15_1_race_end)
     (or (= a15_19_stop a15_18_turn_to) (= a15_19_stop a15_1_race_end))
     (= a15_1_race_end a15_2_time_limit_30_)))

; alternative 16 of 18 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a16_2_time_limit_30_), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a16_3_look_for_door) (active until a16_4_stop), window 1..
;   the task ends at tick a16_1_race_end
(define-fun alt_16 () Bool
 (and (>= a16_2_time_limit_30_ (+ 0 3000))
     (<= a16_2_time_limit_30_ (+ 0 3000))
     (>= a16_3_look_for_door (+ 0 1))
     (<= a16_4_stop a16_3_look_for_door)
     (<= a16_4_stop a16_1_race_end)
     (or (= a16_4_stop a16_3_look_for_door) (= a16_4_stop a16_1_race_end))
     (= a16_1_race_end a16_2_time_limit_30_)
     (>= a16_3_look_for_door a16_1_race_end)))

; alternative 17 of 18 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a17_2_time_limit_30_) (active until a17_3_stop), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a17_4_look_for_door), window 1..
;   the task ends at tick a17_1_race_end
(define-fun alt_17 () Bool
 (and (>= a17_2_time_limit_30_ (+ 0 3000))
     (<= a17_2_time_limit_30_ (+ 0 3000))
     (<= a17_3_stop a17_2_time_limit_30_)
     (<= a17_3_stop a17_1_race_end)
     (or (= a17_3_stop a17_2_time_limit_30_) (= a17_3_stop a17_1_race_end))
     (>= a17_4_look_for_door (+ 0 1))
     (= a17_1_race_end a17_4_look_for_door)
     (> a17_2_time_limit_30_ a17_1_race_end)))

; a phase of alternative 0 ends on the tick it starts, although its window (in alt_0) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1..
(define-fun alt_0_instant () Bool
 (or (>= 0 a0_2_time_limit_30_)
    (>= 0 a0_3_look_for_door)
    (<= a0_5_turn_to a0_3_look_for_door)
    (<= a0_7_move a0_5_turn_to)
    (<= a0_9_turn_to a0_7_move)
    (<= a0_11_look_for_door a0_9_turn_to)))

; a phase of alternative 1 ends on the tick it starts, although its window (in alt_1) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1..
(define-fun alt_1_instant () Bool
 (or (>= 0 a1_2_time_limit_30_)
    (>= 0 a1_4_look_for_door)
    (<= a1_5_turn_to a1_4_look_for_door)
    (<= a1_6_move a1_5_turn_to)
    (<= a1_7_turn_to a1_6_move)
    (<= a1_8_look_for_door a1_7_turn_to)))

; a phase of alternative 2 ends on the tick it starts, although its window (in alt_2) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1.., #7 1.., #8
;    1.., #9 1.., #10 1..
(define-fun alt_2_instant () Bool
 (or (>= 0 a2_2_time_limit_30_)
    (>= 0 a2_3_look_for_door)
    (<= a2_5_turn_to a2_3_look_for_door)
    (<= a2_7_move a2_5_turn_to)
    (<= a2_9_turn_to a2_7_move)
    (<= a2_12_look_for_door a2_11_round)
    (<= a2_14_turn_to a2_12_look_for_door)
    (<= a2_16_move a2_14_turn_to)
    (<= a2_18_turn_to a2_16_move)
    (<= a2_21_look_for_door a2_20_after_rounds)))

; a phase of alternative 3 ends on the tick it starts, although its window (in alt_3) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1.., #7 1.., #8
;    1.., #9 1.., #10 1..
(define-fun alt_3_instant () Bool
 (or (>= 0 a3_2_time_limit_30_)
    (>= 0 a3_4_look_for_door)
    (<= a3_5_turn_to a3_4_look_for_door)
    (<= a3_6_move a3_5_turn_to)
    (<= a3_7_turn_to a3_6_move)
    (<= a3_9_look_for_door a3_8_round)
    (<= a3_10_turn_to a3_9_look_for_door)
    (<= a3_11_move a3_10_turn_to)
    (<= a3_12_turn_to a3_11_move)
    (<= a3_14_look_for_door a3_13_after_rounds)))

; a phase of alternative 4 ends on the tick it starts, although its window (in alt_4) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1.., #7 1.., #8
;    1.., #9 1.., #10 1..
(define-fun alt_4_instant () Bool
 (or (>= 0 a4_2_time_limit_30_)
    (>= 0 a4_3_look_for_door)
    (<= a4_5_turn_to a4_3_look_for_door)
    (<= a4_7_move a4_5_turn_to)
    (<= a4_9_turn_to a4_7_move)
    (<= a4_12_look_for_door a4_11_round)
    (<= a4_14_turn_to a4_12_look_for_door)
    (<= a4_16_move a4_14_turn_to)
    (<= a4_18_turn_to a4_16_move)
    (<= a4_21_look_for_door a4_20_after_rounds)))

; a phase of alternative 5 ends on the tick it starts, although its window (in alt_5) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1.., #7 1.., #8
;    1.., #9 1.., #10 1..
(define-fun alt_5_instant () Bool
 (or (>= 0 a5_2_time_limit_30_)
    (>= 0 a5_4_look_for_door)
    (<= a5_5_turn_to a5_4_look_for_door)
    (<= a5_6_move a5_5_turn_to)
    (<= a5_7_turn_to a5_6_move)
    (<= a5_9_look_for_door a5_8_round)
    (<= a5_10_turn_to a5_9_look_for_door)
    (<= a5_11_move a5_10_turn_to)
    (<= a5_12_turn_to a5_11_move)
    (<= a5_14_look_for_door a5_13_after_rounds)))

; a phase of alternative 6 ends on the tick it starts, although its window (in alt_6) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1.., #7 1.., #8
;    1.., #9 1..
(define-fun alt_6_instant () Bool
 (or (>= 0 a6_2_time_limit_30_)
    (>= 0 a6_3_look_for_door)
    (<= a6_5_turn_to a6_3_look_for_door)
    (<= a6_7_move a6_5_turn_to)
    (<= a6_9_turn_to a6_7_move)
    (<= a6_12_look_for_door a6_11_iteration)
    (<= a6_14_turn_to a6_12_look_for_door)
    (<= a6_16_move a6_14_turn_to)
    (<= a6_18_turn_to a6_16_move)))

; a phase of alternative 7 ends on the tick it starts, although its window (in alt_7) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1.., #7 1.., #8
;    1.., #9 1..
(define-fun alt_7_instant () Bool
 (or (>= 0 a7_2_time_limit_30_)
    (>= 0 a7_3_look_for_door)
    (<= a7_5_turn_to a7_3_look_for_door)
    (<= a7_7_move a7_5_turn_to)
    (<= a7_9_turn_to a7_7_move)
    (<= a7_12_look_for_door a7_11_iteration)
    (<= a7_14_turn_to a7_12_look_for_door)
    (<= a7_16_move a7_14_turn_to)
    (<= a7_18_turn_to a7_16_move)))

; a phase of alternative 8 ends on the tick it starts, although its window (in alt_8) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1..
(define-fun alt_8_instant () Bool
 (or (>= 0 a8_2_time_limit_30_)
    (>= 0 a8_3_look_for_door)
    (<= a8_5_turn_to a8_3_look_for_door)
    (<= a8_7_move a8_5_turn_to)
    (<= a8_9_turn_to a8_7_move)
    (<= a8_11_look_for_door a8_9_turn_to)))

; a phase of alternative 9 ends on the tick it starts, although its window (in alt_9) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1..
(define-fun alt_9_instant () Bool
 (or (>= 0 a9_2_time_limit_30_)
    (>= 0 a9_4_look_for_door)
    (<= a9_5_turn_to a9_4_look_for_door)
    (<= a9_6_move a9_5_turn_to)
    (<= a9_7_turn_to a9_6_move)
    (<= a9_8_look_for_door a9_7_turn_to)))

; a phase of alternative 10 ends on the tick it starts, although its window (in alt_10) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1.., #7 1.., #8
;    1.., #9 1.., #10 1..
(define-fun alt_10_instant () Bool
 (or (>= 0 a10_2_time_limit_30_)
    (>= 0 a10_3_look_for_door)
    (<= a10_5_turn_to a10_3_look_for_door)
    (<= a10_7_move a10_5_turn_to)
    (<= a10_9_turn_to a10_7_move)
    (<= a10_12_look_for_door a10_11_round)
    (<= a10_14_turn_to a10_12_look_for_door)
    (<= a10_16_move a10_14_turn_to)
    (<= a10_18_turn_to a10_16_move)
    (<= a10_21_look_for_door a10_20_after_rounds)))

; a phase of alternative 11 ends on the tick it starts, although its window (in alt_11) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1.., #7 1.., #8
;    1.., #9 1.., #10 1..
(define-fun alt_11_instant () Bool
 (or (>= 0 a11_2_time_limit_30_)
    (>= 0 a11_4_look_for_door)
    (<= a11_5_turn_to a11_4_look_for_door)
    (<= a11_6_move a11_5_turn_to)
    (<= a11_7_turn_to a11_6_move)
    (<= a11_9_look_for_door a11_8_round)
    (<= a11_10_turn_to a11_9_look_for_door)
    (<= a11_11_move a11_10_turn_to)
    (<= a11_12_turn_to a11_11_move)
    (<= a11_14_look_for_door a11_13_after_rounds)))

; a phase of alternative 12 ends on the tick it starts, although its window (in alt_12) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1.., #7 1.., #8
;    1.., #9 1.., #10 1..
(define-fun alt_12_instant () Bool
 (or (>= 0 a12_2_time_limit_30_)
    (>= 0 a12_3_look_for_door)
    (<= a12_5_turn_to a12_3_look_for_door)
    (<= a12_7_move a12_5_turn_to)
    (<= a12_9_turn_to a12_7_move)
    (<= a12_12_look_for_door a12_11_round)
    (<= a12_14_turn_to a12_12_look_for_door)
    (<= a12_16_move a12_14_turn_to)
    (<= a12_18_turn_to a12_16_move)
    (<= a12_21_look_for_door a12_20_after_rounds)))

; a phase of alternative 13 ends on the tick it starts, although its window (in alt_13) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1.., #7 1.., #8
;    1.., #9 1.., #10 1..
(define-fun alt_13_instant () Bool
 (or (>= 0 a13_2_time_limit_30_)
    (>= 0 a13_4_look_for_door)
    (<= a13_5_turn_to a13_4_look_for_door)
    (<= a13_6_move a13_5_turn_to)
    (<= a13_7_turn_to a13_6_move)
    (<= a13_9_look_for_door a13_8_round)
    (<= a13_10_turn_to a13_9_look_for_door)
    (<= a13_11_move a13_10_turn_to)
    (<= a13_12_turn_to a13_11_move)
    (<= a13_14_look_for_door a13_13_after_rounds)))

; a phase of alternative 14 ends on the tick it starts, although its window (in alt_14) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1.., #7 1.., #8
;    1.., #9 1..
(define-fun alt_14_instant () Bool
 (or (>= 0 a14_2_time_limit_30_)
    (>= 0 a14_3_look_for_door)
    (<= a14_5_turn_to a14_3_look_for_door)
    (<= a14_7_move a14_5_turn_to)
    (<= a14_9_turn_to a14_7_move)
    (<= a14_12_look_for_door a14_11_iteration)
    (<= a14_14_turn_to a14_12_look_for_door)
    (<= a14_16_move a14_14_turn_to)
    (<= a14_18_turn_to a14_16_move)))

; a phase of alternative 15 ends on the tick it starts, although its window (in alt_15) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1.., #7 1.., #8
;    1.., #9 1..
(define-fun alt_15_instant () Bool
 (or (>= 0 a15_2_time_limit_30_)
    (>= 0 a15_3_look_for_door)
    (<= a15_5_turn_to a15_3_look_for_door)
    (<= a15_7_move a15_5_turn_to)
    (<= a15_9_turn_to a15_7_move)
    (<= a15_12_look_for_door a15_11_iteration)
    (<= a15_14_turn_to a15_12_look_for_door)
    (<= a15_16_move a15_14_turn_to)
    (<= a15_18_turn_to a15_16_move)))

; a phase of alternative 16 ends on the tick it starts, although its window (in alt_16) makes it
;    take at least its lower bound: #1 3000.., #2 1..
(define-fun alt_16_instant () Bool
 (or (>= 0 a16_2_time_limit_30_) (>= 0 a16_3_look_for_door)))

; a phase of alternative 17 ends on the tick it starts, although its window (in alt_17) makes it
;    take at least its lower bound: #1 3000.., #2 1..
(define-fun alt_17_instant () Bool
 (or (>= 0 a17_2_time_limit_30_) (>= 0 a17_4_look_for_door)))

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
