; patrol_forever: no alternative reaches a wait that can never end (0 candidate wait(s) of 0 over 4 alternative(s)); a receive blocks only if every message on its topic was taken by another
; frob-obligation-1: property 'no deadlock' (deadlock) of patrol_forever (colbert_patrol.py:90)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a1_1_turn_to_180_ () Int)
(declare-fun a1_2_move_1_ () Int)
(declare-fun a1_3_turn_to_0_ () Int)
(declare-fun a1_4_move_1_ () Int)
(declare-fun a2_10_move_1_ () Int)
(declare-fun a2_1_round () Int)
(declare-fun a2_2_turn_to_180_ () Int)
(declare-fun a2_3_move_1_ () Int)
(declare-fun a2_4_turn_to_0_ () Int)
(declare-fun a2_5_move_1_ () Int)
(declare-fun a2_6_after_rounds () Int)
(declare-fun a2_7_turn_to_180_ () Int)
(declare-fun a2_8_move_1_ () Int)
(declare-fun a2_9_turn_to_0_ () Int)
(declare-fun a3_1_iteration () Int)
(declare-fun a3_2_turn_to_180_ () Int)
(declare-fun a3_3_move_1_ () Int)
(declare-fun a3_4_turn_to_0_ () Int)
(declare-fun a3_5_move_1_ () Int)

; alternative 0 of 4 (it depends on data the checker does not track)
;   the task ends at tick 0
;   none of its phases waits for an event or a message
(define-fun alt_0 () Bool
 true)

; alternative 1 of 4 (it depends on data the checker does not track)
;   #1 turn_to(180) (line 59, branch p1.body): [0, a1_1_turn_to_180_), window 1..217, claims base.steer+base.throttle
;   #2 move(1) (line 60, branch p1.body): [a1_1_turn_to_180_, a1_2_move_1_), window 195..290, claims base.steer+base.throttle
;   #3 turn_to(0) (line 61, branch p1.body): [a1_2_move_1_, a1_3_turn_to_0_), window 1..217, claims base.steer+base.throttle
;   #4 move(1) (line 62, branch p1.body): [a1_3_turn_to_0_, a1_4_move_1_), window 195..290, claims base.steer+base.throttle
;   the task ends at tick a1_4_move_1_
;   none of its phases waits for an event or a message
(define-fun alt_1 () Bool
 (and (>= a1_1_turn_to_180_ (+ 0 1))
     (<= a1_1_turn_to_180_ (+ 0 217))
     (>= a1_2_move_1_ (+ a1_1_turn_to_180_ 195))
     (<= a1_2_move_1_ (+ a1_1_turn_to_180_ 290))
     (>= a1_3_turn_to_0_ (+ a1_2_move_1_ 1))
     (<= a1_3_turn_to_0_ (+ a1_2_move_1_ 217))
     (>= a1_4_move_1_ (+ a1_3_turn_to_0_ 195))
     (<= a1_4_move_1_ (+ a1_3_turn_to_0_ 290))))

; alternative 2 of 4 (it depends on data the checker does not track)
;   #1 turn_to(180) (line 59, branch p1.body): [a2_1_round, a2_2_turn_to_180_), window 1..217, claims base.steer+base.throttle
;   #2 move(1) (line 60, branch p1.body): [a2_2_turn_to_180_, a2_3_move_1_), window 195..290, claims base.steer+base.throttle
;   #3 turn_to(0) (line 61, branch p1.body): [a2_3_move_1_, a2_4_turn_to_0_), window 1..217, claims base.steer+base.throttle
;   #4 move(1) (line 62, branch p1.body): [a2_4_turn_to_0_, a2_5_move_1_), window 195..290, claims base.steer+base.throttle
;   #5 turn_to(180) (line 59, branch p1.body): [a2_6_after_rounds, a2_7_turn_to_180_), window 1..217, claims base.steer+base.throttle
;   #6 move(1) (line 60, branch p1.body): [a2_7_turn_to_180_, a2_8_move_1_), window 195..290, claims base.steer+base.throttle
;   #7 turn_to(0) (line 61, branch p1.body): [a2_8_move_1_, a2_9_turn_to_0_), window 1..217, claims base.steer+base.throttle
;   #8 move(1) (line 62, branch p1.body): [a2_9_turn_to_0_, a2_10_move_1_), window 195..290, claims base.steer+base.throttle
;   the task ends at tick a2_10_move_1_
;   none of its phases waits for an event or a message
(define-fun alt_2 () Bool
 (and (<= 0 a2_1_round)
     (>= a2_2_turn_to_180_ (+ a2_1_round 1))
     (<= a2_2_turn_to_180_ (+ a2_1_round 217))
     (>= a2_3_move_1_ (+ a2_2_turn_to_180_ 195))
     (<= a2_3_move_1_ (+ a2_2_turn_to_180_ 290))
     (>= a2_4_turn_to_0_ (+ a2_3_move_1_ 1))
     (<= a2_4_turn_to_0_ (+ a2_3_move_1_ 217))
     (>= a2_5_move_1_ (+ a2_4_turn_to_0_ 195))
     (<= a2_5_move_1_ (+ a2_4_turn_to_0_ 290))
     (>= a2_6_after_rounds a2_5_move_1_)
     (>= a2_7_turn_to_180_ (+ a2_6_after_rounds 1))
     (<= a2_7_turn_to_180_ (+ a2_6_after_rounds 217))
     (>= a2_8_move_1_ (+ a2_7_turn_to_180_ 195))
     (<= a2_8_move_1_ (+ a2_7_turn_to_180_ 290))
     (>= a2_9_turn_to_0_ (+ a2_8_move_1_ 1))
     (<= a2_9_turn_to_0_ (+ a2_8_move_1_ 217))
     (>= a2_10_move_1_ (+ a2_9_turn_to_0_ 195))
     (<= a2_10_move_1_ (+ a2_9_turn_to_0_ 290))))

; alternative 3 of 4 (it depends on data the checker does not track)
;   #1 turn_to(180) (line 59, branch p1.body): [a3_1_iteration, a3_2_turn_to_180_), window 1..217, claims base.steer+base.throttle
;   #2 move(1) (line 60, branch p1.body): [a3_2_turn_to_180_, a3_3_move_1_), window 195..290, claims base.steer+base.throttle
;   #3 turn_to(0) (line 61, branch p1.body): [a3_3_move_1_, a3_4_turn_to_0_), window 1..217, claims base.steer+base.throttle
;   #4 move(1) (line 62, branch p1.body): [a3_4_turn_to_0_, a3_5_move_1_), window 195..290, claims base.steer+base.throttle
;   none of its phases waits for an event or a message
(define-fun alt_3 () Bool
 (and (<= 0 a3_1_iteration)
     (>= a3_2_turn_to_180_ (+ a3_1_iteration 1))
     (<= a3_2_turn_to_180_ (+ a3_1_iteration 217))
     (>= a3_3_move_1_ (+ a3_2_turn_to_180_ 195))
     (<= a3_3_move_1_ (+ a3_2_turn_to_180_ 290))
     (>= a3_4_turn_to_0_ (+ a3_3_move_1_ 1))
     (<= a3_4_turn_to_0_ (+ a3_3_move_1_ 217))
     (>= a3_5_move_1_ (+ a3_4_turn_to_0_ 195))
     (<= a3_5_move_1_ (+ a3_4_turn_to_0_ 290))))

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (or (and alt_0 false) (and alt_1 false) (and alt_2 false) (and alt_3 false)))
(assert violation)
(check-sat)
