; courier: no alternative reaches a wait that can never end (1 candidate wait(s) of 2 over 2 alternative(s)); a receive blocks only if every message on its topic was taken by another
; frob-obligation-1: property 'no deadlock' (deadlock) of courier (wrong_deadlock.py:35)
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
;   #5 send(loaded) (line 30, branch p1.body > p2.1): an instant at 0
;   the task ends at tick a0_4_both_end
(define-fun alt_0 () Bool
 (let ((a!1 (or (and (< 0 (+ 0 1)) (<= (+ 0 1) a0_2_receive_loaded_)))))
  (and (>= a0_1_goto_point__1_0__0_0__ (+ 0 1))
       (>= a0_2_receive_loaded_ (+ a0_1_goto_point__1_0__0_0__ 0))
       (>= a0_3_goto_point__0_0__0_0__ (+ a0_2_receive_loaded_ 1))
       (>= a0_4_both_end a0_3_goto_point__0_0__0_0__)
       (<= 0 a0_4_both_end)
       (or (= a0_4_both_end a0_3_goto_point__0_0__0_0__) (= 0 a0_4_both_end))
       (=> (or (< a0_1_goto_point__1_0__0_0__ a0_2_receive_loaded_)
               (= a0_2_receive_loaded_ a0_1_goto_point__1_0__0_0__))
           a!1))))

; alternative 1 of 2
;   #1 goto_point((1.0, 0.0)) (line 22, branch p1.body > p2.0): [0, a1_1_goto_point__1_0__0_0__), window 1.., claims base.steer+base.throttle
;   #2 receive(loaded) (line 23, branch p1.body > p2.0): [a1_1_goto_point__1_0__0_0__, never ends), window 1..
;   #3 speaker := 'loading' (line 29, branch p1.body > p2.1): an instant at 0, claims speaker
;   #4 send(loaded) (line 30, branch p1.body > p2.1): an instant at 0
(define-fun alt_1 () Bool
 (let ((a!1 (+ (ite (< 0 (+ 0 1)) 1 0))))
  (and (>= a1_1_goto_point__1_0__0_0__ (+ 0 1)) (<= a!1 0))))

; the waits of alternative 0 that an event or a message may always end (they cannot block): #2
(define-fun alt_0_waits_end () Bool
 false)

; wait #2 of alternative 1: receive(loaded) (line 23, branch p1.body > p2.0)
;   it blocks: waits for a message on 'loaded' that never comes
(define-fun alt_1_wait_2_blocked () Bool
 true)

;   and nothing cuts it off (no enclosing race, bound or terminate ends it)
(define-fun alt_1_wait_2_uncut () Bool
 true)

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (or (and alt_0 alt_0_waits_end)
    (and alt_1 alt_1_wait_2_blocked alt_1_wait_2_uncut)))
(assert violation)
(check-sat)
