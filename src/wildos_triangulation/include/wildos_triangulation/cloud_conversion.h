// PointCloud2 -> the LiDAR points the core's localiseWithLidar takes, in the fixed frame.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <sensor_msgs/PointCloud2.h>

namespace wildos_triangulation {

// The finite points of a cloud with FLOAT32 x, y, z fields (any other fields, any
// layout), mapped by T_fixed_cloud. Nothing (and why) when a field is missing or
// not FLOAT32, the cloud is big-endian, or its steps or data are too small.
std::optional<std::vector<Eigen::Vector3f>> cloudPoints(const sensor_msgs::PointCloud2& cloud,
                                                        const Eigen::Isometry3d& T_fixed_cloud,
                                                        std::string& why);

}  // namespace wildos_triangulation
