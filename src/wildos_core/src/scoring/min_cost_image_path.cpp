#include "wildos_core/scoring/min_cost_image_path.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace wildos {

void MinCostImagePath::reset(int height, int width) {
  if (height < 1 || width < 1)
    throw std::invalid_argument("MinCostImagePath: grid size must be positive");
  height_ = height;
  width_ = width;
  stride_ = width + 2;
  const size_t n = size_t(height + 2) * stride_;
  state_.assign(n, kBlocked);
  weight_.assign(n, 0.0f);
  w_min_ = std::numeric_limits<float>::infinity();
  w_max_ = 0.0f;
}

void MinCostImagePath::setCell(int row, int col, uint8_t kind, float weight) {
  if (row < 0 || col < 0 || row >= height_ || col >= width_)
    throw std::invalid_argument("MinCostImagePath: cell (" + std::to_string(row) + ", " +
                                std::to_string(col) + ") is outside the grid");
  if (kind > kSink) throw std::invalid_argument("MinCostImagePath: unknown cell kind");
  if (kind != kBlocked && !(std::isfinite(weight) && weight > 0.0f))
    throw std::invalid_argument("MinCostImagePath: the weight of cell (" + std::to_string(row) +
                                ", " + std::to_string(col) + ") must be finite and > 0");
  const int i = index(row, col);
  state_[i] = uint8_t((state_[i] & kMarked) | kind);
  weight_[i] = weight;
  if (kind != kBlocked) {
    w_min_ = std::min(w_min_, weight);
    w_max_ = std::max(w_max_, weight);
  }
}

void MinCostImagePath::prepare(int source) {
  if (source < 0 || size_t(source) >= state_.size() || row(source) < 0 || col(source) < 0 ||
      row(source) >= height_ || col(source) >= width_)
    throw std::invalid_argument("MinCostImagePath: the source is outside the grid");
  for (uint8_t& st : state_) st &= uint8_t(~kSettled);
  settled_count_ = 0;
  cost_.assign(state_.size(), std::numeric_limits<float>::infinity());
  for (auto& b : buckets_) b.clear();
  pending_ = 0;
  if (w_max_ > 0.0f) {
    if (w_max_ > 1e6f * w_min_)
      throw std::invalid_argument("MinCostImagePath: weights span more than 1e6 x");
    // Slightly below the cheapest step, so a relaxation always leaves the bucket.
    delta_ = w_min_ * (1.0f - 1e-5f);
    // Labels pending at once span at most one diagonal step: that many buckets + 2.
    const size_t needed = size_t(std::ceil(float(std::sqrt(2.0)) * w_max_ / delta_)) + 2;
    if (buckets_.size() < needed) buckets_.resize(needed);
  } else {
    delta_ = 1.0f;
    if (buckets_.empty()) buckets_.resize(1);
  }
  push(source, 0.0f);
}

}  // namespace wildos
