#!/usr/bin/python3
"""rostest: a trial recorded by trial.launch, its bag's topics and message
counts, and its replay by replay.launch into rviz (config/rviz/grab_tamp.rviz)
under xvfb-run, where a screenshot must show the markers."""
import json
import os
import signal
import subprocess
import tempfile
import time
import unittest

import numpy
import rosbag
import rosgraph
import rosnode
import rospy
import rostest
from grab_tamp.msg import TrialResult

OUTPUT = "/tmp/grab_tamp_test_trial_record"
BAG = os.path.join(OUTPUT, "trial.bag")
IMAGE_RATE = 2.0  # trial_record.test records images at this rate
REPLAY_MASTER_PORT = 11399
BACKGROUND = (48, 48, 48)  # the config's background colour


def wait_for(condition, seconds, what):
    deadline = time.time() + seconds
    while not condition():
        if time.time() > deadline:
            raise AssertionError("timed out after %.0f s waiting for %s" % (seconds, what))
        time.sleep(0.5)


def read_ppm(path):
    """The pixels of a binary 8-bit PPM (P6), rows x columns x RGB."""
    with open(path, "rb") as f:
        data = f.read()
    fields = data.split(maxsplit=4)
    if fields[0] != b"P6" or fields[3] != b"255":
        raise AssertionError("%s is not an 8-bit binary PPM" % path)
    width, height = int(fields[1]), int(fields[2])
    return numpy.frombuffer(data[len(data) - 3 * width * height:], dtype=numpy.uint8).reshape(height, width, 3)


def view_of(pixels):
    """The 3D view of an rviz screenshot: the rows and columns mostly of its
    background colour (the panels show it only in a stray pixel)."""
    background = numpy.all(pixels == BACKGROUND, axis=2)
    rows = numpy.nonzero(background.sum(axis=1) > 0.3 * background.sum(axis=1).max())[0]
    columns = numpy.nonzero(background.sum(axis=0) > 0.3 * background.sum(axis=0).max())[0]
    if rows.size == 0 or background.sum() == 0:
        raise AssertionError("the screenshot shows no 3D view (no background pixels)")
    return pixels[rows.min():rows.max() + 1, columns.min():columns.max() + 1].astype(int)


def amber(view):
    """Pixels of the role instances with no object (lit amber spheres)."""
    r, g, b = view[..., 0], view[..., 1], view[..., 2]
    return int(numpy.count_nonzero((r > 150) & (g > 0.45 * r) & (g < 0.85 * r) & (b < 0.3 * r)))


def bluish(view):
    """Pixels of G_O's object boxes and G_F's relations."""
    r, g, b = view[..., 0], view[..., 1], view[..., 2]
    return int(numpy.count_nonzero((b > 110) & (b > r + 60) & (b > g + 15)))


class Replay:
    """replay.launch under xvfb-run on a master of its own, started paused."""

    def __init__(self, workdir):
        self.workdir = workdir
        self.env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % REPLAY_MASTER_PORT)
        self.master = rosgraph.Master("/test_trial_record", master_uri=self.env["ROS_MASTER_URI"])
        display_file = os.path.join(workdir, "display")
        command = ("echo $DISPLAY $XAUTHORITY > %s; exec roslaunch -p %d grab_tamp replay.launch bag:=%s rate:=4 start_paused:=true"
                   % (display_file, REPLAY_MASTER_PORT, BAG))
        self.log = open(os.path.join(workdir, "replay.log"), "w")
        self.process = subprocess.Popen(["xvfb-run", "-a", "-s", "-screen 0 1400x900x24", "bash", "-c", command],
                                        env=self.env, stdout=self.log, stderr=subprocess.STDOUT, start_new_session=True)
        wait_for(lambda: os.path.exists(display_file) and len(open(display_file).read().split()) == 2, 30,
                 "xvfb-run's display")
        display, authority = open(display_file).read().split()
        self.x_env = dict(os.environ, DISPLAY=display, XAUTHORITY=authority)

    def subscribed(self, node, topics):
        try:
            _, subscriptions, _ = self.master.getSystemState()
        except Exception:  # the master is not up yet
            return False
        subscribers = dict(subscriptions)
        return all(node in subscribers.get(topic, []) for topic in topics)

    def node_up(self, node):
        try:
            return self.master.lookupNode(node) is not None
        except Exception:
            return False

    def call(self, service, request):
        subprocess.run(["rosservice", "call", service, request], env=self.env, check=True, timeout=30,
                       stdout=subprocess.DEVNULL)

    def screenshot(self, name):
        path = os.path.join(self.workdir, name + ".ppm")
        subprocess.run(["import", "-window", "root", "-depth", "8", path], env=self.x_env, check=True, timeout=30)
        return read_ppm(path)

    def rviz_died(self):
        with open(self.log.name) as log:
            return any("[rviz-" in line and "process has died" in line for line in log)

    def stop(self):
        os.killpg(self.process.pid, signal.SIGINT)
        try:
            self.process.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(self.process.pid, signal.SIGKILL)
        self.log.close()


def start_replay(workdir, marker_topics, attempts=2):
    """A replay whose rviz subscribed to the markers. rviz 1.14 with OGRE 1.12 on
    Mesa's llvmpipe now and then aborts while it creates its GL context
    ("corrupted size vs. prev_size", before any display is loaded); that start is
    tried again, once, and said so."""
    for attempt in range(1, attempts + 1):
        replay = Replay(workdir)
        try:
            wait_for(lambda: replay.rviz_died() or
                     (replay.subscribed("/rviz", marker_topics) and replay.node_up("/trial_player")), 120,
                     "rviz to subscribe to the markers")
        except AssertionError:
            replay.stop()
            raise
        if not replay.rviz_died():
            return replay
        replay.stop()
        os.rename(replay.log.name, "%s.%d" % (replay.log.name, attempt))
        rospy.logwarn("rviz aborted at start-up (attempt %d of %d, log in %s)", attempt, attempts, workdir)
    raise AssertionError("rviz aborted at start-up %d times (logs in %s)" % (attempts, workdir))


class TrialRecord(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_trial_record")
        cls.result = rospy.wait_for_message("/coordinator/result", TrialResult, timeout=500)
        cls.record = json.loads(cls.result.result_json)
        rosnode.kill_nodes(["/trial_recorder"])  # rosbag closes the bag on shutdown
        wait_for(lambda: os.path.exists(BAG) and not os.path.exists(BAG + ".active"), 60, "the bag to be closed")
        with rosbag.Bag(BAG) as bag:
            info = bag.get_type_and_topic_info()
            cls.counts = {topic: t.message_count for topic, t in info.topics.items()}
            cls.types = {topic: t.msg_type for topic, t in info.topics.items()}
            cls.states = [m.state for _, m, _ in bag.read_messages(topics=["/coordinator/state"])]
            cls.clock = [m.clock.to_sec() for _, m, _ in bag.read_messages(topics=["/clock"])]

    def test_the_bag_holds_every_transition_and_the_outcome(self):
        self.assertEqual(self.result.outcome, "GROUNDING_FAILURE", self.result.reason)
        inspected = len(self.record["regions_inspected"])
        looks = len(self.record["views"])
        self.assertGreater(looks, 0, "one cup: the coordinator looks again for the second before it gives up")
        # PROPOSE_SPEC, OBSERVE, VERIFY_AND_GROUND, then per region INSPECT_NEXT_REGION
        # and per closer look REOBSERVE, each with its VERIFY_AND_GROUND.
        self.assertEqual(len(self.states), 3 + 2 * (inspected + looks), self.states)
        self.assertEqual(self.states[:3], ["PROPOSE_SPEC", "OBSERVE", "VERIFY_AND_GROUND"])
        self.assertEqual(self.states.count("REOBSERVE"), looks, self.states)
        self.assertEqual(self.counts.get("/coordinator/result"), 1)
        self.assertEqual(self.counts.get("/grounding/result"), 1 + inspected + looks)
        self.assertEqual(self.counts.get("/grounding/markers"), 1 + inspected + looks)
        self.assertGreaterEqual(self.counts.get("/observed_graph/graph", 0), 1 + inspected)
        self.assertEqual(self.types["/coordinator/state"], "grab_tamp/TrialState")
        self.assertEqual(self.types["/grounding/result"], "grab_tamp/GroundingResult")
        self.assertEqual(self.types["/sim_bridge/robot_markers"], "visualization_msgs/MarkerArray")

    def test_the_bag_holds_the_robot_tf_and_the_cameras(self):
        # The sim bridge publishes clock, joint states and tf together: every
        # 20 ms of sim time while it steps (opening a region steps it
        # unpublished), and every 50 ms of wall time while it is paused.
        steps = sum(1 for a, b in zip(self.clock, self.clock[1:]) if abs(b - a - 0.02) < 1e-6)
        stepped_seconds = 0.02 * steps
        self.assertGreater(stepped_seconds, 1.0, "the closer looks move the robot")
        self.assertLess(steps, len(self.clock), "the world paused while nothing moved")
        for topic in ("/tf", "/joint_states"):
            self.assertGreaterEqual(self.counts.get(topic, 0), 0.75 * self.counts["/clock"], topic)
        self.assertGreaterEqual(self.counts.get("/tf_static", 0), 1)
        self.assertEqual(self.counts.get("/sim_bridge/robot_markers"), 1)
        for view in ("front", "left", "right"):
            images = self.counts.get("/camera/%s/rgb/preview" % view, 0)
            # The sim bridge's previews, at IMAGE_RATE per second of sim time
            # it steps, and one for the recorder when it subscribed.
            self.assertGreaterEqual(images, 0.5 * IMAGE_RATE * stepped_seconds, view)
            self.assertLessEqual(images, 1.5 * IMAGE_RATE * stepped_seconds + 2, view)
        for topic in ("/camera/front/rgb/image_raw", "/camera/front/depth/image_raw", "/camera/front/camera_info"):
            self.assertNotIn(topic, self.counts)

    def test_the_replay_draws_the_markers_in_rviz(self):
        workdir = tempfile.mkdtemp(prefix="grab_tamp_replay_")
        marker_topics = ["/sim_bridge/robot_markers", "/observed_graph/markers", "/grounding/markers", "/coordinator/markers"]
        replay = start_replay(workdir, marker_topics)
        try:
            time.sleep(3)  # rviz draws at 15 Hz
            before = view_of(replay.screenshot("before_playing"))
            replay.call("/trial_player/pause_playback", "data: false")
            wait_for(lambda: not replay.node_up("/trial_player"), 120, "the bag to play to its end")
            time.sleep(3)
            after = view_of(replay.screenshot("after_playing"))
        finally:
            replay.stop()

        self.assertGreater(after.shape[0] * after.shape[1], 300 * 300, "the 3D view is too small: %s" % (after.shape,))
        # No role grounds in this trial: its role instances are amber spheres; the objects are blue boxes.
        roles, objects = amber(after), bluish(after)
        self.assertGreater(roles, 300, "no role instances drawn (screenshots in %s)" % workdir)
        self.assertGreater(objects, 300, "no objects drawn (screenshots in %s)" % workdir)
        # Before the bag played, rviz showed none of them.
        self.assertLess(amber(before), roles / 20, "amber pixels before playing (screenshots in %s)" % workdir)
        self.assertLess(bluish(before), objects / 20, "blue pixels before playing (screenshots in %s)" % workdir)


if __name__ == "__main__":
    rostest.rosrun("grab_tamp", "test_trial_record", TrialRecord)
