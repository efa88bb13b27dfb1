// Throttling per log line: the ROS *_THROTTLE macros throttle per call site, so one
// kind of bad input printed from a loop would hide every other kind for the period.
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <unordered_map>
#include <utility>

namespace wildos {

class LogThrottle {
 public:
  using Clock = std::function<std::chrono::steady_clock::time_point()>;
  // Wall time by default: the simulated clock may stand still while the simulator
  // waits. Tests pass a clock of their own.
  explicit LogThrottle(double period_s, Clock clock = &std::chrono::steady_clock::now)
      : period_(period_s), clock_(std::move(clock)) {}
  // True when this line was not let through within the period.
  bool due(const std::string& line) {
    const auto now = clock_();
    if (last_.size() > kMaxLines) last_.clear();  // lines with changing numbers: stay bounded
    auto [it, fresh] = last_.try_emplace(line, now);
    if (!fresh && std::chrono::duration<double>(now - it->second).count() < period_) return false;
    it->second = now;
    return true;
  }

 private:
  static constexpr size_t kMaxLines = 256;
  double period_;
  Clock clock_;
  std::unordered_map<std::string, std::chrono::steady_clock::time_point> last_;
};

}  // namespace wildos
