; expect: err_duplicate_action.pddl:5:12: duplicate definition of action 'a'
(define (domain d)
  (:predicates (p))
  (:action a :parameters () :precondition (p) :effect (not (p)))
  (:action a :parameters () :precondition (p) :effect (not (p))))
