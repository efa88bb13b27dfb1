#!/usr/bin/python3
"""Records a long mission against the distance driven, one CSV row per ~sample_distance metres:
the nodelet manager's resident memory (VmRSS of /proc/PID/status, the PID from the manager's own
XML-RPC getPid), the navigation graph's bytes (~memory_bytes: NavGraph::memoryBytes()) and its
working buffers (~working_bytes: NavGraph::workingBytes()), and per stage the messages handled
since the last row with their mean wall and CPU time (every stage's ~compute_time,
wildos_msgs/ComputeTime). Rows are flushed as written: the file is whole when the mission stops.
`./wildos soak` draws and sums it (soak_report.py).
"""
import math
import os
import threading
import time
import xmlrpc.client

import rospy
from nav_msgs.msg import Odometry
from std_msgs.msg import UInt64
from wildos_msgs.msg import ComputeTime

from soak_report import STAGES, columns  # the file format, beside its reader


def rss_kb(pid):
    """VmRSS of a process in kB, None when it is gone (or not Linux)."""
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
    except OSError:
        return None
    return None


class StageSums:
    def __init__(self):
        self.msgs = 0
        self.wall = 0.0
        self.cpu = 0.0

    def cells(self):
        if self.msgs == 0:
            return [0, float("nan"), float("nan")]
        return [self.msgs, self.wall / self.msgs, self.cpu / self.msgs]


class SoakRecorder:
    def __init__(self):
        self.lock = threading.Lock()
        self.manager = rospy.get_param("~manager", "wildos_manager")
        self.step = float(rospy.get_param("~sample_distance", 10.0))
        path = rospy.get_param("~out_file")
        self.out = open(path, "w")
        self.out.write(",".join(columns()) + "\n")
        self.out.flush()
        self.wall0 = time.monotonic()
        self.pid = None
        self.driven = 0.0
        self.next_row = 0.0
        self.last = None
        self.graph_bytes = 0
        self.working_bytes = 0
        self.sums = {s: StageSums() for s in STAGES}
        rospy.Subscriber("odom", Odometry, self.on_odom, queue_size=100)
        rospy.Subscriber("navgraph/memory_bytes", UInt64, self.on_bytes("graph_bytes"), queue_size=10)
        rospy.Subscriber("navgraph/working_bytes", UInt64, self.on_bytes("working_bytes"), queue_size=10)
        for s in STAGES:
            rospy.Subscriber(f"{s}/compute_time", ComputeTime, self.on_compute, queue_size=200)

    def on_bytes(self, attr):
        def cb(msg):
            with self.lock:
                setattr(self, attr, msg.data)
        return cb

    def on_compute(self, msg):
        with self.lock:
            s = self.sums.get(msg.stage)
            if s is None or not (math.isfinite(msg.wall_ms) and math.isfinite(msg.cpu_ms)):
                rospy.logwarn_throttle(10.0, f"compute_time of unknown stage '{msg.stage}' or not finite; ignored")
                return
            s.msgs += 1
            s.wall += msg.wall_ms
            s.cpu += msg.cpu_ms

    def manager_rss(self):
        """The manager's RSS; its PID is looked up again when it changed (a respawn)."""
        rss = rss_kb(self.pid) if self.pid else None
        if rss is not None:
            return rss
        try:
            code, _, uri = rospy.get_master().lookupNode("/" + self.manager.lstrip("/"))
            if code == 1:
                code, _, pid = xmlrpc.client.ServerProxy(uri).getPid(rospy.get_name())
            self.pid = pid if code == 1 else None
        except Exception as e:  # not up yet, or gone: try again at the next row
            rospy.logwarn_throttle(30.0, f"no PID of the nodelet manager '{self.manager}' yet ({e})")
            self.pid = None
        return rss_kb(self.pid) if self.pid else None

    def on_odom(self, msg):
        p = msg.pose.pose.position
        with self.lock:
            if self.last is not None:
                self.driven += math.hypot(p.x - self.last[0], p.y - self.last[1])
            self.last = (p.x, p.y)
            if self.driven < self.next_row:
                return
            self.next_row = self.driven + self.step
            rss = self.manager_rss()
            row = [self.driven, msg.header.stamp.to_sec(), time.monotonic() - self.wall0,
                   rss if rss is not None else -1, self.graph_bytes, self.working_bytes]
            for s in STAGES:
                row += self.sums[s].cells()
                self.sums[s] = StageSums()
            self.out.write(",".join(f"{v:.4f}" if isinstance(v, float) else str(v) for v in row) + "\n")
            self.out.flush()
            os.fsync(self.out.fileno())


if __name__ == "__main__":
    rospy.init_node("soak_recorder")
    SoakRecorder()
    rospy.spin()
