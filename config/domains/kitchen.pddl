; Kitchen (the paper's Table I): prepare and serve a coffee and a soup for
; each of two people, each coffee made with coffee and water and stirred
; before it is served, each soup bowl with its own utensil.
;
; The robot reaches every open region from the counter;
; the motion layer chooses where the base stands. Each action grasps what
; it uses and puts sources and stirrers back where they were; an object in
; a closed region is out of reach. The arm pours, stirs and inserts over a
; dish on a worktop alone (the counter, a place at the table): one on a shelf
; or in a drawer is taken out first.
; BuildSymbolicProblem replaces the task's roles by the objects of phi*;
; the verified relations (insertable_in, reaches_bottom) are facts here.
(define (domain kitchen)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    location person substance - object
    storage surface - location           ; drawers, cabinets, bins; the counter and the places at the table
    item - object
    dish utensil source - item           ; what is served; stirrers and spoons; jars, pitchers and pots
    cup bowl - dish)
  (:predicates
    (at ?i - item ?l - location)
    (open ?l - location)
    (openable ?l - location)
    (provides ?s - source ?x - substance)     ; static: what a source pours
    (place-of ?p - person ?l - surface)       ; static: where each person sits
    (worktop ?l - surface)                    ; static: where the arm works over a dish
    (insertable_in ?u - utensil ?d - dish)    ; static: verified functional relations
    (reaches_bottom ?u - utensil ?d - dish)
    (contains ?d - dish ?x - substance)
    (stirred ?d - dish)
    (utensil_in ?u - utensil ?d - dish)
    (has_utensil ?d - dish)                   ; a utensil stands in it: nothing is poured or stirred past it
    (served ?d - dish ?p - person)
    (delivered ?d - dish))                    ; once served, nothing more is done to it

  (:action open-region
    :parameters (?r - storage)
    :precondition (and (openable ?r) (not (open ?r)))
    :effect (open ?r))

  (:action close-region
    :parameters (?r - storage)
    :precondition (and (openable ?r) (open ?r))
    :effect (not (open ?r)))

  (:action pour
    :parameters (?s - source ?x - substance ?v - dish ?ls ?lv - location)
    :precondition (and (provides ?s ?x) (not (delivered ?v)) (not (has_utensil ?v))
                       (at ?s ?ls) (open ?ls) (at ?v ?lv) (worktop ?lv))
    :effect (and (contains ?v ?x) (not (stirred ?v))))

  ; Stirring mixes what is in the dish now; a later pour undoes it.
  (:action stir
    :parameters (?u - utensil ?v - dish ?lu ?lv - location)
    :precondition (and (insertable_in ?u ?v) (reaches_bottom ?u ?v) (not (delivered ?v)) (not (has_utensil ?v))
                       (at ?u ?lu) (open ?lu) (at ?v ?lv) (worktop ?lv))
    :effect (stirred ?v))

  ; The utensil stays in the dish and travels with it. It goes in last: a
  ; source tilted over the dish, or a stirrer, would meet it.
  (:action insert-utensil
    :parameters (?u - utensil ?v - dish ?lu ?lv - location)
    :precondition (and (insertable_in ?u ?v) (not (has_utensil ?v)) (at ?u ?lu) (open ?lu) (at ?v ?lv) (worktop ?lv))
    :effect (and (utensil_in ?u ?v) (has_utensil ?v) (not (at ?u ?lu))))

  (:action take-out
    :parameters (?v - dish ?from - storage ?to - surface)
    :precondition (and (at ?v ?from) (open ?from) (worktop ?to) (not (delivered ?v)))
    :effect (and (at ?v ?to) (not (at ?v ?from))))

  (:action serve
    :parameters (?v - dish ?p - person ?from - location ?place - surface)
    :precondition (and (place-of ?p ?place) (at ?v ?from) (open ?from))
    :effect (and (served ?v ?p) (delivered ?v) (not (at ?v ?from)) (at ?v ?place))))
