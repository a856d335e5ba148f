; conditional: every chain of instantaneous tasks is finite (the lowering terminated on every alternative) and no phase ends on the tick it starts
; frob-obligation-1: property 'no timelock' (timelock) of conditional (lyons.py:316)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_measure () Int)
(declare-fun a0_2_spin () Int)
(declare-fun a1_1_measure () Int)
(declare-fun a1_2_forward () Int)

; alternative 0 of 2 (it depends on data the checker does not track)
;   #1 measure (line 171, branch p1.body): [0, a0_1_measure), window 5..5
;   #2 spin (line 158, branch p1.body): [a0_1_measure, a0_2_spin), window 20..20, claims base.steer+base.throttle
;   the task ends at tick a0_2_spin
(define-fun alt_0 () Bool
 (and (>= a0_1_measure (+ 0 5))
     (<= a0_1_measure (+ 0 5))
     (>= a0_2_spin (+ a0_1_measure 20))
     (<= a0_2_spin (+ a0_1_measure 20))))

; alternative 1 of 2 (it depends on data the checker does not track)
;   #1 measure (line 171, branch p1.body): [0, a1_1_measure), window 5..5
;   #2 forward (line 152, branch p1.body): [a1_1_measure, a1_2_forward), window 30..30, claims base.steer+base.throttle
;   the task ends at tick a1_2_forward
(define-fun alt_1 () Bool
 (and (>= a1_1_measure (+ 0 5))
     (<= a1_1_measure (+ 0 5))
     (>= a1_2_forward (+ a1_1_measure 30))
     (<= a1_2_forward (+ a1_1_measure 30))))

; a phase of alternative 0 ends on the tick it starts, although its window (in alt_0) makes it
;    take at least its lower bound: #1 5.., #2 20..
(define-fun alt_0_instant () Bool
 (or (and (>= a0_1_measure (+ 0 5)) (>= 0 a0_1_measure))
    (and (>= a0_2_spin (+ a0_1_measure 20)) (<= a0_2_spin a0_1_measure))))

; a phase of alternative 1 ends on the tick it starts, although its window (in alt_1) makes it
;    take at least its lower bound: #1 5.., #2 30..
(define-fun alt_1_instant () Bool
 (or (and (>= a1_1_measure (+ 0 5)) (>= 0 a1_1_measure))
    (and (>= a1_2_forward (+ a1_1_measure 30)) (<= a1_2_forward a1_1_measure))))

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (or (and alt_0 alt_0_instant) (and alt_1 alt_1_instant)))
(assert violation)
(check-sat)
