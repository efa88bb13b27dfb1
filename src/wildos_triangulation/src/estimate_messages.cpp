#include "wildos_triangulation/estimate_messages.h"

#include <algorithm>

#include <sensor_msgs/point_cloud2_iterator.h>

namespace wildos_triangulation {

geometry_msgs::PoseStamped goalPose(const std_msgs::Header& header, const Eigen::Vector3d& p) {
  geometry_msgs::PoseStamped m;
  m.header = header;
  m.pose.position.x = p.x();
  m.pose.position.y = p.y();
  m.pose.position.z = p.z();
  m.pose.orientation.w = 1.0;
  return m;
}

geometry_msgs::PointStamped goalPoint(const std_msgs::Header& header, const Eigen::Vector3d& p) {
  geometry_msgs::PointStamped m;
  m.header = header;
  m.point.x = p.x();
  m.point.y = p.y();
  m.point.z = p.z();
  return m;
}

geometry_msgs::PoseWithCovarianceStamped goalSpread(const std_msgs::Header& header,
                                                    const Eigen::Vector3d& p,
                                                    const Eigen::Matrix3d& covariance) {
  geometry_msgs::PoseWithCovarianceStamped m;
  m.header = header;
  m.pose.pose = goalPose(header, p).pose;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.pose.covariance[6 * r + c] = covariance(r, c);
  return m;
}

sensor_msgs::PointCloud2Ptr particleCloud(const std_msgs::Header& header,
                                          const std::vector<Eigen::Vector3d>& particles,
                                          size_t max_points) {
  sensor_msgs::PointCloud2Ptr cloud(new sensor_msgs::PointCloud2);
  cloud->header = header;
  const size_t cap = std::max<size_t>(max_points, 1);
  const size_t stride = std::max<size_t>(1, (particles.size() + cap - 1) / cap);
  const size_t n = max_points == 0 ? 0 : (particles.size() + stride - 1) / stride;
  sensor_msgs::PointCloud2Modifier modifier(*cloud);
  modifier.setPointCloud2FieldsByString(2, "xyz", "rgb");
  modifier.resize(n);
  if (n == 0) return cloud;
  sensor_msgs::PointCloud2Iterator<float> x(*cloud, "x"), y(*cloud, "y"), z(*cloud, "z");
  sensor_msgs::PointCloud2Iterator<uint8_t> rgb(*cloud, "rgb");
  for (size_t i = 0, k = 0; i < n; ++i, k += stride, ++x, ++y, ++z, ++rgb) {
    *x = static_cast<float>(particles[k].x());
    *y = static_cast<float>(particles[k].y());
    *z = static_cast<float>(particles[k].z());
    rgb[0] = rgb[1] = rgb[2] = 255;  // b, g, r: white
  }
  return cloud;
}

visualization_msgs::Marker goalMarker(const std_msgs::Header& header, const Eigen::Vector3d& p,
                                      double diameter) {
  visualization_msgs::Marker m;
  m.header = header;
  m.ns = "goal_estimate";
  m.id = 0;
  m.type = visualization_msgs::Marker::SPHERE;
  m.action = visualization_msgs::Marker::ADD;
  m.pose = goalPose(header, p).pose;
  m.scale.x = m.scale.y = m.scale.z = diameter;
  m.color.r = 0.0f;
  m.color.g = 1.0f;
  m.color.b = 1.0f;
  m.color.a = 0.9f;
  return m;
}

}  // namespace wildos_triangulation
