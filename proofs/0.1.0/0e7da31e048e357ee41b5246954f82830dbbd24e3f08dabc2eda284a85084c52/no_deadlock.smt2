; drop_off_object: no alternative reaches a wait that can never end (0 candidate wait(s) of 0 over 4 alternative(s)); a receive blocks only if every message on its topic was taken by another
; frob-obligation-1: property 'no deadlock' (deadlock) of drop_off_object (rap_move_object.py:181)
; the constraints of every alternative of the lowered task (alt_N) and the
; negated property over their tick variables (violation): unsat means no
; alternative has a run that breaks the property
; expected answer: unsat
(declare-fun a0_1_start_drop_off () Int)
(declare-fun a0_2_finish_drop_off () Int)
(declare-fun a1_1_start_drop_off () Int)
(declare-fun a1_2_finish_drop_off () Int)
(declare-fun a2_1_start_drop_off () Int)
(declare-fun a2_2_finish_drop_off () Int)
(declare-fun a3_1_start_drop_off () Int)
(declare-fun a3_2_finish_drop_off () Int)

; alternative 0 of 4 (it depends on data the checker does not track)
;   #1 start-drop-off (line 81, branch p1.body): [0, a0_1_start_drop_off), window 50..50
;   #2 gripper := 'release' (line 116, branch p1.body): an instant at a0_1_start_drop_off, claims gripper
;   #3 finish-drop-off (line 81, branch p1.body): [a0_1_start_drop_off, a0_2_finish_drop_off), window 50..50
;   the task ends at tick a0_2_finish_drop_off
;   none of its phases waits for an event or a message
(define-fun alt_0 () Bool
 (and (>= a0_1_start_drop_off (+ 0 50))
     (<= a0_1_start_drop_off (+ 0 50))
     (>= a0_2_finish_drop_off (+ a0_1_start_drop_off 50))
     (<= a0_2_finish_drop_off (+ a0_1_start_drop_off 50))))

; alternative 1 of 4 (it depends on data the checker does not track)
;   #1 start-drop-off (line 81, branch p1.body): [0, a1_1_start_drop_off), window 50..50
;   #2 gripper := 'release' (line 105, branch p1.body): an instant at a1_1_start_drop_off, claims gripper
;   #3 finish-drop-off (line 81, branch p1.body): [a1_1_start_drop_off, a1_2_finish_drop_off), window 50..50
;   the task ends at tick a1_2_finish_drop_off
;   none of its phases waits for an event or a message
(define-fun alt_1 () Bool
 (and (>= a1_1_start_drop_off (+ 0 50))
     (<= a1_1_start_drop_off (+ 0 50))
     (>= a1_2_finish_drop_off (+ a1_1_start_drop_off 50))
     (<= a1_2_finish_drop_off (+ a1_1_start_drop_off 50))))

; alternative 2 of 4
;   #1 start-drop-off (line 81, branch p1.body): [0, a2_1_start_drop_off), window 50..50
;   #2 gripper := 'release' (line 116, branch p1.body): an instant at a2_1_start_drop_off, claims gripper
;   #3 finish-drop-off (line 81, branch p1.body): [a2_1_start_drop_off, a2_2_finish_drop_off), window 50..50
;   the task ends at tick a2_2_finish_drop_off
;   none of its phases waits for an event or a message
(define-fun alt_2 () Bool
 (and (>= a2_1_start_drop_off (+ 0 50))
     (<= a2_1_start_drop_off (+ 0 50))
     (>= a2_2_finish_drop_off (+ a2_1_start_drop_off 50))
     (<= a2_2_finish_drop_off (+ a2_1_start_drop_off 50))))

; alternative 3 of 4
;   #1 start-drop-off (line 81, branch p1.body): [0, a3_1_start_drop_off), window 50..50
;   #2 gripper := 'release' (line 116, branch p1.body): an instant at a3_1_start_drop_off, claims gripper
;   #3 finish-drop-off (line 81, branch p1.body): [a3_1_start_drop_off, a3_2_finish_drop_off), window 50..50
;   the task ends at tick a3_2_finish_drop_off
;   none of its phases waits for an event or a message
(define-fun alt_3 () Bool
 (and (>= a3_1_start_drop_off (+ 0 50))
     (<= a3_1_start_drop_off (+ 0 50))
     (>= a3_2_finish_drop_off (+ a3_1_start_drop_off 50))
     (<= a3_2_finish_drop_off (+ a3_1_start_drop_off 50))))

; the negated property: an alternative together with one of its cases
(define-fun violation () Bool
 (or (and alt_0 false) (and alt_1 false) (and alt_2 false) (and alt_3 false)))
(assert violation)
(check-sat)
