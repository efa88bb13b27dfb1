#!/usr/bin/python3
"""rostest (two_managers_mission.test): the stack split over two nodelet managers, two processes,
as on a robot with a GPU companion computer (launch/wildos.launch vision_manager:=...). ExploRFM runs
in the second manager on the simulator's cameras; every other stage in the first. The test asserts:
  - the two managers are different processes (XML-RPC getPid), both alive at the end;
  - vision_maps is published by the second manager only and reaches the first over TCP (it is one
    of the first manager's subscriptions), while nav_graph / scored_nav_graph / local_goal stay
    published by the first;
  - the bytes vision_maps puts on the wire per second (measured, printed: what crosses the network);
  - the object search still succeeds (sim/outcome)."""
import os
import sys
import threading
import time
import unittest
import xmlrpc.client

import rospy
import rostest
from rospy.msg import AnyMsg
from std_msgs.msg import String


def pid_of(node):
    code, _, uri = rospy.get_master().lookupNode(node)
    if code != 1:
        return None
    code, _, pid = xmlrpc.client.ServerProxy(uri).getPid("/test_two_managers")
    return pid if code == 1 else None


def alive(pid):
    try:
        with open("/proc/%d/stat" % pid) as f:
            return f.read().split(") ")[1][0] != "Z"
    except OSError:
        return False


class TwoManagers(unittest.TestCase):
    def setUp(self):
        self.manager = rospy.get_param("~manager", "/wildos_manager")
        self.vision_manager = rospy.get_param("~vision_manager", "/wildos_vision")
        self.outcome = None
        self.bytes = 0
        self.messages = 0
        self.first = None
        self.last = None
        self.lock = threading.Lock()
        rospy.Subscriber("sim/outcome", String, self.on_outcome)
        rospy.Subscriber("vision_maps", AnyMsg, self.on_vision_maps)

    def on_outcome(self, m):
        self.outcome = m.data

    def on_vision_maps(self, m):
        with self.lock:
            now = time.monotonic()
            self.first = self.first or now
            self.last = now
            self.bytes += len(m._buff)
            self.messages += 1

    def wait(self, done, seconds):
        deadline = time.monotonic() + seconds
        while not rospy.is_shutdown() and not done() and time.monotonic() < deadline:
            time.sleep(0.1)
        return done()

    def state(self):
        code, _, (publishers, subscribers, _) = rospy.get_master().getSystemState()
        self.assertEqual(code, 1)
        return dict(publishers), dict(subscribers)

    def test_the_search_succeeds_with_the_vision_in_a_second_process(self):
        self.assertTrue(self.wait(lambda: self.messages >= 1, 120.0), "no vision maps from the second manager")
        pid, vision_pid = pid_of(self.manager), pid_of(self.vision_manager)
        self.assertIsNotNone(pid)
        self.assertIsNotNone(vision_pid)
        self.assertNotEqual(pid, vision_pid, "both managers are one process")

        publishers, subscribers = self.state()
        self.assertEqual(publishers.get("/vision_maps"), [self.vision_manager])
        self.assertIn(self.manager, subscribers.get("/vision_maps", []))
        for topic in ("/nav_graph", "/scored_nav_graph", "/local_goal"):
            self.assertEqual(publishers.get(topic), [self.manager], topic)

        self.assertTrue(self.wait(lambda: self.outcome is not None, 400.0), "the mission gave no outcome")
        self.assertEqual(self.outcome, "success")
        self.assertTrue(alive(pid) and alive(vision_pid), "a manager died")
        with self.lock:
            seconds = max(self.last - self.first, 1e-3)
            per_message = self.bytes / self.messages
            rospy.loginfo("[two_managers] vision_maps: %d messages, %.0f kB each, %.2f MB/s of wall time over %.0f s",
                          self.messages, per_message / 1e3, self.bytes / seconds / 1e6, seconds)
        # Whole maps cross: T_vis and F_vis (32FC1) and the mask (mono8) of three cameras at the
        # camera's size, 9 bytes a pixel.
        width, height = rospy.get_param("~camera_width"), rospy.get_param("~camera_height")
        self.assertGreaterEqual(per_message, 3 * width * height * 9)


if __name__ == "__main__":
    rospy.init_node("test_two_managers")
    rostest.rosrun("wildos", "two_managers", TwoManagers, sys.argv)
