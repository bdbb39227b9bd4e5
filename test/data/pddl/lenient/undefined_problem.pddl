; For undefined_domain.pddl: no (reaction ...) holds, so static facts rule
; out every 'react', the only reader of 'need' (no error, a warning).
(define (problem undefined-1)
  (:domain undefined)
  (:objects m1 m2 - molecule)
  (:init (possible m1) (= (available m1) 0) (= (available m2) 0))
  (:goal (chosen m1)))
