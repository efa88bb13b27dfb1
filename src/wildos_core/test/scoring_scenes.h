// Synthetic camera frames for the scoring tests and benchmark: a forward camera over
// flat ground, ground that is traversable below the horizon with obstacles, and a
// visual-frontier band just below the horizon.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "wildos_core/scoring/scoring_types.h"

namespace wildos::scenes {

// A camera at `position` looking along world yaw `yaw`, pitched down by `pitch`
// [rad], horizontal field of view `hfov`, principal point at the image centre.
inline PinholeCamera forwardCamera(int height, int width, const Eigen::Vector3d& position,
                                   double yaw, double pitch = 0.1, double hfov = M_PI / 2) {
  const double f = 0.5 * width / std::tan(0.5 * hfov);
  Eigen::Matrix3d K;
  K << f, 0, 0.5 * (width - 1), 0, f, 0.5 * (height - 1), 0, 0, 1;
  const Eigen::Vector3d forward(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                                -std::sin(pitch));
  const Eigen::Vector3d right(std::sin(yaw), -std::cos(yaw), 0.0);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = right;
  T.linear().col(1) = forward.cross(right);  // down
  T.linear().col(2) = forward;
  T.translation() = position;
  return PinholeCamera(K, T, height, width);
}

// Where the ray through pixel (u, v) meets the plane z = ground_z (the pixel must
// look down).
inline Eigen::Vector3d groundPoint(const PinholeCamera& cam, double u, double v,
                                   double ground_z = 0.0) {
  const Eigen::Vector3d ray = cam.pose().linear() * (cam.K().inverse() * Eigen::Vector3d(u, v, 1));
  const double t = (ground_z - cam.position().z()) / ray.z();
  return cam.position() + t * ray;
}

// Image row of the horizon (rays parallel to the ground).
inline int horizonRow(const PinholeCamera& cam) {
  const Eigen::Matrix3d R = cam.pose().linear();
  // Optical direction (x, y, 1) is horizontal when its world z vanishes at x = 0.
  const double y = -R(2, 2) / R(2, 1);
  return int(std::lround(cam.K()(1, 1) * y + cam.K()(1, 2)));
}

struct Maps {
  cv::Mat T, F;
};

// A realistic frame: sky (T = 0) above the horizon, ground with T in [0.92, 1]
// below it, `obstacles` ellipses (trees, rocks: T = 0.05) and `bushes` of T = 0.6,
// a frontier band (F in [0.7, 1]) from the horizon down `band` rows on open ground,
// broken into segments. Structures are at least min_size px, as the vision model's
// maps are at its patch resolution (16 px) and upsampled.
inline Maps realisticMaps(int height, int width, int horizon, uint32_t seed, int obstacles = 12,
                          int bushes = 4, int band = 40, int min_size = 16) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Maps m{cv::Mat(height, width, CV_32FC1, cv::Scalar(0.0f)),
         cv::Mat(height, width, CV_32FC1, cv::Scalar(0.0f))};
  horizon = std::max(0, std::min(height - 1, horizon));
  // Ground traversability: a smooth field in [0.92, 1] (bilinear from patches).
  cv::Mat coarse(std::max(2, height / 16), std::max(2, width / 16), CV_32FC1);
  for (int r = 0; r < coarse.rows; ++r)
    for (int c = 0; c < coarse.cols; ++c) coarse.at<float>(r, c) = float(0.92 + 0.08 * U(rng));
  cv::Mat smooth;
  cv::resize(coarse, smooth, m.T.size(), 0, 0, cv::INTER_LINEAR);
  smooth.rowRange(horizon, height).copyTo(m.T.rowRange(horizon, height));
  // Frontier band on the ground just below the horizon, in segments.
  const int band_end = std::min(height, horizon + band);
  for (int c = 0; c < width;) {
    const int len = int(width * (0.1 + 0.25 * U(rng)));
    const bool open = U(rng) < 0.65;
    const float value = float(0.7 + 0.3 * U(rng));
    for (int cc = c; cc < std::min(width, c + len); ++cc)
      for (int r = horizon; r < band_end && open; ++r) m.F.at<float>(r, cc) = value;
    c += len;
  }
  auto ellipses = [&](int n, float value, bool clear_frontier) {
    for (int i = 0; i < n; ++i) {
      const cv::Point centre(int(U(rng) * width), horizon + int(U(rng) * (height - horizon)));
      const cv::Size axes(min_size / 2 + int(U(rng) * width * 0.06),
                          min_size / 2 + int(U(rng) * height * 0.12));
      const double angle = U(rng) * 180.0;
      cv::ellipse(m.T, centre, axes, angle, 0, 360, cv::Scalar(value), cv::FILLED);
      if (clear_frontier)
        cv::ellipse(m.F, centre, axes, angle, 0, 360, cv::Scalar(0.0f), cv::FILLED);
    }
  };
  ellipses(obstacles, 0.05f, true);
  ellipses(bushes, 0.6f, false);
  return m;
}

// A frame of independent patch-level noise (bilinear, `cell` px patches): T and F
// both random, no structure — many small gaps and islands.
inline Maps noiseMaps(int height, int width, uint32_t seed, int cell) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> U(0.0f, 1.0f);
  Maps m;
  for (cv::Mat* out : {&m.T, &m.F}) {
    cv::Mat coarse(std::max(2, height / cell), std::max(2, width / cell), CV_32FC1);
    for (int r = 0; r < coarse.rows; ++r)
      for (int c = 0; c < coarse.cols; ++c) coarse.at<float>(r, c) = U(rng);
    cv::resize(coarse, *out, cv::Size(width, height), 0, 0, cv::INTER_LINEAR);
  }
  // Bias T to mostly traversable ground (threshold 0.9 must pass often).
  m.T = 0.75f + 0.35f * m.T;
  cv::min(m.T, 1.0f, m.T);
  return m;
}

// Frontier nodes on the ground in view: random pixels below `min_row` back-projected.
inline std::vector<FrontierNode> nodesInView(const PinholeCamera& cam, int n, int min_row,
                                             uint32_t seed, NodeId first_id = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, cam.width() - 1.0), v(min_row, cam.height() - 1.0);
  std::vector<FrontierNode> nodes;
  for (int i = 0; i < n; ++i) {
    FrontierNode node;
    node.id = first_id + NodeId(i);
    node.position = groundPoint(cam, u(rng), v(rng));
    nodes.push_back(node);
  }
  return nodes;
}

// Hand-built frames at 270 x 480 for behaviour tests: a camera 1 m up looking along
// world yaw `yaw`, sky above the horizon, T = 1 ground below it, F = 0.9 in a band
// of 30 rows just below the horizon between columns band_from and band_to.
struct Scripted {
  PinholeCamera camera;
  Maps maps;
  int horizon;
  CameraFrame view() const { return {camera, &maps.T, &maps.F}; }
  // A frontier node on the ground seen at pixel (row, col).
  FrontierNode nodeAt(NodeId id, double row, double col) const {
    FrontierNode v;
    v.id = id;
    v.position = groundPoint(camera, col, row);
    return v;
  }
};

inline Scripted scriptedFrame(double yaw = 0.0, int band_from = 0, int band_to = 480) {
  const PinholeCamera cam = forwardCamera(270, 480, {0, 0, 1.0}, yaw, 0.1);
  const int horizon = horizonRow(cam);
  Maps m{cv::Mat(270, 480, CV_32FC1, cv::Scalar(0.0f)), cv::Mat(270, 480, CV_32FC1, cv::Scalar(0.0f))};
  m.T.rowRange(horizon, 270).setTo(1.0f);
  m.F(cv::Range(horizon, horizon + 30), cv::Range(band_from, band_to)).setTo(0.9f);
  return {cam, m, horizon};
}

}  // namespace wildos::scenes
