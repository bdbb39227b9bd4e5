; For multiparent_domain.pddl and multiparent_strict_domain.pddl: b1 (a bin)
; is both a surface (drop) and a place (stow).
(define (problem multiparent-1)
  (:domain multiparent)
  (:objects h1 - hoist c1 c2 - crate a1 - storearea b1 - bin d1 - depot)
  (:init (lifting h1 c1) (at h1 a1) (clear a1) (clear b1) (clear c2))
  (:goal (and (on c1 b1))))
