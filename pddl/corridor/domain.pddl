; Corridor domain of the paper (Fig. "A fragment of the PDDL corridor domain"),
; completed so that the task planner reasons about the automatic doors.
;
;  * goto_room (?from ?to - room) as in the paper: it needs (connected ?from ?to),
;    which holds for rooms joined through the central corridor by doors that
;    a human opens (generated from the world file).
;  * goto_door (?r - room ?d - door) as in the paper: the robot drives to an
;    automatic door of its room ((hasdoor ?r ?d)) and sets (expanded ?r ?d),
;    so that the attachment can check the covariance budget eta in front of
;    the door and add the roadmap edge through it. Its end effect
;    (door_open ?d) is the task-level record of that edge.
;  * goto_room_via_door (?from ?to - room ?d - door) crosses an open automatic
;    door into the adjacent room (both rooms have the door). It triggers
;    (triggered ?d ?to), i.e. the move starts at the door, and closes the door
;    (door_open ?d) again, as the paper removes the edge once the robot is
;    through. (triggered ...) takes a room or a door as its first argument.
;  * A door opened by goto_door stays (door_open ?d) if the robot leaves
;    through the corridor instead; that is never cheaper, and the geometric
;    context (roadmap edits) records the truth for the attachment.
;  * Semantic attachment: (triggered ...) and (expanded ...) are trigger
;    functions, (external) the indirect function. Metric: minimize (act-cost).
(define (domain corridor)
  (:requirements :typing :durative-actions :numeric-fluents
                 :negative-preconditions :equality)
  (:types room door - object)
  (:predicates
    (robot_in ?r - room)
    (visited ?r - room)
    (connected ?from ?to - room)
    (hasdoor ?r - room ?d - door)
    (door_open ?d - door))
  (:functions
    (triggered ?from - (either room door) ?to - room)
    (expanded ?r - room ?d - door)
    (act-cost)
    (external))

  (:durative-action goto_room
    :parameters (?from ?to - room)
    :duration (= ?duration 100)
    :condition (and (at start (robot_in ?from))
                    (at start (connected ?from ?to)))
    :effect (and (at start (not (robot_in ?from)))
                 (at start (increase (triggered ?from ?to) 1))
                 (at end (robot_in ?to))
                 (at end (assign (triggered ?from ?to) 0))
                 (at end (increase (act-cost) (external)))
                 (at end (visited ?to))))

  (:durative-action goto_door
    :parameters (?r - room ?d - door)
    :duration (= ?duration 40)
    :condition (and (at start (robot_in ?r))
                    (at start (hasdoor ?r ?d))
                    (at start (not (door_open ?d)))
                    (over all (robot_in ?r)))
    :effect (and (at start (increase (expanded ?r ?d) 1))
                 (at end (assign (expanded ?r ?d) 0))
                 (at end (door_open ?d))
                 (at end (increase (act-cost) (external)))))

  (:durative-action goto_room_via_door
    :parameters (?from ?to - room ?d - door)
    :duration (= ?duration 40)
    :condition (and (at start (robot_in ?from))
                    (at start (hasdoor ?from ?d))
                    (at start (hasdoor ?to ?d))
                    (at start (not (= ?from ?to)))
                    (at start (door_open ?d)))
    :effect (and (at start (not (robot_in ?from)))
                 (at start (increase (triggered ?d ?to) 1))
                 (at end (robot_in ?to))
                 (at end (visited ?to))
                 (at end (not (door_open ?d)))
                 (at end (assign (triggered ?d ?to) 0))
                 (at end (increase (act-cost) (external)))))
)
