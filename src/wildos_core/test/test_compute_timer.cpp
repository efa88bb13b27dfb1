// ComputeTimer: wall time counts waits, thread CPU time counts only work done on
// the calling thread. Bounds are one-sided or generous: the machine is shared.
#include "wildos_core/util/compute_timer.h"

#include <chrono>
#include <string>
#include <thread>

#include <gtest/gtest.h>

namespace wildos {
namespace {

// Spins on this thread until it has used `cpu_ms` of CPU time.
void burnCpu(double cpu_ms) {
  const double until = threadCpuMs() + cpu_ms;
  volatile double sink = 0.0;
  while (threadCpuMs() < until)
    for (int i = 0; i < 1000; ++i) sink = sink + 1e-9 * i;
}

TEST(ComputeTimer, WorkCountsInBothClocks) {
  ComputeTimer timer;
  burnCpu(30.0);
  const ComputeTime t = timer.elapsed();
  EXPECT_GE(t.cpu_ms, 30.0);
  EXPECT_LT(t.cpu_ms, 1000.0);
  EXPECT_GE(t.wall_ms, t.cpu_ms - 0.5);  // a thread cannot use more CPU than time passes
}

TEST(ComputeTimer, SleepCountsInWallTimeOnly) {
  ComputeTimer timer;
  std::this_thread::sleep_for(std::chrono::milliseconds(60));
  const ComputeTime t = timer.elapsed();
  EXPECT_GE(t.wall_ms, 59.0);
  EXPECT_LT(t.cpu_ms, 10.0);
}

TEST(ComputeTimer, OtherThreadsWorkIsNotCounted) {
  ComputeTimer timer;
  std::thread worker([] { burnCpu(50.0); });
  worker.join();
  const ComputeTime t = timer.elapsed();
  EXPECT_LT(t.cpu_ms, 10.0);
  EXPECT_GE(t.wall_ms, 45.0);  // it waited for the worker's 50 ms of CPU
}

TEST(ComputeTimer, RestartStartsAgain) {
  ComputeTimer timer;
  burnCpu(30.0);
  timer.restart();
  const ComputeTime t = timer.elapsed();
  EXPECT_LT(t.cpu_ms, 10.0);
  EXPECT_GE(t.wall_ms, 0.0);
}

struct FakeHeader {
  double stamp = 0.0;
};
struct FakeComputeTimeMsg {  // the fields of wildos_msgs/ComputeTime
  FakeHeader header;
  std::string stage;
  double wall_ms = 0.0, cpu_ms = 0.0;
};

TEST(ComputeTimer, FillsAComputeTimeMessage) {
  const auto m = computeTimeMsg<FakeComputeTimeMsg>("scoring", 12.5, ComputeTime{3.0, 2.0});
  EXPECT_EQ(m.stage, "scoring");
  EXPECT_EQ(m.header.stamp, 12.5);
  EXPECT_EQ(m.wall_ms, 3.0);
  EXPECT_EQ(m.cpu_ms, 2.0);
}

}  // namespace
}  // namespace wildos
