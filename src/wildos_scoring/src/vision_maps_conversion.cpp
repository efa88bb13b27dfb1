#include "wildos_scoring/vision_maps_conversion.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace wildos_scoring {
namespace {

// A dense 32FC1 image of the given size, wrapped without a copy; empty with a reason otherwise.
cv::Mat wrapFloatImage(const sensor_msgs::Image& image, uint32_t width, uint32_t height,
                       const char* what, std::string& why) {
  if (image.encoding != "32FC1") {
    why = std::string(what) + " has encoding '" + image.encoding + "', not 32FC1";
  } else if (image.width != width || image.height != height) {
    why = std::string(what) + " is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
          ", the camera " + std::to_string(width) + "x" + std::to_string(height);
  } else if (image.step < width * sizeof(float) || image.data.size() < static_cast<size_t>(image.step) * height) {
    why = std::string(what) + " has a step or data size too small for its size";
  } else {
    return cv::Mat(static_cast<int>(height), static_cast<int>(width), CV_32FC1,
                   const_cast<uint8_t*>(image.data.data()), image.step);
  }
  return cv::Mat();
}

}  // namespace

std::vector<CameraMaps> toCameraMaps(const wildos_msgs::VisionMaps& msg, std::vector<std::string>& errors) {
  std::vector<CameraMaps> out;
  for (size_t i = 0; i < msg.cameras.size(); ++i) {
    const wildos_msgs::CameraVisionMaps& c = msg.cameras[i];
    const std::string name = c.camera_info.header.frame_id.empty() ? "camera " + std::to_string(i)
                                                                    : c.camera_info.header.frame_id;
    const uint32_t w = c.camera_info.width, h = c.camera_info.height;
    std::string why;
    cv::Mat t = wrapFloatImage(c.traversability, w, h, "T_vis", why);
    cv::Mat f = t.empty() ? cv::Mat() : wrapFloatImage(c.frontiers, w, h, "F_vis", why);
    if (t.empty() || f.empty()) {
      errors.push_back(name + ": " + why);
      continue;
    }
    Eigen::Matrix3d K;
    for (int r = 0; r < 3; ++r)
      for (int col = 0; col < 3; ++col) K(r, col) = c.camera_info.K[3 * r + col];
    const auto& q = c.camera_pose.orientation;
    const auto& p = c.camera_pose.position;
    Eigen::Quaterniond rotation(q.w, q.x, q.y, q.z);
    if (!(std::abs(rotation.norm() - 1.0) < 1e-3)) {
      errors.push_back(name + ": the camera pose's quaternion is not of unit length");
      continue;
    }
    const Eigen::Isometry3d pose = Eigen::Translation3d(p.x, p.y, p.z) * rotation.normalized();
    try {
      out.push_back({wildos::PinholeCamera(K, pose, static_cast<int>(h), static_cast<int>(w)), t, f, name});
    } catch (const std::invalid_argument& e) {
      errors.push_back(name + ": " + e.what());
    }
  }
  return out;
}

std::vector<wildos::CameraFrame> toCameraFrames(const std::vector<CameraMaps>& maps) {
  std::vector<wildos::CameraFrame> frames;
  frames.reserve(maps.size());
  for (const CameraMaps& m : maps) frames.push_back({m.camera, &m.traversability, &m.frontiers});
  return frames;
}

std::vector<wildos::FrontierNode> frontierNodes(const wildos_msgs::NavGraph& graph, double z) {
  std::vector<wildos::FrontierNode> nodes;
  for (const wildos_msgs::NavGraphNode& n : graph.nodes) {
    if (!n.is_frontier || n.frontier_points.empty()) continue;
    if (!std::isfinite(n.position.x) || !std::isfinite(n.position.y)) continue;
    wildos::FrontierNode node;
    node.id = n.id;
    node.position = Eigen::Vector3d(n.position.x, n.position.y, z);
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& p : n.frontier_points) mean += Eigen::Vector2d(p.x, p.y);
    mean /= static_cast<double>(n.frontier_points.size());
    node.frontier_heading = mean - node.position.head<2>();
    if (!node.frontier_heading.allFinite()) node.frontier_heading.setZero();
    nodes.push_back(node);
  }
  return nodes;
}

}  // namespace wildos_scoring
