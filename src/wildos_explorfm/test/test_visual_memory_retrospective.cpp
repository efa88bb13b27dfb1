// rostest: the visual memory answers a second query without driving. The robot drives
// 20 m past a red object while searching for "blue" (nothing blue is there: no goal);
// then it stands still, no camera image comes any more, and the query "red" gets a goal
// estimate at once, from the memory (source "memory"), at the object, through the
// triangulation nodelet (the one publisher of goal_estimate).
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/String.h>
#include <tf2_ros/transform_broadcaster.h>
#include <wildos_msgs/MemoryViews.h>
#include <wildos_msgs/NavGraph.h>
#include <wildos_msgs/VisionMaps.h>

namespace {

const std::vector<std::string> kCameras{"camera_left", "camera_front", "camera_right"};
constexpr uint32_t kW = 96, kH = 64;
// The principal point at the centre of patch (3, 2) of the 16 px grid: an object on the
// optical axis fills that patch exactly.
constexpr double kF = 48.0, kCx = 55.5, kCy = 39.5;
const Eigen::Vector3d kObject(9.0, 20.0, 1.5);

// Optical frame (z forward, x right, y down) looking along `forward` (horizontal).
Eigen::Quaterniond lookAlong(const Eigen::Vector3d& forward) {
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Matrix3d R;
  R << x, z.cross(x), z;
  return Eigen::Quaterniond(R);
}

struct Rig {
  ros::NodeHandle nh;
  std::vector<ros::Publisher> images, infos;
  ros::Publisher graph = nh.advertise<wildos_msgs::NavGraph>("nav_graph", 1, true);
  ros::Publisher query = nh.advertise<std_msgs::String>("query", 1, true);
  tf2_ros::TransformBroadcaster tf;
  std::vector<wildos_msgs::VisionMaps::ConstPtr> maps;
  std::vector<wildos_msgs::MemoryViews::ConstPtr> memory;
  std::vector<geometry_msgs::PoseStamped::ConstPtr> goals;
  std::vector<std::string> sources;
  ros::Subscriber maps_sub = nh.subscribe<wildos_msgs::VisionMaps>(
      "vision_maps", 10, [this](const wildos_msgs::VisionMaps::ConstPtr& m) { maps.push_back(m); });
  ros::Subscriber memory_sub = nh.subscribe<wildos_msgs::MemoryViews>(
      "memory/views", 10, [this](const wildos_msgs::MemoryViews::ConstPtr& m) { memory.push_back(m); });
  ros::Subscriber goal_sub = nh.subscribe<geometry_msgs::PoseStamped>(
      "goal_estimate", 10, [this](const geometry_msgs::PoseStamped::ConstPtr& m) { goals.push_back(m); });
  ros::Subscriber source_sub = nh.subscribe<std_msgs::String>(
      "goal_estimate/source", 10, [this](const std_msgs::String::ConstPtr& m) { sources.push_back(m->data); });

  Rig() {
    for (const auto& c : kCameras) {
      images.push_back(nh.advertise<sensor_msgs::Image>(c + "/image_raw", 3));
      infos.push_back(nh.advertise<sensor_msgs::CameraInfo>(c + "/camera_info", 1, true));
    }
    for (int k = 0; k < 600 && !connected(); ++k) ros::WallDuration(0.05).sleep();  // libtorch loads slowly
  }
  bool connected() const {
    for (const auto& p : images)
      if (p.getNumSubscribers() == 0) return false;
    return maps_sub.getNumPublishers() > 0 && memory_sub.getNumPublishers() > 0 && goal_sub.getNumPublishers() > 0 &&
           source_sub.getNumPublishers() > 0 && query.getNumSubscribers() > 0 && graph.getNumSubscribers() > 0;
  }
  void spinFor(double seconds) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::WallTime::now() < end) {
      ros::spinOnce();
      ros::WallDuration(0.01).sleep();
    }
  }
  void say(const std::string& q) {
    std_msgs::String s;
    s.data = q;
    query.publish(s);
  }
  // The robot at (x, 0): node x/2 of the graph; the left camera keeps the object on its
  // axis (in its patch (3, 2), painted red), the others look ahead and right at grass.
  void step(double x, const ros::Time& stamp) {
    wildos_msgs::NavGraph g;
    g.header.stamp = stamp;
    g.header.frame_id = "map";
    g.has_nearest_node = true;
    g.nearest_node_id = static_cast<uint32_t>(x / 2.0);
    graph.publish(g);
    const Eigen::Vector3d cam(x, 0.0, 1.5);
    const std::vector<Eigen::Vector3d> forward{kObject - cam, Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY()};
    std::vector<geometry_msgs::TransformStamped> tfs;
    for (size_t i = 0; i < kCameras.size(); ++i) {
      geometry_msgs::TransformStamped t;
      t.header.stamp = stamp;
      t.header.frame_id = "map";
      t.child_frame_id = kCameras[i] + "_optical";
      t.transform.translation.x = cam.x();
      t.transform.translation.y = cam.y();
      t.transform.translation.z = cam.z();
      Eigen::Vector3d f = forward[i];
      f.z() = 0.0;  // level cameras: the object is at their height
      const Eigen::Quaterniond q = lookAlong(f);
      t.transform.rotation.w = q.w();
      t.transform.rotation.x = q.x();
      t.transform.rotation.y = q.y();
      t.transform.rotation.z = q.z();
      tfs.push_back(t);
    }
    tf.sendTransform(tfs);
    spinFor(0.1);  // the poses first: ExploRFM looks them up without waiting
    for (size_t i = 0; i < kCameras.size(); ++i) {
      sensor_msgs::Image img;
      img.header.stamp = stamp;
      img.header.frame_id = kCameras[i] + "_optical";
      img.width = kW;
      img.height = kH;
      img.encoding = "rgb8";
      img.step = kW * 3;
      img.data.resize(img.step * kH);
      for (uint32_t v = 0; v < kH; ++v)
        for (uint32_t u = 0; u < kW; ++u) {
          const bool object = i == 0 && u >= 48 && u < 64 && v >= 32 && v < 48;
          uint8_t* p = &img.data[v * img.step + 3 * u];
          p[0] = object ? 230 : 70;  // red on grass (green): far apart in the tiny model's space
          p[1] = object ? 25 : 180;
          p[2] = object ? 25 : 70;
        }
      sensor_msgs::CameraInfo info;
      info.header = img.header;
      info.width = kW;
      info.height = kH;
      info.K = {kF, 0, kCx, 0, kF, kCy, 0, 0, 1};
      infos[i].publish(info);
      images[i].publish(img);
    }
  }
  size_t mapsFor(const ros::Time& stamp, double seconds) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::WallTime::now() < end) {
      ros::spinOnce();
      for (const auto& m : maps)
        if (m->header.stamp == stamp) return 1;
      ros::WallDuration(0.01).sleep();
    }
    return 0;
  }
};

}  // namespace

TEST(VisualMemoryRetrospective, AnswersASecondQueryFromMemoryWithoutDriving) {
  Rig rig;
  ASSERT_TRUE(rig.connected());
  rig.say("blue");
  rig.spinFor(0.5);
  size_t processed = 0;
  for (int k = 0; k <= 10; ++k) {  // x = 0 .. 20 m
    const ros::Time stamp = ros::Time::now();
    rig.step(2.0 * k, stamp);
    processed += rig.mapsFor(stamp, 5.0);
  }
  ASSERT_GE(processed, 8u) << "ExploRFM processed too few camera sets";
  rig.spinFor(0.5);
  EXPECT_TRUE(rig.goals.empty()) << "nothing blue was seen: no goal during the drive";
  EXPECT_EQ(rig.maps.back()->query, "blue");

  // Standing still, no camera: the second query.
  const size_t maps_before = rig.maps.size();
  rig.say("red");
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(10.0);
  while (ros::WallTime::now() < end && rig.goals.empty()) rig.spinFor(0.05);
  EXPECT_EQ(rig.maps.size(), maps_before) << "no vision maps: the answer comes from memory alone";
  ASSERT_EQ(rig.memory.size(), 2u);  // the empty answer to "blue", then "red"'s
  EXPECT_TRUE(rig.memory[0]->origins.empty());
  const wildos_msgs::MemoryViews red = *rig.memory[1];
  EXPECT_EQ(red.query, "red");
  EXPECT_GE(red.origins.size(), 3u);
  ASSERT_FALSE(rig.goals.empty()) << "no goal estimate from the memory";
  ASSERT_FALSE(rig.sources.empty());
  EXPECT_EQ(rig.sources.back(), "memory");
  const auto& p = rig.goals.back()->pose.position;
  EXPECT_NEAR(p.x, kObject.x(), 0.5);
  EXPECT_NEAR(p.y, kObject.y(), 0.5);
  EXPECT_NEAR(p.z, kObject.z(), 0.5);
  const auto& c = red.candidate;  // the memory's own estimate: the same
  EXPECT_NEAR(c.x, p.x, 0.05);
  EXPECT_NEAR(c.y, p.y, 0.05);

  // Malformed memory views (for the same query: no reset) are refused with a line; the goal stays.
  ros::Publisher bad = rig.nh.advertise<wildos_msgs::MemoryViews>("memory/views", 3);
  for (int k = 0; k < 100 && bad.getNumSubscribers() < 2; ++k) rig.spinFor(0.05);  // us and the triangulation
  wildos_msgs::MemoryViews sizes = red;
  sizes.stamps.pop_back();  // one stamp short
  bad.publish(sizes);
  wildos_msgs::MemoryViews nan = red;
  for (auto& d : nan.directions) d.x = std::numeric_limits<double>::quiet_NaN();
  bad.publish(nan);
  wildos_msgs::MemoryViews frame = red;
  frame.header.frame_id = "odom";
  bad.publish(frame);
  const size_t goals_before = rig.goals.size(), sources_before = rig.sources.size();
  rig.spinFor(1.0);
  EXPECT_EQ(rig.goals.size(), goals_before);
  EXPECT_EQ(rig.sources.size(), sources_before);

  // A query nothing in memory matches: an empty answer, and the goal is dropped at once.
  rig.say("blue");
  rig.spinFor(1.0);
  ASSERT_FALSE(rig.memory.empty());
  EXPECT_EQ(rig.memory.back()->query, "blue");
  EXPECT_TRUE(rig.memory.back()->origins.empty());
  ASSERT_FALSE(rig.sources.empty());
  EXPECT_EQ(rig.sources.back(), "none");
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_visual_memory_retrospective");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
