#include "wildos_sim/sensors/oracle_vision.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace wildos_sim {

OracleVisionParams OracleVisionParams::preset(const std::string& level, uint32_t seed) {
  OracleVisionParams p;
  p.seed = seed;
  if (level == "none") return p;
  // Sigmas in pixels of a 480-wide image; noise and rates loosely bracket what a
  // small model trained on few scenes gets wrong (docs/RESULTS.md).
  if (level == "mild") {
    p.blur_sigma = 2.0;
    p.noise_sigma = 0.05;
    p.missed_frontier_rate = 0.2;
    p.false_frontiers = 1.0;
    return p;
  }
  if (level == "strong") {
    p.blur_sigma = 4.0;
    p.noise_sigma = 0.15;
    p.missed_frontier_rate = 0.5;
    p.false_frontiers = 3.0;
    return p;
  }
  if (level == "correlated") {
    // A model's errors are mostly where it misreads the scene, not per pixel: the blur of
    // its coarse features stays, the i.i.d. noise and frontier drops give way to errors
    // anchored in the world (CorrelatedErrorParams' defaults).
    p.blur_sigma = 2.0;
    p.noise_sigma = 0.02;
    p.correlated = CorrelatedErrorParams();
    return p;
  }
  throw std::invalid_argument("oracle vision level '" + level +
                              "' is not none, mild, strong or correlated");
}

OracleVision::OracleVision(const OracleVisionParams& params) : params_(params), rng_(params.seed) {
  if (params.blur_sigma < 0.0 || params.noise_sigma < 0.0 || params.false_frontiers < 0.0 ||
      params.false_frontier_radius < 0.0 || params.frontier_radius < 0.0)
    throw std::invalid_argument("oracle vision: negative blur, noise, count or radius");
  if (params.missed_frontier_rate < 0.0 || params.missed_frontier_rate > 1.0)
    throw std::invalid_argument("oracle vision: missed_frontier_rate outside [0, 1]");
  if (params.correlated) {
    CorrelatedErrorParams correlated = *params.correlated;
    correlated.seed = params.seed;
    correlated_.emplace(correlated);
  }
}

namespace {

constexpr double kFrontierBandWidth = 3.0;  // [px]: RenderSettings::frontier_reach 2 -> ~3 px

void clampUnit(cv::Mat& m) { cv::min(cv::max(m, 0.0), 1.0, m); }

}  // namespace

void OracleVision::makeMaps(const CameraFrame& frame, VisionMapsImage& out) {
  makeMaps(frame, nullptr, out);
}

void OracleVision::makeMaps(const CameraFrame& frame, const PinholeCamera& camera,
                            const Eigen::Isometry3d& world_from_optical, double time,
                            VisionMapsImage& out) {
  const View view{camera, world_from_optical, time};
  makeMaps(frame, &view, out);
}

void OracleVision::makeMaps(const CameraFrame& frame, const View* view, VisionMapsImage& out) {
  const int w = frame.width, h = frame.height;
  out.width = w;
  out.height = h;
  out.traversability.resize(frame.traversability.size());
  const float safe = params_.safe_threshold;
  std::transform(frame.traversability.begin(), frame.traversability.end(), out.traversability.begin(),
                 [safe](float t) { return t >= safe ? 1.0f : 0.0f; });
  out.frontiers.resize(frame.frontier.size());
  std::transform(frame.frontier.begin(), frame.frontier.end(), out.frontiers.begin(),
                 [](uint8_t f) { return f ? 1.0f : 0.0f; });
  out.object_mask.resize(frame.object_mask.size());
  std::transform(frame.object_mask.begin(), frame.object_mask.end(), out.object_mask.begin(),
                 [](uint8_t m) { return m ? 255 : 0; });
  if (w == 0 || h == 0) return;

  cv::Mat trav(h, w, CV_32FC1, out.traversability.data());
  cv::Mat front(h, w, CV_32FC1, out.frontiers.data());
  const int r = static_cast<int>(std::lround(params_.frontier_radius * w));
  if (r > 0)
    cv::dilate(front, front, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));

  if (correlated_ && view) correlated_->apply(frame, view->camera, view->world_from_optical, view->time, out);
  if (params_.missed_frontier_rate > 0.0) {
    cv::Mat binary = front > 0.5f, labels;
    const int n = cv::connectedComponents(binary, labels, 8, CV_32S);
    std::bernoulli_distribution miss(params_.missed_frontier_rate);
    std::vector<uint8_t> dropped(n, 0);
    for (int i = 1; i < n; ++i) dropped[i] = miss(rng_);
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u)
        if (dropped[labels.at<int32_t>(v, u)]) front.at<float>(v, u) = 0.0f;
  }
  if (params_.false_frontiers > 0.0) {
    std::poisson_distribution<int> count(params_.false_frontiers);
    std::uniform_int_distribution<int> col(0, w - 1), row(0, h - 1);
    const int radius = std::max(1, static_cast<int>(params_.false_frontier_radius * w));
    for (int k = count(rng_); k > 0; --k)
      cv::circle(front, cv::Point(col(rng_), row(rng_)), radius, cv::Scalar(1.0), cv::FILLED);
  }
  if (params_.blur_sigma > 0.0) {
    cv::GaussianBlur(trav, trav, cv::Size(), params_.blur_sigma);
    cv::GaussianBlur(front, front, cv::Size(), params_.blur_sigma);
    // Blur widens a thin frontier band and lowers its peak below tau_front; a
    // model's confidence stays high on the boundary, so restore the peak of a band
    // of the ground truth's width (the blur of a band of width b peaks at
    // erf(b / (2 sqrt(2) sigma))).
    const double band = std::max(kFrontierBandWidth, 2.0 * r + 1.0);
    front *= 1.0 / std::erf(band / (2.0 * std::sqrt(2.0) * params_.blur_sigma));
  }
  if (params_.noise_sigma > 0.0) {
    std::normal_distribution<float> noise(0.0f, static_cast<float>(params_.noise_sigma));
    for (float& t : out.traversability) t += noise(rng_);
    for (float& f : out.frontiers) f += noise(rng_);
  }
  clampUnit(trav);
  clampUnit(front);
}

}  // namespace wildos_sim
