// Seeded generators of the stack's input messages for the fuzzer (test_stack_fuzz.cpp):
// each draws a valid message or one of its type's faults (truncated data, wrong sizes and
// steps, zero or huge dimensions with small data, NaN/Inf, wrong encodings, unknown frames,
// stamps backwards, far ahead or at the end of ros::Time). The same seed gives the same
// sequence of messages. Nothing here allocates more than a few hundred kB.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>
#include <wildos_msgs/NavGraph.h>
#include <wildos_msgs/ScoredNavGraph.h>
#include <wildos_msgs/VisionMaps.h>

#include "wildos_core/synthetic/synthetic_scene.h"

namespace wildos_test {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The stack's frames in the fuzz test: map -> odom -> base_link -> the cameras' optical frames.
inline const std::vector<std::string>& cameraNames() {
  static const std::vector<std::string> names{"camera_left", "camera_front", "camera_right"};
  return names;
}
constexpr uint32_t kCameraWidth = 160, kCameraHeight = 128;  // ExploRFM's stride (16) divides both
constexpr uint32_t kMapWidth = 160, kMapHeight = 64;         // the vision maps the fuzzer sends

class FuzzRandom {
 public:
  explicit FuzzRandom(uint32_t seed) : rng_(seed) {}
  // A fault index in [0, faults), or -1 (valid) with probability p_valid.
  int fault(int faults, double p_valid = 0.35) {
    if (uniform() < p_valid) return -1;
    return static_cast<int>(rng_() % static_cast<uint32_t>(faults));
  }
  double uniform(double lo = 0.0, double hi = 1.0) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  uint32_t below(uint32_t n) { return n == 0 ? 0 : rng_() % n; }
  // A stamp fault: backwards, far ahead, zero, or (with end_of_time) past 2038, where a
  // duration to an ordinary stamp overflows and roscpp throws.
  ros::Time badStamp(const ros::Time& now, bool end_of_time = true) {
    switch (below(end_of_time ? 4 : 3)) {
      case 0: return ros::Time(std::max(1.0, now.toSec() - 1000.0 * (1 + below(100))));
      case 1: return ros::Time(now.toSec() + 1e6 * (1 + below(1000)));
      case 2: return ros::Time();
      default: return ros::Time(std::numeric_limits<uint32_t>::max(), 999999999);
    }
  }
  double badNumber() {
    const double values[] = {kNaN, kInf, -kInf, 1e300, -1e300, 1e12};
    return values[below(6)];
  }
  std::string unknownFrame() {
    const char* frames[] = {"nowhere", "", "fuzz_a", "fuzz_b", "/map", "map/../odom", "\xff\xfe"};
    return frames[below(7)];
  }

 private:
  std::mt19937 rng_;
};

// ---------------------------------------------------------------- OccupancyGrid (local_map)

// The synthetic scene's local map around (x, 0), in odom (identity to map).
inline nav_msgs::OccupancyGrid localMap(const wildos::SyntheticScene& scene, double x, const ros::Time& stamp) {
  const wildos::LocalMap m = scene.sense({x, 0.0}, wildos::LocalMapSensor{});
  nav_msgs::OccupancyGrid grid;
  grid.header.stamp = stamp;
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

inline nav_msgs::OccupancyGrid fuzzLocalMap(FuzzRandom& r, const wildos::SyntheticScene& scene, double x,
                                            const ros::Time& now) {
  nav_msgs::OccupancyGrid g = localMap(scene, x, now);
  switch (r.fault(12)) {
    case -1: break;
    case 0: g.data.resize(r.below(static_cast<uint32_t>(g.data.size()))); break;  // truncated
    case 1: g.info.width = 0; break;
    case 2: g.info.width = g.info.height = std::numeric_limits<uint32_t>::max(); g.data.resize(100); break;
    case 3: g.info.resolution = static_cast<float>(r.badNumber()); break;
    case 4: g.info.resolution = -0.1f; break;
    case 5: g.info.resolution = 0.05f; break;  // changed resolution
    case 6: g.info.origin.position.x = r.badNumber(); break;
    case 7: g.info.origin.orientation.w = r.badNumber(); break;
    case 8: g.header.frame_id = r.unknownFrame(); break;
    case 9: g.header.stamp = r.badStamp(now); break;
    case 10: for (auto& c : g.data) c = static_cast<int8_t>(r.below(256)); break;  // values outside [-1, 100]
    default: g.info.width = 1; g.info.height = static_cast<uint32_t>(g.data.size()); break;  // a 1-cell strip
  }
  return g;
}

// ---------------------------------------------------------------- Image, CameraInfo (cameras)

// Sky above, ground below: something the model can read.
inline sensor_msgs::Image cameraImage(size_t camera, const ros::Time& stamp) {
  sensor_msgs::Image img;
  img.header.stamp = stamp;
  img.header.frame_id = cameraNames()[camera] + "_optical";
  img.width = kCameraWidth;
  img.height = kCameraHeight;
  img.encoding = "rgb8";
  img.step = kCameraWidth * 3;
  img.data.resize(static_cast<size_t>(img.step) * img.height);
  for (uint32_t v = 0; v < img.height; ++v)
    for (uint32_t u = 0; u < img.width; ++u) {
      uint8_t* p = &img.data[v * img.step + u * 3];
      const bool ground = v > img.height / 2;
      p[0] = ground ? 90 : 140;
      p[1] = ground ? 140 : 180;
      p[2] = ground ? 60 : 230;
    }
  return img;
}

inline sensor_msgs::CameraInfo cameraInfo(size_t camera, const ros::Time& stamp) {
  sensor_msgs::CameraInfo info;
  info.header.stamp = stamp;
  info.header.frame_id = cameraNames()[camera] + "_optical";
  info.width = kCameraWidth;
  info.height = kCameraHeight;
  info.distortion_model = "plumb_bob";
  info.D = {0, 0, 0, 0, 0};
  info.K = {100, 0, kCameraWidth / 2.0, 0, 100, kCameraHeight / 2.0, 0, 0, 1};
  info.P = {100, 0, kCameraWidth / 2.0, 0, 0, 100, kCameraHeight / 2.0, 0, 0, 0, 1, 0};
  return info;
}

inline sensor_msgs::Image fuzzImage(FuzzRandom& r, size_t camera, const ros::Time& now) {
  sensor_msgs::Image img = cameraImage(camera, now);
  switch (r.fault(12)) {
    case -1: break;
    case 0: img.data.resize(r.below(static_cast<uint32_t>(img.data.size()))); break;  // truncated
    case 1: img.step = img.width; break;                                               // step too small
    case 2: img.step = std::numeric_limits<uint32_t>::max(); break;
    case 3: img.width = 0; img.step = 0; break;
    case 4: img.width = img.height = 1u << 30; img.step = 3u << 30; img.data.resize(64); break;  // huge, small data
    case 5: {
      const char* encodings[] = {"16UC1", "32FC1", "mono16", "bayer_rggb8", "yuv422", "", "rgb8; drop table"};
      img.encoding = encodings[r.below(7)];
      break;
    }
    case 6: img.encoding = "mono8"; break;  // valid encoding, but step and data of rgb8
    case 7: img.encoding = "bgra8"; img.step = img.width * 4; break;  // too little data for it
    case 8: img.header.frame_id = r.unknownFrame(); break;
    case 9: img.header.stamp = r.badStamp(now); break;
    case 10: img.is_bigendian = 1; img.encoding = "16UC3"; break;
    default: img.height = 1; img.data.resize(img.step); break;  // a one-row image
  }
  return img;
}

inline sensor_msgs::CameraInfo fuzzCameraInfo(FuzzRandom& r, size_t camera, const ros::Time& now) {
  sensor_msgs::CameraInfo info = cameraInfo(camera, now);
  switch (r.fault(8)) {
    case -1: break;
    case 0: info.width = kCameraWidth / 2; break;  // not the image's size
    case 1: info.width = info.height = 0; break;
    case 2: info.width = info.height = std::numeric_limits<uint32_t>::max(); break;
    case 3: info.K[r.below(9)] = r.badNumber(); break;
    case 4: info.K.fill(0.0); break;
    case 5: info.D.assign(1000, r.badNumber()); break;
    case 6: info.header.frame_id = r.unknownFrame(); break;
    default: info.header.stamp = r.badStamp(now); break;
  }
  return info;
}

// ---------------------------------------------------------------- PointCloud2 (lidar/points)

// x, y, z, intensity: a wall of points 8 m ahead of the LiDAR (base_link).
inline sensor_msgs::PointCloud2 lidarCloud(const ros::Time& stamp, size_t points = 300) {
  sensor_msgs::PointCloud2 c;
  c.header.stamp = stamp;
  c.header.frame_id = "base_link";
  sensor_msgs::PointCloud2Modifier m(c);
  m.setPointCloud2Fields(4, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32,
                         "z", 1, sensor_msgs::PointField::FLOAT32, "intensity", 1, sensor_msgs::PointField::FLOAT32);
  m.resize(points);
  sensor_msgs::PointCloud2Iterator<float> x(c, "x"), y(c, "y"), z(c, "z");
  for (size_t i = 0; i < points; ++i, ++x, ++y, ++z) {
    *x = 8.0f;
    *y = -3.0f + 6.0f * static_cast<float>(i % 30) / 29.0f;
    *z = -0.5f + 2.0f * static_cast<float>(i / 30) / 10.0f;
  }
  return c;
}

inline sensor_msgs::PointCloud2 fuzzCloud(FuzzRandom& r, const ros::Time& now) {
  sensor_msgs::PointCloud2 c = lidarCloud(now);
  switch (r.fault(13)) {
    case -1: break;
    case 0: c.data.resize(r.below(static_cast<uint32_t>(c.data.size()))); break;  // truncated
    case 1: c.point_step = 4; break;                                              // fields past the point
    case 2: c.row_step = c.row_step * 2; break;
    case 3: c.width = std::numeric_limits<uint32_t>::max(); break;                // huge, small data
    case 4: c.height = 1u << 20; c.width = 1u << 20; break;
    case 5: c.fields.erase(c.fields.begin() + 2); break;  // no z
    case 6: c.fields[0].offset = 1u << 30; break;
    case 7: c.fields[1].datatype = sensor_msgs::PointField::FLOAT64; break;
    case 8: c.fields[0].count = 0; break;
    case 9: {  // NaN and Inf coordinates
      float* p = reinterpret_cast<float*>(c.data.data());
      for (size_t i = 0; i + 1 < c.data.size() / 4; i += 3) p[i] = static_cast<float>(r.badNumber());
      break;
    }
    case 10: c.header.frame_id = r.unknownFrame(); break;
    case 11: c.header.stamp = r.badStamp(now); break;
    default: c.is_bigendian = true; break;
  }
  return c;
}

// ---------------------------------------------------------------- VisionMaps (vision_maps)

inline sensor_msgs::Image floatImage(uint32_t w, uint32_t h, float value) {
  sensor_msgs::Image img;
  img.width = w;
  img.height = h;
  img.encoding = "32FC1";
  img.step = w * sizeof(float);
  img.data.resize(static_cast<size_t>(img.step) * h);
  const std::vector<float> values(static_cast<size_t>(w) * h, value);
  std::memcpy(img.data.data(), values.data(), img.data.size());
  return img;
}

// One camera 0.7 m up at (x, 0) looking along +x: traversable everywhere, frontiers
// everywhere, no object.
inline wildos_msgs::VisionMaps visionMaps(const ros::Time& stamp, double x = 0.0, const std::string& query = "") {
  wildos_msgs::VisionMaps msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = "map";
  msg.query = query;
  wildos_msgs::CameraVisionMaps c;
  c.camera_info.header = msg.header;
  c.camera_info.header.frame_id = "camera_front_optical";
  c.camera_info.width = kMapWidth;
  c.camera_info.height = kMapHeight;
  c.camera_info.K = {80, 0, kMapWidth / 2.0 - 0.5, 0, 80, kMapHeight / 2.0 - 0.5, 0, 0, 1};
  c.camera_pose.position.x = x;
  c.camera_pose.position.z = 0.7;
  c.camera_pose.orientation.x = -0.5;
  c.camera_pose.orientation.y = 0.5;
  c.camera_pose.orientation.z = -0.5;
  c.camera_pose.orientation.w = 0.5;
  c.traversability = floatImage(kMapWidth, kMapHeight, 1.0f);
  c.frontiers = floatImage(kMapWidth, kMapHeight, 0.9f);
  c.object_mask.width = kMapWidth;
  c.object_mask.height = kMapHeight;
  c.object_mask.encoding = "mono8";
  c.object_mask.step = kMapWidth;
  c.object_mask.data.assign(static_cast<size_t>(kMapWidth) * kMapHeight, 0);
  msg.cameras.push_back(c);
  return msg;
}

inline wildos_msgs::VisionMaps fuzzVisionMaps(FuzzRandom& r, const ros::Time& now) {
  wildos_msgs::VisionMaps m = visionMaps(now, r.uniform(0.0, 10.0), r.below(2) ? "golf cart" : "");
  wildos_msgs::CameraVisionMaps& c = m.cameras.front();
  switch (r.fault(16)) {
    case -1: break;
    case 0: c.traversability.data.resize(r.below(static_cast<uint32_t>(c.traversability.data.size()))); break;
    case 1: c.frontiers.width = kMapWidth * 2; break;  // not the camera's size
    case 2: c.camera_info.width = c.camera_info.height = 0; break;
    case 3: c.camera_info.width = c.camera_info.height = 1u << 30; break;  // huge, small data
    case 4: c.traversability.encoding = "mono8"; break;
    case 5: c.object_mask.encoding = "rgb8"; break;
    case 6: c.object_mask.data.resize(7); break;
    case 7: c.camera_pose.position.y = r.badNumber(); break;
    case 8: c.camera_pose.orientation.w = r.badNumber(); break;
    case 9: c.camera_info.K[r.below(9)] = r.badNumber(); break;
    case 10: m.cameras.clear(); break;
    case 11: m.cameras.assign(20, c); break;  // more cameras than any robot here
    case 12: m.header.frame_id = r.unknownFrame(); break;
    case 13: m.header.stamp = r.badStamp(now); break;
    case 14: {  // NaN and Inf pixels
      float* p = reinterpret_cast<float*>(c.traversability.data.data());
      for (size_t i = 0; i < kMapWidth * kMapHeight; i += 7) p[i] = static_cast<float>(r.badNumber());
      break;
    }
    default: c.traversability.step = 3; break;
  }
  return m;
}

// ---------------------------------------------------------------- NavGraph, ScoredNavGraph

inline wildos_msgs::NavGraphNode graphNode(uint32_t id, double x, double y, bool frontier) {
  wildos_msgs::NavGraphNode n;
  n.id = id;
  n.position.x = x;
  n.position.y = y;
  n.free_radius = 2.0f;
  n.explored_radius = 3.0f;
  n.is_frontier = frontier;
  if (frontier) {
    geometry_msgs::Point32 p;
    p.x = static_cast<float>(x + 3.5);
    p.y = static_cast<float>(y);
    n.frontier_points.push_back(p);
  }
  return n;
}

// Four nodes 5 m apart along +x from the robot at the origin, the last a frontier.
inline wildos_msgs::NavGraph lineGraph(const ros::Time& stamp, uint32_t first_id = 0) {
  wildos_msgs::NavGraph g;
  g.header.stamp = stamp;
  g.header.frame_id = "map";
  for (uint32_t i = 0; i < 4; ++i) g.nodes.push_back(graphNode(first_id + i, 5.0 * i, 0.0, i == 3));
  for (uint32_t i = 0; i + 1 < 4; ++i) {
    wildos_msgs::NavGraphEdge e;
    e.source = first_id + i;
    e.target = first_id + i + 1;
    e.cost = 5.0f;
    g.edges.push_back(e);
  }
  g.has_nearest_node = true;
  g.nearest_node_id = first_id;
  return g;
}

inline void breakGraph(FuzzRandom& r, wildos_msgs::NavGraph& g, int fault, const ros::Time& now) {
  switch (fault) {
    case 0: g.edges[0].target = 1000000; break;  // an edge to no node
    case 1: g.nodes[1].id = g.nodes[0].id; break;  // duplicate ids
    case 2: g.nodes[r.below(4)].position.x = r.badNumber(); break;
    case 3: g.nodes[r.below(4)].free_radius = static_cast<float>(r.badNumber()); break;
    case 4: g.nodes[2].explored_radius = -5.0f; break;
    case 5: g.edges[1].target = g.edges[1].source; break;  // a self loop
    case 6: g.edges[r.below(3)].cost = static_cast<float>(r.below(2) ? -1.0 : r.badNumber()); break;
    case 7: g.nodes.clear(); break;
    case 8: g.nodes.clear(); g.edges.clear(); g.has_nearest_node = true; break;
    case 9: g.nearest_node_id = 77777; break;
    case 10: g.nodes[3].frontier_points.assign(500, geometry_msgs::Point32()); g.nodes[3].frontier_points[0].x = NAN; break;
    case 11: g.nodes[3].is_frontier = true; g.nodes[3].frontier_points.clear(); break;
    case 12: g.robot_position.x = r.badNumber(); break;
    case 13: g.header.frame_id = r.unknownFrame(); break;
    case 14: g.header.stamp = r.badStamp(now); break;
    default: for (auto& n : g.nodes) n.id = std::numeric_limits<uint32_t>::max() - n.id; break;
  }
}

inline wildos_msgs::NavGraph fuzzNavGraph(FuzzRandom& r, const ros::Time& now) {
  wildos_msgs::NavGraph g = lineGraph(now, r.below(3) * 10);
  const int fault = r.fault(16);
  if (fault >= 0) breakGraph(r, g, fault, now);
  return g;
}

inline wildos_msgs::ScoredNavGraph scoredGraph(const ros::Time& stamp) {
  wildos_msgs::ScoredNavGraph s;
  s.graph = lineGraph(stamp);
  s.n_bins = 16;
  wildos_msgs::FrontierNodeScores f;
  f.node_id = 3;
  f.scores.assign(16, 0.5f);
  f.distance = 15.0f;
  s.scores.push_back(f);
  return s;
}

inline wildos_msgs::ScoredNavGraph fuzzScoredGraph(FuzzRandom& r, const ros::Time& now) {
  wildos_msgs::ScoredNavGraph s = scoredGraph(now);
  const int fault = r.fault(24);
  if (fault >= 0 && fault < 16) {
    breakGraph(r, s.graph, fault, now);
    return s;
  }
  switch (fault) {
    case -1: break;
    case 16: s.n_bins = 0; break;
    case 17: s.n_bins = std::numeric_limits<uint32_t>::max(); break;  // scores still of 16
    case 18: s.scores[0].scores.resize(3); break;
    case 19: s.scores[0].scores[r.below(16)] = static_cast<float>(r.badNumber()); break;
    case 20: s.scores[0].scores.assign(16, 7.0f); break;  // outside [0, 1]
    case 21: s.scores[0].node_id = 4242; break;           // no such node
    case 22: s.scores.assign(300, s.scores[0]); break;     // the same node over and over
    default: s.scores[0].distance = static_cast<float>(r.badNumber()); break;
  }
  return s;
}

// ---------------------------------------------------------------- PoseStamped, String, TF

inline geometry_msgs::PoseStamped pose(double x, double y, const ros::Time& stamp) {
  geometry_msgs::PoseStamped p;
  p.header.stamp = stamp;
  p.header.frame_id = "map";
  p.pose.position.x = x;
  p.pose.position.y = y;
  p.pose.orientation.w = 1.0;
  return p;
}

inline geometry_msgs::PoseStamped fuzzPose(FuzzRandom& r, double x, double y, const ros::Time& now) {
  geometry_msgs::PoseStamped p = pose(x, y, now);
  switch (r.fault(7)) {
    case -1: break;
    case 0: p.pose.position.x = r.badNumber(); break;
    case 1: p.pose.position.z = r.badNumber(); break;
    case 2: p.pose.position.x = p.pose.position.y = 1e7; break;  // far outside any map
    case 3: p.pose.orientation.w = r.badNumber(); break;
    case 4: p.pose.orientation.w = 0.0; break;  // a zero quaternion
    case 5: p.header.frame_id = r.unknownFrame(); break;
    default: p.header.stamp = r.badStamp(now); break;
  }
  return p;
}

inline std_msgs::String fuzzQuery(FuzzRandom& r) {
  std_msgs::String s;
  switch (r.fault(6, 0.3)) {
    case -1: s.data = r.below(2) ? "golf cart" : "red sign with a logo"; break;
    case 0: s.data = ""; break;
    case 1: s.data.assign(20000, 'a'); break;  // one very long word
    case 2: for (int i = 0; i < 64; ++i) s.data.push_back(static_cast<char>(r.below(256))); break;  // not UTF-8
    case 3: s.data = std::string("golf\0cart", 9); break;
    case 4: s.data = "   \t\n  "; break;
    default: {
      for (int i = 0; i < 500; ++i) s.data += "the ";
      break;
    }
  }
  return s;
}

// Transforms of frames of the fuzzer's own (fuzz_*, under map), and faults: NaN, Inf and
// unnormalised rotations, a frame its own parent, empty names, loops between the fuzz
// frames, stamps backwards and far ahead; now and then a NaN or Inf for one of the
// stack's own frames (tf2 refuses NaN; the test sends the static tree again afterwards).
// No stamps past 2038 here: tf2's own TimeCache::insertData throws on them inside
// tf2_ros::TransformListener's thread and ends its process (every ROS 1 process that
// listens to TF, rviz too); no stage can catch that without replacing tf2_ros's listener.
inline tf2_msgs::TFMessage fuzzTf(FuzzRandom& r, const ros::Time& now) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = now;
  t.header.frame_id = r.below(2) ? "map" : "fuzz_b";
  t.child_frame_id = "fuzz_a";
  t.transform.translation.x = r.uniform(-5.0, 5.0);
  t.transform.rotation.w = 1.0;
  switch (r.fault(10)) {
    case -1: break;
    case 0: t.transform.translation.y = r.badNumber(); break;
    case 1: t.transform.rotation.x = r.badNumber(); break;
    case 2: t.transform.rotation.w = 3.0; break;  // not normalised
    case 3: t.header.frame_id = t.child_frame_id; break;
    case 4: t.child_frame_id = ""; break;
    case 5: t.header.frame_id = "fuzz_a"; t.child_frame_id = "fuzz_b"; break;  // a loop with fuzz_b -> fuzz_a
    case 6: t.header.stamp = r.badStamp(now, false); break;
    case 7: t.child_frame_id = "base_link"; t.header.frame_id = "odom"; t.transform.translation.x = kNaN; break;
    case 8: t.child_frame_id = "odom"; t.header.frame_id = "map"; t.transform.rotation.w = kNaN; break;
    default: t.child_frame_id = "camera_front_optical"; t.header.frame_id = "base_link";
      t.transform.translation.z = kInf; break;
  }
  tf2_msgs::TFMessage m;
  m.transforms.push_back(t);
  return m;
}

}  // namespace wildos_test
