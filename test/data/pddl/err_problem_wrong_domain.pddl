; expect: err_problem_wrong_domain.pddl:4:12: expected domain 'office', found 'corridor'
; domain: pddl/office/domain.pddl
(define (problem p)
  (:domain corridor)
  (:goal (reached l)))
