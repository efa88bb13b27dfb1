#include "wildos_sim/sensors/lidar.h"

#include <cmath>

namespace wildos_sim {

Lidar::Lidar(const World& world, const WorldRaster& raster, const ObstacleIndex& index,
             const LidarConfig& config)
    : world_(world), raster_(raster), index_(index), config_(config) {
  // Beams spread uniformly over the vertical field of view, the OS0's layout.
  for (int r = 0; r < config_.rings; ++r) {
    const double fov = config_.vertical_fov;
    const double e = config_.rings > 1 ? -0.5 * fov + fov * r / (config_.rings - 1) : 0.0;
    ring_cos_.push_back(std::cos(e));
    ring_sin_.push_back(std::sin(e));
  }
  for (int c = 0; c < config_.columns; ++c) {
    const double a = 6.283185307179586 * c / config_.columns;  // 2 pi c / columns
    column_cos_.push_back(std::cos(a));
    column_sin_.push_back(std::sin(a));
  }
}

Eigen::Vector3d Lidar::beam(int ring, int column) const {
  return Eigen::Vector3d(ring_cos_.at(ring) * column_cos_.at(column),
                         ring_cos_.at(ring) * column_sin_.at(column), ring_sin_.at(ring));
}

Eigen::Isometry3d Lidar::sensorInBase() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = config_.mount_position;
  t.linear() = Eigen::AngleAxisd(config_.mount_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

Eigen::Isometry3d Lidar::sensorInWorld(const wildos::Pose2D& robot) const {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(robot.x, robot.y, 0.0);
  base.linear() = Eigen::AngleAxisd(robot.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return base * sensorInBase();
}

void Lidar::scan(const wildos::Pose2D& robot, std::vector<LidarPoint>& points) const {
  points.clear();
  const Eigen::Isometry3d pose = sensorInWorld(robot);
  const Eigen::Matrix3d rot = pose.linear();
  const Eigen::Vector3d origin = pose.translation();
  for (int r = 0; r < config_.rings; ++r) {
    for (int c = 0; c < config_.columns; ++c) {
      const Eigen::Vector3d local = beam(r, c);
      const RayHit hit = index_.cast(origin, rot * local, config_.max_range, true);
      if (!hit.hit() || hit.distance < config_.min_range) continue;
      LidarPoint p;
      const Eigen::Vector3d q = hit.distance * local;
      p.x = static_cast<float>(q.x());
      p.y = static_cast<float>(q.y());
      p.z = static_cast<float>(q.z());
      p.range = static_cast<float>(hit.distance);
      p.obstacle = hit.obstacle;
      p.ring = static_cast<uint16_t>(r);
      p.column = static_cast<uint16_t>(c);
      if (hit.surface == RayHit::Surface::kObstacle) {
        p.label = obstacleLabel(world_.obstacles[hit.obstacle].kind);
      } else {
        int ix, iy;
        p.label = raster_.cellOf(hit.point.head<2>(), ix, iy) ? static_cast<uint8_t>(raster_.ground(ix, iy))
                                                              : kLabelOutside;
      }
      points.push_back(p);
    }
  }
}

}  // namespace wildos_sim
