#!/usr/bin/python3
"""rostest: the closer look. In Living Room l06 (seed 0) one cup stands
behind another and only one scene camera sees it, from the side: its rim is
not seen, OPEN_CAVITY is unknown, and two drink cups cannot be grounded.
With reobserve the coordinator looks at that cup with the head camera, the
check becomes satisfied and the trial reaches its plan; without, it stays
unknown and the grounding fails. Each trial runs in a master of its own."""
import math
import pathlib
import sys
import tempfile
import unittest

import rostest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts"))
from sweep_plan import launch_trial  # noqa: E402

VARIANT = ("living_room", "l06_remote_on_side_table", 0)


def trial(reobserve):
    output = pathlib.Path(tempfile.mkdtemp(prefix=f"reobserve-{reobserve}-"))
    record, _ = launch_trial(*VARIANT, output, timeout=240, launch_args=[f"reobserve:={str(reobserve).lower()}"])
    if record is None:
        raise AssertionError(f"no trial record; see {output}/launch.log")
    return record


class Reobserve(unittest.TestCase):
    def test_the_head_camera_resolves_the_unknown_cavity(self):
        record = trial(True)
        self.assertEqual(record["outcome"], "PLANNED", record["reason"])
        views = record["views"]
        self.assertGreaterEqual(len(views), 1)
        look = views[0]
        self.assertEqual(look["kind"], "object")
        self.assertTrue(look["success"], look.get("reason"))
        self.assertIn("OPEN_CAVITY unknown", look["why"])
        self.assertIn({"predicate": "OPEN_CAVITY", "result": "satisfied"}, look["checks_after"])
        # The view was chosen from G_O: aimed at the looked-at cup as the graph has it.
        cup = next(o for o in record["observed_graph"]["objects"] if o["id"] == look["subject"])
        self.assertIn("head_camera", cup["views"])
        self.assertLess(math.dist(cup["position"][:2], look["target"][:2]), 0.05)

    def test_without_reobserve_the_cavity_stays_unknown(self):
        record = trial(False)
        self.assertEqual(record["outcome"], "GROUNDING_FAILURE")
        self.assertIn("drink_cup", record["reason"])
        self.assertEqual(record["views"], [])
        self.assertFalse(record["reobserve"])


if __name__ == "__main__":
    rostest.rosrun("grab_tamp", "test_reobserve", Reobserve)
