; Office domain of the paper (Fig. "A fragment of the PDDL office domain"),
; completed so that the goal is delivery through the lift.
;
; Completion (the paper gives only a fragment):
;  * Types: cubicles, the start region and the lift are regions.
;    goto_region goes to a cubicle; goto_lift is the only way into the lift.
;  * "goto_lift is to be performed only if the robot has collected all the
;    necessary documents": without quantifiers this is a counter. (pending)
;    starts at the number of cubicles with (get ?r) = 1; collect_document
;    decreases it; goto_lift requires (= (pending) 0).
;  * collect_document requires (not (collected ?r)) and holds the lock
;    (free ?v) while it runs, so a document is never collected twice.
;  * Delivery is (reached ?l) for the lift, the goal of every problem.
;  * Both moves require (not (= ?from ?to)): a move in place is meaningless
;    and has no cost entry in the attachment.
;  * Semantic attachment: (triggered ?from ?to) is the trigger function and
;    (external), (bound) are the indirect functions; their values default to
;    0 and are computed by the attachment when the action starts. The budget
;    eta on the covariance trace is the attachment's feasibility verdict, not
;    a PDDL condition; (goal-trace) only accumulates (bound).
;  * Metric: minimize (act-cost).
(define (domain office)
  (:requirements :typing :durative-actions :numeric-fluents
                 :negative-preconditions :equality)
  (:types robot region - object
          start cubicle lift - region)
  (:predicates
    (robot_in ?v - robot ?r - region)
    (collected ?r - region)
    (free ?v - robot)
    (reached ?l - lift))
  (:functions
    (triggered ?from ?to - region)
    (get ?r - region)
    (pending)
    (act-cost)
    (goal-trace)
    (external)
    (bound))

  (:durative-action goto_region
    :parameters (?v - robot ?from - region ?to - cubicle)
    :duration (= ?duration 100)
    :condition (and (at start (robot_in ?v ?from))
                    (at start (not (= ?from ?to))))
    :effect (and (at start (not (robot_in ?v ?from)))
                 (at start (increase (triggered ?from ?to) 1))
                 (at end (robot_in ?v ?to))
                 (at end (assign (triggered ?from ?to) 0))
                 (at end (increase (act-cost) (external)))
                 (at end (increase (goal-trace) (bound)))))

  (:durative-action collect_document
    :parameters (?v - robot ?r - cubicle)
    :duration (= ?duration 20)
    :condition (and (at start (robot_in ?v ?r))
                    (at start (> (get ?r) 0))
                    (at start (not (collected ?r)))
                    (at start (free ?v))
                    (over all (robot_in ?v ?r)))
    :effect (and (at start (not (free ?v)))
                 (at end (free ?v))
                 (at end (collected ?r))
                 (at end (decrease (pending) 1))
                 (at end (increase (act-cost) 4))))

  (:durative-action goto_lift
    :parameters (?v - robot ?from - region ?to - lift)
    :duration (= ?duration 100)
    :condition (and (at start (robot_in ?v ?from))
                    (at start (not (= ?from ?to)))
                    (at start (= (pending) 0)))
    :effect (and (at start (not (robot_in ?v ?from)))
                 (at start (increase (triggered ?from ?to) 1))
                 (at end (robot_in ?v ?to))
                 (at end (reached ?to))
                 (at end (assign (triggered ?from ?to) 0))
                 (at end (increase (act-cost) (external)))))
)
