// The cameras a stage refused from one vision maps message, as one log line:
// "2 of 3 cameras refused (a: why; b: why)". One line per message, not one per camera and
// reason: a burst of malformed maps would otherwise print a line for every camera, image and
// kind of damage, and no line would say how many cameras were left.
#pragma once

#include <string>
#include <vector>

namespace wildos {

inline std::string refusedCameras(const std::vector<std::string>& errors, size_t cameras) {
  std::string line = std::to_string(errors.size()) + " of " + std::to_string(cameras) + " cameras refused (";
  for (size_t i = 0; i < errors.size(); ++i) line += (i ? "; " : "") + errors[i];
  return line + ")";
}

}  // namespace wildos
