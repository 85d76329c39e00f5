; Workshop (the paper's Table I): find a driver and a screw that fit each
; other and the marked hole of the workpiece, fasten the screw there, and
; put the driver back on the workbench.
;
; The robot has one hand and stands at a region to reach into it; drawers
; and the tool cabinet must be open. A screw goes in, and is fastened, only
; on a worktop (the workbench), never in a drawer it was carried into. BuildSymbolicProblem replaces the roles
; by the objects of phi*, whose verified relations (fits_tool_head, fits_in,
; near_workpiece) become facts of the initial state.
(define (domain workshop)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types
    location item - object
    storage surface - location        ; drawers and the tool cabinet; the workbench
    tool screw workpiece other - item)
  (:predicates
    (robot-at ?l - location)
    (hand-empty)
    (holding ?i - item)
    (at ?i - item ?l - location)
    (open ?l - location)
    (openable ?l - location)
    (worktop ?l - location)                        ; static: where the arm works on a workpiece
    (fits_tool_head ?t - tool ?s - screw)          ; static: verified functional relations
    (fits_in ?s - screw ?w - workpiece)
    (near_workpiece ?l - location ?w - workpiece)
    (inserted ?s - screw ?w - workpiece)
    (fastened ?s - screw ?w - workpiece)
    (used ?t - tool)
    (returned ?t - tool ?l - location))

  (:action navigate
    :parameters (?from ?to - location)
    :precondition (and (robot-at ?from) (not (= ?from ?to)))
    :effect (and (robot-at ?to) (not (robot-at ?from))))

  (:action open-region
    :parameters (?r - storage)
    :precondition (and (robot-at ?r) (hand-empty) (openable ?r) (not (open ?r)))
    :effect (open ?r))

  (:action close-region
    :parameters (?r - storage)
    :precondition (and (robot-at ?r) (hand-empty) (openable ?r) (open ?r))
    :effect (not (open ?r)))

  (:action pick
    :parameters (?i - item ?l - location)
    :precondition (and (robot-at ?l) (at ?i ?l) (open ?l) (hand-empty))
    :effect (and (holding ?i) (not (at ?i ?l)) (not (hand-empty))))

  (:action place
    :parameters (?i - item ?l - location)
    :precondition (and (robot-at ?l) (holding ?i) (open ?l))
    :effect (and (at ?i ?l) (hand-empty) (not (holding ?i))))

  ; The screw is set into the hole and stays there, loose.
  (:action insert-screw
    :parameters (?s - screw ?w - workpiece ?l - location)
    :precondition (and (holding ?s) (robot-at ?l) (at ?w ?l) (worktop ?l) (fits_in ?s ?w))
    :effect (and (inserted ?s ?w) (hand-empty) (not (holding ?s))))

  (:action fasten
    :parameters (?t - tool ?s - screw ?w - workpiece ?l - location)
    :precondition (and (holding ?t) (robot-at ?l) (at ?w ?l) (worktop ?l) (inserted ?s ?w) (fits_tool_head ?t ?s))
    :effect (and (fastened ?s ?w) (used ?t)))

  ; Reusable equipment goes back to a place near the work once it was used.
  (:action return-tool
    :parameters (?t - tool ?l - surface ?w - workpiece)
    :precondition (and (holding ?t) (used ?t) (robot-at ?l) (near_workpiece ?l ?w))
    :effect (and (at ?t ?l) (returned ?t ?l) (hand-empty) (not (holding ?t)))))
