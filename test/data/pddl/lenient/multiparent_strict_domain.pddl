; Strict rewrite of multiparent_domain.pddl: each type once; 'bin' with
; both parents in (either ...).
(define (domain multiparent)
  (:requirements :typing :durative-actions)
  (:types hoist surface place - object
          area - surface
          container depot - place
          storearea transitarea - area
          crate - surface
          bin - (either place surface))
  (:predicates (clear ?s - surface) (on ?c - crate ?s - surface) (in ?c - crate ?p - place)
               (at ?h - hoist ?a - area) (lifting ?h - hoist ?c - crate))
  (:durative-action drop
    :parameters (?h - hoist ?c - crate ?s - surface ?a - area)
    :duration (= ?duration 1)
    :condition (and (at start (lifting ?h ?c)) (at start (clear ?s)) (over all (at ?h ?a)))
    :effect (and (at start (not (clear ?s))) (at end (not (lifting ?h ?c)))
                 (at end (on ?c ?s)) (at end (clear ?c))))
  (:durative-action stow
    :parameters (?h - hoist ?c - crate ?p - place ?a - area)
    :duration (= ?duration 2)
    :condition (and (at start (lifting ?h ?c)) (over all (at ?h ?a)))
    :effect (and (at end (not (lifting ?h ?c))) (at end (in ?c ?p)))))
