; expect: err_problem_undefined_object.pddl:6:37: undefined object 'c7'
; domain: pddl/office/domain.pddl
(define (problem p)
  (:domain office)
  (:objects r - robot s - start c1 - cubicle l - lift)
  (:init (robot_in r s) (robot_in r c7))
  (:goal (reached l)))
