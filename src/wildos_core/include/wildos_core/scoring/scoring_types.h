// What the frontier scorers (Sec. IV-E, Algorithm 8, Eqs. 9-13) take and give, shaped
// after one VisionMaps message: per camera T_vis, F_vis, K and pose; the frontier
// nodes F^geo_t with ids and 3D positions; the robot position x_T.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "wildos_core/graph/nav_graph.h"
#include "wildos_core/scoring/pinhole_camera.h"

namespace cv {
class Mat;  // the maps stay cv::Mat without putting OpenCV into every includer
}

namespace wildos {

// Parameters with the paper's names (Table I, D) plus the authors' refinements.
struct ScoringParams {
  int n_bins = 16;              // N_bins: bin k is centred on world yaw k * 2 pi / N_bins
  double d_score_max = 9.0;     // d^score_max [m]: robot-node ground (xy) distance limit
  float tau_trav = 0.9f;        // tau_trav: a pixel is passable iff T_vis > tau_trav
  float epsilon = 1e-3f;        // epsilon of w(p) = 1 / (T_vis(p) + epsilon)
  float tau_front = 0.6f;       // tau_front: F_conf = F_vis where F_vis > tau_front, else 0
  // Authors' refinements of F_conf (REFERENCE-NOTES): zero where T_vis < tau_front_trav
  // (a frontier must stand on ground the robot can drive; 0 disables), then a
  // morphological opening with a frontier_opening x frontier_opening square (removes
  // speckle thinner than the kernel; <= 1 disables). Kernel size in full-resolution px.
  float tau_front_trav = 0.9f;
  int frontier_opening = 20;
  // FrontierScorer only: the MCIP runs on T_vis downscaled by this factor (1 / an
  // integer block size; 1 = full resolution, exact). See FrontierScorer. The authors
  // use 0.25; measured here it misses the reference by up to 0.18 where passages of
  // a few pixels decide (docs/BENCHMARKS.md), 0.5 stays within 0.003.
  double downscale = 0.5;
  // FrontierScorer only: a node is also scored on blocks pooled the other way (a block
  // passable if any pixel is); where the two differ by more than gap_tolerance in a
  // bin, a gap or barrier narrower than a block decides, and the node is re-scored at
  // full resolution. >= 1 disables the check.
  float gap_tolerance = 0.01f;
  // [m] Beyond the paper: a node this near the robot that a camera does not see (it is
  // under or just behind the robot: every node the graph adds where the robot stands)
  // is scored from that camera's bottom-centre pixel, the ground just ahead of the
  // robot. In Algorithm 8 such nodes stay unscored (s_def = 0.3 against 0.8-0.95 for
  // open ground seen), so the newest frontiers cost most and the robot drove back to
  // old ones it had seen. 0: the paper's (only projected nodes are scored).
  double footprint_radius = 0.0;
};

// Throws std::invalid_argument naming the offending parameter.
void validateScoringParams(const ScoringParams& params);

// The pixel a node's image path starts from in one camera: its projection, else the
// bottom-centre pixel when the node lies within footprint_radius of the robot; none
// when the camera does not see the node.
std::optional<Pixel> sourcePixel(const PinholeCamera& camera, const Eigen::Vector3d& node,
                                 const Eigen::Vector3d& robot, const ScoringParams& params);

// h^(k)_goal: the unit world heading at the centre of bin k.
Eigen::Vector2d binHeading(int k, int n_bins);

// One camera of a VisionMaps message. The maps are CV_32FC1 of the camera's size
// (rows = height). NaN pixels count as untraversable / no frontier; other values are
// clamped to [0, 1]. The scorer only reads the maps during the call.
struct CameraFrame {
  PinholeCamera camera;
  const cv::Mat* T_vis = nullptr;  // traversability
  const cv::Mat* F_vis = nullptr;  // visual frontiers
};

// A frontier node v_i in F^geo_t. Graph nodes are 2D: the caller supplies z (the
// ground height under the node, e.g. from the elevation map or the robot's z).
struct FrontierNode {
  NodeId id = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  // mean(frontier points) - position; only the default score uses it (zero = unknown).
  Eigen::Vector2d frontier_heading = Eigen::Vector2d::Zero();
};

// A scorer's answer for one node this frame.
struct NodeScore {
  bool valid = false;         // pi(v_i) valid in at least one camera
  std::vector<float> scores;  // s^(k), k = 0..N_bins-1, max over the valid cameras; empty if !valid
};

// Throws std::invalid_argument for a missing, empty, non-CV_32FC1 or mis-sized map of
// camera `index`, or a non-finite robot or node position.
void validateScoringInput(const std::vector<CameraFrame>& cameras,
                          const std::vector<FrontierNode>& nodes, const Eigen::Vector3d& robot);

// Ground (xy) distance, used for d^score_max and D.
inline double groundDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a.head<2>() - b.head<2>()).norm();
}

}  // namespace wildos
