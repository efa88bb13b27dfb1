#include "wildos_planner/global_planner.h"

namespace wildos_planner {

const char* statusName(PlannerStatus status) {
  switch (status) {
    case PlannerStatus::kExactSolution: return "exact_solution";
    case PlannerStatus::kApproximateSolution: return "approximate_solution";
    case PlannerStatus::kNoSolution: return "no_solution";
    case PlannerStatus::kExhausted: return "exhausted";
    case PlannerStatus::kGoalReached: return "goal_reached";
    case PlannerStatus::kInvalidProblem: return "invalid_problem";
    case PlannerStatus::kTimeout: return "timeout";
  }
  return "unknown";
}

}  // namespace wildos_planner
