"""Whole trials for the rostests: trial.launch on a master of its own, its record."""
import json
import os
import signal
import subprocess


def run_trial(output, master_port, wall_seconds, *launch_args):
    """Runs trial.launch with `launch_args` ("name:=value"), writing into
    `output`; returns its trial.json. Fails when it does not end in time."""
    os.makedirs(output, exist_ok=True)
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % master_port)
    command = ["roslaunch", "-p", str(master_port), "grab_tamp", "trial.launch", "record:=false", "output_dir:=" + output]
    command += list(launch_args)
    with open(os.path.join(output, "trial.log"), "w") as log:
        process = subprocess.Popen(command, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        try:
            process.wait(timeout=wall_seconds)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            raise AssertionError("the trial did not end within %d s (see %s/trial.log)" % (wall_seconds, output))
    with open(os.path.join(output, "trial.json")) as record:
        return json.load(record)
