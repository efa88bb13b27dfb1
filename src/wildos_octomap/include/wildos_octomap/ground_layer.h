// GroundLayer: which part of the 3D map the robot drives in (see README.md,
// "Frontier definition"). The simulated worlds and most field sites are treated
// as locally flat at the robot's base height z_g:
//  - the *traversal slice* is the one voxel layer at z_g + layer_height; a 2D
//    cell is free when its slice voxel is known free;
//  - the *obstacle band* [z_g + obstacle_min, z_g + obstacle_max] covers what the
//    robot would hit; a 2D cell is occupied when any voxel in it is occupied.
// The slice sits between the ground returns (z ~ z_g) and the sensor (0.6 m), so
// every beam that comes down to the ground sweeps it free on its way.
#pragma once

namespace wildos_octomap {

struct GroundLayer {
  double ground_z = 0.0;      // z_g [m] in the fixed frame (the robot's base height)
  double layer_height = 0.35;  // [m] above z_g: the traversal slice
  double obstacle_min = 0.15;  // [m] above z_g: lower edge of the obstacle band (over ground returns)
  double obstacle_max = 1.0;   // [m] above z_g: the robot's height

  double sliceZ() const { return ground_z + layer_height; }
  double bandMinZ() const { return ground_z + obstacle_min; }
  double bandMaxZ() const { return ground_z + obstacle_max; }
};

}  // namespace wildos_octomap
