// Simulator benchmark: the three cameras at 540 x 960 and 270 x 480, one LiDAR
// turn, one local map and the collision guard's check of one command, on a
// representative world built here (a grass field with 300 trees, rocks,
// buildings, a fence, a wall and a pond). One core.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "wildos_sim/planning/collision_guard.h"
#include "wildos_sim/sensors/camera_renderer.h"
#include "wildos_sim/sensors/lidar.h"
#include "wildos_sim/sensors/local_map_sensor.h"

namespace wildos_sim {
namespace {

GroundRegion region(GroundClass c, GroundRegion::Shape shape, Vec2 center, Vec2 radii,
                    double yaw = 0.0) {
  GroundRegion r;
  r.ground = c;
  r.shape = shape;
  r.center = center;
  r.radii = radii;
  r.yaw = yaw;
  return r;
}

World representativeWorld() {
  World w;
  w.name = "benchmark";
  w.min = Vec2(-60, -60);
  w.max = Vec2(60, 60);
  w.default_ground = GroundClass::kGrass;
  using S = GroundRegion::Shape;
  w.ground.push_back(region(GroundClass::kWater, S::kEllipse, Vec2(22, -12), Vec2(9, 5), 0.4));
  w.ground.push_back(region(GroundClass::kAsphalt, S::kRectangle, Vec2(0, 35), Vec2(60, 3.5)));
  w.ground.push_back(region(GroundClass::kGravel, S::kRectangle, Vec2(-30, 25), Vec2(10, 6)));
  w.ground.push_back(region(GroundClass::kSand, S::kCircle, Vec2(10, -30), Vec2(7, 7)));
  w.ground.push_back(region(GroundClass::kBush, S::kEllipse, Vec2(-20, -20), Vec2(8, 3), -0.3));
  GroundRegion trail;
  trail.ground = GroundClass::kDirt;
  trail.shape = S::kTrail;
  trail.width = 2.0;
  for (int i = 0; i <= 24; ++i) trail.points.push_back(Vec2(-55 + 4.5 * i, 6 * std::sin(0.5 * i)));
  w.ground.push_back(trail);

  // Obstacles keep clear of the start, the road, the yard and the pond.
  auto clear = [](const Vec2& p) {
    return p.norm() > 6 && std::abs(p.y() - 35) > 5 &&
           !(std::abs(p.x() + 30) < 12 && std::abs(p.y() - 25) < 8) &&
           (p - Vec2(22, -12)).norm() > 10;
  };
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> pos(-58, 58), unit(0, 1);
  for (int trees = 0; trees < 300;) {
    const Vec2 p(pos(rng), pos(rng));
    if (!clear(p)) continue;
    Obstacle t;
    t.kind = ObstacleKind::kTree;
    t.shape = Obstacle::Shape::kCylinder;
    t.center = p;
    t.radius = 0.15 + 0.35 * unit(rng);
    t.height = 4 + 8 * unit(rng);
    t.colour = Eigen::Vector3f(0.4f, 0.28f, 0.17f);
    w.obstacles.push_back(t);
    ++trees;
  }
  for (int rocks = 0; rocks < 40;) {
    const Vec2 p(pos(rng), pos(rng));
    if (!clear(p)) continue;
    Obstacle r;
    r.kind = ObstacleKind::kRock;
    r.shape = Obstacle::Shape::kCylinder;
    r.center = p;
    r.radius = 0.2 + 0.6 * unit(rng);
    r.height = 0.15 + 0.6 * unit(rng);
    w.obstacles.push_back(r);
    ++rocks;
  }
  const Vec2 houses[4] = {Vec2(-30, 45), Vec2(-5, 48), Vec2(25, 46), Vec2(45, 10)};
  for (int i = 0; i < 4; ++i) {
    Obstacle b;
    b.kind = ObstacleKind::kBuilding;
    b.shape = Obstacle::Shape::kBox;
    b.center = houses[i];
    b.half_size = Vec2(6 + i % 3, 4 + i % 2);
    b.yaw = 0.15 * i;
    b.height = 6 + 1.5 * i;
    b.colour = Eigen::Vector3f(0.75f, 0.6f, 0.5f);
    w.obstacles.push_back(b);
  }
  Obstacle fence;
  fence.kind = ObstacleKind::kFence;
  fence.shape = Obstacle::Shape::kPolyline;
  fence.points = {Vec2(-45, 12), Vec2(-20, 14), Vec2(-5, 20), Vec2(20, 18)};
  fence.thickness = 0.08;
  fence.height = 1.3;
  w.obstacles.push_back(fence);
  Obstacle wall;
  wall.kind = ObstacleKind::kWall;
  wall.shape = Obstacle::Shape::kPolyline;
  wall.points = {Vec2(35, -40), Vec2(35, -20), Vec2(50, -20)};
  wall.thickness = 0.4;
  wall.height = 2.2;
  w.obstacles.push_back(wall);
  Obstacle tank;
  tank.kind = ObstacleKind::kObject;
  tank.shape = Obstacle::Shape::kCylinder;
  tank.center = Vec2(28, 2);
  tank.radius = 1.2;
  tank.height = 2.5;
  tank.object = 0;
  w.obstacles.push_back(tank);
  TargetObject object;
  object.name = "water tank";
  object.obstacle = static_cast<int>(w.obstacles.size()) - 1;
  object.position = tank.center;
  w.objects.push_back(object);
  return w;
}

struct Fixture {
  Fixture() : world(representativeWorld()), raster(world), index(world) {}
  World world;
  WorldRaster raster;
  ObstacleIndex index;
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

// A robot on the trail heading into the trees, towards the buildings.
wildos::Pose2D robotPose() {
  wildos::Pose2D p;
  p.x = 0.0;
  p.y = 0.0;
  p.yaw = 0.3;
  return p;
}

void renderRig(benchmark::State& state, int width, int height) {
  const Fixture& f = fixture();
  const CameraRenderer renderer(f.world, f.raster, f.index);
  const CameraRig rig = CameraRig().resized(width, height);
  std::vector<CameraFrame> frames;
  for (auto _ : state) {
    renderer.renderRig(rig, robotPose(), frames, "water tank");
    benchmark::DoNotOptimize(frames.data());
  }
  state.counters["pixels"] = benchmark::Counter(3.0 * width * height,
                                                benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ThreeCameras540x960(benchmark::State& state) { renderRig(state, 960, 540); }
void BM_ThreeCameras270x480(benchmark::State& state) { renderRig(state, 480, 270); }

void BM_LidarScan64x1024(benchmark::State& state) {
  const Fixture& f = fixture();
  const Lidar lidar(f.world, f.raster, f.index);
  std::vector<LidarPoint> points;
  for (auto _ : state) {
    lidar.scan(robotPose(), points);
    benchmark::DoNotOptimize(points.data());
  }
  state.counters["points"] = static_cast<double>(points.size());
}

void BM_LidarScan128x1024(benchmark::State& state) {
  const Fixture& f = fixture();
  LidarConfig config;
  config.rings = 128;
  const Lidar lidar(f.world, f.raster, f.index, config);
  std::vector<LidarPoint> points;
  for (auto _ : state) {
    lidar.scan(robotPose(), points);
    benchmark::DoNotOptimize(points.data());
  }
  state.counters["points"] = static_cast<double>(points.size());
}

void BM_LocalMap200x200(benchmark::State& state) {
  const Fixture& f = fixture();
  const LocalMapSensor sensor(f.raster);
  const wildos::Pose2D p = robotPose();
  for (auto _ : state) {
    wildos::LocalMap map = sensor.sense(Vec2(p.x, p.y));
    benchmark::DoNotOptimize(map.states().data());
  }
  state.counters["rays"] = static_cast<double>(sensor.rayCount());
}

// The collision guard's check of one command (a step, then the braking to rest)
// at full speed, against the local map around the robot; beside it, one local map.
void BM_CollisionGuardAdmit(benchmark::State& state) {
  const Fixture& f = fixture();
  const wildos::Pose2D p = robotPose();
  const wildos::LocalMap map = LocalMapSensor(f.raster).sense(Vec2(p.x, p.y));
  Unicycle robot;
  robot.reset(p);
  for (int k = 0; k < 40; ++k) robot.step(1.0, 0.0, 0.05);  // up to 1 m/s
  const CollisionGuard guard(0.05);
  for (auto _ : state) benchmark::DoNotOptimize(guard.admit(robot, {1.0, 0.3}, map));
}

BENCHMARK(BM_ThreeCameras540x960)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ThreeCameras270x480)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_LidarScan64x1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LidarScan128x1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LocalMap200x200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CollisionGuardAdmit)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace wildos_sim

BENCHMARK_MAIN();
