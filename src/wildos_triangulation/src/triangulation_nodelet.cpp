#include "wildos_triangulation/triangulation_nodelet.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <boost/make_shared.hpp>
#include <pluginlib/class_list_macros.hpp>
#include <std_msgs/Float64.h>
#include <std_msgs/String.h>
#include <tf2_eigen/tf2_eigen.h>
#include <wildos_msgs/ComputeTime.h>

#include "wildos_core/util/compute_timer.h"
#include "wildos_core/util/refused_cameras.h"
#include "wildos_triangulation/cloud_conversion.h"
#include "wildos_triangulation/estimate_messages.h"

namespace wildos_triangulation {
namespace {

constexpr double kThrottle = 5.0;  // [s] one line per kind of bad input per period

// A non-negative integer parameter into a size_t; false (and a fatal line) when negative.
bool sizeParam(ros::NodeHandle& pnh, const char* name, size_t& value) {
  int v = static_cast<int>(value);
  pnh.param(name, v, v);
  if (v < 0) return false;
  value = static_cast<size_t>(v);
  return true;
}

}  // namespace

void TriangulationNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  wildos::GoalTriangulatorParams p;
  LidarConsensusParams lidar;
  wildos::EstimateConfirmationParams confirm;
  std::string estimator = "robust";
  bool sizes_ok = sizeParam(pnh, "N_p", p.N_p) && sizeParam(pnh, "max_views", p.max_views) &&
                  sizeParam(pnh, "min_lidar_points", p.min_lidar_points) &&
                  sizeParam(pnh, "max_hypotheses", p.max_hypotheses) &&
                  sizeParam(pnh, "lidar_fix_window", lidar.window) &&
                  sizeParam(pnh, "min_lidar_fixes", lidar.min_fixes) &&
                  sizeParam(pnh, "confirm_misses", confirm.confirm_misses);
  int seed = static_cast<int>(p.seed);
  pnh.param("d_min", p.d_min, p.d_min);
  pnh.param("d_max", p.d_max, p.d_max);
  pnh.param("epsilon", p.epsilon, p.epsilon);
  pnh.param("min_view_distance", p.min_view_distance, p.min_view_distance);
  pnh.param("outlier_angle", p.outlier_angle, p.outlier_angle);
  pnh.param("angular_noise", p.angular_noise, p.angular_noise);
  pnh.param("seed", seed, seed);
  double log_period = 5.0;
  pnh.param("log_period", log_period, log_period);
  throttle_ = wildos::LogThrottle(std::max(0.0, log_period));
  pnh.param("estimator", estimator, estimator);
  pnh.param("lidar_fix_agreement", lidar.agreement, lidar.agreement);
  pnh.param("lidar_sigma_floor", lidar.sigma_floor, lidar.sigma_floor);
  pnh.param("confirm_min_range", confirm.confirm_min_range, confirm.confirm_min_range);
  pnh.param("confirm_range", confirm.confirm_range, confirm.confirm_range);
  pnh.param("reject_radius", confirm.reject_radius, confirm.reject_radius);
  pnh.param("footprint_radius", confirm.footprint_radius, confirm.footprint_radius);
  pnh.param("approach_progress", confirm.approach_progress, confirm.approach_progress);
  pnh.param("confirm_lidar_goals", confirm_lidar_goals_, confirm_lidar_goals_);
  pnh.param("fixed_frame", fixed_frame_, fixed_frame_);
  pnh.param("min_inlier_views", min_inlier_views_, min_inlier_views_);
  wildos::EstimateGateParams gate;
  pnh.param("max_spread_fraction", gate.max_spread_fraction, gate.max_spread_fraction);
  pnh.param("min_goal_height", gate.min_height, gate.min_height);
  pnh.param("max_goal_height", gate.max_height, gate.max_height);
  gate.max_range = p.d_max;  // no particle of Algorithm 6 lies farther
  pnh.param("max_goal_range", gate.max_range, gate.max_range);
  pnh.param("min_parallax_deg", gate.min_parallax_deg, gate.min_parallax_deg);
  pnh.param("parallax_full_deg", gate.parallax_full_deg, gate.parallax_full_deg);
  pnh.param("lidar_evidence_weight", gate.lidar_weight, gate.lidar_weight);
  pnh.param("same_goal_radius", gate.same_goal_radius, gate.same_goal_radius);
  pnh.param("switch_margin", gate.switch_margin, gate.switch_margin);
  pnh.param("prior_radius", gate.prior_radius, gate.prior_radius);
  pnh.param("prior_evidence", gate.prior_evidence, gate.prior_evidence);
  pnh.param("camera_height", camera_height_, camera_height_);
  pnh.param("mask_threshold", mask_threshold_, mask_threshold_);
  pnh.param("max_cloud_age", max_cloud_age_, max_cloud_age_);
  pnh.param("display_particles", display_particles_, display_particles_);
  pnh.param("marker_diameter", marker_diameter_, marker_diameter_);
  p.seed = static_cast<uint32_t>(seed);
  try {
    if (!sizes_ok) throw std::invalid_argument("a count (N_p, max_views, ...) is negative");
    if (mask_threshold_ < 1 || mask_threshold_ > 255)
      throw std::invalid_argument("mask_threshold is not in 1..255");
    if (min_inlier_views_ < 1) throw std::invalid_argument("min_inlier_views is below 1");
    if (lidar.min_fixes < 1 || lidar.min_fixes > lidar.window || !(lidar.agreement > 0.0))
      throw std::invalid_argument("need 1 <= min_lidar_fixes <= lidar_fix_window, agreement > 0");
    p.estimator = wildos::estimatorFromString(estimator.c_str());
    if (confirm.confirm_misses > 0)  // validates confirm
      confirmation_ = std::make_unique<wildos::EstimateConfirmation>(confirm);
    gate_.emplace(gate);
    triangulator_ = std::make_unique<wildos::GoalTriangulator>(p);  // validates p
  } catch (const std::invalid_argument& e) {
    NODELET_FATAL("triangulation parameters refused (%s); this nodelet will not triangulate", e.what());
    return;
  }
  lidar_ = LidarFixConsensus(lidar);
  confirm_params_ = confirm;
  NODELET_INFO("triangulation: estimator %s, N_p %zu, d %.1f..%.1f m, a view per %.1f m, at most "
               "%zu views, %zu LiDAR points; a goal after %d inlier views or %zu agreeing LiDAR fixes",
               wildos::toString(p.estimator), p.N_p, p.d_min, p.d_max, p.min_view_distance,
               p.max_views, p.min_lidar_points, min_inlier_views_, lidar.min_fixes);
  if (!confirmation_) {
    NODELET_INFO("triangulation: goals are not confirmed up close (confirm_misses 0)");
  } else {
    NODELET_INFO("triangulation: a goal is forgotten after %zu vision maps viewing it from %.1f-%.1f m "
                 "without an object mask from a robot no longer %.1f m closer to it than before, "
                 "and none within %.1f m of it is published again",
                 confirm.confirm_misses, confirm.confirm_min_range, confirm.confirm_range,
                 confirm.approach_progress, confirm.reject_radius);
    if (!confirm_lidar_goals_)
      NODELET_INFO("triangulation: a goal the LiDAR localised is not forgotten for missing masks "
                   "(confirm_lidar_goals false)");
  }

  tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
  // Latched: a planner or rviz that starts later still gets the current goal.
  pose_pub_ = nh.advertise<geometry_msgs::PoseStamped>("goal_estimate", 1, true);
  point_pub_ = nh.advertise<geometry_msgs::PointStamped>("goal_estimate/point", 1, true);
  spread_pub_ = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("goal_estimate/spread", 1, true);
  source_pub_ = nh.advertise<std_msgs::String>("goal_estimate/source", 1, true);
  // Why the published goal is the goal (its evidence against the one before), for the trace.
  evidence_pub_ = nh.advertise<std_msgs::String>("goal_estimate/evidence", 1, true);
  particles_pub_ = nh.advertise<sensor_msgs::PointCloud2>("goal_estimate/particles", 1, true);
  marker_pub_ = nh.advertise<visualization_msgs::Marker>("goal_estimate/marker", 1, true);
  time_pub_ = nh.advertise<std_msgs::Float64>("triangulation/time_ms", 10);
  compute_time_pub_ = pnh.advertise<wildos_msgs::ComputeTime>("compute_time", 10);  // per message, every stage
  reset_srv_ = pnh.advertiseService("reset", &TriangulationNodelet::onReset, this);
  cloud_sub_ = nh.subscribe("lidar/points", 1, &TriangulationNodelet::onCloud, this);
  vision_sub_ = nh.subscribe("vision_maps", 1, &TriangulationNodelet::onVisionMaps, this);
  given_up_sub_ = nh.subscribe("goal_given_up", 10, &TriangulationNodelet::onGoalGivenUp, this);
  prior_sub_ = nh.subscribe("prior_goal", 1, &TriangulationNodelet::onPriorGoal, this);
  memory_sub_ = nh.subscribe("memory/views", 1, &TriangulationNodelet::onMemoryViews, this);
  startReconfigure(pnh);
}

namespace {

void toConfig(const wildos::TriangulationTuning& t, TriangulationConfig& c) {
  c.estimator = t.estimator;
  c.outlier_angle = t.outlier_angle;
  c.min_inlier_views = t.min_inlier_views;
  c.confirm_misses = t.confirm_misses;
  c.confirm_min_range = t.confirm_min_range;
  c.confirm_range = t.confirm_range;
  c.reject_radius = t.reject_radius;
  c.approach_progress = t.approach_progress;
  c.confirm_lidar_goals = t.confirm_lidar_goals;
}

wildos::TriangulationTuning fromConfig(const TriangulationConfig& c) {
  wildos::TriangulationTuning t;
  t.estimator = c.estimator;
  t.outlier_angle = c.outlier_angle;
  t.min_inlier_views = c.min_inlier_views;
  t.confirm_misses = c.confirm_misses;
  t.confirm_min_range = c.confirm_min_range;
  t.confirm_range = c.confirm_range;
  t.reject_radius = c.reject_radius;
  t.approach_progress = c.approach_progress;
  t.confirm_lidar_goals = c.confirm_lidar_goals;
  return t;
}

}  // namespace

void TriangulationNodelet::startReconfigure(ros::NodeHandle& pnh) {
  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<TriangulationConfig>>(reconfigure_mutex_, pnh);
  // The server starts from the rosparams and Triangulation.cfg's defaults for any missing:
  // tell it the values in force first, so that its first callback changes nothing.
  TriangulationConfig config = TriangulationConfig::__getDefault__();
  toConfig(wildos::triangulationTuning(triangulator_->params(), confirm_params_, min_inlier_views_,
                                       confirm_lidar_goals_), config);
  reconfigure_->updateConfig(config);
  reconfigure_->setCallback([this](auto& config, uint32_t level) { onReconfigure(config, level); });
}

void TriangulationNodelet::onReconfigure(TriangulationConfig& config, uint32_t) {
  std::lock_guard<std::mutex> lock(mutex_);
  const wildos::TriangulationTuning now =
      wildos::triangulationTuning(triangulator_->params(), confirm_params_, min_inlier_views_, confirm_lidar_goals_);
  const wildos::TriangulationTuning wanted = fromConfig(config);
  const wildos::ReconfigureChanges changed = wildos::changes(now, wanted);
  if (changed.empty()) return;
  try {
    const wildos::TunedTriangulationParams tuned =
        wildos::tunedTriangulationParams(triangulator_->params(), confirm_params_, wanted);
    triangulator_->setParams(tuned.triangulator);  // re-estimates from the kept views
    if (tuned.confirmation.confirm_misses == 0)
      confirmation_.reset();
    else if (confirmation_)
      confirmation_->setParams(tuned.confirmation);  // the count and the rejected places are kept
    else
      confirmation_ = std::make_unique<wildos::EstimateConfirmation>(tuned.confirmation);
    confirm_params_ = tuned.confirmation;
  } catch (const std::invalid_argument& e) {
    NODELET_ERROR("reconfigure refused (%s): %s; keeping the values in force", changed.str().c_str(), e.what());
    toConfig(now, config);  // the server publishes (and rqt shows) what is left in config
    return;
  }
  min_inlier_views_ = wanted.min_inlier_views;
  confirm_lidar_goals_ = wanted.confirm_lidar_goals;
  NODELET_INFO("reconfigured: %s (from the next vision maps)", changed.str().c_str());
}

void TriangulationNodelet::onCloud(const sensor_msgs::PointCloud2::ConstPtr& cloud) {
  std::lock_guard<std::mutex> lock(mutex_);
  cloud_ = cloud;  // transformed only when a view needs it, by then its TF has arrived
}

void TriangulationNodelet::onPriorGoal(const geometry_msgs::PoseStamped::ConstPtr& g0) {
  const Eigen::Vector2d p(g0->pose.position.x, g0->pose.position.y);
  std::lock_guard<std::mutex> lock(mutex_);
  if (p.allFinite()) prior_goal_ = p;  // (the planner logs a bad g0)
}

void TriangulationNodelet::onGoalGivenUp(const geometry_msgs::PointStamped::ConstPtr& place) {
  const Eigen::Vector3d p(place->point.x, place->point.y, place->point.z);
  if (!p.allFinite()) {
    NODELET_ERROR_THROTTLE(kThrottle, "goal_given_up is not finite; ignoring it");
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (!triangulator_) return;
  if (confirmation_) confirmation_->reject(p);
  const double radius = confirmation_ ? confirmation_->params().reject_radius : gate_->params().same_goal_radius;
  if (published_goal_ && (published_goal_->head<2>() - p.head<2>()).norm() <= radius)
    resetLocked("the planner gave the goal up");
}

bool TriangulationNodelet::onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (confirmation_) confirmation_->clear();  // a fresh start: rejected places too
  resetLocked("~reset called");
  return true;
}

void TriangulationNodelet::resetLocked(const std::string& why) {
  if (!triangulator_) return;
  triangulator_->reset();
  lidar_.clear();
  source_.clear();
  from_memory_ = false;
  published_goal_.reset();
  published_evidence_.reset();
  if (confirmation_) confirmation_->restart();  // rejected places stay rejected
  NODELET_INFO("triangulation reset (%s): every view and LiDAR fix forgotten", why.c_str());
  auto none = boost::make_shared<std_msgs::String>();
  none->data = "none";  // the planner drops its goal estimate and plans on g0 again
  source_pub_.publish(none);
  visualization_msgs::Marker gone;
  gone.header.frame_id = fixed_frame_;
  gone.ns = "goal_estimate";
  gone.action = visualization_msgs::Marker::DELETE;
  marker_pub_.publish(gone);
}

void TriangulationNodelet::onVisionMaps(const wildos_msgs::VisionMaps::ConstPtr& msg) {
  const wildos::ComputeTimer timer;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!triangulator_) return;
  const auto t0 = std::chrono::steady_clock::now();
  if (query_ && *query_ != msg->query) {
    if (confirmation_) confirmation_->clear();  // another object may well be there
    resetLocked("new query '" + msg->query + "'");
  }
  query_ = msg->query;
  if (msg->header.frame_id != fixed_frame_) {
    NODELET_ERROR_THROTTLE(kThrottle, "vision maps with poses in frame '%s', not the fixed frame '%s'; "
                           "not triangulating with them", msg->header.frame_id.c_str(), fixed_frame_.c_str());
    return;
  }
  std::vector<std::string> errors;
  // Every usable camera, those not seeing the object too: they confirm or reject the goal.
  const std::vector<MaskedView> cameras = cameraViews(*msg, static_cast<uint8_t>(mask_threshold_), errors);
  // One line naming every camera refused and why, throttled as one kind of fault.
  if (!errors.empty() && throttle_.due("vision maps refused"))
    NODELET_ERROR("vision maps: %s; triangulating with the other cameras",
                  wildos::refusedCameras(errors, msg->cameras.size()).c_str());
  std::vector<MaskedView> views;  // the cameras that see the object
  std::copy_if(cameras.begin(), cameras.end(), std::back_inserter(views),
               [](const MaskedView& v) { return !v.pixels.empty(); });
  try {  // an exception escaping a callback would take the whole manager down
    std::optional<Eigen::Vector3d> fix;
    if (!views.empty()) {
      const bool kept = triangulate(views, msg->header.stamp.toSec());
      if (kept) from_memory_ = false;  // seen live again
      fix = localiseWithLidar(views, msg->header.stamp);
      if (kept || fix) publish(msg->header);
    }
    confirmEstimate(cameras, fix);
  } catch (const std::exception& e) {
    NODELET_ERROR_THROTTLE(kThrottle, "triangulation failed on these vision maps (%s); skipping them", e.what());
  }
  std_msgs::Float64 ms;
  ms.data = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  time_pub_.publish(ms);
  compute_time_pub_.publish(
      wildos::computeTimeMsg<wildos_msgs::ComputeTime>("triangulation", msg->header.stamp, timer.elapsed()));
}

bool TriangulationNodelet::triangulate(const std::vector<MaskedView>& views, double stamp) {
  bool kept = false;
  for (const MaskedView& v : views) {
    try {
      kept = triangulator_->addView(v.K, v.T_world_optical, v.pixels, stamp) || kept;
    } catch (const std::invalid_argument& e) {
      if (throttle_.due(v.name + e.what()))
        NODELET_ERROR("view of %s refused (%s)", v.name.c_str(), e.what());
    }
  }
  return kept;
}

std::optional<Eigen::Vector3d> TriangulationNodelet::localiseWithLidar(const std::vector<MaskedView>& views,
                                                                      const ros::Time& stamp) {
  // In seconds, not ros::Duration: that throws for stamps ~68 years apart (one past 2038),
  // which skipped the whole vision maps after their views were already added.
  if (!cloud_ || std::abs(cloud_->header.stamp.toSec() - stamp.toSec()) > max_cloud_age_) return std::nullopt;
  Eigen::Isometry3d T_fixed_cloud;
  try {  // at the cloud's stamp, without waiting: the simulated clock may be frozen
    T_fixed_cloud = tf2::transformToEigen(
        tf_buffer_->lookupTransform(fixed_frame_, cloud_->header.frame_id, cloud_->header.stamp));
  } catch (const tf2::TransformException& e) {
    NODELET_WARN_THROTTLE(kThrottle, "no transform of the LiDAR cloud into '%s' (%s); no LiDAR fix",
                          fixed_frame_.c_str(), e.what());
    return std::nullopt;
  }
  std::string why;
  const auto points = cloudPoints(*cloud_, T_fixed_cloud, why);
  if (!points) {
    NODELET_ERROR_THROTTLE(kThrottle, "LiDAR cloud refused (%s); no LiDAR fix", why.c_str());
    cloud_.reset();
    return std::nullopt;
  }
  std::optional<wildos::LidarFix> best;
  for (const MaskedView& v : views) {
    try {
      const auto fix = triangulator_->localiseWithLidar(*points, v.K, v.T_world_optical, v.pixels);
      if (fix && fix->point.allFinite() && (!best || fix->num_points > best->num_points)) best = fix;
    } catch (const std::invalid_argument& e) {
      NODELET_ERROR_THROTTLE(kThrottle, "LiDAR fix with %s refused (%s)", v.name.c_str(), e.what());
    }
  }
  if (!best) return std::nullopt;
  lidar_.add(best->point);
  return best->point;
}

void TriangulationNodelet::confirmEstimate(const std::vector<MaskedView>& cameras,
                                           const std::optional<Eigen::Vector3d>& lidar_fix) {
  if (!confirmation_ || !published_goal_) return;
  const Eigen::Vector3d goal = *published_goal_;
  const wildos::EstimateConfirmationParams& cp = confirmation_->params();
  std::vector<wildos::CameraSight> sights;
  sights.reserve(cameras.size());
  for (const MaskedView& c : cameras) {
    try {
      sights.push_back({wildos::PinholeCamera(c.K, c.T_world_optical, static_cast<int>(c.height),
                                              static_cast<int>(c.width)),
                        c.pixels.size()});
    } catch (const std::invalid_argument& e) {
      if (throttle_.due(c.name + e.what()))
        NODELET_ERROR("%s cannot confirm the goal estimate (%s)", c.name.c_str(), e.what());
    }
  }
  if (confirmation_->underfoot(goal, sights)) {
    confirmation_->restart();
    NODELET_WARN("goal estimate at (%.1f, %.1f) lies under the robot: no object is there; its views "
                 "are forgotten (the place is not rejected)", goal.x(), goal.y());
    resetLocked("goal estimate under the robot");
    return;
  }
  if (lidar_fix && (*lidar_fix - goal).head<2>().norm() <= cp.reject_radius) {
    confirmation_->confirm();  // masked LiDAR points at the goal: the object is there
    return;
  }
  // A goal the LiDAR localised is a solid thing the mask lay on; up close a learned mask may
  // fade (the default model's did on the flag and the golf cart).
  if (!confirm_lidar_goals_ && source_ == "lidar") return;
  const wildos::ConfirmationResult result = confirmation_->update(goal, sights);
  if (result == wildos::ConfirmationResult::kMiss)
    NODELET_INFO_THROTTLE(2.0, "goal estimate at (%.1f, %.1f) in view from %.0f-%.0f m without an object "
                          "mask (%zu of %zu misses before it is forgotten)", goal.x(), goal.y(),
                          cp.confirm_min_range, cp.confirm_range, confirmation_->misses(), cp.confirm_misses);
  if (result != wildos::ConfirmationResult::kRejected) return;
  NODELET_WARN("goal estimate at (%.1f, %.1f) not confirmed: no object mask on %zu views from %.0f-%.0f m "
               "by a robot that stopped closing in; forgotten", goal.x(), goal.y(), cp.confirm_misses,
               cp.confirm_min_range, cp.confirm_range);
  resetLocked("goal estimate not confirmed");
}

wildos::EstimateEvidence TriangulationNodelet::evidenceOf(const Eigen::Vector3d& goal,
                                                         const Eigen::Matrix3d& covariance,
                                                         size_t support, bool lidar) const {
  wildos::EstimateEvidence e;
  e.position = goal;
  e.support = support;
  e.lidar = lidar;
  const std::vector<wildos::CentroidRay> rays = triangulator_->rays();
  e.range = rays.empty() ? 0.0 : (goal - rays.back().origin).norm();
  // Only the robust estimator's covariance measures how well the rays fix the point;
  // the paper's particle covariance spans the sampled depths whatever the views.
  if (lidar || triangulator_->activeEstimator() == wildos::TriangulationEstimator::kRobustRayIntersection) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(covariance, Eigen::EigenvaluesOnly);  // closed form for 3x3
    e.sigma = std::sqrt(std::max(0.0, eigen.eigenvalues().maxCoeff()));
  }
  if (!lidar) e.parallax = wildos::inlierParallax(rays, goal, triangulator_->params().outlier_angle);
  return e;
}

void TriangulationNodelet::publish(const std_msgs::Header& stamp_header) {
  std_msgs::Header header = stamp_header;
  header.frame_id = fixed_frame_;
  if (particles_pub_.getNumSubscribers() > 0)
    particles_pub_.publish(particleCloud(header, triangulator_->particles(),
                                         static_cast<size_t>(std::max(display_particles_, 0))));
  std::optional<Eigen::Vector3d> goal;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  std::string source;
  size_t support = 0;
  if (const auto c = lidar_.consensus()) {  // inside LiDAR range: a measured depth wins
    goal = c->point;
    covariance = c->covariance;
    source = "lidar";
    support = c->support;
  } else if ((support = supportingViews(*triangulator_)) >= static_cast<size_t>(min_inlier_views_) &&
             triangulator_->estimate() && triangulator_->spread()) {
    goal = triangulator_->estimate();
    covariance = *triangulator_->spread();
    source = from_memory_ ? "memory" : "triangulation";
  }
  if (!goal || !goal->allFinite() || !covariance.allFinite()) return;
  if (confirmation_ && confirmation_->isRejected(*goal)) {  // the wrong thing again: the planner keeps g0
    NODELET_INFO_THROTTLE(kThrottle, "goal estimate from %s at (%.1f, %.1f) is within %.1f m of a rejected "
                          "one; not published", source.c_str(), goal->x(), goal->y(),
                          confirmation_->params().reject_radius);
    return;
  }
  const wildos::EstimateEvidence evidence = evidenceOf(*goal, covariance, support, source == "lidar");
  const std::vector<wildos::CentroidRay> rays = triangulator_->rays();
  const double ground = rays.empty() ? goal->z() : rays.back().origin.z() - camera_height_;
  if (const auto why = gate_->implausible(evidence, ground)) {
    NODELET_INFO_THROTTLE(kThrottle, "goal estimate from %s at (%.1f, %.1f, %.1f) not published: %s",
                          source.c_str(), goal->x(), goal->y(), goal->z(), why->c_str());
    return;
  }
  std::string why;
  if (!gate_->replaces(evidence, published_evidence_, why, prior_goal_)) {
    NODELET_INFO_THROTTLE(kThrottle, "goal estimate from %s at (%.1f, %.1f) not published: %s", source.c_str(),
                          goal->x(), goal->y(), why.c_str());
    return;
  }
  const bool switched = !published_evidence_ ||
                        (evidence.position - published_evidence_->position).head<2>().norm() >
                            gate_->params().same_goal_radius;
  published_evidence_ = evidence;
  if (switched) {
    char line[256];
    std::snprintf(line, sizeof line, "goal estimate from %s at (%.1f, %.1f): %zu %s, parallax %.1f deg, "
                  "spread %.1f m at %.0f m; %s", source.c_str(), goal->x(), goal->y(), support,
                  source == "lidar" ? "LiDAR fixes" : "inlier views", evidence.parallax * 180.0 / M_PI,
                  evidence.sigma, evidence.range, why.c_str());
    NODELET_INFO("%s", line);
    auto e = boost::make_shared<std_msgs::String>();
    e->data = line;
    evidence_pub_.publish(e);
  }
  published_goal_ = goal;
  if (source != source_) {
    NODELET_INFO("goal estimate from %s: (%.1f, %.1f, %.1f) on %zu %s", source.c_str(), goal->x(),
                 goal->y(), goal->z(), support, source == "lidar" ? "agreeing LiDAR fixes" : "inlier views");
    source_ = source;
    auto s = boost::make_shared<std_msgs::String>();
    s->data = source;
    source_pub_.publish(s);
  }
  pose_pub_.publish(boost::make_shared<geometry_msgs::PoseStamped>(goalPose(header, *goal)));
  point_pub_.publish(boost::make_shared<geometry_msgs::PointStamped>(goalPoint(header, *goal)));
  spread_pub_.publish(boost::make_shared<geometry_msgs::PoseWithCovarianceStamped>(
      goalSpread(header, *goal, covariance)));
  marker_pub_.publish(boost::make_shared<visualization_msgs::Marker>(goalMarker(header, *goal, marker_diameter_)));
}

}  // namespace wildos_triangulation

PLUGINLIB_EXPORT_CLASS(wildos_triangulation::TriangulationNodelet, nodelet::Nodelet)
