#include "wildos_explorfm/vision_visualisation.h"

#include <opencv2/imgproc.hpp>

namespace wildos_explorfm {

cv::Mat visionOverlay(const cv::Mat& rgb, const cv::Mat& t, const cv::Mat& f, const cv::Mat& mask,
                      float tau_front) {
  cv::Mat t8, f8, t_col, f_col;
  t.convertTo(t8, CV_8U, -255.0, 255.0);  // inverse jet: blue = safe
  f.convertTo(f8, CV_8U, 255.0);
  cv::applyColorMap(t8, t_col, cv::COLORMAP_JET);  // BGR
  cv::applyColorMap(f8, f_col, cv::COLORMAP_JET);
  cv::cvtColor(t_col, t_col, cv::COLOR_BGR2RGB);
  cv::cvtColor(f_col, f_col, cv::COLOR_BGR2RGB);
  cv::Mat out;
  cv::addWeighted(rgb, 0.5, t_col, 0.5, 0.0, out);
  f_col.copyTo(out, f > tau_front);
  if (!mask.empty()) out.setTo(cv::Scalar(0, 255, 255), mask);
  return out;
}

}  // namespace wildos_explorfm
