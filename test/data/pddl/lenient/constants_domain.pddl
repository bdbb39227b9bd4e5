; For leniency 5 (constants_problem.pddl): a domain with constants, as the
; IPC-2004 compiled domains declare them.
(define (domain constants)
  (:requirements :typing :durative-actions)
  (:types batch area)
  (:constants b1 b2 - batch)
  (:predicates (on ?b - batch ?a - area))
  (:durative-action move
    :parameters (?b - batch ?from ?to - area)
    :duration (= ?duration 1)
    :condition (at start (on ?b ?from))
    :effect (and (at start (not (on ?b ?from))) (at end (on ?b ?to)))))
