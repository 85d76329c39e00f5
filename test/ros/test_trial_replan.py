#!/usr/bin/python3
"""rostest: motion failures fed back to the task planner, in whole trials of
the real nodes (trial.launch, each on a master of its own).

- A cup out of the arm's reach (test/ros/variants/k01_cup_out_of_reach.yaml,
  seed 1): the grounding takes it, its take-out finds no stand, and the
  coordinator grounds again without it, inspects the last drawer, finds
  another cup, plans again and serves it: SUCCESS with every goal true.
- With no replanning budget, that first failure ends the trial, named.
- Both cups out of reach (k02, seed 2): no other cup is found in any region,
  and the trial ends in EXECUTION_FAILURE saying so."""
import os
import pathlib
import unittest

import rostest
import trial_runner

OUTPUT = "/tmp/grab_tamp_test_trial_replan"
MASTER_PORT = 11399
TRIAL_WALL_SECONDS = 900
FIXTURE = pathlib.Path(__file__).resolve().parent / "variants" / "k01_cup_out_of_reach.yaml"
NO_STAND = "IK failure: no standing pose reaches a grasp of "


class TrialReplan(unittest.TestCase):
    def test_a_cup_out_of_reach_is_replaced_by_another_and_the_trial_succeeds(self):
        record = trial_runner.run_trial(os.path.join(OUTPUT, "out_of_reach"), MASTER_PORT, TRIAL_WALL_SECONDS,
                                        "variant:=%s" % FIXTURE, "seed:=1")
        self.assertEqual(record["outcome"], "SUCCESS", record["reason"])
        self.assertEqual(len(record["replans"]), 1, record["replans"])
        replan = record["replans"][0]
        self.assertEqual(replan["after_step"], 1)
        self.assertTrue(replan["reason"].startswith(NO_STAND), replan["reason"])
        first_cup = replan["ground_without"][0]
        self.assertIn("(take-out %s C1 " % first_cup, replan["excluded"])
        self.assertIn(first_cup, [assignment["object"] for assignment in record["phi_star"]])
        self.assertNotIn(first_cup, [assignment["object"] for assignment in replan["phi_star"]])
        self.assertEqual(record["regions_inspected"][-1], "D2", "the other cup was found in the last drawer")
        self.assertEqual(replan["plan"][0].split()[:3], ["(take-out", replan["plan"][0].split()[1], "D2"])
        # Every step is numbered in the order the trial ran it: the failed take-out, then the new plan.
        self.assertEqual([step["step"] for step in record["steps"]], list(range(1, len(replan["plan"]) + 2)))
        self.assertFalse(record["steps"][0]["success"])
        self.assertTrue(all(step["success"] for step in record["steps"][1:]), record["steps"])
        self.assertEqual(len(record["goals_in_simulator"]), 4)
        for goal in record["goals_in_simulator"]:
            self.assertTrue(goal["holds"], goal)

    def test_with_no_replanning_budget_the_first_failure_ends_the_trial_naming_it(self):
        record = trial_runner.run_trial(os.path.join(OUTPUT, "no_budget"), MASTER_PORT, TRIAL_WALL_SECONDS,
                                        "variant:=%s" % FIXTURE, "seed:=1", "replan_budget:=0")
        self.assertEqual(record["outcome"], "EXECUTION_FAILURE", record["reason"])
        self.assertEqual(record["replans"], [])
        attempt, spent = record["reason"].split("; ")
        self.assertTrue(attempt.startswith("step 1 (take-out "), attempt)
        self.assertIn(": " + NO_STAND, attempt)
        self.assertEqual(spent, "the replanning budget is spent")

    def test_a_cup_out_of_reach_with_no_other_cup_anywhere_ends_the_trial_saying_so(self):
        record = trial_runner.run_trial(os.path.join(OUTPUT, "no_other"), MASTER_PORT, TRIAL_WALL_SECONDS,
                                        "variant:=k02_utensils_in_d2", "seed:=2")
        self.assertEqual(record["outcome"], "EXECUTION_FAILURE", record["reason"])
        self.assertEqual(len(record["replans"]), 1, record["replans"])
        unreachable = record["replans"][0]["ground_without"]
        attempt, regrounding = record["reason"].split("; ")
        self.assertIn(": " + NO_STAND + unreachable[0], attempt)
        # Every region was inspected for another cup; the only other one is beside it, in C1.
        self.assertEqual(sorted(record["regions_inspected"]), ["B1", "C1", "C2", "D1", "D2"])
        self.assertTrue(regrounding.startswith("no phi* does without %s: " % unreachable[0]), regrounding)
        self.assertIn("cannot be assigned together", regrounding)


if __name__ == "__main__":
    rostest.rosrun("grab_tamp", "test_trial_replan", TrialReplan)
