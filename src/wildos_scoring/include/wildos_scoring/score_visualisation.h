// rviz views of the scoring stage, as in the paper's figures: a ring of N_bins
// segments around each frontier node coloured by its heading scores (jet), and per
// camera the vision maps (traversability inverse jet, frontiers jet on top) with
// the frontier nodes' projections.
#pragma once

#include <vector>

#include <sensor_msgs/Image.h>
#include <std_msgs/ColorRGBA.h>
#include <visualization_msgs/Marker.h>

#include "wildos_core/scoring/scoring_types.h"
#include "wildos_scoring/vision_maps_conversion.h"

namespace wildos_scoring {

// Jet colour map of a value in [0, 1] (blue .. red).
std_msgs::ColorRGBA jet(float value);

struct ScoredNode {
  Eigen::Vector3d position;
  std::vector<float> scores;  // N_bins; bin k centred on world yaw k * 2 pi / N_bins
};

// One TRIANGLE_LIST marker of annuli between inner and outer radius [m].
visualization_msgs::Marker scoreRings(const std_msgs::Header& header, const std::vector<ScoredNode>& nodes,
                                      double inner_radius = 0.35, double outer_radius = 0.7);

// The camera's maps as an rgb8 image: T_vis in inverse jet, F_vis above tau_front in
// jet over it, a circle at each node projection filled with the jet of its best score.
sensor_msgs::ImagePtr visionOverlay(const std_msgs::Header& header, const CameraMaps& maps,
                                    const std::vector<ScoredNode>& nodes, float tau_front);

}  // namespace wildos_scoring
