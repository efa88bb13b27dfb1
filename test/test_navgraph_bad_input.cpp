// Bad local maps reach the navigation-graph nodelet: each kind must give one
// clear (throttled) error line, be skipped, keep the graph, and leave the
// manager running.
#include <string>
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/Image.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <wildos_msgs/NavGraph.h>

#include "wildos_core/synthetic/synthetic_scene.h"

namespace {

class NavGraphBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("local_map", 10);
    graph_sub_ = nh_.subscribe<wildos_msgs::NavGraph>(
        "nav_graph", 10, [this](const wildos_msgs::NavGraph::ConstPtr& g) {
          graph_ = g;
          ++graphs_;
        });
    log_sub_ = nh_.subscribe<rosgraph_msgs::Log>("/rosout", 100, [this](const rosgraph_msgs::Log::ConstPtr& l) {
      if (l->level == rosgraph_msgs::Log::ERROR) errors_.push_back(l->msg);
      if (l->level == rosgraph_msgs::Log::WARN) warnings_.push_back(l->msg);
    });
    for (const char* child : {"odom", "base_link"}) {
      geometry_msgs::TransformStamped t;
      t.header.stamp = ros::Time::now();
      t.header.frame_id = std::string(child) == "odom" ? "map" : "odom";
      t.child_frame_id = child;
      t.transform.rotation.w = 1.0;
      transforms_.push_back(t);
    }
    tf_.sendTransform(transforms_);
    scene_.circles = {{{3.0, 1.0}, 0.6}, {{-2.0, -3.0}, 0.8}};
    // The whole stack loaded, not just the graph: ExploRFM loading its model (its image
    // subscribers come after) starved the manager on a busy machine, and the first bad
    // maps were handled seconds late, after their check.
    ros::Publisher explorfm_probe = nh_.advertise<sensor_msgs::Image>("camera_front/image_raw", 1);
    ros::Publisher planner_probe = nh_.advertise<geometry_msgs::PoseStamped>("prior_goal", 1);
    const ros::WallTime stack_deadline = ros::WallTime::now() + ros::WallDuration(60.0);
    while (ros::ok() && (map_pub_.getNumSubscribers() == 0 || explorfm_probe.getNumSubscribers() == 0 ||
                         planner_probe.getNumSubscribers() == 0) &&
           ros::WallTime::now() < stack_deadline)
      spin(0.05);
    spin(1.0);
  }

  nav_msgs::OccupancyGrid goodMap(double x) const {
    const wildos::LocalMap m = scene_.sense({x, 0.0}, wildos::LocalMapSensor{});
    nav_msgs::OccupancyGrid grid;
    grid.header.stamp = ros::Time::now();
    grid.header.frame_id = "odom";
    grid.info.resolution = static_cast<float>(m.resolution());
    grid.info.width = m.width();
    grid.info.height = m.height();
    grid.info.origin.position.x = m.origin().x;
    grid.info.origin.position.y = m.origin().y;
    grid.info.origin.orientation.w = 1.0;
    grid.data = wildos::toOccupancy(m);
    return grid;
  }

  void spin(double seconds) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::ok() && ros::WallTime::now() < end) {
      ros::spinOnce();
      ros::WallDuration(0.01).sleep();
    }
  }

  // Publishes a good map and waits for the graph it produces.
  void feedGood(double x) {
    const int before = graphs_;
    map_pub_.publish(goodMap(x));
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
    while (ros::ok() && graphs_ == before && ros::WallTime::now() < deadline) spin(0.02);
    ASSERT_GT(graphs_, before) << "a good map produced no graph";
  }

  // Sends the same bad map three times; expects exactly one error containing
  // `needle`, no graph update, and the graph unchanged.
  void expectSkipped(const nav_msgs::OccupancyGrid& bad, const std::string& needle) {
    spin(0.3);
    errors_.clear();
    const int graphs_before = graphs_;
    const size_t nodes_before = graph_->nodes.size();
    for (int i = 0; i < 3; ++i) {
      map_pub_.publish(bad);
      spin(0.4);
    }
    spin(0.5);
    // The navigation graph's line: the planner's visual layer refuses the same map with
    // its own ("visual layer: ...").
    int matching = 0;
    for (const auto& e : errors_)
      matching += e.find(needle) != std::string::npos && e.rfind("visual layer:", 0) != 0;
    EXPECT_EQ(matching, 1) << "expected one throttled error containing '" << needle << "'";
    EXPECT_EQ(graphs_, graphs_before) << "a bad map changed the graph";
    EXPECT_EQ(graph_->nodes.size(), nodes_before);
  }

  ros::NodeHandle nh_;
  ros::Publisher map_pub_;
  ros::Subscriber graph_sub_, log_sub_;
  tf2_ros::StaticTransformBroadcaster tf_;
  std::vector<geometry_msgs::TransformStamped> transforms_;
  wildos::SyntheticScene scene_;
  wildos_msgs::NavGraph::ConstPtr graph_;
  int graphs_ = 0;
  std::vector<std::string> errors_, warnings_;
};

TEST_F(NavGraphBadInput, EachBadMapIsLoggedOnceSkippedAndTheGraphKept) {
  for (double x : {0.0, 0.5, 1.0}) feedGood(x);
  ASSERT_TRUE(graph_);
  const size_t built = graph_->nodes.size();
  ASSERT_GT(built, 3u);

  nav_msgs::OccupancyGrid wrong_size = goodMap(1.0);
  wrong_size.data.resize(wrong_size.data.size() / 2);
  expectSkipped(wrong_size, "were declared");

  nav_msgs::OccupancyGrid zero = goodMap(1.0);
  zero.info.width = 0;
  zero.data.clear();
  expectSkipped(zero, "zero size");

  nav_msgs::OccupancyGrid coarse = goodMap(1.0);
  coarse.info.resolution = 0.2f;
  expectSkipped(coarse, "resolution changed");

  nav_msgs::OccupancyGrid lost = goodMap(1.0);
  lost.header.frame_id = "nowhere";
  expectSkipped(lost, "no transform");

  nav_msgs::OccupancyGrid old = goodMap(1.0);
  old.header.stamp = graph_->header.stamp - ros::Duration(0.5);  // out of order, within the tolerance
  expectSkipped(old, "older than");

  // A map from the far future would make every later one "older than the last" (found by
  // the fuzzer, test/stack_fuzz.test); past 2038 ROS durations overflow.
  nav_msgs::OccupancyGrid ahead = goodMap(1.0);
  ahead.header.stamp = ros::Time::now() + ros::Duration(1e6);
  expectSkipped(ahead, "ahead of the clock");
  nav_msgs::OccupancyGrid end_of_time = goodMap(1.0);
  end_of_time.header.stamp = ros::Time(4294967295u, 999999999u);
  expectSkipped(end_of_time, "past 2038");

  nav_msgs::OccupancyGrid garbage = goodMap(1.0);
  std::fill(garbage.data.begin(), garbage.data.begin() + 10, int8_t(-7));
  expectSkipped(garbage, "outside [-1, 100]");

  // The manager is alive and the graph grows on from where it was.
  feedGood(2.0);
  EXPECT_GE(graph_->nodes.size(), built);
}

// A bag restarting its loop: a map far older than the last is a jump of the clock. The graph
// carries on from it, with one warning; skipping it would stop the graph until the clock
// caught up again (for good with a looped bag).
TEST_F(NavGraphBadInput, ClockJumpBackIsFollowedWithOneWarning) {
  feedGood(0.0);
  ASSERT_TRUE(graph_);
  const ros::Time last = graph_->header.stamp;
  warnings_.clear();
  nav_msgs::OccupancyGrid looped = goodMap(0.5);
  looped.header.stamp = last - ros::Duration(5.0);
  const int before = graphs_;
  map_pub_.publish(looped);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
  while (ros::ok() && graphs_ == before && ros::WallTime::now() < deadline) spin(0.02);
  ASSERT_GT(graphs_, before) << "the map after the jump made no graph";
  EXPECT_EQ(graph_->header.stamp, looped.header.stamp);
  // The next map of the new timeline is new again.
  nav_msgs::OccupancyGrid next = goodMap(1.0);
  next.header.stamp = looped.header.stamp + ros::Duration(0.2);
  map_pub_.publish(next);
  const ros::WallTime deadline2 = ros::WallTime::now() + ros::WallDuration(10.0);
  while (ros::ok() && graph_->header.stamp != next.header.stamp && ros::WallTime::now() < deadline2) spin(0.02);
  EXPECT_EQ(graph_->header.stamp, next.header.stamp);
  spin(0.5);
  int matching = 0;
  for (const auto& w : warnings_) matching += w.find("clock jumped back") != std::string::npos;
  EXPECT_EQ(matching, 1);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_navgraph_bad_input");
  return RUN_ALL_TESTS();
}
