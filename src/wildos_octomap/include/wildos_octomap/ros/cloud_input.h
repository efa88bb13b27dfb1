// CloudInput: a sensor_msgs/PointCloud2 (through PCL) to points in the fixed
// frame, given the sensor's pose there. Non-finite points are counted and left
// out, so the octree never sees them.
#pragma once

#include <vector>

#include <Eigen/Geometry>
#include <sensor_msgs/PointCloud2.h>

namespace wildos_octomap {

struct CloudPoints {
  std::vector<Eigen::Vector3f> points;  // fixed frame
  // Returns whose `label` field is one of the untraversable labels (fixed frame).
  std::vector<Eigen::Vector3f> untraversable;
  size_t non_finite = 0;
};

// Throws std::runtime_error (with the reason) when the cloud has no FLOAT32 x, y, z
// fields or its data does not hold the points it declares (wildos_core's
// cloudLayoutProblem). `untraversable` labels are read from a FLOAT32 field "label"
// when the cloud has one.
CloudPoints cloudToFixedFrame(const sensor_msgs::PointCloud2& cloud, const Eigen::Isometry3d& sensor_in_fixed,
                              const std::vector<int>& untraversable = {});

}  // namespace wildos_octomap
