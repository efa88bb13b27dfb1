#include "wildos_octomap/ros/cloud_input.h"

#include <algorithm>
#include <stdexcept>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl_conversions/pcl_conversions.h>
#include <sensor_msgs/point_cloud2_iterator.h>

namespace wildos_octomap {

CloudPoints cloudToFixedFrame(const sensor_msgs::PointCloud2& cloud, const Eigen::Isometry3d& sensor_in_fixed,
                              const std::vector<int>& untraversable) {
  bool x = false, y = false, z = false, label = false;
  for (const auto& f : cloud.fields) {
    x = x || f.name == "x";
    y = y || f.name == "y";
    z = z || f.name == "z";
    label = label || (f.name == "label" && f.datatype == sensor_msgs::PointField::FLOAT32);
  }
  if (!(x && y && z)) throw std::runtime_error("the cloud has no x, y, z fields");
  pcl::PointCloud<pcl::PointXYZ> pcl_cloud;
  pcl::fromROSMsg(cloud, pcl_cloud);
  CloudPoints out;
  out.points.reserve(pcl_cloud.size());
  const Eigen::Matrix3f r = sensor_in_fixed.linear().cast<float>();
  const Eigen::Vector3f t = sensor_in_fixed.translation().cast<float>();
  std::vector<float> labels;
  if (label && !untraversable.empty()) {
    labels.reserve(pcl_cloud.size());
    for (sensor_msgs::PointCloud2ConstIterator<float> it(cloud, "label"); it != it.end(); ++it) labels.push_back(*it);
  }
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
