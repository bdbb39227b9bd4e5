; expect: err_undefined_variable.pddl:5:67: undefined variable '?y'
(define (domain d)
  (:types t)
  (:predicates (p ?x - t))
  (:action a :parameters (?x - t) :precondition (p ?x) :effect (p ?y)))
