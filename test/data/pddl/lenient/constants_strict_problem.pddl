; Strict rewrite of constants_problem.pddl: the constants not repeated.
(define (problem constants-1)
  (:domain constants)
  (:objects b3 - batch
            a1 a2 - area)
  (:init (on b1 a1) (on b2 a1) (on b3 a2))
  (:goal (and (on b1 a2) (on b3 a1))))
