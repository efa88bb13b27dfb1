// Algorithm 8 for one VisionMaps message: ask the memory which frontier nodes want
// fresh scores (new, or the robot is closer than D), score only those, and update
// S_t / D_t of every node in F^geo_t. What a scoring nodelet calls per message.
#pragma once

#include <vector>

#include "wildos_core/scoring/frontier_score_memory.h"
#include "wildos_core/scoring/frontier_scorer.h"

namespace wildos {

// Returns how many nodes were handed to the scorer. Throws std::invalid_argument on
// bad input (see FrontierScorer::score and FrontierScoreMemory::update); the memory
// is unchanged then. The scorer and memory must agree on N_bins.
size_t scoreFrame(FrontierScorer& scorer, FrontierScoreMemory& memory,
                  const std::vector<CameraFrame>& cameras,
                  const std::vector<FrontierNode>& frontiers, const Eigen::Vector3d& robot);

}  // namespace wildos
