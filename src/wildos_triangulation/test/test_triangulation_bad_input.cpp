// Bad input reaches the triangulation nodelet: each is refused with a log line, no
// goal comes of it and the manager survives; then good synthetic views of a far
// object give a triangulated goal, a near one with LiDAR points a LiDAR goal, and
// a new query or ~reset forget them. Then a goal on the wrong thing (cameras close to
// it see no mask) is forgotten, the planner beside the nodelet plans on g0 again, and
// the same place is not published again.
#include <algorithm>
#include <cmath>
#include <string>

#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <std_msgs/Float64.h>
#include <std_msgs/String.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <wildos_msgs/NavGraph.h>
#include <wildos_msgs/PlannerStatus.h>
#include <wildos_msgs/VisionMaps.h>
#include <Eigen/Geometry>

namespace {

constexpr uint32_t kW = 320, kH = 240;

Eigen::Matrix3d K() {
  Eigen::Matrix3d k;
  k << 200, 0, 159.5, 0, 200, 119.5, 0, 0, 1;
  return k;
}

// A camera at (x, y, 1) looking along world +y (optical x = world x, y = -world z).
Eigen::Isometry3d cameraAt(double x, double y = 0.0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  T.translation() = Eigen::Vector3d(x, y, 1);
  return T;
}

Eigen::Vector2d project(const Eigen::Isometry3d& T, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = K() * (T.inverse() * p);
  return q.head<2>() / q.z();
}

// A camera whose mask is the pixel box spanned by the projections of `corners`.
wildos_msgs::CameraVisionMaps view(const Eigen::Isometry3d& T, const std::vector<Eigen::Vector3d>& corners) {
  wildos_msgs::CameraVisionMaps c;
  c.camera_info.header.frame_id = "camera_test_optical";
  c.camera_info.width = kW;
  c.camera_info.height = kH;
  const Eigen::Matrix3d k = K();
  for (int i = 0; i < 9; ++i) c.camera_info.K[i] = k(i / 3, i % 3);
  const Eigen::Quaterniond q(T.rotation());
  c.camera_pose.position.x = T.translation().x();
  c.camera_pose.position.y = T.translation().y();
  c.camera_pose.position.z = T.translation().z();
  c.camera_pose.orientation.x = q.x();
  c.camera_pose.orientation.y = q.y();
  c.camera_pose.orientation.z = q.z();
  c.camera_pose.orientation.w = q.w();
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const auto& p : corners) {
    lo = lo.cwiseMin(project(T, p));
    hi = hi.cwiseMax(project(T, p));
  }
  c.object_mask.width = kW;
  c.object_mask.height = kH;
  c.object_mask.encoding = "mono8";
  c.object_mask.step = kW;
  c.object_mask.data.assign(kW * kH, 0);
  for (int v = std::max(0, int(std::floor(lo.y()))); v <= std::min(int(kH) - 1, int(std::ceil(hi.y()))); ++v)
    for (int u = std::max(0, int(std::floor(lo.x()))); u <= std::min(int(kW) - 1, int(std::ceil(hi.x()))); ++u)
      c.object_mask.data[v * kW + u] = 255;
  return c;
}

// The corners of a 2 m x 2 m board facing the cameras, centred at c.
std::vector<Eigen::Vector3d> board(const Eigen::Vector3d& c) {
  return {c + Eigen::Vector3d(-1, 0, -1), c + Eigen::Vector3d(1, 0, -1), c + Eigen::Vector3d(-1, 0, 1),
          c + Eigen::Vector3d(1, 0, 1)};
}

// x, y, z, label: a board of n x n points in the LiDAR frame (the fixed frame - 0.6 m in z).
sensor_msgs::PointCloud2 boardCloud(const Eigen::Vector3d& centre, int n, const std::string& frame) {
  sensor_msgs::PointCloud2 c;
  c.header.frame_id = frame;
  sensor_msgs::PointCloud2Modifier m(c);
  m.setPointCloud2Fields(4, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32,
                         "z", 1, sensor_msgs::PointField::FLOAT32, "label", 1, sensor_msgs::PointField::FLOAT32);
  m.resize(static_cast<size_t>(n) * n + 1);
  sensor_msgs::PointCloud2Iterator<float> x(c, "x"), y(c, "y"), z(c, "z");
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j, ++x, ++y, ++z) {
      *x = static_cast<float>(centre.x() - 0.9 + 1.8 * i / (n - 1));
      *y = static_cast<float>(centre.y());
      *z = static_cast<float>(centre.z() - 0.6 - 0.9 + 1.8 * j / (n - 1));
    }
  *x = NAN;  // one return without a range
  return c;
}

// The same view with an all-zero object mask: the camera sees no object.
wildos_msgs::CameraVisionMaps withoutMask(wildos_msgs::CameraVisionMaps c) {
  std::fill(c.object_mask.data.begin(), c.object_mask.data.end(), 0);
  return c;
}

class TriangulationBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    maps_pub_ = nh_.advertise<wildos_msgs::VisionMaps>("vision_maps", 10);
    cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("lidar/points", 10);
    goal_sub_ = nh_.subscribe<geometry_msgs::PoseStamped>(
        "goal_estimate", 10, [this](const geometry_msgs::PoseStamped::ConstPtr& g) { goal_ = g; ++goals_; });
    source_sub_ = nh_.subscribe<std_msgs::String>(
        "goal_estimate/source", 10, [this](const std_msgs::String::ConstPtr& s) { source_ = s->data; });
    prior_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("prior_goal", 1, true);
    graph_pub_ = nh_.advertise<wildos_msgs::NavGraph>("nav_graph", 10);
    status_sub_ = nh_.subscribe<wildos_msgs::PlannerStatus>(
        "planner_status", 10, [this](const wildos_msgs::PlannerStatus::ConstPtr& s) { status_ = s; });
    // Delivery: the nodelet's warnings and errors, and its time per vision maps it went through.
    log_sub_ = nh_.subscribe<rosgraph_msgs::Log>("/rosout", 200, [this](const rosgraph_msgs::Log::ConstPtr& l) {
      if (l->level >= rosgraph_msgs::Log::WARN && l->name == "/triangulation_manager") lines_.push_back(l->msg);
    });
    time_sub_ = nh_.subscribe<std_msgs::Float64>("triangulation/time_ms", 100,
                                                 [this](const std_msgs::Float64::ConstPtr&) { ++processed_; });
    // The LiDAR 0.6 m above the fixed frame's origin: the cloud goes through TF.
    geometry_msgs::TransformStamped t;
    t.header.frame_id = "map";
    t.child_frame_id = "test_lidar";
    t.transform.translation.z = 0.6;
    t.transform.rotation.w = 1.0;
    static_tf_.sendTransform(t);
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
    while (ros::ok() && (maps_pub_.getNumSubscribers() == 0 || cloud_pub_.getNumSubscribers() == 0) &&
           ros::WallTime::now() < deadline)
      ros::WallDuration(0.05).sleep();
    spin(1.0);  // the latched source and the static TF settle
  }
  // True when a warning or error containing `needle` arrived since line `from` (within 5 s).
  bool lineSince(size_t from, const std::string& needle) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(5.0);
    auto found = [&] {
      for (size_t i = from; i < lines_.size(); ++i)
        if (lines_[i].find(needle) != std::string::npos) return true;
      return false;
    };
    while (ros::ok() && !found() && ros::WallTime::now() < deadline) spin(0.02);
    return found();
  }
  // True when the nodelet went through `n` more vision maps than `from` (within 5 s).
  bool processedSince(size_t from, size_t n = 1) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(5.0);
    while (ros::ok() && processed_ < from + n && ros::WallTime::now() < deadline) spin(0.02);
    return processed_ >= from + n;
  }
  void send(std::vector<wildos_msgs::CameraVisionMaps> cameras, const std::string& query = "sign",
            const std::string& frame = "map") {
    wildos_msgs::VisionMaps m;
    m.header.stamp = stamp_;
    m.header.frame_id = frame;
    m.query = query;
    m.cameras = std::move(cameras);
    maps_pub_.publish(m);
    spin(0.3);
  }
  void sendCloud(sensor_msgs::PointCloud2 c) {
    c.header.stamp = stamp_;
    cloud_pub_.publish(c);
    spin(0.2);
  }
  void tick() { stamp_ += ros::Duration(1.0); }
  // Three views of a board at `at` with its LiDAR points: a goal the LiDAR localises.
  void showWithLidar(const Eigen::Vector3d& at, const std::string& query) {
    for (int i = 0; i < 3; ++i) {
      tick();
      sendCloud(boardCloud(at, 15, "test_lidar"));
      send({view(cameraAt(0.5 * i), board(at))}, query);
    }
  }
  void spin(double s) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(s);
    while (ros::ok() && ros::WallTime::now() < end) {
      ros::spinOnce();
      ros::WallDuration(0.005).sleep();
    }
  }
  // A one-node graph to the planner: its status says which goal it plans on.
  std::string plannedGoalSource() {
    wildos_msgs::NavGraph g;
    g.header.stamp = stamp_;
    g.header.frame_id = "map";
    g.nodes.resize(1);
    g.nodes[0].id = 1;
    g.nodes[0].explored_radius = 5.0;
    status_.reset();
    graph_pub_.publish(g);
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(5.0);
    while (ros::ok() && !status_ && ros::WallTime::now() < deadline) spin(0.05);
    return status_ ? status_->goal_source : "no status";
  }
  bool managerAlive() {
    ros::V_string nodes;
    ros::master::getNodes(nodes);
    return std::find(nodes.begin(), nodes.end(), "/triangulation_manager") != nodes.end();
  }

  ros::NodeHandle nh_;
  ros::Publisher maps_pub_, cloud_pub_;
  ros::Subscriber goal_sub_, source_sub_, status_sub_, log_sub_, time_sub_;
  std::vector<std::string> lines_;  // the manager's warnings and errors
  size_t processed_ = 0;            // vision maps the nodelet went through (triangulation/time_ms)
  ros::Publisher prior_pub_, graph_pub_;
  wildos_msgs::PlannerStatus::ConstPtr status_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  geometry_msgs::PoseStamped::ConstPtr goal_;
  size_t goals_ = 0;
  std::string source_;
  ros::Time stamp_ = ros::Time(1000.0);
};

TEST_F(TriangulationBadInput, RefusesBadInputThenTriangulatesAndLocalisesWithLidar) {
  const Eigen::Vector3d far(5.0, 60.0, 1.5);  // beyond LiDAR range
  // Bad vision maps: nothing comes of them.
  auto nan_pose = view(cameraAt(0.0), board(far));
  nan_pose.camera_pose.position.x = NAN;
  auto rgb = view(cameraAt(0.0), board(far));
  rgb.object_mask.encoding = "rgb8";
  auto small = view(cameraAt(0.0), board(far));
  small.object_mask.width = kW / 2;
  auto truncated = view(cameraAt(0.0), board(far));
  truncated.object_mask.data.resize(100);
  auto nan_k = view(cameraAt(0.0), board(far));
  nan_k.camera_info.K[2] = NAN;
  auto rotation = view(cameraAt(0.0), board(far));
  rotation.camera_pose.orientation.w = 5.0;
  // Each reaches the nodelet and is refused with its own line (they differ in their reason).
  const std::vector<wildos_msgs::CameraVisionMaps> bad_views{nan_pose, rgb, small, truncated, nan_k, rotation};
  for (size_t i = 0; i < bad_views.size(); ++i) {
    const size_t lines = lines_.size(), processed = processed_;
    tick();
    send({bad_views[i]});
    EXPECT_TRUE(processedSince(processed)) << "bad view " << i << " never reached the nodelet";
    EXPECT_TRUE(lineSince(lines, "1 of 1 cameras refused")) << "bad view " << i << " was not refused with a line";
  }
  size_t lines = lines_.size(), processed = processed_;
  tick();
  send({view(cameraAt(0.0), board(far))}, "sign", "odom");  // poses not in the fixed frame
  EXPECT_TRUE(lineSince(lines, "not the fixed frame 'map'")) << "vision maps in odom were not refused";
  processed = processed_;
  tick();
  send({}, "sign");  // no cameras
  EXPECT_TRUE(processedSince(processed)) << "vision maps without cameras never reached the nodelet";
  EXPECT_EQ(goals_, 0u);
  EXPECT_TRUE(managerAlive());

  // Malformed clouds beside good views: the views count, the clouds do not.
  sensor_msgs::PointCloud2 no_z = boardCloud(far, 4, "test_lidar");
  no_z.fields.pop_back();
  no_z.fields.pop_back();  // label and z
  lines = lines_.size();
  tick();
  sendCloud(no_z);
  send({view(cameraAt(0.0), board(far))});
  EXPECT_TRUE(lineSince(lines, "LiDAR cloud refused")) << "the cloud without z was not refused with a line";
  lines = lines_.size();
  tick();
  sendCloud(boardCloud(far, 4, "nowhere"));  // no TF for it
  send({view(cameraAt(4.0), board(far))});
  EXPECT_TRUE(lineSince(lines, "no transform of the LiDAR cloud")) << "the cloud in no known frame went unnoticed";
  EXPECT_EQ(goals_, 0u);  // two views: below min_inlier_views
  EXPECT_TRUE(managerAlive());

  // Good views along a 20 m baseline.
  for (int i = 2; i <= 5; ++i) {
    tick();
    send({view(cameraAt(4.0 * i), board(far))});
  }
  ASSERT_TRUE(goal_) << "no goal estimate after six good views";
  EXPECT_EQ(goal_->header.frame_id, "map");
  EXPECT_EQ(source_, "triangulation");
  const double error = std::hypot(goal_->pose.position.x - far.x(), goal_->pose.position.y - far.y());
  EXPECT_LT(error, 3.0) << "at (" << goal_->pose.position.x << ", " << goal_->pose.position.y << ")";

  // A new query forgets everything.
  tick();
  send({view(cameraAt(30.0), board(far))}, "golf cart");
  EXPECT_EQ(source_, "none");

  // Inside LiDAR range: a board 12 m ahead, its points in the LiDAR frame through TF.
  const Eigen::Vector3d near(2.0, 12.0, 1.0);
  showWithLidar(near, "golf cart");
  ASSERT_TRUE(goal_);
  EXPECT_EQ(source_, "lidar");
  EXPECT_NEAR(goal_->pose.position.x, near.x(), 0.3);
  EXPECT_NEAR(goal_->pose.position.y, near.y(), 0.3);
  EXPECT_NEAR(goal_->pose.position.z, near.z(), 0.3);

  // ~reset forgets too, and the nodelet is still answering.
  std_srvs::Empty srv;
  ASSERT_TRUE(ros::service::waitForService("triangulation/reset", ros::Duration(5.0)));
  EXPECT_TRUE(ros::service::call("triangulation/reset", srv));
  spin(0.3);
  EXPECT_EQ(source_, "none");
  EXPECT_TRUE(managerAlive());
}

// The mask fires on something that is not the object: a good triangulation of it, but
// cameras 5-7 m from it see no mask. It is forgotten after confirm_misses (4) vision
// maps from a robot that stopped closing in, the planner plans on g0 again, and views of the same thing give no goal again.
TEST_F(TriangulationBadInput, AGoalWithoutAMaskUpCloseIsForgottenAndNotPublishedAgain) {
  geometry_msgs::PoseStamped g0;
  g0.header.frame_id = "map";
  g0.pose.position.y = -100.0;
  g0.pose.orientation.w = 1.0;
  prior_pub_.publish(g0);
  spin(0.5);  // the latched g0 reaches the planner

  const Eigen::Vector3d wrong(5.0, 40.0, 1.5);  // the thing the mask fires on
  for (int i = 0; i <= 5; ++i) {
    tick();
    send({view(cameraAt(4.0 * i), board(wrong))}, "red sign");
  }
  ASSERT_TRUE(goal_) << "no goal estimate after six views";
  EXPECT_EQ(source_, "triangulation");
  const Eigen::Vector3d goal(goal_->pose.position.x, goal_->pose.position.y, goal_->pose.position.z);
  EXPECT_LT((goal - wrong).head<2>().norm(), 3.0);
  EXPECT_EQ(plannedGoalSource(), "estimate");
  ASSERT_TRUE(status_);
  EXPECT_NEAR(status_->goal.x, goal.x(), 1e-3);

  // Up close the cameras view the goal and see no mask (an all-zero mask): the robot
  // drives from 7 m to 5 m (no miss while it closes in), then stops there.
  for (int i = 0; i < 6; ++i) {
    tick();
    const double short_of_goal = std::max(7.0 - i, 5.0);
    send({withoutMask(view(cameraAt(goal.x(), goal.y() - short_of_goal), board(wrong)))}, "red sign");
  }
  EXPECT_EQ(source_, "triangulation") << "forgotten while the robot closed in, or before confirm_misses";
  tick();
  send({withoutMask(view(cameraAt(goal.x(), goal.y() - 5.0), board(wrong)))}, "red sign");
  EXPECT_EQ(source_, "none") << "not forgotten after confirm_misses views without its mask";
  EXPECT_EQ(plannedGoalSource(), "g0");

  // The same thing seen again from afar: a goal there is not published again.
  const size_t goals_before = goals_;
  for (int i = 0; i <= 5; ++i) {
    tick();
    send({view(cameraAt(4.0 * i, -10.0), board(wrong))}, "red sign");
  }
  EXPECT_EQ(goals_, goals_before);
  EXPECT_EQ(source_, "none");
  EXPECT_EQ(plannedGoalSource(), "g0");

  // Another query may well be there: it is accepted again.
  for (int i = 0; i <= 5; ++i) {
    tick();
    send({view(cameraAt(4.0 * i, -20.0), board(wrong))}, "golf cart");
  }
  EXPECT_GT(goals_, goals_before);
  EXPECT_EQ(source_, "triangulation");
  EXPECT_TRUE(managerAlive());
}

// A goal the LiDAR localised on a false mask (a fence read as the water tank) is forgotten
// like any other once cameras up close see no mask: confirm_lidar_goals is true by default.
TEST_F(TriangulationBadInput, AGoalTheLidarLocalisedIsForgottenWithoutAMaskUpClose) {
  const Eigen::Vector3d fence(2.0, 12.0, 1.0);
  showWithLidar(fence, "water tank");
  ASSERT_TRUE(goal_);
  ASSERT_EQ(source_, "lidar");
  for (int i = 0; i < 8; ++i) {  // 7 m to 5 m, then more than confirm_misses (4) stopped there
    tick();
    sendCloud(boardCloud(fence, 15, "test_lidar"));
    const double short_of_goal = std::max(7.0 - i, 5.0);
    send({withoutMask(view(cameraAt(fence.x(), fence.y() - short_of_goal), board(fence)))}, "water tank");
  }
  EXPECT_EQ(source_, "none") << "a LiDAR goal without a mask up close was kept";
  EXPECT_EQ(plannedGoalSource(), "g0");
  EXPECT_TRUE(managerAlive());
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_triangulation_bad_input");
  return RUN_ALL_TESTS();
}
