; expect: err_problem_duplicate_init.pddl:6:42: duplicate definition of the initial value of (pending), first set at err_problem_duplicate_init.pddl:6:26
; domain: pddl/office/domain.pddl
(define (problem p)
  (:domain office)
  (:objects r - robot s - start l - lift)
  (:init (robot_in r s) (= (pending) 0) (= (pending) 1))
  (:goal (reached l)))
