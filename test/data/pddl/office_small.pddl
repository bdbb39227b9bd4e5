; Hand-made office problem: two cubicles, a document in c2 only.
(define (problem office-small)
  (:domain office)
  (:objects r - robot s - start c1 c2 - cubicle l - lift)
  (:init (robot_in r s) (free r)
         (= (get c1) 0) (= (get c2) 1)
         (= (pending) 1) (= (act-cost) 0) (= (goal-trace) 0))
  (:goal (and (reached l)))
  (:metric minimize (act-cost)))
