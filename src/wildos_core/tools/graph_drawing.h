// Top-down picture of a NavGraph over a SyntheticScene, in the paper's colours:
// edges red, free nodes green, frontier nodes blue, explored radii grey.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "wildos_core/graph/nav_graph.h"
#include "wildos_core/synthetic/synthetic_scene.h"

namespace wildos {

cv::Mat drawGraph(const NavGraph& graph, const SyntheticScene& scene,
                  const std::vector<Eigen::Vector2d>& trajectory, double pixels_per_metre);

}  // namespace wildos
