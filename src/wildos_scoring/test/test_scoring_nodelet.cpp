// rostest: the scoring nodelet scores new vision maps, carries on after the clock jumps
// back (one warning), and instances with an unusable frontier_opening refuse with one line
// instead of ending the manager.
#include <cstring>
#include <string>
#include <vector>

#include <algorithm>

#include <gtest/gtest.h>
#include <nodelet/NodeletList.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/Image.h>
#include <wildos_msgs/NavGraph.h>
#include <wildos_msgs/ScoredNavGraph.h>
#include <wildos_msgs/VisionMaps.h>

namespace {

constexpr uint32_t kW = 600, kH = 200;

sensor_msgs::Image floatImage(float value) {
  sensor_msgs::Image img;
  img.width = kW;
  img.height = kH;
  img.encoding = "32FC1";
  img.step = kW * sizeof(float);
  img.data.resize(img.step * kH);
  const std::vector<float> values(kW * kH, value);
  std::memcpy(img.data.data(), values.data(), img.data.size());
  return img;
}

// One camera 0.7 m up looking along +x, traversable everywhere, frontiers everywhere.
wildos_msgs::VisionMaps visionMaps(const ros::Time& stamp) {
  wildos_msgs::VisionMaps msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = "map";
  wildos_msgs::CameraVisionMaps c;
  c.camera_info.header = msg.header;
  c.camera_info.header.frame_id = "camera_front_optical";
  c.camera_info.width = kW;
  c.camera_info.height = kH;
  c.camera_info.K = {300, 0, kW / 2.0 - 0.5, 0, 300, kH / 2.0 - 0.5, 0, 0, 1};
  c.camera_pose.position.z = 0.7;
  c.camera_pose.orientation.x = -0.5;
  c.camera_pose.orientation.y = 0.5;
  c.camera_pose.orientation.z = -0.5;
  c.camera_pose.orientation.w = 0.5;
  c.traversability = floatImage(1.0f);
  c.frontiers = floatImage(0.9f);
  msg.cameras.push_back(c);
  return msg;
}

// The robot at the origin, a frontier node 5 m ahead.
wildos_msgs::NavGraph graph(const ros::Time& stamp) {
  wildos_msgs::NavGraph g;
  g.header.stamp = stamp;
  g.header.frame_id = "map";
  for (uint32_t i = 0; i < 2; ++i) {
    wildos_msgs::NavGraphNode n;
    n.id = i;
    n.position.x = 5.0 * i;
    n.free_radius = 2.0f;
    n.explored_radius = 3.0f;
    n.is_frontier = i == 1;
    if (n.is_frontier) {
      geometry_msgs::Point32 p;
      p.x = 8.5f;
      n.frontier_points.push_back(p);
    }
    g.nodes.push_back(n);
  }
  wildos_msgs::NavGraphEdge e;
  e.source = 0;
  e.target = 1;
  e.cost = 5.0f;
  g.edges.push_back(e);
  return g;
}

struct Rig {
  ros::NodeHandle nh;
  ros::Publisher vision_pub = nh.advertise<wildos_msgs::VisionMaps>("vision_maps", 1);
  ros::Publisher graph_pub = nh.advertise<wildos_msgs::NavGraph>("nav_graph", 1);
  std::vector<wildos_msgs::ScoredNavGraph::ConstPtr> scored;
  std::vector<ros::Time> overlays;  // stamps of scoring/overlay_0: published when the maps were used
  std::vector<std::string> lines;   // warnings and errors of the nodelets
  ros::Subscriber scored_sub = nh.subscribe<wildos_msgs::ScoredNavGraph>(
      "scored_nav_graph", 10, [this](const wildos_msgs::ScoredNavGraph::ConstPtr& s) { scored.push_back(s); });
  ros::Subscriber overlay_sub = nh.subscribe<sensor_msgs::Image>(
      "scoring/overlay_0", 10, [this](const sensor_msgs::Image::ConstPtr& i) { overlays.push_back(i->header.stamp); });
  ros::Subscriber log_sub = nh.subscribe<rosgraph_msgs::Log>("/rosout", 100, [this](const rosgraph_msgs::Log::ConstPtr& l) {
    if (l->level >= rosgraph_msgs::Log::WARN) lines.push_back(l->msg);
  });

  Rig() {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(20.0);
    while (ros::WallTime::now() < end && !connected()) spin(0.05);
    spin(0.5);  // the /rosout connections
  }
  bool connected() const {
    // Nodelets of one manager share one connection per topic.
    return vision_pub.getNumSubscribers() > 0 && graph_pub.getNumSubscribers() > 0 &&
           scored_sub.getNumPublishers() > 0 && overlay_sub.getNumPublishers() > 0;
  }
  void spin(double seconds) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::WallTime::now() < end) {
      ros::spinOnce();
      ros::WallDuration(0.01).sleep();
    }
  }
  // Vision maps at `vision`, then a graph 0.1 s later; true when the graph's scored answer came.
  bool step(double vision) {
    vision_pub.publish(visionMaps(ros::Time(vision)));
    spin(0.3);
    const ros::Time g(vision + 0.1);
    graph_pub.publish(graph(g));
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(5.0);
    while (ros::WallTime::now() < end) {
      spin(0.02);
      for (const auto& s : scored)
        if (s->graph.header.stamp == g) {
          spin(0.2);  // the overlay went out just before it
          return true;
        }
    }
    return false;
  }
  bool overlayAt(double stamp) const {
    for (const ros::Time& t : overlays)
      if (t == ros::Time(stamp)) return true;
    return false;
  }
  size_t linesContaining(const std::string& text) const {
    size_t n = 0;
    for (const auto& l : lines) n += l.find(text) != std::string::npos;
    return n;
  }
};

}  // namespace

TEST(ScoringNodelet, CarriesOnAfterTheClockJumpsBackAndOutlivesBadOpenings) {
  Rig rig;
  ASSERT_TRUE(rig.connected());
  ASSERT_TRUE(rig.step(1000.0));
  EXPECT_TRUE(rig.overlayAt(1000.1)) << "the first vision maps were not used";
  ASSERT_TRUE(rig.step(1001.0));
  EXPECT_TRUE(rig.overlayAt(1001.1));
  // A bag starts again: maps and graphs from 10 s on. They must be used, not taken for old.
  ASSERT_TRUE(rig.step(10.0)) << "the manager stopped answering";
  EXPECT_TRUE(rig.overlayAt(10.1)) << "vision maps after the clock jumped back were not used";
  ASSERT_TRUE(rig.step(11.0));
  EXPECT_TRUE(rig.overlayAt(11.1));
  EXPECT_EQ(rig.linesContaining("the clock jumped back"), 2u);  // one from each scoring instance
  // Stamps past 2038, where ros::Duration overflows: a graph so stamped against good vision
  // maps once threw out of the callback and ended the manager (found by the fuzzer).
  rig.vision_pub.publish(visionMaps(ros::Time(12.0)));
  rig.spin(0.3);
  rig.graph_pub.publish(graph(ros::Time(4294967295u, 0)));
  rig.spin(0.5);
  rig.vision_pub.publish(visionMaps(ros::Time(4294967295u, 0)));  // refused with a line
  rig.spin(0.5);
  ASSERT_TRUE(rig.step(13.0)) << "the manager stopped answering after stamps past 2038";
  EXPECT_TRUE(rig.overlayAt(13.1));
  EXPECT_GE(rig.linesContaining("past 2038"), 1u);
  // The instance whose opening is wider than 255 px for these images says so, throttled to
  // a line in 5 s though every graph met it (the steps take a few seconds).
  const size_t wide = rig.linesContaining("cannot score 600 px wide images");
  EXPECT_GE(wide, 1u);
  EXPECT_LE(wide, 2u);
  // The instance whose opening is no fraction was loaded (the manager lists it) and refused
  // to run: it never advertised its output, so no input could reach a scorer of it.
  nodelet::NodeletList list;
  ASSERT_TRUE(ros::service::call("/manager/list", list));
  const auto& loaded = list.response.nodelets;
  EXPECT_NE(std::find(loaded.begin(), loaded.end(), "/scoring_bad"), loaded.end());
  EXPECT_NE(std::find(loaded.begin(), loaded.end(), "/scoring_wide"), loaded.end());
  ros::master::V_TopicInfo topics;
  ASSERT_TRUE(ros::master::getTopics(topics));
  const auto advertised = [&](const std::string& name) {
    return std::any_of(topics.begin(), topics.end(), [&](const ros::master::TopicInfo& t) { return t.name == name; });
  };
  EXPECT_TRUE(advertised("/wide/scored_nav_graph"));
  EXPECT_FALSE(advertised("/bad/scored_nav_graph")) << "the instance with frontier_opening 7 runs";
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_scoring_nodelet");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
