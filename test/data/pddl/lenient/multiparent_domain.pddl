; Leniency 4: a type declared again with another parent, as IPC-2006 storage
; writes 'area' (first "- object", then "- surface"), and 'bin', a subtype
; of both place and surface. Strict: multiparent_strict_domain.pddl.
(define (domain multiparent)
  (:requirements :typing :durative-actions)
  (:types hoist surface place area - object
          container depot - place
          storearea transitarea - area
          area crate - surface
          bin - place
          bin - surface)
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
