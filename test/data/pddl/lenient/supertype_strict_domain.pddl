; Strict rewrite of supertype_domain.pddl: the supertypes declared (last).
(define (domain supertype)
  (:requirements :typing :durative-actions)
  (:types depot market - place
          truck goods - locatable
          place locatable - object)
  (:predicates (connected ?p1 ?p2 - place) (at ?x - locatable ?p - place))
  (:durative-action drive
    :parameters (?t - truck ?from ?to - place)
    :duration (= ?duration 1)
    :condition (and (at start (at ?t ?from)) (over all (connected ?from ?to)))
    :effect (and (at start (not (at ?t ?from))) (at end (at ?t ?to)))))
