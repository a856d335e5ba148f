; patrol: no two phases in different parallel branches that drive one actuator are active on a common tick (0 candidate pair(s) in different branches of 28 sharing an actuator, over 1 alternative(s))
; frob-obligation-1: property 'no effector conflict' (conflict) of patrol (colbert_patrol.py:85)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_turn_to_180_ () Int)
(declare-fun a0_2_move_1_ () Int)
(declare-fun a0_3_turn_to_0_ () Int)
(declare-fun a0_4_move_1_ () Int)
(declare-fun a0_5_turn_to_180_ () Int)
(declare-fun a0_6_move_1_ () Int)
(declare-fun a0_7_turn_to_0_ () Int)
(declare-fun a0_8_move_1_ () Int)

; alternative 0 of 1
;   #1 turn_to(180) (line 59, branch p1.body): [0, a0_1_turn_to_180_), window 1..217, claims base.steer+base.throttle
;   #2 move(1) (line 60, branch p1.body): [a0_1_turn_to_180_, a0_2_move_1_), window 195..290, claims base.steer+base.throttle
;   #3 turn_to(0) (line 61, branch p1.body): [a0_2_move_1_, a0_3_turn_to_0_), window 1..217, claims base.steer+base.throttle
;   #4 move(1) (line 62, branch p1.body): [a0_3_turn_to_0_, a0_4_move_1_), window 195..290, claims base.steer+base.throttle
;   #5 turn_to(180) (line 59, branch p1.body): [a0_4_move_1_, a0_5_turn_to_180_), window 1..217, claims base.steer+base.throttle
;   #6 move(1) (line 60, branch p1.body): [a0_5_turn_to_180_, a0_6_move_1_), window 195..290, claims base.steer+base.throttle
;   #7 turn_to(0) (line 61, branch p1.body): [a0_6_move_1_, a0_7_turn_to_0_), window 1..217, claims base.steer+base.throttle
;   #8 move(1) (line 62, branch p1.body): [a0_7_turn_to_0_, a0_8_move_1_), window 195..290, claims base.steer+base.throttle
;   the task ends at tick a0_8_move_1_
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
     (<= a0_8_move_1_ (+ a0_7_turn_to_0_ 290))))

; pairs of alternative 0 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #1-#2 #1-#3 #1-#4 #1-#5 #1-#6 #1-#7 #1-#8 #2-#3 #2-#4 #2-#5
;    #2-#6 #2-#7 #2-#8 #3-#4 #3-#5 #3-#6 #3-#7 #3-#8 #4-#5 #4-#6 #4-#7 #4-#8 #5-#6 #5-#7 #5-#8
;    #6-#7 #6-#8 #7-#8
(define-fun alt_0_one_branch () Bool
 false)

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (and alt_0 alt_0_one_branch))
(assert violation)
(check-sat)
