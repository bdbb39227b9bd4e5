; expect: err_type_mismatch.pddl:5:68: type mismatch in argument 1 of predicate 'at': expected robot, found '?p' of type place
(define (domain d)
  (:types robot place)
  (:predicates (at ?r - robot ?p - place))
  (:action a :parameters (?r - robot ?p - place) :precondition (at ?p ?r) :effect (not (at ?r ?p))))
