#include "graph_drawing.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>

namespace wildos {

cv::Mat drawGraph(const NavGraph& graph, const SyntheticScene& scene,
                  const std::vector<Eigen::Vector2d>& trajectory, double ppm) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e18), hi = -lo;
  graph.forEachNode([&](const NavNode& v) {
    const Eigen::Vector2d r = Eigen::Vector2d::Constant(v.explored_radius);
    lo = lo.cwiseMin(v.position - r);
    hi = hi.cwiseMax(v.position + r);
  });
  for (const auto& p : trajectory) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  lo -= Eigen::Vector2d::Constant(2.0);
  hi += Eigen::Vector2d::Constant(2.0);
  const int w = std::max(1, int((hi.x() - lo.x()) * ppm));
  const int h = std::max(1, int((hi.y() - lo.y()) * ppm));
  // x right, y up (REP 103 seen from above).
  auto px = [&](const Eigen::Vector2d& p) {
    return cv::Point(int((p.x() - lo.x()) * ppm), int((hi.y() - p.y()) * ppm));
  };
  auto radius = [&](double r) { return std::max(1, int(r * ppm)); };

  cv::Mat img(h, w, CV_8UC3, cv::Scalar(235, 235, 235));  // unexplored: light grey
  graph.forEachNode([&](const NavNode& v) {  // explored discs: white
    cv::circle(img, px(v.position), radius(v.explored_radius), cv::Scalar(255, 255, 255), -1,
               cv::LINE_AA);
  });
  for (const TerrainPatch& p : scene.patches)
    cv::circle(img, px(p.center), radius(p.radius), cv::Scalar(200, 150, 90), -1, cv::LINE_AA);
  for (const Circle& c : scene.circles)
    cv::circle(img, px(c.center), radius(c.radius), cv::Scalar(60, 90, 60), -1, cv::LINE_AA);
  for (const Wall& wl : scene.walls)
    cv::line(img, px(wl.a), px(wl.b), cv::Scalar(50, 50, 50), radius(wl.thickness), cv::LINE_AA);
  graph.forEachNode([&](const NavNode& v) {  // edges: red
    for (const NavEdge& e : v.edges) {
      if (e.to < v.id) continue;
      cv::line(img, px(v.position), px(graph.node(e.to)->position), cv::Scalar(40, 40, 220), 1,
               cv::LINE_AA);
    }
  });
  for (size_t i = 1; i < trajectory.size(); ++i)
    cv::line(img, px(trajectory[i - 1]), px(trajectory[i]), cv::Scalar(0, 140, 255), 2,
             cv::LINE_AA);
  graph.forEachNode([&](const NavNode& v) {
    for (const auto& pf : v.frontier_points)
      cv::circle(img, px(pf.cast<double>()), 1, cv::Scalar(255, 200, 80), -1);
  });
  graph.forEachNode([&](const NavNode& v) {  // nodes: frontier blue, free green
    const cv::Scalar colour =
        v.isFrontier() ? cv::Scalar(220, 60, 20) : cv::Scalar(40, 170, 40);
    cv::circle(img, px(v.position), std::max(2, int(0.25 * ppm)), colour, -1, cv::LINE_AA);
  });
  return img;
}

}  // namespace wildos
