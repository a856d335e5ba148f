; patrol2: no two phases in different parallel branches that drive one actuator are active on a common tick (0 candidate pair(s) in different branches of 66 sharing an actuator, over 1 alternative(s))
; frob-obligation-1: property 'no effector conflict' (conflict) of patrol2 (colbert_patrol2.py:132)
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
;   #1 turn_to(180) (line 89, branch p1.body): [0, a0_1_turn_to_180_), window 1..217, claims base.steer+base.throttle
;   #2 move(1) (line 80, branch p1.body): [a0_1_turn_to_180_, a0_2_move_1_), window 195..290, claims base.steer+base.throttle
;   #3 turn_to(0) (line 91, branch p1.body): [a0_2_move_1_, a0_3_turn_to_0_), window 1..217, claims base.steer+base.throttle
;   #4 move(1) (line 80, branch p1.body): [a0_3_turn_to_0_, a0_4_move_1_), window 195..290, claims base.steer+base.throttle
;   #5 turn_to(180) (line 89, branch p1.body): [a0_4_move_1_, a0_5_turn_to_180_), window 1..217, claims base.steer+base.throttle
;   #6 move(1) (line 80, branch p1.body): [a0_5_turn_to_180_, a0_6_move_1_), window 195..290, claims base.steer+base.throttle
;   #7 turn_to(0) (line 91, branch p1.body): [a0_6_move_1_, a0_7_turn_to_0_), window 1..217, claims base.steer+base.throttle
;   #8 move(1) (line 80, branch p1.body): [a0_7_turn_to_0_, a0_8_move_1_), window 195..290, claims base.steer+base.throttle
;   #9 turn_to(180) (line 89, branch p1.body): [a0_8_move_1_, a0_9_turn_to_180_), window 1..217, claims base.steer+base.throttle
;   #10 move(1) (line 80, branch p1.body): [a0_9_turn_to_180_, a0_10_move_1_), window 195..290, claims base.steer+base.throttle
;   #11 turn_to(0) (line 91, branch p1.body): [a0_10_move_1_, a0_11_turn_to_0_), window 1..217, claims base.steer+base.throttle
;   #12 move(1) (line 80, branch p1.body): [a0_11_turn_to_0_, a0_12_move_1_), window 195..290, claims base.steer+base.throttle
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

; pairs of alternative 0 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #1-#9 #1-#10
;    #1-#11 #1-#12 #2-#3 #2-#4 #2-#5 #2-#6 #2-#7 #2-#8 #2-#9 #2-#10 #2-#11 #2-#12 #3-#4 #3-#5
;    #3-#6 #3-#7 #3-#8 #3-#9 #3-#10 #3-#11 #3-#12 #4-#5 #4-#6 #4-#7 #4-#8 #4-#9 #4-#10 #4-#11
;    #4-#12 #5-#6 #5-#7 #5-#8 #5-#9 #5-#10 #5-#11 #5-#12 #6-#7 #6-#8 #6-#9 #6-#10 #6-#11 #6-#12
;    #7-#8 #7-#9 #7-#10 #7-#11 #7-#12 #8-#9 #8-#10 #8-#11 #8-#12 #9-#10 #9-#11 #9-#12 #10-#11
;    #10-#12 #11-#12
(define-fun alt_0_one_branch () Bool
 false)

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (and alt_0 alt_0_one_branch))
(assert violation)
(check-sat)
