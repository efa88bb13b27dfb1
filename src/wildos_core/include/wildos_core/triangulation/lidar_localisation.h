// Localisation from LiDAR when the object is within its range (paper Sec. IV-D:
// "the median depth of LiDAR points within the object mask").
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "wildos_core/triangulation/triangulation_view.h"

namespace wildos {

struct LidarFix {
  // On the ray through the mask centroid at the median depth: the bearing comes
  // from the image, which measures it well, and only one robust scalar from the
  // points, which mix the object with background and ground seen through and
  // around the mask. A per-axis median of the points would mix those per axis.
  Eigen::Vector3d point;
  double median_depth = 0.0;  // [m] along the optical z axis, as d in Algorithm 6
  size_t num_points = 0;      // points that project into the mask
};

// points: LiDAR points in the world frame. A point counts when it lies in front
// of the camera (z > 0 in the optical frame) and projects into a mask pixel
// (rounded to the nearest pixel centre). Returns nothing when fewer than
// min_lidar_points do, or the mask is empty. Throws std::invalid_argument on a
// bad view (validateView).
std::optional<LidarFix> localiseWithLidar(const std::vector<Eigen::Vector3f>& points,
                                          const Eigen::Matrix3d& K,
                                          const Eigen::Isometry3d& T_world_optical,
                                          const MaskPixels& mask, size_t min_lidar_points);

}  // namespace wildos
