#include "wildos_core/grid/signed_distance_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wildos {
namespace {
constexpr int32_t kNone = std::numeric_limits<int32_t>::max();  // no seed reachable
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
    std::transform(region.begin() + static_cast<size_t>(y) * width,
                   region.begin() + static_cast<size_t>(y + 1) * width,
                   padded_.begin() + static_cast<size_t>(y + pad) * w + pad,
                   [](uint8_t c) { return uint8_t(c != 0); });
  }
  squaredDistance(padded_, 1, w, h, outside_sq_);  // to the nearest region cell
  squaredDistance(padded_, 0, w, h, inside_sq_);   // to the nearest cell outside it

  // Both results are transposed (x-major); read them back row by row.
  values_.resize(static_cast<size_t>(width) * height);
  const float res = static_cast<float>(resolution);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const size_t t = static_cast<size_t>(x + pad) * h + y + pad;
      const bool in = region[static_cast<size_t>(y) * width + x] != 0;
      const int32_t sq = in ? inside_sq_[t] : outside_sq_[t];
      const float dist = sq == kNone ? kFar : std::sqrt(float(sq)) * res;
      values_[static_cast<size_t>(y) * width + x] = in ? -dist : dist;
    }
  }
}

void SignedDistanceField::squaredDistance(const std::vector<uint8_t>& grid, uint8_t seed, int w,
                                          int h, std::vector<int32_t>& out) {
  // Pass 1, along rows: the 1D distance to the nearest seed is two scans. It is
  // written transposed so that pass 2 also runs over contiguous memory.
  out.resize(static_cast<size_t>(w) * h);
  f_.resize(std::max(w, h));
  for (int y = 0; y < h; ++y) {
    const uint8_t* row = &grid[static_cast<size_t>(y) * w];
    int32_t d = kNone;
    for (int x = 0; x < w; ++x) {
      d = row[x] == seed ? 0 : (d == kNone ? kNone : d + 1);
      f_[x] = d;
    }
    d = kNone;
    for (int x = w - 1; x >= 0; --x) {
      d = row[x] == seed ? 0 : (d == kNone ? kNone : d + 1);
      const int32_t m = std::min(d, f_[x]);
      out[static_cast<size_t>(x) * h + y] = m == kNone ? kNone : m * m;
    }
  }
  // Pass 2, along columns: d(q) = min_p (q - p)^2 + f(p), the lower envelope of
  // the parabolas rooted at the finite entries of f. Breakpoints are kept as
  // exact fractions num/den (den > 0) and compared by cross-multiplying: no
  // division on the critical path, no rounding.
  v_.resize(h);
  z_num_.resize(h + 1);
  z_den_.resize(h + 1);
  for (int x = 0; x < w; ++x) {
    int32_t* col = &out[static_cast<size_t>(x) * h];
    std::copy(col, col + h, f_.begin());
    int k = -1;
    for (int q = 0; q < h; ++q) {
      if (f_[q] == kNone) continue;
      // Inside a run of seeds only the run's ends matter to cells beyond it.
      if (f_[q] == 0 && q > 0 && q + 1 < h && f_[q - 1] == 0 && f_[q + 1] == 0) continue;
      if (k < 0) {
        k = 0;
        v_[0] = q;
        continue;
      }
      const int64_t fq = int64_t(f_[q]) + int64_t(q) * q;
      int64_t num, den;
      while (true) {
        const int p = v_[k];
        num = fq - (int64_t(f_[p]) + int64_t(p) * p);
        den = 2 * int64_t(q - p);
        // Keep p while q's parabola takes over only after p's own breakpoint.
        if (k == 0 || num * z_den_[k] > z_num_[k] * den) break;
        --k;
      }
      ++k;
      v_[k] = q;
      z_num_[k] = num;
      z_den_[k] = den;
    }
    if (k < 0) continue;  // no seed in this column nor in any row through it
    // Parabola j rules the cells q with z_j <= q <= z_{j+1}: fill segment by segment.
    const int last = k;
    int q = 0;
    for (int j = 0; j <= last && q < h; ++j) {
      int end = h - 1;
      if (j < last) {
        const int64_t n = z_num_[j + 1], d = z_den_[j + 1];
        const int64_t floor_z = n >= 0 ? n / d : -((-n + d - 1) / d);
        end = static_cast<int>(std::min<int64_t>(floor_z, h - 1));
      }
      const int p = v_[j];
      const int32_t fp = f_[p];
      for (; q <= end; ++q) {
        const int32_t d = (q - p) * (q - p) + fp;
        col[q] = f_[q] == 0 ? 0 : d;
      }
    }
  }
}

size_t SignedDistanceField::memoryBytes() const {
  return values_.capacity() * sizeof(float) + padded_.capacity() +
         (outside_sq_.capacity() + inside_sq_.capacity() + f_.capacity()) * sizeof(int32_t) +
         (z_num_.capacity() + z_den_.capacity()) * sizeof(int64_t) + v_.capacity() * sizeof(int);
}

}  // namespace wildos
