#include "wildos_sim/mission/mission_metrics.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace wildos_sim {

const char* outcomeName(MissionOutcome o) {
  switch (o) {
    case MissionOutcome::kRunning: return "running";
    case MissionOutcome::kSuccess: return "success";
    case MissionOutcome::kCollision: return "collision";
    case MissionOutcome::kTimeout: return "timeout";
    case MissionOutcome::kStuck: return "stuck";
  }
  return "unknown";
}

double successWeightedPathLength(bool success, double shortest, double driven) {
  if (!success || shortest <= 0.0) return success ? 1.0 : 0.0;
  return shortest / std::max(shortest, driven);
}

MeanInterval meanWithConfidence95(const std::vector<double>& samples) {
  MeanInterval out;
  out.n = samples.size();
  if (samples.empty()) return out;
  double sum = 0.0;
  for (double s : samples) sum += s;
  out.mean = sum / samples.size();
  if (samples.size() < 2) return out;
  double ss = 0.0;
  for (double s : samples) ss += (s - out.mean) * (s - out.mean);
  const double sd = std::sqrt(ss / (samples.size() - 1));
  // Two-sided 97.5 % quantiles of Student's t for 1..30 degrees of freedom.
  static constexpr std::array<double, 30> kT{
      12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
      2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
      2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  const size_t dof = samples.size() - 1;
  const double t = dof <= kT.size() ? kT[dof - 1] : 1.960;
  out.half_width = t * sd / std::sqrt(static_cast<double>(samples.size()));
  return out;
}

}  // namespace wildos_sim
