// SpatialIndex: a uniform hash grid of node ids, so that a graph update touches
// only the nodes near the local map, whatever the size of the whole graph.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

namespace wildos {

class SpatialIndex {
 public:
  explicit SpatialIndex(double cell_size = 4.0) : cell_size_(cell_size) {}

  void insert(uint32_t id, const Eigen::Vector2d& p);
  void erase(uint32_t id, const Eigen::Vector2d& p);
  void clear() { buckets_.clear(); }

  // Appends to out every id whose bucket overlaps the box [lo, hi]; callers
  // filter by exact distance. Cost: the buckets the box covers, not the graph.
  void queryBox(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                std::vector<uint32_t>& out) const;

  double cellSize() const { return cell_size_; }
  size_t bucketCount() const { return buckets_.size(); }
  size_t memoryBytes() const;

 private:
  static uint64_t key(int64_t cx, int64_t cy) {
    return (uint64_t(uint32_t(int32_t(cx))) << 32) | uint32_t(int32_t(cy));
  }
  int64_t cellOf(double v) const;

  double cell_size_;
  std::unordered_map<uint64_t, std::vector<uint32_t>> buckets_;
};

}  // namespace wildos
