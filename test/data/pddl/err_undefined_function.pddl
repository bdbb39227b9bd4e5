; expect: err_undefined_function.pddl:5:66: undefined function 'fuel'
(define (domain d)
  (:predicates (p))
  (:functions (cost))
  (:action a :parameters () :precondition (p) :effect (increase (fuel) 1)))
