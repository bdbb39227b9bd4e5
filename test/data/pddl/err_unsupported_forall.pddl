; expect: err_unsupported_forall.pddl:5:44: unsupported condition 'forall'
(define (domain d)
  (:types t)
  (:predicates (p ?x - t))
  (:action a :parameters () :precondition (forall (?x - t) (p ?x)) :effect (p ?x)))
