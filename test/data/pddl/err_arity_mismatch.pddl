; expect: err_arity_mismatch.pddl:5:54: arity mismatch: predicate 'at' expects 2 argument(s), found 1
(define (domain d)
  (:types robot place)
  (:predicates (at ?r - robot ?p - place))
  (:action a :parameters (?r - robot) :precondition (at ?r) :effect (not (at ?r))))
