// VisualCostLayer: long-range traversability evidence for the safe distance d~
// (Sec. IV-F). The coarse grid counts everything unexplored as free, so a river or
// a fence line the cameras see clearly at 20-80 m costs nothing until the robot
// stands at it. This layer projects each camera's T_vis onto flat ground beyond the
// local map, fuses it over frames as clamped log-odds of "untraversable" in a
// rolling window of coarse cells in the fixed frame, and lets geometry overrule it
// (cells the graph has explored decay toward free). CoarseGrid treats the cells it
// calls blocked as impassable.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "wildos_core/scoring/pinhole_camera.h"

namespace wildos {

class LocalMap;
class PlanningGraph;

struct VisualCostLayerParams {
  double cell_size = 1.0;      // [m] side of a cell (the coarse grid's)
  double window_size = 400.0;  // [m] side of the square window kept around the robot
  // [m] ground distance from the camera of the pixels used: beyond the local map
  // (nearer, geometry knows better) and short of where flat ground stops holding.
  double r_min = 8.0;
  double r_max = 80.0;
  // [px] one sample per stride x stride block: the mean T_vis of its pixels that
  // look at the ground (sky pixels of a block across the horizon are left out).
  int stride = 4;
  double tau_block = 0.5;  // a cell's mean T_vis below this is evidence for "untraversable"
  // In each image column, a run of untraversable blocks that reaches the horizon is an
  // obstacle taller than the camera (a tree, a wall, a fence higher than the mount):
  // only its lowest block stands on the ground and it hides the rest of the column —
  // its upper pixels would otherwise project onto the ground behind it as a false wall.
  // A run that ends in traversable ground below the horizon lies flat (a river) and
  // counts whole. false: every block counts.
  bool occlusion = false;
  float hit_log_odds = 0.7f;    // added by a frame that sees the cell untraversable
  float miss_log_odds = -0.4f;  // added by a frame that sees it traversable
  float min_log_odds = -2.0f;   // clamps: old evidence can be overturned in a few frames
  float max_log_odds = 3.5f;
  // Blocked = log-odds >= blocked_log_odds after at least min_observations frames:
  // with the defaults three agreeing frames, so one noisy frame never blocks.
  float blocked_log_odds = 2.0f;
  int min_observations = 3;
  float contradict_log_odds = 1.0f;  // removed per contradict() from explored cells
  // integrate(LocalMap): a cell at least this full of known, obstacle-free local-map
  // cells is seen traversable (a cell at the map's edge, mostly outside it, says little).
  double min_known_fraction = 0.5;
};

// One camera of a vision frame: T_vis is CV_32FC1 of the camera's size, values in
// [0, 1] (1 = traversable).
struct TraversabilityView {
  PinholeCamera camera;
  const cv::Mat* T_vis = nullptr;
};

// Evidence already on the ground: a point and the T_vis seen there.
struct GroundSample {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  float t_vis = 1.0f;
};

// A disc the local map or the navigation graph has shown traversable.
struct TraversableDisc {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;
};

// What one integrate() call did.
struct VisualFrameStats {
  size_t samples = 0;        // pixel blocks (or ground samples) that reached the grid
  size_t cells_updated = 0;  // cells whose log-odds the frame updated (once each)
};

class VisualCostLayer {
 public:
  // Throws std::invalid_argument on parameters outside their domain.
  explicit VisualCostLayer(const VisualCostLayerParams& params = VisualCostLayerParams());

  // Moves the window so that it is centred on the robot's cell, keeping the
  // evidence of the cells that stay inside. Throws std::invalid_argument on a
  // non-finite position.
  void recenter(const Eigen::Vector2d& robot);

  // One vision frame: recentres on the robot, projects every stride block of every
  // view onto the plane z = ground_height, splats each block's mean T_vis into the
  // cells its footprint covers, then updates each covered cell once from the mean
  // of what fell into it. A block's footprint is a trapezoid along its centre
  // ray's heading, between the ground distances (from below the camera) of its
  // lower and upper edge rays (+inf when one misses the ground) clipped to
  // [r_min, r_max], as wide as the block at each end: at slant range d and
  // depression angle a about d s / f across and d s / (f sin a) along the ray.
  // Blocks meet edge to edge, so far ground has no holes; a block with no ground
  // pixel or whose ground lies outside [r_min, r_max] adds nothing.
  // Throws std::invalid_argument (and changes nothing) on a
  // missing, mis-sized, non-CV_32FC1 or non-finite image, values outside [0, 1],
  // or a non-finite robot position, ground height or camera pose.
  VisualFrameStats integrate(const std::vector<TraversabilityView>& views,
                             const Eigen::Vector2d& robot, double ground_height);

  // The same fusion for evidence already on the ground (one cell per sample).
  // Throws std::invalid_argument (and changes nothing) on a non-finite position or
  // a t_vis outside [0, 1].
  VisualFrameStats integrate(const std::vector<GroundSample>& samples);

  // The LiDAR's local map as evidence of the same kind: a cell holding one obstacle
  // cell of the map is seen untraversable (the maximum, not the mean: a fence a
  // tenth of a cell thick still closes the cell), a cell at least min_known_fraction
  // full of known obstacle-free cells is seen traversable, the rest learn nothing.
  // So a hedge, a bank or a fence the robot has driven along stays in d~ beyond the
  // graph's explored discs, and vision is corrected where the LiDAR saw the ground.
  // The window is not moved (a first call centres it on the map). Throws
  // std::invalid_argument on an empty map.
  VisualFrameStats integrate(const LocalMap& map);

  // Geometry wins over vision: cells whose centre lies in one of the discs lose
  // contradict_log_odds (once per call), down to min_log_odds. Throws
  // std::invalid_argument (and changes nothing) on a non-finite or negative disc.
  void contradict(const std::vector<TraversableDisc>& discs);
  // The explored discs of the graph's nodes.
  void contradict(const PlanningGraph& graph);

  void clear();

  // Queries by world point; outside the window a point is unknown (0, not blocked).
  bool blocked(const Eigen::Vector2d& p) const;
  float logOdds(const Eigen::Vector2d& p) const;
  int observations(const Eigen::Vector2d& p) const;
  // P(untraversable) of the point's cell: 0.5 when unknown.
  double probability(const Eigen::Vector2d& p) const;

  // The window: cells (ix, iy), 0 <= ix, iy < windowCells(), cell (0, 0) has its
  // lower corner at windowOrigin(), on the lattice of multiples of cell_size.
  const VisualCostLayerParams& params() const { return params_; }
  double cellSize() const { return params_.cell_size; }
  int windowCells() const { return cells_; }
  Eigen::Vector2d windowOrigin() const;
  bool worldToCell(const Eigen::Vector2d& p, int& ix, int& iy) const;
  Eigen::Vector2d cellCenter(int ix, int iy) const;
  float logOddsAt(int ix, int iy) const { return log_odds_[index(ix, iy)]; }
  int observationsAt(int ix, int iy) const { return observations_[index(ix, iy)]; }
  bool blockedAt(int ix, int iy) const { return isBlocked(index(ix, iy)); }
  size_t numBlocked() const;
  // World bounds of the blocked cells (lower corner of the lowest, upper corner of
  // the highest); false when none is blocked.
  bool blockedBounds(Eigen::Vector2d& lo, Eigen::Vector2d& hi) const;

 private:
  size_t index(int ix, int iy) const { return size_t(iy) * size_t(cells_) + size_t(ix); }
  bool isBlocked(size_t i) const {
    return log_odds_[i] >= params_.blocked_log_odds &&
           observations_[i] >= params_.min_observations;
  }
  void validate(const TraversabilityView& view) const;
  // With occlusion: zeroes the counts of the blocks hidden behind tall obstacles.
  void hideBehindTallObstacles(int block_rows, int block_cols, int block_pixels);
  // The lowest pixel row of the obstacle whose base block is (by, bx): where it meets the ground.
  int baseRow(const cv::Mat& T, int by, int bx) const;
  size_t splatView(const TraversabilityView& view, double ground_height);
  // Adds one footprint (a convex quadrilateral in window-cell coordinates) to the
  // frame's sums of every cell it overlaps.
  void splatQuad(const Eigen::Vector2d (&corners)[4], float t_vis);
  void addToFrame(size_t cell, float t_vis);
  size_t fuseFrame();

  VisualCostLayerParams params_;
  int cells_ = 0;
  bool centred_ = false;
  int64_t origin_x_ = 0, origin_y_ = 0;  // lattice index of cell (0, 0)
  std::vector<float> log_odds_;
  std::vector<uint16_t> observations_;
  // Per-frame scratch: the sum and count of the samples that fell into a cell.
  std::vector<float> frame_sum_;
  std::vector<uint32_t> frame_count_;
  std::vector<uint32_t> touched_;
  std::vector<uint32_t> stamp_;  // contradict(): the call that last lowered a cell
  uint32_t contradict_calls_ = 0;
  std::vector<float> shift_log_odds_;  // recenter() scratch
  std::vector<uint16_t> shift_observations_;
  std::vector<float> block_means_;  // splatView() scratch
  std::vector<double> block_sums_;
  std::vector<int> block_counts_;
  std::vector<int> block_counts_per_block_;  // ground pixels of each block
  std::vector<uint8_t> obstacle_base_;       // the block is a tall obstacle's base (occlusion)
  std::vector<double> base_range_;           // per block column: ground range of its obstacle's base
};

}  // namespace wildos
