; expect: err_problem_arity_function.pddl:6:29: arity mismatch: function 'get' expects 1 argument(s), found 2
; domain: pddl/office/domain.pddl
(define (problem p)
  (:domain office)
  (:objects r - robot s - start c1 - cubicle l - lift)
  (:init (robot_in r s) (= (get c1 s) 1))
  (:goal (reached l)))
