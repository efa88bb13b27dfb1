#!/usr/bin/python3
"""Drives a simulated mission through the FindObject action (mission.launch via_action:=true,
./wildos mission --via-action): the simulator's goal object (sim/goal_object) and g0 (prior_goal,
both latched) become one goal on find_object, as a robot integrator's client would send it. Logs
the feedback every ~log_period seconds and the result; with ~out_dir, writes the result to
find_object.json there (or the last feedback, when the mission ends first). The simulator still
judges the mission (results.json): mission.launch sends a reach distance (1 m from the object's
centre) the robot cannot come within, so that the action never stops the robot short of the
simulator's success (d_reach from the object's surface)."""
import json
import os

import actionlib
import rospy
from geometry_msgs.msg import PoseStamped
from std_msgs.msg import String
from wildos_msgs.msg import FindObjectAction, FindObjectFeedback, FindObjectGoal, FindObjectResult

PHASES = {FindObjectFeedback.EXPLORING: "exploring", FindObjectFeedback.APPROACHING_ESTIMATE: "approaching estimate",
          FindObjectFeedback.APPROACHING_LIDAR_FIX: "approaching LiDAR fix",
          FindObjectFeedback.SEARCHING_AROUND_G0: "searching around g0"}
OUTCOMES = {FindObjectResult.REACHED: "reached", FindObjectResult.NOT_FOUND: "not_found",
            FindObjectResult.TIME_LIMIT: "time_limit", FindObjectResult.STUCK: "stuck",
            FindObjectResult.PREEMPTED: "preempted", FindObjectResult.ABORTED: "aborted"}


def main():
    rospy.init_node("find_object_mission")
    out_dir = rospy.get_param("~out_dir", "")
    log_period = rospy.get_param("~log_period", 10.0)
    goal = FindObjectGoal(reach_distance=rospy.get_param("~reach_distance", 0.0),
                          time_limit=rospy.get_param("~time_limit", 0.0))
    goal.query = rospy.wait_for_message("sim/goal_object", String).data
    goal.prior_goal = rospy.wait_for_message("prior_goal", PoseStamped)
    client = actionlib.SimpleActionClient("find_object", FindObjectAction)
    client.wait_for_server()
    rospy.loginfo("find_object_mission: goal '%s', g0 (%.1f, %.1f) in '%s'", goal.query,
                  goal.prior_goal.pose.position.x, goal.prior_goal.pose.position.y, goal.prior_goal.header.frame_id)

    def feedback(f):
        rospy.loginfo_throttle(log_period, "find_object_mission: %s (planner: %s), %.0f m driven in %.0f s%s" % (
            PHASES.get(f.phase, str(f.phase)), f.planner_status, f.distance_travelled, f.elapsed,
            ", estimate (%.1f, %.1f) +- %.1f m" % (f.estimate.pose.position.x, f.estimate.pose.position.y,
                                                   f.estimate_spread) if f.has_estimate else ""))

    last = {}

    def write(record):
        if not out_dir:
            return
        tmp = os.path.join(out_dir, "find_object.json.tmp")
        with open(tmp, "w") as f:
            json.dump(record, f, indent=1)
        os.replace(tmp, os.path.join(out_dir, "find_object.json"))

    def remember(f):
        last.update(phase=PHASES.get(f.phase, str(f.phase)), distance_m=f.distance_travelled, elapsed_s=f.elapsed,
                    estimate=[f.estimate.pose.position.x, f.estimate.pose.position.y] if f.has_estimate else None)
        feedback(f)

    # The simulator ends the mission (and the launch) when it judges it: then the last feedback.
    rospy.on_shutdown(lambda: client.get_result() is None and write(dict(outcome="none: the mission ended first",
                                                                          last_feedback=last)))
    client.send_goal(goal, feedback_cb=remember)
    while not rospy.is_shutdown() and not client.wait_for_result(rospy.Duration(1.0)):
        pass
    r = client.get_result()
    if r is None:
        return
    outcome = OUTCOMES.get(r.outcome, str(r.outcome))
    rospy.loginfo("find_object_mission: %s: %s; %.1f m driven, at (%.1f, %.1f)", outcome, r.reason, r.path_length,
                  r.final_pose.pose.position.x, r.final_pose.pose.position.y)
    write({"outcome": outcome, "reason": r.reason, "path_length_m": r.path_length,
           "final": [r.final_pose.pose.position.x, r.final_pose.pose.position.y],
           "estimate": [r.estimate.pose.position.x, r.estimate.pose.position.y] if r.has_estimate else None})


if __name__ == "__main__":
    main()
