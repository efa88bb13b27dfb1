#include "wildos_navgraph/save_failure_log.h"

namespace wildos_navgraph {

bool SaveFailureLog::failed(const std::string& reason, double now) {
  ++failures_;
  const bool new_kind = failures_ == 1 || reason != last_reason_;
  if (!new_kind && now - last_logged_ < repeat_period_) return false;
  last_reason_ = reason;
  last_logged_ = now;
  return true;
}

size_t SaveFailureLog::succeeded() {
  const size_t failed = failures_;
  failures_ = 0;
  last_reason_.clear();
  return failed;
}

}  // namespace wildos_navgraph
