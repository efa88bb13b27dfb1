#include "wildos_core/scoring/reference_frontier_scorer.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include <opencv2/core.hpp>

namespace wildos {

namespace {

float clamp01(float x) { return std::isnan(x) ? 0.0f : std::min(1.0f, std::max(0.0f, x)); }

struct Image {
  int h = 0, w = 0;
  std::vector<float> v;
  float at(int r, int c) const { return v[size_t(r) * w + c]; }
};

Image load(const cv::Mat& m) {
  Image img{m.rows, m.cols, std::vector<float>(size_t(m.rows) * m.cols)};
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c) img.v[size_t(r) * m.cols + c] = clamp01(m.at<float>(r, c));
  return img;
}

// Binary erosion (take_min) or dilation over the window [x - before, x + after] along
// one axis; pixels outside the image are ignored.
std::vector<uint8_t> filter1d(const std::vector<uint8_t>& in, int h, int w, bool along_rows,
                              int before, int after, bool take_min) {
  std::vector<uint8_t> out(in.size());
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      uint8_t acc = take_min ? 1 : 0;
      for (int d = -before; d <= after; ++d) {
        const int rr = along_rows ? r : r + d, cc = along_rows ? c + d : c;
        if (rr < 0 || cc < 0 || rr >= h || cc >= w) continue;
        const uint8_t x = in[size_t(rr) * w + cc];
        acc = take_min ? std::min(acc, x) : std::max(acc, x);
      }
      out[size_t(r) * w + c] = acc;
    }
  return out;
}

// F_conf (Eq. 13 plus the authors' T gate and opening) at full resolution.
Image frontierConfidence(const Image& T, const Image& F, const ScoringParams& p) {
  std::vector<uint8_t> mask(F.v.size());
  for (size_t i = 0; i < F.v.size(); ++i)
    mask[i] = F.v[i] > p.tau_front && T.v[i] >= p.tau_front_trav;
  if (p.frontier_opening > 1) {
    // Opening = erosion by the square, then dilation by its reflection.
    const int lo = p.frontier_opening / 2, hi = p.frontier_opening - 1 - lo;
    mask = filter1d(mask, F.h, F.w, true, lo, hi, true);
    mask = filter1d(mask, F.h, F.w, false, lo, hi, true);
    mask = filter1d(mask, F.h, F.w, true, hi, lo, false);
    mask = filter1d(mask, F.h, F.w, false, hi, lo, false);
  }
  Image out{F.h, F.w, F.v};
  for (size_t i = 0; i < out.v.size(); ++i)
    if (!mask[i]) out.v[i] = 0.0f;
  return out;
}

// MCIP from `source` to every pixel: 8-connected, a step into q costs its length
// (1 or sqrt 2) times w(q) = 1 / (T(q) + epsilon), only passable pixels (T > tau_trav)
// are entered, no diagonal step past an impassable orthogonal neighbour; the source
// is left even when it is not passable itself.
std::vector<double> mcip(const Image& T, Pixel source, const ScoringParams& p) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(T.v.size(), inf);
  auto passable = [&](int r, int c) {
    return r >= 0 && c >= 0 && r < T.h && c < T.w && T.at(r, c) > p.tau_trav;
  };
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const int s = source.row * T.w + source.col;
  cost[s] = 0.0;
  open.push({0.0, s});
  while (!open.empty()) {
    const auto [c0, i] = open.top();
    open.pop();
    if (c0 > cost[i]) continue;
    const int r = i / T.w, c = i % T.w;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if ((dr == 0 && dc == 0) || !passable(r + dr, c + dc)) continue;
        if (dr != 0 && dc != 0 && (!passable(r + dr, c) || !passable(r, c + dc))) continue;
        const double len = (dr != 0 && dc != 0) ? std::sqrt(2.0) : 1.0;
        const int j = (r + dr) * T.w + (c + dc);
        const double cj = c0 + len / (double(T.v[j]) + p.epsilon);
        if (cj < cost[j]) {
          cost[j] = cj;
          open.push({cj, j});
        }
      }
  }
  return cost;
}

}  // namespace

ReferenceFrontierScorer::ReferenceFrontierScorer(const ScoringParams& params) : params_(params) {
  validateScoringParams(params_);
}

std::vector<NodeScore> ReferenceFrontierScorer::score(const std::vector<CameraFrame>& cameras,
                                                      const std::vector<FrontierNode>& nodes,
                                                      const Eigen::Vector3d& robot) const {
  validateScoringInput(cameras, nodes, robot);
  const ScoringParams& p = params_;
  std::vector<NodeScore> out(nodes.size());
  for (const CameraFrame& frame : cameras) {
    const Image T = load(*frame.T_vis);
    const Image Fconf = frontierConfidence(T, load(*frame.F_vis), p);
    const double norm = T.h + T.w;  // H + W
    for (size_t i = 0; i < nodes.size(); ++i) {
      if (groundDistance(nodes[i].position, robot) > p.d_score_max) continue;
      const auto source = sourcePixel(frame.camera, nodes[i].position, robot, p);
      if (!source) continue;
      const std::vector<double> cost = mcip(T, *source, p);
      NodeScore& result = out[i];
      if (!result.valid) result = {true, std::vector<float>(p.n_bins, 0.0f)};
      for (int r = 0; r < T.h; ++r)
        for (int c = 0; c < T.w; ++c) {
          const size_t j = size_t(r) * T.w + c;
          if (!(T.v[j] > p.tau_trav) || Fconf.v[j] <= 0.0f || !std::isfinite(cost[j])) continue;
          const double R = 1.0 - std::tanh(cost[j] / norm);
          const Eigen::Vector2d h_p = frame.camera.pixelHeading(c, r);
          for (int k = 0; k < p.n_bins; ++k) {
            const double G = (3.0 + h_p.dot(binHeading(k, p.n_bins))) / 4.0;
            result.scores[k] = std::max(result.scores[k], float(G * R * Fconf.v[j]));
          }
        }
    }
  }
  return out;
}

}  // namespace wildos
