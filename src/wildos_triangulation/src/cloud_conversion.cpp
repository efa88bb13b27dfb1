#include "wildos_triangulation/cloud_conversion.h"

#include <cmath>
#include <cstring>

namespace wildos_triangulation {
namespace {

const sensor_msgs::PointField* field(const sensor_msgs::PointCloud2& cloud, const char* name) {
  for (const auto& f : cloud.fields)
    if (f.name == name) return &f;
  return nullptr;
}

}  // namespace

std::optional<std::vector<Eigen::Vector3f>> cloudPoints(const sensor_msgs::PointCloud2& cloud,
                                                        const Eigen::Isometry3d& T_fixed_cloud,
                                                        std::string& why) {
  const sensor_msgs::PointField* xyz[3] = {field(cloud, "x"), field(cloud, "y"), field(cloud, "z")};
  for (const sensor_msgs::PointField* f : xyz) {
    if (!f || f->datatype != sensor_msgs::PointField::FLOAT32 || f->count < 1 ||
        f->offset + sizeof(float) > cloud.point_step) {
      why = "the cloud has no FLOAT32 x, y and z fields within its point step";
      return std::nullopt;
    }
  }
  if (cloud.is_bigendian) {  // the robots this runs on are little-endian
    why = "the cloud is big-endian";
    return std::nullopt;
  }
  if (static_cast<uint64_t>(cloud.point_step) * cloud.width > cloud.row_step ||
      cloud.data.size() < static_cast<uint64_t>(cloud.row_step) * cloud.height) {
    why = "the cloud's steps or data size are too small for its size";
    return std::nullopt;
  }
  const Eigen::Isometry3f T = T_fixed_cloud.cast<float>();
  std::vector<Eigen::Vector3f> points;
  points.reserve(static_cast<size_t>(cloud.width) * cloud.height);
  for (uint32_t r = 0; r < cloud.height; ++r) {
    const uint8_t* row = cloud.data.data() + static_cast<size_t>(r) * cloud.row_step;
    for (uint32_t c = 0; c < cloud.width; ++c) {
      const uint8_t* p = row + static_cast<size_t>(c) * cloud.point_step;
      Eigen::Vector3f q;
      for (int k = 0; k < 3; ++k) std::memcpy(&q[k], p + xyz[k]->offset, sizeof(float));
      if (q.allFinite()) points.push_back(T * q);
    }
  }
  return points;
}

}  // namespace wildos_triangulation
