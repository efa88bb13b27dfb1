#!/usr/bin/python3
"""Records a mission's map memory and per-step compute against the distance driven.

One CSV row per ~sample_distance metres: the navigation graph's bytes
(/navgraph/memory_bytes, NavGraph::memoryBytes()), the OcTree's bytes
(/planner/stats, OcTree::memoryUsage(), when the planner is octomap_frontier),
and the mean update times since the previous row. Rows are flushed as they are
written, so the file is whole when the mission is shut down.
"""
import math
import threading

import rospy
from nav_msgs.msg import Odometry
from std_msgs.msg import Float64, Float64MultiArray, UInt64
from wildos_msgs.msg import PlannerStatus

COLUMNS = ["driven_m", "sim_time_s", "graph_bytes", "octree_bytes", "navgraph_update_ms",
           "planner_ms", "octomap_insert_ms", "octomap_frontier_ms", "octomap_plan_ms"]


class Recorder:
    def __init__(self):
        self.lock = threading.Lock()
        self.out = open(rospy.get_param("~out_file"), "w")
        self.out.write(",".join(COLUMNS) + "\n")
        self.out.flush()
        self.step = rospy.get_param("~sample_distance", 1.0)
        self.driven = 0.0
        self.next_row = 0.0
        self.last = None
        self.graph_bytes = 0
        self.octree_bytes = 0
        self.sums = {}
        rospy.Subscriber("odom", Odometry, self.on_odom, queue_size=100)
        rospy.Subscriber("navgraph/memory_bytes", UInt64, self.on_graph_bytes, queue_size=10)
        rospy.Subscriber("navgraph/update_time", Float64, self.on_value("navgraph_update_ms"), queue_size=100)
        rospy.Subscriber("planner_status", PlannerStatus, self.on_status, queue_size=100)
        rospy.Subscriber("planner/stats", Float64MultiArray, self.on_stats, queue_size=100)

    def add(self, key, value):
        s = self.sums.setdefault(key, [0.0, 0])
        s[0] += value
        s[1] += 1

    def on_value(self, key):
        def cb(msg):
            with self.lock:
                self.add(key, msg.data)
        return cb

    def on_graph_bytes(self, msg):
        with self.lock:
            self.graph_bytes = msg.data

    def on_status(self, msg):
        with self.lock:
            self.add("planner_ms", msg.planning_time_ms)

    def on_stats(self, msg):
        # memory_bytes, insert_ms, frontier_ms, plan_ms, leaves, frontier_voxels, clusters, scans, status
        with self.lock:
            self.octree_bytes = int(msg.data[0])
            self.add("octomap_insert_ms", msg.data[1])
            self.add("octomap_frontier_ms", msg.data[2])
            self.add("octomap_plan_ms", msg.data[3])

    def on_odom(self, msg):
        p = msg.pose.pose.position
        with self.lock:
            if self.last is not None:
                self.driven += math.hypot(p.x - self.last[0], p.y - self.last[1])
            self.last = (p.x, p.y)
            if self.driven < self.next_row:
                return
            self.next_row = self.driven + self.step
            mean = {k: (s[0] / s[1] if s[1] else float("nan")) for k, s in self.sums.items()}
            self.sums = {}
            row = [self.driven, msg.header.stamp.to_sec(), self.graph_bytes, self.octree_bytes]
            row += [mean.get(k, float("nan")) for k in COLUMNS[4:]]
            self.out.write(",".join(f"{v:.4f}" if isinstance(v, float) else str(v) for v in row) + "\n")
            self.out.flush()


if __name__ == "__main__":
    rospy.init_node("mission_recorder")
    Recorder()
    rospy.spin()
