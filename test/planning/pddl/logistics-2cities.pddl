; One package from a post office in city 1 to one in city 2. Optimal: 10 steps.
(define (problem two-cities)
  (:domain logistics)
  (:objects city1 city2 - city  airport1 airport2 - airport  post1 post2 - location
            truck1 truck2 - truck  plane - airplane  parcel - package)
  (:init (in-city airport1 city1) (in-city post1 city1) (in-city airport2 city2) (in-city post2 city2)
         (at truck1 airport1) (at truck2 airport2) (at plane airport1) (at parcel post1))
  (:goal (at parcel post2)))
