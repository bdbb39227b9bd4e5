; A worker welds a beam while a crane holds it up. The crane's `free` is
; released at the end of one lift and used again by the next; the weld's
; `lifted` over-all condition is opened by the crane, another agent. A crane
; whose lift is shorter than a weld cannot serve it.
(define (domain crane)
  (:requirements :strips :typing :durative-actions :fluents :negative-preconditions)
  (:types site agent beam - object  worker crane - agent)
  (:predicates (at ?a - agent ?s - site) (link ?x ?y - site) (beam-at ?b - beam ?s - site)
               (lifted ?b - beam) (free ?c - crane) (welded ?b - beam) (idle ?w - worker))
  (:functions (dist ?x ?y - site) (hold ?c - crane) (cost))
  (:durative-action move :parameters (?a - agent ?x ?y - site) :duration (= ?duration (dist ?x ?y))
    :condition (and (at start (at ?a ?x)) (at start (link ?x ?y)))
    :effect (and (at start (not (at ?a ?x))) (at end (at ?a ?y)) (at end (increase (cost) (dist ?x ?y)))))
  (:durative-action lift :parameters (?c - crane ?b - beam ?s - site) :duration (= ?duration (hold ?c))
    :condition (and (over all (at ?c ?s)) (at start (beam-at ?b ?s)) (at start (free ?c)))
    :effect (and (at start (not (free ?c))) (at start (lifted ?b)) (at end (not (lifted ?b)))
                 (at end (free ?c)) (at end (increase (cost) 2))))
  (:durative-action weld :parameters (?w - worker ?b - beam ?s - site) :duration (= ?duration 4)
    :condition (and (over all (at ?w ?s)) (at start (beam-at ?b ?s)) (over all (lifted ?b)) (at start (idle ?w)))
    :effect (and (at start (not (idle ?w))) (at end (idle ?w)) (at end (welded ?b))
                 (at end (increase (cost) 1)))))
