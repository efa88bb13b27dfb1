// The malformed messages of a fault burst (FaultSchedule's malformed:at=T:for=D): copies of
// the simulator's valid images and clouds broken in one of FaultSchedule's Corruption ways,
// the kinds a faulty driver or a cut bag gives.
#pragma once

#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>

#include "wildos_sim/mission/fault_schedule.h"

namespace wildos_sim {

// kNanValues: NaN pixels in a float image; an 8-bit image has no NaN, so it gets zero size.
sensor_msgs::Image malformedImage(const sensor_msgs::Image& good, Corruption how);
// kWrongEncoding: x declared FLOAT64 (8 bytes) in a point of 16; kNanValues: every x, y, z NaN.
sensor_msgs::PointCloud2 malformedCloud(const sensor_msgs::PointCloud2& good, Corruption how);

}  // namespace wildos_sim
