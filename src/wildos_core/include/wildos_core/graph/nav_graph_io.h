// Saving and loading a NavGraph, so that a restarted robot continues a mission
// with its memory. A small versioned text format (one node or edge per line).
#pragma once

#include <ostream>
#include <string>

#include "wildos_core/graph/nav_graph.h"

namespace wildos {

// Writes the graph in the current format (see nav_graph_io.cpp); every value is
// written with enough digits to read back exactly.
void writeNavGraph(const NavGraph& graph, std::ostream& out);
std::string navGraphText(const NavGraph& graph);

// Replaces `path` atomically (wildos_core/util/atomic_file.h) and keeps the file
// it replaces as <path>.bak. Throws std::runtime_error (disk full, no such folder,
// ...); `path` is unchanged and no temporary file is left then.
void saveNavGraph(const NavGraph& graph, const std::string& path);
// The same for a text made by navGraphText (e.g. taken under a lock, written outside it).
void saveNavGraphText(const std::string& text, const std::string& path);

// Replaces graph's nodes and edges by the file's. Throws std::runtime_error with
// the file and line number on a malformed, truncated or corrupt file (counts too
// large for the file's size are refused before anything is allocated); graph is
// unchanged then.
void loadNavGraph(NavGraph& graph, const std::string& path);

}  // namespace wildos
