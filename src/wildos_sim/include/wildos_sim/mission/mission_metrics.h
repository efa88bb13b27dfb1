// The metrics the field reports for a navigation mission (REFERENCE-NOTES.md,
// "Metrics"): success, path length, time, SPL against the geodesic shortest
// path, and mean +- 95 % confidence interval over runs (the paper's statistic).
#pragma once

#include <string>
#include <vector>

namespace wildos_sim {

enum class MissionOutcome { kRunning, kSuccess, kCollision, kTimeout, kStuck };
const char* outcomeName(MissionOutcome o);

// Success weighted by path length: S * L / max(L, P), with L the shortest path
// length and P the length driven.
double successWeightedPathLength(bool success, double shortest, double driven);

struct MeanInterval {
  double mean = 0.0;
  double half_width = 0.0;  // 95 % confidence half width (Student t); 0 for one sample
  size_t n = 0;
};
MeanInterval meanWithConfidence95(const std::vector<double>& samples);

}  // namespace wildos_sim
