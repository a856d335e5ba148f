; patrol_40s: every way the task can go ends by tick 4000 (40 s)
; frob-obligation-1: property 'within 40 s' (deadline) of patrol_40s (wrong_deadline.py:32)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_10_move_1_ () Int)
(declare-fun a0_11_turn_to_0_ () Int)
(declare-fun a0_12_move_1_ () Int)
(declare-fun a0_1_turn_to_180_ () Int)
(declare-fun a0_2_move_1_ () Int)
(declare-fun a0_3_turn_to_0_ () Int)
(declare-fun a0_4_move_1_ () Int)
(declare-fun a0_5_turn_to_180_ () Int)
(declare-fun a0_6_move_1_ () Int)
(declare-fun a0_7_turn_to_0_ () Int)
(declare-fun a0_8_move_1_ () Int)
(declare-fun a0_9_turn_to_180_ () Int)

; alternative 0 of 1
;   #1 turn_to(180) (line 23, branch p1.body): [0, a0_1_turn_to_180_), window 1..217, claims base.steer+base.throttle
;   #2 move(1) (line 24, branch p1.body): [a0_1_turn_to_180_, a0_2_move_1_), window 195..290, claims base.steer+base.throttle
;   #3 turn_to(0) (line 25, branch p1.body): [a0_2_move_1_, a0_3_turn_to_0_), window 1..217, claims base.steer+base.throttle
;   #4 move(1) (line 26, branch p1.body): [a0_3_turn_to_0_, a0_4_move_1_), window 195..290, claims base.steer+base.throttle
;   #5 turn_to(180) (line 23, branch p1.body): [a0_4_move_1_, a0_5_turn_to_180_), window 1..217, claims base.steer+base.throttle
;   #6 move(1) (line 24, branch p1.body): [a0_5_turn_to_180_, a0_6_move_1_), window 195..290, claims base.steer+base.throttle
;   #7 turn_to(0) (line 25, branch p1.body): [a0_6_move_1_, a0_7_turn_to_0_), window 1..217, claims base.steer+base.throttle
;   #8 move(1) (line 26, branch p1.body): [a0_7_turn_to_0_, a0_8_move_1_), window 195..290, claims base.steer+base.throttle
;   #9 turn_to(180) (line 23, branch p1.body): [a0_8_move_1_, a0_9_turn_to_180_), window 1..217, claims base.steer+base.throttle
;   #10 move(1) (line 24, branch p1.body): [a0_9_turn_to_180_, a0_10_move_1_), window 195..290, claims base.steer+base.throttle
;   #11 turn_to(0) (line 25, branch p1.body): [a0_10_move_1_, a0_11_turn_to_0_), window 1..217, claims base.steer+base.throttle
;   #12 move(1) (line 26, branch p1.body): [a0_11_turn_to_0_, a0_12_move_1_), window 195..290, claims base.steer+base.throttle
;   the task ends at tick a0_12_move_1_
(define-fun alt_0 () Bool
 (and (>= a0_1_turn_to_180_ (+ 0 1))
     (<= a0_1_turn_to_180_ (+ 0 217))
     (>= a0_2_move_1_ (+ a0_1_turn_to_180_ 195))
     (<= a0_2_move_1_ (+ a0_1_turn_to_180_ 290))
     (>= a0_3_turn_to_0_ (+ a0_2_move_1_ 1))
     (<= a0_3_turn_to_0_ (+ a0_2_move_1_ 217))
     (>= a0_4_move_1_ (+ a0_3_turn_to_0_ 195))
     (<= a0_4_move_1_ (+ a0_3_turn_to_0_ 290))
     (>= a0_5_turn_to_180_ (+ a0_4_move_1_ 1))
     (<= a0_5_turn_to_180_ (+ a0_4_move_1_ 217))
     (>= a0_6_move_1_ (+ a0_5_turn_to_180_ 195))
     (<= a0_6_move_1_ (+ a0_5_turn_to_180_ 290))
     (>= a0_7_turn_to_0_ (+ a0_6_move_1_ 1))
     (<= a0_7_turn_to_0_ (+ a0_6_move_1_ 217))
     (>= a0_8_move_1_ (+ a0_7_turn_to_0_ 195))
     (<= a0_8_move_1_ (+ a0_7_turn_to_0_ 290))
     (>= a0_9_turn_to_180_ (+ a0_8_move_1_ 1))
     (<= a0_9_turn_to_180_ (+ a0_8_move_1_ 217))
     (>= a0_10_move_1_ (+ a0_9_turn_to_180_ 195))
     (<= a0_10_move_1_ (+ a0_9_turn_to_180_ 290))
     (>= a0_11_turn_to_0_ (+ a0_10_move_1_ 1))
     (<= a0_11_turn_to_0_ (+ a0_10_move_1_ 217))
     (>= a0_12_move_1_ (+ a0_11_turn_to_0_ 195))
     (<= a0_12_move_1_ (+ a0_11_turn_to_0_ 290))))

; alternative 0 ends at tick a0_12_move_1_: late if after tick 4000
(define-fun alt_0_late () Bool
 (> a0_12_move_1_ 4000))

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (and alt_0 alt_0_late))
(assert violation)
(check-sat)
