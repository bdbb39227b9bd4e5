; expect: err_unsupported_when.pddl:4:56: unsupported conditional effect 'when'
(define (domain d)
  (:predicates (p) (q))
  (:action a :parameters () :precondition (p) :effect (when (p) (q))))
