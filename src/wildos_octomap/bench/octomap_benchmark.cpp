// The dense map beside the sparse graph on the same simulator step: a robot
// follows the true shortest path toward the goal of a procedural off-road world
// (500 m x 500 m) for kDriveSteps local maps, every LiDAR turn (64 x 1024 beams, the simulator's) goes into the
// OcTree and every local map into the navigation graph; then, at the step that
// follows, one scan insertion, one frontier extraction (incremental, and the
// brute-force reference), one frontier plan (projection + Dijkstra + choice),
// and one NavGraph::update with that step's local map are timed.
#include <memory>

#include <benchmark/benchmark.h>

#include "wildos_core/graph/nav_graph.h"
#include "wildos_octomap/frontier_cluster_selector.h"
#include "wildos_octomap/frontier_clusters.h"
#include "wildos_octomap/frontier_voxels.h"
#include "wildos_octomap/frontier_voxels_naive.h"
#include "wildos_octomap/grid_planner.h"
#include "wildos_octomap/occupancy_octree.h"
#include "wildos_octomap/projected_grid_2d.h"
#include "wildos_core/planning/scored_graph_planner.h"  // pointAlongPath
#include "wildos_sim/mission/simulation.h"
#include "wildos_sim/planning/geodesic.h"
#include "wildos_sim/world/procedural.h"

using namespace wildos_octomap;

namespace {

constexpr int kDriveSteps = 600;  // local maps (5 Hz): 120 s of driving
constexpr double kLookahead = 5.0;  // [m] local goals along the geodesic, like d_local

struct Scan {
  std::vector<Eigen::Vector3f> points;  // fixed frame
  Eigen::Vector3d origin;
};

struct Drive {
  std::unique_ptr<OccupancyOctree> map;
  FrontierVoxels frontier;
  wildos::NavGraph graph;
  Scan next_scan;
  wildos::LocalMap next_local_map;
  Eigen::Vector2d robot, goal;
  double driven_m = 0.0;
  size_t scan_points = 0;
};

Scan scanOf(wildos_sim::Simulation& sim) {
  Scan s;
  const Eigen::Isometry3d pose = sim.lidar().sensorInWorld(sim.pose());
  for (const wildos_sim::LidarPoint& p : sim.scanLidar())
    s.points.push_back((pose * Eigen::Vector3d(p.x, p.y, p.z)).cast<float>());
  s.origin = pose.translation();
  return s;
}

const Drive& drive() {
  static const std::unique_ptr<Drive> d = [] {
    wildos_sim::ProceduralSpec spec;
    spec.seed = 1;
    spec.size = Eigen::Vector2d(500, 500);
    spec.goal_distance = 300.0;
    wildos_sim::SimulationConfig config;
    config.cameras = false;
    wildos_sim::Simulation sim(wildos_sim::generateWorld(spec), config);
    auto out = std::make_unique<Drive>();
    out->map = std::make_unique<OccupancyOctree>();
    out->goal = sim.world().goalPosition();
    wildos_sim::GeodesicConfig geodesic;
    geodesic.clearance = 0.4;
    const std::vector<Eigen::Vector2d> route =
        wildos_sim::GeodesicPlanner(sim.raster(), geodesic).shortestPath(sim.world().mission.start, out->goal, 3.0).points;
    size_t along = 0;  // the route segment the robot is on
    int maps = 0;
    while (maps <= kDriveSteps && sim.outcome() == wildos_sim::MissionOutcome::kRunning) {
      const Eigen::Vector2d robot(sim.pose().x, sim.pose().y);
      while (along + 1 < route.size() && (route[along + 1] - robot).norm() < (route[along] - robot).norm()) ++along;
      std::vector<Eigen::Vector2d> ahead{robot};
      ahead.insert(ahead.end(), route.begin() + static_cast<long>(std::min(along + 1, route.size())), route.end());
      sim.setLocalGoal(route.empty() ? out->goal : wildos::pointAlongPath(ahead, kLookahead));
      const auto due = sim.step();
      if (due.lidar) {
        Scan s = scanOf(sim);
        if (maps == kDriveSteps) {
          out->next_scan = std::move(s);
        } else {
          Box3 changed;
          out->map->insertScan(s.points, s.origin, &changed);
          out->frontier.update(*out->map, changed);
        }
      }
      if (due.local_map) {
        if (maps == kDriveSteps) out->next_local_map = sim.senseLocalMap();
        else out->graph.update(sim.senseLocalMap());
        ++maps;
      }
    }
    out->robot = Eigen::Vector2d(sim.pose().x, sim.pose().y);
    out->driven_m = sim.report().path_length_m;
    out->scan_points = out->next_scan.points.size();
    return out;
  }();
  return *d;
}

void counters(benchmark::State& state, const Drive& d) {
  state.counters["driven_m"] = d.driven_m;
  state.counters["octree_MB"] = d.map->memoryBytes() / 1e6;
  state.counters["graph_kB"] = d.graph.memoryBytes() / 1e3;
  state.counters["graph_nodes"] = static_cast<double>(d.graph.numNodes());
}

void BM_OctreeInsertScan(benchmark::State& state) {
  const Drive& d = drive();
  InsertStats s;
  for (auto _ : state) {
    state.PauseTiming();
    auto map = std::make_unique<OccupancyOctree>(*d.map);
    state.ResumeTiming();
    s = map->insertScan(d.next_scan.points, d.next_scan.origin);
    benchmark::DoNotOptimize(s);
    state.PauseTiming();
    map.reset();  // freeing a copy of the tree is not part of the insertion
    state.ResumeTiming();
  }
  counters(state, d);
  state.counters["points"] = static_cast<double>(s.inserted);
}
BENCHMARK(BM_OctreeInsertScan)->Unit(benchmark::kMillisecond)->Iterations(5)->Repetitions(3)
    ->ReportAggregatesOnly(true);

// The map after the next scan, with its swept box: the frontier inputs of the step.
struct AfterScan {
  std::unique_ptr<OccupancyOctree> map;
  Box3 changed;
};
const AfterScan& afterScan() {
  static const AfterScan a = [] {
    AfterScan out;
    out.map = std::make_unique<OccupancyOctree>(*drive().map);
    out.map->insertScan(drive().next_scan.points, drive().next_scan.origin, &out.changed);
    return out;
  }();
  return a;
}

void BM_FrontierExtraction(benchmark::State& state) {
  const Drive& d = drive();
  const AfterScan& a = afterScan();
  size_t clusters = 0, voxels = 0;
  for (auto _ : state) {
    state.PauseTiming();
    FrontierVoxels frontier = d.frontier;
    state.ResumeTiming();
    frontier.update(*a.map, a.changed);
    const auto c = FrontierClusters().compute(frontier.keys(), a.map->resolution());
    clusters = c.size();
    voxels = frontier.size();
    benchmark::DoNotOptimize(clusters);
  }
  counters(state, d);
  state.counters["frontier_voxels"] = static_cast<double>(voxels);
  state.counters["clusters"] = static_cast<double>(clusters);
}
BENCHMARK(BM_FrontierExtraction)->Unit(benchmark::kMillisecond)->Iterations(5)->Repetitions(3)
    ->ReportAggregatesOnly(true);

// The brute-force reference over the whole map, for scale.
void BM_FrontierNaiveFullScan(benchmark::State& state) {
  const AfterScan& a = afterScan();
  for (auto _ : state) benchmark::DoNotOptimize(frontierVoxelsNaive(*a.map, GroundLayer()).size());
  counters(state, drive());
}
BENCHMARK(BM_FrontierNaiveFullScan)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_FrontierPlan(benchmark::State& state) {
  const Drive& d = drive();
  const AfterScan& a = afterScan();
  FrontierVoxels frontier = d.frontier;
  frontier.update(*a.map, a.changed);
  const auto clusters = FrontierClusters().compute(frontier.keys(), a.map->resolution());
  const double r = static_cast<double>(state.range(0));
  bool found = false;
  for (auto _ : state) {
    const Eigen::Vector2d half = Eigen::Vector2d::Constant(r);
    const auto grid = ProjectedGrid2D::project(*a.map, GroundLayer(), d.robot - half, d.robot + half);
    const GridPlanner planner(grid, d.robot);
    const DistanceField field = planner.distancesFrom();
    const auto choice = FrontierClusterSelector().select(clusters, grid, field, d.goal, {}, 5.0);
    found = choice.has_value();
    benchmark::DoNotOptimize(choice);
  }
  counters(state, d);
  state.counters["found"] = found;
}
BENCHMARK(BM_FrontierPlan)->ArgName("window_radius_m")->Arg(30)->Unit(benchmark::kMillisecond)
    ->Iterations(5)->Repetitions(3)->ReportAggregatesOnly(true);

void BM_NavGraphUpdate(benchmark::State& state) {
  const Drive& d = drive();
  for (auto _ : state) {
    state.PauseTiming();
    wildos::NavGraph graph = d.graph;
    state.ResumeTiming();
    benchmark::DoNotOptimize(graph.update(d.next_local_map));
  }
  counters(state, d);
}
BENCHMARK(BM_NavGraphUpdate)->Unit(benchmark::kMillisecond)->Iterations(5)->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
