// Where the navigation-graph nodelet may write its graph (ROS-free, for tests).
// A ~save_graph request may only write inside the graph folder (~graph_dir, by
// default the folder of ~graph_file): the service must not let any caller replace
// any file the manager's user can write. And a graph file that the nodelet did not
// load or write (it failed to load, or it was left from another run) is never
// overwritten: the caller must name another file.
#pragma once

#include <filesystem>
#include <set>
#include <string>

namespace wildos_navgraph {

class GraphFilePolicy {
 public:
  struct Target {
    bool ok = false;
    std::string path;    // the file to write (absolute, symlinks resolved) when ok
    std::string reason;  // why not, when !ok
  };

  // folder empty: the folder of graph_file. Both may be empty (then nothing may be saved).
  GraphFilePolicy(const std::string& graph_file, const std::string& folder);

  // The file a request writes: empty = the graph file, relative = inside the folder.
  Target resolve(const std::string& requested) const;
  // Saves to `path` (relative: in the folder) are refused from now on.
  void keep(const std::string& path);
  bool kept(const std::string& path) const;

  const std::string& graphFile() const { return graph_file_; }
  const std::string& folder() const { return folder_; }

 private:
  std::filesystem::path absolutePath(const std::string& path) const;  // relative: in the folder

  std::string graph_file_, folder_;
  std::set<std::string> kept_;  // resolved paths never to overwrite
};

}  // namespace wildos_navgraph
