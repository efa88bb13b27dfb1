#include "wildos_core/planning/visual_cost_layer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "wildos_core/grid/local_map.h"
#include "wildos_core/planning/planning_graph.h"

namespace wildos {

namespace {
// A cell index from a double, clamped in double before the cast: a far position
// (finite, but beyond int) must give an empty range, not an undefined cast that
// wraps to INT_MIN and indexes outside the grid. First of a range: in [0, cells];
// last: in [-1, cells - 1].
int firstCell(double v, int cells) { return static_cast<int>(std::clamp(v, 0.0, double(cells))); }
int lastCell(double v, int cells) { return static_cast<int>(std::clamp(v, -1.0, double(cells - 1))); }
}  // namespace
namespace {

constexpr int kMaxWindowCells = 8192;  // per side: 67 M cells, about 0.5 GB of state
// Lattice indices stay exact in a double and far from int64 overflow.
constexpr double kMaxLatticeIndex = 1e12;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("VisualCostLayer: " + what);
}

bool finite(double x) { return std::isfinite(x); }

// Distance along the ground from below a camera `height` above it to where `ray`
// meets the ground; +inf when the ray does not look down.
double groundRange(const Eigen::Vector3d& ray, double height) {
  if (!(ray.z() < 0.0)) return std::numeric_limits<double>::infinity();
  return height / -ray.z() * ray.head<2>().norm();
}

}  // namespace

VisualCostLayer::VisualCostLayer(const VisualCostLayerParams& params) : params_(params) {
  const VisualCostLayerParams& p = params;
  require(finite(p.cell_size) && p.cell_size > 0.0, "cell_size must be positive");
  require(finite(p.window_size) && p.window_size >= p.cell_size,
          "window_size must be at least one cell");
  const double cells = std::round(p.window_size / p.cell_size);
  require(cells <= kMaxWindowCells,
          "window_size / cell_size must not exceed " + std::to_string(kMaxWindowCells));
  require(finite(p.r_min) && finite(p.r_max) && p.r_min >= 0.0 && p.r_max > p.r_min,
          "need 0 <= r_min < r_max");
  require(p.stride >= 1, "stride must be >= 1");
  require(finite(p.tau_block) && p.tau_block > 0.0 && p.tau_block < 1.0,
          "tau_block must lie in (0, 1)");
  require(std::isfinite(p.hit_log_odds) && p.hit_log_odds > 0.0f, "hit_log_odds must be > 0");
  require(std::isfinite(p.miss_log_odds) && p.miss_log_odds < 0.0f, "miss_log_odds must be < 0");
  require(std::isfinite(p.min_log_odds) && std::isfinite(p.max_log_odds) &&
              p.min_log_odds < 0.0f && p.max_log_odds > 0.0f,
          "need min_log_odds < 0 < max_log_odds");
  require(p.blocked_log_odds > 0.0f && p.blocked_log_odds <= p.max_log_odds,
          "blocked_log_odds must lie in (0, max_log_odds]");
  require(p.min_observations >= 1 && p.min_observations <= 65535,
          "min_observations must lie in [1, 65535]");
  require(std::isfinite(p.contradict_log_odds) && p.contradict_log_odds > 0.0f,
          "contradict_log_odds must be > 0");
  require(finite(p.min_known_fraction) && p.min_known_fraction > 0.0 && p.min_known_fraction <= 1.0,
          "min_known_fraction must lie in (0, 1]");
  cells_ = static_cast<int>(cells);
  const size_t n = size_t(cells_) * size_t(cells_);
  log_odds_.assign(n, 0.0f);
  observations_.assign(n, 0);
  frame_sum_.assign(n, 0.0f);
  frame_count_.assign(n, 0);
  stamp_.assign(n, 0);
  origin_x_ = origin_y_ = -(cells_ / 2);  // centred on the fixed frame's origin
}

Eigen::Vector2d VisualCostLayer::windowOrigin() const {
  return params_.cell_size * Eigen::Vector2d(double(origin_x_), double(origin_y_));
}

bool VisualCostLayer::worldToCell(const Eigen::Vector2d& p, int& ix, int& iy) const {
  const double fx = std::floor(p.x() / params_.cell_size) - double(origin_x_);
  const double fy = std::floor(p.y() / params_.cell_size) - double(origin_y_);
  if (!(fx >= 0.0 && fx < cells_ && fy >= 0.0 && fy < cells_)) return false;  // NaN: false
  ix = static_cast<int>(fx);
  iy = static_cast<int>(fy);
  return true;
}

Eigen::Vector2d VisualCostLayer::cellCenter(int ix, int iy) const {
  return windowOrigin() + params_.cell_size * Eigen::Vector2d(ix + 0.5, iy + 0.5);
}

void VisualCostLayer::recenter(const Eigen::Vector2d& robot) {
  const Eigen::Vector2d lattice = (robot / params_.cell_size).array().floor();
  require(lattice.allFinite() && lattice.cwiseAbs().maxCoeff() < kMaxLatticeIndex,
          "the robot position is not finite");
  const int64_t ox = static_cast<int64_t>(lattice.x()) - cells_ / 2;
  const int64_t oy = static_cast<int64_t>(lattice.y()) - cells_ / 2;
  const int64_t dx = ox - origin_x_, dy = oy - origin_y_;
  if (dx == 0 && dy == 0) return;
  origin_x_ = ox;
  origin_y_ = oy;
  // New cell (ix, iy) was old cell (ix + dx, iy + dy): copy the overlap row by row.
  shift_log_odds_.assign(log_odds_.size(), 0.0f);
  shift_observations_.assign(observations_.size(), 0);
  const int64_t n = cells_;
  if (std::abs(dx) < n && std::abs(dy) < n) {
    const int64_t x0 = std::max<int64_t>(0, -dx), x1 = std::min<int64_t>(n, n - dx);
    for (int64_t iy = std::max<int64_t>(0, -dy); iy < std::min<int64_t>(n, n - dy); ++iy) {
      const size_t from = size_t((iy + dy) * n + x0 + dx), to = size_t(iy * n + x0);
      std::copy_n(log_odds_.begin() + from, x1 - x0, shift_log_odds_.begin() + to);
      std::copy_n(observations_.begin() + from, x1 - x0, shift_observations_.begin() + to);
    }
  }
  log_odds_.swap(shift_log_odds_);
  observations_.swap(shift_observations_);
}

void VisualCostLayer::validate(const TraversabilityView& view) const {
  const PinholeCamera& cam = view.camera;
  require(view.T_vis != nullptr, "a view has no T_vis image");
  const cv::Mat& T = *view.T_vis;
  require(T.type() == CV_32FC1, "T_vis must be CV_32FC1");
  require(T.rows == cam.height() && T.cols == cam.width(),
          "T_vis is " + std::to_string(T.rows) + " x " + std::to_string(T.cols) +
              ", its camera " + std::to_string(cam.height()) + " x " + std::to_string(cam.width()));
  require(cam.pose().matrix().allFinite() && cam.K().allFinite(), "a camera pose is not finite");
  for (int r = 0; r < T.rows; ++r) {
    const float* row = T.ptr<float>(r);
    for (int c = 0; c < T.cols; ++c)
      if (!(row[c] >= 0.0f && row[c] <= 1.0f))  // NaN fails too
        throw std::invalid_argument("VisualCostLayer: T_vis(" + std::to_string(r) + ", " +
                                    std::to_string(c) + ") is not in [0, 1]");
  }
}

VisualFrameStats VisualCostLayer::integrate(const std::vector<TraversabilityView>& views,
                                            const Eigen::Vector2d& robot, double ground_height) {
  require(robot.allFinite(), "the robot position is not finite");
  require(finite(ground_height), "the ground height is not finite");
  for (const TraversabilityView& view : views) validate(view);
  recenter(robot);
  VisualFrameStats stats;
  for (const TraversabilityView& view : views) stats.samples += splatView(view, ground_height);
  stats.cells_updated = fuseFrame();
  return stats;
}

VisualFrameStats VisualCostLayer::integrate(const std::vector<GroundSample>& samples) {
  for (const GroundSample& s : samples) {
    require(s.position.allFinite(), "a ground sample's position is not finite");
    require(s.t_vis >= 0.0f && s.t_vis <= 1.0f, "a ground sample's t_vis is not in [0, 1]");
  }
  VisualFrameStats stats;
  for (const GroundSample& s : samples) {
    int ix, iy;
    if (!worldToCell(s.position, ix, iy)) continue;
    addToFrame(index(ix, iy), s.t_vis);
    ++stats.samples;
  }
  stats.cells_updated = fuseFrame();
  return stats;
}

VisualFrameStats VisualCostLayer::integrate(const LocalMap& map) {
  require(map.width() > 0 && map.height() > 0, "the local map is empty");
  if (!centred_) recenter(map.gridToWorld({0.5 * map.width(), 0.5 * map.height()}));
  // Per cell of the window: frame_count_ counts the known map cells in it,
  // frame_sum_ the obstacles among them.
  VisualFrameStats stats;
  for (int iy = 0; iy < map.height(); ++iy)
    for (int ix = 0; ix < map.width(); ++ix) {
      const CellState state = map.state(ix, iy);
      if (state == CellState::kUnknown) continue;
      int cx, cy;
      if (!worldToCell(map.cellCenter(ix, iy), cx, cy)) continue;
      addToFrame(index(cx, cy), state == CellState::kObstacle ? 1.0f : 0.0f);
      ++stats.samples;
    }
  // As one sample per cell for fuseFrame(): T_vis 0 with an obstacle, 1 when known
  // enough; cells that know too little drop out of the frame.
  const double per_cell = std::pow(params_.cell_size / map.resolution(), 2.0);
  const float enough = static_cast<float>(params_.min_known_fraction * per_cell);
  size_t kept = 0;
  for (uint32_t cell : touched_) {
    const bool obstacle = frame_sum_[cell] > 0.0f;
    const bool known = static_cast<float>(frame_count_[cell]) >= enough;
    frame_sum_[cell] = obstacle ? 0.0f : 1.0f;
    frame_count_[cell] = obstacle || known ? 1 : 0;
    if (frame_count_[cell] == 1) touched_[kept++] = cell;
    else frame_sum_[cell] = 0.0f;
  }
  touched_.resize(kept);
  stats.cells_updated = fuseFrame();
  return stats;
}

size_t VisualCostLayer::splatView(const TraversabilityView& view, double ground_height) {
  const PinholeCamera& cam = view.camera;
  const cv::Mat& T = *view.T_vis;
  const Eigen::Vector3d c = cam.position();
  const double height = c.z() - ground_height;
  if (!(height > 0.0)) return 0;  // a camera at or below the ground sees no ground ahead
  const int s = params_.stride;
  const int block_rows = T.rows / s, block_cols = T.cols / s;
  if (block_rows == 0 || block_cols == 0) return 0;

  // The world ray of pixel (u, v) is M (u, v, 1): linear in u and v.
  const Eigen::Matrix3d M = cam.pose().linear() * cam.K().inverse();

  // Mean T_vis of the ground pixels of each stride x stride block (the sample
  // stands for its block); sky pixels (rays at or above the horizon) are left out.
  block_means_.assign(size_t(block_rows) * size_t(block_cols), 0.0f);
  block_counts_per_block_.assign(block_means_.size(), 0);
  block_sums_.resize(size_t(block_cols));
  block_counts_.resize(size_t(block_cols));
  for (int by = 0; by < block_rows; ++by) {
    std::fill(block_sums_.begin(), block_sums_.end(), 0.0);
    std::fill(block_counts_.begin(), block_counts_.end(), 0);
    for (int r = by * s; r < (by + 1) * s; ++r) {
      const float* row = T.ptr<float>(r);
      const double z0 = M(2, 1) * r + M(2, 2);
      for (int bx = 0; bx < block_cols; ++bx)
        for (int k = bx * s; k < (bx + 1) * s; ++k)
          if (z0 + M(2, 0) * k < 0.0) block_sums_[bx] += row[k], ++block_counts_[bx];
    }
    for (int bx = 0; bx < block_cols; ++bx) {
      const size_t block = size_t(by) * block_cols + bx;
      block_counts_per_block_[block] = block_counts_[bx];
      if (block_counts_[bx] > 0)
        block_means_[block] = static_cast<float>(block_sums_[bx] / block_counts_[bx]);
    }
  }
  const double fx = cam.K()(0, 0);
  const double cs = params_.cell_size;
  const Eigen::Vector2d cam_xy = c.head<2>();
  const Eigen::Vector2d to_cells = (cam_xy - windowOrigin()) / cs;
  const double half_block = 0.5 * (s - 1);
  obstacle_base_.assign(block_means_.size(), 0);
  base_range_.assign(size_t(block_cols), std::numeric_limits<double>::infinity());
  if (params_.occlusion) {
    hideBehindTallObstacles(block_rows, block_cols, s * s);
    for (int by = 0; by < block_rows; ++by)
      for (int bx = 0; bx < block_cols; ++bx)
        if (obstacle_base_[size_t(by) * block_cols + bx])
          base_range_[bx] = groundRange(M * Eigen::Vector3d(bx * s + half_block, baseRow(T, by, bx) + 0.5, 1.0), height);
  }
  size_t samples = 0;
  for (int by = 0; by < block_rows; ++by) {
    const double v = by * s + half_block;
    const Eigen::Vector3d row_ray = M.col(1) * v + M.col(2);
    for (int bx = 0; bx < block_cols; ++bx) {
      const size_t block = size_t(by) * block_cols + bx;
      if (block_counts_per_block_[block] == 0) continue;  // all sky, or hidden
      const double u = bx * s + half_block;
      const Eigen::Vector3d ray = row_ray + M.col(0) * u;
      const double planar = ray.head<2>().norm();
      if (!(planar > 1e-9)) continue;  // straight down: no heading (and inside r_min)
      // Along the ray: between where the block's lower and upper edges meet the
      // ground (+inf for an edge that misses it), clipped to [r_min, r_max].
      double lower = groundRange(M * Eigen::Vector3d(u, v + 0.5 * s, 1.0), height);
      double upper = groundRange(M * Eigen::Vector3d(u, v - 0.5 * s, 1.0), height);
      // A tall obstacle's base to the pixel row: near the horizon one block spans tens of
      // metres of ground, and the block grid put a fence 25 m away 10-20 m behind itself.
      // Nothing of its column reaches beyond it, the ground of a mixed block below neither.
      if (obstacle_base_[block]) lower = upper = base_range_[bx];
      else upper = std::min(upper, base_range_[bx]), lower = std::min(lower, base_range_[bx]);
      const double near = std::max(params_.r_min, std::min(lower, upper));
      double far = std::min(params_.r_max, std::max(lower, upper));
      // A tall obstacle stands where its lowest pixels meet the ground: its base block
      // reaches one cell beyond that, not as far as its upper edge would on flat ground
      // (to r_max when that edge is at the horizon: a streak behind every far fence).
      if (obstacle_base_[block]) far = std::min(params_.r_max, near + cs);
      if (!(far > near)) continue;
      // Across: the block's width s / f times the slant range at each end.
      const Eigen::Vector2d heading = ray.head<2>() / planar;
      const Eigen::Vector2d side = Eigen::Vector2d(-heading.y(), heading.x()) * (0.5 * s / fx / cs);
      const Eigen::Vector2d a = to_cells + heading * (near / cs);
      const Eigen::Vector2d b = to_cells + heading * (far / cs);
      const double near_width = std::hypot(near, height), far_width = std::hypot(far, height);
      const Eigen::Vector2d corners[4] = {a + near_width * side, b + far_width * side,
                                          b - far_width * side, a - near_width * side};
      splatQuad(corners, block_means_[block]);
      ++samples;
    }
  }
  return samples;
}

int VisualCostLayer::baseRow(const cv::Mat& T, int by, int bx) const {
  const int s = params_.stride;
  auto untraversable = [&](int r) {
    const float* row = T.ptr<float>(r);
    double sum = 0.0;
    for (int c = bx * s; c < (bx + 1) * s; ++c) sum += row[c];
    return sum < params_.tau_block * s;
  };
  int r = by * s + s - 1;  // the base block's bottom row
  while (r > by * s && !untraversable(r)) --r;  // its lowest rows may be ground
  while (r + 1 < std::min(T.rows, (by + 2) * s) && untraversable(r + 1)) ++r;  // or it starts below
  return r;
}

void VisualCostLayer::hideBehindTallObstacles(int block_rows, int block_cols, int block_pixels) {
  auto count = [&](int by, int bx) -> int& { return block_counts_per_block_[size_t(by) * block_cols + bx]; };
  auto untraversable = [&](int by, int bx) {
    return count(by, bx) > 0 && block_means_[size_t(by) * block_cols + bx] < params_.tau_block;
  };
  for (int bx = 0; bx < block_cols; ++bx) {
    for (int by = block_rows - 1; by >= 0; --by) {  // from the near ground up
      if (!untraversable(by, bx)) continue;
      int top = by;  // the run of untraversable blocks by .. top
      while (top > 0 && untraversable(top - 1, bx)) --top;
      // A run up to the horizon stands taller than the camera: only its base is on the
      // ground, and it hides the rest of the column. A run that ends in traversable
      // ground below the horizon lies flat (a river) and counts whole.
      const bool tall = top == 0 || count(top - 1, bx) == 0 || count(top, bx) < block_pixels;
      if (!tall) {
        by = top;
        continue;
      }
      for (int h = by - 1; h >= 0; --h) count(h, bx) = 0;
      obstacle_base_[size_t(by) * block_cols + bx] = 1;
      break;
    }
  }
}

void VisualCostLayer::splatQuad(const Eigen::Vector2d (&q)[4], float t_vis) {
  // Scan the rows of cells the quadrilateral spans; in each, its x-extent within
  // the row's strip gives the run of cells it overlaps (it is convex).
  double y_min = q[0].y(), y_max = q[0].y();
  for (const auto& p : q) y_min = std::min(y_min, p.y()), y_max = std::max(y_max, p.y());
  const int iy0 = firstCell(std::floor(y_min), cells_);
  const int iy1 = lastCell(std::ceil(y_max) - 1.0, cells_);
  for (int iy = iy0; iy <= iy1; ++iy) {
    const double lo = std::max(y_min, double(iy)), hi = std::min(y_max, iy + 1.0);
    if (!(hi > lo)) continue;
    double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d& p = q[k];
      const Eigen::Vector2d& r = q[(k + 1) % 4];
      if (p.y() >= lo && p.y() <= hi) {
        x_min = std::min(x_min, p.x());
        x_max = std::max(x_max, p.x());
      }
      for (double y : {lo, hi}) {
        if ((p.y() - y) * (r.y() - y) >= 0.0) continue;  // the edge does not cross y
        const double x = p.x() + (y - p.y()) * (r.x() - p.x()) / (r.y() - p.y());
        x_min = std::min(x_min, x), x_max = std::max(x_max, x);
      }
    }
    const int ix0 = firstCell(std::floor(x_min), cells_);
    const int ix1 = lastCell(std::ceil(x_max) - 1.0, cells_);
    for (int ix = ix0; ix <= ix1; ++ix) addToFrame(index(ix, iy), t_vis);
  }
}

void VisualCostLayer::addToFrame(size_t cell, float t_vis) {
  if (frame_count_[cell]++ == 0) touched_.push_back(static_cast<uint32_t>(cell));
  frame_sum_[cell] += t_vis;
}

size_t VisualCostLayer::fuseFrame() {
  // One update per cell and frame, however many samples fell into it: the samples
  // of one frame are not independent evidence (the same pixels, the same model).
  const float tau = static_cast<float>(params_.tau_block);
  for (uint32_t cell : touched_) {
    const float mean = frame_sum_[cell] / static_cast<float>(frame_count_[cell]);
    const float step = mean < tau ? params_.hit_log_odds : params_.miss_log_odds;
    log_odds_[cell] =
        std::clamp(log_odds_[cell] + step, params_.min_log_odds, params_.max_log_odds);
    if (observations_[cell] < 65535) ++observations_[cell];
    frame_sum_[cell] = 0.0f;
    frame_count_[cell] = 0;
  }
  const size_t updated = touched_.size();
  touched_.clear();
  return updated;
}

void VisualCostLayer::contradict(const std::vector<TraversableDisc>& discs) {
  for (const TraversableDisc& d : discs)
    require(d.centre.allFinite() && finite(d.radius) && d.radius >= 0.0,
            "a traversable disc is not finite or has a negative radius");
  if (++contradict_calls_ == 0) {  // the stamps wrapped: start them afresh
    std::fill(stamp_.begin(), stamp_.end(), 0);
    contradict_calls_ = 1;
  }
  const double cs = params_.cell_size;
  const Eigen::Vector2d origin = windowOrigin();
  for (const TraversableDisc& d : discs) {
    // Cell centres are at origin + (k + 0.5) cs; centre c is in the disc when
    // |c - centre| <= radius.
    const double gx = (d.centre.x() - origin.x()) / cs - 0.5;
    const double gy = (d.centre.y() - origin.y()) / cs - 0.5;
    const double rc = d.radius / cs;
    const double y0 = std::max(0.0, std::ceil(gy - rc));
    const double y1 = std::min(double(cells_ - 1), std::floor(gy + rc));
    for (double y = y0; y <= y1; ++y) {
      const double half = std::sqrt(std::max(0.0, rc * rc - (y - gy) * (y - gy)));
      const int x0 = firstCell(std::ceil(gx - half), cells_);
      const int x1 = lastCell(std::floor(gx + half), cells_);
      for (int x = x0; x <= x1; ++x) {
        const size_t i = index(x, static_cast<int>(y));
        if (stamp_[i] == contradict_calls_) continue;
        stamp_[i] = contradict_calls_;
        log_odds_[i] = std::max(params_.min_log_odds, log_odds_[i] - params_.contradict_log_odds);
      }
    }
  }
}

void VisualCostLayer::contradict(const PlanningGraph& graph) {
  std::vector<TraversableDisc> discs;
  discs.reserve(graph.numNodes());
  for (NodeIndex i = 0; i < graph.numNodes(); ++i)
    discs.push_back({graph.node(i).position, double(graph.node(i).explored_radius)});
  contradict(discs);
}

void VisualCostLayer::clear() {
  std::fill(log_odds_.begin(), log_odds_.end(), 0.0f);
  std::fill(observations_.begin(), observations_.end(), 0);
}

bool VisualCostLayer::blocked(const Eigen::Vector2d& p) const {
  int ix, iy;
  return worldToCell(p, ix, iy) && blockedAt(ix, iy);
}

float VisualCostLayer::logOdds(const Eigen::Vector2d& p) const {
  int ix, iy;
  return worldToCell(p, ix, iy) ? logOddsAt(ix, iy) : 0.0f;
}

int VisualCostLayer::observations(const Eigen::Vector2d& p) const {
  int ix, iy;
  return worldToCell(p, ix, iy) ? observationsAt(ix, iy) : 0;
}

double VisualCostLayer::probability(const Eigen::Vector2d& p) const {
  return 1.0 / (1.0 + std::exp(-double(logOdds(p))));
}

size_t VisualCostLayer::numBlocked() const {
  size_t n = 0;
  for (size_t i = 0; i < log_odds_.size(); ++i) n += isBlocked(i);
  return n;
}

bool VisualCostLayer::blockedBounds(Eigen::Vector2d& lo, Eigen::Vector2d& hi) const {
  int x0 = cells_, y0 = cells_, x1 = -1, y1 = -1;
  for (int iy = 0; iy < cells_; ++iy)
    for (int ix = 0; ix < cells_; ++ix)
      if (isBlocked(index(ix, iy))) {
        x0 = std::min(x0, ix), x1 = std::max(x1, ix);
        y0 = std::min(y0, iy), y1 = std::max(y1, iy);
      }
  if (x1 < 0) return false;
  lo = windowOrigin() + params_.cell_size * Eigen::Vector2d(x0, y0);
  hi = windowOrigin() + params_.cell_size * Eigen::Vector2d(x1 + 1, y1 + 1);
  return true;
}

}  // namespace wildos
