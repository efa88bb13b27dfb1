// Throttling per log line: the ROS *_THROTTLE macros throttle per call site, so one
// kind of bad input printed from a loop would hide every other kind for the period.
#pragma once

#include <chrono>
#include <string>
#include <unordered_map>

namespace wildos {

class LogThrottle {
 public:
  explicit LogThrottle(double period_s) : period_(period_s) {}
  // True when this line was not let through within the period (wall time: the
  // simulated clock may stand still while the simulator waits).
  bool due(const std::string& line) {
    const auto now = std::chrono::steady_clock::now();
    if (last_.size() > kMaxLines) last_.clear();  // lines with changing numbers: stay bounded
    auto [it, fresh] = last_.try_emplace(line, now);
    if (!fresh && std::chrono::duration<double>(now - it->second).count() < period_) return false;
    it->second = now;
    return true;
  }

 private:
  static constexpr size_t kMaxLines = 256;
  double period_;
  std::unordered_map<std::string, std::chrono::steady_clock::time_point> last_;
};

}  // namespace wildos
