// Object similarity S_vis (paper Sec. IV-C): cos(F_lang(u, v), q_goal) > tau_sim per patch,
// upsampled (nearest) to the image size.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "wildos_explorfm/explorfm.h"

namespace wildos_explorfm {

// Cosine per patch, CV_32FC1 of h x w. The features are unit vectors already.
cv::Mat cosineMap(const FeatureMap& feats, const std::vector<float>& query);

// S_vis as mono8 (255 = object) of image_size.
cv::Mat similarityMask(const FeatureMap& feats, const std::vector<float>& query, float tau_sim,
                       const cv::Size& image_size);

}  // namespace wildos_explorfm
