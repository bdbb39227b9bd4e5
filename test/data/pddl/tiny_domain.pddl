; Small classical domain for grounding counts checked by hand (see pddl_grounding_test).
(define (domain tiny)
  (:requirements :strips :typing :negative-preconditions :equality :numeric-fluents)
  (:types place - object
          room hall - place)
  (:predicates (at ?p - place) (link ?a ?b - place) (lit ?p - place))
  (:functions (fuel) (cost ?a ?b - place))
  (:action move
    :parameters (?a ?b - place)
    :precondition (and (at ?a) (link ?a ?b) (not (= ?a ?b)) (>= (fuel) (cost ?a ?b)))
    :effect (and (not (at ?a)) (at ?b) (decrease (fuel) (cost ?a ?b))))
  (:action light
    :parameters (?r - room)
    :precondition (and (at ?r) (not (lit ?r)))
    :effect (lit ?r)))
