#include "malformed_messages.h"

#include <cstring>
#include <limits>

namespace wildos_sim {

sensor_msgs::Image malformedImage(const sensor_msgs::Image& good, Corruption how) {
  sensor_msgs::Image bad = good;
  switch (how) {
    case Corruption::kTruncatedData:
      bad.data.resize(bad.data.size() / 2);
      break;
    case Corruption::kWrongStep:
      bad.step = bad.step / 2;  // shorter than a row of pixels
      break;
    case Corruption::kWrongEncoding:
      bad.encoding = bad.encoding == "16UC3" ? "32FC4" : "16UC3";  // a real encoding, not these bytes'
      break;
    case Corruption::kNanValues:
      if (bad.encoding == "32FC1") {
        const float nan = std::numeric_limits<float>::quiet_NaN();
        for (size_t i = 0; i + sizeof(float) <= bad.data.size(); i += sizeof(float))
          std::memcpy(&bad.data[i], &nan, sizeof(float));
      } else {
        bad.width = 0;
        bad.height = 0;
      }
      break;
    case Corruption::kMismatchedSize:
      bad.width *= 2;
      bad.height += 7;  // step and data stay those of the smaller image
      break;
  }
  return bad;
}

sensor_msgs::PointCloud2 malformedCloud(const sensor_msgs::PointCloud2& good, Corruption how) {
  sensor_msgs::PointCloud2 bad = good;
  switch (how) {
    case Corruption::kTruncatedData:
      bad.data.resize(bad.data.size() / 2);
      break;
    case Corruption::kWrongStep:
      bad.point_step = bad.point_step / 2;  // the fields' offsets run past the point
      break;
    case Corruption::kWrongEncoding:
      for (sensor_msgs::PointField& f : bad.fields)
        if (f.name == "x") f.datatype = sensor_msgs::PointField::FLOAT64;
      break;
    case Corruption::kNanValues: {
      const float nan = std::numeric_limits<float>::quiet_NaN();
      for (const sensor_msgs::PointField& f : bad.fields) {
        if (f.name != "x" && f.name != "y" && f.name != "z") continue;
        for (size_t p = 0; p + bad.point_step <= bad.data.size(); p += bad.point_step)
          std::memcpy(&bad.data[p + f.offset], &nan, sizeof(float));
      }
      bad.is_dense = true;  // the lie a faulty driver tells
      break;
    }
    case Corruption::kMismatchedSize:
      bad.width = bad.width * 2 + 3;  // data and row_step stay those of the smaller cloud
      break;
  }
  return bad;
}

}  // namespace wildos_sim
