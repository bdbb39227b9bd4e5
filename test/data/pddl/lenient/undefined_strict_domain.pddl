; Strict rewrite of undefined_domain.pddl for undefined_problem.pddl: without
; 'react', which static facts rule out there.
(define (domain undefined)
  (:requirements :typing :durative-actions :numeric-fluents)
  (:types molecule)
  (:predicates (reaction ?x ?y - molecule) (possible ?x - molecule) (chosen ?x - molecule))
  (:functions (available ?x - molecule) (need ?x ?y - molecule))
  (:durative-action choose
    :parameters (?x - molecule)
    :duration (= ?duration 1)
    :condition (at start (possible ?x))
    :effect (and (at end (chosen ?x)) (at end (increase (available ?x) 1)))))
