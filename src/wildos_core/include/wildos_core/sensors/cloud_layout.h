// Whether a PointCloud2's data holds every point it declares, checked before anything
// reads it: a truncated or mis-stepped cloud would otherwise be read out of bounds.
// A template over the message so that the core stays free of ROS: any type with the
// members of sensor_msgs::PointCloud2 and PointField will do.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace wildos {

constexpr uint8_t kCloudFloat32 = 7;  // sensor_msgs::PointField::FLOAT32

// The cloud's field of that name, or nullptr.
template <class Cloud>
auto cloudField(const Cloud& cloud, const std::string& name) -> decltype(&cloud.fields.front()) {
  for (const auto& f : cloud.fields)
    if (f.name == name) return &f;
  return nullptr;
}

// "" when every point can be read: each of `float_fields` is present as FLOAT32 and ends
// within point_step, the cloud is little-endian (as the robots this runs on),
// point_step * width <= row_step and row_step * height <= data.size(). Otherwise why not.
template <class Cloud>
std::string cloudLayoutProblem(const Cloud& cloud, const std::vector<std::string>& float_fields) {
  for (const std::string& name : float_fields) {
    const auto* f = cloudField(cloud, name);
    if (!f || f->datatype != kCloudFloat32 || f->count < 1 ||
        static_cast<uint64_t>(f->offset) + sizeof(float) > cloud.point_step) {
      std::string names;
      for (size_t i = 0; i < float_fields.size(); ++i)
        names += (i == 0 ? "" : i + 1 == float_fields.size() ? " and " : ", ") + float_fields[i];
      return "the cloud has no FLOAT32 " + names + " fields within its point step (" + name + ")";
    }
  }
  if (cloud.is_bigendian) return "the cloud is big-endian";
  // 64-bit products: 32-bit sizes from a message must not wrap round to a small number.
  if (static_cast<uint64_t>(cloud.point_step) * cloud.width > cloud.row_step ||
      cloud.data.size() < static_cast<uint64_t>(cloud.row_step) * cloud.height)
    return "the cloud's steps or data size are too small for its size (" + std::to_string(cloud.width) + " x " +
           std::to_string(cloud.height) + " points, point_step " + std::to_string(cloud.point_step) +
           ", row_step " + std::to_string(cloud.row_step) + ", " + std::to_string(cloud.data.size()) + " bytes)";
  return "";
}

}  // namespace wildos
