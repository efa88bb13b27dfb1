#include "wildos_core/scoring/frontier_scorer.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "wildos_core/scoring/min_cost_image_path.h"

namespace wildos {

namespace {

float clamp01(float x) { return std::isnan(x) ? 0.0f : std::min(1.0f, std::max(0.0f, x)); }

// How a block's passability is pooled from its pixels.
enum class Pooling {
  kMin,  // passable iff every pixel is (thin barriers survive; the one scored)
  kMax,  // passable iff any pixel is (narrow gaps survive; only to detect them)
};

// One resolution of one camera's frame: the MCIP grid and, per block holding
// frontier pixels (a "slot"), the per-bin max of G_conf * F_conf over those pixels.
// Slots are grouped in tiles of kTilePx x kTilePx pixels for the stopping bound.
struct Level {
  int block = 1, rows = 0, cols = 0;
  double norm = 1.0;  // R_conf's normaliser: the downscaled H + W
  MinCostImagePath mcip;
  std::vector<int> slot;       // per block (mcip index): slot or -1
  std::vector<float> gf;       // per slot: N_bins values
  std::vector<int> slot_tile;  // per slot
  // Tiles holding slots: cell rectangle, slot count, per-bin max of gf.
  std::vector<int> tile_of_cell_tile;  // per tile of the whole grid: tile id or -1
  std::vector<int> tile_r0, tile_c0, tile_r1, tile_c1, tile_slots;
  std::vector<float> tile_gf;
  size_t numSlots() const { return slot_tile.size(); }
  size_t numTiles() const { return tile_slots.size(); }
};

constexpr int kTilePx = 16;

}  // namespace

struct FrontierScorer::Buffers {
  std::vector<Eigen::Vector2f> bins;  // h^(k)_goal
  // Full-resolution pixels of the current camera.
  std::vector<float> t;               // clamped T_vis
  cv::Mat mask, opened;               // F_conf > 0 before / after the opening
  std::vector<int> frontier_pixel;    // passable pixels with F_conf > 0
  std::vector<float> frontier_gf;     // per frontier pixel: N_bins x G_conf * F_conf
  Level scored, optimistic, full;
  bool full_ready = false;
  std::vector<float> best, best_optimistic, threshold;
  std::vector<int> tile_left;   // per tile: slots not visited yet (one run)
  std::vector<float> tile_R;    // per tile: R_conf of the cheapest conceivable path to it
  std::vector<size_t> visible;  // nodes valid in the current camera
  std::vector<Pixel> visible_pixel;

  void prepareCamera(const CameraFrame& frame, const ScoringParams& p);
  void buildLevel(Level& level, int block, Pooling pooling, const ScoringParams& p,
                  int height, int width);
  // Eqs. 9-13 for one node on one level: per-bin max into best.
  // With `above` set, it only asks whether some bin exceeds above[k]: it stops as
  // soon as one does (returning true) or none still can.
  size_t scoreOnLevel(Level& level, const Pixel& px, std::vector<float>& best,
                      const std::vector<float>* above = nullptr, bool* exceeded = nullptr);
  // No passable pixel among the 8 neighbours of px.
  bool enclosed(const Pixel& px, float tau_trav, int H, int W) const {
    for (int r = std::max(0, px.row - 1); r <= std::min(H - 1, px.row + 1); ++r)
      for (int c = std::max(0, px.col - 1); c <= std::min(W - 1, px.col + 1); ++c)
        if (t[size_t(r) * W + c] > tau_trav) return false;
    return true;
  }
};

FrontierScorer::FrontierScorer(const ScoringParams& params)
    : params_(params), buffers_(std::make_unique<Buffers>()) {
  validateScoringParams(params_);
  for (int k = 0; k < params_.n_bins; ++k)
    buffers_->bins.push_back(binHeading(k, params_.n_bins).cast<float>());
}

FrontierScorer::~FrontierScorer() = default;
FrontierScorer::FrontierScorer(FrontierScorer&&) noexcept = default;
FrontierScorer& FrontierScorer::operator=(FrontierScorer&&) noexcept = default;

std::vector<NodeScore> FrontierScorer::score(const std::vector<CameraFrame>& cameras,
                                             const std::vector<FrontierNode>& nodes,
                                             const Eigen::Vector3d& robot) {
  validateScoringInput(cameras, nodes, robot);
  const ScoringParams& p = params_;
  Buffers& b = *buffers_;
  const int n_bins = p.n_bins;
  const int block = int(std::lround(1.0 / p.downscale));
  std::vector<NodeScore> out(nodes.size());
  stats_ = {};
  for (const CameraFrame& frame : cameras) {
    b.visible.clear();
    b.visible_pixel.clear();
    for (size_t i = 0; i < nodes.size(); ++i) {
      if (groundDistance(nodes[i].position, robot) > p.d_score_max) continue;
      if (const auto px = sourcePixel(frame.camera, nodes[i].position, robot, p)) {
        b.visible.push_back(i);
        b.visible_pixel.push_back(*px);
      }
    }
    if (b.visible.empty()) continue;  // no node needs this camera's maps
    const int H = frame.camera.height(), W = frame.camera.width();
    b.prepareCamera(frame, p);
    b.full_ready = false;
    if (b.frontier_pixel.empty()) {  // no frontier pixel: every bin of every node is 0
      for (size_t i : b.visible)
        if (!out[i].valid) out[i] = {true, std::vector<float>(n_bins, 0.0f)};
      stats_.evaluations += b.visible.size();
      continue;
    }
    if (block > 1) {
      b.buildLevel(b.scored, block, Pooling::kMin, p, H, W);
      if (p.gap_tolerance < 1.0f) b.buildLevel(b.optimistic, block, Pooling::kMax, p, H, W);
    }
    for (size_t t = 0; t < b.visible.size(); ++t) {
      NodeScore& result = out[b.visible[t]];
      if (!result.valid) result = {true, std::vector<float>(n_bins, 0.0f)};
      const Pixel& px = b.visible_pixel[t];
      // A node whose own pixel is impassable (an occluder in front of it) leaves it
      // only to adjacent passable pixels, which a block cannot tell: full resolution,
      // unless no neighbour is passable either (then nothing is reachable: all 0).
      const bool occluded = !(b.t[size_t(px.row) * W + px.col] > p.tau_trav);
      ++stats_.evaluations;
      if (occluded && b.enclosed(px, p.tau_trav, H, W)) continue;
      bool exact = block == 1 || occluded;
      if (!exact) {
        stats_.cells_visited += b.scoreOnLevel(b.scored, px, b.best);
        if (p.gap_tolerance < 1.0f) {
          // A gap or thin barrier that pooling decides changes the answer: the
          // two poolings disagree, and only full resolution can settle it.
          b.threshold.resize(n_bins);
          for (int k = 0; k < n_bins; ++k) b.threshold[k] = b.best[k] + p.gap_tolerance;
          stats_.cells_visited +=
              b.scoreOnLevel(b.optimistic, px, b.best_optimistic, &b.threshold, &exact);
        }
      }
      if (exact) {
        ++stats_.full_resolution;
        if (!b.full_ready) {
          b.buildLevel(b.full, 1, Pooling::kMin, p, H, W);
          b.full_ready = true;
        }
        stats_.cells_visited += b.scoreOnLevel(b.full, px, b.best);
      }
      for (int k = 0; k < n_bins; ++k) result.scores[k] = std::max(result.scores[k], b.best[k]);
    }
  }
  return out;
}

void FrontierScorer::Buffers::prepareCamera(const CameraFrame& frame, const ScoringParams& p) {
  const cv::Mat& T = *frame.T_vis;
  const cv::Mat& F = *frame.F_vis;
  const int H = T.rows, W = T.cols;
  t.resize(size_t(H) * W);
  mask.create(H, W, CV_8UC1);
  for (int r = 0; r < H; ++r) {
    const float* t_row = T.ptr<float>(r);
    const float* f_row = F.ptr<float>(r);
    uint8_t* m_row = mask.ptr<uint8_t>(r);
    float* t_out = &t[size_t(r) * W];
    for (int c = 0; c < W; ++c) {
      t_out[c] = clamp01(t_row[c]);
      m_row[c] = (clamp01(f_row[c]) > p.tau_front && t_out[c] >= p.tau_front_trav) ? 1 : 0;
    }
  }
  const cv::Mat* m = &mask;
  if (p.frontier_opening > 1) {
    // Opening = erosion by the square, then dilation by its reflection (the anchors);
    // OpenCV's default border values leave pixels outside the image out.
    const int lo = p.frontier_opening / 2, hi = p.frontier_opening - 1 - lo;
    const cv::Mat kernel = cv::Mat::ones(p.frontier_opening, p.frontier_opening, CV_8UC1);
    cv::erode(mask, opened, kernel, cv::Point(lo, lo));
    cv::dilate(opened, opened, kernel, cv::Point(hi, hi));
    m = &opened;
  }
  // G_conf * F_conf per bin for every passable frontier pixel, at full resolution.
  const int n_bins = p.n_bins;
  frontier_pixel.clear();
  frontier_gf.clear();
  for (int r = 0; r < H; ++r) {
    const uint8_t* m_row = m->ptr<uint8_t>(r);
    const float* f_row = F.ptr<float>(r);
    for (int c = 0; c < W; ++c) {
      const size_t i = size_t(r) * W + c;
      if (!m_row[c] || !(t[i] > p.tau_trav)) continue;
      frontier_pixel.push_back(int(i));
      const Eigen::Vector2f h = frame.camera.pixelHeading(c, r).cast<float>();
      const float f = clamp01(f_row[c]) * 0.25f;
      for (int k = 0; k < n_bins; ++k) frontier_gf.push_back((3.0f + h.dot(bins[k])) * f);
    }
  }
}

void FrontierScorer::Buffers::buildLevel(Level& level, int block, Pooling pooling,
                                         const ScoringParams& p, int H, int W) {
  level.block = block;
  level.rows = (H + block - 1) / block;
  level.cols = (W + block - 1) / block;
  level.norm = double(H + W) / block;
  level.mcip.reset(level.rows, level.cols);
  const int n_bins = p.n_bins;
  // Slots: the per-bin max over each block's frontier pixels.
  level.slot.assign(level.mcip.numIndices(), -1);
  level.gf.clear();
  level.slot_tile.clear();
  const int tile = std::max(1, kTilePx / block);  // [cells]
  const int tiles_across = (level.cols + tile - 1) / tile;
  level.tile_of_cell_tile.assign(size_t((level.rows + tile - 1) / tile) * tiles_across, -1);
  for (auto* v : {&level.tile_r0, &level.tile_c0, &level.tile_r1, &level.tile_c1, &level.tile_slots})
    v->clear();
  level.tile_gf.clear();
  for (size_t j = 0; j < frontier_pixel.size(); ++j) {
    const int i = frontier_pixel[j];
    const int br = (i / W) / block, bc = (i % W) / block;
    const int cell = level.mcip.index(br, bc);
    if (level.slot[cell] < 0) {
      int& t = level.tile_of_cell_tile[size_t(br / tile) * tiles_across + bc / tile];
      if (t < 0) {
        t = int(level.tile_slots.size());
        level.tile_r0.push_back(br / tile * tile);
        level.tile_c0.push_back(bc / tile * tile);
        level.tile_r1.push_back(std::min(level.rows, (br / tile + 1) * tile) - 1);
        level.tile_c1.push_back(std::min(level.cols, (bc / tile + 1) * tile) - 1);
        level.tile_slots.push_back(0);
        level.tile_gf.resize(level.tile_gf.size() + n_bins, 0.0f);
      }
      level.slot[cell] = int(level.slot_tile.size());
      level.mcip.mark(cell);
      level.slot_tile.push_back(t);
      ++level.tile_slots[t];
      level.gf.resize(level.gf.size() + n_bins, 0.0f);
    }
    const int t = level.slot_tile[level.slot[cell]];
    float* gf = &level.gf[size_t(level.slot[cell]) * n_bins];
    float* tgf = &level.tile_gf[size_t(t) * n_bins];
    const float* src = &frontier_gf[j * n_bins];
    for (int k = 0; k < n_bins; ++k) {
      gf[k] = std::max(gf[k], src[k]);
      tgf[k] = std::max(tgf[k], src[k]);
    }
  }
  // The grid: weight = mean w over a block's passable pixels.
  for (int br = 0; br < level.rows; ++br)
    for (int bc = 0; bc < level.cols; ++bc) {
      float w_sum = 0.0f;
      int passable = 0, pixels = 0;
      for (int r = br * block; r < std::min(H, (br + 1) * block); ++r)
        for (int c = bc * block; c < std::min(W, (bc + 1) * block); ++c, ++pixels) {
          const float tv = t[size_t(r) * W + c];
          if (tv > p.tau_trav) {
            w_sum += 1.0f / (tv + p.epsilon);
            ++passable;
          }
        }
      if (passable == 0) continue;
      const float w = w_sum / passable;
      if (passable == pixels || pooling == Pooling::kMax)
        level.mcip.setCell(br, bc, MinCostImagePath::kPassable, w);
      else if (level.slot[level.mcip.index(br, bc)] >= 0)
        // A frontier block with an obstacle in it: reachable, not crossed.
        level.mcip.setCell(br, bc, MinCostImagePath::kSink, w);
    }
}

size_t FrontierScorer::Buffers::scoreOnLevel(Level& level, const Pixel& px,
                                             std::vector<float>& best,
                                             const std::vector<float>* above, bool* exceeded) {
  const int n_bins = int(bins.size());
  best.assign(n_bins, 0.0f);
  if (exceeded) *exceeded = false;
  // Bins only matter once they pass `floor` (the question asked, or nothing).
  const std::vector<float>& floor = above ? *above : best;
  const size_t n_slots = level.numSlots();
  if (n_slots == 0) return 0;  // no frontier pixel: every bin scores 0
  const double norm = level.norm;
  auto R_conf = [norm](double cost) { return float(1.0 - std::tanh(cost / norm)); };
  const int br = px.row / level.block, bc = px.col / level.block;
  const int source = level.mcip.index(br, bc);
  // Per tile: a path to it takes at least its octile distance in steps, each costing
  // at least w_min, so R_conf there is at most tile_R.
  const size_t n_tiles = level.numTiles();
  tile_left.assign(level.tile_slots.begin(), level.tile_slots.end());
  tile_R.resize(n_tiles);
  const double w_min = level.mcip.minWeight();
  for (size_t t = 0; t < n_tiles; ++t) {
    const int dr = std::max({0, level.tile_r0[t] - br, br - level.tile_r1[t]});
    const int dc = std::max({0, level.tile_c0[t] - bc, bc - level.tile_c1[t]});
    const double octile = std::max(dr, dc) + (std::sqrt(2.0) - 1.0) * std::min(dr, dc);
    tile_R[t] = R_conf(octile * w_min);
  }
  size_t seen = 0, hint = 0;
  // Whether tile t can still raise a bin, given that what is left costs >= lower_bound.
  auto improvable = [&](size_t t, float R_bound) {
    if (tile_left[t] == 0) return false;
    const float R = std::min(R_bound, tile_R[t]);
    const float* g = &level.tile_gf[t * n_bins];
    for (int k = 0; k < n_bins; ++k)
      if (R * g[k] > std::max(best[k], floor[k])) return true;
    return false;
  };
  auto on_frontier = [&](int cell, float cost) {
    const int s = level.slot[cell];
    const float R = R_conf(cost);
    const float* gf = &level.gf[size_t(s) * n_bins];
    for (int k = 0; k < n_bins; ++k) best[k] = std::max(best[k], R * gf[k]);
    --tile_left[level.slot_tile[s]];
    if (above) {
      for (int k = 0; k < n_bins; ++k)
        if (best[k] > floor[k]) {
          *exceeded = true;
          return false;
        }
    }
    return ++seen < n_slots;
  };
  // R_conf falls with the cost: stop once no tile can raise any bin (checked per
  // bucket, starting from the tile that could last time).
  auto on_bucket = [&](float lower_bound) {
    const float R_bound = R_conf(lower_bound);
    for (size_t n = 0; n < n_tiles; ++n) {
      const size_t t = (hint + n) % n_tiles;
      if (improvable(t, R_bound)) {
        hint = t;
        return true;
      }
    }
    return false;
  };
  level.mcip.run(source, on_frontier, on_bucket);
  return level.mcip.settledCount();
}

}  // namespace wildos
