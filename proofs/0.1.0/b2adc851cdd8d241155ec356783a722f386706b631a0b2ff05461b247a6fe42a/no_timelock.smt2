; patrol: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; frob-obligation-1: property 'no timelock' (timelock) of patrol (colbert_patrol.py:85)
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

; a phase of alternative 0 ends on the tick it starts, although its window (in alt_0) makes it
;    take at least its lower bound: #1 1.., #2 195.., #3 1.., #4 195.., #5 1.., #6 195.., #7 1..,
;    #8 195..
(define-fun alt_0_instant () Bool
 (or (and (>= a0_1_turn_to_180_ (+ 0 1)) (>= 0 a0_1_turn_to_180_))
    (and (>= a0_2_move_1_ (+ a0_1_turn_to_180_ 195))
         (<= a0_2_move_1_ a0_1_turn_to_180_))
    (and (>= a0_3_turn_to_0_ (+ a0_2_move_1_ 1))
         (<= a0_3_turn_to_0_ a0_2_move_1_))
    (and (>= a0_4_move_1_ (+ a0_3_turn_to_0_ 195))
         (<= a0_4_move_1_ a0_3_turn_to_0_))
    (and (>= a0_5_turn_to_180_ (+ a0_4_move_1_ 1))
         (<= a0_5_turn_to_180_ a0_4_move_1_))
    (and (>= a0_6_move_1_ (+ a0_5_turn_to_180_ 195))
         (<= a0_6_move_1_ a0_5_turn_to_180_))
    (and (>= a0_7_turn_to_0_ (+ a0_6_move_1_ 1))
         (<= a0_7_turn_to_0_ a0_6_move_1_))
    (and (>= a0_8_move_1_ (+ a0_7_turn_to_0_ 195))
         (<= a0_8_move_1_ a0_7_turn_to_0_))))

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (and alt_0 alt_0_instant))
(assert violation)
(check-sat)
