// Which failures of the graph's saves are logged (ROS-free, for tests). A disk that is
// full or a folder that turned read-only makes every save fail the same way, every
// autosave period and at every ~save_graph call: one line says so when a failure of a
// new kind starts (another reason), the same failure again only every `repeat_period`
// seconds (with the count), and one line when saves work again.
#pragma once

#include <cstddef>
#include <string>

namespace wildos_navgraph {

class SaveFailureLog {
 public:
  explicit SaveFailureLog(double repeat_period_s) : repeat_period_(repeat_period_s) {}

  // A save failed for `reason` at `now` [s]: true when it is to be logged now.
  bool failed(const std::string& reason, double now);
  // A save succeeded: the number of saves that had failed since the last success
  // (log that saves work again when it is not 0).
  size_t succeeded();
  size_t failures() const { return failures_; }  // failed saves since the last success

 private:
  double repeat_period_;
  std::string last_reason_;  // of the last failure logged
  double last_logged_ = 0.0;
  size_t failures_ = 0;
};

}  // namespace wildos_navgraph
