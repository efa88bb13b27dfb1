// rostest (reconfigure_explorfm.test): ExploRFM's tau_sim tuned while it runs. The tiny model's
// text features are a patch's colour around grey; "red" is (1, -1, -1). An orange camera
// (255, 128, 0) is at cosine 0.82 to it: masked at the model's tau_sim 0.5, not at 0.9. A
// change through ~set_parameters applies from the next camera set; tau_sim 1.5 is refused, the
// server answers with the threshold in force and the masks keep it.
#include <limits>
#include <string>
#include <vector>

#include <dynamic_reconfigure/Reconfigure.h>
#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <wildos_msgs/VisionMaps.h>

namespace {

const std::vector<std::string> kCameras{"camera_left", "camera_front", "camera_right"};
constexpr uint32_t kW = 96, kH = 64;

struct Rig {
  ros::NodeHandle nh;
  std::vector<ros::Publisher> images, infos;
  tf2_ros::StaticTransformBroadcaster tf;
  std::vector<wildos_msgs::VisionMaps::ConstPtr> maps;
  ros::Subscriber sub = nh.subscribe<wildos_msgs::VisionMaps>(
      "vision_maps", 10, [this](const wildos_msgs::VisionMaps::ConstPtr& m) { maps.push_back(m); });
  std::vector<rosgraph_msgs::Log> lines;
  ros::Subscriber log_sub = nh.subscribe<rosgraph_msgs::Log>(
      "/rosout", 100, [this](const rosgraph_msgs::Log::ConstPtr& l) { lines.push_back(*l); });

  Rig() {
    std::vector<geometry_msgs::TransformStamped> tfs;
    for (size_t i = 0; i < kCameras.size(); ++i) {
      images.push_back(nh.advertise<sensor_msgs::Image>(kCameras[i] + "/image_raw", 1));
      infos.push_back(nh.advertise<sensor_msgs::CameraInfo>(kCameras[i] + "/camera_info", 1, true));
      geometry_msgs::TransformStamped t;
      t.header.frame_id = "map";
      t.child_frame_id = kCameras[i] + "_optical";
      t.transform.translation.x = static_cast<double>(i);
      t.transform.rotation.w = 1.0;
      tfs.push_back(t);
    }
    tf.sendTransform(tfs);
    for (int k = 0; k < 600 && !connected(); ++k) ros::WallDuration(0.05).sleep();  // libtorch loads slowly
  }
  bool connected() const {
    for (const auto& p : images)
      if (p.getNumSubscribers() == 0) return false;
    return sub.getNumPublishers() > 0;
  }
  // Left orange, front green, right blue.
  void publish(const ros::Time& stamp) {
    const std::vector<std::vector<uint8_t>> colours{{255, 128, 0}, {0, 255, 0}, {0, 0, 255}};
    for (size_t i = 0; i < kCameras.size(); ++i) {
      sensor_msgs::Image img;
      img.header.stamp = stamp;
      img.header.frame_id = kCameras[i] + "_optical";
      img.width = kW;
      img.height = kH;
      img.encoding = "rgb8";
      img.step = kW * 3;
      img.data.resize(img.step * kH);
      for (size_t p = 0; p < img.data.size(); ++p) img.data[p] = colours[i][p % 3];
      sensor_msgs::CameraInfo info;
      info.header = img.header;
      info.width = kW;
      info.height = kH;
      info.K = {50, 0, kW / 2.0, 0, 50, kH / 2.0, 0, 0, 1};
      infos[i].publish(info);
      images[i].publish(img);
    }
  }
  // The maps of a camera set published now (a few tries while the latched infos arrive).
  wildos_msgs::VisionMaps::ConstPtr nextMaps() {
    for (int k = 0; k < 20; ++k) {
      const ros::Time stamp = ros::Time::now();
      publish(stamp);
      const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(1.5);
      while (ros::WallTime::now() < end) {
        ros::spinOnce();
        for (const auto& m : maps)
          if (m->header.stamp == stamp) return m;
        ros::WallDuration(0.02).sleep();
      }
    }
    return nullptr;
  }
  size_t linesContaining(uint8_t level, const std::string& text) {
    ros::spinOnce();
    size_t n = 0;
    for (const auto& l : lines) n += l.level == level && l.msg.find(text) != std::string::npos;
    return n;
  }
  bool waitForLine(uint8_t level, const std::string& text) {
    for (int k = 0; k < 200 && linesContaining(level, text) == 0; ++k) ros::WallDuration(0.05).sleep();
    return linesContaining(level, text) > 0;
  }
};

// ~set_parameters with one double; the value the server answers with (NaN without it).
double setDouble(const std::string& name, double value) {
  dynamic_reconfigure::Reconfigure srv;
  dynamic_reconfigure::DoubleParameter p;
  p.name = name;
  p.value = value;
  srv.request.config.doubles.push_back(p);
  EXPECT_TRUE(ros::service::waitForService("/explorfm/set_parameters", ros::Duration(30.0)));
  EXPECT_TRUE(ros::service::call("/explorfm/set_parameters", srv));
  for (const auto& d : srv.response.config.doubles)
    if (d.name == name) return d.value;
  return std::numeric_limits<double>::quiet_NaN();
}

uint8_t leftMask(const wildos_msgs::VisionMaps& maps) { return maps.cameras.at(0).object_mask.data.at(0); }

TEST(ExploRFMReconfigure, TauSimTunedLiveMovesTheNextMasksAndABadOneIsRefused) {
  Rig rig;
  ASSERT_TRUE(rig.connected());
  wildos_msgs::VisionMaps::ConstPtr maps = rig.nextMaps();
  ASSERT_TRUE(maps);
  ASSERT_EQ(maps->cameras.size(), 3u);
  EXPECT_EQ(leftMask(*maps), 255);  // cosine 0.82 > the model's tau_sim 0.5
  EXPECT_EQ(maps->cameras[1].object_mask.data.at(0), 0);

  EXPECT_EQ(setDouble("tau_sim", 0.9), 0.9);
  ASSERT_TRUE(maps = rig.nextMaps());
  EXPECT_EQ(leftMask(*maps), 0);  // 0.82 < 0.9
  EXPECT_TRUE(rig.waitForLine(rosgraph_msgs::Log::INFO, "reconfigured: tau_sim -1 -> 0.9"));

  EXPECT_EQ(setDouble("tau_sim", 1.5), 0.9);  // refused: the server answers with the value in force
  EXPECT_TRUE(rig.waitForLine(rosgraph_msgs::Log::ERROR, "tau_sim must be below 1"));
  double param = 0.0;
  EXPECT_TRUE(ros::param::get("/explorfm/tau_sim", param));
  EXPECT_EQ(param, 0.9);
  ASSERT_TRUE(maps = rig.nextMaps());
  EXPECT_EQ(leftMask(*maps), 0);

  EXPECT_EQ(setDouble("tau_sim", 0.7), 0.7);
  ASSERT_TRUE(maps = rig.nextMaps());
  EXPECT_EQ(leftMask(*maps), 255);
  EXPECT_EQ(rig.linesContaining(rosgraph_msgs::Log::ERROR, "reconfigure refused"), 1u);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_explorfm_reconfigure_node");
  return RUN_ALL_TESTS();
}
