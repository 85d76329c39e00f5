; Living Room (the paper's Table I): give each of two people their own
; refreshment setting (a cup and a plate) on the table next to their seat,
; and put the remote on the table both can reach.
;
; The robot carries one object at a time between the supports; it has to
; stand at a support to pick from it or place on it. BuildSymbolicProblem
; replaces the roles by the objects of phi*, whose verified relations
; (near_seat, fits_on) become facts of the initial state.
(define (domain living_room)
  (:requirements :strips :typing :equality)
  (:types
    location item - object
    support seat - location)     ; tables and the sideboard; where people sit
  (:predicates
    (robot-at ?l - location)
    (hand-empty)
    (holding ?i - item)
    (on ?i - item ?l - location)
    (near_seat ?s - support ?seat - seat)   ; static: verified functional relations
    (fits_on ?i - item ?s - support))

  (:action navigate
    :parameters (?from ?to - location)
    :precondition (and (robot-at ?from) (not (= ?from ?to)))
    :effect (and (robot-at ?to) (not (robot-at ?from))))

  (:action pick
    :parameters (?i - item ?s - location)
    :precondition (and (robot-at ?s) (on ?i ?s) (hand-empty))
    :effect (and (holding ?i) (not (on ?i ?s)) (not (hand-empty))))

  (:action place-on-support
    :parameters (?i - item ?s - support)
    :precondition (and (robot-at ?s) (holding ?i))
    :effect (and (on ?i ?s) (hand-empty) (not (holding ?i)))))
