#include "wildos_core/util/compute_timer.h"

#include <ctime>

namespace wildos {
namespace {
double clockMs(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

double wallClockMs() { return clockMs(CLOCK_MONOTONIC); }
double threadCpuMs() { return clockMs(CLOCK_THREAD_CPUTIME_ID); }

void ComputeTimer::restart() {
  wall0_ms_ = wallClockMs();
  cpu0_ms_ = threadCpuMs();
}

ComputeTime ComputeTimer::elapsed() const {
  ComputeTime t;
  t.wall_ms = wallClockMs() - wall0_ms_;
  t.cpu_ms = threadCpuMs() - cpu0_ms_;
  return t;
}

}  // namespace wildos
