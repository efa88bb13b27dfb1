#include "wildos_triangulation/cloud_conversion.h"

#include <cmath>
#include <cstring>

#include "wildos_core/sensors/cloud_layout.h"

namespace wildos_triangulation {

std::optional<std::vector<Eigen::Vector3f>> cloudPoints(const sensor_msgs::PointCloud2& cloud,
                                                        const Eigen::Isometry3d& T_fixed_cloud,
                                                        std::string& why) {
  why = wildos::cloudLayoutProblem(cloud, {"x", "y", "z"});
  if (!why.empty()) return std::nullopt;
  const uint32_t offset[3] = {wildos::cloudField(cloud, "x")->offset, wildos::cloudField(cloud, "y")->offset,
                              wildos::cloudField(cloud, "z")->offset};
  const Eigen::Isometry3f T = T_fixed_cloud.cast<float>();
  std::vector<Eigen::Vector3f> points;
  points.reserve(static_cast<size_t>(cloud.width) * cloud.height);
  for (uint32_t r = 0; r < cloud.height; ++r) {
    const uint8_t* row = cloud.data.data() + static_cast<size_t>(r) * cloud.row_step;
    for (uint32_t c = 0; c < cloud.width; ++c) {
      const uint8_t* p = row + static_cast<size_t>(c) * cloud.point_step;
      Eigen::Vector3f q;
      for (int k = 0; k < 3; ++k) std::memcpy(&q[k], p + offset[k], sizeof(float));
      if (q.allFinite()) points.push_back(T * q);
    }
  }
  return points;
}

}  // namespace wildos_triangulation
