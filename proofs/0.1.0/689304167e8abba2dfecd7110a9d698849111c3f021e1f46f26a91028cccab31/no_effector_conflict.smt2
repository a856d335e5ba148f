; traffic: no two phases in different parallel branches that drive one actuator are active on a common tick (0 candidate pair(s) in different branches of 0 sharing an actuator, over 1 alternative(s))
; frob-obligation-1: property 'no effector conflict' (conflict) of traffic (lyons.py:322)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_traffic () Int)

; alternative 0 of 1
;   #1 traffic (line 322, branch p1.body): [0, a0_1_traffic), window 1..
;   the task ends at tick a0_1_traffic
;   no two of its phases claim one actuator
(define-fun alt_0 () Bool
 (and (>= a0_1_traffic (+ 0 1))))

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (and alt_0 false))
(assert violation)
(check-sat)
