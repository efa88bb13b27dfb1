// What a user tunes on the goal triangulation while it runs (dynamic_reconfigure's
// Triangulation.cfg): the estimator and when a goal is published and confirmed. A change
// gives new GoalTriangulatorParams and EstimateConfirmationParams, validated by their own
// checks; a refused change throws std::invalid_argument with the reason.
#pragma once

#include <string>

#include "wildos_core/triangulation/estimate_confirmation.h"
#include "wildos_core/triangulation/triangulation_params.h"
#include "wildos_core/util/reconfigure_changes.h"

namespace wildos {

struct TriangulationTuning {
  std::string estimator = "robust";  // robust | paper (estimatorFromString's names)
  double outlier_angle = 0.052;      // [rad] robust: Tukey's cut-off
  int min_inlier_views = 3;          // a goal after this many inlier views (paper: kept views)
  // The confirmation up close (EstimateConfirmation); confirm_misses 0 turns it off.
  int confirm_misses = 4;
  double confirm_min_range = 2.0;    // [m]
  double confirm_range = 8.0;        // [m]
  double reject_radius = 5.0;        // [m]
  double approach_progress = 0.2;    // [m]
  bool confirm_lidar_goals = true;   // a LiDAR goal is forgotten for missing masks too
};

TriangulationTuning triangulationTuning(const GoalTriangulatorParams& triangulator,
                                        const EstimateConfirmationParams& confirmation, int min_inlier_views,
                                        bool confirm_lidar_goals);

struct TunedTriangulationParams {
  GoalTriangulatorParams triangulator;
  EstimateConfirmationParams confirmation;  // confirm_misses 0: no confirmation
};

// The parameters with the tuning's fields; throws std::invalid_argument with the reason
// (an unknown estimator, min_inlier_views < 1, confirm_misses < 0, validate()'s).
TunedTriangulationParams tunedTriangulationParams(const GoalTriangulatorParams& triangulator,
                                                  const EstimateConfirmationParams& confirmation,
                                                  const TriangulationTuning& tuning);

ReconfigureChanges changes(const TriangulationTuning& before, const TriangulationTuning& after);

}  // namespace wildos
