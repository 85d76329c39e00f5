#!/usr/bin/python3
"""rostest: the feasible Kitchen trial (k01, seed 0) run twice, each by
trial.launch on a master of its own. Each ends in SUCCESS with every goal
true in the simulator, and the two records are the same but for wall-clock
times: the world steps only while the robot moves (lockstep), so neither
perception, nor the plan, nor any motion depends on how fast the nodes ran."""
import json
import os
import unittest

import rostest
import trial_runner

OUTPUT = "/tmp/grab_tamp_test_trial_repeat"
MASTER_PORT = 11398
TRIAL_WALL_SECONDS = 1200
# Fields of a record that measure the wall clock, not what the trial did.
WALL_CLOCK_FIELDS = {"wall_seconds", "stage_seconds", "motion_wall_seconds", "wall", "wall_simulator_moving",
                     "wall_choosing_motions", "seconds"}


def run_trial(name):
    """One whole trial on its own master; its record."""
    return trial_runner.run_trial(os.path.join(OUTPUT, name), MASTER_PORT, TRIAL_WALL_SECONDS,
                                  "variant:=k01_counter_and_d1", "seed:=0")


def differences(a, b, path=""):
    """Where two records differ, wall-clock fields aside."""
    if isinstance(a, dict) and isinstance(b, dict):
        found = []
        for key in sorted(set(a) | set(b)):
            if key in WALL_CLOCK_FIELDS:
                continue
            if key not in a or key not in b:
                found.append("%s.%s: in one record only" % (path, key))
            else:
                found += differences(a[key], b[key], "%s.%s" % (path, key))
        return found
    if isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
        return [d for i, (x, y) in enumerate(zip(a, b)) for d in differences(x, y, "%s[%d]" % (path, i))]
    return [] if a == b else ["%s: %s vs %s" % (path, json.dumps(a)[:200], json.dumps(b)[:200])]


class TrialRepeat(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.first = run_trial("first")
        cls.second = run_trial("second")

    def test_each_run_serves_coffee_and_soup_for_two(self):
        for record in (self.first, self.second):
            self.assertEqual(record["outcome"], "SUCCESS", record["reason"])
            self.assertEqual(len(record["plan"]), 14, record["plan"])
            self.assertGreaterEqual(len(record["phi_star"]), 9)
            self.assertIn("D1", record["regions_inspected"], "the utensils are in D1")
            # Regions opened only to look into are closed again before planning; D1, holding the utensils, is not.
            self.assertTrue(record["regions_closed"], "k01 has empty cabinets, inspected before D1")
            for region in record["observed_graph"]["regions"]:
                closed = region["id"] in record["regions_closed"]
                self.assertEqual(region["open"], not closed and region["inspected"], region)
            # E2E: the simulator's evaluator finds every goal true.
            self.assertEqual(len(record["goals_in_simulator"]), 4, record["goals_in_simulator"])
            for goal in record["goals_in_simulator"]:
                self.assertTrue(goal["holds"], goal)
            for stage in ("PROPOSE_SPEC", "OBSERVE", "VERIFY_AND_GROUND", "PLAN", "EXECUTE"):
                self.assertIn(stage, record["stage_seconds"])
            self.assertEqual([step["step"] for step in record["steps"]], list(range(1, 15)))
            for step in record["steps"]:
                self.assertTrue(step["success"], step)
                self.assertGreater(step["sim_seconds"], 0, step)
            self.assertIsInstance(record["recoveries"], list)

    def test_the_two_runs_did_the_same(self):
        self.assertEqual(differences(self.first, self.second), [])


if __name__ == "__main__":
    rostest.rosrun("grab_tamp", "test_trial_repeat", TrialRepeat)
