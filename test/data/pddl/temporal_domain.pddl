; Exercises every supported construct: either, constants, duration
; inequalities, ?duration in effects, all assignment operators.
(define (domain temporal)
  (:requirements :typing :durative-actions :duration-inequalities :fluents
                 :negative-preconditions :equality)
  (:types vehicle place - object
          truck - vehicle
          depot city - place)
  (:constants base - depot)
  (:predicates (at ?v - vehicle ?p - (either depot city)) (busy ?v - vehicle) (served ?c - city))
  (:functions (speed ?v - vehicle) (dist ?a ?b - place) (energy ?v - vehicle) (total) (gain))
  (:durative-action drive
    :parameters (?v - vehicle ?a ?b - place)
    :duration (and (>= ?duration (/ (dist ?a ?b) (speed ?v)))
                   (<= ?duration (* 2 (/ (dist ?a ?b) (speed ?v)))))
    :condition (and (at start (at ?v ?a)) (at start (not (busy ?v)))
                    (at start (>= (energy ?v) (dist ?a ?b)))
                    (over all (busy ?v)))
    :effect (and (at start (busy ?v)) (at start (not (at ?v ?a)))
                 (at end (at ?v ?b)) (at end (not (busy ?v)))
                 (at end (decrease (energy ?v) (dist ?a ?b)))
                 (at end (increase (total) (+ ?duration (- (dist ?a ?b) 1))))))
  (:durative-action serve
    :parameters (?t - truck ?c - city)
    :duration (= ?duration 5)
    :condition (and (at start (at ?t ?c)) (over all (at ?t ?c)) (at end (not (served ?c))))
    :effect (and (at end (served ?c)) (at start (scale-up (gain) 2)) (at end (scale-down (gain) 4))
                 (at end (assign (energy ?t) 100))))
  (:action refuel
    :parameters (?v - vehicle)
    :precondition (and (at ?v base) (< (energy ?v) 50))
    :effect (increase (energy ?v) 10)))
