// MinCostImagePath: MCIP(pi(v_i), p) of Eq. 12 — the cheapest path over an image grid
// from a source cell to every cell (Dijkstra). Choices:
//  - 8-connected; a step into cell q costs its length (1, or sqrt 2 diagonally)
//    times w(q), e.g. w(q) = 1 / (T_vis(q) + epsilon);
//  - a diagonal step needs both orthogonal neighbours passable (no corner cutting:
//    a one-pixel diagonal barrier stays closed);
//  - the source is always left, even when it is not passable itself (the node is
//    on free ground; its pixel may show an occluder or a mislabel);
//  - "sink" cells may be entered but not left (the fast scorer's blocks that hold
//    a frontier pixel but also an impassable one).
// The queue is a circular bucket queue (Dial) with bucket width <= the cheapest step,
// which makes it exact: a cell's label cannot improve once its bucket is reached.
// Cells are addressed by index(row, col) (the grid carries a blocked border, so the
// search needs no bounds checks); buffers are kept between runs.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace wildos {

class MinCostImagePath {
 public:
  static constexpr uint8_t kBlocked = 0, kPassable = 1, kSink = 2;

  // A height x width grid, every cell blocked. Throws std::invalid_argument for a
  // size that is not positive.
  void reset(int height, int width);

  int height() const { return height_; }
  int width() const { return width_; }
  // Size of arrays indexed by index(): the grid plus its border.
  size_t numIndices() const { return state_.size(); }
  int index(int row, int col) const { return (row + 1) * stride_ + col + 1; }
  int row(int index) const { return index / stride_ - 1; }
  int col(int index) const { return index % stride_ - 1; }

  // Throws std::invalid_argument for a weight that is not finite and > 0 (unless
  // blocked) or a cell outside the grid.
  void setCell(int row, int col, uint8_t kind, float weight);

  // Marked cells are reported when settled (the scorer marks its frontier cells, so
  // the search does not look every cell up). reset() clears the marks.
  void mark(int index) { state_[index] |= kMarked; }

  // Dijkstra from cell `source` (an index()). Before the cells of each bucket,
  // on_bucket(lower_bound) is called, lower_bound <= the cost of every cell not
  // settled yet; when a marked cell is settled, on_marked(index, cost) is called.
  // Either returning false stops the search. Throws std::invalid_argument for a
  // source outside the grid or weights spanning more than 1e6 x (the bucket array).
  template <class OnMarked, class OnBucket>
  void run(int source, OnMarked&& on_marked, OnBucket&& on_bucket);

  // Cells settled by the last run.
  size_t settledCount() const { return settled_count_; }

  // The cheapest weight of a passable or sink cell (+inf when there is none): every
  // path of n steps costs at least n times it.
  float minWeight() const { return w_min_; }

  // Cost of a cell after run(): +inf when it was not reached (or the run stopped first).
  float cost(int index) const { return cost_[index]; }

 private:
  static constexpr uint8_t kKindMask = 3, kSettled = 4, kMarked = 8;
  void prepare(int source);  // clears labels, sizes the buckets, labels the source
  void push(int index, float cost) {
    cost_[index] = cost;
    buckets_[size_t(cost / delta_) % buckets_.size()].push_back(index);
    ++pending_;
  }

  int height_ = 0, width_ = 0, stride_ = 0;
  std::vector<uint8_t> state_;  // kind | kSettled
  std::vector<float> weight_;
  std::vector<float> cost_;
  std::vector<std::vector<int>> buckets_;
  float w_min_ = std::numeric_limits<float>::infinity(), w_max_ = 0.0f;
  float delta_ = 1.0f;  // bucket width
  size_t pending_ = 0;
  size_t settled_count_ = 0;
};

template <class OnMarked, class OnBucket>
void MinCostImagePath::run(int source, OnMarked&& on_marked, OnBucket&& on_bucket) {
  prepare(source);
  const float diag = float(std::sqrt(2.0));
  const int s = stride_;
  const size_t n_buckets = buckets_.size();
  uint8_t* state = state_.data();
  const float* weight = weight_.data();
  float* cost = cost_.data();
  size_t settled = 0;
  for (size_t b = 0; pending_ > 0; ++b) {
    std::vector<int>& bucket = buckets_[b % n_buckets];
    if (bucket.empty()) continue;
    if (!on_bucket(float(b) * delta_)) break;
    // Index loop: a rounding-level step may land in this same bucket.
    for (size_t n = 0; n < bucket.size(); ++n) {
      const int i = bucket[n];
      --pending_;
      if (state[i] & kSettled) continue;
      state[i] |= kSettled;
      ++settled;
      const float c0 = cost[i];
      if ((state[i] & kMarked) && !on_marked(i, c0)) {
        settled_count_ = settled;
        bucket.clear();
        return;
      }
      if ((state[i] & kKindMask) != kPassable && i != source) continue;
      auto relax = [&](int j, float step) {
        const uint8_t st = state[j];
        if ((st & kKindMask) == kBlocked || (st & kSettled)) return;
        const float cj = c0 + step * weight[j];
        if (cj < cost[j]) push(j, cj);
      };
      relax(i - s, 1.0f);
      relax(i - 1, 1.0f);
      relax(i + 1, 1.0f);
      relax(i + s, 1.0f);
      // Diagonals only between two passable orthogonal neighbours.
      const bool up = (state[i - s] & kKindMask) == kPassable;
      const bool down = (state[i + s] & kKindMask) == kPassable;
      const bool left = (state[i - 1] & kKindMask) == kPassable;
      const bool right = (state[i + 1] & kKindMask) == kPassable;
      if (up && left) relax(i - s - 1, diag);
      if (up && right) relax(i - s + 1, diag);
      if (down && left) relax(i + s - 1, diag);
      if (down && right) relax(i + s + 1, diag);
    }
    bucket.clear();
  }
  settled_count_ = settled;
}

}  // namespace wildos
