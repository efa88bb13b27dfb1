// LocalMapSensor: the robot-centric map T^geo_t of LiDAR elevation mapping (paper
// Sec. III, V-A: r_max 10 m, 0.1 m), ray-cast from sensor height over the WorldRaster.
#pragma once

#include <vector>

#include "wildos_core/grid/local_map.h"
#include "wildos_sim/world/world.h"
#include "wildos_sim/world/world_raster.h"

namespace wildos_sim {

struct LocalMapSensorConfig {
  double r_max = 10.0;        // sensing radius [m]
  double resolution = 0.1;    // [m]
  int size = 200;             // cells per side (2 r_max / resolution)
  double sensor_height = 0.6;  // the LiDAR above the ground [m]
  float obstacle_threshold = 0.5f;  // LocalMap: known cells below it are obstacles
  // Neighbouring rays are at most this many cells apart at r_max, so that every
  // cell within r_max is crossed by at least one ray (a cell is at least one cell
  // wide seen from any direction).
  double ray_spacing = 0.5;
};

class LocalMapSensor {
 public:
  // Keeps a reference: the raster must outlive the sensor.
  explicit LocalMapSensor(const WorldRaster& raster,
                          const LocalMapSensorConfig& config = LocalMapSensorConfig());

  // The map around a sensor at ground position `position`. Its origin is snapped to
  // whole cells of the world frame (floor(p / res - size / 2) * res), as elevation
  // mapping moves its map. A raster cell of obstacle height H seen from height h
  // over the ground distances [r_in, r_out] of a ray hides the ray's farther ground
  // where the line of sight from the sensor passes below H inside the cell. A
  // cell is known when some ray sees it: its ground, or the face of its obstacle
  // (so the first obstacle cell is known, the ones behind it are not, and an
  // obstacle lower than the sensor hides only a short shadow behind it). Known
  // cells get WorldRaster::traversability (0 on obstacles, water and bush); cells
  // beyond r_max, hidden, or outside the raster are unknown.
  wildos::LocalMap sense(const Vec2& position) const;

  size_t rayCount() const { return ray_cos_.size(); }
  const LocalMapSensorConfig& config() const { return config_; }

 private:
  const WorldRaster& raster_;
  LocalMapSensorConfig config_;
  std::vector<double> ray_cos_, ray_sin_;
};

}  // namespace wildos_sim
