; expect: err_undefined_type.pddl:4:36: undefined type 'place'
(define (domain d)
  (:types robot)
  (:predicates (at ?r - robot ?p - place)))
