#include "wildos_core/graph/spatial_index.h"

#include <algorithm>
#include <cmath>

namespace wildos {

int64_t SpatialIndex::cellOf(double v) const {
  return static_cast<int64_t>(std::floor(v / cell_size_));
}

void SpatialIndex::insert(uint32_t id, const Eigen::Vector2d& p) {
  buckets_[key(cellOf(p.x()), cellOf(p.y()))].push_back(id);
}

void SpatialIndex::erase(uint32_t id, const Eigen::Vector2d& p) {
  auto it = buckets_.find(key(cellOf(p.x()), cellOf(p.y())));
  if (it == buckets_.end()) return;
  auto& ids = it->second;
  ids.erase(std::remove(ids.begin(), ids.end(), id), ids.end());
  if (ids.empty()) buckets_.erase(it);
}

void SpatialIndex::queryBox(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                            std::vector<uint32_t>& out) const {
  const int64_t x0 = cellOf(lo.x()), x1 = cellOf(hi.x());
  const int64_t y0 = cellOf(lo.y()), y1 = cellOf(hi.y());
  // A box far larger than the populated area would walk empty buckets: walk the
  // buckets themselves instead.
  if ((x1 - x0 + 1) * (y1 - y0 + 1) > static_cast<int64_t>(buckets_.size())) {
    for (const auto& [k, ids] : buckets_) {
      const int64_t cx = int32_t(uint32_t(k >> 32));
      const int64_t cy = int32_t(uint32_t(k & 0xffffffffu));
      if (cx >= x0 && cx <= x1 && cy >= y0 && cy <= y1) out.insert(out.end(), ids.begin(), ids.end());
    }
    return;
  }
  for (int64_t cx = x0; cx <= x1; ++cx) {
    for (int64_t cy = y0; cy <= y1; ++cy) {
      auto it = buckets_.find(key(cx, cy));
      if (it != buckets_.end()) out.insert(out.end(), it->second.begin(), it->second.end());
    }
  }
}

size_t SpatialIndex::memoryBytes() const {
  size_t bytes = sizeof(*this) + buckets_.bucket_count() * sizeof(void*);
  for (const auto& [k, ids] : buckets_) {
    bytes += sizeof(k) + sizeof(ids) + 2 * sizeof(void*) + ids.capacity() * sizeof(uint32_t);
  }
  return bytes;
}

}  // namespace wildos
