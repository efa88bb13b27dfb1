// Overlays for rviz in the paper's convention: T_vis in inverse jet, F_vis in jet (where
// above tau_front), S_vis in cyan, over the camera image.
#pragma once

#include <opencv2/core.hpp>

namespace wildos_explorfm {

// rgb: CV_8UC3; t, f: CV_32FC1 in [0, 1]; mask: CV_8UC1 or empty. Returns CV_8UC3 RGB.
cv::Mat visionOverlay(const cv::Mat& rgb, const cv::Mat& t, const cv::Mat& f, const cv::Mat& mask,
                      float tau_front);

}  // namespace wildos_explorfm
