// The fuzzer (test/stack_fuzz.test): the whole stack in one nodelet manager — navigation
// graph, ExploRFM with the shipped model, scoring, triangulation, planner — and this node
// sending it `messages` rounds (>= 1,000) of every input type it subscribes, each message
// valid or one of its type's faults (test/fuzz_messages.h), from a fixed seed. Then:
//   - the manager's process is alive: its pid (from its own XML-RPC getPid at the start)
//     names a process in /proc that is not a zombie — checked during and after the fuzz;
//   - every stage still gives correct output for valid input: the graph grows around a
//     new robot position from a valid local map sequence, ExploRFM answers a valid camera
//     set with vision maps of the cameras' size and values in [0, 1], scoring answers a
//     valid graph with scores in [0, 1] for its frontier node, the planner answers with a
//     finite local goal on the graph, and triangulation places a goal seen from six
//     valid views where the object is.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <wildos_msgs/PlannerStatus.h>

#include "fuzz_messages.h"
#include "node_process.h"
#include "spin_until.h"

namespace {

using namespace wildos_test;

// Six views of a 2 m board: cameras at (x, 0, 1) looking along +y (optical x = world x,
// y = -world z), each mask the board's pixel box. As test_triangulation_bad_input's views.
constexpr uint32_t kViewW = 320, kViewH = 240;
Eigen::Matrix3d viewK() {
  Eigen::Matrix3d k;
  k << 200, 0, 159.5, 0, 200, 119.5, 0, 0, 1;
  return k;
}
wildos_msgs::CameraVisionMaps boardView(double camera_x, const Eigen::Vector3d& board) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  T.translation() = Eigen::Vector3d(camera_x, 0, 1);
  wildos_msgs::CameraVisionMaps c;
  c.camera_info.header.frame_id = "camera_front_optical";
  c.camera_info.width = kViewW;
  c.camera_info.height = kViewH;
  const Eigen::Matrix3d k = viewK();
  for (int i = 0; i < 9; ++i) c.camera_info.K[i] = k(i / 3, i % 3);
  const Eigen::Quaterniond q(T.rotation());
  c.camera_pose.position.x = camera_x;
  c.camera_pose.position.z = 1;
  c.camera_pose.orientation.x = q.x();
  c.camera_pose.orientation.y = q.y();
  c.camera_pose.orientation.z = q.z();
  c.camera_pose.orientation.w = q.w();
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (double dx : {-1.0, 1.0})
    for (double dz : {-1.0, 1.0}) {
      const Eigen::Vector3d p = k * (T.inverse() * (board + Eigen::Vector3d(dx, 0, dz)));
      lo = lo.cwiseMin(p.head<2>() / p.z());
      hi = hi.cwiseMax(p.head<2>() / p.z());
    }
  c.object_mask.width = kViewW;
  c.object_mask.height = kViewH;
  c.object_mask.encoding = "mono8";
  c.object_mask.step = kViewW;
  c.object_mask.data.assign(kViewW * kViewH, 0);
  for (int v = std::max(0, int(std::floor(lo.y()))); v <= std::min(int(kViewH) - 1, int(std::ceil(hi.y()))); ++v)
    for (int u = std::max(0, int(std::floor(lo.x()))); u <= std::min(int(kViewW) - 1, int(std::ceil(hi.x()))); ++u)
      c.object_mask.data[v * kViewW + u] = 255;
  return c;
}

bool finite(const geometry_msgs::Point& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

float pixel(const sensor_msgs::Image& img, size_t i) {
  float v;
  std::memcpy(&v, &img.data[4 * i], sizeof v);
  return v;
}

class StackFuzz : public ::testing::Test {
 protected:
  void SetUp() override {
    ros::NodeHandle pnh("~");
    pnh.param("seed", seed_, seed_);
    pnh.param("messages", messages_, messages_);
    pnh.param<std::string>("manager", manager_, manager_);
    pnh.param("period", period_, period_);

    map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("local_map", 10);
    for (size_t i = 0; i < cameraNames().size(); ++i) {
      image_pubs_.push_back(nh_.advertise<sensor_msgs::Image>(cameraNames()[i] + "/image_raw", 10));
      info_pubs_.push_back(nh_.advertise<sensor_msgs::CameraInfo>(cameraNames()[i] + "/camera_info", 10));
    }
    cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("lidar/points", 10);
    vision_pub_ = nh_.advertise<wildos_msgs::VisionMaps>("vision_maps", 10);
    graph_pub_ = nh_.advertise<wildos_msgs::NavGraph>("nav_graph", 10);
    scored_pub_ = nh_.advertise<wildos_msgs::ScoredNavGraph>("scored_nav_graph", 10);
    prior_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("prior_goal", 10);
    estimate_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("goal_estimate", 10);
    query_pub_ = nh_.advertise<std_msgs::String>("query", 10);
    tf_pub_ = nh_.advertise<tf2_msgs::TFMessage>("/tf", 100);

    graph_sub_ = nh_.subscribe<wildos_msgs::NavGraph>("nav_graph", 10, [this](const wildos_msgs::NavGraph::ConstPtr& g) {
      graphs_.push_back(g);
    });
    maps_sub_ = nh_.subscribe<wildos_msgs::VisionMaps>("vision_maps", 10, [this](const wildos_msgs::VisionMaps::ConstPtr& m) {
      vision_.push_back(m);
    });
    scored_sub_ = nh_.subscribe<wildos_msgs::ScoredNavGraph>(
        "scored_nav_graph", 10, [this](const wildos_msgs::ScoredNavGraph::ConstPtr& s) { scored_.push_back(s); });
    status_sub_ = nh_.subscribe<wildos_msgs::PlannerStatus>(
        "planner_status", 10, [this](const wildos_msgs::PlannerStatus::ConstPtr& s) { statuses_.push_back(s); });
    local_goal_sub_ = nh_.subscribe<geometry_msgs::PoseStamped>(
        "local_goal", 10, [this](const geometry_msgs::PoseStamped::ConstPtr& g) { local_goals_.push_back(g); });
    estimate_sub_ = nh_.subscribe<geometry_msgs::PoseStamped>(
        "goal_estimate", 10, [this](const geometry_msgs::PoseStamped::ConstPtr& g) { estimates_.push_back(g); });
    log_sub_ = nh_.subscribe<rosgraph_msgs::Log>("/rosout", 1000, [this](const rosgraph_msgs::Log::ConstPtr& l) {
      if (l->level >= rosgraph_msgs::Log::ERROR) ++log_lines_[l->name + ": " + l->msg.substr(0, 60)];
    });
    sendStaticTree();
    scene_.circles = {{{3.0, 2.5}, 0.6}, {{8.0, -3.0}, 0.8}, {{13.0, 3.0}, 0.7}};
    // Every stage subscribed (one connection per topic and manager).
    ASSERT_TRUE(spinUntil(
        [&] {
          bool all = map_pub_.getNumSubscribers() > 0 && cloud_pub_.getNumSubscribers() > 0 &&
                     vision_pub_.getNumSubscribers() > 0 && graph_pub_.getNumSubscribers() > 0 &&
                     scored_pub_.getNumSubscribers() > 0 && prior_pub_.getNumSubscribers() > 0 &&
                     estimate_pub_.getNumSubscribers() > 0 && query_pub_.getNumSubscribers() > 0;
          for (size_t i = 0; i < image_pubs_.size(); ++i)
            all = all && image_pubs_[i].getNumSubscribers() > 0 && info_pubs_[i].getNumSubscribers() > 0;
          return all;
        },
        60.0))
        << "not every stage subscribed its inputs";
    pid_ = nodePid(manager_);
    ASSERT_GT(pid_, 0) << "no pid for " << manager_ << " from its XML-RPC getPid";
    ASSERT_TRUE(processAlive(pid_));
    // The stack as a robot starts it: valid local maps until the graph answers. The graph
    // keeps the first map's resolution (~expected_resolution unset), so a fuzzed first map
    // at 0.05 m would make it refuse every valid 0.1 m map after the fuzz.
    ASSERT_TRUE(spinUntil(
        [&] {
          map_pub_.publish(localMap(scene_, 0.0, ros::Time::now()));
          return !graphs_.empty();
        },
        30.0, 0.2))
        << "the navigation graph stage never answered a valid local map";
  }

  // map -> odom -> base_link -> the three optical frames (left, front, right), static.
  void sendStaticTree() {
    std::vector<geometry_msgs::TransformStamped> tree;
    auto add = [&](const std::string& parent, const std::string& child, double yaw) {
      geometry_msgs::TransformStamped t;
      t.header.stamp = ros::Time::now();
      t.header.frame_id = parent;
      t.child_frame_id = child;
      const bool optical = child.find("_optical") != std::string::npos;
      // REP 103 optical frame (z forward, x right, y down) of a camera 0.7 m up, yawed.
      const Eigen::Quaterniond q = optical ? Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                                                Eigen::Quaterniond(0.5, -0.5, 0.5, -0.5))
                                           : Eigen::Quaterniond::Identity();
      t.transform.translation.z = optical ? 0.7 : 0.0;
      t.transform.rotation.x = q.x();
      t.transform.rotation.y = q.y();
      t.transform.rotation.z = q.z();
      t.transform.rotation.w = q.w();
      tree.push_back(t);
    };
    add("map", "odom", 0.0);
    add("odom", "base_link", 0.0);
    add("base_link", "camera_left_optical", M_PI / 3);
    add("base_link", "camera_front_optical", 0.0);
    add("base_link", "camera_right_optical", -M_PI / 3);
    static_tf_.sendTransform(tree);
  }

  // One round: one message of every input type (three images and infos, one per camera).
  void fuzzRound(FuzzRandom& r, int round) {
    const ros::Time now = ros::Time::now();
    const double x = std::fmod(0.25 * round, 10.0);
    map_pub_.publish(fuzzLocalMap(r, scene_, x, now));
    ++sent_["OccupancyGrid"];
    // The three cameras share a stamp unless a fault says otherwise.
    for (size_t i = 0; i < image_pubs_.size(); ++i) {
      info_pubs_[i].publish(fuzzCameraInfo(r, i, now));
      image_pubs_[i].publish(fuzzImage(r, i, now));
      ++sent_["CameraInfo"];
      ++sent_["Image"];
    }
    cloud_pub_.publish(fuzzCloud(r, now));
    ++sent_["PointCloud2"];
    vision_pub_.publish(fuzzVisionMaps(r, now));
    ++sent_["VisionMaps"];
    graph_pub_.publish(fuzzNavGraph(r, now));
    ++sent_["NavGraph"];
    scored_pub_.publish(fuzzScoredGraph(r, now));
    ++sent_["ScoredNavGraph"];
    (round % 2 ? estimate_pub_ : prior_pub_).publish(fuzzPose(r, round % 2 ? 40.0 : 60.0, 5.0, now));
    ++sent_["PoseStamped"];
    query_pub_.publish(fuzzQuery(r));
    ++sent_["String"];
    tf_pub_.publish(fuzzTf(r, now));
    ++sent_["TFMessage"];
  }

  void spinFor(double seconds) {
    spinUntil([] { return false; }, seconds);
  }

  ros::NodeHandle nh_;
  int seed_ = 1, messages_ = 1000;
  double period_ = 0.025;
  std::string manager_ = "/wildos_manager";
  int pid_ = -1;
  ros::Publisher map_pub_, cloud_pub_, vision_pub_, graph_pub_, scored_pub_, prior_pub_, estimate_pub_, query_pub_,
      tf_pub_;
  std::vector<ros::Publisher> image_pubs_, info_pubs_;
  ros::Subscriber graph_sub_, maps_sub_, scored_sub_, status_sub_, local_goal_sub_, estimate_sub_, log_sub_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  wildos::SyntheticScene scene_;
  std::vector<wildos_msgs::NavGraph::ConstPtr> graphs_;
  std::vector<wildos_msgs::VisionMaps::ConstPtr> vision_;
  std::vector<wildos_msgs::ScoredNavGraph::ConstPtr> scored_;
  std::vector<wildos_msgs::PlannerStatus::ConstPtr> statuses_;
  std::vector<geometry_msgs::PoseStamped::ConstPtr> local_goals_, estimates_;
  std::map<std::string, int> sent_, log_lines_;
};

TEST_F(StackFuzz, TheManagerOutlivesEveryInputAndEachStageStillAnswersCorrectly) {
  FuzzRandom random(static_cast<uint32_t>(seed_));
  const ros::WallTime start = ros::WallTime::now();
  for (int round = 0; round < messages_; ++round) {
    fuzzRound(random, round);
    spinUntil([] { return false; }, period_, 0.002);
    if (round % 100 == 99) {
      ASSERT_TRUE(processAlive(pid_)) << "the manager died in round " << round;
    }
  }
  spinFor(2.0);  // what is queued reaches the stages
  ASSERT_TRUE(processAlive(pid_)) << "the manager (pid " << pid_ << ") died in the fuzz";
  std::printf("[fuzz] seed %d, %.1f s of wall time, messages sent per type:\n", seed_,
              (ros::WallTime::now() - start).toSec());
  for (const auto& [type, n] : sent_) {
    std::printf("[fuzz]   %-15s %d\n", type.c_str(), n);
    EXPECT_GE(n, messages_) << type;
  }
  std::printf("[fuzz] %zu distinct error lines on /rosout:\n", log_lines_.size());
  for (const auto& [line, n] : log_lines_) std::printf("[fuzz]   %4d x %s\n", n, line.c_str());

  // The tree as it should be (a fuzzed NaN or Inf transform may have replaced a frame).
  sendStaticTree();
  spinFor(1.0);

  // Navigation graph: valid local maps from x = 12 m on (never visited in the fuzz) give a
  // graph with nodes around the new positions, each finite and off the obstacles.
  wildos_msgs::NavGraph::ConstPtr graph;
  for (double x : {12.0, 12.5, 13.0}) {
    const nav_msgs::OccupancyGrid m = localMap(scene_, x, ros::Time::now());
    map_pub_.publish(m);
    EXPECT_TRUE(spinUntil(
        [&] {
          for (const auto& g : graphs_)
            if (g->header.stamp == m.header.stamp) return (graph = g), true;
          return false;
        },
        20.0))
        << "no navigation graph for the valid local map at x = " << x;
  }
  ASSERT_TRUE(graph) << "the navigation graph stage stopped answering";
  EXPECT_EQ(graph->header.frame_id, "map");
  ASSERT_TRUE(graph->has_nearest_node);
  size_t near_robot = 0;
  for (const auto& n : graph->nodes) {
    SCOPED_TRACE(::testing::Message() << "node " << n.id);
    ASSERT_TRUE(finite(n.position));
    EXPECT_GT(n.free_radius, 0.0f);
    for (const auto& c : scene_.circles)
      EXPECT_GE(std::hypot(n.position.x - c.center.x(), n.position.y - c.center.y()), c.radius)
          << "a node inside an obstacle";
    near_robot += std::hypot(n.position.x - 13.0, n.position.y) < 2.0;
  }
  EXPECT_GT(near_robot, 0u) << "no node within 2 m of the robot at (13, 0)";

  // ExploRFM: valid camera sets until one is answered (1.4 Hz); maps of the cameras' size.
  wildos_msgs::VisionMaps::ConstPtr maps;
  for (int k = 0; k < 40 && !maps; ++k) {
    const ros::Time stamp = ros::Time::now();
    for (size_t i = 0; i < image_pubs_.size(); ++i) {
      info_pubs_[i].publish(cameraInfo(i, stamp));
      image_pubs_[i].publish(cameraImage(i, stamp));
    }
    spinUntil(
        [&] {
          for (const auto& m : vision_)
            if (m->header.stamp == stamp) return (maps = m), true;
          return false;
        },
        1.0);
  }
  ASSERT_TRUE(maps) << "ExploRFM gave no vision maps for 40 valid camera sets";
  EXPECT_EQ(maps->header.frame_id, "map");
  ASSERT_EQ(maps->cameras.size(), 3u);
  for (const auto& cam : maps->cameras)
    for (const sensor_msgs::Image* img : {&cam.traversability, &cam.frontiers}) {
      EXPECT_EQ(img->encoding, "32FC1");
      EXPECT_EQ(img->width, kCameraWidth);
      EXPECT_EQ(img->height, kCameraHeight);
      ASSERT_EQ(img->data.size(), size_t(kCameraWidth) * kCameraHeight * 4);
      for (size_t i = 0; i < size_t(kCameraWidth) * kCameraHeight; i += 97) {
        const float v = pixel(*img, i);
        EXPECT_TRUE(v >= 0.0f && v <= 1.0f) << "pixel " << i << " = " << v;
      }
      EXPECT_TRUE(finite(cam.camera_pose.position));
    }

  // Scoring and planner: a valid g0, vision maps and a graph give scores in [0, 1] for the
  // frontier node, and the planner a finite local goal near the graph. The planner is reset
  // first: the fuzz made no progress toward its graphs' frontiers for 20 s, and the blacklist
  // that rightly came of it may cover the line graph's frontier.
  // And the goal estimate withdrawn (the triangulation's reset says "none"): a valid one the
  // fuzz sent near the start would rightly be the planner's goal.
  ASSERT_TRUE(ros::service::waitForService("planner/reset", ros::Duration(10.0)));
  ASSERT_TRUE(ros::service::waitForService("triangulation/reset", ros::Duration(10.0)));
  std_srvs::Empty planner_reset, withdraw;
  ASSERT_TRUE(ros::service::call("triangulation/reset", withdraw));
  ASSERT_TRUE(ros::service::call("planner/reset", planner_reset));
  for (int k = 0; k < 3; ++k) {
    prior_pub_.publish(pose(60.0, 0.0, ros::Time::now()));
    spinFor(0.2);
  }
  wildos_msgs::ScoredNavGraph::ConstPtr scored;
  ros::Time graph_stamp;
  for (int k = 0; k < 10 && !scored; ++k) {
    const ros::Time stamp = ros::Time::now();
    vision_pub_.publish(visionMaps(stamp));
    spinFor(0.3);
    graph_stamp = stamp + ros::Duration(0.1);
    graph_pub_.publish(lineGraph(graph_stamp));
    spinUntil(
        [&] {
          for (const auto& s : scored_)
            if (s->graph.header.stamp == graph_stamp) return (scored = s), true;
          return false;
        },
        3.0);
  }
  ASSERT_TRUE(scored) << "scoring gave no scored graph for a valid graph";
  EXPECT_EQ(scored->n_bins, 16u);
  ASSERT_EQ(scored->graph.nodes.size(), 4u);
  ASSERT_FALSE(scored->scores.empty());
  for (const auto& s : scored->scores) {
    EXPECT_EQ(s.node_id, 3u) << "scores for a node that is no frontier";
    ASSERT_EQ(s.scores.size(), 16u);
    for (float v : s.scores) EXPECT_TRUE(v >= 0.0f && v <= 1.0f) << v;
  }
  wildos_msgs::PlannerStatus::ConstPtr status;
  EXPECT_TRUE(spinUntil(
      [&] {
        for (const auto& s : statuses_)
          if (s->header.stamp == graph_stamp) return (status = s), true;
        return false;
      },
      10.0))
      << "the planner did not answer the scored graph";
  // The local goal of that very cycle (stamped with its graph): answers to fuzzed graphs
  // still queued may come after it.
  geometry_msgs::PoseStamped::ConstPtr answer;
  ASSERT_TRUE(spinUntil(
      [&] {
        for (const auto& g : local_goals_)
          if (g->header.stamp == graph_stamp) return (answer = g), true;
        return false;
      },
      5.0))
      << "the planner published no local goal for the scored graph";
  const geometry_msgs::PoseStamped& local_goal = *answer;
  EXPECT_EQ(local_goal.header.frame_id, "map");
  ASSERT_TRUE(finite(local_goal.pose.position));
  EXPECT_GT(local_goal.pose.position.x, -3.0);  // on the line graph (0..15 m) or its frontier
  EXPECT_LT(local_goal.pose.position.x, 20.0);
  EXPECT_LT(std::abs(local_goal.pose.position.y), 3.0)
      << "planner: " << (status ? status->status + ", goal (" + std::to_string(status->goal.x) + ", " +
                                      std::to_string(status->goal.y) + ") from " + status->goal_source +
                                      ", frontier " + std::to_string(status->chosen_frontier)
                                : std::string("no status"));
  if (status) {
    EXPECT_NE(status->status, "invalid_problem");
  }

  // Triangulation: after ~reset, six views of a board 60 m away along a 20 m baseline
  // (g0 near it) give a goal estimate at the board.
  ASSERT_TRUE(ros::service::waitForService("triangulation/reset", ros::Duration(10.0)));
  std_srvs::Empty reset;
  ASSERT_TRUE(ros::service::call("triangulation/reset", reset));
  const Eigen::Vector3d board(-20.0, 60.0, 1.5);
  prior_pub_.publish(pose(board.x() + 3.0, board.y() - 3.0, ros::Time::now()));
  spinFor(0.3);
  const size_t estimates_before = estimates_.size();
  for (int i = 0; i < 6; ++i) {
    wildos_msgs::VisionMaps m;
    m.header.stamp = ros::Time::now();
    m.header.frame_id = "map";
    m.query = "golf cart";
    m.cameras.push_back(boardView(board.x() - 10.0 + 4.0 * i, board));
    vision_pub_.publish(m);
    spinFor(0.4);
  }
  EXPECT_TRUE(spinUntil([&] { return estimates_.size() > estimates_before; }, 10.0))
      << "triangulation gave no goal estimate for six consistent views";
  if (estimates_.size() > estimates_before) {
    const geometry_msgs::PoseStamped& e = *estimates_.back();
    EXPECT_EQ(e.header.frame_id, "map");
    EXPECT_LT(std::hypot(e.pose.position.x - board.x(), e.pose.position.y - board.y()), 3.0)
        << "estimate at (" << e.pose.position.x << ", " << e.pose.position.y << ")";
  }

  EXPECT_TRUE(processAlive(pid_)) << "the manager died after the fuzz";
  EXPECT_EQ(nodePid(manager_), pid_) << "the manager was restarted";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_stack_fuzz");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
