// The OctomapFrontierPlanner through pluginlib, fed by a cloud of a known scene
// over ROS (PointCloud2 + TF, as the simulator sends them): it plans toward the
// frontier that leads to the goal, exactly to a goal in known free space,
// honours blacklisted regions, reports the usual statuses, saves its map, and
// survives bad clouds. A closed room leaves no frontier: exhausted.
#include <sys/stat.h>

#include <atomic>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <pluginlib/class_loader.hpp>
#include <ros/ros.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include "scan_fixture.h"
#include "wildos_octomap/occupancy_octree.h"
#include "wildos_planner/global_planner.h"

using namespace wildos_planner;
namespace ot = wildos_octomap::test;

namespace {

const Eigen::Vector3d kSensor(0.0, 0.0, 0.6);

sensor_msgs::PointCloud2 cloudOf(const std::vector<Eigen::Vector3f>& pts, const std::string& frame) {
  sensor_msgs::PointCloud2 c;
  c.header.frame_id = frame;
  c.header.stamp = ros::Time::now();
  sensor_msgs::PointCloud2Modifier m(c);
  m.setPointCloud2FieldsByString(1, "xyz");
  m.resize(pts.size());
  sensor_msgs::PointCloud2Iterator<float> x(c, "x"), y(c, "y"), z(c, "z");
  for (const Eigen::Vector3f& p : pts) {
    *x = p.x();
    *y = p.y();
    *z = p.z();
    ++x, ++y, ++z;
  }
  return c;
}

// Points in the sensor frame (the scene is scanned from kSensor in the map).
std::vector<Eigen::Vector3f> sensorFrame(const ot::Scene& scene) {
  std::vector<Eigen::Vector3f> pts = ot::scan(scene, kSensor);
  for (auto& p : pts) p -= kSensor.cast<float>();
  return pts;
}

class OctomapPlugin : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    spinner_ = new ros::AsyncSpinner(2);
    spinner_->start();
    tf_ = new tf2_ros::StaticTransformBroadcaster();
    geometry_msgs::TransformStamped t;
    t.header.frame_id = "map";
    t.child_frame_id = "test_lidar";
    t.transform.translation.z = kSensor.z();
    t.transform.rotation.w = 1.0;
    tf_->sendTransform(t);
    loader_ = new pluginlib::ClassLoader<GlobalPlanner>("wildos_planner", "wildos_planner::GlobalPlanner");
  }
  static void TearDownTestSuite() {
    delete loader_;  // after every instance is gone
    delete tf_;
    spinner_->stop();
    delete spinner_;
  }

  // A planner in namespace `ns`, fed `pts` on `topic` until it has inserted a scan
  // (its ~stats say so; solve() publishes them).
  boost::shared_ptr<GlobalPlanner> fed(const std::string& ns, const std::string& topic,
                                       const std::vector<Eigen::Vector3f>& pts) {
    ros::NodeHandle pnh(ns);
    pnh.setParam("cloud_topic", topic);
    pnh.setParam("octomap_file", save_path_);
    auto planner = loader_->createInstance("wildos_octomap/OctomapFrontierPlanner");
    planner->initialize(ns, pnh);
    ros::NodeHandle nh;
    ros::Publisher pub = nh.advertise<sensor_msgs::PointCloud2>(topic, 1);
    std::atomic<double> scans{0.0};
    ros::Subscriber stats = nh.subscribe<std_msgs::Float64MultiArray>(
        ns + "/stats", 10, [&scans](const std_msgs::Float64MultiArray::ConstPtr& m) { scans = m->data.at(7); });
    PlanningProblem p;
    p.goal = {40.0, 0.0};
    planner->setProblem(p);
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
    while (ros::ok() && ros::WallTime::now() < deadline && scans < 1.0) {
      pub.publish(cloudOf(pts, "test_lidar"));
      ros::WallDuration(0.2).sleep();
      planner->solve([] { return false; });
      ros::WallDuration(0.1).sleep();
    }
    EXPECT_GE(scans, 1.0) << ns << " got no cloud";
    return planner;
  }

  static ros::AsyncSpinner* spinner_;
  static tf2_ros::StaticTransformBroadcaster* tf_;
  static pluginlib::ClassLoader<GlobalPlanner>* loader_;
  const std::string save_path_ = testing::TempDir() + "/octomap_plugin_test.bt";
};
ros::AsyncSpinner* OctomapPlugin::spinner_ = nullptr;
tf2_ros::StaticTransformBroadcaster* OctomapPlugin::tf_ = nullptr;
pluginlib::ClassLoader<GlobalPlanner>* OctomapPlugin::loader_ = nullptr;

}  // namespace

TEST_F(OctomapPlugin, IsExportedToTheWildosPlannerLoader) {
  FILE* pipe = popen("rospack plugins --attrib=plugin wildos_planner 2>&1", "r");
  std::string out;
  char buf[512];
  while (pipe && fgets(buf, sizeof(buf), pipe)) out += buf;
  if (pipe) pclose(pipe);
  EXPECT_NE(out.find("octomap_planner_plugins.xml"), std::string::npos) << out;
  EXPECT_TRUE(loader_->isClassAvailable("wildos_octomap/OctomapFrontierPlanner"));
}

TEST_F(OctomapPlugin, PlansTowardTheGoalThroughTheFrontier) {
  auto planner = fed("/wall_planner", "/wall/points", sensorFrame(ot::wallScene()));
  PlanningProblem p;
  p.robot = {0.0, 0.0};
  p.goal = {40.0, 0.0};  // behind the wall, in unknown space
  planner->setProblem(p);
  ASSERT_EQ(planner->solve([] { return false; }), PlannerStatus::kApproximateSolution);
  const PlannerData d = planner->plannerData();
  ASSERT_TRUE(d.has_chosen_frontier);
  EXPECT_GT(d.chosen_frontier_position.x(), 3.0);  // ahead, around the wall
  EXPECT_GT(std::abs(d.chosen_frontier_position.y()), 2.5);
  const auto& path = planner->solutionPath();
  ASSERT_GE(path.size(), 2u);
  EXPECT_TRUE(path.front().isApprox(p.robot));
  EXPECT_LT((path.back() - d.chosen_frontier_position).norm(), 0.2);
  EXPECT_NEAR((planner->localGoal() - p.robot).norm(), 5.0, 1.0);  // d_local along the path

  // Blacklisted: the next choice is beyond blacklist_radius of it.
  p.blacklisted_regions = {d.chosen_frontier_position};
  planner->setProblem(p);
  ASSERT_EQ(planner->solve([] { return false; }), PlannerStatus::kApproximateSolution);
  EXPECT_GT((planner->plannerData().chosen_frontier_position - d.chosen_frontier_position).norm(),
            p.blacklist_radius);

  // A goal in known free space is reached exactly.
  p.blacklisted_regions.clear();
  p.goal = {3.0, 1.0};
  planner->setProblem(p);
  ASSERT_EQ(planner->solve([] { return false; }), PlannerStatus::kExactSolution);
  EXPECT_LT((planner->solutionPath().back() - p.goal).norm(), 0.15);

  p.goal = {0.3, 0.0};
  planner->setProblem(p);
  EXPECT_EQ(planner->solve([] { return false; }), PlannerStatus::kGoalReached);
  p.goal = {NAN, 0.0};
  planner->setProblem(p);
  EXPECT_EQ(planner->solve([] { return false; }), PlannerStatus::kInvalidProblem);
  EXPECT_EQ(planner->solve([] { return true; }), PlannerStatus::kTimeout);

  // ~save_octomap writes OctoMap's .bt; it reads back with the wall in it.
  std_srvs::Trigger srv;
  ASSERT_TRUE(ros::service::call("/wall_planner/save_octomap", srv));
  EXPECT_TRUE(srv.response.success) << srv.response.message;
  wildos_octomap::OccupancyOctree loaded;
  ASSERT_TRUE(loaded.readBinary(save_path_));
  EXPECT_EQ(loaded.state({5.05, 0.0, 0.6}), wildos_octomap::VoxelState::kOccupied);
  std::remove(save_path_.c_str());
}

TEST_F(OctomapPlugin, BadCloudsAreSkippedAndTheMapKept) {
  auto planner = fed("/bad_planner", "/bad/points", sensorFrame(ot::wallScene()));
  PlanningProblem p;
  p.goal = {40.0, 0.0};
  planner->setProblem(p);
  ASSERT_EQ(planner->solve([] { return false; }), PlannerStatus::kApproximateSolution);
  ros::Publisher pub = ros::NodeHandle().advertise<sensor_msgs::PointCloud2>("/bad/points", 1);
  std::vector<Eigen::Vector3f> nan_pts(100, Eigen::Vector3f(NAN, 0.0f, 1.0f));
  for (int i = 0; i < 10; ++i) {
    pub.publish(cloudOf(nan_pts, "test_lidar"));   // NaN points
    pub.publish(cloudOf({}, "test_lidar"));        // empty
    pub.publish(cloudOf(nan_pts, "no_such_frame"));  // no transform
    ros::WallDuration(0.1).sleep();
  }
  EXPECT_EQ(planner->solve([] { return false; }), PlannerStatus::kApproximateSolution);
  EXPECT_GT(planner->plannerData().chosen_frontier_position.x(), 3.0);
}

TEST_F(OctomapPlugin, AClosedRoomIsExhausted) {
  ot::Scene room;  // 8 m x 8 m, walls 2 m high, no way out
  room.boxes.push_back({Eigen::Vector3d(-4.2, -4.2, 0), Eigen::Vector3d(4.2, -4.0, 2)});
  room.boxes.push_back({Eigen::Vector3d(-4.2, 4.0, 0), Eigen::Vector3d(4.2, 4.2, 2)});
  room.boxes.push_back({Eigen::Vector3d(-4.2, -4.2, 0), Eigen::Vector3d(-4.0, 4.2, 2)});
  room.boxes.push_back({Eigen::Vector3d(4.0, -4.2, 0), Eigen::Vector3d(4.2, 4.2, 2)});
  auto planner = fed("/room_planner", "/room/points", sensorFrame(room));
  PlanningProblem p;
  p.goal = {40.0, 0.0};
  planner->setProblem(p);
  EXPECT_EQ(planner->solve([] { return false; }), PlannerStatus::kExhausted);
  EXPECT_FALSE(planner->plannerData().has_chosen_frontier);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_octomap_plugin");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
