// rviz markers of the dense map: occupied voxels as one CUBE_LIST coloured by
// height, frontier clusters as CUBE_LISTs (one colour each) with a sphere at
// each centroid, and the chosen target.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <visualization_msgs/MarkerArray.h>

#include "wildos_octomap/frontier_clusters.h"
#include "wildos_octomap/occupancy_octree.h"

namespace wildos_octomap {

visualization_msgs::MarkerArray occupiedVoxelMarkers(const OccupancyOctree& map, const std::string& frame,
                                                     const ros::Time& stamp, size_t max_voxels);

visualization_msgs::MarkerArray frontierMarkers(const std::vector<FrontierCluster>& clusters, double z,
                                                double resolution, const std::optional<Eigen::Vector2d>& target,
                                                const std::string& frame, const ros::Time& stamp);

}  // namespace wildos_octomap
