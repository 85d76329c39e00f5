#pragma once
// Scaled instances of the classic test domains (test/planning/pddl), shared
// by the planning tests and the planner benchmark.
#include <string>

namespace grab_tamp::test {

// n balls from room a to room b with two grippers; optimal plans have 3n - 1
// steps for even n.
inline std::string gripperProblem(int balls) {
  std::string objects, at, goal;
  for (int i = 1; i <= balls; ++i) {
    const std::string ball = "ball" + std::to_string(i);
    objects += " " + ball;
    at += " (at " + ball + " rooma)";
    goal += " (at " + ball + " roomb)";
  }
  return "(define (problem gripper-" + std::to_string(balls) + ") (:domain gripper)\n"
         "  (:objects rooma roomb - room" + objects + " - ball left right - gripper)\n"
         "  (:init (at-robby rooma) (free left) (free right)" + at + ")\n"
         "  (:goal (and" + goal + ")))\n";
}

// A tower of n blocks b1 (top) .. bn to be rebuilt upside down; optimal plans
// move every block once: 2n steps.
inline std::string reverseTowerProblem(int blocks) {
  std::string objects, init = "(clear b1) (handempty) (ontable b" + std::to_string(blocks) + ")", goal = "(ontable b1)";
  for (int i = 1; i <= blocks; ++i) {
    objects += " b" + std::to_string(i);
    if (i < blocks) {
      init += " (on b" + std::to_string(i) + " b" + std::to_string(i + 1) + ")";
      goal += " (on b" + std::to_string(i + 1) + " b" + std::to_string(i) + ")";
    }
  }
  return "(define (problem reverse-" + std::to_string(blocks) + ") (:domain blocksworld)\n"
         "  (:objects" + objects + " - block)\n  (:init " + init + ")\n  (:goal (and " + goal + ")))\n";
}

}  // namespace grab_tamp::test
