#include "wildos_core/planning/planner_reconfigure.h"

#include <cmath>
#include <stdexcept>

namespace wildos {

PlannerTuning plannerTuning(const ScoredGraphPlannerParams& p, double progress_timeout, double blacklist_radius) {
  PlannerTuning t;
  t.alpha = p.alpha;
  t.epsilon = p.epsilon;
  t.commitment = p.commitment.enabled;
  t.commitment_cost_ratio = p.commitment.cost_ratio;
  t.d_local = p.d_local;
  t.progress_timeout = progress_timeout;
  t.blacklist_radius = blacklist_radius;
  return t;
}

ScoredGraphPlannerParams tunedPlannerParams(const ScoredGraphPlannerParams& params, const PlannerTuning& t) {
  ScoredGraphPlannerParams p = params;
  p.alpha = t.alpha;
  p.epsilon = t.epsilon;
  p.commitment.enabled = t.commitment;
  p.commitment.cost_ratio = t.commitment_cost_ratio;
  p.d_local = t.d_local;
  ScoredGraphPlanner check(p);  // the planner's own validation: throws std::invalid_argument
  return p;
}

void validateBlacklistTuning(const PlannerTuning& t) {
  if (!(t.progress_timeout > 0.0 && std::isfinite(t.progress_timeout)))
    throw std::invalid_argument("progress_timeout must be > 0 s");
  if (!(t.blacklist_radius >= 0.0 && std::isfinite(t.blacklist_radius)))
    throw std::invalid_argument("blacklist_radius must be >= 0 m");
}

bool plannerFieldsDiffer(const PlannerTuning& a, const PlannerTuning& b) {
  return a.alpha != b.alpha || a.epsilon != b.epsilon || a.commitment != b.commitment ||
         a.commitment_cost_ratio != b.commitment_cost_ratio || a.d_local != b.d_local;
}

ReconfigureChanges changes(const PlannerTuning& a, const PlannerTuning& b) {
  ReconfigureChanges c;
  c.add("alpha", a.alpha, b.alpha);
  c.add("epsilon", a.epsilon, b.epsilon);
  c.add("commitment", a.commitment, b.commitment);
  c.add("commitment_cost_ratio", a.commitment_cost_ratio, b.commitment_cost_ratio);
  c.add("d_local", a.d_local, b.d_local);
  c.add("progress_timeout", a.progress_timeout, b.progress_timeout);
  c.add("blacklist_radius", a.blacklist_radius, b.blacklist_radius);
  return c;
}

}  // namespace wildos
