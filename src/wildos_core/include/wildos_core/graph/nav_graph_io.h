// Saving and loading a NavGraph, so that a restarted robot continues a mission
// with its memory. A small versioned text format (one node or edge per line).
#pragma once

#include <string>

#include "wildos_core/graph/nav_graph.h"

namespace wildos {

// Writes atomically (temporary file, then rename). Throws std::runtime_error.
void saveNavGraph(const NavGraph& graph, const std::string& path);

// Replaces graph's nodes and edges by the file's. Throws std::runtime_error with
// the line number on a malformed file; graph is unchanged then.
void loadNavGraph(NavGraph& graph, const std::string& path);

}  // namespace wildos
