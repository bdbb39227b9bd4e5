; Strict rewrite of dash_domain.pddl: '- type' everywhere.
(define (domain dash)
  (:requirements :typing :durative-actions :numeric-fluents)
  (:types place goods truck)
  (:predicates (ready-to-load ?g - goods ?m - place) (at ?t - truck ?p - place)
               (loaded ?g - goods ?t - truck))
  (:functions (stock ?g - goods ?m - place) - number
              (level))
  (:durative-action load
    :parameters (?t - truck ?g - goods ?m - place)
    :duration (= ?duration (+ 2 -1))
    :condition (and (at start (ready-to-load ?g ?m)) (over all (at ?t ?m))
                    (at start (> (stock ?g ?m) -1)))
    :effect (and (at start (not (ready-to-load ?g ?m))) (at end (loaded ?g ?t))
                 (at end (decrease (stock ?g ?m) 1)) (at end (increase (level) -1)))))
