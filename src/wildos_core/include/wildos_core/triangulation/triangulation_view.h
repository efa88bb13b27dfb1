// One camera view of the object for the triangulation: its validation, the ray
// through its mask centroid, and Algorithm 6 (ProjectParticles) for that view.
#pragma once

#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wildos {

// Pixel coordinates (u right, v down) in the frame K maps to: the centre of the
// pixel in column u, row v is (u, v), as in ROS CameraInfo / OpenCV.
using MaskPixels = std::vector<Eigen::Vector2f>;

struct CentroidRay {
  Eigen::Vector3d origin;     // camera centre in the world
  Eigen::Vector3d direction;  // unit, through the mask centroid
};

// Throws std::invalid_argument (with the reason) on non-finite K or pose, fx or
// fy <= 0, a non-zero skew row (K must be [fx s cx; 0 fy cy; 0 0 1]), a pose
// whose rotation is not orthonormal, or a non-finite mask pixel.
void validateView(const Eigen::Matrix3d& K, const Eigen::Isometry3d& T_world_optical,
                  const MaskPixels& mask);

// The ray from the camera centre through the mean of the mask pixels. The mask
// must not be empty.
CentroidRay centroidRay(const Eigen::Matrix3d& K, const Eigen::Isometry3d& T_world_optical,
                        const MaskPixels& mask);

// Algorithm 6 for one view: N_p mask pixels drawn with replacement, depth
// d ~ U[d_min, d_max] along z of the optical frame (p_cam = d K^-1 [u v 1]^T),
// appended to out in the world frame. The draws map the raw 32-bit outputs of
// the generator, so a seed gives the same particles with every standard library.
void projectParticles(const Eigen::Matrix3d& K, const Eigen::Isometry3d& T_world_optical,
                      const MaskPixels& mask, size_t N_p, double d_min, double d_max,
                      std::mt19937& rng, std::vector<Eigen::Vector3d>& out);

// Shortest distance from p to the half-line (origin, unit direction): points
// behind the camera are at their distance to the camera centre.
inline double distanceToRay(const Eigen::Vector3d& p, const CentroidRay& ray) {
  const Eigen::Vector3d v = p - ray.origin;
  if (v.dot(ray.direction) <= 0.0) return v.norm();
  return v.cross(ray.direction).norm();  // cross product: no cancellation at long range
}

// The term particle k gets from view i in Algorithm 7.
inline double rayWeight(const Eigen::Vector3d& p, const CentroidRay& ray, double epsilon) {
  return 1.0 / (distanceToRay(p, ray) + epsilon);
}

}  // namespace wildos
