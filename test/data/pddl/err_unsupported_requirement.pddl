; expect: err_unsupported_requirement.pddl:3:18: unsupported requirement :derived-predicates
(define (domain d)
  (:requirements :derived-predicates :typing)
  (:predicates (p)))
