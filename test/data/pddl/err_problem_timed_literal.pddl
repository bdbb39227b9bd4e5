; expect: err_problem_timed_literal.pddl:6:26: unsupported timed initial literal (at 10 ...)
; domain: pddl/office/domain.pddl
(define (problem p)
  (:domain office)
  (:objects r - robot s - start l - lift)
  (:init (robot_in r s) (at 10 (free r)))
  (:goal (reached l)))
