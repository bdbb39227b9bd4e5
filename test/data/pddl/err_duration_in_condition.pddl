; expect: err_duration_in_condition.pddl:7:38: expected a numeric expression, found '?duration'
(define (domain d)
  (:requirements :durative-actions :numeric-fluents)
  (:predicates (p))
  (:functions (f))
  (:durative-action a :parameters () :duration (= ?duration 1)
    :condition (and (at start (> (f) ?duration)))
    :effect (at end (not (p)))))
