; announce_after: no two phases in different parallel branches that drive one actuator are active on a common tick (0 candidate pair(s) over 1 alternative(s))
; expected answer: unsat
; benchmark generated from python API
(set-info :status unknown)
(assert
 false)
(check-sat)
