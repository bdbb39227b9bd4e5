; expect: err_problem_duplicate_object.pddl:5:33: duplicate definition of 's' in :objects
; domain: pddl/office/domain.pddl
(define (problem p)
  (:domain office)
  (:objects r - robot s - start s - cubicle l - lift)
  (:init (robot_in r s))
  (:goal (reached l)))
