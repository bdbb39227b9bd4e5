; Leniency 1 in a problem: (= total-fuel-used 0) in :init, a bare 0-ary
; function in the goal and the metric. Strict: zeroary_strict_problem.pddl.
(define (problem zeroary-1)
  (:domain zeroary)
  (:objects a1 - aircraft c1 c2 - city)
  (:init (at a1 c1)
         (= (distance c1 c2) 356.799988)
         (= (distance c2 c1) 356.799988)
         (= (slow-burn a1) 2)
         (= (fuel a1) 1000)
         (= total-fuel-used 0))
  (:goal (and (at a1 c2) (>= total-fuel-used 0)))
  (:metric minimize (+ (* 4 (total-time)) (* 0.005 total-fuel-used))))
