#include "wildos_scoring/score_visualisation.h"

#include <algorithm>
#include <cmath>

#include <geometry_msgs/Point.h>
#include <opencv2/imgproc.hpp>

namespace wildos_scoring {

std_msgs::ColorRGBA jet(float value) {
  const float v = std::clamp(std::isfinite(value) ? value : 0.0f, 0.0f, 1.0f);
  std_msgs::ColorRGBA c;
  c.r = std::clamp(1.5f - std::abs(4.0f * v - 3.0f), 0.0f, 1.0f);
  c.g = std::clamp(1.5f - std::abs(4.0f * v - 2.0f), 0.0f, 1.0f);
  c.b = std::clamp(1.5f - std::abs(4.0f * v - 1.0f), 0.0f, 1.0f);
  c.a = 1.0f;
  return c;
}

visualization_msgs::Marker scoreRings(const std_msgs::Header& header, const std::vector<ScoredNode>& nodes,
                                      double inner_radius, double outer_radius) {
  visualization_msgs::Marker m;
  m.header = header;
  m.ns = "score_rings";
  m.type = visualization_msgs::Marker::TRIANGLE_LIST;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  m.color.a = 1.0;
  auto at = [](const Eigen::Vector3d& c, double r, double yaw) {
    geometry_msgs::Point p;
    p.x = c.x() + r * std::cos(yaw);
    p.y = c.y() + r * std::sin(yaw);
    p.z = c.z() + 0.05;
    return p;
  };
  for (const ScoredNode& n : nodes) {
    const int bins = static_cast<int>(n.scores.size());
    for (int k = 0; k < bins; ++k) {
      // Bin k spans yaw k * w +- w / 2.
      const double w = 2.0 * M_PI / bins, a0 = (k - 0.5) * w, a1 = (k + 0.5) * w;
      const geometry_msgs::Point i0 = at(n.position, inner_radius, a0), i1 = at(n.position, inner_radius, a1),
                                 o0 = at(n.position, outer_radius, a0), o1 = at(n.position, outer_radius, a1);
      const std_msgs::ColorRGBA c = jet(n.scores[k]);
      for (const geometry_msgs::Point& p : {i0, o0, o1, i0, o1, i1}) {
        m.points.push_back(p);
        m.colors.push_back(c);
      }
    }
  }
  return m;
}

sensor_msgs::ImagePtr visionOverlay(const std_msgs::Header& header, const CameraMaps& maps,
                                    const std::vector<ScoredNode>& nodes, float tau_front) {
  cv::Mat t8, f8, t_rgb, f_rgb;
  // Inverse jet for traversability: safe ground blue, untraversable red.
  cv::Mat inverse = 1.0f - cv::min(cv::max(maps.traversability, 0.0f), 1.0f);
  inverse.convertTo(t8, CV_8U, 255.0);
  cv::applyColorMap(t8, t_rgb, cv::COLORMAP_JET);
  maps.frontiers.convertTo(f8, CV_8U, 255.0);
  cv::applyColorMap(f8, f_rgb, cv::COLORMAP_JET);
  f_rgb.copyTo(t_rgb, maps.frontiers > tau_front);
  cv::cvtColor(t_rgb, t_rgb, cv::COLOR_BGR2RGB);
  const int radius = std::max(3, t_rgb.cols / 80);
  for (const ScoredNode& n : nodes) {
    const auto pixel = maps.camera.project(n.position);
    if (!pixel || pixel->x() < 0 || pixel->y() < 0 || pixel->x() >= t_rgb.cols || pixel->y() >= t_rgb.rows)
      continue;
    const float best = n.scores.empty() ? 0.0f : *std::max_element(n.scores.begin(), n.scores.end());
    const std_msgs::ColorRGBA c = jet(best);
    const cv::Point centre(static_cast<int>(pixel->x()), static_cast<int>(pixel->y()));
    cv::circle(t_rgb, centre, radius, cv::Scalar(255 * c.r, 255 * c.g, 255 * c.b), cv::FILLED);
    cv::circle(t_rgb, centre, radius, cv::Scalar(255, 255, 255), 1);
  }
  sensor_msgs::ImagePtr img(new sensor_msgs::Image);
  img->header = header;
  img->width = t_rgb.cols;
  img->height = t_rgb.rows;
  img->encoding = "rgb8";
  img->step = 3 * t_rgb.cols;
  img->data.assign(t_rgb.datastart, t_rgb.dataend);
  return img;
}

}  // namespace wildos_scoring
