; Leniency 6 (undefined_problem.pddl): 'need' has no initial value, no effect
; changes it and no attachment declares it, and only 'react' reads it, as
; IPC-2006 pathways reads need-for-synthesis. Strict: undefined_strict_domain.pddl.
(define (domain undefined)
  (:requirements :typing :durative-actions :numeric-fluents)
  (:types molecule)
  (:predicates (reaction ?x ?y - molecule) (possible ?x - molecule) (chosen ?x - molecule))
  (:functions (available ?x - molecule) (need ?x ?y - molecule))
  (:durative-action choose
    :parameters (?x - molecule)
    :duration (= ?duration 1)
    :condition (at start (possible ?x))
    :effect (and (at end (chosen ?x)) (at end (increase (available ?x) 1))))
  (:durative-action react
    :parameters (?x ?y - molecule)
    :duration (= ?duration 1)
    :condition (and (at start (>= (available ?x) (need ?x ?y))) (over all (reaction ?x ?y)))
    :effect (and (at start (decrease (available ?x) (need ?x ?y)))
                 (at end (increase (available ?y) 1)))))
