; Leniency 1: a 0-ary function written without parentheses, as IPC-2002
; zenotravel writes (increase total-fuel-used ...). Strict: zeroary_strict_domain.pddl.
(define (domain zeroary)
  (:requirements :typing :durative-actions :numeric-fluents)
  (:types aircraft city)
  (:predicates (at ?a - aircraft ?c - city))
  (:functions (distance ?c1 ?c2 - city) (slow-burn ?a - aircraft) (fuel ?a - aircraft)
              (total-fuel-used))
  (:durative-action fly
    :parameters (?a - aircraft ?c1 ?c2 - city)
    :duration (= ?duration (distance ?c1 ?c2))
    :condition (and (at start (at ?a ?c1))
                    (at start (>= (fuel ?a) (* (distance ?c1 ?c2) (slow-burn ?a))))
                    (at start (< total-fuel-used 1000))
                    (at start (not (= total-fuel-used 999))))
    :effect (and (at start (not (at ?a ?c1)))
                 (at end (at ?a ?c2))
                 (at end (increase total-fuel-used (* (distance ?c1 ?c2) (slow-burn ?a))))
                 (at end (decrease (fuel ?a) (* (distance ?c1 ?c2) (slow-burn ?a)))))))
