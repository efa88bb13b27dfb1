// ReferenceFrontierScorer: Algorithm 8's scoring step (Eqs. 9-13) read literally — at
// full resolution, one plain Dijkstra per node and camera over every passable pixel,
// then a loop over every pixel and bin. Slow (seconds per frame); it is the oracle
// FrontierScorer is tested and benchmarked against. Shares no code with it beyond
// input validation and the camera model.
#pragma once

#include <vector>

#include "wildos_core/scoring/scoring_types.h"

namespace wildos {

class ReferenceFrontierScorer {
 public:
  // Throws std::invalid_argument for invalid parameters. `downscale` is ignored.
  explicit ReferenceFrontierScorer(const ScoringParams& params = {});

  // result[i] answers nodes[i]. Throws std::invalid_argument on bad input
  // (validateScoringInput).
  std::vector<NodeScore> score(const std::vector<CameraFrame>& cameras,
                               const std::vector<FrontierNode>& nodes,
                               const Eigen::Vector3d& robot) const;

  const ScoringParams& params() const { return params_; }

 private:
  ScoringParams params_;
};

}  // namespace wildos
