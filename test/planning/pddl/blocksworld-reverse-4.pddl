; Reverse a tower of four blocks. Optimal: 8 steps (every block moves once).
(define (problem reverse-4)
  (:domain blocksworld)
  (:objects a b c d - block)
  (:init (on a b) (on b c) (on c d) (ontable d) (clear a) (handempty))
  (:goal (and (on d c) (on c b) (on b a) (ontable a))))
