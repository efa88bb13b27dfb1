#include "wildos_navgraph/graph_file_policy.h"

#include <algorithm>
#include <filesystem>

namespace wildos_navgraph {
namespace fs = std::filesystem;
namespace {

// Absolute, with "..", "." and the symlinks of the existing part resolved: a path
// cannot leave the folder through a symlink or "..".
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal() : r;
}

bool inside(const fs::path& file, const fs::path& folder) {
  const fs::path parent = file.parent_path();
  auto f = folder.begin(), p = parent.begin();
  for (; f != folder.end(); ++f, ++p) {
    if (f->empty()) continue;  // the empty last element of a trailing "/"
    if (p == parent.end() || *p != *f) return false;
  }
  return true;
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && std::equal(tail.rbegin(), tail.rend(), s.rbegin());
}

}  // namespace

GraphFilePolicy::GraphFilePolicy(const std::string& graph_file, const std::string& folder)
    : graph_file_(graph_file), folder_(folder) {
  if (folder_.empty() && !graph_file_.empty())
    folder_ = fs::absolute(graph_file_).parent_path().string();
}

GraphFilePolicy::Target GraphFilePolicy::resolve(const std::string& requested) const {
  Target t;
  const std::string asked = requested.empty() ? graph_file_ : requested;
  if (asked.empty()) {
    t.reason = "no path given and ~graph_file is not set";
    return t;
  }
  if (folder_.empty()) {
    t.reason = "no graph folder: set ~graph_dir or ~graph_file";
    return t;
  }
  const fs::path folder = resolved(folder_);
  const fs::path file = absolutePath(asked);
  if (!inside(file, folder)) {
    t.reason = "refusing to write " + asked + ": outside the graph folder " + folder.string() +
               " (~graph_dir)";
    return t;
  }
  if (endsWith(file.string(), ".tmp") || endsWith(file.string(), ".bak") ||
      file.filename().empty()) {
    t.reason = "refusing to write " + asked + ": not a file name a graph may have (" +
               "names ending in .tmp and .bak are the saves' own temporary and backup files)";
    return t;
  }
  if (kept_.count(file.string())) {
    t.reason = "refusing to overwrite " + file.string() +
               ": this graph file was not loaded (see the log at start) and is kept as it is; "
               "give another path to save the current graph";
    return t;
  }
  t.ok = true;
  t.path = file.string();
  return t;
}

fs::path GraphFilePolicy::absolutePath(const std::string& path) const {
  return resolved(fs::path(path).is_absolute() ? fs::path(path) : fs::path(folder_) / path);
}

void GraphFilePolicy::keep(const std::string& path) { kept_.insert(absolutePath(path).string()); }

bool GraphFilePolicy::kept(const std::string& path) const {
  return kept_.count(absolutePath(path).string()) > 0;
}

}  // namespace wildos_navgraph
