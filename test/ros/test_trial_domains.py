#!/usr/bin/python3
"""rostest: the Living Room and the Workshop executed, in whole trials of the
real nodes (trial.launch, each on a master of its own), to every goal the
evaluator checks in the simulator.

- Living Room l06 (seed 2): cups and plates carried from the sideboard to the
  table by each seat, the remote, found on a side table, to the coffee table
  between the seats.
- Workshop w08 (seed 1): a screw taken from a drawer, let go over the
  workpiece's hole, fastened with the screwdriver whose tip fits it, and the
  driver put back on the bench."""
import os
import unittest

import rostest
import trial_runner

OUTPUT = "/tmp/grab_tamp_test_trial_domains"
MASTER_PORT = 11401
TRIAL_WALL_SECONDS = 400


class TrialDomains(unittest.TestCase):
    def run_to_every_goal(self, domain, variant, seed, goals):
        record = trial_runner.run_trial(os.path.join(OUTPUT, variant), MASTER_PORT, TRIAL_WALL_SECONDS,
                                        "domain:=" + domain, "variant:=" + variant, "seed:=%d" % seed)
        self.assertEqual(record["outcome"], "SUCCESS", record["reason"])
        self.assertTrue(all(step["success"] for step in record["steps"]), record["steps"])
        self.assertEqual(len(record["steps"]), len(record["plan"]))
        self.assertEqual(len(record["goals_in_simulator"]), goals)
        for goal in record["goals_in_simulator"]:
            self.assertTrue(goal["holds"], goal)
        return record

    def test_a_living_room_trial_sets_each_persons_table_and_the_remote_between_them(self):
        record = self.run_to_every_goal("living_room", "l06_remote_on_side_table", 2, 5)
        self.assertIn("place-on-support", " ".join(record["plan"]))

    def test_a_workshop_trial_fastens_the_screw_in_the_hole_and_returns_the_driver(self):
        record = self.run_to_every_goal("workshop", "w08_spread", 1, 2)
        actions = [step.split()[0].lstrip("(") for step in record["plan"]]
        self.assertLess(actions.index("insert-screw"), actions.index("fasten"))
        self.assertLess(actions.index("fasten"), actions.index("return-tool"))

    def test_a_driver_seen_end_on_is_looked_at_in_the_hand_and_fastens_the_screw(self):
        record = self.run_to_every_goal("workshop", "w03_flat_distractor", 1, 2)
        in_hand = [look for look in record["looks_before_grasps"] if "in the hand: seen" in look]
        self.assertEqual(len(in_hand), 1, record["looks_before_grasps"])
        self.assertIn("thin end told", in_hand[0])


if __name__ == "__main__":
    rostest.rosrun("grab_tamp", "test_trial_domains", TrialDomains)
