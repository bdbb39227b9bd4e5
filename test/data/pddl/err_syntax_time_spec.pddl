; expect: err_syntax_time_spec.pddl:6:25: expected 'start' or 'end' after 'at', found 'begin'
(define (domain d)
  (:requirements :durative-actions)
  (:predicates (p))
  (:durative-action a :parameters () :duration (= ?duration 1)
    :condition (and (at begin (p)))
    :effect (at end (not (p)))))
