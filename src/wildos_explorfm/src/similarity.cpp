#include "wildos_explorfm/similarity.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace wildos_explorfm {

cv::Mat cosineMap(const FeatureMap& feats, const std::vector<float>& query) {
  if (static_cast<int>(query.size()) != feats.dim)
    throw std::invalid_argument("query has " + std::to_string(query.size()) + " values, the features " +
                                std::to_string(feats.dim));
  double norm = 0.0;
  for (float v : query) norm += static_cast<double>(v) * v;
  const float inv = norm > 0.0 ? static_cast<float>(1.0 / std::sqrt(norm)) : 0.f;
  cv::Mat cos(feats.height, feats.width, CV_32FC1);
  for (int y = 0; y < feats.height; ++y)
    for (int x = 0; x < feats.width; ++x) {
      const float* f = feats.at(y, x);
      float dot = 0.f;
      for (int d = 0; d < feats.dim; ++d) dot += f[d] * query[d];
      cos.at<float>(y, x) = dot * inv;
    }
  return cos;
}

cv::Mat similarityMask(const FeatureMap& feats, const std::vector<float>& query, float tau_sim,
                       const cv::Size& image_size) {
  cv::Mat patches = cosineMap(feats, query) > tau_sim;  // 255 where above
  cv::Mat mask;
  cv::resize(patches, mask, image_size, 0, 0, cv::INTER_NEAREST);
  return mask;
}

}  // namespace wildos_explorfm
