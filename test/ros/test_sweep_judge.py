#!/usr/bin/python3
"""rostest: how scripts/sweep_plan.py judges a trial's record against its
variant file, on hand-made records."""
import pathlib
import sys
import unittest

import rostest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts"))
from sweep_plan import judge, seeds_of  # noqa: E402

FEASIBLE = {"feasible": True}
ONE_CUP = {"feasible": False, "infeasible": {"kind": "absent", "reason": "one cup",
                                             "expect": {"outcome": "GROUNDING_FAILURE", "names": ["coffee_cup"]}}}
PLANNED = {"outcome": "PLANNED", "reason": "", "plan": ["(pick cup_1 home)"], "plan_goals": ["(served cup_1 person_1)"]}


class SweepJudge(unittest.TestCase):
    def test_a_feasible_variant_counts_when_planned_for_its_goals(self):
        self.assertTrue(judge(FEASIBLE, PLANNED)[0])
        self.assertFalse(judge(FEASIBLE, dict(PLANNED, plan=[]))[0])
        counts, why = judge(FEASIBLE, {"outcome": "GROUNDING_FAILURE", "reason": "role 'cup': none"})
        self.assertFalse(counts)
        self.assertIn("role 'cup'", why)

    def test_a_whole_trial_counts_when_the_simulator_finds_every_goal_true(self):
        held = {"goal": "cup_1 near seat_left", "holds": True}
        dropped = {"goal": "remote reachable from both seats: remote_1 is on the floor", "holds": False}
        success = dict(PLANNED, outcome="SUCCESS", goals_in_simulator=[held])
        self.assertTrue(judge(FEASIBLE, success)[0])
        counts, why = judge(FEASIBLE, dict(success, goals_in_simulator=[held, dropped]))
        self.assertFalse(counts)
        self.assertIn("on the floor", why)
        self.assertFalse(judge(FEASIBLE, dict(success, goals_in_simulator=[]))[0])
        counts, why = judge(FEASIBLE, dict(PLANNED, outcome="EXECUTION_FAILURE", reason="step 3 (navigate): IK failure"))
        self.assertFalse(counts)
        self.assertIn("step 3", why)

    def test_an_infeasible_variant_counts_only_for_its_stated_cause(self):
        refused = {"outcome": "GROUNDING_FAILURE", "reason": "role instances coffee_cup#1, coffee_cup#2 ..."}
        self.assertTrue(judge(ONE_CUP, refused)[0])
        counts, why = judge(ONE_CUP, dict(refused, reason="role 'remote': none"))
        self.assertFalse(counts)
        self.assertIn("does not name coffee_cup", why)
        self.assertFalse(judge(ONE_CUP, dict(refused, outcome="PLANNING_FAILURE"))[0])
        self.assertFalse(judge(ONE_CUP, PLANNED)[0])

    def test_no_record_or_no_expectation_never_counts(self):
        self.assertFalse(judge(FEASIBLE, None)[0])
        self.assertFalse(judge({"feasible": False, "infeasible": {"kind": "absent", "reason": "x"}},
                               {"outcome": "GROUNDING_FAILURE", "reason": "x"})[0])

    def test_seed_ranges(self):
        self.assertEqual(seeds_of("0-4"), [0, 1, 2, 3, 4])
        self.assertEqual(seeds_of("0,3,5-6"), [0, 3, 5, 6])


if __name__ == "__main__":
    rostest.rosrun("grab_tamp", "test_sweep_judge", SweepJudge)
