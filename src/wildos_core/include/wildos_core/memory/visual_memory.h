// VisualMemory: what the robot saw and where, kept on the navigation graph so that a
// later query can be answered without searching again (beyond the paper, which keeps
// only geometry in the graph).
//
// Per camera frame, ExploRFM's language-space patch features F_lang are pooled into at
// most k entries: the most distinctive patch (farthest from the frame's mean feature)
// seeds a 4-connected region of patches within cluster_cosine of it, the region's mean
// becomes an entry, and so on for the next most distinctive patch left. An entry keeps
// its mean feature quantised to 8 bits with a per-entry scale, the bearing ray from the
// camera through the region's pixel centroid (the fixed frame), a flat-ground depth when
// the region's bottom lies on the ground in front of the camera, its stamp and the graph
// node nearest the camera. Memory is bounded by a per-node cap and a mission-wide byte
// budget; the least distinctive entries go first.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wildos {

struct VisualMemoryParams {
  size_t entries_per_view = 4;      // k: entries kept from one camera frame
  float cluster_cosine = 0.85f;     // a patch joins a region when cos(patch, seed) >= this
  float min_distinctiveness = 0.0f; // 1 - cos(region mean, frame mean) below this: not kept
  size_t max_entries_per_node = 24; // per-node cap
  // Mission-wide budget: bytes_per_node times the nodes holding entries (an average),
  // and max_total_bytes if > 0. Entry size: entryBytes(D).
  size_t bytes_per_node = 4096;
  size_t max_total_bytes = 0;
  double max_ground_depth = 40.0;   // [m] a flat-ground depth beyond this is not kept
};

// Throws std::invalid_argument when a value is out of its domain.
void validate(const VisualMemoryParams& params);

// One camera frame's patch features, channel-last [height][width][dim], with the camera
// it was seen by: K for an image of image_width x image_height (patch (x, y) covers the
// pixels of cell (x, y) of a height x width grid over it), the optical frame's pose in
// the fixed frame, and the ground's height there (NaN: unknown, no depth).
struct MemoryFrame {
  int height = 0, width = 0, dim = 0;
  const float* data = nullptr;
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  int image_width = 0, image_height = 0;
  Eigen::Isometry3d T_world_optical = Eigen::Isometry3d::Identity();
  double ground_z = std::numeric_limits<double>::quiet_NaN();
};

struct MemoryEntry {
  uint32_t node = 0;                                   // graph node nearest the camera
  double stamp = 0.0;                                  // [s]
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();    // camera centre, fixed frame
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit, through the region's centroid
  float depth = std::numeric_limits<float>::quiet_NaN();  // [m] along direction; NaN: unknown
  float distinctiveness = 0.0f;                        // 1 - cos(region mean, frame mean)
  uint16_t patches = 0;                                // patches pooled
  float scale = 0.0f;                                  // feature[d] = scale * code[d]
  std::vector<int8_t> code;                            // D values
  float code_norm = 0.0f;                              // |code| (derived, not stored)

  // The cosine of the entry's feature with a unit query (D values), from the codes.
  float cosine(const float* unit_query) const;
  std::vector<float> feature() const;  // decoded, not renormalised
};

// Bytes one entry takes in memory accounting and on file.
size_t entryBytes(int dim);

// 8-bit symmetric quantisation with a per-vector scale (max |v| / 127). For a unit vector
// and a unit query the cosine error is at most sqrt(D) * scale / 2 / |decoded| and, for
// features spread over many channels, far smaller (see the gtest's stated bound).
void quantise(const std::vector<float>& v, float& scale, std::vector<int8_t>& code);

class VisualMemory {
 public:
  // Throws std::invalid_argument on bad parameters.
  explicit VisualMemory(const VisualMemoryParams& params = VisualMemoryParams());

  // Pools the frame into at most k entries on `node` and enforces the caps. Returns the
  // entries added (after the caps: an entry can be dropped at once). Throws
  // std::invalid_argument, the memory unchanged, on a malformed frame: a size that is not
  // positive, a D other than the memory's (the first frame sets it), a non-finite
  // feature, an all-zero patch, a non-finite or non-rigid pose, bad K.
  size_t addFrame(uint32_t node, double stamp, const MemoryFrame& frame);

  // Adds one entry as is (loading, tests); enforces the caps. Throws on a wrong D or a
  // non-finite field.
  void addEntry(MemoryEntry entry);

  // Cosine of every entry with the query (D values, normalised here), in entries() order.
  // Throws std::invalid_argument on a wrong D, a non-finite or zero query.
  std::vector<float> similarities(const std::vector<float>& query) const;

  // Entries in insertion order among the kept ones (ids ascending).
  std::vector<const MemoryEntry*> entries() const;
  size_t size() const { return entries_.size(); }
  size_t bytes() const { return entries_.size() * entryBytes(dim_); }
  size_t nodes() const { return per_node_.size(); }
  size_t budgetBytes() const;
  int dim() const { return dim_; }  // 0 until the first frame
  const VisualMemoryParams& params() const { return params_; }
  void clear();

  // Versioned binary file (see visual_memory.cpp), written atomically. Throws
  // std::runtime_error on I/O errors; load throws on a malformed, truncated or foreign
  // file and leaves the memory unchanged.
  void save(const std::string& path) const;
  void load(const std::string& path);
  // load() when the file exists; false (the memory unchanged) when it does not: a graph
  // saved before the memory existed has none beside it.
  bool loadIfExists(const std::string& path);
  void write(std::ostream& out) const;
  void read(std::istream& in);

 private:
  using Key = std::pair<float, uint64_t>;  // (distinctiveness, id): the first to drop first
  void insert(MemoryEntry entry);
  void erase(uint64_t id);
  void enforceCaps(uint32_t node);

  VisualMemoryParams params_;
  int dim_ = 0;
  uint64_t next_id_ = 0;
  std::map<uint64_t, MemoryEntry> entries_;  // by id: insertion order
  std::set<Key> by_distinctiveness_;
  std::unordered_map<uint32_t, std::set<Key>> per_node_;
};

// The memory file beside a graph file: <graph>.vmem.
std::string memoryPathFor(const std::string& graph_path);

}  // namespace wildos
