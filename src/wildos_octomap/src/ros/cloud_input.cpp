#include "wildos_octomap/ros/cloud_input.h"

#include <stdexcept>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl_conversions/pcl_conversions.h>

namespace wildos_octomap {

CloudPoints cloudToFixedFrame(const sensor_msgs::PointCloud2& cloud, const Eigen::Isometry3d& sensor_in_fixed) {
  bool x = false, y = false, z = false;
  for (const auto& f : cloud.fields) {
    x = x || f.name == "x";
    y = y || f.name == "y";
    z = z || f.name == "z";
  }
  if (!(x && y && z)) throw std::runtime_error("the cloud has no x, y, z fields");
  pcl::PointCloud<pcl::PointXYZ> pcl_cloud;
  pcl::fromROSMsg(cloud, pcl_cloud);
  CloudPoints out;
  out.points.reserve(pcl_cloud.size());
  const Eigen::Matrix3f r = sensor_in_fixed.linear().cast<float>();
  const Eigen::Vector3f t = sensor_in_fixed.translation().cast<float>();
  for (const pcl::PointXYZ& p : pcl_cloud.points) {
    const Eigen::Vector3f q(p.x, p.y, p.z);
    if (!q.allFinite()) {
      ++out.non_finite;
      continue;
    }
    out.points.push_back(r * q + t);
  }
  return out;
}

}  // namespace wildos_octomap
