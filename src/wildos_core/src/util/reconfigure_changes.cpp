#include "wildos_core/util/reconfigure_changes.h"

#include <algorithm>
#include <cstdio>

namespace wildos {
namespace {

std::string format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);  // 20 -> 10, 0.001 -> 0.01: as a user typed them
  return buf;
}

}  // namespace

void ReconfigureChanges::add(const std::string& name, double before, double after) {
  // NaN != NaN: a NaN asked for is a change (and refused by the validation).
  if (before != after) record(name, format(before), format(after));
}

void ReconfigureChanges::add(const std::string& name, int before, int after) {
  if (before != after) record(name, std::to_string(before), std::to_string(after));
}

void ReconfigureChanges::add(const std::string& name, bool before, bool after) {
  if (before != after) record(name, before ? "true" : "false", after ? "true" : "false");
}

void ReconfigureChanges::add(const std::string& name, const std::string& before, const std::string& after) {
  if (before != after) record(name, "'" + before + "'", "'" + after + "'");
}

bool ReconfigureChanges::changed(const std::string& name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

void ReconfigureChanges::record(const std::string& name, const std::string& before, const std::string& after) {
  names_.push_back(name);
  if (!text_.empty()) text_ += ", ";
  text_ += name + " " + before + " -> " + after;
}

}  // namespace wildos
