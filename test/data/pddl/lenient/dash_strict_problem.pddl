; Strict rewrite of dash_problem.pddl.
(define (problem dash-1)
  (:domain dash)
  (:objects t1 - truck g1 g2 - goods m1 - place)
  (:init (at t1 m1) (ready-to-load g1 m1) (ready-to-load g2 m1)
         (= (stock g1 m1) 3) (= (stock g2 m1) -1) (= (level) -1))
  (:goal (and (loaded g1 t1))))
