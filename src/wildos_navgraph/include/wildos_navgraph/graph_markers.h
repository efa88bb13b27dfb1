// rviz markers of the navigation graph in the paper's colours: edges red, free
// nodes green, frontier nodes blue, frontier points, explored radii.
#pragma once

#include <visualization_msgs/MarkerArray.h>

#include "wildos_core/graph/nav_graph.h"

namespace wildos_navgraph {

struct GraphMarkerOptions {
  double node_scale = 0.35;            // [m] sphere diameter
  double explored_circle_range = 25.0; // [m] draw r^e circles of nodes this close to the robot
};

visualization_msgs::MarkerArray graphMarkers(const wildos::NavGraph& graph,
                                             const Eigen::Vector2d& robot,
                                             const std_msgs::Header& header,
                                             const GraphMarkerOptions& options);

}  // namespace wildos_navgraph
