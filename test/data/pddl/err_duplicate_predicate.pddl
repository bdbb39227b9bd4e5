; expect: err_duplicate_predicate.pddl:3:21: duplicate definition of predicate 'p'
(define (domain d)
  (:predicates (p) (p ?x)))
