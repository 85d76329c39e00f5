#!/usr/bin/python3
"""Runs trials up to PLAN (or whole, --until execute) over variants and seeds,
each trial in its own ROS master, and prints one row per trial and a summary
per domain.

A feasible variant's trial counts when it ends PLANNED with a plan for every
goal of the spec; run whole, when it ends in SUCCESS with every goal true in
the simulator. An infeasible variant's counts when it ends in the outcome
its file states (`infeasible.expect.outcome`) with a reason that names every
one of `infeasible.expect.names`: refused, and for its stated cause.

  scripts/sweep_plan.py [--seeds 0-4] [--jobs 2] [--variants 'l0*'] [--domains kitchen,workshop]
                        [--output DIR] [--timeout 180] [--require-all] [--until plan|execute]

Needs the built workspace (scripts/build.sh). Each trial's trial.json and
ROS logs stay in OUTPUT/DOMAIN/VARIANT/seed-N/; sweep.jsonl holds the rows.
"""
import argparse
import concurrent.futures
import fnmatch
import json
import os
import pathlib
import random
import signal
import socket
import statistics
import subprocess
import sys
import time

import yaml

REPO = pathlib.Path(__file__).resolve().parent.parent
SETUP = REPO / ".ws" / "devel" / "setup.bash"
REFUSALS = ("GROUNDING_FAILURE", "PLANNING_FAILURE")
# The launches running now. Each runs in a session of its own, which a signal
# to the sweep does not reach: stopping the sweep stops them (stop_all_on_exit).
RUNNING = set()


def seeds_of(text):
    """'0-4' or '0,2,5' -> [0, 1, 2, 3, 4] or [0, 2, 5]."""
    seeds = []
    for part in text.split(","):
        low, _, high = part.partition("-")
        seeds.extend(range(int(low), int(high or low) + 1))
    return seeds


def variants(domains, pattern):
    """(domain, variant id, its YAML) for every variant file on disk that matches."""
    found = []
    for domain_dir in sorted((REPO / "scenes").iterdir()):
        if not (domain_dir / "domain.yaml").exists() or (domains and domain_dir.name not in domains):
            continue
        for path in sorted((domain_dir / "variants").glob("*.yaml")):
            if fnmatch.fnmatch(path.stem, pattern):
                found.append((domain_dir.name, path.stem, yaml.safe_load(path.read_text())))
    return found


def free_port():
    """A port below Linux's ephemeral range (32768 up), which the nodes'
    own connections draw from: a master there cannot lose its port to them.
    Drawn from the OS's entropy, not `random`'s state, which forked workers share."""
    while True:
        port = random.SystemRandom().randrange(12000, 32000)
        with socket.socket() as probe:
            try:
                probe.bind(("127.0.0.1", port))
                return port
            except OSError:
                continue


def launch_trial(domain, variant, seed, output, timeout, until="plan", launch_args=()):
    """Runs trial.launch until PLAN (or whole) in a master of its own, with further
    `launch_args` ("name:=value"); returns its record (or None) and wall seconds."""
    output.mkdir(parents=True, exist_ok=True)
    record_path = output / "trial.json"
    if record_path.exists():
        record_path.unlink()
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{port}", ROS_LOG_DIR=str(output / "log"),
               ROS_HOSTNAME="127.0.0.1", PATH="/usr/bin:/bin:" + os.environ.get("PATH", ""))
    command = ["bash", "-c", 'source "$0" && exec roslaunch -p "$1" grab_tamp trial.launch "${@:2}"', str(SETUP),
               str(port), f"domain:={domain}", f"variant:={variant}", f"seed:={seed}", f"until:={until}",
               "record:=false", f"output_dir:={output}", *launch_args]
    start = time.monotonic()
    with open(output / "launch.log", "w") as log:
        process = subprocess.Popen(command, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        RUNNING.add(process)
        try:
            process.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            stop(process)
        finally:
            RUNNING.discard(process)
    seconds = time.monotonic() - start
    try:
        return json.loads(record_path.read_text()), seconds
    except (OSError, ValueError):
        return None, seconds


def stop(process):
    """SIGINT to the whole launch (its master too), then SIGKILL if it lingers."""
    for sig, grace in ((signal.SIGINT, 15), (signal.SIGKILL, 5)):
        try:
            os.killpg(process.pid, sig)
            process.wait(timeout=grace)
            return
        except (ProcessLookupError, subprocess.TimeoutExpired):
            continue


def stop_all_on_exit():
    """On SIGTERM or SIGINT, every running launch's whole process group gets
    SIGINT, then SIGKILL, before the sweep exits: no node outlives it."""
    def stop_all(signum, _frame):
        for sig in (signal.SIGINT, signal.SIGKILL):
            for process in list(RUNNING):
                try:
                    os.killpg(process.pid, sig)
                except ProcessLookupError:
                    pass
            time.sleep(3)
        os._exit(128 + signum)
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, stop_all)


def judge(variant_file, record):
    """(counts, why): does this trial's end fit what the variant file states?"""
    if record is None:
        return False, "no trial.json (the launch died or timed out; see launch.log)"
    outcome, reason = record.get("outcome", ""), record.get("reason", "")
    if variant_file.get("feasible", True) and outcome == "SUCCESS":
        goals = record.get("goals_in_simulator", [])
        failing = [goal["goal"] for goal in goals if not goal["holds"]]
        if not goals or failing:
            return False, "SUCCESS, but in the simulator: " + ("; ".join(failing) or "no goals checked")
        return True, f"{len(record['plan'])} steps, {len(goals)} goals true in the simulator"
    if variant_file.get("feasible", True):
        if outcome != "PLANNED":
            return False, f"{outcome}: {reason}"
        if not record.get("plan") or not record.get("plan_goals"):
            return False, "PLANNED without a plan for the spec's goals"
        return True, f"{len(record['plan'])} steps for {len(record['plan_goals'])} goals"
    expect = variant_file.get("infeasible", {}).get("expect")
    if expect is None:
        return False, "the variant file states no infeasible.expect"
    if outcome != expect["outcome"]:
        return False, f"{outcome} instead of {expect['outcome']}: {reason}"
    missing = [name for name in expect["names"] if name not in reason]
    if missing:
        return False, f"the reason does not name {', '.join(missing)}: {reason}"
    return True, reason


def run_one(job):
    domain, variant, variant_file, seed, output, timeout, until = job
    record, seconds = launch_trial(domain, variant, seed, output / domain / variant / f"seed-{seed}", timeout, until)
    counts, why = judge(variant_file, record)
    return {"domain": domain, "variant": variant, "seed": seed, "feasible": variant_file.get("feasible", True),
            "outcome": record.get("outcome", "") if record else "NO_RECORD", "counts": counts, "why": why,
            "regions_inspected": len(record.get("regions_inspected", [])) if record else 0,
            "checks": record.get("checks", 0) if record else 0,
            "replans": len(record.get("replans", [])) if record else 0, "wall_seconds": round(seconds, 1)}


def print_row(row, done, total):
    mark = "ok " if row["counts"] else "NO "
    kind = "feasible  " if row["feasible"] else "infeasible"
    print(f"[{done:3d}/{total}] {mark} {row['domain']:12s} {row['variant']:28s} seed {row['seed']}  {kind} "
          f"{row['outcome']:17s} {row['wall_seconds']:6.1f} s  {row['replans']} replans  {row['why'][:160]}", flush=True)


def summarize(rows):
    print("\n| domain | feasible runs with a plan for every goal (or, run whole, every goal true) | infeasible runs refused for the stated cause | avg. replans | median wall s |")
    print("|---|---|---|---|---|")
    totals = {True: [0, 0], False: [0, 0]}
    for domain in sorted({row["domain"] for row in rows}):
        cells = []
        of_domain = [row for row in rows if row["domain"] == domain]
        for feasible in (True, False):
            subset = [row for row in of_domain if row["feasible"] == feasible]
            good = sum(row["counts"] for row in subset)
            totals[feasible][0] += good
            totals[feasible][1] += len(subset)
            cells.append(f"{good} of {len(subset)}")
        median = statistics.median(row["wall_seconds"] for row in of_domain)
        print(f"| {domain} | {cells[0]} | {cells[1]} | {average_replans(of_domain):.2f} | {median:.1f} |")
    print(f"| all | {totals[True][0]} of {totals[True][1]} | {totals[False][0]} of {totals[False][1]} | "
          f"{average_replans(rows):.2f} | {statistics.median(row['wall_seconds'] for row in rows):.1f} |")


def average_replans(rows):
    """Table II's "Avg. replans": plans made again after a failed step, per trial."""
    return statistics.mean(row.get("replans", 0) for row in rows)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seeds", default="0-4", help="e.g. 0-4 or 0,3")
    parser.add_argument("--jobs", type=int, default=2, help="trials at a time, each in its own master")
    parser.add_argument("--variants", default="*", help="a glob over variant ids")
    parser.add_argument("--domains", default="", help="comma-separated; default: every domain on disk")
    parser.add_argument("--feasibility", choices=("all", "feasible", "infeasible"), default="all")
    parser.add_argument("--output", default="/tmp/grab_tamp_sweep", help="trial folders and sweep.jsonl")
    parser.add_argument("--timeout", type=float, default=180.0, help="wall seconds one trial may take")
    parser.add_argument("--require-all", action="store_true", help="exit 1 unless every trial counts")
    parser.add_argument("--until", choices=("plan", "execute"), default="plan", help="execute: whole trials, judged by the evaluator")
    args = parser.parse_args()
    if not SETUP.exists():
        sys.exit(f"sweep_plan: {SETUP} is missing: build first (scripts/build.sh)")
    domains = {d for d in args.domains.split(",") if d}
    wanted = [v for v in variants(domains, args.variants)
              if args.feasibility == "all" or v[2].get("feasible", True) == (args.feasibility == "feasible")]
    output = pathlib.Path(args.output)
    jobs = [(domain, variant, data, seed, output, args.timeout, args.until) for domain, variant, data in wanted
            for seed in seeds_of(args.seeds)]
    if not jobs:
        sys.exit("sweep_plan: no variant matches")
    output.mkdir(parents=True, exist_ok=True)
    stop_all_on_exit()
    rows = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool, \
            open(output / "sweep.jsonl", "w") as lines:
        for finished in concurrent.futures.as_completed([pool.submit(run_one, job) for job in jobs]):
            row = finished.result()
            rows.append(row)
            lines.write(json.dumps(row) + "\n")
            print_row(row, len(rows), len(jobs))
    summarize(rows)
    return 0 if not args.require_all or all(row["counts"] for row in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
