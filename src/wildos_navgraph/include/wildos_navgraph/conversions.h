// Conversions between ROS messages and the ROS-free navigation-graph core.
#pragma once

#include <geometry_msgs/Transform.h>
#include <nav_msgs/OccupancyGrid.h>
#include <wildos_msgs/NavGraph.h>

#include "wildos_core/graph/nav_graph.h"
#include "wildos_core/grid/local_map.h"

namespace wildos_navgraph {

// Planar pose, in the fixed frame, of the grid's cell (0, 0) corner:
// fixed <- grid frame (the transform) composed with grid frame <- origin.
wildos::Pose2D gridOriginInFixedFrame(const geometry_msgs::Transform& fixed_from_grid_frame,
                                      const geometry_msgs::Pose& origin);

// Throws std::invalid_argument on a malformed grid (sizes, values, origin).
wildos::LocalMap toLocalMap(const nav_msgs::OccupancyGrid& grid, const wildos::Pose2D& origin,
                            float obstacle_threshold);

void toMsg(const wildos::NavGraph& graph, const Eigen::Vector2d& robot,
           wildos_msgs::NavGraph& msg);

}  // namespace wildos_navgraph
