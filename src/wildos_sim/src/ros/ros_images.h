// Image and CameraInfo messages from the simulator's row-major buffers.
#pragma once

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include "wildos_sim/sensors/camera_rig.h"

namespace wildos_sim {

template <typename T>
sensor_msgs::ImagePtr toImage(const std_msgs::Header& header, int w, int h, const std::string& enc,
                              const std::vector<T>& data, int channels) {
  sensor_msgs::ImagePtr img(new sensor_msgs::Image);
  img->header = header;
  img->width = w;
  img->height = h;
  img->encoding = enc;
  img->step = static_cast<uint32_t>(w * channels * sizeof(T));
  img->data.resize(static_cast<size_t>(img->step) * h);
  std::memcpy(img->data.data(), data.data(), img->data.size());
  return img;
}

inline sensor_msgs::CameraInfo cameraInfo(const std_msgs::Header& header, const PinholeCamera& camera) {
  sensor_msgs::CameraInfo info;
  info.header = header;
  info.width = camera.width;
  info.height = camera.height;
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  const auto K = camera.K();
  std::copy(K.begin(), K.end(), info.K.begin());
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {K[0], 0, K[2], 0, 0, K[4], K[5], 0, 0, 0, 1, 0};
  return info;
}

}  // namespace wildos_sim
