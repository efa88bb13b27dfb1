// SignedDistanceField: exact Euclidean signed distance, in metres, between cell
// centres and a region of a grid (SDF^obs and SDF^unk of Algorithm 1). Linear
// time: the separable lower-envelope transform of Felzenszwalb & Huttenlocher.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wildos {

class SignedDistanceField {
 public:
  // Distance reported where the region is empty (no cell to be near).
  static constexpr float kFar = 1e9f;

  // region: row-major, non-zero = cell belongs to the region. Outside the region
  // the value is the distance to the nearest region cell (> 0); inside it is minus
  // the distance to the nearest cell outside it (< 0). With border_in_region the
  // ring of cells just beyond the grid counts as region: unknown space surrounds
  // a local map.
  void compute(const std::vector<uint8_t>& region, int width, int height, double resolution,
               bool border_in_region);

  float at(int ix, int iy) const { return values_[iy * width_ + ix]; }
  float at(int i) const { return values_[i]; }
  const std::vector<float>& values() const { return values_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // Bytes held: the values and the scratch buffers kept between calls.
  size_t memoryBytes() const;

 private:
  // Squared distance (in cells) from every cell of a w x h grid to the nearest
  // cell whose value is `seed`; written to out transposed (x-major).
  void squaredDistance(const std::vector<uint8_t>& grid, uint8_t seed, int w, int h,
                       std::vector<int32_t>& out);

  int width_ = 0;
  int height_ = 0;
  std::vector<float> values_;
  // Scratch buffers kept between calls so that an update allocates nothing.
  std::vector<uint8_t> padded_;
  std::vector<int32_t> outside_sq_, inside_sq_, f_;
  std::vector<int64_t> z_num_, z_den_;
  std::vector<int> v_;
};

}  // namespace wildos
