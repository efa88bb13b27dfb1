// ReconfigureChanges: what a live reconfiguration (dynamic_reconfigure) changed, as the
// one line a nodelet logs when it accepts it: "alpha 20 -> 10, commitment true -> false".
// ROS-free, so that each stage's apply-and-validate helper is tested without a master.
#pragma once

#include <string>
#include <vector>

namespace wildos {

class ReconfigureChanges {
 public:
  // Each records the value only when it changed.
  void add(const std::string& name, double before, double after);
  void add(const std::string& name, int before, int after);
  void add(const std::string& name, bool before, bool after);
  void add(const std::string& name, const std::string& before, const std::string& after);

  bool empty() const { return names_.empty(); }
  bool changed(const std::string& name) const;
  const std::vector<std::string>& names() const { return names_; }
  // "name old -> new" for each change, comma-separated, in the order added.
  const std::string& str() const { return text_; }

 private:
  void record(const std::string& name, const std::string& before, const std::string& after);

  std::vector<std::string> names_;
  std::string text_;
};

}  // namespace wildos
