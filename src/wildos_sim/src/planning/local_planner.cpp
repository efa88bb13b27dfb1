#include "wildos_sim/planning/local_planner.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "wildos_core/grid/signed_distance_field.h"

// Why Reeds-Shepp: the unicycle turns at most omega_max, so its paths have
// bounded curvature at speed, and its heading always follows its motion. On a
// Reeds-Shepp curve the footprint checked at every state is exactly the body
// the robot sweeps when it drives the curve, which a plain SE(2) interpolation
// (sliding sideways while turning) is not. Unlike Dubins curves, Reeds-Shepp
// curves may reverse, so a robot facing a dead end can back out with a
// three-point turn instead of needing room for a loop; the travel-cost
// objective below keeps reversing for manoeuvres.

namespace wildos_sim {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using RsSpace = ob::ReedsSheppStateSpace;
using RsPath = RsSpace::ReedsSheppPath;
using Se2State = ob::SE2StateSpace::StateType;

constexpr double kSqrt2 = 1.41421356237309505;
// RRT* steers toward the goal this often; local goals are usually in view.
constexpr double kGoalBias = 0.1;
// OMPL 1.5's k-nearest RRT* takes k = 2^(d+1) e (1 + 1/d) log(n) neighbours,
// 16 times Karaman & Frazzoli's e (1 + 1/d) log(n) for d = 3, and each
// neighbour costs two Reeds-Shepp curves (about 3 us each). A bounded budget
// never reaches the asymptotic regime and the smoother finishes the path, so
// half of Karaman & Frazzoli's constant is enough: on the test maps it found
// as many paths as 1/16, 2 % longer before smoothing, in 40 % less time.
constexpr double kRewireFactor = 1.0 / 32.0;

// Into [-pi, pi), the range OMPL's SO(2) bounds accept (pi itself is outside).
double wrapAngle(double a) {
  const double w = std::atan2(std::sin(a), std::cos(a));
  return w >= M_PI ? w - 2.0 * M_PI : w;
}

wildos::Pose2D poseOf(const ob::State* s) {
  const auto* se2 = s->as<Se2State>();
  return {se2->getX(), se2->getY(), se2->getYaw()};
}

// Reeds-Shepp curves for steering, interpolation and cost, but a cheap metric
// for RRT*'s nearest-neighbour search: a curve of turning radius rho is at
// least as long as the straight line and as rho times its heading change, so
// max(|dxy|, rho |dyaw|) is a lower bound of its length (and a metric). The
// exact length costs 48 candidate words with trigonometry each, and a
// nearest-neighbour query evaluates the distance many times.
class ReedsSheppSearchSpace : public RsSpace {
 public:
  explicit ReedsSheppSearchSpace(double rho) : RsSpace(rho) {}

  double distance(const ob::State* a, const ob::State* b) const override {
    const auto* s1 = a->as<Se2State>();
    const auto* s2 = b->as<Se2State>();
    const double planar = std::hypot(s2->getX() - s1->getX(), s2->getY() - s1->getY());
    const double turn = rho_ * std::abs(wrapAngle(s2->getYaw() - s1->getYaw()));
    return std::max(planar, turn);
  }
};

// The map reduced to what planning needs: cells the robot may not cover
// (obstacle or unknown) and their distance field.
class MapMask {
 public:
  // Unknown cells under clear_footprint at start become free: the robot stands
  // on them and the sensor does not see beneath it.
  MapMask(const wildos::LocalMap& map, const wildos::Pose2D& start,
          const Footprint& clear_footprint)
      : map_(map), blocked_(map.states().size()) {
    for (size_t i = 0; i < blocked_.size(); ++i)
      blocked_[i] = map.state(static_cast<int>(i)) != wildos::CellState::kFree;
    clear_footprint.forEachCell(map.worldToGrid({start.x, start.y}), start.yaw - map.origin().yaw,
                                map.resolution(), [&](int ix, int iy) {
                                  if (map.inside(ix, iy) &&
                                      map.state(ix, iy) == wildos::CellState::kUnknown)
                                    blocked_[map.index(ix, iy)] = 0;
                                  return true;
                                });
    // The ring beyond the map is unknown, so states near the edge see it.
    sdf_.compute(blocked_, map.width(), map.height(), map.resolution(), true);
  }

  const wildos::LocalMap& map() const { return map_; }
  bool blocked(int i) const { return blocked_[i] != 0; }
  float distance(int i) const { return sdf_.at(i); }

 private:
  const wildos::LocalMap& map_;
  std::vector<uint8_t> blocked_;
  wildos::SignedDistanceField sdf_;
};

// A pose is valid when every map cell its footprint overlaps is known and free.
// The distance field decides most poses with one look-up; only poses near a
// blocked cell enumerate the footprint's cells.
class FootprintChecker {
 public:
  FootprintChecker(const MapMask& mask, const Footprint& footprint)
      : mask_(mask), footprint_(footprint) {
    const double res = mask.map().resolution();
    // The pose lies within res / sqrt(2) of its cell's centre, where the field is
    // sampled; a blocked cell reaches res / sqrt(2) beyond its own centre.
    accept_distance_ = footprint.circumradius() + res * kSqrt2;
    reject_distance_ = footprint.inscribedRadius() - 0.5 * res * kSqrt2;
  }

  bool valid(const wildos::Pose2D& pose) const {
    double slack;
    return check(pose, slack);
  }

  // Also reports slack: every pose whose centre lies within slack of this one
  // is valid whatever its heading, because the blocked cells keep clear of the
  // footprint's circumscribed circle (0 when that cannot be promised).
  bool check(const wildos::Pose2D& pose, double& slack) const {
    slack = 0.0;
    const wildos::LocalMap& map = mask_.map();
    const Eigen::Vector2d g = map.worldToGrid({pose.x, pose.y});
    const int ix = static_cast<int>(std::floor(g.x()));
    const int iy = static_cast<int>(std::floor(g.y()));
    if (!map.inside(ix, iy)) return false;
    const int i = map.index(ix, iy);
    if (mask_.blocked(i)) return false;
    const double d = mask_.distance(i);
    if (d >= accept_distance_) {
      slack = d - accept_distance_;
      return true;
    }
    // A blocked centre that close lies inside the inscribed circle.
    if (d < reject_distance_) return false;
    return footprint_.forEachCell(g, pose.yaw - map.origin().yaw, map.resolution(),
                                  [&](int cx, int cy) {
                                    return map.inside(cx, cy) && !mask_.blocked(map.index(cx, cy));
                                  });
  }

  const Footprint& footprint() const { return footprint_; }

 private:
  const MapMask& mask_;
  Footprint footprint_;
  double accept_distance_ = 0.0;
  double reject_distance_ = 0.0;
};

// How finely a Reeds-Shepp curve is checked: no point of the footprint moves
// more than step between two checked states. On an arc of radius rho a point at
// distance R from the centre moves (1 + R / rho) times as far as the centre.
class CurveSampling {
 public:
  CurveSampling(const RsSpace& space, double rho, double footprint_radius, double step)
      : space_(space), rho_(rho), straight_step_(step),
        arc_step_(step / (1.0 + footprint_radius / rho)) {}

  // RRT* asks for a motion's cost and then checks the same motion, so the last
  // curves are kept in a small direct-mapped cache keyed by the end poses.
  RsPath curve(const ob::State* a, const ob::State* b) const {
    const auto* s1 = a->as<Se2State>();
    const auto* s2 = b->as<Se2State>();
    const std::array<double, 6> key{s1->getX(), s1->getY(), s1->getYaw(),
                                    s2->getX(), s2->getY(), s2->getYaw()};
    size_t h = 0;
    for (double v : key) {
      uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      h = (h ^ bits) * 0x100000001b3ULL;
    }
    CacheEntry& e = cache_[(h ^ (h >> 29)) % cache_.size()];
    if (!e.used || e.key != key) {
      e.used = true;
      e.key = key;
      e.path = space_.reedsShepp(a, b);
    }
    return e.path;
  }
  double length(const RsPath& path) const { return rho_ * path.length(); }
  // Number of equal steps along the curve (at least 1).
  unsigned steps(const RsPath& path) const {
    bool turns = false;
    for (int k = 0; k < 5; ++k)
      turns = turns || (path.type_[k] != RsSpace::RS_STRAIGHT && path.type_[k] != RsSpace::RS_NOP &&
                        path.length_[k] != 0.0);
    const double spacing = turns ? arc_step_ : straight_step_;
    return std::max(1u, static_cast<unsigned>(std::ceil(length(path) / spacing)));
  }
  void at(const ob::State* a, const ob::State* b, RsPath& path, double t, ob::State* out) const {
    bool first = false;  // the curve is given: do not recompute it
    space_.interpolate(a, b, t, first, path, out);
  }

 private:
  struct CacheEntry {
    bool used = false;
    std::array<double, 6> key{};
    RsPath path;
  };

  const RsSpace& space_;
  double rho_;
  double straight_step_;
  double arc_step_;
  mutable std::vector<CacheEntry> cache_ = std::vector<CacheEntry>(1024);
};

// Checks a Reeds-Shepp motion state by state along the curve itself (OMPL's
// default count comes from the end points' distances per component, which
// under-samples a curve that loops between nearby states). Where the footprint
// is far from blocked cells, the checker's slack certifies the states ahead
// without looking at them, so open space costs a few look-ups per curve.
class CurveMotionValidator : public ob::MotionValidator {
 public:
  CurveMotionValidator(const ob::SpaceInformationPtr& si, const CurveSampling& sampling,
                       const FootprintChecker& checker)
      : ob::MotionValidator(si), sampling_(sampling), checker_(checker) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    std::pair<ob::State*, double> last(nullptr, 0.0);
    return checkMotion(s1, s2, last);
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    RsPath path = sampling_.curve(s1, s2);
    const unsigned n = sampling_.steps(path);
    const double spacing = sampling_.length(path) / n;
    ob::State* probe = si_->allocState();
    // s1 is valid by contract; its slack may already cover part of the curve.
    double slack = 0.0;
    checker_.check(poseOf(s1), slack);
    unsigned covered = static_cast<unsigned>(std::floor(slack / spacing));
    bool ok = true;
    unsigned j = 1;
    for (; j <= n; ++j) {
      if (j <= covered && j < n) continue;
      if (j == n) {
        si_->copyState(probe, s2);
      } else {
        sampling_.at(s1, s2, path, static_cast<double>(j) / n, probe);
      }
      if (!checker_.check(poseOf(probe), slack)) {
        ok = false;
        break;
      }
      covered = j + static_cast<unsigned>(std::floor(slack / spacing));
    }
    if (!ok) {
      last_valid.second = static_cast<double>(j - 1) / n;
      if (last_valid.first != nullptr) {
        if (j == 1) {
          si_->copyState(last_valid.first, s1);
        } else {
          sampling_.at(s1, s2, path, last_valid.second, last_valid.first);
        }
      }
      ++invalid_;
    } else {
      ++valid_;
    }
    si_->freeState(probe);
    return ok;
  }

 private:
  const CurveSampling& sampling_;
  const FootprintChecker& checker_;
};

// Cost of a motion: metres driven forwards plus reverse_penalty per metre driven
// backwards, so a plan prefers the robot's fast direction.
class TravelCostObjective : public ob::OptimizationObjective {
 public:
  TravelCostObjective(const ob::SpaceInformationPtr& si, const CurveSampling& sampling, double rho,
                      double reverse_penalty)
      : ob::OptimizationObjective(si), sampling_(sampling), rho_(rho), penalty_(reverse_penalty) {
    description_ = "travel cost";
  }

  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost(curveCost(sampling_.curve(s1, s2)));
  }
  ob::Cost motionCostHeuristic(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost(sampling_.length(sampling_.curve(s1, s2)));
  }
  // Driving a curve the other way turns forwards into backwards.
  bool isSymmetric() const override { return false; }

  double curveCost(const RsPath& path) const {
    double cost = 0.0;
    for (double l : path.length_) cost += l < 0.0 ? -penalty_ * l : l;
    return rho_ * cost;
  }

 private:
  const CurveSampling& sampling_;
  double rho_;
  double penalty_;
};

// Uniform SE(2) samples from a stream seeded per plan, so that a plan does not
// depend on how many OMPL random generators the process created before.
class SeededSe2Sampler : public ob::StateSampler {
 public:
  SeededSe2Sampler(const ob::StateSpace* space, const ob::RealVectorBounds& bounds, uint32_t seed)
      : ob::StateSampler(space), bounds_(bounds) {
    rng_.setLocalSeed(seed);
  }

  // Each draw is its own statement: the order of evaluation of function
  // arguments is unspecified, and the stream must be consumed in a fixed order.
  void sampleUniform(ob::State* state) override {
    const double x = rng_.uniformReal(bounds_.low[0], bounds_.high[0]);
    const double y = rng_.uniformReal(bounds_.low[1], bounds_.high[1]);
    const double yaw = rng_.uniformReal(-M_PI, M_PI);
    set(state, x, y, yaw);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto* n = near->as<Se2State>();
    const double x = rng_.uniformReal(n->getX() - distance, n->getX() + distance);
    const double y = rng_.uniformReal(n->getY() - distance, n->getY() + distance);
    const double yaw = rng_.uniformReal(n->getYaw() - distance, n->getYaw() + distance);
    set(state, x, y, yaw);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    const auto* m = mean->as<Se2State>();
    const double x = rng_.gaussian(m->getX(), std_dev);
    const double y = rng_.gaussian(m->getY(), std_dev);
    const double yaw = rng_.gaussian(m->getYaw(), std_dev);
    set(state, x, y, yaw);
  }

 private:
  void set(ob::State* state, double x, double y, double yaw) const {
    auto* s = state->as<Se2State>();
    s->setXY(std::clamp(x, bounds_.low[0], bounds_.high[0]),
             std::clamp(y, bounds_.low[1], bounds_.high[1]));
    s->setYaw(wrapAngle(yaw));
  }

  ob::RealVectorBounds bounds_;
};

// The goal: a disc around the goal position, any heading. Half the samples
// head along the straight approach from the start, since a sample's heading is
// where RRT* steers the curve to, and a random one adds a turn at the end.
class GoalDisc : public ob::GoalSampleableRegion {
 public:
  GoalDisc(const ob::SpaceInformationPtr& si, const Eigen::Vector2d& centre, double radius,
           double approach_yaw, uint32_t seed)
      : ob::GoalSampleableRegion(si), centre_(centre), approach_yaw_(approach_yaw), rng_(seed) {
    setThreshold(radius);
  }

  double distanceGoal(const ob::State* state) const override {
    const auto* s = state->as<Se2State>();
    return std::hypot(s->getX() - centre_.x(), s->getY() - centre_.y());
  }
  void sampleGoal(ob::State* state) const override {
    const double r = threshold_ * std::sqrt(rng_.uniform01());
    const double a = rng_.uniformReal(-M_PI, M_PI);
    const bool along = rng_.uniform01() < 0.5;
    const double yaw =
        along ? wrapAngle(rng_.gaussian(approach_yaw_, 0.3)) : rng_.uniformReal(-M_PI, M_PI);
    auto* s = state->as<Se2State>();
    s->setXY(centre_.x() + r * std::cos(a), centre_.y() + r * std::sin(a));
    s->setYaw(yaw);
  }
  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned>::max(); }

 private:
  Eigen::Vector2d centre_;
  double approach_yaw_;
  mutable ompl::RNG rng_;
};

// RRT* whose goal-bias coin is seeded per plan.
class SeededRrtStar : public og::RRTstar {
 public:
  SeededRrtStar(const ob::SpaceInformationPtr& si, uint32_t seed) : og::RRTstar(si) {
    rng_.setLocalSeed(seed);
  }
};

// Deterministic post-processing of the tree's path: shortcut each kept state to
// the farthest later state one valid curve reaches at no higher cost, and give
// each state after the start the cheapest valid heading among the directions of
// its neighbours' chord and of its two segments (the tree's headings are random
// samples, and they bend the curves). Both only ever lower the cost.
class PathSmoother {
 public:
  PathSmoother(const ob::SpaceInformationPtr& si, const TravelCostObjective& cost)
      : si_(si), cost_(cost) {}

  void smooth(og::PathGeometric& path) const {
    for (int pass = 0; pass < 5; ++pass) {
      const bool shortened = shortcut(path);
      const bool turned = turnTowardChords(path);
      if (!shortened && !turned) break;
    }
  }

 private:
  double cost(const ob::State* a, const ob::State* b) const {
    return cost_.motionCost(a, b).value();
  }

  bool shortcut(og::PathGeometric& path) const {
    const std::vector<ob::State*>& s = path.getStates();
    const size_t n = s.size();
    if (n < 3) return false;
    std::vector<double> prefix(n, 0.0);
    for (size_t k = 1; k < n; ++k) prefix[k] = prefix[k - 1] + cost(s[k - 1], s[k]);
    og::PathGeometric out(si_);
    out.append(s[0]);
    size_t i = 0;
    bool changed = false;
    while (i + 1 < n) {
      size_t j = n - 1;
      for (; j > i + 1; --j) {
        if (cost(s[i], s[j]) <= prefix[j] - prefix[i] + 1e-9 && si_->checkMotion(s[i], s[j])) break;
      }
      changed = changed || j > i + 1;
      out.append(s[j]);
      i = j;
    }
    if (changed) path = out;
    return changed;
  }

  bool turnTowardChords(og::PathGeometric& path) const {
    std::vector<ob::State*>& s = path.getStates();
    const size_t n = s.size();
    if (n < 2) return false;
    ob::State* candidate = si_->allocState();
    bool changed = false;
    for (size_t k = 1; k < n; ++k) {
      const bool last = k + 1 == n;
      const Se2State* prev = s[k - 1]->as<Se2State>();
      const Se2State* here = s[k]->as<Se2State>();
      // The goal has no heading, so the end turns toward its own approach.
      const Se2State* next = last ? here : s[k + 1]->as<Se2State>();
      const double dx = next->getX() - prev->getX(), dy = next->getY() - prev->getY();
      if (std::hypot(dx, dy) < 1e-6) continue;
      // Candidates: the chord, and each of the two segments meeting here, in
      // both directions of travel; the cheapest valid one wins.
      const double chord = std::atan2(dy, dx);
      const double in = std::atan2(here->getY() - prev->getY(), here->getX() - prev->getX());
      const double out =
          last ? in : std::atan2(next->getY() - here->getY(), next->getX() - here->getX());
      double best = cost(s[k - 1], s[k]) + (last ? 0.0 : cost(s[k], s[k + 1])) - 1e-6;
      double best_yaw = here->getYaw();
      for (double yaw : {chord, in, out}) {
        for (double heading : {wrapAngle(yaw), wrapAngle(yaw + M_PI)}) {
          si_->copyState(candidate, s[k]);
          candidate->as<Se2State>()->setYaw(heading);
          const double after =
              cost(s[k - 1], candidate) + (last ? 0.0 : cost(candidate, s[k + 1]));
          if (after >= best) continue;
          if (!si_->isValid(candidate) || !si_->checkMotion(s[k - 1], candidate)) continue;
          if (!last && !si_->checkMotion(candidate, s[k + 1])) continue;
          best = after;
          best_yaw = heading;
        }
      }
      if (best_yaw != here->getYaw()) {
        s[k]->as<Se2State>()->setYaw(best_yaw);
        changed = true;
      }
    }
    si_->freeState(candidate);
    return changed;
  }

  ob::SpaceInformationPtr si_;
  const TravelCostObjective& cost_;
};

// One query with a given footprint on a prepared map: the OMPL problem, a
// direct curve tried first, RRT* otherwise, and the result as poses.
class Query {
 public:
  Query(const LocalPlannerConfig& config, const LocalPlanner::Clock& clock, const wildos::Pose2D& start,
        const Eigen::Vector2d& goal, const FootprintChecker& checker, const wildos::LocalMap& map)
      : config_(config), clock_(clock), goal_(goal), checker_(checker), map_(map),
        space_(std::make_shared<ReedsSheppSearchSpace>(config.turning_radius)),
        sampling_(*space_, config.turning_radius, checker.footprint().circumradius(),
                  config.motion_check_step),
        setup_(space_), si_(setup_.getSpaceInformation()), start_(space_) {
    ob::RealVectorBounds bounds(2);
    const Eigen::Vector2d lo = map.boundsMin(), hi = map.boundsMax();
    bounds.setLow(0, lo.x());
    bounds.setLow(1, lo.y());
    bounds.setHigh(0, hi.x());
    bounds.setHigh(1, hi.y());
    space_->setBounds(bounds);
    seed_ = std::max<uint32_t>(1, config.seed);
    const uint32_t seed = seed_;
    space_->setStateSamplerAllocator([bounds, seed](const ob::StateSpace* s) {
      return std::make_shared<SeededSe2Sampler>(s, bounds, seed);
    });
    // A raw pointer: the space information owns this checker, and a shared
    // pointer here would keep both alive forever.
    const ob::SpaceInformation* si = si_.get();
    setup_.setStateValidityChecker([&checker, si](const ob::State* s) {
      return si->satisfiesBounds(s) && checker.valid(poseOf(s));
    });
    si_->setMotionValidator(std::make_shared<CurveMotionValidator>(si_, sampling_, checker));
    start_->setXY(start.x, start.y);
    start_->setYaw(wrapAngle(start.yaw));
    setup_.setStartState(start_);
    bearing_ = std::atan2(goal.y() - start.y, goal.x() - start.x);
    setup_.setGoal(
        std::make_shared<GoalDisc>(si_, goal, config.goal_tolerance, bearing_, seed_ + 1));
    objective_ = std::make_shared<TravelCostObjective>(si_, sampling_, config.turning_radius,
                                                       config.reverse_penalty);
    // RRT* may stop early once a path is within 10 % of the straight line plus
    // the turn toward the goal: the smoother removes what remains.
    const double straight = std::max(0.0, (goal - Eigen::Vector2d(start.x, start.y)).norm() -
                                              config.goal_tolerance);
    objective_->setCostThreshold(ob::Cost(
        1.1 * straight + config.turning_radius * std::abs(wrapAngle(bearing_ - start.yaw))));
    setup_.setOptimizationObjective(objective_);
    auto planner = std::make_shared<SeededRrtStar>(si_, seed_ + 2);
    planner->setRange(config.max_edge_length);
    planner->setGoalBias(kGoalBias);
    planner->setRewireFactor(kRewireFactor);
    planner_ = planner;
    setup_.setPlanner(planner);
    setup_.setup();
  }

  LocalPlanner::Plan run() {
    LocalPlanner::Plan plan;
    og::PathGeometric path(si_);
    bool exact = directPath(path);
    if (!exact) {
      if (!search(path, exact, plan.iterations)) return plan;
      PathSmoother(si_, *objective_).smooth(path);
      if (!exact) exact = approachGoal(path);
    }
    toPoses(path, plan);
    const wildos::Pose2D& end = plan.path.back();
    plan.goal_distance = std::hypot(goal_.x() - end.x, goal_.y() - end.y);
    const double start_distance =
        std::hypot(goal_.x() - start_->getX(), goal_.y() - start_->getY());
    if (exact) {
      plan.status = LocalPlanner::Status::kPlanned;
    } else if (plan.goal_distance < start_distance - map_.resolution()) {
      plan.status = LocalPlanner::Status::kApproximate;
    } else {
      plan.status = LocalPlanner::Status::kUnreachable;
    }
    return plan;
  }

 private:
  // Open ground: when one forward curve from the start to the goal, heading
  // along the straight approach, is free, it is the plan.
  bool directPath(og::PathGeometric& path) const {
    ob::ScopedState<RsSpace> goal(space_);
    goal->setXY(goal_.x(), goal_.y());
    goal->setYaw(bearing_);
    const RsPath curve = sampling_.curve(start_.get(), goal.get());
    const bool forward = std::all_of(std::begin(curve.length_), std::end(curve.length_),
                                     [](double l) { return l >= 0.0; });
    if (!forward || !checker_.valid(poseOf(goal.get())) ||
        !si_->checkMotion(start_.get(), goal.get()))
      return false;
    path.append(start_.get());
    path.append(goal.get());
    return true;
  }

  // An approximate path ends at the tree state nearest the goal, which is only
  // as near as the tree's sampling got. Drive on from it along the curve
  // toward the goal as far as that stays valid, a few times; true when the
  // whole curve is valid and the goal is reached after all.
  bool approachGoal(og::PathGeometric& path) const {
    ob::ScopedState<RsSpace> target(space_);
    ob::ScopedState<RsSpace> reached(space_);
    for (int attempt = 0; attempt < 3; ++attempt) {
      const auto* end = path.getStates().back()->as<Se2State>();
      const double before = std::hypot(goal_.x() - end->getX(), goal_.y() - end->getY());
      target->setXY(goal_.x(), goal_.y());
      target->setYaw(std::atan2(goal_.y() - end->getY(), goal_.x() - end->getX()));
      std::pair<ob::State*, double> last(reached.get(), 0.0);
      if (si_->checkMotion(path.getStates().back(), target.get(), last)) {
        path.append(target.get());
        return true;
      }
      const double after = std::hypot(goal_.x() - reached->getX(), goal_.y() - reached->getY());
      if (after > before - 0.01) break;
      path.append(reached.get());
    }
    return false;
  }

  // RRT* until the iteration bound (deterministic) or the time budget.
  bool search(og::PathGeometric& path, bool& exact, unsigned& iterations) {
    unsigned evaluations = 0;
    const auto deadline = clock_() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                         std::chrono::duration<double>(std::max(0.0, config_.time_budget)));
    const ob::PlannerTerminationCondition stop([&]() {
      return ++evaluations > config_.max_iterations || clock_() > deadline;
    });
    setup_.solve(stop);
    iterations = planner_->numIterations();
    if (!setup_.haveSolutionPath()) return false;
    path = setup_.getSolutionPath();
    exact = setup_.haveExactSolutionPath();
    return true;
  }

  // States of the validator's own grid along each curve (every k-th, k keeping
  // them at most path_spacing apart): each one was checked, or certified by a
  // checked state's slack, so each returned state is known to be valid.
  void toPoses(og::PathGeometric& path, LocalPlanner::Plan& plan) const {
    const std::vector<ob::State*>& states = path.getStates();
    plan.path.push_back(poseOf(states.front()));
    ob::State* probe = si_->allocState();
    for (size_t k = 1; k < states.size(); ++k) {
      RsPath curve = sampling_.curve(states[k - 1], states[k]);
      const double length = sampling_.length(curve);
      if (!(length > 1e-9)) continue;  // a repeated state adds nothing
      const unsigned n = sampling_.steps(curve);
      const unsigned stride =
          std::max(1u, static_cast<unsigned>(std::floor(config_.path_spacing * n / length)));
      for (unsigned j = stride; j < n; j += stride) {
        sampling_.at(states[k - 1], states[k], curve, static_cast<double>(j) / n, probe);
        plan.path.push_back(poseOf(probe));
      }
      plan.path.push_back(poseOf(states[k]));
      plan.length += length;
    }
    si_->freeState(probe);
    for (wildos::Pose2D& p : plan.path) p.yaw = wrapAngle(p.yaw);
  }

  const LocalPlannerConfig& config_;
  const LocalPlanner::Clock& clock_;
  Eigen::Vector2d goal_;
  const FootprintChecker& checker_;
  const wildos::LocalMap& map_;
  std::shared_ptr<ReedsSheppSearchSpace> space_;
  CurveSampling sampling_;
  og::SimpleSetup setup_;
  ob::SpaceInformationPtr si_;
  ob::ScopedState<RsSpace> start_;
  std::shared_ptr<TravelCostObjective> objective_;
  std::shared_ptr<SeededRrtStar> planner_;
  uint32_t seed_ = 1;
  double bearing_ = 0.0;
};

}  // namespace

LocalPlanner::LocalPlanner(const LocalPlannerConfig& config, Clock clock)
    : config_(config), clock_(std::move(clock)) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
}

LocalPlanner::Plan LocalPlanner::plan(const wildos::Pose2D& start, const Eigen::Vector2d& goal,
                                      const wildos::LocalMap& map) {
  const auto t0 = clock_();
  Plan result;
  const double start_distance = std::hypot(goal.x() - start.x, goal.y() - start.y);
  if (start_distance <= config_.goal_tolerance) {
    result.status = Status::kReached;
  } else {
    const Footprint padded = config_.footprint.inflated(config_.safety_margin);
    const MapMask mask(map, start, padded);
    for (double margin : {config_.safety_margin, 0.0}) {
      const FootprintChecker checker(mask, config_.footprint.inflated(margin));
      if (!checker.valid(start)) {
        if (margin <= 0.0) break;
        continue;
      }
      result = Query(config_, clock_, start, goal, checker, map).run();
      result.margin = margin;
      break;
    }
  }
  if (result.status == Status::kReached || result.status == Status::kUnreachable) {
    result.path.assign(1, start);
    result.length = 0.0;
    result.goal_distance = start_distance;
  }
  result.planning_time =
      std::chrono::duration<double>(clock_() - t0).count();
  return result;
}

const char* statusName(LocalPlanner::Status status) {
  switch (status) {
    case LocalPlanner::Status::kReached: return "reached";
    case LocalPlanner::Status::kPlanned: return "planned";
    case LocalPlanner::Status::kApproximate: return "approximate";
    case LocalPlanner::Status::kUnreachable: return "unreachable";
  }
  return "unknown";
}

}  // namespace wildos_sim
