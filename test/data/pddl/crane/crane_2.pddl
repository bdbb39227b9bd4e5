; Two beams, a short crane next to them (its lift, 3, is shorter than a weld)
; and a long crane a site away: the long crane must come over and lift twice.
(define (problem crane-2) (:domain crane)
  (:objects s1 s2 - site w - worker near far - crane b1 b2 - beam)
  (:init (at w s1) (at near s1) (at far s2) (idle w) (free near) (free far)
         (beam-at b1 s1) (beam-at b2 s1) (link s1 s2) (link s2 s1)
         (= (dist s1 s2) 5) (= (dist s2 s1) 5) (= (hold near) 3) (= (hold far) 6) (= (cost) 0))
  (:goal (and (welded b1) (welded b2)))
  (:metric minimize (cost)))
