; Not lenient: :objects repeat the domain's constant b2 with another type.
(define (problem constants-2)
  (:domain constants)
  (:objects b3 - batch
            a1 b2 - area)
  (:init (on b1 a1))
  (:goal (on b1 b2)))
