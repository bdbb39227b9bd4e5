; Willow Garage domain (the paper's PETLON comparison): the robot starts at
; `start`, collects any k of the nine objects and delivers them to the person.
;
;  * goto_region moves between places; (triggered ?from ?to) is the trigger
;    function and (external) the indirect function (the geometric cost).
;  * collect_object picks up the object at an object place once; a counter
;    (collected-count) replaces a quantifier over "any k objects".
;  * deliver hands them over at the person: it needs
;    (>= (collected-count) (required)), with (required) = k in the problem;
;    the goal is (delivered) and (>= (collected-count) k). Nothing is
;    collected after the delivery.
;  * (free) is a lock held while collecting or delivering.
;  * Metric: minimize (act-cost).
(define (domain willow)
  (:requirements :typing :durative-actions :numeric-fluents
                 :negative-preconditions :equality)
  (:types place - object
          origin item recipient - place)
  (:predicates
    (robot_in ?p - place)
    (collected ?o - item)
    (free)
    (delivered))
  (:functions
    (triggered ?from ?to - place)
    (collected-count)
    (required)
    (act-cost)
    (external))

  (:durative-action goto_region
    :parameters (?from ?to - place)
    :duration (= ?duration 100)
    :condition (and (at start (robot_in ?from))
                    (at start (not (= ?from ?to))))
    :effect (and (at start (not (robot_in ?from)))
                 (at start (increase (triggered ?from ?to) 1))
                 (at end (robot_in ?to))
                 (at end (assign (triggered ?from ?to) 0))
                 (at end (increase (act-cost) (external)))))

  (:durative-action collect_object
    :parameters (?o - item)
    :duration (= ?duration 10)
    :condition (and (at start (robot_in ?o))
                    (at start (not (collected ?o)))
                    (at start (not (delivered)))
                    (at start (free))
                    (over all (robot_in ?o)))
    :effect (and (at start (not (free)))
                 (at end (free))
                 (at end (collected ?o))
                 (at end (increase (collected-count) 1))))

  (:durative-action deliver
    :parameters (?p - recipient)
    :duration (= ?duration 10)
    :condition (and (at start (robot_in ?p))
                    (at start (free))
                    (at start (not (delivered)))
                    (at start (>= (collected-count) (required)))
                    (over all (robot_in ?p)))
    :effect (and (at start (not (free)))
                 (at end (free))
                 (at end (delivered))))
)
