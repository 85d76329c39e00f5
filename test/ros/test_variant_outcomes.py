#!/usr/bin/python3
"""rostest: every infeasible variant on disk, run by trial.launch up to PLAN
(scripts/sweep_plan.py, each trial in its own master), is refused with the
outcome its file states and a reason naming what its file says it must."""
import json
import os
import pathlib
import subprocess
import sys
import unittest

import rostest

REPO = pathlib.Path(__file__).resolve().parents[2]
OUTPUT = pathlib.Path("/tmp/grab_tamp_test_variant_outcomes")


class InfeasibleVariants(unittest.TestCase):
    def test_each_is_refused_for_its_stated_cause(self):
        sweep = subprocess.run(
            [sys.executable, str(REPO / "scripts" / "sweep_plan.py"), "--feasibility", "infeasible", "--seeds", "0",
             "--jobs", "2", "--output", str(OUTPUT)],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=1500)
        print(sweep.stdout)
        self.assertEqual(sweep.returncode, 0, sweep.stdout)
        rows = [json.loads(line) for line in (OUTPUT / "sweep.jsonl").read_text().splitlines()]
        on_disk = sorted(path.stem for path in REPO.glob("scenes/*/variants/*.yaml") if "\ninfeasible:" in path.read_text())
        self.assertEqual(sorted(row["variant"] for row in rows), on_disk)
        wrongly_ended = [f"{row['variant']}: {row['outcome']}: {row['why']}" for row in rows if not row["counts"]]
        self.assertEqual(wrongly_ended, [], "\n".join(wrongly_ended))


if __name__ == "__main__":
    rostest.rosrun("grab_tamp", "test_variant_outcomes", InfeasibleVariants)
