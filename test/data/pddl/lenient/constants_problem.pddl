; Leniency 5: :objects repeat the domain's constants b1 and b2 with their
; type, as the IPC-2004 compiled problems do. Strict: constants_strict_problem.pddl.
(define (problem constants-1)
  (:domain constants)
  (:objects b1 b3 b2 - batch
            a1 a2 - area)
  (:init (on b1 a1) (on b2 a1) (on b3 a2))
  (:goal (and (on b1 a2) (on b3 a1))))
