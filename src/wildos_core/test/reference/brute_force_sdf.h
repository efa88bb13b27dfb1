// Naive O(N^2) signed distance: the reference SignedDistanceField is held to.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace wildos::reference {

inline std::vector<float> bruteForceSdf(const std::vector<uint8_t>& region, int w, int h,
                                        double res, bool border_in_region) {
  auto inRegion = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= w || y >= h) return border_in_region;
    return region[y * w + x] != 0;
  };
  const int pad = border_in_region ? 1 : 0;
  std::vector<float> out(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool in = inRegion(x, y);
      double best = std::numeric_limits<double>::infinity();
      for (int v = -pad; v < h + pad; ++v)
        for (int u = -pad; u < w + pad; ++u)
          if (inRegion(u, v) != in) best = std::min(best, std::hypot(u - x, v - y));
      const float d = std::isinf(best) ? 1e9f : static_cast<float>(best * res);
      out[y * w + x] = in ? -d : d;
    }
  }
  return out;
}

}  // namespace wildos::reference
