#include "wildos_core/util/silence_watch.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wildos {

SilenceWatch::SilenceWatch(double timeout) : timeout_(timeout) {
  if (!std::isfinite(timeout_) || timeout_ <= 0.0)
    throw std::invalid_argument("camera_silence_timeout must be a finite number > 0 [s]");
}

std::vector<SilenceWatch::Event> SilenceWatch::heard(const std::vector<std::string>& names, double stamp) {
  std::vector<Event> events;
  if (any_ && stamp < latest_ - timeout_) {
    // The clock jumped back: gaps measured across the jump mean nothing.
    for (auto& [name, s] : streams_) s.last = stamp;
    latest_ = stamp;
  }
  any_ = true;
  latest_ = std::max(latest_, stamp);
  for (const std::string& name : names) {
    auto [it, added] = streams_.try_emplace(name);
    Stream& s = it->second;
    if (!added && s.silent) events.push_back({name, false, stamp - s.last});
    s.silent = false;
    s.last = std::max(s.last, stamp);
    if (added) s.last = stamp;
  }
  for (auto& [name, s] : streams_) {
    if (s.silent || std::find(names.begin(), names.end(), name) != names.end()) continue;
    if (stamp - s.last > timeout_) {
      s.silent = true;
      events.push_back({name, true, stamp - s.last});
    }
  }
  return events;
}

bool SilenceWatch::silent(const std::string& name) const {
  const auto it = streams_.find(name);
  return it != streams_.end() && it->second.silent;
}

}  // namespace wildos
