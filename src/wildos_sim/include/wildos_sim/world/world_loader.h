// Reads a World from a YAML world file (format and example: docs/WORLD_FORMAT.md), expanding
// fence rings and the `procedural:` block. Every error names the place: "<file>:<line>: ...".
#pragma once

#include <string>

#include "wildos_sim/world/world.h"

namespace wildos_sim {

// Reads and parses the file at `path`. Throws std::runtime_error "<path>:<line>: <problem>"
// (line 0 when the file cannot be read).
World loadWorld(const std::string& path);

// Parses world YAML; `source_name` stands for the file in error messages.
World parseWorld(const std::string& yaml_text, const std::string& source_name);

}  // namespace wildos_sim
