#include "wildos_core/scoring/score_frame.h"

#include <stdexcept>

namespace wildos {

size_t scoreFrame(FrontierScorer& scorer, FrontierScoreMemory& memory,
                  const std::vector<CameraFrame>& cameras,
                  const std::vector<FrontierNode>& frontiers, const Eigen::Vector3d& robot) {
  if (scorer.params().n_bins != memory.params().n_bins)
    throw std::invalid_argument("scoreFrame: the scorer and the memory disagree on N_bins");
  if (!robot.allFinite()) throw std::invalid_argument("scoreFrame: the robot position is not finite");
  std::vector<FrontierNode> asked;
  std::vector<size_t> where;
  for (size_t i = 0; i < frontiers.size(); ++i)
    if (memory.wantsScore(frontiers[i], robot)) {
      asked.push_back(frontiers[i]);
      where.push_back(i);
    }
  const std::vector<NodeScore> answers = scorer.score(cameras, asked, robot);
  std::vector<NodeScore> fresh(frontiers.size());  // not asked: not scored this frame
  for (size_t j = 0; j < where.size(); ++j) fresh[where[j]] = answers[j];
  memory.update(frontiers, fresh, robot);
  return asked.size();
}

}  // namespace wildos
