// Lidar: the robot's spinning LiDAR (the paper's Ouster OS0-128: 90 deg vertical field
// of view, 1024 columns, 0.5-50 m), ray-cast through the ObstacleIndex.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "wildos_core/grid/local_map.h"
#include "wildos_sim/sensors/obstacle_index.h"
#include "wildos_sim/world/world.h"
#include "wildos_sim/world/world_raster.h"

namespace wildos_sim {

struct LidarConfig {
  int rings = 64;  // beams; an OS0-128 has 128 (fewer keep the simulator fast)
  int columns = 1024;
  double vertical_fov = 1.5707963267948966;  // 90 deg, centred on the horizontal [rad]
  double min_range = 0.5;                    // [m]
  double max_range = 50.0;                   // [m]
  // The sensor frame (x forward, y left, z up) in base_link; base_link is on the ground.
  Eigen::Vector3d mount_position = Eigen::Vector3d(0.0, 0.0, 0.6);
  double mount_yaw = 0.0;  // [rad]
};

struct LidarPoint {
  float x, y, z;  // sensor frame [m]
  float range;    // [m]
  int32_t obstacle;  // index into World::obstacles, -1 for the ground
  uint16_t ring;     // 0 = lowest beam
  uint16_t column;   // 0 = looking along the sensor x axis, counter-clockwise
  uint8_t label;     // ground class or obstacleLabel(kind), as the camera labels
};

class Lidar {
 public:
  // Keeps references: world, raster and index must outlive the sensor.
  Lidar(const World& world, const WorldRaster& raster, const ObstacleIndex& index,
        const LidarConfig& config = LidarConfig());

  // One full turn for a robot at `robot`: the returns within [min_range, max_range]
  // (beams that hit nothing nearer give no point), ring-major order.
  void scan(const wildos::Pose2D& robot, std::vector<LidarPoint>& points) const;

  // Beam direction (unit, sensor frame) of a ring and column.
  Eigen::Vector3d beam(int ring, int column) const;
  Eigen::Isometry3d sensorInBase() const;
  Eigen::Isometry3d sensorInWorld(const wildos::Pose2D& robot) const;
  const LidarConfig& config() const { return config_; }

 private:
  const World& world_;
  const WorldRaster& raster_;
  const ObstacleIndex& index_;
  LidarConfig config_;
  std::vector<double> ring_cos_, ring_sin_;      // per beam elevation
  std::vector<double> column_cos_, column_sin_;  // per column azimuth
};

}  // namespace wildos_sim
