; expect: err_undefined_predicate.pddl:4:56: undefined predicate 'q'
(define (domain d)
  (:predicates (p))
  (:action a :parameters () :precondition (p) :effect (q)))
