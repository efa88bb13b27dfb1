// rostest: ExploRFMNodelet with the tiny model turns three synthetic camera images into
// one VisionMaps message of the images' size; bad encodings, a corrupt model and models
// libtorch fails on (in the same manager) give no message, one error line and no crash.
#include <string>
#include <vector>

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
  std::vector<wildos_msgs::VisionMaps::ConstPtr> maps, bad_maps;
  ros::Subscriber sub = nh.subscribe<wildos_msgs::VisionMaps>(
      "vision_maps", 10, [this](const wildos_msgs::VisionMaps::ConstPtr& m) { maps.push_back(m); });
  ros::Subscriber bad_sub = nh.subscribe<wildos_msgs::VisionMaps>(
      "bad/vision_maps", 10, [this](const wildos_msgs::VisionMaps::ConstPtr& m) { bad_maps.push_back(m); });
  std::vector<rosgraph_msgs::Log> errors;  // error and fatal lines of the nodelets
  ros::Subscriber log_sub = nh.subscribe<rosgraph_msgs::Log>("/rosout", 100, [this](const rosgraph_msgs::Log::ConstPtr& l) {
    if (l->level >= rosgraph_msgs::Log::ERROR) errors.push_back(*l);
  });
  size_t errorsContaining(const std::string& text) const {
    size_t n = 0;
    for (const auto& l : errors) n += l.msg.find(text) != std::string::npos;
    return n;
  }

  Rig() {
    std::vector<geometry_msgs::TransformStamped> tfs;
    for (size_t i = 0; i < kCameras.size(); ++i) {
      images.push_back(nh.advertise<sensor_msgs::Image>(kCameras[i] + "/image_raw", 1));
      infos.push_back(nh.advertise<sensor_msgs::CameraInfo>(kCameras[i] + "/camera_info", 1, true));
      geometry_msgs::TransformStamped t;
      t.header.frame_id = "map";
      t.child_frame_id = kCameras[i] + "_optical";
      t.transform.translation.x = static_cast<double>(i);
      t.transform.translation.z = 1.5;
      t.transform.rotation.w = 1.0;
      tfs.push_back(t);
    }
    tf.sendTransform(tfs);
    for (int k = 0; k < 600 && !connected(); ++k) ros::WallDuration(0.05).sleep();  // up to 30 s: libtorch loads slowly on a busy machine
  }
  bool connected() const {
    for (const auto& p : images)
      if (p.getNumSubscribers() == 0) return false;
    return sub.getNumPublishers() > 0;
  }
  // Left red, front green, right blue (the tiny model: green = safe, blue = frontier).
  // only: one camera's image (and info), not the set.
  void publish(const ros::Time& stamp, const std::string& encoding = "rgb8", uint32_t info_width = kW,
               int only = -1) {
    const std::vector<std::vector<uint8_t>> colours{{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
    for (size_t i = 0; i < kCameras.size(); ++i) {
      if (only >= 0 && i != static_cast<size_t>(only)) continue;
      sensor_msgs::Image img;
      img.header.stamp = stamp;
      img.header.frame_id = kCameras[i] + "_optical";
      img.width = kW;
      img.height = kH;
      img.encoding = encoding;
      const int channels = encoding == "16UC1" ? 2 : 3;
      img.step = kW * channels;
      img.data.resize(img.step * kH);
      for (size_t p = 0; p < img.data.size(); ++p) img.data[p] = colours[i][p % channels];
      sensor_msgs::CameraInfo info;
      info.header = img.header;
      info.width = info_width;
      info.height = kH;
      info.K = {50, 0, kW / 2.0, 0, 50, kH / 2.0, 0, 0, 1};
      infos[i].publish(info);
      images[i].publish(img);
    }
  }
  // Spins until an error line containing `text` arrived or `seconds` passed.
  bool waitForLine(const std::string& text, double seconds) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::WallTime::now() < end && (text.empty() || errorsContaining(text) == 0)) {
      ros::spinOnce();
      ros::WallDuration(0.02).sleep();
    }
    return !text.empty() && errorsContaining(text) > 0;
  }
  // Valid sets, one a second, until one is answered (the infos are latched and TF static:
  // the first sets may come before them).
  wildos_msgs::VisionMaps::ConstPtr firstAnswer(int sets = 20) {
    wildos_msgs::VisionMaps::ConstPtr maps;
    for (int k = 0; k < sets && !maps; ++k) {
      const ros::Time stamp = ros::Time::now();
      publish(stamp);
      maps = waitFor(stamp, 1.0);
    }
    return maps;
  }
  // How many of `sets` valid sets are answered.
  size_t answered(int sets) {
    size_t n = 0;
    for (int k = 0; k < sets; ++k) {
      const ros::Time stamp = ros::Time::now();
      publish(stamp);
      n += waitFor(stamp, 1.0) != nullptr;
    }
    return n;
  }
  // Spins until a message for this stamp arrived or the wall-clock budget is spent.
  wildos_msgs::VisionMaps::ConstPtr waitFor(const ros::Time& stamp, double seconds) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::WallTime::now() < end) {
      ros::spinOnce();
      for (const auto& m : maps)
        if (m->header.stamp == stamp) return m;
      ros::WallDuration(0.02).sleep();
    }
    return nullptr;
  }
};

}  // namespace

TEST(ExploRFMNodelet, PublishesVisionMapsOfTheImageSizeForTheThreeCameras) {
  Rig rig;
  ASSERT_TRUE(rig.connected());
  const wildos_msgs::VisionMaps::ConstPtr maps = rig.firstAnswer();
  ASSERT_TRUE(maps);
  EXPECT_EQ(maps->header.frame_id, "map");
  EXPECT_EQ(maps->query, "red");
  ASSERT_EQ(maps->cameras.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    const auto& cam = maps->cameras[i];
    EXPECT_EQ(cam.camera_info.header.frame_id, kCameras[i] + "_optical");
    EXPECT_DOUBLE_EQ(cam.camera_pose.position.x, static_cast<double>(i));
    EXPECT_DOUBLE_EQ(cam.camera_pose.position.z, 1.5);
    for (const sensor_msgs::Image* img : {&cam.traversability, &cam.frontiers}) {
      EXPECT_EQ(img->encoding, "32FC1");
      EXPECT_EQ(img->width, kW);
      EXPECT_EQ(img->height, kH);
      EXPECT_EQ(img->data.size(), kW * kH * 4);
    }
    EXPECT_EQ(cam.object_mask.encoding, "mono8");
    ASSERT_EQ(cam.object_mask.data.size(), kW * kH);
  }
  const auto value = [](const sensor_msgs::Image& img) { return reinterpret_cast<const float*>(img.data.data())[0]; };
  EXPECT_GT(value(maps->cameras[1].traversability), 0.9f);  // green
  EXPECT_GT(value(maps->cameras[2].frontiers), 0.9f);       // blue
  EXPECT_EQ(maps->cameras[0].object_mask.data[0], 255);     // "red" on the red camera
  EXPECT_EQ(maps->cameras[1].object_mask.data[0], 0);
}

TEST(ExploRFMNodelet, GivesNoMapsForABadEncodingOrSizeAndKeepsRunning) {
  Rig rig;
  ASSERT_TRUE(rig.connected());
  rig.waitForLine("", 1.0);  // the manager's log lines reach /rosout's subscriber
  // Each bad set reaches the nodelet (its error line says so), and gives no maps.
  const ros::Time bad = ros::Time::now();
  rig.publish(bad, "16UC1");
  EXPECT_FALSE(rig.waitFor(bad, 2.0));
  EXPECT_TRUE(rig.waitForLine("encoding '16UC1' is not supported", 5.0)) << "the 16UC1 images never reached it";
  const ros::Time wrong_size = ros::Time::now();
  rig.publish(wrong_size, "rgb8", kW / 2);  // CameraInfo says another size
  EXPECT_FALSE(rig.waitFor(wrong_size, 2.0));
  EXPECT_TRUE(rig.waitForLine("image 96 x 64 but camera_info 48 x 64", 5.0))
      << "the images with a CameraInfo of another size never reached it";
  // Stamps past 2038 (ros::Duration overflows): the synchroniser once threw from inside
  // message_filters and ended the manager (found by the fuzzer, test/stack_fuzz.test).
  for (uint32_t sec : {4294967295u, 3000000000u}) {
    const ros::Time end_of_time(sec, 999999999);
    rig.publish(end_of_time);
    rig.publish(ros::Time(1.0));  // a stamp the synchroniser must subtract from it
    EXPECT_FALSE(rig.waitFor(end_of_time, 1.0));
  }
  EXPECT_TRUE(rig.waitForLine("is past 2038", 5.0));
  EXPECT_TRUE(rig.firstAnswer(10)) << "no vision maps after the bad images: did the nodelet die?";
  EXPECT_TRUE(rig.bad_maps.empty()) << "the nodelet with a corrupt model published";
}

TEST(ExploRFMNodelet, ASetFromTheFarFutureDoesNotHoldTheNextSetsBack) {
  // One camera set stamped a year ahead (before 2038): the synchroniser waited for the other
  // cameras to pass that stamp and the stack gave no vision maps again (the fuzzer's finding).
  Rig rig;
  ASSERT_TRUE(rig.connected());
  rig.waitForLine("", 1.0);
  ASSERT_TRUE(rig.firstAnswer());
  // The front camera's image a year ahead, the other two now.
  const ros::Time now = ros::Time::now(), ahead = now + ros::Duration(3.15e7);
  rig.publish(ahead, "rgb8", kW, 1);
  rig.publish(now, "rgb8", kW, 0);
  rig.publish(now, "rgb8", kW, 2);
  EXPECT_FALSE(rig.waitFor(ahead, 1.0));
  EXPECT_TRUE(rig.waitForLine("ahead of the clock", 5.0)) << "the set from the future never reached it";
  EXPECT_GE(rig.answered(5), 3u) << "valid sets after one from the future were not answered";
}

TEST(ExploRFMNodelet, StampsOutOfOrderOnOneCameraDoNotHoldTheNextSetsBack) {
  // The fuzzer's interleaving: one camera's images stamped backwards, ahead, zero, while the
  // others come in order; afterwards valid sets must be answered again.
  Rig rig;
  ASSERT_TRUE(rig.connected());
  ASSERT_TRUE(rig.firstAnswer());
  for (int k = 0; k < 30; ++k) {
    const ros::Time now = ros::Time::now();
    const double offsets[] = {-3.0, 30.0, -0.5, 0.05, -100.0, 2.0};
    for (int c = 0; c < 3; ++c) {
      const double off = c == k % 3 ? offsets[k % 6] : 0.0;
      rig.publish(k % 7 == 0 && c == 0 ? ros::Time(0, 1) : now + ros::Duration(off), "rgb8", kW, c);
    }
    ros::WallDuration(0.03).sleep();
  }
  ros::WallDuration(1.0).sleep();
  EXPECT_GE(rig.answered(8), 4u) << "valid sets after stamps out of order were not answered";
}

TEST(ExploRFMNodelet, OutlivesModelsLibtorchFailsOnAndSaysSoOnce) {
  Rig rig;
  ASSERT_TRUE(rig.connected());
  // Sets for 6 s: each makes the 64 px model fail (the frames are 96 wide); the good nodelet in the
  // same manager must keep publishing (a crash of the manager, at load or on a frame, ends both).
  int sets = 0, answered = 0;
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(6.0);
  while (ros::WallTime::now() < end) {
    const ros::Time stamp = ros::Time::now();
    rig.publish(stamp);
    ++sets;
    answered += rig.waitFor(stamp, 1.0) != nullptr;
    ros::WallDuration(0.3).sleep();
  }
  EXPECT_GE(answered, sets - 2) << "the manager stopped answering: did a libtorch error escape?";
  EXPECT_TRUE(rig.bad_maps.empty()) << "a nodelet with a faulty model published";
  // Throttled to one line per kind of fault in 5 s, though every set failed: 6 s hold one or two.
  const size_t lines = rig.errorsContaining("must match the existing size (64)");
  EXPECT_GE(lines, 1u);
  EXPECT_LE(lines, 2u);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_explorfm_nodelet");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
