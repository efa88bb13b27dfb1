// Camera images of the common encodings -> the RGB8 cv::Mat that ExploRFM takes, and the
// 32FC1 / mono8 maps -> sensor_msgs/Image.
#pragma once

#include <string>

#include <opencv2/core.hpp>
#include <sensor_msgs/Image.h>

namespace wildos_explorfm {

// rgb8, bgr8, mono8, rgba8, bgra8 -> CV_8UC3 RGB (a copy). False with a one-line reason
// for any other encoding or an image whose buffer does not match its header.
bool toRgb(const sensor_msgs::Image& image, cv::Mat& rgb, std::string& error);

// CV_32FC1 -> "32FC1", CV_8UC1 -> "mono8", CV_8UC3 -> "rgb8".
sensor_msgs::Image toImageMsg(const std_msgs::Header& header, const cv::Mat& mat);

}  // namespace wildos_explorfm
