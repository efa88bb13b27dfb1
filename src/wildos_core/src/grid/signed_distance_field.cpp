#include "wildos_core/grid/signed_distance_field.h"

#include <algorithm>
#include <cmath>

namespace wildos {
namespace {
constexpr float kInfSq = 1e20f;
}  // namespace

void SignedDistanceField::compute(const std::vector<uint8_t>& region, int width, int height,
                                  double resolution, bool border_in_region) {
  width_ = width;
  height_ = height;
  const int pad = border_in_region ? 1 : 0;
  const int w = width + 2 * pad;
  const int h = height + 2 * pad;
  padded_.assign(static_cast<size_t>(w) * h, border_in_region ? 1 : 0);
  for (int y = 0; y < height; ++y) {
    std::copy(region.begin() + static_cast<size_t>(y) * width,
              region.begin() + static_cast<size_t>(y + 1) * width,
              padded_.begin() + static_cast<size_t>(y + pad) * w + pad);
  }
  squaredDistance(padded_, w, h, outside_sq_);
  for (uint8_t& c : padded_) c = c ? 0 : 1;
  squaredDistance(padded_, w, h, inside_sq_);

  values_.resize(static_cast<size_t>(width) * height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const size_t p = static_cast<size_t>(y + pad) * w + x + pad;
      const bool in = region[static_cast<size_t>(y) * width + x] != 0;
      const float sq = in ? inside_sq_[p] : outside_sq_[p];
      const float dist = sq >= kInfSq ? kFar : static_cast<float>(std::sqrt(sq) * resolution);
      values_[static_cast<size_t>(y) * width + x] = in ? -dist : dist;
    }
  }
}

void SignedDistanceField::squaredDistance(const std::vector<uint8_t>& seed, int w, int h,
                                          std::vector<float>& out) {
  out.resize(static_cast<size_t>(w) * h);
  for (size_t i = 0; i < out.size(); ++i) out[i] = seed[i] ? 0.0f : kInfSq;

  const int n_max = std::max(w, h);
  f_.resize(n_max);
  d_.resize(n_max);
  z_.resize(n_max + 1);
  v_.resize(n_max);
  // 1D transform of f (length n) into d: d(q) = min_p (q - p)^2 + f(p), over the
  // lower envelope of the parabolas rooted at the finite entries of f.
  auto transform = [this](int n) {
    int k = -1;
    for (int q = 0; q < n; ++q) {
      if (f_[q] >= kInfSq) continue;
      if (k < 0) {
        k = 0;
        v_[0] = q;
        z_[0] = -kInfSq;
        z_[1] = kInfSq;
        continue;
      }
      float s;
      while (true) {
        const int p = v_[k];
        s = ((f_[q] + float(q) * q) - (f_[p] + float(p) * p)) / (2.0f * (q - p));
        if (s > z_[k] || k == 0) break;
        --k;
      }
      if (s <= z_[k]) {  // only reachable at k == 0 through rounding
        v_[0] = q;
        continue;
      }
      ++k;
      v_[k] = q;
      z_[k] = s;
      z_[k + 1] = kInfSq;
    }
    if (k < 0) {
      std::fill(d_.begin(), d_.begin() + n, kInfSq);
      return;
    }
    k = 0;
    for (int q = 0; q < n; ++q) {
      while (z_[k + 1] < q) ++k;
      const int p = v_[k];
      d_[q] = float(q - p) * (q - p) + f_[p];
    }
  };
  for (int x = 0; x < w; ++x) {  // columns
    for (int y = 0; y < h; ++y) f_[y] = out[static_cast<size_t>(y) * w + x];
    transform(h);
    for (int y = 0; y < h; ++y) out[static_cast<size_t>(y) * w + x] = d_[y];
  }
  for (int y = 0; y < h; ++y) {  // rows
    float* row = &out[static_cast<size_t>(y) * w];
    std::copy(row, row + w, f_.begin());
    transform(w);
    std::copy(d_.begin(), d_.begin() + w, row);
  }
}

}  // namespace wildos
