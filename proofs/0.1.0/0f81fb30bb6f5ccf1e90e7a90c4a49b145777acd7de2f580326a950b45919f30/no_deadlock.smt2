; goto_declared: no alternative reaches a wait that can never end (0 candidate wait(s) of 1 over 1 alternative(s)); a receive blocks only if every message on its topic was taken by another
; frob-obligation-1: property 'no deadlock' (deadlock) of goto_declared (goto_point.py:144)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_goto_point_1__2_ () Int)

; alternative 0 of 1
;   #1 goto_point(1, 2) (line 117, branch p1.body): [0, a0_1_goto_point_1__2_), window 1.., claims base.steer+base.throttle
;   the task ends at tick a0_1_goto_point_1__2_
(define-fun alt_0 () Bool
 (and (>= a0_1_goto_point_1__2_ (+ 0 1))
     (=> (and (< 0 1000000000)) (>= a0_1_goto_point_1__2_ (+ 0 1)))
     (=> (< 0 1000000000) (<= a0_1_goto_point_1__2_ (+ 0 2000)))))

; the waits of alternative 0 that an event or a message may always end (they cannot block): #1
(define-fun alt_0_waits_end () Bool
 false)

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (and alt_0 alt_0_waits_end))
(assert violation)
(check-sat)
