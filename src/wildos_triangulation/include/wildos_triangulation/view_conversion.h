// Message -> core conversions of the triangulation stage: the object mask of each
// camera of a VisionMaps message as mask pixels, with its K and optical-frame pose.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <geometry_msgs/Pose.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <wildos_msgs/VisionMaps.h>

#include "wildos_core/triangulation/triangulation_view.h"

namespace wildos_triangulation {

// One camera with its object mask: what GoalTriangulator::addView takes (when the
// mask is not empty) and EstimateConfirmation needs (empty masks too).
struct MaskedView {
  std::string name;  // the optical frame, for log lines
  Eigen::Matrix3d K;
  Eigen::Isometry3d T_world_optical;
  uint32_t width = 0, height = 0;  // of the image
  wildos::MaskPixels pixels;  // never empty from maskedViews; may be from cameraViews
};

// The pixels (u = column, v = row) of a mono8 / 8UC1 image whose value is at least
// `threshold`. Nothing, with the reason in `why`, for another encoding, a size
// other than width x height, or a step or data too small for the size.
std::optional<wildos::MaskPixels> maskPixels(const sensor_msgs::Image& mask, uint32_t width,
                                             uint32_t height, uint8_t threshold, std::string& why);

// A pose message as an isometry. Nothing (and why) for a non-finite value or a
// quaternion off unit length by more than 1e-3; a nearly unit one is normalised.
std::optional<Eigen::Isometry3d> toIsometry(const geometry_msgs::Pose& pose, std::string& why);

// CameraInfo::K (row-major) as a matrix; not validated.
Eigen::Matrix3d intrinsics(const sensor_msgs::CameraInfo& info);

// The cameras of a message that see the object. A camera without a mask (empty
// image: no query) or with no object pixel is skipped silently; a bad one (mask
// encoding or size, pose, K) is skipped with one line in `errors` naming it.
std::vector<MaskedView> maskedViews(const wildos_msgs::VisionMaps& msg, uint8_t threshold,
                                    std::vector<std::string>& errors);

// As maskedViews, but a camera whose mask has no object pixel is kept (with no
// pixels): that it does not see the object is what confirms or rejects an estimate.
std::vector<MaskedView> cameraViews(const wildos_msgs::VisionMaps& msg, uint8_t threshold,
                                    std::vector<std::string>& errors);

}  // namespace wildos_triangulation
