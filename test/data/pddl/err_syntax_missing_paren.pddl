; expect: err_syntax_missing_paren.pddl:4:4: expected a predicate name, found ':action'
(define (domain d)
  (:predicates (p)
  (:action a :parameters () :precondition (p) :effect (not (p))))
