; deliver: no two phases in different parallel branches that drive one actuator are active on a common tick (0 candidate pair(s) in different branches of 20 sharing an actuator, over 20 alternative(s))
; frob-obligation-1: property 'no effector conflict' (conflict) of deliver (rap_move_object.py:177)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_start_pickup () Int)
(declare-fun a0_2_finish_pickup () Int)
(declare-fun a0_3_goto_point () Int)
(declare-fun a0_4_start_drop_off () Int)
(declare-fun a0_5_finish_drop_off () Int)
(declare-fun a0_6_term_monitor_hand () Int)
(declare-fun a0_7_nospawn_monitor_hand () Int)
(declare-fun a0_8_wait () Int)
(declare-fun a0_9_stop () Int)
(declare-fun a10_1_start_pickup () Int)
(declare-fun a10_2_finish_pickup () Int)
(declare-fun a10_3_goto_point__2_0__0_5__ () Int)
(declare-fun a10_4_start_drop_off () Int)
(declare-fun a10_5_finish_drop_off () Int)
(declare-fun a10_6_term_monitor_hand () Int)
(declare-fun a10_7_nospawn_monitor_hand () Int)
(declare-fun a10_8_wait () Int)
(declare-fun a10_9_stop () Int)
(declare-fun a11_10_stop () Int)
(declare-fun a11_11_start_drop_off () Int)
(declare-fun a11_12_stop () Int)
(declare-fun a11_13_tie () Int)
(declare-fun a11_14_stop () Int)
(declare-fun a11_15_finish_drop_off () Int)
(declare-fun a11_16_stop () Int)
(declare-fun a11_17_term_monitor_hand () Int)
(declare-fun a11_18_nospawn_monitor_hand () Int)
(declare-fun a11_19_wait () Int)
(declare-fun a11_1_raise () Int)
(declare-fun a11_20_stop () Int)
(declare-fun a11_2_start_pickup () Int)
(declare-fun a11_3_stop () Int)
(declare-fun a11_4_tie () Int)
(declare-fun a11_5_stop () Int)
(declare-fun a11_6_tie () Int)
(declare-fun a11_7_finish_pickup () Int)
(declare-fun a11_8_stop () Int)
(declare-fun a11_9_goto_point__2_0__0_5__ () Int)
(declare-fun a12_1_start_pickup () Int)
(declare-fun a12_2_finish_pickup () Int)
(declare-fun a12_3_goto_point__2_0__0_5__ () Int)
(declare-fun a12_4_start_drop_off () Int)
(declare-fun a12_5_finish_drop_off () Int)
(declare-fun a12_6_term_monitor_hand () Int)
(declare-fun a12_7_nospawn_monitor_hand () Int)
(declare-fun a12_8_wait () Int)
(declare-fun a12_9_stop () Int)
(declare-fun a13_10_stop () Int)
(declare-fun a13_11_start_drop_off () Int)
(declare-fun a13_12_stop () Int)
(declare-fun a13_13_tie () Int)
(declare-fun a13_14_stop () Int)
(declare-fun a13_15_finish_drop_off () Int)
(declare-fun a13_16_stop () Int)
(declare-fun a13_17_term_monitor_hand () Int)
(declare-fun a13_18_nospawn_monitor_hand () Int)
(declare-fun a13_19_wait () Int)
(declare-fun a13_1_raise () Int)
(declare-fun a13_20_stop () Int)
(declare-fun a13_2_start_pickup () Int)
(declare-fun a13_3_stop () Int)
(declare-fun a13_4_tie () Int)
(declare-fun a13_5_stop () Int)
(declare-fun a13_6_tie () Int)
(declare-fun a13_7_finish_pickup () Int)
(declare-fun a13_8_stop () Int)
(declare-fun a13_9_goto_point__2_0__0_5__ () Int)
(declare-fun a14_1_start_pickup () Int)
(declare-fun a14_2_finish_pickup () Int)
(declare-fun a14_3_goto_point__2_0__0_5__ () Int)
(declare-fun a14_4_start_drop_off () Int)
(declare-fun a14_5_finish_drop_off () Int)
(declare-fun a14_6_term_monitor_hand () Int)
(declare-fun a14_7_nospawn_monitor_hand () Int)
(declare-fun a14_8_wait () Int)
(declare-fun a14_9_stop () Int)
(declare-fun a15_10_stop () Int)
(declare-fun a15_11_start_drop_off () Int)
(declare-fun a15_12_stop () Int)
(declare-fun a15_13_tie () Int)
(declare-fun a15_14_stop () Int)
(declare-fun a15_15_finish_drop_off () Int)
(declare-fun a15_16_stop () Int)
(declare-fun a15_17_term_monitor_hand () Int)
(declare-fun a15_18_nospawn_monitor_hand () Int)
(declare-fun a15_19_wait () Int)
(declare-fun a15_1_raise () Int)
(declare-fun a15_20_stop () Int)
(declare-fun a15_2_start_pickup () Int)
(declare-fun a15_3_stop () Int)
(declare-fun a15_4_tie () Int)
(declare-fun a15_5_stop () Int)
(declare-fun a15_6_tie () Int)
(declare-fun a15_7_finish_pickup () Int)
(declare-fun a15_8_stop () Int)
(declare-fun a15_9_goto_point__2_0__0_5__ () Int)
(declare-fun a16_1_start_pickup () Int)
(declare-fun a16_2_finish_pickup () Int)
(declare-fun a16_3_goto_point__2_0__0_5__ () Int)
(declare-fun a16_4_start_drop_off () Int)
(declare-fun a16_5_finish_drop_off () Int)
(declare-fun a16_6_term_monitor_hand () Int)
(declare-fun a16_7_nospawn_monitor_hand () Int)
(declare-fun a16_8_wait () Int)
(declare-fun a16_9_stop () Int)
(declare-fun a17_10_stop () Int)
(declare-fun a17_11_start_drop_off () Int)
(declare-fun a17_12_stop () Int)
(declare-fun a17_13_tie () Int)
(declare-fun a17_14_stop () Int)
(declare-fun a17_15_finish_drop_off () Int)
(declare-fun a17_16_stop () Int)
(declare-fun a17_17_term_monitor_hand () Int)
(declare-fun a17_18_nospawn_monitor_hand () Int)
(declare-fun a17_19_wait () Int)
(declare-fun a17_1_raise () Int)
(declare-fun a17_20_stop () Int)
(declare-fun a17_2_start_pickup () Int)
(declare-fun a17_3_stop () Int)
(declare-fun a17_4_tie () Int)
(declare-fun a17_5_stop () Int)
(declare-fun a17_6_tie () Int)
(declare-fun a17_7_finish_pickup () Int)
(declare-fun a17_8_stop () Int)
(declare-fun a17_9_goto_point__2_0__0_5__ () Int)
(declare-fun a18_1_start_pickup () Int)
(declare-fun a18_2_finish_pickup () Int)
(declare-fun a18_3_goto_point__2_0__0_5__ () Int)
(declare-fun a18_4_start_drop_off () Int)
(declare-fun a18_5_finish_drop_off () Int)
(declare-fun a18_6_term_monitor_hand () Int)
(declare-fun a18_7_nospawn_monitor_hand () Int)
(declare-fun a18_8_wait () Int)
(declare-fun a18_9_stop () Int)
(declare-fun a19_10_stop () Int)
(declare-fun a19_11_start_drop_off () Int)
(declare-fun a19_12_stop () Int)
(declare-fun a19_13_tie () Int)
(declare-fun a19_14_stop () Int)
(declare-fun a19_15_tie () Int)
(declare-fun a19_16_finish_drop_off () Int)
(declare-fun a19_17_stop () Int)
(declare-fun a19_18_term_monitor_hand () Int)
(declare-fun a19_19_nospawn_monitor_hand () Int)
(declare-fun a19_1_raise () Int)
(declare-fun a19_20_wait () Int)
(declare-fun a19_21_stop () Int)
(declare-fun a19_2_start_pickup () Int)
(declare-fun a19_3_stop () Int)
(declare-fun a19_4_tie () Int)
(declare-fun a19_5_stop () Int)
(declare-fun a19_6_tie () Int)
(declare-fun a19_7_finish_pickup () Int)
(declare-fun a19_8_stop () Int)
(declare-fun a19_9_goto_point__2_0__0_5__ () Int)
(declare-fun a1_10_stop () Int)
(declare-fun a1_11_start_drop_off () Int)
(declare-fun a1_12_stop () Int)
(declare-fun a1_13_tie () Int)
(declare-fun a1_14_stop () Int)
(declare-fun a1_15_finish_drop_off () Int)
(declare-fun a1_16_stop () Int)
(declare-fun a1_17_term_monitor_hand () Int)
(declare-fun a1_18_nospawn_monitor_hand () Int)
(declare-fun a1_19_wait () Int)
(declare-fun a1_1_raise () Int)
(declare-fun a1_20_stop () Int)
(declare-fun a1_2_start_pickup () Int)
(declare-fun a1_3_stop () Int)
(declare-fun a1_4_tie () Int)
(declare-fun a1_5_stop () Int)
(declare-fun a1_6_tie () Int)
(declare-fun a1_7_finish_pickup () Int)
(declare-fun a1_8_stop () Int)
(declare-fun a1_9_goto_point () Int)
(declare-fun a2_1_start_pickup () Int)
(declare-fun a2_2_finish_pickup () Int)
(declare-fun a2_3_goto_point () Int)
(declare-fun a2_4_start_drop_off () Int)
(declare-fun a2_5_finish_drop_off () Int)
(declare-fun a2_6_term_monitor_hand () Int)
(declare-fun a2_7_nospawn_monitor_hand () Int)
(declare-fun a2_8_wait () Int)
(declare-fun a2_9_stop () Int)
(declare-fun a3_10_stop () Int)
(declare-fun a3_11_start_drop_off () Int)
(declare-fun a3_12_stop () Int)
(declare-fun a3_13_tie () Int)
(declare-fun a3_14_stop () Int)
(declare-fun a3_15_finish_drop_off () Int)
(declare-fun a3_16_stop () Int)
(declare-fun a3_17_term_monitor_hand () Int)
(declare-fun a3_18_nospawn_monitor_hand () Int)
(declare-fun a3_19_wait () Int)
(declare-fun a3_1_raise () Int)
(declare-fun a3_20_stop () Int)
(declare-fun a3_2_start_pickup () Int)
(declare-fun a3_3_stop () Int)
(declare-fun a3_4_tie () Int)
(declare-fun a3_5_stop () Int)
(declare-fun a3_6_tie () Int)
(declare-fun a3_7_finish_pickup () Int)
(declare-fun a3_8_stop () Int)
(declare-fun a3_9_goto_point () Int)
(declare-fun a4_1_start_pickup () Int)
(declare-fun a4_2_finish_pickup () Int)
(declare-fun a4_3_goto_point () Int)
(declare-fun a4_4_start_drop_off () Int)
(declare-fun a4_5_finish_drop_off () Int)
(declare-fun a4_6_term_monitor_hand () Int)
(declare-fun a4_7_nospawn_monitor_hand () Int)
(declare-fun a4_8_wait () Int)
(declare-fun a4_9_stop () Int)
(declare-fun a5_10_stop () Int)
(declare-fun a5_11_start_drop_off () Int)
(declare-fun a5_12_stop () Int)
(declare-fun a5_13_tie () Int)
(declare-fun a5_14_stop () Int)
(declare-fun a5_15_finish_drop_off () Int)
(declare-fun a5_16_stop () Int)
(declare-fun a5_17_term_monitor_hand () Int)
(declare-fun a5_18_nospawn_monitor_hand () Int)
(declare-fun a5_19_wait () Int)
(declare-fun a5_1_raise () Int)
(declare-fun a5_20_stop () Int)
(declare-fun a5_2_start_pickup () Int)
(declare-fun a5_3_stop () Int)
(declare-fun a5_4_tie () Int)
(declare-fun a5_5_stop () Int)
(declare-fun a5_6_tie () Int)
(declare-fun a5_7_finish_pickup () Int)
(declare-fun a5_8_stop () Int)
(declare-fun a5_9_goto_point () Int)
(declare-fun a6_1_start_pickup () Int)
(declare-fun a6_2_finish_pickup () Int)
(declare-fun a6_3_goto_point () Int)
(declare-fun a6_4_start_drop_off () Int)
(declare-fun a6_5_finish_drop_off () Int)
(declare-fun a6_6_term_monitor_hand () Int)
(declare-fun a6_7_nospawn_monitor_hand () Int)
(declare-fun a6_8_wait () Int)
(declare-fun a6_9_stop () Int)
(declare-fun a7_10_stop () Int)
(declare-fun a7_11_start_drop_off () Int)
(declare-fun a7_12_stop () Int)
(declare-fun a7_13_tie () Int)
(declare-fun a7_14_stop () Int)
(declare-fun a7_15_finish_drop_off () Int)
(declare-fun a7_16_stop () Int)
(declare-fun a7_17_term_monitor_hand () Int)
(declare-fun a7_18_nospawn_monitor_hand () Int)
(declare-fun a7_19_wait () Int)
(declare-fun a7_1_raise () Int)
(declare-fun a7_20_stop () Int)
(declare-fun a7_2_start_pickup () Int)
(declare-fun a7_3_stop () Int)
(declare-fun a7_4_tie () Int)
(declare-fun a7_5_stop () Int)
(declare-fun a7_6_tie () Int)
(declare-fun a7_7_finish_pickup () Int)
(declare-fun a7_8_stop () Int)
(declare-fun a7_9_goto_point () Int)
(declare-fun a8_1_start_pickup () Int)
(declare-fun a8_2_finish_pickup () Int)
(declare-fun a8_3_goto_point () Int)
(declare-fun a8_4_start_drop_off () Int)
(declare-fun a8_5_finish_drop_off () Int)
(declare-fun a8_6_term_monitor_hand () Int)
(declare-fun a8_7_nospawn_monitor_hand () Int)
(declare-fun a8_8_wait () Int)
(declare-fun a8_9_stop () Int)
(declare-fun a9_10_stop () Int)
(declare-fun a9_11_start_drop_off () Int)
(declare-fun a9_12_stop () Int)
(declare-fun a9_13_tie () Int)
(declare-fun a9_14_stop () Int)
(declare-fun a9_15_tie () Int)
(declare-fun a9_16_finish_drop_off () Int)
(declare-fun a9_17_stop () Int)
(declare-fun a9_18_term_monitor_hand () Int)
(declare-fun a9_19_nospawn_monitor_hand () Int)
(declare-fun a9_1_raise () Int)
(declare-fun a9_20_wait () Int)
(declare-fun a9_21_stop () Int)
(declare-fun a9_2_start_pickup () Int)
(declare-fun a9_3_stop () Int)
(declare-fun a9_4_tie () Int)
(declare-fun a9_5_stop () Int)
(declare-fun a9_6_tie () Int)
(declare-fun a9_7_finish_pickup () Int)
(declare-fun a9_8_stop () Int)
(declare-fun a9_9_goto_point () Int)

; alternative 0 of 20 (it depends on data the checker does not track)
;   #1 start-pickup (line 81, branch p1.body > p2.body): [0, a0_1_start_pickup), window 50..50
;   #2 gripper := 'grasp' (line 95, branch p1.body > p2.body): an instant at a0_1_start_pickup, claims gripper
;   #3 finish-pickup (line 81, branch p1.body > p2.body): [a0_1_start_pickup, a0_2_finish_pickup), window 50..50
;   #4 goto_point (line 145, branch p1.body > p2.body): [a0_2_finish_pickup, a0_3_goto_point), window 1.., claims base.steer+base.throttle
;   #5 start-drop-off (line 81, branch p1.body > p2.body): [a0_3_goto_point, a0_4_start_drop_off), window 50..50
;   #6 gripper := 'release' (line 116, branch p1.body > p2.body): an instant at a0_4_start_drop_off, claims gripper
;   #7 finish-drop-off (line 81, branch p1.body > p2.body): [a0_4_start_drop_off, a0_5_finish_drop_off), window 50..50
;   #8 wait (line 87, branch p1.body > p2.spawn:monitor-hand): [a0_1_start_pickup, a0_8_wait) (active until a0_9_stop), window 1..
;   the task ends at tick a0_5_finish_drop_off
(define-fun alt_0 () Bool
 (and (>= a0_1_start_pickup (+ 0 50))
     (<= a0_1_start_pickup (+ 0 50))
     (>= a0_2_finish_pickup (+ a0_1_start_pickup 50))
     (<= a0_2_finish_pickup (+ a0_1_start_pickup 50))
     (>= a0_3_goto_point (+ a0_2_finish_pickup 1))
     (>= a0_4_start_drop_off (+ a0_3_goto_point 50))
     (<= a0_4_start_drop_off (+ a0_3_goto_point 50))
     (>= a0_5_finish_drop_off (+ a0_4_start_drop_off 50))
     (<= a0_5_finish_drop_off (+ a0_4_start_drop_off 50))
     (= a0_7_nospawn_monitor_hand (ite true 1000000000 a0_1_start_pickup))
     (>= a0_8_wait (+ a0_1_start_pickup 1))
     (<= a0_9_stop a0_8_wait)
     (<= a0_9_stop a0_5_finish_drop_off)
     (<= a0_9_stop a0_6_term_monitor_hand)
     (<= a0_9_stop a0_7_nospawn_monitor_hand)
     (or (= a0_9_stop a0_8_wait)
         (= a0_9_stop a0_5_finish_drop_off)
         (= a0_9_stop a0_6_term_monitor_hand)
         (= a0_9_stop a0_7_nospawn_monitor_hand))
     (or (not true)
         (>= a0_8_wait a0_5_finish_drop_off)
         (>= a0_8_wait a0_6_term_monitor_hand)
         (>= a0_8_wait a0_5_finish_drop_off))
     (or (= 1000000000 a0_6_term_monitor_hand))
     (>= 1000000000 a0_6_term_monitor_hand)))

; alternative 1 of 20 (it depends on data the checker does not track)
;   #1 start-pickup (line 81, branch p1.body > p2.body): [0, a1_2_start_pickup) (active until a1_3_stop), window 50..50
;   #2 gripper := 'grasp' (line 95, branch p1.body > p2.body): an instant at a1_2_start_pickup, claims gripper
;   #3 finish-pickup (line 81, branch p1.body > p2.body): [a1_2_start_pickup, a1_7_finish_pickup) (active until a1_8_stop), window 50..50
;   #4 goto_point (line 145, branch p1.body > p2.body): [a1_7_finish_pickup, a1_9_goto_point) (active until a1_10_stop), window 1.., claims base.steer+base.throttle
;   #5 start-drop-off (line 81, branch p1.body > p2.body): [a1_9_goto_point, a1_11_start_drop_off) (active until a1_12_stop), window 50..50
;   #6 gripper := 'release' (line 116, branch p1.body > p2.body): an instant at a1_11_start_drop_off, claims gripper
;   #7 finish-drop-off (line 81, branch p1.body > p2.body): [a1_11_start_drop_off, a1_15_finish_drop_off) (active until a1_16_stop), window 50..50
;   #8 wait (line 87, branch p1.body > p2.spawn:monitor-hand): [a1_2_start_pickup, a1_19_wait) (active until a1_20_stop), window 1..
;   #9 speaker := 'I lost the object.' (line 156, branch p1.body): an instant at a1_1_raise, claims speaker
;   the task ends at tick a1_1_raise
(define-fun alt_1 () Bool
 (let ((a!1 (or (= a1_4_tie a1_1_raise)
               (and (> 1000000000 a1_1_raise) (= a1_4_tie (+ a1_1_raise 1)))))
      (a!2 (or (= a1_6_tie a1_1_raise)
               (and (> 1000000000 a1_1_raise) (= a1_6_tie (+ a1_1_raise 1)))))
      (a!3 (or (= a1_13_tie a1_1_raise)
               (and (> 1000000000 a1_1_raise) (= a1_13_tie (+ a1_1_raise 1)))))
      (a!4 (= a1_18_nospawn_monitor_hand
              (ite (and (< a1_2_start_pickup a1_6_tie))
                   1000000000
                   a1_2_start_pickup))))
  (and (>= a1_2_start_pickup (+ 0 50))
       (<= a1_2_start_pickup (+ 0 50))
       (<= a1_3_stop a1_2_start_pickup)
       (<= a1_3_stop a1_1_raise)
       (or (= a1_3_stop a1_2_start_pickup) (= a1_3_stop a1_1_raise))
       a!1
       (<= a1_5_stop (+ a1_2_start_pickup 1))
       (<= a1_5_stop a1_4_tie)
       (or (= a1_5_stop (+ a1_2_start_pickup 1)) (= a1_5_stop a1_4_tie))
       a!2
       (>= a1_7_finish_pickup (+ a1_2_start_pickup 50))
       (<= a1_7_finish_pickup (+ a1_2_start_pickup 50))
       (<= a1_8_stop a1_7_finish_pickup)
       (<= a1_8_stop a1_1_raise)
       (or (= a1_8_stop a1_7_finish_pickup) (= a1_8_stop a1_1_raise))
       (>= a1_9_goto_point (+ a1_7_finish_pickup 1))
       (<= a1_10_stop a1_9_goto_point)
       (<= a1_10_stop a1_1_raise)
       (or (= a1_10_stop a1_9_goto_point) (= a1_10_stop a1_1_raise))
       (>= a1_11_start_drop_off (+ a1_9_goto_point 50))
       (<= a1_11_start_drop_off (+ a1_9_goto_point 50))
       (<= a1_12_stop a1_11_start_drop_off)
       (<= a1_12_stop a1_1_raise)
       (or (= a1_12_stop a1_11_start_drop_off) (= a1_12_stop a1_1_raise))
       a!3
       (<= a1_14_stop (+ a1_11_start_drop_off 1))
       (<= a1_14_stop a1_13_tie)
       (or (= a1_14_stop (+ a1_11_start_drop_off 1)) (= a1_14_stop a1_13_tie))
       (>= a1_15_finish_drop_off (+ a1_11_start_drop_off 50))
       (<= a1_15_finish_drop_off (+ a1_11_start_drop_off 50))
       (<= a1_16_stop a1_15_finish_drop_off)
       (<= a1_16_stop a1_1_raise)
       (or (= a1_16_stop a1_15_finish_drop_off) (= a1_16_stop a1_1_raise))
       (> a1_15_finish_drop_off a1_1_raise)
       a!4
       (>= a1_19_wait (+ a1_2_start_pickup 1))
       (<= a1_20_stop a1_19_wait)
       (<= a1_20_stop a1_17_term_monitor_hand)
       (<= a1_20_stop a1_18_nospawn_monitor_hand)
       (or (= a1_20_stop a1_19_wait)
           (= a1_20_stop a1_17_term_monitor_hand)
           (= a1_20_stop a1_18_nospawn_monitor_hand))
       (and (< a1_2_start_pickup a1_6_tie))
       (= a1_19_wait a1_1_raise)
       (< a1_19_wait a1_17_term_monitor_hand)
       (or (= 1000000000 a1_17_term_monitor_hand))
       (>= 1000000000 a1_17_term_monitor_hand))))

; alternative 2 of 20 (it depends on data the checker does not track)
;   #1 start-pickup (line 81, branch p1.body > p2.body): [0, a2_1_start_pickup), window 50..50
;   #2 gripper := 'grasp' (line 95, branch p1.body > p2.body): an instant at a2_1_start_pickup, claims gripper
;   #3 finish-pickup (line 81, branch p1.body > p2.body): [a2_1_start_pickup, a2_2_finish_pickup), window 50..50
;   #4 goto_point (line 145, branch p1.body > p2.body): [a2_2_finish_pickup, a2_3_goto_point), window 1.., claims base.steer+base.throttle
;   #5 start-drop-off (line 81, branch p1.body > p2.body): [a2_3_goto_point, a2_4_start_drop_off), window 50..50
;   #6 gripper := 'release' (line 116, branch p1.body > p2.body): an instant at a2_4_start_drop_off, claims gripper
;   #7 finish-drop-off (line 81, branch p1.body > p2.body): [a2_4_start_drop_off, a2_5_finish_drop_off), window 50..50
;   #8 wait (line 87, branch p1.body > p2.spawn:monitor-hand): [a2_1_start_pickup, a2_8_wait) (active until a2_9_stop), window 1..
;   the task ends at tick a2_5_finish_drop_off
(define-fun alt_2 () Bool
 (and (>= a2_1_start_pickup (+ 0 50))
     (<= a2_1_start_pickup (+ 0 50))
     (>= a2_2_finish_pickup (+ a2_1_start_pickup 50))
     (<= a2_2_finish_pickup (+ a2_1_start_pickup 50))
     (>= a2_3_goto_point (+ a2_2_finish_pickup 1))
     (>= a2_4_start_drop_off (+ a2_3_goto_point 50))
     (<= a2_4_start_drop_off (+ a2_3_goto_point 50))
     (>= a2_5_finish_drop_off (+ a2_4_start_drop_off 50))
     (<= a2_5_finish_drop_off (+ a2_4_start_drop_off 50))
     (= a2_7_nospawn_monitor_hand (ite true 1000000000 a2_1_start_pickup))
     (>= a2_8_wait (+ a2_1_start_pickup 1))
     (<= a2_9_stop a2_8_wait)
     (<= a2_9_stop a2_5_finish_drop_off)
     (<= a2_9_stop a2_6_term_monitor_hand)
     (<= a2_9_stop a2_7_nospawn_monitor_hand)
     (or (= a2_9_stop a2_8_wait)
         (= a2_9_stop a2_5_finish_drop_off)
         (= a2_9_stop a2_6_term_monitor_hand)
         (= a2_9_stop a2_7_nospawn_monitor_hand))
     (or (not true)
         (>= a2_8_wait a2_5_finish_drop_off)
         (>= a2_8_wait a2_6_term_monitor_hand)
         (>= a2_8_wait a2_5_finish_drop_off))
     (or (= 1000000000 a2_6_term_monitor_hand))
     (>= 1000000000 a2_6_term_monitor_hand)))

; alternative 3 of 20 (it depends on data the checker does not track)
;   #1 start-pickup (line 81, branch p1.body > p2.body): [0, a3_2_start_pickup) (active until a3_3_stop), window 50..50
;   #2 gripper := 'grasp' (line 95, branch p1.body > p2.body): an instant at a3_2_start_pickup, claims gripper
;   #3 finish-pickup (line 81, branch p1.body > p2.body): [a3_2_start_pickup, a3_7_finish_pickup) (active until a3_8_stop), window 50..50
;   #4 goto_point (line 145, branch p1.body > p2.body): [a3_7_finish_pickup, a3_9_goto_point) (active until a3_10_stop), window 1.., claims base.steer+base.throttle
;   #5 start-drop-off (line 81, branch p1.body > p2.body): [a3_9_goto_point, a3_11_start_drop_off) (active until a3_12_stop), window 50..50
;   #6 gripper := 'release' (line 116, branch p1.body > p2.body): an instant at a3_11_start_drop_off, claims gripper
;   #7 finish-drop-off (line 81, branch p1.body > p2.body): [a3_11_start_drop_off, a3_15_finish_drop_off) (active until a3_16_stop), window 50..50
;   #8 wait (line 87, branch p1.body > p2.spawn:monitor-hand): [a3_2_start_pickup, a3_19_wait) (active until a3_20_stop), window 1..
;   #9 speaker := 'I lost the object.' (line 156, branch p1.body): an instant at a3_1_raise, claims speaker
;   the task ends at tick a3_1_raise
(define-fun alt_3 () Bool
 (let ((a!1 (or (= a3_4_tie a3_1_raise)
               (and (> 1000000000 a3_1_raise) (= a3_4_tie (+ a3_1_raise 1)))))
      (a!2 (or (= a3_6_tie a3_1_raise)
               (and (> 1000000000 a3_1_raise) (= a3_6_tie (+ a3_1_raise 1)))))
      (a!3 (or (= a3_13_tie a3_1_raise)
               (and (> 1000000000 a3_1_raise) (= a3_13_tie (+ a3_1_raise 1)))))
      (a!4 (= a3_18_nospawn_monitor_hand
              (ite (and (< a3_2_start_pickup a3_6_tie))
                   1000000000
                   a3_2_start_pickup))))
  (and (>= a3_2_start_pickup (+ 0 50))
       (<= a3_2_start_pickup (+ 0 50))
       (<= a3_3_stop a3_2_start_pickup)
       (<= a3_3_stop a3_1_raise)
       (or (= a3_3_stop a3_2_start_pickup) (= a3_3_stop a3_1_raise))
       a!1
       (<= a3_5_stop (+ a3_2_start_pickup 1))
       (<= a3_5_stop a3_4_tie)
       (or (= a3_5_stop (+ a3_2_start_pickup 1)) (= a3_5_stop a3_4_tie))
       a!2
       (>= a3_7_finish_pickup (+ a3_2_start_pickup 50))
       (<= a3_7_finish_pickup (+ a3_2_start_pickup 50))
       (<= a3_8_stop a3_7_finish_pickup)
       (<= a3_8_stop a3_1_raise)
       (or (= a3_8_stop a3_7_finish_pickup) (= a3_8_stop a3_1_raise))
       (>= a3_9_goto_point (+ a3_7_finish_pickup 1))
       (<= a3_10_stop a3_9_goto_point)
       (<= a3_10_stop a3_1_raise)
       (or (= a3_10_stop a3_9_goto_point) (= a3_10_stop a3_1_raise))
       (>= a3_11_start_drop_off (+ a3_9_goto_point 50))
       (<= a3_11_start_drop_off (+ a3_9_goto_point 50))
       (<= a3_12_stop a3_11_start_drop_off)
       (<= a3_12_stop a3_1_raise)
       (or (= a3_12_stop a3_11_start_drop_off) (= a3_12_stop a3_1_raise))
       a!3
       (<= a3_14_stop (+ a3_11_start_drop_off 1))
       (<= a3_14_stop a3_13_tie)
       (or (= a3_14_stop (+ a3_11_start_drop_off 1)) (= a3_14_stop a3_13_tie))
       (>= a3_15_finish_drop_off (+ a3_11_start_drop_off 50))
       (<= a3_15_finish_drop_off (+ a3_11_start_drop_off 50))
       (<= a3_16_stop a3_15_finish_drop_off)
       (<= a3_16_stop a3_1_raise)
       (or (= a3_16_stop a3_15_finish_drop_off) (= a3_16_stop a3_1_raise))
       (> a3_15_finish_drop_off a3_1_raise)
       a!4
       (>= a3_19_wait (+ a3_2_start_pickup 1))
       (<= a3_20_stop a3_19_wait)
       (<= a3_20_stop a3_17_term_monitor_hand)
       (<= a3_20_stop a3_18_nospawn_monitor_hand)
       (or (= a3_20_stop a3_19_wait)
           (= a3_20_stop a3_17_term_monitor_hand)
           (= a3_20_stop a3_18_nospawn_monitor_hand))
       (and (< a3_2_start_pickup a3_6_tie))
       (= a3_19_wait a3_1_raise)
       (< a3_19_wait a3_17_term_monitor_hand)
       (or (= 1000000000 a3_17_term_monitor_hand))
       (>= 1000000000 a3_17_term_monitor_hand))))

; alternative 4 of 20 (it depends on data the checker does not track)
;   #1 start-pickup (line 81, branch p1.body > p2.body): [0, a4_1_start_pickup), window 50..50
;   #2 gripper := 'grasp' (line 95, branch p1.body > p2.body): an instant at a4_1_start_pickup, claims gripper
;   #3 finish-pickup (line 81, branch p1.body > p2.body): [a4_1_start_pickup, a4_2_finish_pickup), window 50..50
;   #4 goto_point (line 145, branch p1.body > p2.body): [a4_2_finish_pickup, a4_3_goto_point), window 1.., claims base.steer+base.throttle
;   #5 start-drop-off (line 81, branch p1.body > p2.body): [a4_3_goto_point, a4_4_start_drop_off), window 50..50
;   #6 gripper := 'release' (line 116, branch p1.body > p2.body): an instant at a4_4_start_drop_off, claims gripper
;   #7 finish-drop-off (line 81, branch p1.body > p2.body): [a4_4_start_drop_off, a4_5_finish_drop_off), window 50..50
;   #8 wait (line 87, branch p1.body > p2.spawn:monitor-hand): [a4_1_start_pickup, a4_8_wait) (active until a4_9_stop), window 1..
;   the task ends at tick a4_5_finish_drop_off
(define-fun alt_4 () Bool
 (and (>= a4_1_start_pickup (+ 0 50))
     (<= a4_1_start_pickup (+ 0 50))
     (>= a4_2_finish_pickup (+ a4_1_start_pickup 50))
     (<= a4_2_finish_pickup (+ a4_1_start_pickup 50))
     (>= a4_3_goto_point (+ a4_2_finish_pickup 1))
     (>= a4_4_start_drop_off (+ a4_3_goto_point 50))
     (<= a4_4_start_drop_off (+ a4_3_goto_point 50))
     (>= a4_5_finish_drop_off (+ a4_4_start_drop_off 50))
     (<= a4_5_finish_drop_off (+ a4_4_start_drop_off 50))
     (= a4_7_nospawn_monitor_hand (ite true 1000000000 a4_1_start_pickup))
     (>= a4_8_wait (+ a4_1_start_pickup 1))
     (<= a4_9_stop a4_8_wait)
     (<= a4_9_stop a4_5_finish_drop_off)
     (<= a4_9_stop a4_6_term_monitor_hand)
     (<= a4_9_stop a4_7_nospawn_monitor_hand)
     (or (= a4_9_stop a4_8_wait)
         (= a4_9_stop a4_5_finish_drop_off)
         (= a4_9_stop a4_6_term_monitor_hand)
         (= a4_9_stop a4_7_nospawn_monitor_hand))
     (or (not true)
         (>= a4_8_wait a4_5_finish_drop_off)
         (>= a4_8_wait a4_6_term_monitor_hand)
         (>= a4_8_wait a4_5_finish_drop_off))
     (or (= 1000000000 a4_6_term_monitor_hand))
     (>= 1000000000 a4_6_term_monitor_hand)))

; alternative 5 of 20 (it depends on data the checker does not track)
;   #1 start-pickup (line 81, branch p1.body > p2.body): [0, a5_2_start_pickup) (active until a5_3_stop), window 50..50
;   #2 gripper := 'grasp' (line 95, branch p1.body > p2.body): an instant at a5_2_start_pickup, claims gripper
;   #3 finish-pickup (line 81, branch p1.body > p2.body): [a5_2_start_pickup, a5_7_finish_pickup) (active until a5_8_stop), window 50..50
;   #4 goto_point (line 145, branch p1.body > p2.body): [a5_7_finish_pickup, a5_9_goto_point) (active until a5_10_stop), window 1.., claims base.steer+base.throttle
;   #5 start-drop-off (line 81, branch p1.body > p2.body): [a5_9_goto_point, a5_11_start_drop_off) (active until a5_12_stop), window 50..50
;   #6 gripper := 'release' (line 116, branch p1.body > p2.body): an instant at a5_11_start_drop_off, claims gripper
;   #7 finish-drop-off (line 81, branch p1.body > p2.body): [a5_11_start_drop_off, a5_15_finish_drop_off) (active until a5_16_stop), window 50..50
;   #8 wait (line 87, branch p1.body > p2.spawn:monitor-hand): [a5_2_start_pickup, a5_19_wait) (active until a5_20_stop), window 1..
;   #9 speaker := 'I lost the object.' (line 156, branch p1.body): an instant at a5_1_raise, claims speaker
;   the task ends at tick a5_1_raise
(define-fun alt_5 () Bool
 (let ((a!1 (or (= a5_4_tie a5_1_raise)
               (and (> 1000000000 a5_1_raise) (= a5_4_tie (+ a5_1_raise 1)))))
      (a!2 (or (= a5_6_tie a5_1_raise)
               (and (> 1000000000 a5_1_raise) (= a5_6_tie (+ a5_1_raise 1)))))
      (a!3 (or (= a5_13_tie a5_1_raise)
               (and (> 1000000000 a5_1_raise) (= a5_13_tie (+ a5_1_raise 1)))))
      (a!4 (= a5_18_nospawn_monitor_hand
              (ite (and (< a5_2_start_pickup a5_6_tie))
                   1000000000
                   a5_2_start_pickup))))
  (and (>= a5_2_start_pickup (+ 0 50))
       (<= a5_2_start_pickup (+ 0 50))
       (<= a5_3_stop a5_2_start_pickup)
       (<= a5_3_stop a5_1_raise)
       (or (= a5_3_stop a5_2_start_pickup) (= a5_3_stop a5_1_raise))
       a!1
       (<= a5_5_stop (+ a5_2_start_pickup 1))
       (<= a5_5_stop a5_4_tie)
       (or (= a5_5_stop (+ a5_2_start_pickup 1)) (= a5_5_stop a5_4_tie))
       a!2
       (>= a5_7_finish_pickup (+ a5_2_start_pickup 50))
       (<= a5_7_finish_pickup (+ a5_2_start_pickup 50))
       (<= a5_8_stop a5_7_finish_pickup)
       (<= a5_8_stop a5_1_raise)
       (or (= a5_8_stop a5_7_finish_pickup) (= a5_8_stop a5_1_raise))
       (>= a5_9_goto_point (+ a5_7_finish_pickup 1))
       (<= a5_10_stop a5_9_goto_point)
       (<= a5_10_stop a5_1_raise)
       (or (= a5_10_stop a5_9_goto_point) (= a5_10_stop a5_1_raise))
       (>= a5_11_start_drop_off (+ a5_9_goto_point 50))
       (<= a5_11_start_drop_off (+ a5_9_goto_point 50))
       (<= a5_12_stop a5_11_start_drop_off)
       (<= a5_12_stop a5_1_raise)
       (or (= a5_12_stop a5_11_start_drop_off) (= a5_12_stop a5_1_raise))
       a!3
       (<= a5_14_stop (+ a5_11_start_drop_off 1))
       (<= a5_14_stop a5_13_tie)
       (or (= a5_14_stop (+ a5_11_start_drop_off 1)) (= a5_14_stop a5_13_tie))
       (>= a5_15_finish_drop_off (+ a5_11_start_drop_off 50))
       (<= a5_15_finish_drop_off (+ a5_11_start_drop_off 50))
       (<= a5_16_stop a5_15_finish_drop_off)
       (<= a5_16_stop a5_1_raise)
       (or (= a5_16_stop a5_15_finish_drop_off) (= a5_16_stop a5_1_raise))
       (> a5_15_finish_drop_off a5_1_raise)
       a!4
       (>= a5_19_wait (+ a5_2_start_pickup 1))
       (<= a5_20_stop a5_19_wait)
       (<= a5_20_stop a5_17_term_monitor_hand)
       (<= a5_20_stop a5_18_nospawn_monitor_hand)
       (or (= a5_20_stop a5_19_wait)
           (= a5_20_stop a5_17_term_monitor_hand)
           (= a5_20_stop a5_18_nospawn_monitor_hand))
       (and (< a5_2_start_pickup a5_6_tie))
       (= a5_19_wait a5_1_raise)
       (< a5_19_wait a5_17_term_monitor_hand)
       (or (= 1000000000 a5_17_term_monitor_hand))
       (>= 1000000000 a5_17_term_monitor_hand))))

; alternative 6 of 20 (it depends on data the checker does not track)
;   #1 start-pickup (line 81, branch p1.body > p2.body): [0, a6_1_start_pickup), window 50..50
;   #2 gripper := 'grasp' (line 95, branch p1.body > p2.body): an instant at a6_1_start_pickup, claims gripper
;   #3 finish-pickup (line 81, branch p1.body > p2.body): [a6_1_start_pickup, a6_2_finish_pickup), window 50..50
;   #4 goto_point (line 145, branch p1.body > p2.body): [a6_2_finish_pickup, a6_3_goto_point), window 1.., claims base.steer+base.throttle
;   #5 start-drop-off (line 81, branch p1.body > p2.body): [a6_3_goto_point, a6_4_start_drop_off), window 50..50
;   #6 gripper := 'release' (line 105, branch p1.body > p2.body): an instant at a6_4_start_drop_off, claims gripper
;   #7 finish-drop-off (line 81, branch p1.body > p2.body): [a6_4_start_drop_off, a6_5_finish_drop_off), window 50..50
;   #8 wait (line 87, branch p1.body > p2.spawn:monitor-hand): [a6_1_start_pickup, a6_8_wait) (active until a6_9_stop), window 1..
;   the task ends at tick a6_5_finish_drop_off
(define-fun alt_6 () Bool
 (and (>= a6_1_start_pickup (+ 0 50))
     (<= a6_1_start_pickup (+ 0 50))
     (>= a6_2_finish_pickup (+ a6_1_start_pickup 50))
     (<= a6_2_finish_pickup (+ a6_1_start_pickup 50))
     (>= a6_3_goto_point (+ a6_2_finish_pickup 1))
     (>= a6_4_start_drop_off (+ a6_3_goto_point 50))
     (<= a6_4_start_drop_off (+ a6_3_goto_point 50))
     (>= a6_5_finish_drop_off (+ a6_4_start_drop_off 50))
     (<= a6_5_finish_drop_off (+ a6_4_start_drop_off 50))
     (= a6_7_nospawn_monitor_hand (ite true 1000000000 a6_1_start_pickup))
     (>= a6_8_wait (+ a6_1_start_pickup 1))
     (<= a6_9_stop a6_8_wait)
     (<= a6_9_stop a6_5_finish_drop_off)
     (<= a6_9_stop a6_6_term_monitor_hand)
     (<= a6_9_stop a6_7_nospawn_monitor_hand)
     (or (= a6_9_stop a6_8_wait)
         (= a6_9_stop a6_5_finish_drop_off)
         (= a6_9_stop a6_6_term_monitor_hand)
         (= a6_9_stop a6_7_nospawn_monitor_hand))
     (or (not true)
         (>= a6_8_wait a6_5_finish_drop_off)
         (>= a6_8_wait a6_6_term_monitor_hand)
         (>= a6_8_wait a6_5_finish_drop_off))
     (or (= 1000000000 a6_6_term_monitor_hand))
     (>= 1000000000 a6_6_term_monitor_hand)))

; alternative 7 of 20 (it depends on data the checker does not track)
;   #1 start-pickup (line 81, branch p1.body > p2.body): [0, a7_2_start_pickup) (active until a7_3_stop), window 50..50
;   #2 gripper := 'grasp' (line 95, branch p1.body > p2.body): an instant at a7_2_start_pickup, claims gripper
;   #3 finish-pickup (line 81, branch p1.body > p2.body): [a7_2_start_pickup, a7_7_finish_pickup) (active until a7_8_stop), window 50..50
;   #4 goto_point (line 145, branch p1.body > p2.body): [a7_7_finish_pickup, a7_9_goto_point) (active until a7_10_stop), window 1.., claims base.steer+base.throttle
;   #5 start-drop-off (line 81, branch p1.body > p2.body): [a7_9_goto_point, a7_11_start_drop_off) (active until a7_12_stop), window 50..50
;   #6 gripper := 'release' (line 105, branch p1.body > p2.body): an instant at a7_11_start_drop_off, claims gripper
;   #7 finish-drop-off (line 81, branch p1.body > p2.body): [a7_11_start_drop_off, a7_15_finish_drop_off) (active until a7_16_stop), window 50..50
;   #8 wait (line 87, branch p1.body > p2.spawn:monitor-hand): [a7_2_start_pickup, a7_19_wait) (active until a7_20_stop), window 1..
;   #9 speaker := 'I lost the object.' (line 156, branch p1.body): an instant at a7_1_raise, claims speaker
;   the task ends at tick a7_1_raise
(define-fun alt_7 () Bool
 (let ((a!1 (or (= a7_4_tie a7_1_raise)
               (and (> 1000000000 a7_1_raise) (= a7_4_tie (+ a7_1_raise 1)))))
      (a!2 (or (= a7_6_tie a7_1_raise)
               (and (> 1000000000 a7_1_raise) (= a7_6_tie (+ a7_1_raise 1)))))
      (a!3 (or (= a7_13_tie a7_1_raise)
               (and (> 1000000000 a7_1_raise) (= a7_13_tie (+ a7_1_raise 1)))))
      (a!4 (= a7_18_nospawn_monitor_hand
              (ite (and (< a7_2_start_pickup a7_6_tie))
                   1000000000
                   a7_2_start_pickup))))
  (and (>= a7_2_start_pickup (+ 0 50))
       (<= a7_2_start_pickup (+ 0 50))
       (<= a7_3_stop a7_2_start_pickup)
       (<= a7_3_stop a7_1_raise)
       (or (= a7_3_stop a7_2_start_pickup) (= a7_3_stop a7_1_raise))
       a!1
       (<= a7_5_stop (+ a7_2_start_pickup 1))
       (<= a7_5_stop a7_4_tie)
       (or (= a7_5_stop (+ a7_2_start_pickup 1)) (= a7_5_stop a7_4_tie))
       a!2
       (>= a7_7_finish_pickup (+ a7_2_start_pickup 50))
       (<= a7_7_finish_pickup (+ a7_2_start_pickup 50))
       (<= a7_8_stop a7_7_finish_pickup)
       (<= a7_8_stop a7_1_raise)
       (or (= a7_8_stop a7_7_finish_pickup) (= a7_8_stop a7_1_raise))
       (>= a7_9_goto_point (+ a7_7_finish_pickup 1))
       (<= a7_10_stop a7_9_goto_point)
       (<= a7_10_stop a7_1_raise)
       (or (= a7_10_stop a7_9_goto_point) (= a7_10_stop a7_1_raise))
       (>= a7_11_start_drop_off (+ a7_9_goto_point 50))
       (<= a7_11_start_drop_off (+ a7_9_goto_point 50))
       (<= a7_12_stop a7_11_start_drop_off)
       (<= a7_12_stop a7_1_raise)
       (or (= a7_12_stop a7_11_start_drop_off) (= a7_12_stop a7_1_raise))
       a!3
       (<= a7_14_stop (+ a7_11_start_drop_off 1))
       (<= a7_14_stop a7_13_tie)
       (or (= a7_14_stop (+ a7_11_start_drop_off 1)) (= a7_14_stop a7_13_tie))
       (>= a7_15_finish_drop_off (+ a7_11_start_drop_off 50))
       (<= a7_15_finish_drop_off (+ a7_11_start_drop_off 50))
       (<= a7_16_stop a7_15_finish_drop_off)
       (<= a7_16_stop a7_1_raise)
       (or (= a7_16_stop a7_15_finish_drop_off) (= a7_16_stop a7_1_raise))
       (> a7_15_finish_drop_off a7_1_raise)
       a!4
       (>= a7_19_wait (+ a7_2_start_pickup 1))
       (<= a7_20_stop a7_19_wait)
       (<= a7_20_stop a7_17_term_monitor_hand)
       (<= a7_20_stop a7_18_nospawn_monitor_hand)
       (or (= a7_20_stop a7_19_wait)
           (= a7_20_stop a7_17_term_monitor_hand)
           (= a7_20_stop a7_18_nospawn_monitor_hand))
       (and (< a7_2_start_pickup a7_6_tie))
       (= a7_19_wait a7_1_raise)
       (< a7_19_wait a7_17_term_monitor_hand)
       (or (= 1000000000 a7_17_term_monitor_hand))
       (>= 1000000000 a7_17_term_monitor_hand))))

; alternative 8 of 20 (it depends on data the checker does not track)
;   #1 start-pickup (line 81, branch p1.body > p2.body): [0, a8_1_start_pickup), window 50..50
;   #2 gripper := 'grasp' (line 95, branch p1.body > p2.body): an instant at a8_1_start_pickup, claims gripper
;   #3 finish-pickup (line 81, branch p1.body > p2.body): [a8_1_start_pickup, a8_2_finish_pickup), window 50..50
;   #4 goto_point (line 145, branch p1.body > p2.body): [a8_2_finish_pickup, a8_3_goto_point), window 1.., claims base.steer+base.throttle
;   #5 start-drop-off (line 81, branch p1.body > p2.body): [a8_3_goto_point, a8_4_start_drop_off), window 50..50
;   #6 gripper := 'release' (line 105, branch p1.body > p2.body): an instant at a8_4_start_drop_off, claims gripper
;   #7 finish-drop-off (line 81, branch p1.body > p2.body): [a8_4_start_drop_off, a8_5_finish_drop_off), window 50..50
;   #8 wait (line 87, branch p1.body > p2.spawn:monitor-hand): [a8_1_start_pickup, a8_8_wait) (active until a8_9_stop), window 1..
;   the task ends at tick a8_5_finish_drop_off
(define-fun alt_8 () Bool
 (and (>= a8_1_start_pickup (+ 0 50))
     (<= a8_1_start_pickup (+ 0 50))
     (>= a8_2_finish_pickup (+ a8_1_start_pickup 50))
     (<= a8_2_finish_pickup (+ a8_1_start_pickup 50))
     (>= a8_3_goto_point (+ a8_2_finish_pickup 1))
     (>= a8_4_start_drop_off (+ a8_3_goto_point 50))
     (<= a8_4_start_drop_off (+ a8_3_goto_point 50))
     (>= a8_5_finish_drop_off (+ a8_4_start_drop_off 50))
     (<= a8_5_finish_drop_off (+ a8_4_start_drop_off 50))
     (= a8_7_nospawn_monitor_hand (ite true 1000000000 a8_1_start_pickup))
     (>= a8_8_wait (+ a8_1_start_pickup 1))
     (<= a8_9_stop a8_8_wait)
     (<= a8_9_stop a8_5_finish_drop_off)
     (<= a8_9_stop a8_6_term_monitor_hand)
     (<= a8_9_stop a8_7_nospawn_monitor_hand)
     (or (= a8_9_stop a8_8_wait)
         (= a8_9_stop a8_5_finish_drop_off)
         (= a8_9_stop a8_6_term_monitor_hand)
         (= a8_9_stop a8_7_nospawn_monitor_hand))
     (or (not true)
         (>= a8_8_wait a8_5_finish_drop_off)
         (>= a8_8_wait a8_6_term_monitor_hand)
         (>= a8_8_wait a8_5_finish_drop_off))
     (=> (and true (> a8_4_start_drop_off a8_1_start_pickup))
         (<= a8_6_term_monitor_hand a8_4_start_drop_off))
     (or (= 1000000000 a8_6_term_monitor_hand)
         (and true
              (= a8_6_term_monitor_hand a8_4_start_drop_off)
              (>= a8_4_start_drop_off a8_1_start_pickup)))
     (>= 1000000000 a8_6_term_monitor_hand)))

; alternative 9 of 20 (it depends on data the checker does not track)
;   #1 start-pickup (line 81, branch p1.body > p2.body): [0, a9_2_start_pickup) (active until a9_3_stop), window 50..50
;   #2 gripper := 'grasp' (line 95, branch p1.body > p2.body): an instant at a9_2_start_pickup, claims gripper
;   #3 finish-pickup (line 81, branch p1.body > p2.body): [a9_2_start_pickup, a9_7_finish_pickup) (active until a9_8_stop), window 50..50
;   #4 goto_point (line 145, branch p1.body > p2.body): [a9_7_finish_pickup, a9_9_goto_point) (active until a9_10_stop), window 1.., claims base.steer+base.throttle
;   #5 start-drop-off (line 81, branch p1.body > p2.body): [a9_9_goto_point, a9_11_start_drop_off) (active until a9_12_stop), window 50..50
;   #6 gripper := 'release' (line 105, branch p1.body > p2.body): an instant at a9_11_start_drop_off, claims gripper
;   #7 finish-drop-off (line 81, branch p1.body > p2.body): [a9_11_start_drop_off, a9_16_finish_drop_off) (active until a9_17_stop), window 50..50
;   #8 wait (line 87, branch p1.body > p2.spawn:monitor-hand): [a9_2_start_pickup, a9_20_wait) (active until a9_21_stop), window 1..
;   #9 speaker := 'I lost the object.' (line 156, branch p1.body): an instant at a9_1_raise, claims speaker
;   the task ends at tick a9_1_raise
(define-fun alt_9 () Bool
 (let ((a!1 (or (= a9_4_tie a9_1_raise)
               (and (> 1000000000 a9_1_raise) (= a9_4_tie (+ a9_1_raise 1)))))
      (a!2 (or (= a9_6_tie a9_1_raise)
               (and (> 1000000000 a9_1_raise) (= a9_6_tie (+ a9_1_raise 1)))))
      (a!3 (or (= a9_13_tie a9_1_raise)
               (and (> 1000000000 a9_1_raise) (= a9_13_tie (+ a9_1_raise 1)))))
      (a!4 (or (= a9_15_tie a9_1_raise)
               (and (> 1000000000 a9_1_raise) (= a9_15_tie (+ a9_1_raise 1)))))
      (a!5 (= a9_19_nospawn_monitor_hand
              (ite (and (< a9_2_start_pickup a9_6_tie))
                   1000000000
                   a9_2_start_pickup)))
      (a!6 (=> (and (and (< a9_11_start_drop_off a9_15_tie))
                    (> a9_11_start_drop_off a9_2_start_pickup))
               (<= a9_18_term_monitor_hand a9_11_start_drop_off)))
      (a!7 (or (= 1000000000 a9_18_term_monitor_hand)
               (and (and (< a9_11_start_drop_off a9_15_tie))
                    (= a9_18_term_monitor_hand a9_11_start_drop_off)
                    (>= a9_11_start_drop_off a9_2_start_pickup)))))
  (and (>= a9_2_start_pickup (+ 0 50))
       (<= a9_2_start_pickup (+ 0 50))
       (<= a9_3_stop a9_2_start_pickup)
       (<= a9_3_stop a9_1_raise)
       (or (= a9_3_stop a9_2_start_pickup) (= a9_3_stop a9_1_raise))
       a!1
       (<= a9_5_stop (+ a9_2_start_pickup 1))
       (<= a9_5_stop a9_4_tie)
       (or (= a9_5_stop (+ a9_2_start_pickup 1)) (= a9_5_stop a9_4_tie))
       a!2
       (>= a9_7_finish_pickup (+ a9_2_start_pickup 50))
       (<= a9_7_finish_pickup (+ a9_2_start_pickup 50))
       (<= a9_8_stop a9_7_finish_pickup)
       (<= a9_8_stop a9_1_raise)
       (or (= a9_8_stop a9_7_finish_pickup) (= a9_8_stop a9_1_raise))
       (>= a9_9_goto_point (+ a9_7_finish_pickup 1))
       (<= a9_10_stop a9_9_goto_point)
       (<= a9_10_stop a9_1_raise)
       (or (= a9_10_stop a9_9_goto_point) (= a9_10_stop a9_1_raise))
       (>= a9_11_start_drop_off (+ a9_9_goto_point 50))
       (<= a9_11_start_drop_off (+ a9_9_goto_point 50))
       (<= a9_12_stop a9_11_start_drop_off)
       (<= a9_12_stop a9_1_raise)
       (or (= a9_12_stop a9_11_start_drop_off) (= a9_12_stop a9_1_raise))
       a!3
       (<= a9_14_stop (+ a9_11_start_drop_off 1))
       (<= a9_14_stop a9_13_tie)
       (or (= a9_14_stop (+ a9_11_start_drop_off 1)) (= a9_14_stop a9_13_tie))
       a!4
       (>= a9_16_finish_drop_off (+ a9_11_start_drop_off 50))
       (<= a9_16_finish_drop_off (+ a9_11_start_drop_off 50))
       (<= a9_17_stop a9_16_finish_drop_off)
       (<= a9_17_stop a9_1_raise)
       (or (= a9_17_stop a9_16_finish_drop_off) (= a9_17_stop a9_1_raise))
       (> a9_16_finish_drop_off a9_1_raise)
       a!5
       (>= a9_20_wait (+ a9_2_start_pickup 1))
       (<= a9_21_stop a9_20_wait)
       (<= a9_21_stop a9_18_term_monitor_hand)
       (<= a9_21_stop a9_19_nospawn_monitor_hand)
       (or (= a9_21_stop a9_20_wait)
           (= a9_21_stop a9_18_term_monitor_hand)
           (= a9_21_stop a9_19_nospawn_monitor_hand))
       (and (< a9_2_start_pickup a9_6_tie))
       (= a9_20_wait a9_1_raise)
       (< a9_20_wait a9_18_term_monitor_hand)
       a!6
       a!7
       (>= 1000000000 a9_18_term_monitor_hand))))

; alternative 10 of 20 (it depends on data the checker does not track)
;   #1 start-pickup (line 81, branch p1.body > p2.body): [0, a10_1_start_pickup), window 50..50
;   #2 gripper := 'grasp' (line 95, branch p1.body > p2.body): an instant at a10_1_start_pickup, claims gripper
;   #3 finish-pickup (line 81, branch p1.body > p2.body): [a10_1_start_pickup, a10_2_finish_pickup), window 50..50
;   #4 goto_point((2.0, 0.5)) (line 145, branch p1.body > p2.body): [a10_2_finish_pickup, a10_3_goto_point__2_0__0_5__), window 1.., claims base.steer+base.throttle
;   #5 start-drop-off (line 81, branch p1.body > p2.body): [a10_3_goto_point__2_0__0_5__, a10_4_start_drop_off), window 50..50
;   #6 gripper := 'release' (line 116, branch p1.body > p2.body): an instant at a10_4_start_drop_off, claims gripper
;   #7 finish-drop-off (line 81, branch p1.body > p2.body): [a10_4_start_drop_off, a10_5_finish_drop_off), window 50..50
;   #8 wait (line 87, branch p1.body > p2.spawn:monitor-hand): [a10_1_start_pickup, a10_8_wait) (active until a10_9_stop), window 1..
;   the task ends at tick a10_5_finish_drop_off
(define-fun alt_10 () Bool
 (and (>= a10_1_start_pickup (+ 0 50))
     (<= a10_1_start_pickup (+ 0 50))
     (>= a10_2_finish_pickup (+ a10_1_start_pickup 50))
     (<= a10_2_finish_pickup (+ a10_1_start_pickup 50))
     (>= a10_3_goto_point__2_0__0_5__ (+ a10_2_finish_pickup 1))
     (>= a10_4_start_drop_off (+ a10_3_goto_point__2_0__0_5__ 50))
     (<= a10_4_start_drop_off (+ a10_3_goto_point__2_0__0_5__ 50))
     (>= a10_5_finish_drop_off (+ a10_4_start_drop_off 50))
     (<= a10_5_finish_drop_off (+ a10_4_start_drop_off 50))
     (= a10_7_nospawn_monitor_hand (ite true 1000000000 a10_1_start_pickup))
     (>= a10_8_wait (+ a10_1_start_pickup 1))
     (<= a10_9_stop a10_8_wait)
     (<= a10_9_stop a10_5_finish_drop_off)
     (<= a10_9_stop a10_6_term_monitor_hand)
     (<= a10_9_stop a10_7_nospawn_monitor_hand)
     (or (= a10_9_stop a10_8_wait)
         (= a10_9_stop a10_5_finish_drop_off)
         (= a10_9_stop a10_6_term_monitor_hand)
         (= a10_9_stop a10_7_nospawn_monitor_hand))
     (or (not true)
         (>= a10_8_wait a10_5_finish_drop_off)
         (>= a10_8_wait a10_6_term_monitor_hand)
         (>= a10_8_wait a10_5_finish_drop_off))
     (or (= 1000000000 a10_6_term_monitor_hand))
     (>= 1000000000 a10_6_term_monitor_hand)))

; alternative 11 of 20 (it depends on data the checker does not track)
;   #1 start-pickup (line 81, branch p1.body > p2.body): [0, a11_2_start_pickup) (active until a11_3_stop), window 50..50
;   #2 gripper := 'grasp' (line 95, branch p1.body > p2.body): an instant at a11_2_start_pickup, claims gripper
;   #3 finish-pickup (line 81, branch p1.body > p2.body): [a11_2_start_pickup, a11_7_finish_pickup) (active until a11_8_stop), window 50..50
;   #4 goto_point((2.0, 0.5)) (line 145, branch p1.body > p2.body): [a11_7_finish_pickup, a11_9_goto_point__2_0__0_5__) (active until a11_10_stop), window 1.., claims base.steer+base.throttle
;   #5 start-drop-off (line 81, branch p1.body > p2.body): [a11_9_goto_point__2_0__0_5__, a11_11_start_drop_off) (active until a11_12_stop), window 50..50
;   #6 gripper := 'release' (line 116, branch p1.body > p2.body): an instant at a11_11_start_drop_off, claims gripper
;   #7 finish-drop-off (line 81, branch p1.body > p2.body): [a11_11_start_drop_off, a11_15_finish_drop_off) (active until a11_16_stop), window 50..50
;   #8 wait (line 87, branch p1.body > p2.spawn:monitor-hand): [a11_2_start_pickup, a11_19_wait) (active until a11_20_stop), window 1..
;   #9 speaker := 'I lost the object.' (line 156, branch p1.body): an instant at a11_1_raise, claims speaker
;   the task ends at tick a11_1_raise
(define-fun alt_11 () Bool
 (let ((a!1 (or (= a11_4_tie a11_1_raise)
               (and (> 1000000000 a11_1_raise) (= a11_4_tie (+ a11_1_raise 1)))))
      (a!2 (or (= a11_6_tie a11_1_raise)
               (and (> 1000000000 a11_1_raise) (= a11_6_tie (+ a11_1_raise 1)))))
      (a!3 (or (= a11_13_tie a11_1_raise)
               (and (> 1000000000 a11_1_raise) (= a11_13_tie (+ a11_1_raise 1)))))
      (a!4 (= a11_18_nospawn_monitor_hand
              (ite (and (< a11_2_start_pickup a11_6_tie))
                   1000000000
                   a11_2_start_pickup))))
  (and (>= a11_2_start_pickup (+ 0 50))
       (<= a11_2_start_pickup (+ 0 50))
       (<= a11_3_stop a11_2_start_pickup)
       (<= a11_3_stop a11_1_raise)
       (or (= a11_3_stop a11_2_start_pickup) (= a11_3_stop a11_1_raise))
       a!1
       (<= a11_5_stop (+ a11_2_start_pickup 1))
       (<= a11_5_stop a11_4_tie)
       (or (= a11_5_stop (+ a11_2_start_pickup 1)) (= a11_5_stop a11_4_tie))
       a!2
       (>= a11_7_finish_pickup (+ a11_2_start_pickup 50))
       (<= a11_7_finish_pickup (+ a11_2_start_pickup 50))
       (<= a11_8_stop a11_7_finish_pickup)
       (<= a11_8_stop a11_1_raise)
       (or (= a11_8_stop a11_7_finish_pickup) (= a11_8_stop a11_1_raise))
       (>= a11_9_goto_point__2_0__0_5__ (+ a11_7_finish_pickup 1))
       (<= a11_10_stop a11_9_goto_point__2_0__0_5__)
       (<= a11_10_stop a11_1_raise)
       (or (= a11_10_stop a11_9_goto_point__2_0__0_5__)
           (= a11_10_stop a11_1_raise))
       (>= a11_11_start_drop_off (+ a11_9_goto_point__2_0__0_5__ 50))
       (<= a11_11_start_drop_off (+ a11_9_goto_point__2_0__0_5__ 50))
       (<= a11_12_stop a11_11_start_drop_off)
       (<= a11_12_stop a11_1_raise)
       (or (= a11_12_stop a11_11_start_drop_off) (= a11_12_stop a11_1_raise))
       a!3
       (<= a11_14_stop (+ a11_11_start_drop_off 1))
       (<= a11_14_stop a11_13_tie)
       (or (= a11_14_stop (+ a11_11_start_drop_off 1))
           (= a11_14_stop a11_13_tie))
       (>= a11_15_finish_drop_off (+ a11_11_start_drop_off 50))
       (<= a11_15_finish_drop_off (+ a11_11_start_drop_off 50))
       (<= a11_16_stop a11_15_finish_drop_off)
       (<= a11_16_stop a11_1_raise)
       (or (= a11_16_stop a11_15_finish_drop_off) (= a11_16_stop a11_1_raise))
       (> a11_15_finish_drop_off a11_1_raise)
       a!4
       (>= a11_19_wait (+ a11_2_start_pickup 1))
       (<= a11_20_stop a11_19_wait)
       (<= a11_20_stop a11_17_term_monitor_hand)
       (<= a11_20_stop a11_18_nospawn_monitor_hand)
       (or (= a11_20_stop a11_19_wait)
           (= a11_20_stop a11_17_term_monitor_hand)
           (= a11_20_stop a11_18_nospawn_monitor_hand))
       (and (< a11_2_start_pickup a11_6_tie))
       (= a11_19_wait a11_1_raise)
       (< a11_19_wait a11_17_term_monitor_hand)
       (or (= 1000000000 a11_17_term_monitor_hand))
       (>= 1000000000 a11_17_term_monitor_hand))))

; alternative 12 of 20 (it depends on data the checker does not track)
;   #1 start-pickup (line 81, branch p1.body > p2.body): [0, a12_1_start_pickup), window 50..50
;   #2 gripper := 'grasp' (line 95, branch p1.body > p2.body): an instant at a12_1_start_pickup, claims gripper
;   #3 finish-pickup (line 81, branch p1.body > p2.body): [a12_1_start_pickup, a12_2_finish_pickup), window 50..50
;   #4 goto_point((2.0, 0.5)) (line 145, branch p1.body > p2.body): [a12_2_finish_pickup, a12_3_goto_point__2_0__0_5__), window 1.., claims base.steer+base.throttle
;   #5 start-drop-off (line 81, branch p1.body > p2.body): [a12_3_goto_point__2_0__0_5__, a12_4_start_drop_off), window 50..50
;   #6 gripper := 'release' (line 116, branch p1.body > p2.body): an instant at a12_4_start_drop_off, claims gripper
;   #7 finish-drop-off (line 81, branch p1.body > p2.body): [a12_4_start_drop_off, a12_5_finish_drop_off), window 50..50
;   #8 wait (line 87, branch p1.body > p2.spawn:monitor-hand): [a12_1_start_pickup, a12_8_wait) (active until a12_9_stop), window 1..
;   the task ends at tick a12_5_finish_drop_off
(define-fun alt_12 () Bool
 (and (>= a12_1_start_pickup (+ 0 50))
     (<= a12_1_start_pickup (+ 0 50))
     (>= a12_2_finish_pickup (+ a12_1_start_pickup 50))
     (<= a12_2_finish_pickup (+ a12_1_start_pickup 50))
     (>= a12_3_goto_point__2_0__0_5__ (+ a12_2_finish_pickup 1))
     (>= a12_4_start_drop_off (+ a12_3_goto_point__2_0__0_5__ 50))
     (<= a12_4_start_drop_off (+ a12_3_goto_point__2_0__0_5__ 50))
     (>= a12_5_finish_drop_off (+ a12_4_start_drop_off 50))
     (<= a12_5_finish_drop_off (+ a12_4_start_drop_off 50))
     (= a12_7_nospawn_monitor_hand (ite true 1000000000 a12_1_start_pickup))
     (>= a12_8_wait (+ a12_1_start_pickup 1))
     (<= a12_9_stop a12_8_wait)
     (<= a12_9_stop a12_5_finish_drop_off)
     (<= a12_9_stop a12_6_term_monitor_hand)
     (<= a12_9_stop a12_7_nospawn_monitor_hand)
     (or (= a12_9_stop a12_8_wait)
         (= a12_9_stop a12_5_finish_drop_off)
         (= a12_9_stop a12_6_term_monitor_hand)
         (= a12_9_stop a12_7_nospawn_monitor_hand))
     (or (not true)
         (>= a12_8_wait a12_5_finish_drop_off)
         (>= a12_8_wait a12_6_term_monitor_hand)
         (>= a12_8_wait a12_5_finish_drop_off))
     (or (= 1000000000 a12_6_term_monitor_hand))
     (>= 1000000000 a12_6_term_monitor_hand)))

; alternative 13 of 20 (it depends on data the checker does not track)
;   #1 start-pickup (line 81, branch p1.body > p2.body): [0, a13_2_start_pickup) (active until a13_3_stop), window 50..50
;   #2 gripper := 'grasp' (line 95, branch p1.body > p2.body): an instant at a13_2_start_pickup, claims gripper
;   #3 finish-pickup (line 81, branch p1.body > p2.body): [a13_2_start_pickup, a13_7_finish_pickup) (active until a13_8_stop), window 50..50
;   #4 goto_point((2.0, 0.5)) (line 145, branch p1.body > p2.body): [a13_7_finish_pickup, a13_9_goto_point__2_0__0_5__) (active until a13_10_stop), window 1.., claims base.steer+base.throttle
;   #5 start-drop-off (line 81, branch p1.body > p2.body): [a13_9_goto_point__2_0__0_5__, a13_11_start_drop_off) (active until a13_12_stop), window 50..50
;   #6 gripper := 'release' (line 116, branch p1.body > p2.body): an instant at a13_11_start_drop_off, claims gripper
;   #7 finish-drop-off (line 81, branch p1.body > p2.body): [a13_11_start_drop_off, a13_15_finish_drop_off) (active until a13_16_stop), window 50..50
;   #8 wait (line 87, branch p1.body > p2.spawn:monitor-hand): [a13_2_start_pickup, a13_19_wait) (active until a13_20_stop), window 1..
;   #9 speaker := 'I lost the object.' (line 156, branch p1.body): an instant at a13_1_raise, claims speaker
;   the task ends at tick a13_1_raise
(define-fun alt_13 () Bool
 (let ((a!1 (or (= a13_4_tie a13_1_raise)
               (and (> 1000000000 a13_1_raise) (= a13_4_tie (+ a13_1_raise 1)))))
      (a!2 (or (= a13_6_tie a13_1_raise)
               (and (> 1000000000 a13_1_raise) (= a13_6_tie (+ a13_1_raise 1)))))
      (a!3 (or (= a13_13_tie a13_1_raise)
               (and (> 1000000000 a13_1_raise) (= a13_13_tie (+ a13_1_raise 1)))))
      (a!4 (= a13_18_nospawn_monitor_hand
              (ite (and (< a13_2_start_pickup a13_6_tie))
                   1000000000
                   a13_2_start_pickup))))
  (and (>= a13_2_start_pickup (+ 0 50))
       (<= a13_2_start_pickup (+ 0 50))
       (<= a13_3_stop a13_2_start_pickup)
       (<= a13_3_stop a13_1_raise)
       (or (= a13_3_stop a13_2_start_pickup) (= a13_3_stop a13_1_raise))
       a!1
       (<= a13_5_stop (+ a13_2_start_pickup 1))
       (<= a13_5_stop a13_4_tie)
       (or (= a13_5_stop (+ a13_2_start_pickup 1)) (= a13_5_stop a13_4_tie))
       a!2
       (>= a13_7_finish_pickup (+ a13_2_start_pickup 50))
       (<= a13_7_finish_pickup (+ a13_2_start_pickup 50))
       (<= a13_8_stop a13_7_finish_pickup)
       (<= a13_8_stop a13_1_raise)
       (or (= a13_8_stop a13_7_finish_pickup) (= a13_8_stop a13_1_raise))
       (>= a13_9_goto_point__2_0__0_5__ (+ a13_7_finish_pickup 1))
       (<= a13_10_stop a13_9_goto_point__2_0__0_5__)
       (<= a13_10_stop a13_1_raise)
       (or (= a13_10_stop a13_9_goto_point__2_0__0_5__)
           (= a13_10_stop a13_1_raise))
       (>= a13_11_start_drop_off (+ a13_9_goto_point__2_0__0_5__ 50))
       (<= a13_11_start_drop_off (+ a13_9_goto_point__2_0__0_5__ 50))
       (<= a13_12_stop a13_11_start_drop_off)
       (<= a13_12_stop a13_1_raise)
       (or (= a13_12_stop a13_11_start_drop_off) (= a13_12_stop a13_1_raise))
       a!3
       (<= a13_14_stop (+ a13_11_start_drop_off 1))
       (<= a13_14_stop a13_13_tie)
       (or (= a13_14_stop (+ a13_11_start_drop_off 1))
           (= a13_14_stop a13_13_tie))
       (>= a13_15_finish_drop_off (+ a13_11_start_drop_off 50))
       (<= a13_15_finish_drop_off (+ a13_11_start_drop_off 50))
       (<= a13_16_stop a13_15_finish_drop_off)
       (<= a13_16_stop a13_1_raise)
       (or (= a13_16_stop a13_15_finish_drop_off) (= a13_16_stop a13_1_raise))
       (> a13_15_finish_drop_off a13_1_raise)
       a!4
       (>= a13_19_wait (+ a13_2_start_pickup 1))
       (<= a13_20_stop a13_19_wait)
       (<= a13_20_stop a13_17_term_monitor_hand)
       (<= a13_20_stop a13_18_nospawn_monitor_hand)
       (or (= a13_20_stop a13_19_wait)
           (= a13_20_stop a13_17_term_monitor_hand)
           (= a13_20_stop a13_18_nospawn_monitor_hand))
       (and (< a13_2_start_pickup a13_6_tie))
       (= a13_19_wait a13_1_raise)
       (< a13_19_wait a13_17_term_monitor_hand)
       (or (= 1000000000 a13_17_term_monitor_hand))
       (>= 1000000000 a13_17_term_monitor_hand))))

; alternative 14 of 20 (it depends on data the checker does not track)
;   #1 start-pickup (line 81, branch p1.body > p2.body): [0, a14_1_start_pickup), window 50..50
;   #2 gripper := 'grasp' (line 95, branch p1.body > p2.body): an instant at a14_1_start_pickup, claims gripper
;   #3 finish-pickup (line 81, branch p1.body > p2.body): [a14_1_start_pickup, a14_2_finish_pickup), window 50..50
;   #4 goto_point((2.0, 0.5)) (line 145, branch p1.body > p2.body): [a14_2_finish_pickup, a14_3_goto_point__2_0__0_5__), window 1.., claims base.steer+base.throttle
;   #5 start-drop-off (line 81, branch p1.body > p2.body): [a14_3_goto_point__2_0__0_5__, a14_4_start_drop_off), window 50..50
;   #6 gripper := 'release' (line 116, branch p1.body > p2.body): an instant at a14_4_start_drop_off, claims gripper
;   #7 finish-drop-off (line 81, branch p1.body > p2.body): [a14_4_start_drop_off, a14_5_finish_drop_off), window 50..50
;   #8 wait (line 87, branch p1.body > p2.spawn:monitor-hand): [a14_1_start_pickup, a14_8_wait) (active until a14_9_stop), window 1..
;   the task ends at tick a14_5_finish_drop_off
(define-fun alt_14 () Bool
 (and (>= a14_1_start_pickup (+ 0 50))
     (<= a14_1_start_pickup (+ 0 50))
     (>= a14_2_finish_pickup (+ a14_1_start_pickup 50))
     (<= a14_2_finish_pickup (+ a14_1_start_pickup 50))
     (>= a14_3_goto_point__2_0__0_5__ (+ a14_2_finish_pickup 1))
     (>= a14_4_start_drop_off (+ a14_3_goto_point__2_0__0_5__ 50))
     (<= a14_4_start_drop_off (+ a14_3_goto_point__2_0__0_5__ 50))
     (>= a14_5_finish_drop_off (+ a14_4_start_drop_off 50))
     (<= a14_5_finish_drop_off (+ a14_4_start_drop_off 50))
     (= a14_7_nospawn_monitor_hand (ite true 1000000000 a14_1_start_pickup))
     (>= a14_8_wait (+ a14_1_start_pickup 1))
     (<= a14_9_stop a14_8_wait)
     (<= a14_9_stop a14_5_finish_drop_off)
     (<= a14_9_stop a14_6_term_monitor_hand)
     (<= a14_9_stop a14_7_nospawn_monitor_hand)
     (or (= a14_9_stop a14_8_wait)
         (= a14_9_stop a14_5_finish_drop_off)
         (= a14_9_stop a14_6_term_monitor_hand)
         (= a14_9_stop a14_7_nospawn_monitor_hand))
     (or (not true)
         (>= a14_8_wait a14_5_finish_drop_off)
         (>= a14_8_wait a14_6_term_monitor_hand)
         (>= a14_8_wait a14_5_finish_drop_off))
     (or (= 1000000000 a14_6_term_monitor_hand))
     (>= 1000000000 a14_6_term_monitor_hand)))

; alternative 15 of 20 (it depends on data the checker does not track)
;   #1 start-pickup (line 81, branch p1.body > p2.body): [0, a15_2_start_pickup) (active until a15_3_stop), window 50..50
;   #2 gripper := 'grasp' (line 95, branch p1.body > p2.body): an instant at a15_2_start_pickup, claims gripper
;   #3 finish-pickup (line 81, branch p1.body > p2.body): [a15_2_start_pickup, a15_7_finish_pickup) (active until a15_8_stop), window 50..50
;   #4 goto_point((2.0, 0.5)) (line 145, branch p1.body > p2.body): [a15_7_finish_pickup, a15_9_goto_point__2_0__0_5__) (active until a15_10_stop), window 1.., claims base.steer+base.throttle
;   #5 start-drop-off (line 81, branch p1.body > p2.body): [a15_9_goto_point__2_0__0_5__, a15_11_start_drop_off) (active until a15_12_stop), window 50..50
;   #6 gripper := 'release' (line 116, branch p1.body > p2.body): an instant at a15_11_start_drop_off, claims gripper
;   #7 finish-drop-off (line 81, branch p1.body > p2.body): [a15_11_start_drop_off, a15_15_finish_drop_off) (active until a15_16_stop), window 50..50
;   #8 wait (line 87, branch p1.body > p2.spawn:monitor-hand): [a15_2_start_pickup, a15_19_wait) (active until a15_20_stop), window 1..
;   #9 speaker := 'I lost the object.' (line 156, branch p1.body): an instant at a15_1_raise, claims speaker
;   the task ends at tick a15_1_raise
(define-fun alt_15 () Bool
 (let ((a!1 (or (= a15_4_tie a15_1_raise)
               (and (> 1000000000 a15_1_raise) (= a15_4_tie (+ a15_1_raise 1)))))
      (a!2 (or (= a15_6_tie a15_1_raise)
               (and (> 1000000000 a15_1_raise) (= a15_6_tie (+ a15_1_raise 1)))))
      (a!3 (or (= a15_13_tie a15_1_raise)
               (and (> 1000000000 a15_1_raise) (= a15_13_tie (+ a15_1_raise 1)))))
      (a!4 (= a15_18_nospawn_monitor_hand
              (ite (and (< a15_2_start_pickup a15_6_tie))
                   1000000000
                   a15_2_start_pickup))))
  (and (>= a15_2_start_pickup (+ 0 50))
       (<= a15_2_start_pickup (+ 0 50))
       (<= a15_3_stop a15_2_start_pickup)
       (<= a15_3_stop a15_1_raise)
       (or (= a15_3_stop a15_2_start_pickup) (= a15_3_stop a15_1_raise))
       a!1
       (<= a15_5_stop (+ a15_2_start_pickup 1))
       (<= a15_5_stop a15_4_tie)
       (or (= a15_5_stop (+ a15_2_start_pickup 1)) (= a15_5_stop a15_4_tie))
       a!2
       (>= a15_7_finish_pickup (+ a15_2_start_pickup 50))
       (<= a15_7_finish_pickup (+ a15_2_start_pickup 50))
       (<= a15_8_stop a15_7_finish_pickup)
       (<= a15_8_stop a15_1_raise)
       (or (= a15_8_stop a15_7_finish_pickup) (= a15_8_stop a15_1_raise))
       (>= a15_9_goto_point__2_0__0_5__ (+ a15_7_finish_pickup 1))
       (<= a15_10_stop a15_9_goto_point__2_0__0_5__)
       (<= a15_10_stop a15_1_raise)
       (or (= a15_10_stop a15_9_goto_point__2_0__0_5__)
           (= a15_10_stop a15_1_raise))
       (>= a15_11_start_drop_off (+ a15_9_goto_point__2_0__0_5__ 50))
       (<= a15_11_start_drop_off (+ a15_9_goto_point__2_0__0_5__ 50))
       (<= a15_12_stop a15_11_start_drop_off)
       (<= a15_12_stop a15_1_raise)
       (or (= a15_12_stop a15_11_start_drop_off) (= a15_12_stop a15_1_raise))
       a!3
       (<= a15_14_stop (+ a15_11_start_drop_off 1))
       (<= a15_14_stop a15_13_tie)
       (or (= a15_14_stop (+ a15_11_start_drop_off 1))
           (= a15_14_stop a15_13_tie))
       (>= a15_15_finish_drop_off (+ a15_11_start_drop_off 50))
       (<= a15_15_finish_drop_off (+ a15_11_start_drop_off 50))
       (<= a15_16_stop a15_15_finish_drop_off)
       (<= a15_16_stop a15_1_raise)
       (or (= a15_16_stop a15_15_finish_drop_off) (= a15_16_stop a15_1_raise))
       (> a15_15_finish_drop_off a15_1_raise)
       a!4
       (>= a15_19_wait (+ a15_2_start_pickup 1))
       (<= a15_20_stop a15_19_wait)
       (<= a15_20_stop a15_17_term_monitor_hand)
       (<= a15_20_stop a15_18_nospawn_monitor_hand)
       (or (= a15_20_stop a15_19_wait)
           (= a15_20_stop a15_17_term_monitor_hand)
           (= a15_20_stop a15_18_nospawn_monitor_hand))
       (and (< a15_2_start_pickup a15_6_tie))
       (= a15_19_wait a15_1_raise)
       (< a15_19_wait a15_17_term_monitor_hand)
       (or (= 1000000000 a15_17_term_monitor_hand))
       (>= 1000000000 a15_17_term_monitor_hand))))

; alternative 16 of 20 (it depends on data the checker does not track)
;   #1 start-pickup (line 81, branch p1.body > p2.body): [0, a16_1_start_pickup), window 50..50
;   #2 gripper := 'grasp' (line 95, branch p1.body > p2.body): an instant at a16_1_start_pickup, claims gripper
;   #3 finish-pickup (line 81, branch p1.body > p2.body): [a16_1_start_pickup, a16_2_finish_pickup), window 50..50
;   #4 goto_point((2.0, 0.5)) (line 145, branch p1.body > p2.body): [a16_2_finish_pickup, a16_3_goto_point__2_0__0_5__), window 1.., claims base.steer+base.throttle
;   #5 start-drop-off (line 81, branch p1.body > p2.body): [a16_3_goto_point__2_0__0_5__, a16_4_start_drop_off), window 50..50
;   #6 gripper := 'release' (line 105, branch p1.body > p2.body): an instant at a16_4_start_drop_off, claims gripper
;   #7 finish-drop-off (line 81, branch p1.body > p2.body): [a16_4_start_drop_off, a16_5_finish_drop_off), window 50..50
;   #8 wait (line 87, branch p1.body > p2.spawn:monitor-hand): [a16_1_start_pickup, a16_8_wait) (active until a16_9_stop), window 1..
;   the task ends at tick a16_5_finish_drop_off
(define-fun alt_16 () Bool
 (and (>= a16_1_start_pickup (+ 0 50))
     (<= a16_1_start_pickup (+ 0 50))
     (>= a16_2_finish_pickup (+ a16_1_start_pickup 50))
     (<= a16_2_finish_pickup (+ a16_1_start_pickup 50))
     (>= a16_3_goto_point__2_0__0_5__ (+ a16_2_finish_pickup 1))
     (>= a16_4_start_drop_off (+ a16_3_goto_point__2_0__0_5__ 50))
     (<= a16_4_start_drop_off (+ a16_3_goto_point__2_0__0_5__ 50))
     (>= a16_5_finish_drop_off (+ a16_4_start_drop_off 50))
     (<= a16_5_finish_drop_off (+ a16_4_start_drop_off 50))
     (= a16_7_nospawn_monitor_hand (ite true 1000000000 a16_1_start_pickup))
     (>= a16_8_wait (+ a16_1_start_pickup 1))
     (<= a16_9_stop a16_8_wait)
     (<= a16_9_stop a16_5_finish_drop_off)
     (<= a16_9_stop a16_6_term_monitor_hand)
     (<= a16_9_stop a16_7_nospawn_monitor_hand)
     (or (= a16_9_stop a16_8_wait)
         (= a16_9_stop a16_5_finish_drop_off)
         (= a16_9_stop a16_6_term_monitor_hand)
         (= a16_9_stop a16_7_nospawn_monitor_hand))
     (or (not true)
         (>= a16_8_wait a16_5_finish_drop_off)
         (>= a16_8_wait a16_6_term_monitor_hand)
         (>= a16_8_wait a16_5_finish_drop_off))
     (or (= 1000000000 a16_6_term_monitor_hand))
     (>= 1000000000 a16_6_term_monitor_hand)))

; alternative 17 of 20 (it depends on data the checker does not track)
;   #1 start-pickup (line 81, branch p1.body > p2.body): [0, a17_2_start_pickup) (active until a17_3_stop), window 50..50
;   #2 gripper := 'grasp' (line 95, branch p1.body > p2.body): an instant at a17_2_start_pickup, claims gripper
;   #3 finish-pickup (line 81, branch p1.body > p2.body): [a17_2_start_pickup, a17_7_finish_pickup) (active until a17_8_stop), window 50..50
;   #4 goto_point((2.0, 0.5)) (line 145, branch p1.body > p2.body): [a17_7_finish_pickup, a17_9_goto_point__2_0__0_5__) (active until a17_10_stop), window 1.., claims base.steer+base.throttle
;   #5 start-drop-off (line 81, branch p1.body > p2.body): [a17_9_goto_point__2_0__0_5__, a17_11_start_drop_off) (active until a17_12_stop), window 50..50
;   #6 gripper := 'release' (line 105, branch p1.body > p2.body): an instant at a17_11_start_drop_off, claims gripper
;   #7 finish-drop-off (line 81, branch p1.body > p2.body): [a17_11_start_drop_off, a17_15_finish_drop_off) (active until a17_16_stop), window 50..50
;   #8 wait (line 87, branch p1.body > p2.spawn:monitor-hand): [a17_2_start_pickup, a17_19_wait) (active until a17_20_stop), window 1..
;   #9 speaker := 'I lost the object.' (line 156, branch p1.body): an instant at a17_1_raise, claims speaker
;   the task ends at tick a17_1_raise
(define-fun alt_17 () Bool
 (let ((a!1 (or (= a17_4_tie a17_1_raise)
               (and (> 1000000000 a17_1_raise) (= a17_4_tie (+ a17_1_raise 1)))))
      (a!2 (or (= a17_6_tie a17_1_raise)
               (and (> 1000000000 a17_1_raise) (= a17_6_tie (+ a17_1_raise 1)))))
      (a!3 (or (= a17_13_tie a17_1_raise)
               (and (> 1000000000 a17_1_raise) (= a17_13_tie (+ a17_1_raise 1)))))
      (a!4 (= a17_18_nospawn_monitor_hand
              (ite (and (< a17_2_start_pickup a17_6_tie))
                   1000000000
                   a17_2_start_pickup))))
  (and (>= a17_2_start_pickup (+ 0 50))
       (<= a17_2_start_pickup (+ 0 50))
       (<= a17_3_stop a17_2_start_pickup)
       (<= a17_3_stop a17_1_raise)
       (or (= a17_3_stop a17_2_start_pickup) (= a17_3_stop a17_1_raise))
       a!1
       (<= a17_5_stop (+ a17_2_start_pickup 1))
       (<= a17_5_stop a17_4_tie)
       (or (= a17_5_stop (+ a17_2_start_pickup 1)) (= a17_5_stop a17_4_tie))
       a!2
       (>= a17_7_finish_pickup (+ a17_2_start_pickup 50))
       (<= a17_7_finish_pickup (+ a17_2_start_pickup 50))
       (<= a17_8_stop a17_7_finish_pickup)
       (<= a17_8_stop a17_1_raise)
       (or (= a17_8_stop a17_7_finish_pickup) (= a17_8_stop a17_1_raise))
       (>= a17_9_goto_point__2_0__0_5__ (+ a17_7_finish_pickup 1))
       (<= a17_10_stop a17_9_goto_point__2_0__0_5__)
       (<= a17_10_stop a17_1_raise)
       (or (= a17_10_stop a17_9_goto_point__2_0__0_5__)
           (= a17_10_stop a17_1_raise))
       (>= a17_11_start_drop_off (+ a17_9_goto_point__2_0__0_5__ 50))
       (<= a17_11_start_drop_off (+ a17_9_goto_point__2_0__0_5__ 50))
       (<= a17_12_stop a17_11_start_drop_off)
       (<= a17_12_stop a17_1_raise)
       (or (= a17_12_stop a17_11_start_drop_off) (= a17_12_stop a17_1_raise))
       a!3
       (<= a17_14_stop (+ a17_11_start_drop_off 1))
       (<= a17_14_stop a17_13_tie)
       (or (= a17_14_stop (+ a17_11_start_drop_off 1))
           (= a17_14_stop a17_13_tie))
       (>= a17_15_finish_drop_off (+ a17_11_start_drop_off 50))
       (<= a17_15_finish_drop_off (+ a17_11_start_drop_off 50))
       (<= a17_16_stop a17_15_finish_drop_off)
       (<= a17_16_stop a17_1_raise)
       (or (= a17_16_stop a17_15_finish_drop_off) (= a17_16_stop a17_1_raise))
       (> a17_15_finish_drop_off a17_1_raise)
       a!4
       (>= a17_19_wait (+ a17_2_start_pickup 1))
       (<= a17_20_stop a17_19_wait)
       (<= a17_20_stop a17_17_term_monitor_hand)
       (<= a17_20_stop a17_18_nospawn_monitor_hand)
       (or (= a17_20_stop a17_19_wait)
           (= a17_20_stop a17_17_term_monitor_hand)
           (= a17_20_stop a17_18_nospawn_monitor_hand))
       (and (< a17_2_start_pickup a17_6_tie))
       (= a17_19_wait a17_1_raise)
       (< a17_19_wait a17_17_term_monitor_hand)
       (or (= 1000000000 a17_17_term_monitor_hand))
       (>= 1000000000 a17_17_term_monitor_hand))))

; alternative 18 of 20 (it depends on data the checker does not track)
;   #1 start-pickup (line 81, branch p1.body > p2.body): [0, a18_1_start_pickup), window 50..50
;   #2 gripper := 'grasp' (line 95, branch p1.body > p2.body): an instant at a18_1_start_pickup, claims gripper
;   #3 finish-pickup (line 81, branch p1.body > p2.body): [a18_1_start_pickup, a18_2_finish_pickup), window 50..50
;   #4 goto_point((2.0, 0.5)) (line 145, branch p1.body > p2.body): [a18_2_finish_pickup, a18_3_goto_point__2_0__0_5__), window 1.., claims base.steer+base.throttle
;   #5 start-drop-off (line 81, branch p1.body > p2.body): [a18_3_goto_point__2_0__0_5__, a18_4_start_drop_off), window 50..50
;   #6 gripper := 'release' (line 105, branch p1.body > p2.body): an instant at a18_4_start_drop_off, claims gripper
;   #7 finish-drop-off (line 81, branch p1.body > p2.body): [a18_4_start_drop_off, a18_5_finish_drop_off), window 50..50
;   #8 wait (line 87, branch p1.body > p2.spawn:monitor-hand): [a18_1_start_pickup, a18_8_wait) (active until a18_9_stop), window 1..
;   the task ends at tick a18_5_finish_drop_off
(define-fun alt_18 () Bool
 (and (>= a18_1_start_pickup (+ 0 50))
     (<= a18_1_start_pickup (+ 0 50))
     (>= a18_2_finish_pickup (+ a18_1_start_pickup 50))
     (<= a18_2_finish_pickup (+ a18_1_start_pickup 50))
     (>= a18_3_goto_point__2_0__0_5__ (+ a18_2_finish_pickup 1))
     (>= a18_4_start_drop_off (+ a18_3_goto_point__2_0__0_5__ 50))
     (<= a18_4_start_drop_off (+ a18_3_goto_point__2_0__0_5__ 50))
     (>= a18_5_finish_drop_off (+ a18_4_start_drop_off 50))
     (<= a18_5_finish_drop_off (+ a18_4_start_drop_off 50))
     (= a18_7_nospawn_monitor_hand (ite true 1000000000 a18_1_start_pickup))
     (>= a18_8_wait (+ a18_1_start_pickup 1))
     (<= a18_9_stop a18_8_wait)
     (<= a18_9_stop a18_5_finish_drop_off)
     (<= a18_9_stop a18_6_term_monitor_hand)
     (<= a18_9_stop a18_7_nospawn_monitor_hand)
     (or (= a18_9_stop a18_8_wait)
         (= a18_9_stop a18_5_finish_drop_off)
         (= a18_9_stop a18_6_term_monitor_hand)
         (= a18_9_stop a18_7_nospawn_monitor_hand))
     (or (not true)
         (>= a18_8_wait a18_5_finish_drop_off)
         (>= a18_8_wait a18_6_term_monitor_hand)
         (>= a18_8_wait a18_5_finish_drop_off))
     (=> (and true (> a18_4_start_drop_off a18_1_start_pickup))
         (<= a18_6_term_monitor_hand a18_4_start_drop_off))
     (or (= 1000000000 a18_6_term_monitor_hand)
         (and true
              (= a18_6_term_monitor_hand a18_4_start_drop_off)
              (>= a18_4_start_drop_off a18_1_start_pickup)))
     (>= 1000000000 a18_6_term_monitor_hand)))

; alternative 19 of 20 (it depends on data the checker does not track)
;   #1 start-pickup (line 81, branch p1.body > p2.body): [0, a19_2_start_pickup) (active until a19_3_stop), window 50..50
;   #2 gripper := 'grasp' (line 95, branch p1.body > p2.body): an instant at a19_2_start_pickup, claims gripper
;   #3 finish-pickup (line 81, branch p1.body > p2.body): [a19_2_start_pickup, a19_7_finish_pickup) (active until a19_8_stop), window 50..50
;   #4 goto_point((2.0, 0.5)) (line 145, branch p1.body > p2.body): [a19_7_finish_pickup, a19_9_goto_point__2_0__0_5__) (active until a19_10_stop), window 1.., claims base.steer+base.throttle
;   #5 start-drop-off (line 81, branch p1.body > p2.body): [a19_9_goto_point__2_0__0_5__, a19_11_start_drop_off) (active until a19_12_stop), window 50..50
;   #6 gripper := 'release' (line 105, branch p1.body > p2.body): an instant at a19_11_start_drop_off, claims gripper
;   #7 finish-drop-off (line 81, branch p1.body > p2.body): [a19_11_start_drop_off, a19_16_finish_drop_off) (active until a19_17_stop), window 50..50
;   #8 wait (line 87, branch p1.body > p2.spawn:monitor-hand): [a19_2_start_pickup, a19_20_wait) (active until a19_21_stop), window 1..
;   #9 speaker := 'I lost the object.' (line 156, branch p1.body): an instant at a19_1_raise, claims speaker
;   the task ends at tick a19_1_raise
(define-fun alt_19 () Bool
 (let ((a!1 (or (= a19_4_tie a19_1_raise)
               (and (> 1000000000 a19_1_raise) (= a19_4_tie (+ a19_1_raise 1)))))
      (a!2 (or (= a19_6_tie a19_1_raise)
               (and (> 1000000000 a19_1_raise) (= a19_6_tie (+ a19_1_raise 1)))))
      (a!3 (or (= a19_13_tie a19_1_raise)
               (and (> 1000000000 a19_1_raise) (= a19_13_tie (+ a19_1_raise 1)))))
      (a!4 (or (= a19_15_tie a19_1_raise)
               (and (> 1000000000 a19_1_raise) (= a19_15_tie (+ a19_1_raise 1)))))
      (a!5 (= a19_19_nospawn_monitor_hand
              (ite (and (< a19_2_start_pickup a19_6_tie))
                   1000000000
                   a19_2_start_pickup)))
      (a!6 (=> (and (and (< a19_11_start_drop_off a19_15_tie))
                    (> a19_11_start_drop_off a19_2_start_pickup))
               (<= a19_18_term_monitor_hand a19_11_start_drop_off)))
      (a!7 (or (= 1000000000 a19_18_term_monitor_hand)
               (and (and (< a19_11_start_drop_off a19_15_tie))
                    (= a19_18_term_monitor_hand a19_11_start_drop_off)
                    (>= a19_11_start_drop_off a19_2_start_pickup)))))
  (and (>= a19_2_start_pickup (+ 0 50))
       (<= a19_2_start_pickup (+ 0 50))
       (<= a19_3_stop a19_2_start_pickup)
       (<= a19_3_stop a19_1_raise)
       (or (= a19_3_stop a19_2_start_pickup) (= a19_3_stop a19_1_raise))
       a!1
       (<= a19_5_stop (+ a19_2_start_pickup 1))
       (<= a19_5_stop a19_4_tie)
       (or (= a19_5_stop (+ a19_2_start_pickup 1)) (= a19_5_stop a19_4_tie))
       a!2
       (>= a19_7_finish_pickup (+ a19_2_start_pickup 50))
       (<= a19_7_finish_pickup (+ a19_2_start_pickup 50))
       (<= a19_8_stop a19_7_finish_pickup)
       (<= a19_8_stop a19_1_raise)
       (or (= a19_8_stop a19_7_finish_pickup) (= a19_8_stop a19_1_raise))
       (>= a19_9_goto_point__2_0__0_5__ (+ a19_7_finish_pickup 1))
       (<= a19_10_stop a19_9_goto_point__2_0__0_5__)
       (<= a19_10_stop a19_1_raise)
       (or (= a19_10_stop a19_9_goto_point__2_0__0_5__)
           (= a19_10_stop a19_1_raise))
       (>= a19_11_start_drop_off (+ a19_9_goto_point__2_0__0_5__ 50))
       (<= a19_11_start_drop_off (+ a19_9_goto_point__2_0__0_5__ 50))
       (<= a19_12_stop a19_11_start_drop_off)
       (<= a19_12_stop a19_1_raise)
       (or (= a19_12_stop a19_11_start_drop_off) (= a19_12_stop a19_1_raise))
       a!3
       (<= a19_14_stop (+ a19_11_start_drop_off 1))
       (<= a19_14_stop a19_13_tie)
       (or (= a19_14_stop (+ a19_11_start_drop_off 1))
           (= a19_14_stop a19_13_tie))
       a!4
       (>= a19_16_finish_drop_off (+ a19_11_start_drop_off 50))
       (<= a19_16_finish_drop_off (+ a19_11_start_drop_off 50))
       (<= a19_17_stop a19_16_finish_drop_off)
       (<= a19_17_stop a19_1_raise)
       (or (= a19_17_stop a19_16_finish_drop_off) (= a19_17_stop a19_1_raise))
       (> a19_16_finish_drop_off a19_1_raise)
       a!5
       (>= a19_20_wait (+ a19_2_start_pickup 1))
       (<= a19_21_stop a19_20_wait)
       (<= a19_21_stop a19_18_term_monitor_hand)
       (<= a19_21_stop a19_19_nospawn_monitor_hand)
       (or (= a19_21_stop a19_20_wait)
           (= a19_21_stop a19_18_term_monitor_hand)
           (= a19_21_stop a19_19_nospawn_monitor_hand))
       (and (< a19_2_start_pickup a19_6_tie))
       (= a19_20_wait a19_1_raise)
       (< a19_20_wait a19_18_term_monitor_hand)
       a!6
       a!7
       (>= 1000000000 a19_18_term_monitor_hand))))

; pairs of alternative 0 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #2-#6
(define-fun alt_0_one_branch () Bool
 false)

; pairs of alternative 1 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #2-#6
(define-fun alt_1_one_branch () Bool
 false)

; pairs of alternative 2 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #2-#6
(define-fun alt_2_one_branch () Bool
 false)

; pairs of alternative 3 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #2-#6
(define-fun alt_3_one_branch () Bool
 false)

; pairs of alternative 4 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #2-#6
(define-fun alt_4_one_branch () Bool
 false)

; pairs of alternative 5 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #2-#6
(define-fun alt_5_one_branch () Bool
 false)

; pairs of alternative 6 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #2-#6
(define-fun alt_6_one_branch () Bool
 false)

; pairs of alternative 7 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #2-#6
(define-fun alt_7_one_branch () Bool
 false)

; pairs of alternative 8 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #2-#6
(define-fun alt_8_one_branch () Bool
 false)

; pairs of alternative 9 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #2-#6
(define-fun alt_9_one_branch () Bool
 false)

; pairs of alternative 10 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #2-#6
(define-fun alt_10_one_branch () Bool
 false)

; pairs of alternative 11 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #2-#6
(define-fun alt_11_one_branch () Bool
 false)

; pairs of alternative 12 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #2-#6
(define-fun alt_12_one_branch () Bool
 false)

; pairs of alternative 13 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #2-#6
(define-fun alt_13_one_branch () Bool
 false)

; pairs of alternative 14 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #2-#6
(define-fun alt_14_one_branch () Bool
 false)

; pairs of alternative 15 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #2-#6
(define-fun alt_15_one_branch () Bool
 false)

; pairs of alternative 16 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #2-#6
(define-fun alt_16_one_branch () Bool
 false)

; pairs of alternative 17 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #2-#6
(define-fun alt_17_one_branch () Bool
 false)

; pairs of alternative 18 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #2-#6
(define-fun alt_18_one_branch () Bool
 false)

; pairs of alternative 19 that claim one actuator but lie in one branch, one after the other
;    (never active together by construction): #2-#6
(define-fun alt_19_one_branch () Bool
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
    (and alt_19 alt_19_one_branch)))
(assert violation)
(check-sat)
