#include "wildos_octomap/ros/cloud_input.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl_conversions/pcl_conversions.h>

#include "wildos_core/sensors/cloud_layout.h"

namespace wildos_octomap {
namespace {

// The float field "label" of each point, in PCL's order (row by row, rows row_step apart).
std::vector<float> labelsOf(const sensor_msgs::PointCloud2& cloud, uint32_t offset) {
  std::vector<float> labels;
  labels.reserve(static_cast<size_t>(cloud.width) * cloud.height);
  for (uint32_t r = 0; r < cloud.height; ++r)
    for (uint32_t c = 0; c < cloud.width; ++c) {
      float v;
      std::memcpy(&v, cloud.data.data() + static_cast<size_t>(r) * cloud.row_step +
                          static_cast<size_t>(c) * cloud.point_step + offset, sizeof v);
      labels.push_back(v);
    }
  return labels;
}

}  // namespace

CloudPoints cloudToFixedFrame(const sensor_msgs::PointCloud2& cloud, const Eigen::Isometry3d& sensor_in_fixed,
                              const std::vector<int>& untraversable) {
  const auto* label = wildos::cloudField(cloud, "label");
  const bool use_labels = label && label->datatype == sensor_msgs::PointField::FLOAT32 && !untraversable.empty();
  // PCL trusts the sizes and steps: a truncated cloud would be read out of bounds.
  const std::string why = wildos::cloudLayoutProblem(
      cloud, use_labels ? std::vector<std::string>{"x", "y", "z", "label"} : std::vector<std::string>{"x", "y", "z"});
  if (!why.empty()) throw std::runtime_error(why);
  pcl::PointCloud<pcl::PointXYZ> pcl_cloud;
  pcl::fromROSMsg(cloud, pcl_cloud);
  CloudPoints out;
  out.points.reserve(pcl_cloud.size());
  const Eigen::Matrix3f r = sensor_in_fixed.linear().cast<float>();
  const Eigen::Vector3f t = sensor_in_fixed.translation().cast<float>();
  const std::vector<float> labels = use_labels ? labelsOf(cloud, label->offset) : std::vector<float>();
  for (size_t i = 0; i < pcl_cloud.size(); ++i) {
    const pcl::PointXYZ& p = pcl_cloud.points[i];
    const Eigen::Vector3f q(p.x, p.y, p.z);
    if (!q.allFinite()) {
      ++out.non_finite;
      continue;
    }
    out.points.push_back(r * q + t);
    if (i < labels.size() &&
        std::find(untraversable.begin(), untraversable.end(), static_cast<int>(labels[i])) != untraversable.end())
      out.untraversable.push_back(out.points.back());
  }
  return out;
}

}  // namespace wildos_octomap
