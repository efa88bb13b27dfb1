// GroundLayer: which part of the 3D map the robot drives in (README.md,
// "Frontier definition"). The worlds are treated as locally flat at the
// robot's base height z_g, and the map is read column by column (x, y):
//  - the *free band* [z_g + free_min, z_g + free_max] lies between the ground
//    returns (z ~ z_g) and the sensor (0.6 m); a column is traversable when some
//    voxel of it is known free and nothing in the obstacle band is occupied;
//  - the *obstacle band* [z_g + obstacle_min, z_g + obstacle_max] is what the
//    robot's body would hit; one occupied voxel there makes the column occupied;
//  - a column with neither is unknown.
// A band, not one slice: a LiDAR beam crosses a thin slice only over a short
// range (the simulator's 64 rings leave gaps of metres in a single 0.1 m layer
// at 5-15 m), while a band of several voxels is swept continuously.
#pragma once

namespace wildos_octomap {

struct GroundLayer {
  double ground_z = 0.0;       // z_g [m] in the fixed frame (the robot's base height)
  double free_min = 0.15;      // [m] above z_g: over the ground returns' voxels
  double free_max = 0.55;      // [m] above z_g: under the sensor (mounted at 0.6 m)
  double obstacle_min = 0.15;  // [m] above z_g
  double obstacle_max = 1.0;   // [m] above z_g: the robot's height

  double freeMinZ() const { return ground_z + free_min; }
  double freeMaxZ() const { return ground_z + free_max; }
  double bandMinZ() const { return ground_z + obstacle_min; }
  double bandMaxZ() const { return ground_z + obstacle_max; }
  double markerZ() const { return ground_z + 0.5 * (free_min + free_max); }  // where rviz draws frontiers
};

}  // namespace wildos_octomap
