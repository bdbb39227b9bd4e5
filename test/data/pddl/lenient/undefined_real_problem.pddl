; For undefined_domain.pddl: (reaction m1 m2) holds, so (react m1 m2) reads
; 'need', which can never have a value: still an error.
(define (problem undefined-2)
  (:domain undefined)
  (:objects m1 m2 - molecule)
  (:init (possible m1) (reaction m1 m2) (= (available m1) 0) (= (available m2) 0))
  (:goal (chosen m1)))
