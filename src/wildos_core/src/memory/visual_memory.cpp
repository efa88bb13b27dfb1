#include "wildos_core/memory/visual_memory.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <istream>
#include <ostream>
#include <stdexcept>

#include "wildos_core/triangulation/triangulation_view.h"
#include "wildos_core/util/atomic_file.h"

namespace wildos {
namespace {

// Format (version 1), little-endian as written by this machine's float and integer types:
//   "WOSVMEM\0" u32 version i32 D u64 count
//   count x { u32 node f64 stamp f64[3] origin f32[3] direction f32 depth
//             f32 distinctiveness u16 patches f32 scale i8[D] code }
//   "END\0" u64 count
constexpr char kMagic[8] = {'W', 'O', 'S', 'V', 'M', 'E', 'M', '\0'};
constexpr char kEnd[4] = {'E', 'N', 'D', '\0'};
constexpr uint32_t kVersion = 1;
constexpr size_t kEntryHeaderBytes = 4 + 8 + 24 + 12 + 4 + 4 + 2 + 4;
constexpr int kMaxDim = 1 << 16;

template <typename T>
void put(std::ostream& out, const T& v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <typename T>
T get(std::istream& in, const char* what) {
  T v;
  if (!in.read(reinterpret_cast<char*>(&v), sizeof v))
    throw std::runtime_error(std::string("visual memory file truncated (reading ") + what + ")");
  return v;
}

float codeNorm(const std::vector<int8_t>& code) {
  double s = 0.0;
  for (int8_t c : code) s += static_cast<double>(c) * c;
  return static_cast<float>(std::sqrt(s));
}

void checkEntry(const MemoryEntry& e, int dim) {
  auto fail = [](const char* what) { throw std::invalid_argument(std::string("visual memory entry: ") + what); };
  if (static_cast<int>(e.code.size()) != dim) fail("feature dimension differs from the memory's");
  if (!e.origin.allFinite() || !e.direction.allFinite() || std::abs(e.direction.norm() - 1.0) > 1e-3)
    fail("origin or direction not finite, or direction not unit");
  if (!std::isfinite(e.stamp) || !std::isfinite(e.distinctiveness) || !(std::isfinite(e.scale) && e.scale > 0.f))
    fail("stamp, distinctiveness or scale not finite (or scale <= 0)");
  if (!std::isnan(e.depth) && !(std::isfinite(e.depth) && e.depth > 0.f)) fail("depth neither NaN nor > 0");
  if (codeNorm(e.code) == 0.f) fail("all-zero feature");
}

}  // namespace

void validate(const VisualMemoryParams& p) {
  auto fail = [](const char* what) { throw std::invalid_argument(std::string("VisualMemoryParams: ") + what); };
  if (p.entries_per_view < 1) fail("entries_per_view < 1");
  if (!(p.cluster_cosine > -1.f && p.cluster_cosine <= 1.f)) fail("cluster_cosine not in (-1, 1]");
  if (!(p.min_distinctiveness >= 0.f && p.min_distinctiveness <= 2.f)) fail("min_distinctiveness not in [0, 2]");
  if (p.max_entries_per_node < 1) fail("max_entries_per_node < 1");
  if (p.bytes_per_node < 1) fail("bytes_per_node < 1");
  if (!(p.max_ground_depth > 0.0)) fail("max_ground_depth <= 0");
}

size_t entryBytes(int dim) { return kEntryHeaderBytes + static_cast<size_t>(std::max(dim, 0)); }

std::string memoryPathFor(const std::string& graph_path) { return graph_path + ".vmem"; }

void quantise(const std::vector<float>& v, float& scale, std::vector<int8_t>& code) {
  float m = 0.f;
  for (float x : v) m = std::max(m, std::abs(x));
  scale = m > 0.f ? m / 127.f : 0.f;
  code.resize(v.size());
  for (size_t d = 0; d < v.size(); ++d)
    code[d] = scale > 0.f ? static_cast<int8_t>(std::lround(std::clamp(v[d] / scale, -127.f, 127.f))) : 0;
}

float MemoryEntry::cosine(const float* q) const {
  // The scale cancels in the cosine: only the codes and their norm count.
  float dot = 0.f;
  const int8_t* c = code.data();
  for (size_t d = 0, n = code.size(); d < n; ++d) dot += static_cast<float>(c[d]) * q[d];
  return code_norm > 0.f ? dot / code_norm : 0.f;
}

std::vector<float> MemoryEntry::feature() const {
  std::vector<float> f(code.size());
  for (size_t d = 0; d < code.size(); ++d) f[d] = scale * code[d];
  return f;
}

VisualMemory::VisualMemory(const VisualMemoryParams& params) : params_(params) { validate(params_); }

void VisualMemory::clear() {
  entries_.clear();
  by_distinctiveness_.clear();
  per_node_.clear();
  dim_ = 0;
}

size_t VisualMemory::budgetBytes() const {
  const size_t average = params_.bytes_per_node * per_node_.size();
  return params_.max_total_bytes > 0 ? std::min(average, params_.max_total_bytes) : average;
}

std::vector<const MemoryEntry*> VisualMemory::entries() const {
  std::vector<const MemoryEntry*> out;
  out.reserve(entries_.size());
  for (const auto& [id, e] : entries_) out.push_back(&e);
  return out;
}

void VisualMemory::insert(MemoryEntry entry) {
  entry.code_norm = codeNorm(entry.code);
  const uint64_t id = next_id_++;
  const Key key{entry.distinctiveness, id};
  by_distinctiveness_.insert(key);
  per_node_[entry.node].insert(key);
  entries_.emplace(id, std::move(entry));
}

void VisualMemory::erase(uint64_t id) {
  const auto it = entries_.find(id);
  const Key key{it->second.distinctiveness, id};
  by_distinctiveness_.erase(key);
  const auto node = per_node_.find(it->second.node);
  node->second.erase(key);
  if (node->second.empty()) per_node_.erase(node);
  entries_.erase(it);
}

void VisualMemory::enforceCaps(uint32_t node) {
  const auto n = per_node_.find(node);
  while (n != per_node_.end() && n->second.size() > params_.max_entries_per_node) erase(n->second.begin()->second);
  while (!entries_.empty() && bytes() > budgetBytes()) erase(by_distinctiveness_.begin()->second);
}

void VisualMemory::addEntry(MemoryEntry entry) {
  const int dim = dim_ > 0 ? dim_ : static_cast<int>(entry.code.size());
  if (dim <= 0 || dim > kMaxDim) throw std::invalid_argument("visual memory entry: feature dimension out of range");
  checkEntry(entry, dim);
  dim_ = dim;
  const uint32_t node = entry.node;
  insert(std::move(entry));
  enforceCaps(node);
}

size_t VisualMemory::addFrame(uint32_t node, double stamp, const MemoryFrame& f) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("visual memory frame: " + what); };
  if (f.height <= 0 || f.width <= 0 || f.dim <= 0 || f.dim > kMaxDim || !f.data) fail("empty feature map");
  if (dim_ > 0 && f.dim != dim_)
    fail("D = " + std::to_string(f.dim) + " but the memory holds D = " + std::to_string(dim_));
  if (f.image_width <= 0 || f.image_height <= 0) fail("image size not positive");
  if (!std::isfinite(stamp)) fail("stamp not finite");
  validateView(f.K, f.T_world_optical, {});  // throws std::invalid_argument with the reason
  const size_t P = static_cast<size_t>(f.height) * f.width, D = static_cast<size_t>(f.dim);

  // Unit patches and the frame's mean direction, all checked before anything is kept.
  std::vector<float> unit(P * D);
  std::vector<double> mean(D, 0.0);
  for (size_t i = 0; i < P; ++i) {
    const float* src = f.data + i * D;
    double n2 = 0.0;
    for (size_t d = 0; d < D; ++d) {
      if (!std::isfinite(src[d])) fail("feature not finite at patch " + std::to_string(i));
      n2 += static_cast<double>(src[d]) * src[d];
    }
    if (!(n2 > 0.0)) fail("all-zero feature at patch " + std::to_string(i));
    const float inv = static_cast<float>(1.0 / std::sqrt(n2));
    for (size_t d = 0; d < D; ++d) {
      unit[i * D + d] = src[d] * inv;
      mean[d] += unit[i * D + d];
    }
  }
  double mn = 0.0;
  for (double v : mean) mn += v * v;
  mn = std::sqrt(mn);
  auto dotUnit = [&](size_t i, const float* v) {
    float s = 0.f;
    for (size_t d = 0; d < D; ++d) s += unit[i * D + d] * v[d];
    return s;
  };
  std::vector<float> mean_unit(D, 0.f);
  if (mn > 1e-9)
    for (size_t d = 0; d < D; ++d) mean_unit[d] = static_cast<float>(mean[d] / mn);
  std::vector<float> distinct(P);
  for (size_t i = 0; i < P; ++i) distinct[i] = 1.f - dotUnit(i, mean_unit.data());
  std::vector<size_t> order(P);
  for (size_t i = 0; i < P; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return distinct[a] > distinct[b]; });

  const double sx = static_cast<double>(f.image_width) / f.width, sy = static_cast<double>(f.image_height) / f.height;
  std::vector<char> taken(P, 0);
  std::vector<size_t> region, stack;
  std::vector<MemoryEntry> made;
  for (size_t seed : order) {
    if (made.size() >= params_.entries_per_view) break;
    if (taken[seed]) continue;
    // A 4-connected region around the seed: one object's patches, one bearing.
    region.clear();
    stack.assign(1, seed);
    taken[seed] = 1;
    const float* s = &unit[seed * D];
    while (!stack.empty()) {
      const size_t i = stack.back();
      stack.pop_back();
      region.push_back(i);
      const int x = static_cast<int>(i % f.width), y = static_cast<int>(i / f.width);
      const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
      for (int k = 0; k < 4; ++k) {
        if (nx[k] < 0 || ny[k] < 0 || nx[k] >= f.width || ny[k] >= f.height) continue;
        const size_t j = static_cast<size_t>(ny[k]) * f.width + nx[k];
        if (taken[j] || dotUnit(j, s) < params_.cluster_cosine) continue;
        taken[j] = 1;
        stack.push_back(j);
      }
    }
    std::vector<float> feat(D, 0.f);
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    int bottom = 0;
    for (size_t i : region) {
      for (size_t d = 0; d < D; ++d) feat[d] += unit[i * D + d];
      const int x = static_cast<int>(i % f.width), y = static_cast<int>(i / f.width);
      centroid += Eigen::Vector2d((x + 0.5) * sx - 0.5, (y + 0.5) * sy - 0.5);
      bottom = std::max(bottom, y);
    }
    double fn = 0.0;
    for (float v : feat) fn += static_cast<double>(v) * v;
    if (!(fn > 0.0)) continue;  // opposite patches cancelled: no direction to keep
    for (float& v : feat) v = static_cast<float>(v / std::sqrt(fn));
    float dist = 1.f;
    if (mn > 1e-9) {
      float c = 0.f;
      for (size_t d = 0; d < D; ++d) c += feat[d] * mean_unit[d];
      dist = 1.f - c;
    }
    if (dist < params_.min_distinctiveness) continue;
    centroid /= static_cast<double>(region.size());

    MemoryEntry e;
    e.node = node;
    e.stamp = stamp;
    const CentroidRay ray = centroidRay(f.K, f.T_world_optical, {centroid.cast<float>()});
    e.origin = ray.origin;
    e.direction = ray.direction;
    // Flat ground: the region's lower edge below its centroid meets the ground plane; the
    // depth is where the centroid ray reaches the same horizontal distance.
    if (std::isfinite(f.ground_z)) {
      const Eigen::Vector2f foot(static_cast<float>(centroid.x()), static_cast<float>((bottom + 1) * sy - 0.5));
      const CentroidRay down = centroidRay(f.K, f.T_world_optical, {foot});
      const double h = f.ground_z - down.origin.z();
      const double horizontal_c = ray.direction.head<2>().norm();
      if (down.direction.z() < -1e-6 && h < 0.0 && horizontal_c > 1e-6) {
        const double t = h / down.direction.z();
        const double reach = t * down.direction.head<2>().norm();
        const double depth = reach / horizontal_c;
        if (reach > 0.0 && depth <= params_.max_ground_depth) e.depth = static_cast<float>(depth);
      }
    }
    e.distinctiveness = dist;
    e.patches = static_cast<uint16_t>(std::min<size_t>(region.size(), 65535));
    quantise(feat, e.scale, e.code);
    if (e.scale <= 0.f) continue;
    made.push_back(std::move(e));
  }
  dim_ = f.dim;
  const uint64_t first = next_id_;
  for (MemoryEntry& e : made) insert(std::move(e));
  enforceCaps(node);
  return static_cast<size_t>(std::distance(entries_.lower_bound(first), entries_.end()));
}

std::vector<float> VisualMemory::similarities(const std::vector<float>& query) const {
  if (dim_ > 0 && static_cast<int>(query.size()) != dim_)
    throw std::invalid_argument("visual memory query: " + std::to_string(query.size()) + " values, the memory holds D = " +
                                std::to_string(dim_));
  double n2 = 0.0;
  for (float v : query) {
    if (!std::isfinite(v)) throw std::invalid_argument("visual memory query: not finite");
    n2 += static_cast<double>(v) * v;
  }
  if (!(n2 > 0.0)) throw std::invalid_argument("visual memory query: all zero");
  std::vector<float> q(query.size());
  const float inv = static_cast<float>(1.0 / std::sqrt(n2));
  for (size_t d = 0; d < q.size(); ++d) q[d] = query[d] * inv;
  std::vector<float> out;
  out.reserve(entries_.size());
  for (const auto& [id, e] : entries_) out.push_back(e.cosine(q.data()));
  return out;
}

void VisualMemory::write(std::ostream& out) const {
  out.write(kMagic, sizeof kMagic);
  put(out, kVersion);
  put(out, static_cast<int32_t>(dim_));
  put(out, static_cast<uint64_t>(entries_.size()));
  for (const auto& [id, e] : entries_) {
    put(out, e.node);
    put(out, e.stamp);
    for (int i = 0; i < 3; ++i) put(out, e.origin[i]);
    for (int i = 0; i < 3; ++i) put(out, static_cast<float>(e.direction[i]));
    put(out, e.depth);
    put(out, e.distinctiveness);
    put(out, e.patches);
    put(out, e.scale);
    out.write(reinterpret_cast<const char*>(e.code.data()), static_cast<std::streamsize>(e.code.size()));
  }
  out.write(kEnd, sizeof kEnd);
  put(out, static_cast<uint64_t>(entries_.size()));
}

void VisualMemory::read(std::istream& in) {
  char magic[sizeof kMagic];
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof magic) != 0)
    throw std::runtime_error("not a visual memory file (bad magic)");
  const auto version = get<uint32_t>(in, "version");
  if (version != kVersion)
    throw std::runtime_error("visual memory file version " + std::to_string(version) + ", this build reads " +
                             std::to_string(kVersion));
  const auto dim = get<int32_t>(in, "D");
  const auto count = get<uint64_t>(in, "count");
  if (dim < 0 || dim > kMaxDim || (count > 0 && dim == 0)) throw std::runtime_error("visual memory file: bad D");
  // A count the rest of the stream cannot hold is corruption: refuse before allocating.
  const auto here = in.tellg();
  in.seekg(0, std::ios::end);
  const auto end = in.tellg();
  in.seekg(here);
  if (here >= 0 && end >= here &&
      count > static_cast<uint64_t>(end - here) / entryBytes(dim))
    throw std::runtime_error("visual memory file truncated (" + std::to_string(count) + " entries announced)");
  VisualMemory fresh(params_);
  fresh.dim_ = dim;
  for (uint64_t k = 0; k < count; ++k) {
    MemoryEntry e;
    e.node = get<uint32_t>(in, "node");
    e.stamp = get<double>(in, "stamp");
    for (int i = 0; i < 3; ++i) e.origin[i] = get<double>(in, "origin");
    for (int i = 0; i < 3; ++i) e.direction[i] = get<float>(in, "direction");
    e.direction.normalize();  // stored as float: back to unit in double
    e.depth = get<float>(in, "depth");
    e.distinctiveness = get<float>(in, "distinctiveness");
    e.patches = get<uint16_t>(in, "patches");
    e.scale = get<float>(in, "scale");
    e.code.resize(static_cast<size_t>(dim));
    if (!in.read(reinterpret_cast<char*>(e.code.data()), dim)) throw std::runtime_error("visual memory file truncated");
    try {
      fresh.addEntry(std::move(e));
    } catch (const std::invalid_argument& ex) {
      throw std::runtime_error("visual memory file: entry " + std::to_string(k) + ": " + ex.what());
    }
  }
  char tail[sizeof kEnd];
  if (!in.read(tail, sizeof tail) || std::memcmp(tail, kEnd, sizeof tail) != 0 || get<uint64_t>(in, "end") != count)
    throw std::runtime_error("visual memory file: no end record (cut or corrupt)");
  *this = std::move(fresh);
}

void VisualMemory::save(const std::string& path) const {
  writeFileAtomically(path, [this](std::ostream& out) { write(out); });
}

void VisualMemory::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open visual memory file " + path);
  try {
    read(in);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

bool VisualMemory::loadIfExists(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return false;
  load(path);
  return true;
}

}  // namespace wildos
