; expect: err_unsupported_derived.pddl:4:4: unsupported domain section :derived
(define (domain d)
  (:predicates (p) (q))
  (:derived (p) (q)))
