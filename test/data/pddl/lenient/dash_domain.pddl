; Leniency 3: '-' written against the type name, as IPC-2006 TPP writes
; (ready-to-load ?g -goods ?m - place). Names with '-' inside
; (ready-to-load) and negative numbers (-1) are unaffected.
; Strict: dash_strict_domain.pddl.
(define (domain dash)
  (:requirements :typing :durative-actions :numeric-fluents)
  (:types place goods truck)
  (:predicates (ready-to-load ?g -goods ?m - place) (at ?t -truck ?p - place)
               (loaded ?g - goods ?t - truck))
  (:functions (stock ?g -goods ?m - place) -number
              (level))
  (:durative-action load
    :parameters (?t -truck ?g -goods ?m - place)
    :duration (= ?duration (+ 2 -1))
    :condition (and (at start (ready-to-load ?g ?m)) (over all (at ?t ?m))
                    (at start (> (stock ?g ?m) -1)))
    :effect (and (at start (not (ready-to-load ?g ?m))) (at end (loaded ?g ?t))
                 (at end (decrease (stock ?g ?m) 1)) (at end (increase (level) -1)))))
