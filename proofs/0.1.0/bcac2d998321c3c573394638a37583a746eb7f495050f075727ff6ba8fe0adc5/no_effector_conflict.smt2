; courier_waits_forever: no two phases in different parallel branches that drive one actuator are active on a common tick (0 candidate pair(s) in different branches of 1 sharing an actuator, over 2 alternative(s))
; frob-obligation-1: property 'no effector conflict' (conflict) of courier_waits_forever (wrong_deadlock.py:33)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_goto_point__1_0__0_0__ () Int)
(declare-fun a0_2_receive_loaded_ () Int)
(declare-fun a0_3_goto_point__0_0__0_0__ () Int)
(declare-fun a0_4_both_end () Int)
(declare-fun a1_1_goto_point__1_0__0_0__ () Int)

; alternative 0 of 2
;   #1 goto_point((1.0, 0.0)) (line 22, branch p1.body > p2.0): [0, a0_1_goto_point__1_0__0_0__), window 1.., claims base.steer+base.throttle
;   #2 receive(loaded) (line 23, branch p1.body > p2.0): [a0_1_goto_point__1_0__0_0__, a0_2_receive_loaded_), window 0..
;   #3 goto_point((0.0, 0.0)) (line 24, branch p1.body > p2.0): [a0_2_receive_loaded_, a0_3_goto_point__0_0__0_0__), window 1.., claims base.steer+base.throttle
;   #4 speaker := 'loading' (line 29, branch p1.body > p2.1): an instant at 0, claims speaker
;   #5 send(ready) (line 30, branch p1.body > p2.1): an instant at 0
;   the task ends at tick a0_4_both_end
(define-fun alt_0 () Bool
 (and (>= a0_1_goto_point__1_0__0_0__ (+ 0 1))
     (>= a0_2_receive_loaded_ (+ a0_1_goto_point__1_0__0_0__ 0))
     (>= a0_3_goto_point__0_0__0_0__ (+ a0_2_receive_loaded_ 1))
     (>= a0_4_both_end a0_3_goto_point__0_0__0_0__)
     (<= 0 a0_4_both_end)
     (or (= a0_4_both_end a0_3_goto_point__0_0__0_0__) (= 0 a0_4_both_end))
     (=> (or (< a0_1_goto_point__1_0__0_0__ a0_2_receive_loaded_)
             (= a0_2_receive_loaded_ a0_1_goto_point__1_0__0_0__))
         false)))

; alternative 1 of 2
;   #1 goto_point((1.0, 0.0)) (line 22, branch p1.body > p2.0): [0, a1_1_goto_point__1_0__0_0__), window 1.., claims base.steer+base.throttle
;   #2 receive(loaded) (line 23, branch p1.body > p2.0): [a1_1_goto_point__1_0__0_0__, never ends), window 1..
;   #3 speaker := 'loading' (line 29, branch p1.body > p2.1): an instant at 0, claims speaker
;   #4 send(ready) (line 30, branch p1.body > p2.1): an instant at 0
;   no two of its phases claim one actuator
(define-fun alt_1 () Bool
 (and (>= a1_1_goto_point__1_0__0_0__ (+ 0 1)) (<= (+ 0) 0)))

; pairs of alternative 0 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #1-#3
(define-fun alt_0_one_branch () Bool
 false)

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (or (and alt_0 alt_0_one_branch) (and alt_1 false)))
(assert violation)
(check-sat)
