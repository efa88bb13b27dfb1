// Lidar: returns at the distances the geometry gives, in the sensor frame, within
// the range limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "wildos_sim/sensors/lidar.h"

namespace wildos_sim {
namespace {

World field() {
  World w;
  w.min = Vec2(-80, -80);
  w.max = Vec2(80, 80);
  return w;
}

Obstacle wallAlongY(double x_face, double height) {
  Obstacle o;
  o.kind = ObstacleKind::kWall;
  o.shape = Obstacle::Shape::kBox;
  o.center = Vec2(x_face + 0.5, 0);
  o.half_size = Vec2(0.5, 60);
  o.height = height;
  return o;
}

struct Rig {
  Rig(World w, LidarConfig c)
      : world(std::move(w)), raster(world), index(world), lidar(world, raster, index, c) {}
  World world;
  WorldRaster raster;
  ObstacleIndex index;
  Lidar lidar;
};

LidarConfig oddRings() {
  LidarConfig c;
  c.rings = 65;  // ring 32 is level
  c.columns = 360;
  return c;
}

TEST(Lidar, BeamLayout) {
  World w = field();
  const Rig rig(w, oddRings());
  EXPECT_NEAR(rig.lidar.beam(0, 0).z(), -std::sin(M_PI / 4), 1e-12);
  EXPECT_NEAR(rig.lidar.beam(64, 0).z(), std::sin(M_PI / 4), 1e-12);
  EXPECT_NEAR((rig.lidar.beam(32, 0) - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((rig.lidar.beam(32, 90) - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-12);  // CCW
  EXPECT_NEAR(rig.lidar.sensorInBase().translation().z(), 0.6, 1e-12);
}

TEST(Lidar, WallAtKnownDistance) {
  World w = field();
  w.obstacles.push_back(wallAlongY(8.0, 5.0));
  const Rig rig(w, oddRings());
  std::vector<LidarPoint> pts;
  rig.lidar.scan(wildos::Pose2D{}, pts);
  ASSERT_FALSE(pts.empty());
  int level_hits = 0;
  for (const LidarPoint& p : pts) {
    if (p.obstacle == 0) {
      // Every wall return lies on the plane x = 8 of the sensor frame.
      EXPECT_NEAR(p.x, 8.0, 1e-4);
      EXPECT_EQ(p.label, obstacleLabel(ObstacleKind::kWall));
      EXPECT_NEAR(std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z), p.range, 1e-4);
      if (p.ring == 32) {
        const double azimuth = 2 * M_PI * p.column / 360.0;
        EXPECT_NEAR(p.range, 8.0 / std::cos(azimuth), 1e-4);
        EXPECT_NEAR(p.z, 0.0, 1e-5);
        ++level_hits;
      }
    } else {
      // Ground returns lie 0.6 m below the sensor.
      EXPECT_EQ(p.obstacle, -1);
      EXPECT_NEAR(p.z, -0.6, 1e-4);
      EXPECT_EQ(p.label, static_cast<uint8_t>(GroundClass::kGrass));
      EXPECT_LT(p.x, 8.0);  // the wall hides the ground behind it
    }
  }
  // The level ring sees the wall over about +-80 deg (it is 120 m long at 8 m).
  EXPECT_GT(level_hits, 150);
  // Straight ahead exactly.
  const auto ahead = std::find_if(pts.begin(), pts.end(), [](const LidarPoint& p) {
    return p.ring == 32 && p.column == 0;
  });
  ASSERT_NE(ahead, pts.end());
  EXPECT_NEAR(ahead->range, 8.0, 1e-5);
}

TEST(Lidar, GroundAtTheDepressionAngle) {
  const Rig rig(field(), oddRings());
  std::vector<LidarPoint> pts;
  rig.lidar.scan(wildos::Pose2D{}, pts);
  // Ring 0 looks 45 deg down: the ground at 0.6 / sin(45 deg).
  for (const LidarPoint& p : pts) {
    if (p.ring == 0) {
      EXPECT_NEAR(p.range, 0.6 / std::sin(M_PI / 4), 1e-5);
    }
  }
  // Upper beams see nothing on an empty field; beams below the level see ground
  // only out to 50 m.
  for (const LidarPoint& p : pts) {
    EXPECT_LT(p.ring, 32);
    EXPECT_LE(p.range, 50.0f);
  }
}

TEST(Lidar, GroundBeyondTheExtentIsLabelledOutside) {
  World w;
  w.min = Vec2(-10, -10);
  w.max = Vec2(10, 10);
  const Rig rig(w, oddRings());
  std::vector<LidarPoint> pts;
  rig.lidar.scan(wildos::Pose2D{}, pts);
  int inside = 0, outside = 0;
  for (const LidarPoint& p : pts) {
    const bool beyond = std::abs(p.x) > 10.05 || std::abs(p.y) > 10.05;
    const bool within = std::abs(p.x) < 9.95 && std::abs(p.y) < 9.95;
    if (beyond) {
      EXPECT_EQ(p.label, kLabelOutside);
      ++outside;
    } else if (within) {
      EXPECT_EQ(p.label, static_cast<uint8_t>(GroundClass::kGrass));
      ++inside;
    }
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(outside, 300);
}

TEST(Lidar, RangeLimits) {
  World w = field();
  w.obstacles.push_back(wallAlongY(60.0, 5.0));  // beyond max_range
  LidarConfig c = oddRings();
  c.min_range = 1.0;
  c.max_range = 40.0;
  Rig rig(w, c);
  std::vector<LidarPoint> pts;
  rig.lidar.scan(wildos::Pose2D{}, pts);
  ASSERT_FALSE(pts.empty());
  for (const LidarPoint& p : pts) {
    EXPECT_EQ(p.obstacle, -1);
    EXPECT_GE(p.range, 1.0f);
    EXPECT_LE(p.range, 40.0f);
  }
  // Ring 0 meets the ground at 0.85 m: inside the blind zone, no return.
  for (const LidarPoint& p : pts) EXPECT_NE(p.ring, 0);
  // The same wall within range is seen.
  World near = field();
  near.obstacles.push_back(wallAlongY(30.0, 5.0));
  Rig rig_near(near, c);
  rig_near.lidar.scan(wildos::Pose2D{}, pts);
  EXPECT_TRUE(std::any_of(pts.begin(), pts.end(),
                          [](const LidarPoint& p) { return p.obstacle == 0; }));
}

TEST(Lidar, PointsFollowTheRobotPose) {
  World w = field();
  // A wall running along x with its face at y = 12.
  Obstacle wall = wallAlongY(0, 5.0);
  wall.half_size = Vec2(60, 0.5);
  wall.center = Vec2(3, 12.5);
  w.obstacles.push_back(wall);
  const Rig rig(w, oddRings());
  wildos::Pose2D robot;
  robot.x = 3;
  robot.y = 2;
  robot.yaw = M_PI / 2;  // facing the wall, 10 m ahead
  std::vector<LidarPoint> pts;
  rig.lidar.scan(robot, pts);
  const auto ahead = std::find_if(pts.begin(), pts.end(), [](const LidarPoint& p) {
    return p.ring == 32 && p.column == 0;
  });
  ASSERT_NE(ahead, pts.end());
  EXPECT_EQ(ahead->obstacle, 0);
  EXPECT_NEAR(ahead->x, 10.0, 1e-4);
  EXPECT_NEAR(ahead->y, 0.0, 1e-4);
  for (const LidarPoint& p : pts) {
    if (p.obstacle == 0) {
      EXPECT_NEAR(p.x, 10.0, 1e-4);
    }
  }
}

}  // namespace
}  // namespace wildos_sim
