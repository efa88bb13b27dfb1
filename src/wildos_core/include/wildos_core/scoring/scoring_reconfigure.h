// What a user tunes on the frontier scoring while it runs (dynamic_reconfigure's
// Scoring.cfg): tau_trav, tau_front, d_score_max, s_def. A change gives new ScoringParams
// and FrontierScoreMemoryParams, validated by their own checks; a refused change throws
// std::invalid_argument with the reason and leaves the caller's values alone.
#pragma once

#include "wildos_core/scoring/frontier_score_memory.h"
#include "wildos_core/scoring/scoring_types.h"
#include "wildos_core/util/reconfigure_changes.h"

namespace wildos {

struct ScoringTuning {
  double tau_trav = 0.9;     // tau_trav: a pixel is passable iff T_vis > tau_trav
  double tau_front = 0.6;    // tau_front: F_conf = F_vis where F_vis > tau_front
  double d_score_max = 9.0;  // [m] d^score_max: farther frontier nodes are not scored
  double s_def = 0.3;        // s_def: the score of a frontier node no camera has seen
};

ScoringTuning scoringTuning(const ScoringParams& scoring, const FrontierScoreMemoryParams& memory);

struct TunedScoringParams {
  ScoringParams scoring;
  FrontierScoreMemoryParams memory;
};

// The parameters with the tuning's fields; throws std::invalid_argument with the reason
// (validateScoringParams', FrontierScoreMemory's).
TunedScoringParams tunedScoringParams(const ScoringParams& scoring, const FrontierScoreMemoryParams& memory,
                                      const ScoringTuning& tuning);

ReconfigureChanges changes(const ScoringTuning& before, const ScoringTuning& after);

}  // namespace wildos
