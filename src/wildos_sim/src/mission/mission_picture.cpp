#include "wildos_sim/mission/mission_picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <opencv2/imgproc.hpp>

namespace wildos_sim {
namespace {

const cv::Scalar kEdge(40, 40, 220), kTrajectory(0, 140, 255), kFree(40, 170, 40), kFrontier(220, 60, 20),
    kGoal(0, 0, 200), kPrior(160, 0, 160), kCyan(255, 255, 0), kDarkCyan(120, 120, 0), kInk(20, 20, 20);

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.42) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, kInk, 1, cv::LINE_AA);
}

// The legend (what each colour and mark means) and the scale bar, in the footer.
void drawFooter(cv::Mat& img, int top, double ppm) {
  cv::rectangle(img, cv::Point(0, top), cv::Point(img.cols, img.rows), cv::Scalar(255, 255, 255), -1);
  // The scale bar at the right of the second line; the legend fills the lines from the left.
  const double metres = scaleBarMetres(img.cols / ppm);
  char scale_label[32];
  std::snprintf(scale_label, sizeof(scale_label), "%g m", metres);
  int baseline = 0;
  const int bar = static_cast<int>(std::lround(metres * ppm)), by = top + 36;
  const int bar_left = img.cols - 14 - bar - cv::getTextSize(scale_label, cv::FONT_HERSHEY_SIMPLEX, 0.42, 1, &baseline).width;
  cv::rectangle(img, cv::Point(bar_left, by - 3), cv::Point(bar_left + bar, by), cv::Scalar(0, 0, 0), -1);
  text(img, scale_label, cv::Point(bar_left + bar + 6, by + 2));

  int x = 8, y = top + 17;
  auto entry = [&](const std::string& label, auto&& mark) {
    const int width = 28 + cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.42, 1, &baseline).width;
    const int right = y > top + 17 ? bar_left - 8 : img.cols - 8;
    if (x > 8 && x + width > right) x = 8, y += 19;  // onto the next line
    mark(cv::Point(x + 8, y - 4));
    text(img, label, cv::Point(x + 20, y));
    x += width;
  };
  entry("trajectory", [&](cv::Point c) { cv::line(img, c - cv::Point(8, 0), c + cv::Point(8, 0), kTrajectory, 3); });
  entry("graph edge", [&](cv::Point c) { cv::line(img, c - cv::Point(8, 0), c + cv::Point(8, 0), kEdge, 1); });
  entry("free node", [&](cv::Point c) { cv::circle(img, c, 4, kFree, -1, cv::LINE_AA); });
  entry("frontier node", [&](cv::Point c) { cv::circle(img, c, 4, kFrontier, -1, cv::LINE_AA); });
  entry("object", [&](cv::Point c) { cv::drawMarker(img, c, kGoal, cv::MARKER_STAR, 12, 2); });
  entry("g0", [&](cv::Point c) { cv::drawMarker(img, c, kPrior, cv::MARKER_TILTED_CROSS, 12, 2); });
  entry("goal estimates", [&](cv::Point c) {
    cv::circle(img, c, 5, kCyan, -1, cv::LINE_AA);
    cv::circle(img, c, 5, kDarkCyan, 1, cv::LINE_AA);
  });
  entry("start / end", [&](cv::Point c) {
    cv::circle(img, c - cv::Point(4, 0), 4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    cv::circle(img, c + cv::Point(5, 0), 4, kTrajectory, -1, cv::LINE_AA);
  });
}

// An arrow to the north (up: the map's +y) with an N, in the top right corner below the caption.
void drawNorthArrow(cv::Mat& img, int top) {
  const cv::Point base(img.cols - 22, top + 44), tip(img.cols - 22, top + 14);
  cv::arrowedLine(img, base, tip, cv::Scalar(255, 255, 255), 5, cv::LINE_AA, 0, 0.35);
  cv::arrowedLine(img, base, tip, kInk, 2, cv::LINE_AA, 0, 0.35);
  text(img, "N", cv::Point(img.cols - 28, top + 60), 0.5);
}

}  // namespace

double scaleBarMetres(double width_m) {
  const double most = std::max(width_m / 4.0, 1e-9);
  const double decade = std::pow(10.0, std::floor(std::log10(most)));
  for (double step : {5.0, 2.0, 1.0})
    if (step * decade <= most) return step * decade;
  return decade;
}

cv::Mat drawMission(const World& world, const WorldRaster& raster, const MissionDrawing& d,
                    double ppm, int max_side) {
  const Vec2 size = world.max - world.min;
  ppm = std::min(ppm, max_side / std::max(size.x(), size.y()));
  const int w = std::max(1, static_cast<int>(size.x() * ppm));
  const int h = std::max(1, static_cast<int>(size.y() * ppm));
  auto px = [&](const Vec2& p) {  // x right, y up
    return cv::Point(static_cast<int>((p.x() - world.min.x()) * ppm),
                     static_cast<int>((world.max.y() - p.y()) * ppm));
  };
  cv::Mat img(h + kFooterHeight, w, CV_8UC3);
  // Each pixel takes the raster cell under its centre.
  for (int v = 0; v < h; ++v) {
    auto* row = img.ptr<cv::Vec3b>(v);
    for (int u = 0; u < w; ++u) {
      const Vec2 p(world.min.x() + (u + 0.5) / ppm, world.max.y() - (v + 0.5) / ppm);
      int ix, iy;
      Eigen::Vector3f c(1, 1, 1);
      if (raster.cellOf(p, ix, iy)) {
        const int o = raster.obstacleIndex(ix, iy);
        c = o >= 0 ? world.obstacles[o].colour : groundColour(raster.ground(ix, iy));
        if (o < 0) c = 0.55f * c + Eigen::Vector3f::Constant(0.45f);  // pale ground, vivid obstacles
      }
      row[u] = cv::Vec3b(static_cast<uint8_t>(255 * c.z()), static_cast<uint8_t>(255 * c.y()),
                         static_cast<uint8_t>(255 * c.x()));
    }
  }
  const int thin = std::max(1, static_cast<int>(std::lround(0.08 * ppm)));
  for (const auto& [a, b] : d.graph.edges)
    cv::line(img, px(a), px(b), kEdge, thin, cv::LINE_AA);
  for (size_t i = 1; i < d.trajectory.size(); ++i)
    cv::line(img, px(d.trajectory[i - 1]), px(d.trajectory[i]), kTrajectory, std::max(2, 2 * thin), cv::LINE_AA);
  const int node_r = std::max(2, static_cast<int>(0.3 * ppm));
  for (const Vec2& p : d.graph.free_nodes)
    cv::circle(img, px(p), node_r, kFree, -1, cv::LINE_AA);
  for (const Vec2& p : d.graph.frontier_nodes)
    cv::circle(img, px(p), node_r, kFrontier, -1, cv::LINE_AA);

  const int mark = std::max(6, static_cast<int>(1.2 * ppm));
  const Vec2 goal = world.goalPosition();
  cv::drawMarker(img, px(goal), kGoal, cv::MARKER_STAR, 2 * mark, 2);
  cv::drawMarker(img, px(world.mission.prior_goal), kPrior, cv::MARKER_TILTED_CROSS, 2 * mark, 2);
  const int dot = std::max(3, mark / 3);
  for (const Vec2& e : d.estimate_trail) {
    cv::circle(img, px(e), dot, kCyan, -1, cv::LINE_AA);
    cv::circle(img, px(e), dot, kDarkCyan, 1, cv::LINE_AA);  // visible on pale ground
  }
  if (d.estimate) {
    cv::circle(img, px(*d.estimate), mark, kCyan, -1, cv::LINE_AA);
    cv::circle(img, px(*d.estimate), mark, kDarkCyan, 2, cv::LINE_AA);
  }
  if (!d.trajectory.empty()) {
    cv::circle(img, px(d.trajectory.front()), mark / 2 + 2, cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
    cv::circle(img, px(d.trajectory.back()), mark / 2 + 2, kTrajectory, -1, cv::LINE_AA);
  }
  if (!d.caption.empty()) {
    cv::rectangle(img, cv::Point(0, 0), cv::Point(w, 28), cv::Scalar(255, 255, 255), -1);
    // Smaller type for a long caption (a query in it) on a narrow picture.
    int baseline = 0;
    const double width = cv::getTextSize(d.caption, cv::FONT_HERSHEY_SIMPLEX, 0.55, 1, &baseline).width;
    const double scale = 0.55 * std::min(1.0, (w - 16) / std::max(1.0, width));
    cv::putText(img, d.caption, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, scale, kInk, 1, cv::LINE_AA);
  }
  drawNorthArrow(img, d.caption.empty() ? 0 : 28);
  drawFooter(img, h, ppm);
  return img;
}

}  // namespace wildos_sim
