// SilenceWatch: which of a stage's input streams (its cameras) went silent while the others
// kept coming. A camera that stops is otherwise unseen: the oracle's vision maps just carry
// fewer cameras, and ExploRFM's synchroniser, which needs a set of all, stops without a word.
// A stream heard once and then missing for longer than the timeout (on the stamps of the
// streams still heard) is reported once; its return once too, with the length of the gap.
// A stamp far before the latest (the clock jumped back: a bag loop) restarts every stream's
// count from it, instead of taking every stream for silent or back.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace wildos {

class SilenceWatch {
 public:
  struct Event {
    std::string name;
    bool silent;  // true: went silent; false: came back
    double gap;   // [s] since it was last heard
  };

  // Throws std::invalid_argument unless the timeout [s] is finite and > 0.
  explicit SilenceWatch(double timeout);

  // The streams heard at `stamp` [s] (e.g. the cameras in one vision maps message); the
  // streams known but not among them are checked against the timeout. Returns the changes.
  std::vector<Event> heard(const std::vector<std::string>& names, double stamp);
  bool silent(const std::string& name) const;
  double timeout() const { return timeout_; }

 private:
  struct Stream {
    double last = 0.0;  // [s] stamp last heard
    bool silent = false;
  };
  double timeout_;
  std::map<std::string, Stream> streams_;
  double latest_ = 0.0;
  bool any_ = false;
};

}  // namespace wildos
