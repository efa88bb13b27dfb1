#!/usr/bin/python3
"""rostest (reconfigure_planner.test): dynamic_reconfigure of the planner, the triangulation and the
scoring while they run. A scripted scored graph (a line of nodes, one frontier scored 0.5 in every bin)
is planned on at 5 Hz; alpha changed through dynamic_reconfigure.client.Client shows in the next
PlanningDecision as z = 1 - alpha ln(s + epsilon) of the chosen frontier; alpha -1 and epsilon < 0 are
refused (the decision, the server's published config and the rosparam keep the old value), and so are
a bad triangulation estimator and a tau_trav of 1; the first callback reset nothing the launch set."""
import math
import sys
import threading
import time
import unittest

import rospy
import rostest
from dynamic_reconfigure.client import Client
from geometry_msgs.msg import Point32, PoseStamped
from rosgraph_msgs.msg import Log
from wildos_msgs.msg import (FrontierNodeScores, NavGraph, NavGraphEdge, NavGraphNode, PlanningDecision,
                             ScoredNavGraph)

SCORE = 0.5
N_BINS = 16


def scored_graph(stamp):
    g = ScoredNavGraph()
    g.graph.header.frame_id = "map"
    g.graph.header.stamp = stamp
    for i in range(4):
        n = NavGraphNode(id=i, free_radius=2.0, explored_radius=3.0, is_frontier=(i == 3))
        n.position.x = 5.0 * i
        if n.is_frontier:
            n.frontier_points = [Point32(x=5.0 * i + 3.5, y=dy, z=0.0) for dy in (-1.0, 0.0, 1.0)]
        g.graph.nodes.append(n)
    g.graph.edges = [NavGraphEdge(source=i, target=i + 1, cost=5.0) for i in range(3)]
    g.scores = [FrontierNodeScores(node_id=3, scores=[SCORE] * N_BINS, distance=15.0)]
    g.n_bins = N_BINS
    return g


class ReconfigureWhileRunning(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_reconfigure_planner")
        cls.lock = threading.Lock()
        cls.decisions = []
        cls.errors = []
        cls.infos = []
        cls.published = {}  # server name -> the last config on its parameter_updates
        rospy.Subscriber("planning_decision", PlanningDecision, cls.on_decision, queue_size=50)
        rospy.Subscriber("/rosout", Log, cls.on_log, queue_size=200)
        cls.graph_pub = rospy.Publisher("scored_nav_graph", ScoredNavGraph, queue_size=1)
        cls.goal_pub = rospy.Publisher("prior_goal", PoseStamped, queue_size=1, latch=True)
        goal = PoseStamped()
        goal.header.frame_id = "map"
        goal.pose.position.x = 60.0
        goal.pose.orientation.w = 1.0
        cls.goal_pub.publish(goal)
        cls.clients = {name: Client("/" + name, timeout=60.0, config_callback=cls.keeper(name))
                       for name in ("planner", "planner_bare", "triangulation", "scoring")}
        cls.stop = False
        cls.feeder = threading.Thread(target=cls.feed, daemon=True)
        cls.feeder.start()

    @classmethod
    def tearDownClass(cls):
        cls.stop = True

    @classmethod
    def keeper(cls, name):
        def keep(config):
            with cls.lock:
                cls.published[name] = config
        return keep

    @classmethod
    def feed(cls):
        rate = rospy.Rate(5.0)
        while not cls.stop and not rospy.is_shutdown():
            cls.graph_pub.publish(scored_graph(rospy.Time.now()))
            rate.sleep()

    @classmethod
    def on_decision(cls, msg):
        with cls.lock:
            cls.decisions.append((time.time(), msg))

    @classmethod
    def on_log(cls, msg):
        with cls.lock:
            if msg.level >= Log.ERROR:
                cls.errors.append(msg.msg)
            elif msg.level == Log.INFO:
                cls.infos.append(msg.msg)

    def next_decision(self, after, timeout=20.0):
        """The first decision with a chosen frontier received after wall time `after`."""
        end = time.time() + timeout
        while time.time() < end and not rospy.is_shutdown():
            with self.lock:
                for t, d in self.decisions:
                    if t > after and d.has_chosen:
                        return d
            time.sleep(0.05)
        self.fail("no planning decision with a chosen frontier within %.0f s" % timeout)

    def lines(self, kind, text):
        with self.lock:
            return [line for line in (self.errors if kind == "error" else self.infos) if text in line]

    def wait_line(self, kind, text, timeout=10.0):
        end = time.time() + timeout
        while time.time() < end and not self.lines(kind, text):
            time.sleep(0.05)
        return self.lines(kind, text)

    def published_value(self, server, name, timeout=5.0):
        end = time.time() + timeout
        while time.time() < end:
            with self.lock:
                config = self.published.get(server)
            if config is not None:
                return config[name]
            time.sleep(0.05)
        return None

    def assert_z(self, decision, alpha, epsilon=0.001):
        self.assertAlmostEqual(decision.chosen.score, SCORE, places=6)
        self.assertAlmostEqual(decision.chosen.z, 1.0 - alpha * math.log(decision.chosen.score + epsilon), places=6)

    def test_1_the_launch_values_survive_the_servers_first_callback(self):
        config = self.clients["planner"].get_configuration(timeout=10.0)
        self.assertEqual(config["alpha"], 20.0)
        self.assertTrue(config["commitment"])  # scored_graph.yaml's (the core's default is off)
        self.assertEqual(rospy.get_param("/planner/alpha"), 20.0)
        self.assert_z(self.next_decision(time.time()), 20.0)
        self.assertEqual(self.lines("info", "reconfigured"), [])
        # Launched without parameters: the values it plans with, not Planner.cfg's defaults.
        bare = self.clients["planner_bare"].get_configuration(timeout=10.0)
        self.assertFalse(bare["commitment"])
        self.assertFalse(rospy.get_param("/planner_bare/commitment"))

    def test_2_alpha_changed_live_shows_in_the_next_decision(self):
        result = self.clients["planner"].update_configuration({"alpha": 10.0})
        self.assertEqual(result["alpha"], 10.0)
        changed = time.time()
        # A decision already under way may still use the old alpha: the one after it does not.
        self.next_decision(changed)
        self.assert_z(self.next_decision(time.time()), 10.0)
        line = self.wait_line("info", "reconfigured: alpha 20 -> 10")
        self.assertEqual(len(line), 1, self.infos)
        self.assertEqual(rospy.get_param("/planner/alpha"), 10.0)

    def test_3_a_bad_alpha_or_epsilon_is_refused_and_the_old_value_stays(self):
        for change, reason in (({"alpha": -1.0}, "alpha must be > 0"), ({"epsilon": -0.1}, "epsilon must be >= 0")):
            result = self.clients["planner"].update_configuration(change)
            self.assertEqual(result["alpha"], 10.0)
            self.assertEqual(result["epsilon"], 0.001)
            refused = self.wait_line("error", reason)
            self.assertEqual(len(refused), 1, self.errors)
            self.assertIn("reconfigure refused", refused[0])
            self.assertEqual(self.published_value("planner", "alpha"), 10.0)
            self.assertEqual(self.published_value("planner", "epsilon"), 0.001)
            self.assertEqual(rospy.get_param("/planner/alpha"), 10.0)
            self.assertEqual(rospy.get_param("/planner/epsilon"), 0.001)
            self.next_decision(time.time())
            self.assert_z(self.next_decision(time.time()), 10.0)

    def test_4_the_triangulation_takes_a_good_change_and_refuses_a_bad_one(self):
        client = self.clients["triangulation"]
        self.assertEqual(client.get_configuration(timeout=10.0)["estimator"], "robust")
        result = client.update_configuration({"estimator": "paper", "min_inlier_views": 4})
        self.assertEqual(result["estimator"], "paper")
        self.assertEqual(result["min_inlier_views"], 4)
        self.assertTrue(self.wait_line("info", "reconfigured: estimator 'robust' -> 'paper', min_inlier_views 3 -> 4"))
        result = client.update_configuration({"estimator": "median"})
        self.assertEqual(result["estimator"], "paper")
        self.assertTrue(self.wait_line("error", "median"))
        result = client.update_configuration({"confirm_min_range": 9.0})  # beyond confirm_range 8
        self.assertEqual(result["confirm_min_range"], 2.0)
        self.assertTrue(self.wait_line("error", "confirm_min_range < confirm_range"))
        self.assertEqual(self.published_value("triangulation", "estimator"), "paper")

    def test_5_the_scoring_refuses_tau_trav_1(self):
        client = self.clients["scoring"]
        result = client.update_configuration({"tau_trav": 1.0})
        self.assertEqual(result["tau_trav"], 0.9)  # as the launch gave it, not the float the scorer holds
        self.assertTrue(self.wait_line("error", "tau_trav must be in [0, 1)"))
        result = client.update_configuration({"d_score_max": 12.0})
        self.assertEqual(result["d_score_max"], 12.0)
        self.assertTrue(self.wait_line("info", "reconfigured: d_score_max 9 -> 12"))


if __name__ == "__main__":
    rostest.rosrun("wildos", "reconfigure_planner", ReconfigureWhileRunning, sys.argv)
