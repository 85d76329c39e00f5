; Unsolvable: city 2 has no truck, so nothing reaches its post office.
(define (problem no-truck)
  (:domain logistics)
  (:objects city1 city2 - city  airport1 airport2 - airport  post1 post2 - location
            truck1 - truck  plane - airplane  parcel - package)
  (:init (in-city airport1 city1) (in-city post1 city1) (in-city airport2 city2) (in-city post2 city2)
         (at truck1 airport1) (at plane airport1) (at parcel post1))
  (:goal (at parcel post2)))
