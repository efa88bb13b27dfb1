#include <gtest/gtest.h>

#include "wildos_explorfm/image_conversion.h"

using namespace wildos_explorfm;

namespace {
sensor_msgs::Image image(const std::string& enc, int channels, std::vector<uint8_t> pixel, uint32_t w = 4,
                         uint32_t h = 2) {
  sensor_msgs::Image img;
  img.encoding = enc;
  img.width = w;
  img.height = h;
  img.step = w * channels + 2;  // padded rows must be honoured
  img.data.assign(static_cast<size_t>(img.step) * h, 0);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) img.data[y * img.step + x * channels + c] = pixel[c];
  return img;
}
}  // namespace

TEST(ImageConversion, GivesRgbForTheCommonEncodings) {
  cv::Mat rgb;
  std::string error;
  ASSERT_TRUE(toRgb(image("rgb8", 3, {10, 20, 30}), rgb, error));
  EXPECT_EQ(rgb.at<cv::Vec3b>(1, 3), cv::Vec3b(10, 20, 30));
  ASSERT_TRUE(toRgb(image("bgr8", 3, {10, 20, 30}), rgb, error));
  EXPECT_EQ(rgb.at<cv::Vec3b>(1, 3), cv::Vec3b(30, 20, 10));
  ASSERT_TRUE(toRgb(image("mono8", 1, {7}), rgb, error));
  EXPECT_EQ(rgb.at<cv::Vec3b>(0, 0), cv::Vec3b(7, 7, 7));
  ASSERT_TRUE(toRgb(image("bgra8", 4, {1, 2, 3, 4}), rgb, error));
  EXPECT_EQ(rgb.at<cv::Vec3b>(0, 0), cv::Vec3b(3, 2, 1));
  EXPECT_EQ(rgb.size(), cv::Size(4, 2));
  EXPECT_EQ(rgb.type(), CV_8UC3);
}

TEST(ImageConversion, RejectsOtherEncodingsAndBrokenBuffersWithAReason) {
  cv::Mat rgb;
  std::string error;
  EXPECT_FALSE(toRgb(image("16UC1", 2, {0, 1}), rgb, error));
  EXPECT_NE(error.find("'16UC1' is not supported"), std::string::npos) << error;
  sensor_msgs::Image short_buffer = image("rgb8", 3, {1, 2, 3});
  short_buffer.data.resize(5);
  EXPECT_FALSE(toRgb(short_buffer, rgb, error));
  EXPECT_NE(error.find("inconsistent"), std::string::npos) << error;
}

TEST(ImageConversion, WritesMapsAsImageMessages) {
  std_msgs::Header h;
  h.frame_id = "cam";
  const sensor_msgs::Image t = toImageMsg(h, cv::Mat(3, 5, CV_32FC1, cv::Scalar(0.5)));
  EXPECT_EQ(t.encoding, "32FC1");
  EXPECT_EQ(t.step, 20u);
  EXPECT_EQ(t.data.size(), 60u);
  EXPECT_EQ(toImageMsg(h, cv::Mat(3, 5, CV_8UC1)).encoding, "mono8");
  EXPECT_EQ(toImageMsg(h, cv::Mat(3, 5, CV_8UC1)).header.frame_id, "cam");
}
