; sequential: no two phases in different parallel branches that drive one actuator are active on a common tick (0 candidate pair(s) in different branches of 1 sharing an actuator, over 1 alternative(s))
; frob-obligation-1: property 'no effector conflict' (conflict) of sequential (lyons.py:313)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_forward () Int)
(declare-fun a0_2_spin () Int)

; alternative 0 of 1
;   #1 forward (line 152, branch p1.body): [0, a0_1_forward), window 30..30, claims base.steer+base.throttle
;   #2 spin (line 158, branch p1.body): [a0_1_forward, a0_2_spin), window 20..20, claims base.steer+base.throttle
;   the task ends at tick a0_2_spin
(define-fun alt_0 () Bool
 (and (>= a0_1_forward (+ 0 30))
     (<= a0_1_forward (+ 0 30))
     (>= a0_2_spin (+ a0_1_forward 20))
     (<= a0_2_spin (+ a0_1_forward 20))))

; pairs of alternative 0 that claim one actuator but lie in one branch, one after the other (never
;    active together by construction): #1-#2
(define-fun alt_0_one_branch () Bool
 false)

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (and alt_0 alt_0_one_branch))
(assert violation)
(check-sat)
