// FrontierScorer: the scoring step of Algorithm 8 (Eqs. 9-13, multi-heading), fast.
// For each frontier node valid in a camera (projects inside the image, in front of
// it, within d^score_max of the robot):
//   s^(k) = max_p G_conf(p, k) * R_conf(pi(v_i), p) * F_conf(p),
//   G_conf = (3 + h_p . h^(k)_goal) / 4,  R_conf = 1 - tanh(MCIP / (H + W)),
// then the per-bin max over the cameras. How it differs from the literal reading
// (ReferenceFrontierScorer), and why it stays close:
//  - the MCIP runs on blocks of 1/downscale x 1/downscale pixels, normalised by the
//    downscaled H + W (the authors' choice). A block is passable only if all of its
//    pixels are (min-pooling: thin barriers survive); its weight is the mean w of its
//    pixels. A block holding a frontier pixel but also an impassable one can be
//    entered, not crossed.
//  - G_conf * F_conf is not pooled: each block keeps, per bin, the max over its own
//    full-resolution frontier pixels, so only R_conf is approximated.
//  - the Dijkstra stops once no unvisited block can raise any bin: R_conf falls with
//    the cost, so R_conf(lower bound) * max G_conf F_conf <= s^(k) for every k ends it.
//  - a node is also scored on blocks pooled the other way (passable if any pixel
//    is); if that changes a bin by more than gap_tolerance, a gap or barrier thinner
//    than a block decides, and the node is scored at full resolution (exact).
//  - per camera, the frontier pixels, their headings and the blocks are computed
//    once per frame and shared by all nodes; buffers are reused across calls.
#pragma once

#include <memory>
#include <vector>

#include "wildos_core/scoring/scoring_types.h"

namespace wildos {

class FrontierScorer {
 public:
  // Throws std::invalid_argument for invalid parameters.
  explicit FrontierScorer(const ScoringParams& params = {});
  ~FrontierScorer();
  FrontierScorer(FrontierScorer&&) noexcept;
  FrontierScorer& operator=(FrontierScorer&&) noexcept;

  // result[i] answers nodes[i]. Throws std::invalid_argument on bad input
  // (validateScoringInput). Not thread-safe (shared buffers).
  std::vector<NodeScore> score(const std::vector<CameraFrame>& cameras,
                               const std::vector<FrontierNode>& nodes,
                               const Eigen::Vector3d& robot);

  const ScoringParams& params() const { return params_; }

  // What the last score() call did: (node, camera) pairs scored, and how many of
  // them were re-scored at full resolution (gap check or an impassable node pixel).
  struct Stats {
    size_t evaluations = 0;
    size_t full_resolution = 0;
    size_t cells_visited = 0;  // Dijkstra cells settled, all levels
  };
  const Stats& lastStats() const { return stats_; }

 private:
  struct Buffers;
  ScoringParams params_;
  std::unique_ptr<Buffers> buffers_;
  Stats stats_;
};

}  // namespace wildos
