#include "wildos_explorfm/image_conversion.h"

#include <cstring>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace wildos_explorfm {

bool toRgb(const sensor_msgs::Image& image, cv::Mat& rgb, std::string& error) {
  int channels = 0, code = -1;
  const std::string& enc = image.encoding;
  if (enc == "rgb8") channels = 3;
  else if (enc == "bgr8") channels = 3, code = cv::COLOR_BGR2RGB;
  else if (enc == "mono8") channels = 1, code = cv::COLOR_GRAY2RGB;
  else if (enc == "rgba8") channels = 4, code = cv::COLOR_RGBA2RGB;
  else if (enc == "bgra8") channels = 4, code = cv::COLOR_BGRA2RGB;
  else {
    error = "encoding '" + enc + "' is not supported (rgb8, bgr8, mono8, rgba8, bgra8)";
    return false;
  }
  const size_t row = static_cast<size_t>(image.width) * channels;
  if (image.width == 0 || image.height == 0 || image.step < row ||
      image.data.size() < static_cast<size_t>(image.step) * image.height) {
    error = "a " + std::to_string(image.width) + " x " + std::to_string(image.height) + " " + enc +
            " image with step " + std::to_string(image.step) + " and " + std::to_string(image.data.size()) +
            " bytes is inconsistent";
    return false;
  }
  // The message's buffer is only read: the header view is never written to.
  const cv::Mat view(static_cast<int>(image.height), static_cast<int>(image.width), CV_8UC(channels),
                     const_cast<uint8_t*>(image.data.data()), image.step);
  if (code < 0) rgb = view.clone();
  else cv::cvtColor(view, rgb, code);
  return true;
}

sensor_msgs::Image toImageMsg(const std_msgs::Header& header, const cv::Mat& mat) {
  sensor_msgs::Image msg;
  msg.header = header;
  if (mat.type() == CV_32FC1) msg.encoding = "32FC1";
  else if (mat.type() == CV_8UC1) msg.encoding = "mono8";
  else if (mat.type() == CV_8UC3) msg.encoding = "rgb8";
  else throw std::invalid_argument("toImageMsg: unsupported cv::Mat type");
  msg.width = static_cast<uint32_t>(mat.cols);
  msg.height = static_cast<uint32_t>(mat.rows);
  msg.step = static_cast<uint32_t>(mat.cols * mat.elemSize());
  msg.data.resize(static_cast<size_t>(msg.step) * msg.height);
  for (int y = 0; y < mat.rows; ++y) std::memcpy(&msg.data[y * msg.step], mat.ptr(y), msg.step);
  return msg;
}

}  // namespace wildos_explorfm
