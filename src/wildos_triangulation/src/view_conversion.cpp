#include "wildos_triangulation/view_conversion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wildos_triangulation {

std::optional<wildos::MaskPixels> maskPixels(const sensor_msgs::Image& mask, uint32_t width,
                                             uint32_t height, uint8_t threshold, std::string& why) {
  if (mask.encoding != "mono8" && mask.encoding != "8UC1") {
    why = "object mask has encoding '" + mask.encoding + "', not mono8";
    return std::nullopt;
  }
  if (mask.width != width || mask.height != height) {
    why = "object mask is " + std::to_string(mask.width) + "x" + std::to_string(mask.height) +
          ", the camera " + std::to_string(width) + "x" + std::to_string(height);
    return std::nullopt;
  }
  if (mask.step < width || mask.data.size() < static_cast<size_t>(mask.step) * height) {
    why = "object mask has a step or data size too small for its size";
    return std::nullopt;
  }
  wildos::MaskPixels pixels;
  for (uint32_t v = 0; v < height; ++v) {
    const uint8_t* row = mask.data.data() + static_cast<size_t>(v) * mask.step;
    for (uint32_t u = 0; u < width; ++u)
      if (row[u] >= threshold) pixels.emplace_back(static_cast<float>(u), static_cast<float>(v));
  }
  return pixels;
}

std::optional<Eigen::Isometry3d> toIsometry(const geometry_msgs::Pose& pose, std::string& why) {
  const Eigen::Vector3d t(pose.position.x, pose.position.y, pose.position.z);
  const Eigen::Quaterniond q(pose.orientation.w, pose.orientation.x, pose.orientation.y,
                             pose.orientation.z);
  if (!t.allFinite() || !q.coeffs().allFinite()) {
    why = "camera pose is not finite";
    return std::nullopt;
  }
  if (!(std::abs(q.norm() - 1.0) < 1e-3)) {
    why = "camera pose's quaternion is not of unit length";
    return std::nullopt;
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = t;
  return T;
}

Eigen::Matrix3d intrinsics(const sensor_msgs::CameraInfo& info) {
  Eigen::Matrix3d K;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) K(r, c) = info.K[3 * r + c];
  return K;
}

std::vector<MaskedView> cameraViews(const wildos_msgs::VisionMaps& msg, uint8_t threshold,
                                    std::vector<std::string>& errors) {
  std::vector<MaskedView> views;
  for (size_t i = 0; i < msg.cameras.size(); ++i) {
    const wildos_msgs::CameraVisionMaps& c = msg.cameras[i];
    if (c.object_mask.data.empty() && c.object_mask.width == 0) continue;  // no query, no mask
    MaskedView view;
    view.name = c.camera_info.header.frame_id.empty() ? "camera " + std::to_string(i)
                                                      : c.camera_info.header.frame_id;
    std::string why;
    auto pixels = maskPixels(c.object_mask, c.camera_info.width, c.camera_info.height, threshold, why);
    if (!pixels) {
      errors.push_back(view.name + ": " + why);
      continue;
    }
    const auto pose = toIsometry(c.camera_pose, why);
    if (!pose) {
      errors.push_back(view.name + ": " + why);
      continue;
    }
    view.K = intrinsics(c.camera_info);
    view.width = c.camera_info.width;
    view.height = c.camera_info.height;
    view.T_world_optical = *pose;
    view.pixels = std::move(*pixels);
    try {
      wildos::validateView(view.K, view.T_world_optical, view.pixels);
    } catch (const std::invalid_argument& e) {
      errors.push_back(view.name + ": " + e.what());
      continue;
    }
    views.push_back(std::move(view));
  }
  return views;
}

std::vector<MaskedView> maskedViews(const wildos_msgs::VisionMaps& msg, uint8_t threshold,
                                    std::vector<std::string>& errors) {
  std::vector<MaskedView> views = cameraViews(msg, threshold, errors);
  views.erase(std::remove_if(views.begin(), views.end(),
                             [](const MaskedView& v) { return v.pixels.empty(); }),  // object not in it
              views.end());
  return views;
}

}  // namespace wildos_triangulation
