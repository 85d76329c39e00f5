; Unsolvable: each goal atom is reachable alone, never both.
(define (problem cycle)
  (:domain blocksworld)
  (:objects a b - block)
  (:init (ontable a) (ontable b) (clear a) (clear b) (handempty))
  (:goal (and (on a b) (on b a))))
