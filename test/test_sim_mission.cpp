// Watches a closed-loop mission (wildos_sim + navigation graph + a planner) and
// checks its outcome, the TF tree the simulator publishes, and that the graph
// marks the space the robot drove through as explored.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <wildos_msgs/NavGraph.h>

#include "spin_until.h"

namespace {

struct Watch {
  std::string outcome;
  wildos_msgs::NavGraph::ConstPtr graph;
  std::vector<std::pair<double, double>> trajectory;
  void onOutcome(const std_msgs::String::ConstPtr& m) { outcome = m->data; }
  void onGraph(const wildos_msgs::NavGraph::ConstPtr& g) { graph = g; }
  void onOdom(const nav_msgs::Odometry::ConstPtr& o) {
    const double x = o->pose.pose.position.x, y = o->pose.pose.position.y;
    if (trajectory.empty() ||
        std::hypot(x - trajectory.back().first, y - trajectory.back().second) > 1.0)
      trajectory.emplace_back(x, y);
  }
};

class SimMission : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ros::NodeHandle nh;
    tf_buffer_ = new tf2_ros::Buffer(ros::Duration(600.0));
    tf_listener_ = new tf2_ros::TransformListener(*tf_buffer_);
    auto a = nh.subscribe("sim/outcome", 1, &Watch::onOutcome, &watch_);
    auto b = nh.subscribe("nav_graph", 1, &Watch::onGraph, &watch_);
    auto c = nh.subscribe("odom", 100, &Watch::onOdom, &watch_);
    spinUntil([] { return !watch_.outcome.empty(); }, 280.0);
    for (int i = 0; i < 100; ++i) {
      ros::spinOnce();
      ros::WallDuration(0.01).sleep();
    }
  }
  static Watch watch_;
  static tf2_ros::Buffer* tf_buffer_;
  static tf2_ros::TransformListener* tf_listener_;
};
Watch SimMission::watch_;
tf2_ros::Buffer* SimMission::tf_buffer_ = nullptr;
tf2_ros::TransformListener* SimMission::tf_listener_ = nullptr;

TEST_F(SimMission, EndsAsExpected) {
  std::string expect = "success";
  ros::NodeHandle("~").param("expect", expect, expect);
  EXPECT_EQ(watch_.outcome, expect);
}

TEST_F(SimMission, PublishesAConsistentTfTree) {
  for (const char* frame : {"odom", "base_link", "camera_left_optical", "camera_front_optical",
                            "camera_right_optical", "lidar"}) {
    EXPECT_TRUE(tf_buffer_->canTransform("map", frame, ros::Time(0))) << frame;
  }
  // Optical frames: z forward. The front camera looks along base_link's x.
  const auto t = tf_buffer_->lookupTransform("base_link", "camera_front_optical", ros::Time(0));
  const auto& q = t.transform.rotation;
  const double zx = 2.0 * (q.x * q.z + q.w * q.y);  // optical z axis, x component in base_link
  EXPECT_GT(zx, 0.9);
  EXPECT_NEAR(t.transform.translation.z, 0.7, 0.2);
}

TEST_F(SimMission, GraphMarksTheDrivenSpaceExplored) {
  ASSERT_TRUE(watch_.graph);
  ASSERT_GT(watch_.trajectory.size(), 5u);
  size_t covered = 0;
  for (const auto& [x, y] : watch_.trajectory) {
    for (const auto& n : watch_.graph->nodes) {
      if (std::hypot(n.position.x - x, n.position.y - y) < n.explored_radius) {
        ++covered;
        break;
      }
    }
  }
  EXPECT_EQ(covered, watch_.trajectory.size());
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_mission");
  return RUN_ALL_TESTS();
}
