#include <gtest/gtest.h>

#include "wildos_explorfm/similarity.h"

using namespace wildos_explorfm;

namespace {
// 1 x 2 patches: the left one along x, the right one along y.
FeatureMap twoPatches() {
  FeatureMap f;
  f.height = 1;
  f.width = 2;
  f.dim = 2;
  f.data = {1, 0, 0, 1};
  return f;
}
}  // namespace

TEST(Similarity, IsTheCosineToTheQuery) {
  const cv::Mat cos = cosineMap(twoPatches(), {2, 0});  // the query need not be unit length
  EXPECT_FLOAT_EQ(cos.at<float>(0, 0), 1.f);
  EXPECT_FLOAT_EQ(cos.at<float>(0, 1), 0.f);
}

TEST(Similarity, MasksPatchesAboveTauSimUpsampledNearest) {
  const cv::Mat mask = similarityMask(twoPatches(), {1, 0}, 0.09f, cv::Size(32, 16));
  ASSERT_EQ(mask.size(), cv::Size(32, 16));
  ASSERT_EQ(mask.type(), CV_8UC1);
  EXPECT_EQ(mask.at<uint8_t>(8, 15), 255);
  EXPECT_EQ(mask.at<uint8_t>(8, 16), 0);
  EXPECT_EQ(cv::countNonZero(mask), 16 * 16);
}

TEST(Similarity, RefusesAQueryOfAnotherDimension) {
  EXPECT_THROW(cosineMap(twoPatches(), {1, 0, 0}), std::invalid_argument);
}
