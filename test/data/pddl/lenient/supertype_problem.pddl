; For supertype_domain.pddl and supertype_strict_domain.pddl; 'place' is
; also an object's type.
(define (problem supertype-1)
  (:domain supertype)
  (:objects t1 - truck g1 - goods d1 - depot m1 m2 - market p1 - place)
  (:init (at t1 d1) (at g1 m1) (connected d1 m1) (connected m1 p1) (connected p1 m2))
  (:goal (at t1 m2)))
