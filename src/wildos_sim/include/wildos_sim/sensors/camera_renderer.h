// CameraRenderer: ray-cast RGB frames for ExploRFM (paper Sec. IV-C) with their ground
// truth: depth, label, instance, traversability T^vis, object mask S^vis, frontier F^vis.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "wildos_sim/sensors/camera_rig.h"
#include "wildos_sim/sensors/obstacle_index.h"
#include "wildos_sim/world/world.h"
#include "wildos_sim/world/world_raster.h"

namespace wildos_sim {

struct RenderSettings {
  // Rays that reach nothing nearer are sky; far enough that the ground runs to the horizon.
  double max_range = 1000.0;  // [m]
  // Haze: a surface at distance d keeps exp(-d / fog_distance) of its colour.
  double fog_distance = 220.0;  // [m]
  // Towards the sun: high in the south-east.
  Eigen::Vector3d sun_direction = Eigen::Vector3d(0.45, -0.35, 0.82).normalized();
  bool shadows = true;
  double shadow_range = 80.0;  // [m] beyond it the haze hides shadows, so none are cast
  // Visual frontier ground truth (see CameraRenderer): ground at least this
  // traversable counts as traversable ...
  float traversable_threshold = 0.5f;
  // ... and a depth step larger than the robot could fit through is a discontinuity.
  double frontier_depth_jump = 0.5;  // [m]: the robot's size
  int frontier_reach = 2;            // [px]: width of the frontier band at a boundary
  uint32_t texture_seed = 7;
};

// One rendered camera image and its ground truth, row-major (u fastest).
struct CameraFrame {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;             // 3 bytes per pixel, sRGB
  std::vector<float> depth;             // optical z [m]; +inf for sky
  std::vector<uint8_t> label;           // ground class, obstacleLabel(kind) or kLabelSky
  std::vector<int32_t> instance;        // obstacle index, -1 for ground and sky
  std::vector<float> traversability;    // WorldRaster::traversability of the ground hit; 0 else
  std::vector<uint8_t> object_mask;     // 1 where the target object is seen
  std::vector<uint8_t> frontier;        // 1 on visual frontier pixels

  size_t index(int u, int v) const { return static_cast<size_t>(v) * width + u; }
  void resize(int w, int h);  // keeps the buffers' capacity across frames
};

class CameraRenderer {
 public:
  // Keeps references: world, raster and index must outlive the renderer.
  CameraRenderer(const World& world, const WorldRaster& raster, const ObstacleIndex& index,
                 const RenderSettings& settings = RenderSettings());

  // Renders `camera` placed at world_from_optical (ROS optical frame). The object
  // mask marks the World::objects entry named target_object (none when empty or
  // unknown).
  void render(const PinholeCamera& camera, const Eigen::Isometry3d& world_from_optical,
              CameraFrame& frame, const std::string& target_object = "") const;
  // All cameras of the rig for a robot at `robot`; frames[i] belongs to rig.mount(i).
  void renderRig(const CameraRig& rig, const wildos::Pose2D& robot,
                 std::vector<CameraFrame>& frames, const std::string& target_object = "") const;

  // The visual frontier ground truth of a rendered frame, from its depth, label
  // and traversability (render() calls it). Following the paper (Sec. IV-C), a
  // visual frontier lies on the boundary of the traversable region where depth
  // jumps by more than the robot's size. A traversable ground pixel is marked when,
  // within frontier_reach pixels above, left, right or below it, the first pixel
  // that is not traversable ground is sky (the region runs on out of sight) or an
  // obstacle nearer than it by more than frontier_depth_jump (an occluder hides
  // where the region goes on: the sides of a gap, the ground behind a rock). Where
  // traversable ground meets an obstacle standing on it, or water or bush, the
  // region simply ends: no frontier. Flat ground never occludes, so ground
  // neighbours are not discontinuities however coarsely far rows sample it.
  void markFrontier(CameraFrame& frame) const;

  const RenderSettings& settings() const { return settings_; }

 private:
  const World& world_;
  const WorldRaster& raster_;
  const ObstacleIndex& index_;
  RenderSettings settings_;
};

}  // namespace wildos_sim
