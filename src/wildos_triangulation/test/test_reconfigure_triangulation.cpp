// rostest (reconfigure_triangulation.test): the triangulation tuned while it runs. Views of a
// board 12 m ahead, a camera 1.5 m further along each time: with min_inlier_views tuned to 6,
// four views (which publish a goal at the shipped 3) publish none; tuned back to 3, the fifth
// view publishes it (at 6 it would not). min_inlier_views 0 and an unknown estimator are
// refused: the server answers with the values in force.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <dynamic_reconfigure/Reconfigure.h>
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <wildos_msgs/VisionMaps.h>

namespace {

constexpr uint32_t kW = 320, kH = 240;
const Eigen::Vector3d kBoard(3.0, 12.0, 1.0);

Eigen::Matrix3d K() {
  Eigen::Matrix3d k;
  k << 200, 0, 159.5, 0, 200, 119.5, 0, 0, 1;
  return k;
}

// A camera at (x, 0, 1) looking along world +y (optical x = world x, y = -world z), its mask
// the pixel box of a 2 m x 2 m board facing it at kBoard.
wildos_msgs::CameraVisionMaps view(double x) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  T.translation() = Eigen::Vector3d(x, 0, 1);
  wildos_msgs::CameraVisionMaps c;
  c.camera_info.header.frame_id = "camera_test_optical";
  c.camera_info.width = kW;
  c.camera_info.height = kH;
  for (int i = 0; i < 9; ++i) c.camera_info.K[i] = K()(i / 3, i % 3);
  const Eigen::Quaterniond q(T.rotation());
  c.camera_pose.position.x = x;
  c.camera_pose.position.z = 1.0;
  c.camera_pose.orientation.x = q.x();
  c.camera_pose.orientation.y = q.y();
  c.camera_pose.orientation.z = q.z();
  c.camera_pose.orientation.w = q.w();
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (double dx : {-1.0, 1.0})
    for (double dz : {-1.0, 1.0}) {
      const Eigen::Vector3d p = K() * (T.inverse() * (kBoard + Eigen::Vector3d(dx, 0, dz)));
      lo = lo.cwiseMin(p.head<2>() / p.z());
      hi = hi.cwiseMax(p.head<2>() / p.z());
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

class ReconfigureTriangulation : public ::testing::Test {
 protected:
  void SetUp() override {
    maps_pub_ = nh_.advertise<wildos_msgs::VisionMaps>("vision_maps", 10);
    goal_sub_ = nh_.subscribe<geometry_msgs::PoseStamped>(
        "goal_estimate", 10, [this](const geometry_msgs::PoseStamped::ConstPtr& g) { goal_ = g; });
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
    while (ros::ok() && maps_pub_.getNumSubscribers() == 0 && ros::WallTime::now() < deadline)
      ros::WallDuration(0.05).sleep();
    ASSERT_TRUE(ros::service::waitForService("/triangulation/set_parameters", ros::Duration(20.0)));
  }
  void send(double x) {
    stamp_ += ros::Duration(1.0);
    wildos_msgs::VisionMaps m;
    m.header.stamp = stamp_;
    m.header.frame_id = "map";
    m.query = "sign";
    m.cameras = {view(x)};
    maps_pub_.publish(m);
    spin(0.4);
  }
  void spin(double s) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(s);
    while (ros::ok() && ros::WallTime::now() < end) {
      ros::spinOnce();
      ros::WallDuration(0.005).sleep();
    }
  }
  ros::NodeHandle nh_;
  ros::Publisher maps_pub_;
  ros::Subscriber goal_sub_;
  geometry_msgs::PoseStamped::ConstPtr goal_;
  ros::Time stamp_ = ros::Time(100.0);
};

dynamic_reconfigure::Config call(const dynamic_reconfigure::Config& change) {
  dynamic_reconfigure::Reconfigure srv;
  srv.request.config = change;
  EXPECT_TRUE(ros::service::call("/triangulation/set_parameters", srv));
  return srv.response.config;
}

int setInt(const std::string& name, int value) {
  dynamic_reconfigure::Config c;
  dynamic_reconfigure::IntParameter p;
  p.name = name;
  p.value = value;
  c.ints.push_back(p);
  for (const auto& i : call(c).ints)
    if (i.name == name) return i.value;
  return -1000;
}

std::string setString(const std::string& name, const std::string& value) {
  dynamic_reconfigure::Config c;
  dynamic_reconfigure::StrParameter p;
  p.name = name;
  p.value = value;
  c.strs.push_back(p);
  for (const auto& s : call(c).strs)
    if (s.name == name) return s.value;
  return "";
}

TEST_F(ReconfigureTriangulation, MinInlierViewsTunedLiveDecidesTheNextGoalAndBadValuesAreRefused) {
  EXPECT_EQ(setInt("min_inlier_views", 6), 6);
  for (double x : {0.0, 1.5, 3.0, 4.5}) send(x);
  EXPECT_FALSE(goal_) << "4 inlier views published a goal with min_inlier_views 6";

  EXPECT_EQ(setInt("min_inlier_views", 0), 6);  // refused: the value in force comes back
  int in_force = 0;
  EXPECT_TRUE(ros::param::get("/triangulation/min_inlier_views", in_force));
  EXPECT_EQ(in_force, 6);
  EXPECT_EQ(setString("estimator", "median"), "robust");

  EXPECT_EQ(setInt("min_inlier_views", 3), 3);
  send(6.0);  // the fifth view: at 6 still no goal, at 3 the goal
  ASSERT_TRUE(goal_);
  EXPECT_NEAR(goal_->pose.position.x, kBoard.x(), 1.0);
  EXPECT_NEAR(goal_->pose.position.y, kBoard.y(), 2.0);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_reconfigure_triangulation");
  return RUN_ALL_TESTS();
}
