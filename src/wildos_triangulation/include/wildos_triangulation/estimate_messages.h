// Core -> message conversions of the triangulation stage: the goal for the planner,
// its spread, and the rviz views (white particles, a cyan sphere).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Header.h>
#include <visualization_msgs/Marker.h>

namespace wildos_triangulation {

geometry_msgs::PoseStamped goalPose(const std_msgs::Header& header, const Eigen::Vector3d& p);
geometry_msgs::PointStamped goalPoint(const std_msgs::Header& header, const Eigen::Vector3d& p);

// The position covariance in the top-left 3x3 block; the orientation is not
// estimated (identity) and its block is left zero.
geometry_msgs::PoseWithCovarianceStamped goalSpread(const std_msgs::Header& header,
                                                    const Eigen::Vector3d& p,
                                                    const Eigen::Matrix3d& covariance);

// x, y, z and a white rgb (packed float, as rviz reads it) per particle; every
// k-th particle when there are more than max_points, so a display stays cheap.
sensor_msgs::PointCloud2Ptr particleCloud(const std_msgs::Header& header,
                                          const std::vector<Eigen::Vector3d>& particles,
                                          size_t max_points);

// A cyan sphere of the given diameter [m] at p.
visualization_msgs::Marker goalMarker(const std_msgs::Header& header, const Eigen::Vector3d& p,
                                      double diameter);

}  // namespace wildos_triangulation
