#include "wildos_sim/mission/mission_picture.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace wildos_sim {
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
  cv::Mat img(h, w, CV_8UC3);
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
    cv::line(img, px(a), px(b), cv::Scalar(40, 40, 220), thin, cv::LINE_AA);
  for (size_t i = 1; i < d.trajectory.size(); ++i)
    cv::line(img, px(d.trajectory[i - 1]), px(d.trajectory[i]), cv::Scalar(0, 140, 255),
             std::max(2, 2 * thin), cv::LINE_AA);
  const int node_r = std::max(2, static_cast<int>(0.3 * ppm));
  for (const Vec2& p : d.graph.free_nodes)
    cv::circle(img, px(p), node_r, cv::Scalar(40, 170, 40), -1, cv::LINE_AA);
  for (const Vec2& p : d.graph.frontier_nodes)
    cv::circle(img, px(p), node_r, cv::Scalar(220, 60, 20), -1, cv::LINE_AA);

  const int mark = std::max(6, static_cast<int>(1.2 * ppm));
  const Vec2 goal = world.goalPosition();
  cv::drawMarker(img, px(goal), cv::Scalar(0, 0, 200), cv::MARKER_STAR, 2 * mark, 2);
  cv::drawMarker(img, px(world.mission.prior_goal), cv::Scalar(160, 0, 160),
                 cv::MARKER_TILTED_CROSS, 2 * mark, 2);
  const cv::Scalar cyan(255, 255, 0), dark_cyan(120, 120, 0);
  const int dot = std::max(3, mark / 3);
  for (const Vec2& e : d.estimate_trail) {
    cv::circle(img, px(e), dot, cyan, -1, cv::LINE_AA);
    cv::circle(img, px(e), dot, dark_cyan, 1, cv::LINE_AA);  // visible on pale ground
  }
  if (d.estimate) {
    cv::circle(img, px(*d.estimate), mark, cyan, -1, cv::LINE_AA);
    cv::circle(img, px(*d.estimate), mark, dark_cyan, 2, cv::LINE_AA);
  }
  if (!d.trajectory.empty()) {
    cv::circle(img, px(d.trajectory.front()), mark / 2 + 2, cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
    cv::circle(img, px(d.trajectory.back()), mark / 2 + 2, cv::Scalar(0, 140, 255), -1, cv::LINE_AA);
  }
  if (!d.caption.empty()) {
    cv::rectangle(img, cv::Point(0, 0), cv::Point(w, 28), cv::Scalar(255, 255, 255), -1);
    // Smaller type for a long caption (a query in it) on a narrow picture.
    int baseline = 0;
    const double width = cv::getTextSize(d.caption, cv::FONT_HERSHEY_SIMPLEX, 0.55, 1, &baseline).width;
    const double scale = 0.55 * std::min(1.0, (w - 16) / std::max(1.0, width));
    cv::putText(img, d.caption, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, scale,
                cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
  }
  return img;
}

}  // namespace wildos_sim
