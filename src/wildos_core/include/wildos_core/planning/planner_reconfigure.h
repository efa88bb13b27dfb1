// What a user tunes on the planner while it runs (dynamic_reconfigure's Planner.cfg),
// and how a change is applied: the new ScoredGraphPlannerParams are the old ones with
// the tuned fields replaced, validated by the planner's own checks. A refused change
// throws std::invalid_argument with the reason and leaves the caller's values alone.
#pragma once

#include "wildos_core/planning/scored_graph_planner.h"
#include "wildos_core/util/reconfigure_changes.h"

namespace wildos {

struct PlannerTuning {
  double alpha = 20.0;                  // alpha of z(s) = 1 - alpha ln(s + epsilon)
  double epsilon = 1e-3;                // epsilon of z(s)
  bool commitment = false;              // hold the chosen frontier
  double commitment_cost_ratio = 1.2;   // ... while it costs at most this times the best
  double d_local = 5.0;                 // [m] the local goal along the path
  // The PlannerNodelet's blacklisting (no planner plugin sees these).
  double progress_timeout = 20.0;       // [s] without progress: the frontier is blacklisted
  double blacklist_radius = 5.0;        // [m] frontier nodes this near it go too
};

// The tunable fields of the planner's parameters, with the nodelet's blacklisting.
PlannerTuning plannerTuning(const ScoredGraphPlannerParams& params, double progress_timeout,
                            double blacklist_radius);

// `params` with the tuning's planner fields; throws std::invalid_argument with the
// planner's reason (alpha must be > 0, epsilon >= 0, cost_ratio >= 1, ...).
ScoredGraphPlannerParams tunedPlannerParams(const ScoredGraphPlannerParams& params, const PlannerTuning& tuning);

// Throws std::invalid_argument unless progress_timeout > 0 and blacklist_radius >= 0 (finite).
void validateBlacklistTuning(const PlannerTuning& tuning);

// Whether a field the planner plugin owns (not the blacklisting) differs.
bool plannerFieldsDiffer(const PlannerTuning& a, const PlannerTuning& b);

ReconfigureChanges changes(const PlannerTuning& before, const PlannerTuning& after);

}  // namespace wildos
