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
(declare-fun a4_11_iteration () Int)
(declare-fun a4_12_look_for_door () Int)
(declare-fun a4_13_stop () Int)
(declare-fun a4_14_turn_to () Int)
(declare-fun a4_15_stop () Int)
(declare-fun a4_16_move () Int)
(declare-fun a4_17_stop () Int)
(declare-fun a4_18_turn_to () Int)
(declare-fun a4_19_stop () Int)
(declare-fun a4_1_race_end () Int)
(declare-fun a4_2_time_limit_30_ () Int)
(declare-fun a4_3_look_for_door () Int)
(declare-fun a4_4_stop () Int)
(declare-fun a4_5_turn_to () Int)
(declare-fun a4_6_stop () Int)
(declare-fun a4_7_move () Int)
(declare-fun a4_8_stop () Int)
(declare-fun a4_9_turn_to () Int)
(declare-fun a5_1_race_end () Int)
(declare-fun a5_2_time_limit_30_ () Int)
(declare-fun a5_3_look_for_door () Int)
(declare-fun a5_4_stop () Int)
(declare-fun a6_1_race_end () Int)
(declare-fun a6_2_time_limit_30_ () Int)
(declare-fun a6_3_stop () Int)
(declare-fun a6_4_look_for_door () Int)

; alternative 0 of 7 (it depends on data the checker does not track)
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

; alternative 1 of 7 (it depends on data the checker does not track)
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

; alternative 2 of 7 (it depends on data the checker does not track)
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

; alternative 3 of 7 (it depends on data the checker does not track)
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

; alternative 4 of 7 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a4_2_time_limit_30_), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a4_3_look_for_door) (active until a4_4_stop), window 1..
;   #3 turn_to (line 120, branch p1.body > p2.1): [a4_3_look_for_door, a4_5_turn_to) (active until a4_6_stop), window 1.., claims base.steer+base.throttle
;   #4 move (line 121, branch p1.body > p2.1): [a4_5_turn_to, a4_7_move) (active until a4_8_stop), window 1.., claims base.steer+base.throttle
;   #5 turn_to (line 122, branch p1.body > p2.1): [a4_7_move, a4_9_turn_to) (active until a4_10_stop), window 1.., claims base.steer+base.throttle
;   #6 look_for_door (line 107, branch p1.body > p2.1): [a4_11_iteration, a4_12_look_for_door) (active until a4_13_stop), window 1..
;   #7 turn_to (line 120, branch p1.body > p2.1): [a4_12_look_for_door, a4_14_turn_to) (active until a4_15_stop), window 1.., claims base.steer+base.throttle
;   #8 move (line 121, branch p1.body > p2.1): [a4_14_turn_to, a4_16_move) (active until a4_17_stop), window 1.., claims base.steer+base.throttle
;   #9 turn_to (line 122, branch p1.body > p2.1): [a4_16_move, a4_18_turn_to) (active until a4_19_stop), window 1.., claims base.steer+base.throttle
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
     (>= a4_11_iteration a4_9_turn_to)
     (>= a4_12_look_for_door (+ a4_11_iteration 1))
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
     (= a4_1_race_end a4_2_time_limit_30_)))

; alternative 5 of 7 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a5_2_time_limit_30_), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a5_3_look_for_door) (active until a5_4_stop), window 1..
;   the task ends at tick a5_1_race_end
(define-fun alt_5 () Bool
 (and (>= a5_2_time_limit_30_ (+ 0 3000))
     (<= a5_2_time_limit_30_ (+ 0 3000))
     (>= a5_3_look_for_door (+ 0 1))
     (<= a5_4_stop a5_3_look_for_door)
     (<= a5_4_stop a5_1_race_end)
     (or (= a5_4_stop a5_3_look_for_door) (= a5_4_stop a5_1_race_end))
     (= a5_1_race_end a5_2_time_limit_30_)
     (>= a5_3_look_for_door a5_1_race_end)))

; alternative 6 of 7 (it depends on data the checker does not track)
;   #1 time_limit(30) (line 180, branch p1.body > p2.0): [0, a6_2_time_limit_30_) (active until a6_3_stop), window 3000..3000
;   #2 look_for_door (line 107, branch p1.body > p2.1): [0, a6_4_look_for_door), window 1..
;   the task ends at tick a6_1_race_end
(define-fun alt_6 () Bool
 (and (>= a6_2_time_limit_30_ (+ 0 3000))
     (<= a6_2_time_limit_30_ (+ 0 3000))
     (<= a6_3_stop a6_2_time_limit_30_)
     (<= a6_3_stop a6_1_race_end)
     (or (= a6_3_stop a6_2_time_limit_30_) (= a6_3_stop a6_1_race_end))
     (>= a6_4_look_for_door (+ 0 1))
     (= a6_1_race_end a6_4_look_for_door)
     (> a6_2_time_limit_30_ a6_1_race_end)))

; a phase of alternative 0 ends on the tick it starts, although its window (in alt_0) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1..
(define-fun alt_0_instant () Bool
 (or (and (>= a0_2_time_limit_30_ (+ 0 3000)) (>= 0 a0_2_time_limit_30_))
    (and (>= a0_3_look_for_door (+ 0 1)) (>= 0 a0_3_look_for_door))
    (and (>= a0_5_turn_to (+ a0_3_look_for_door 1))
         (<= a0_5_turn_to a0_3_look_for_door))
    (and (>= a0_7_move (+ a0_5_turn_to 1)) (<= a0_7_move a0_5_turn_to))
    (and (>= a0_9_turn_to (+ a0_7_move 1)) (<= a0_9_turn_to a0_7_move))
    (and (>= a0_11_look_for_door (+ a0_9_turn_to 1))
         (<= a0_11_look_for_door a0_9_turn_to))))

; a phase of alternative 1 ends on the tick it starts, although its window (in alt_1) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1..
(define-fun alt_1_instant () Bool
 (or (and (>= a1_2_time_limit_30_ (+ 0 3000)) (>= 0 a1_2_time_limit_30_))
    (and (>= a1_4_look_for_door (+ 0 1)) (>= 0 a1_4_look_for_door))
    (and (>= a1_5_turn_to (+ a1_4_look_for_door 1))
         (<= a1_5_turn_to a1_4_look_for_door))
    (and (>= a1_6_move (+ a1_5_turn_to 1)) (<= a1_6_move a1_5_turn_to))
    (and (>= a1_7_turn_to (+ a1_6_move 1)) (<= a1_7_turn_to a1_6_move))
    (and (>= a1_8_look_for_door (+ a1_7_turn_to 1))
         (<= a1_8_look_for_door a1_7_turn_to))))

; a phase of alternative 2 ends on the tick it starts, although its window (in alt_2) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1.., #7 1.., #8
;    1.., #9 1.., #10 1..
(define-fun alt_2_instant () Bool
 (or (and (>= a2_2_time_limit_30_ (+ 0 3000)) (>= 0 a2_2_time_limit_30_))
    (and (>= a2_3_look_for_door (+ 0 1)) (>= 0 a2_3_look_for_door))
    (and (>= a2_5_turn_to (+ a2_3_look_for_door 1))
         (<= a2_5_turn_to a2_3_look_for_door))
    (and (>= a2_7_move (+ a2_5_turn_to 1)) (<= a2_7_move a2_5_turn_to))
    (and (>= a2_9_turn_to (+ a2_7_move 1)) (<= a2_9_turn_to a2_7_move))
    (and (>= a2_12_look_for_door (+ a2_11_round 1))
         (<= a2_12_look_for_door a2_11_round))
    (and (>= a2_14_turn_to (+ a2_12_look_for_door 1))
         (<= a2_14_turn_to a2_12_look_for_door))
    (and (>= a2_16_move (+ a2_14_turn_to 1)) (<= a2_16_move a2_14_turn_to))
    (and (>= a2_18_turn_to (+ a2_16_move 1)) (<= a2_18_turn_to a2_16_move))
    (and (>= a2_21_look_for_door (+ a2_20_after_rounds 1))
         (<= a2_21_look_for_door a2_20_after_rounds))))

; a phase of alternative 3 ends on the tick it starts, although its window (in alt_3) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1.., #7 1.., #8
;    1.., #9 1.., #10 1..
(define-fun alt_3_instant () Bool
 (or (and (>= a3_2_time_limit_30_ (+ 0 3000)) (>= 0 a3_2_time_limit_30_))
    (and (>= a3_4_look_for_door (+ 0 1)) (>= 0 a3_4_look_for_door))
    (and (>= a3_5_turn_to (+ a3_4_look_for_door 1))
         (<= a3_5_turn_to a3_4_look_for_door))
    (and (>= a3_6_move (+ a3_5_turn_to 1)) (<= a3_6_move a3_5_turn_to))
    (and (>= a3_7_turn_to (+ a3_6_move 1)) (<= a3_7_turn_to a3_6_move))
    (and (>= a3_9_look_for_door (+ a3_8_round 1))
         (<= a3_9_look_for_door a3_8_round))
    (and (>= a3_10_turn_to (+ a3_9_look_for_door 1))
         (<= a3_10_turn_to a3_9_look_for_door))
    (and (>= a3_11_move (+ a3_10_turn_to 1)) (<= a3_11_move a3_10_turn_to))
    (and (>= a3_12_turn_to (+ a3_11_move 1)) (<= a3_12_turn_to a3_11_move))
    (and (>= a3_14_look_for_door (+ a3_13_after_rounds 1))
         (<= a3_14_look_for_door a3_13_after_rounds))))

; a phase of alternative 4 ends on the tick it starts, although its window (in alt_4) makes it
;    take at least its lower bound: #1 3000.., #2 1.., #3 1.., #4 1.., #5 1.., #6 1.., #7 1.., #8
;    1.., #9 1..
(define-fun alt_4_instant () Bool
 (or (and (>= a4_2_time_limit_30_ (+ 0 3000)) (>= 0 a4_2_time_limit_30_))
    (and (>= a4_3_look_for_door (+ 0 1)) (>= 0 a4_3_look_for_door))
    (and (>= a4_5_turn_to (+ a4_3_look_for_door 1))
         (<= a4_5_turn_to a4_3_look_for_door))
    (and (>= a4_7_move (+ a4_5_turn_to 1)) (<= a4_7_move a4_5_turn_to))
    (and (>= a4_9_turn_to (+ a4_7_move 1)) (<= a4_9_turn_to a4_7_move))
    (and (>= a4_12_look_for_door (+ a4_11_iteration 1))
         (<= a4_12_look_for_door a4_11_iteration))
    (and (>= a4_14_turn_to (+ a4_12_look_for_door 1))
         (<= a4_14_turn_to a4_12_look_for_door))
    (and (>= a4_16_move (+ a4_14_turn_to 1)) (<= a4_16_move a4_14_turn_to))
    (and (>= a4_18_turn_to (+ a4_16_move 1)) (<= a4_18_turn_to a4_16_move))))

; a phase of alternative 5 ends on the tick it starts, although its window (in alt_5) makes it
;    take at least its lower bound: #1 3000.., #2 1..
(define-fun alt_5_instant () Bool
 (or (and (>= a5_2_time_limit_30_ (+ 0 3000)) (>= 0 a5_2_time_limit_30_))
    (and (>= a5_3_look_for_door (+ 0 1)) (>= 0 a5_3_look_for_door))))

; a phase of alternative 6 ends on the tick it starts, although its window (in alt_6) makes it
;    take at least its lower bound: #1 3000.., #2 1..
(define-fun alt_6_instant () Bool
 (or (and (>= a6_2_time_limit_30_ (+ 0 3000)) (>= 0 a6_2_time_limit_30_))
    (and (>= a6_4_look_for_door (+ 0 1)) (>= 0 a6_4_look_for_door))))

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (or (and alt_0 alt_0_instant)
    (and alt_1 alt_1_instant)
    (and alt_2 alt_2_instant)
    (and alt_3 alt_3_instant)
    (and alt_4 alt_4_instant)
    (and alt_5 alt_5_instant)
    (and alt_6 alt_6_instant)))
(assert violation)
(check-sat)
