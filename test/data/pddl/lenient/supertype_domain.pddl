; Leniency 2: supertypes used in :types but never declared, as IPC-2006 TPP
; writes them. Strict: supertype_strict_domain.pddl.
(define (domain supertype)
  (:requirements :typing :durative-actions)
  (:types depot market - place
          truck goods - locatable)
  (:predicates (connected ?p1 ?p2 - place) (at ?x - locatable ?p - place))
  (:durative-action drive
    :parameters (?t - truck ?from ?to - place)
    :duration (= ?duration 1)
    :condition (and (at start (at ?t ?from)) (over all (connected ?from ?to)))
    :effect (and (at start (not (at ?t ?from))) (at end (at ?t ?to)))))
