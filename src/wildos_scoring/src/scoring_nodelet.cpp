#include "wildos_scoring/scoring_nodelet.h"

#include <chrono>
#include <cmath>

#include <pluginlib/class_list_macros.hpp>
#include <std_msgs/Float64.h>
#include <visualization_msgs/MarkerArray.h>
#include <wildos_msgs/ComputeTime.h>
#include <wildos_msgs/ScoredNavGraph.h>

#include "wildos_core/util/compute_timer.h"
#include "wildos_core/util/refused_cameras.h"
#include "wildos_core/util/stamp_range.h"
#include "wildos_scoring/score_visualisation.h"
#include "wildos_scoring/vision_maps_conversion.h"

namespace wildos_scoring {
namespace {

constexpr double kThrottle = 5.0;  // [s] one line per kind of bad input per period
constexpr int kMaxOverlays = 8;

}  // namespace

void ScoringNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  wildos::ScoringParams& p = scoring_params_;
  double tau_trav = p.tau_trav, tau_front = p.tau_front, epsilon = p.epsilon,
         tau_front_trav = p.tau_front_trav, gap_tolerance = p.gap_tolerance;
  pnh.param("N_bins", p.n_bins, p.n_bins);
  pnh.param("d_score_max", p.d_score_max, p.d_score_max);
  pnh.param("tau_trav", tau_trav, tau_trav);
  pnh.param("tau_front", tau_front, tau_front);
  pnh.param("epsilon", epsilon, epsilon);
  pnh.param("tau_front_trav", tau_front_trav, tau_front_trav);
  pnh.param("gap_tolerance", gap_tolerance, gap_tolerance);
  pnh.param("downscale", p.downscale, p.downscale);
  pnh.param("footprint_radius", p.footprint_radius, p.footprint_radius);
  pnh.param("frontier_opening", frontier_opening_fraction_, frontier_opening_fraction_);
  p.tau_trav = static_cast<float>(tau_trav);
  p.tau_front = static_cast<float>(tau_front);
  p.epsilon = static_cast<float>(epsilon);
  p.tau_front_trav = static_cast<float>(tau_front_trav);
  p.gap_tolerance = static_cast<float>(gap_tolerance);
  wildos::FrontierScoreMemoryParams m;
  m.n_bins = p.n_bins;
  double s_def = m.s_def;
  pnh.param("s_def", s_def, s_def);
  m.s_def = static_cast<float>(s_def);
  pnh.param("s_def_sigma_deg", m.s_def_sigma_deg, m.s_def_sigma_deg);
  pnh.param("r_removed", m.r_removed, m.r_removed);
  pnh.param("keep_left_frontiers", m.keep_left_frontiers, m.keep_left_frontiers);
  pnh.param("fuse_views", m.fuse_views, m.fuse_views);
  pnh.param("inherit_radius", m.inherit_radius, m.inherit_radius);
  pnh.param("node_height", node_height_, node_height_);
  pnh.param("max_vision_age", max_vision_age_, max_vision_age_);
  double clock_jump_tolerance = 1.0;
  pnh.param("clock_jump_tolerance", clock_jump_tolerance, clock_jump_tolerance);
  double camera_silence_timeout = 5.0;
  pnh.param("camera_silence_timeout", camera_silence_timeout, camera_silence_timeout);
  try {
    wildos::validateScoringParams(p);
    // The kernel in pixels is known only with the image width (scoreFrontiers).
    if (!(frontier_opening_fraction_ >= 0.0 && frontier_opening_fraction_ < 1.0))
      throw std::invalid_argument("frontier_opening must be a fraction of the image width in [0, 1)");
    stamp_gate_ = std::make_unique<VisionStampGate>(clock_jump_tolerance);
    camera_watch_ = std::make_unique<wildos::SilenceWatch>(camera_silence_timeout);
    memory_ = std::make_unique<wildos::FrontierScoreMemory>(m);
  } catch (const std::invalid_argument& e) {
    NODELET_FATAL("scoring parameters refused (%s); this nodelet will not score", e.what());
    return;
  }
  NODELET_INFO("scoring: N_bins %d, d_score_max %.1f m, tau_trav %.2f, tau_front %.2f, s_def %.2f, "
               "MCIP downscale %.2f", p.n_bins, p.d_score_max, p.tau_trav, p.tau_front, m.s_def, p.downscale);
  tuning_ = {tau_trav, tau_front, p.d_score_max, s_def};
  startReconfigure(pnh);

  scored_pub_ = nh.advertise<wildos_msgs::ScoredNavGraph>("scored_nav_graph", 1);
  marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("scoring/markers", 1);
  time_pub_ = nh.advertise<std_msgs::Float64>("scoring/time_ms", 10);
  compute_time_pub_ = pnh.advertise<wildos_msgs::ComputeTime>("compute_time", 10);  // per message, every stage
  for (int i = 0; i < kMaxOverlays; ++i)
    overlay_pubs_.push_back(nh.advertise<sensor_msgs::Image>("scoring/overlay_" + std::to_string(i), 1));
  vision_sub_ = nh.subscribe("vision_maps", 1, &ScoringNodelet::onVisionMaps, this);
  status_sub_ = nh.subscribe("planner_status", 1, &ScoringNodelet::onPlannerStatus, this);
  graph_sub_ = nh.subscribe("nav_graph", 1, &ScoringNodelet::onGraph, this);
}

void ScoringNodelet::startReconfigure(ros::NodeHandle& pnh) {
  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<ScoringConfig>>(reconfigure_mutex_, pnh);
  // The server starts from the rosparams and Scoring.cfg's defaults for any missing: tell it
  // the values in force first, so that its first callback changes nothing.
  ScoringConfig config = ScoringConfig::__getDefault__();
  config.tau_trav = tuning_.tau_trav;
  config.tau_front = tuning_.tau_front;
  config.d_score_max = tuning_.d_score_max;
  config.s_def = tuning_.s_def;
  reconfigure_->updateConfig(config);
  reconfigure_->setCallback([this](auto& config, uint32_t level) { onReconfigure(config, level); });
}

void ScoringNodelet::onReconfigure(ScoringConfig& config, uint32_t) {
  std::lock_guard<std::mutex> lock(mutex_);
  const wildos::ScoringTuning now = tuning_;
  wildos::ScoringTuning wanted;
  wanted.tau_trav = config.tau_trav;
  wanted.tau_front = config.tau_front;
  wanted.d_score_max = config.d_score_max;
  wanted.s_def = config.s_def;
  const wildos::ReconfigureChanges changed = wildos::changes(now, wanted);
  if (changed.empty()) return;
  try {
    const wildos::TunedScoringParams tuned = wildos::tunedScoringParams(scoring_params_, memory_->params(), wanted);
    memory_->setParams(tuned.memory);  // the scores are kept
    scoring_params_ = tuned.scoring;
    scorer_.reset();  // made again with them for the next vision maps
  } catch (const std::invalid_argument& e) {
    NODELET_ERROR("reconfigure refused (%s): %s; keeping the values in force", changed.str().c_str(), e.what());
    config.tau_trav = now.tau_trav;  // the server publishes (and rqt shows) what is left in config
    config.tau_front = now.tau_front;
    config.d_score_max = now.d_score_max;
    config.s_def = now.s_def;
    return;
  }
  tuning_ = wanted;
  NODELET_INFO("reconfigured: %s (from the next graph)", changed.str().c_str());
}

void ScoringNodelet::onVisionMaps(const wildos_msgs::VisionMaps::ConstPtr& maps) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!wildos::stampUsable(maps->header.stamp.sec)) {
    if (throttle_.due("vision stamp"))
      NODELET_ERROR("vision maps stamped %u s, past 2038 (ROS durations overflow); skipping them",
                    maps->header.stamp.sec);
    return;
  }
  vision_ = maps;
  if (!camera_watch_) return;
  // A camera missing from the maps is scored without, quietly: say so, once each way.
  std::vector<std::string> names;
  for (size_t i = 0; i < maps->cameras.size(); ++i) {
    const std::string& frame = maps->cameras[i].camera_info.header.frame_id;
    names.push_back(frame.empty() ? "camera " + std::to_string(i) : frame);
  }
  for (const wildos::SilenceWatch::Event& e : camera_watch_->heard(names, maps->header.stamp.toSec())) {
    if (e.silent)
      NODELET_WARN("camera %s: missing from the vision maps for %.1f s (the camera or its model silent?); "
                   "scoring with the other cameras", e.name.c_str(), e.gap);
    else
      NODELET_INFO("camera %s: back in the vision maps after %.1f s", e.name.c_str(), e.gap);
  }
}

// Frontier nodes the planner gave up on: the authors score frontiers near them 0.
void ScoringNodelet::onPlannerStatus(const wildos_msgs::PlannerStatus::ConstPtr& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!memory_) return;
  for (uint32_t id : status->blacklisted) {
    const auto at = frontier_positions_.find(id);
    if (at == frontier_positions_.end() || !removed_.insert(id).second) continue;
    memory_->addRemovedFrontier(at->second);
  }
}

std::vector<wildos::NodeScore> ScoringNodelet::scoreFrontiers(
    const wildos_msgs::NavGraph& graph, const std::vector<wildos::FrontierNode>& frontiers,
    const Eigen::Vector3d& robot) {
  std::vector<wildos::NodeScore> fresh(frontiers.size());
  if (!vision_) return fresh;
  const double last = stamp_gate_->lastUsed();
  switch (stamp_gate_->check(vision_->header.stamp.toSec())) {
    case VisionStampGate::Verdict::kSeen:
      return fresh;  // nothing new seen
    case VisionStampGate::Verdict::kClockJumped:
      if (throttle_.due("clock jump"))
        NODELET_WARN("vision maps stamped %.1f s, %.1f s before the last used: the clock jumped back (a bag "
                     "loop or a restart); scoring carries on from them", vision_->header.stamp.toSec(),
                     last - vision_->header.stamp.toSec());
      break;
    case VisionStampGate::Verdict::kNew:
      break;
  }
  // In seconds, not ros::Duration: a graph stamp past 2038 would overflow it and throw.
  const double age = graph.header.stamp.toSec() - vision_->header.stamp.toSec();
  if (age > max_vision_age_) {
    NODELET_WARN_THROTTLE(kThrottle, "vision maps are %.1f s older than the graph (max_vision_age "
                          "%.1f s); not scoring with them", age, max_vision_age_);
    return fresh;
  }
  if (vision_->header.frame_id != graph.header.frame_id) {
    NODELET_ERROR_THROTTLE(kThrottle, "vision maps in frame '%s', the graph in '%s'; not scoring",
                           vision_->header.frame_id.c_str(), graph.header.frame_id.c_str());
    return fresh;
  }
  stamp_gate_->markUsed(vision_->header.stamp.toSec());
  std::vector<std::string> errors;
  const std::vector<CameraMaps> maps = toCameraMaps(*vision_, errors);
  // One line naming every camera refused and why, throttled as one kind of fault.
  if (!errors.empty() && throttle_.due("vision maps refused"))
    NODELET_ERROR("vision maps: %s; scoring with the other cameras",
                  wildos::refusedCameras(errors, vision_->cameras.size()).c_str());
  if (maps.empty()) return fresh;
  // The opening kernel is a fraction of the image width: build the scorer for it.
  if (!scorer_ || scorer_width_ != maps.front().camera.width()) {
    wildos::ScoringParams p = scoring_params_;
    const int width = maps.front().camera.width();
    p.frontier_opening = static_cast<int>(std::lround(frontier_opening_fraction_ * width));
    try {
      scorer_ = std::make_unique<wildos::FrontierScorer>(p);
      scorer_width_ = width;
    } catch (const std::invalid_argument& e) {  // e.g. the opening too wide for these images
      scorer_.reset();
      if (throttle_.due("scorer"))
        NODELET_ERROR("cannot score %d px wide images (frontier_opening %.3f: %d px): %s; keeping the scores",
                      width, frontier_opening_fraction_, p.frontier_opening, e.what());
      return fresh;
    }
  }
  // Only the nodes Algorithm 8 would update (new, or the robot is closer than when
  // they were last scored) go to the scorer.
  std::vector<wildos::FrontierNode> asked;
  std::vector<size_t> where;
  for (size_t i = 0; i < frontiers.size(); ++i) {
    if (!memory_->wantsScore(frontiers[i], robot)) continue;
    asked.push_back(frontiers[i]);
    where.push_back(i);
  }
  if (asked.empty()) return fresh;
  try {
    std::vector<wildos::NodeScore> answers = scorer_->score(toCameraFrames(maps), asked, robot);
    for (size_t j = 0; j < answers.size(); ++j) fresh[where[j]] = std::move(answers[j]);
  } catch (const std::invalid_argument& e) {
    NODELET_ERROR_THROTTLE(kThrottle, "cannot score these vision maps (%s); keeping the scores", e.what());
  }
  return fresh;
}

void ScoringNodelet::onGraph(const wildos_msgs::NavGraph::ConstPtr& graph) {
  const wildos::ComputeTimer timer;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!memory_) return;
  const auto t0 = std::chrono::steady_clock::now();
  const Eigen::Vector3d robot(graph->robot_position.x, graph->robot_position.y,
                              graph->robot_position.z);
  if (!robot.allFinite()) {
    NODELET_ERROR_THROTTLE(kThrottle, "the graph's robot position is not finite; not scoring it");
    return;
  }
  const std::vector<wildos::FrontierNode> frontiers = frontierNodes(*graph, robot.z() + node_height_);
  const std::vector<wildos::NodeScore> fresh = scoreFrontiers(*graph, frontiers, robot);
  try {
    memory_->update(frontiers, fresh, robot);
  } catch (const std::invalid_argument& e) {
    NODELET_ERROR_THROTTLE(kThrottle, "malformed graph for scoring (%s); keeping the scores", e.what());
    return;
  }
  frontier_positions_.clear();
  for (const wildos::FrontierNode& f : frontiers) frontier_positions_[f.id] = f.position.head<2>();
  if (vision_ && stamp_gate_->used(vision_->header.stamp.toSec())) publishVisualisation(*graph, frontiers);

  wildos_msgs::ScoredNavGraphPtr out(new wildos_msgs::ScoredNavGraph);
  out->graph = *graph;
  out->n_bins = static_cast<uint32_t>(scoring_params_.n_bins);
  out->scores.reserve(frontiers.size());
  for (const wildos::FrontierNode& f : frontiers) {
    const wildos::FrontierScoreMemory::Entry* e = memory_->find(f.id);
    if (!e) continue;
    wildos_msgs::FrontierNodeScores s;
    s.node_id = f.id;
    s.scores = e->scores;
    s.distance = e->D;
    out->scores.push_back(std::move(s));
  }
  scored_pub_.publish(out);
  std_msgs::Float64 ms;
  ms.data = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  time_pub_.publish(ms);
  compute_time_pub_.publish(
      wildos::computeTimeMsg<wildos_msgs::ComputeTime>("scoring", graph->header.stamp, timer.elapsed()));
  if (marker_pub_.getNumSubscribers() > 0) {
    std::vector<ScoredNode> rings;
    for (const auto& s : out->scores) {
      const auto at = frontier_positions_.find(s.node_id);
      rings.push_back({Eigen::Vector3d(at->second.x(), at->second.y(), robot.z()), s.scores});
    }
    visualization_msgs::MarkerArray markers;
    markers.markers.push_back(scoreRings(graph->header, rings));
    marker_pub_.publish(markers);
  }
}

void ScoringNodelet::publishVisualisation(const wildos_msgs::NavGraph& graph,
                                          const std::vector<wildos::FrontierNode>& frontiers) {
  bool wanted = false;
  for (const ros::Publisher& p : overlay_pubs_) wanted = wanted || p.getNumSubscribers() > 0;
  if (!wanted || !vision_) return;
  std::vector<std::string> errors;
  const std::vector<CameraMaps> maps = toCameraMaps(*vision_, errors);
  std::vector<ScoredNode> nodes;
  for (const wildos::FrontierNode& f : frontiers) {
    const wildos::FrontierScoreMemory::Entry* e = memory_->find(f.id);
    nodes.push_back({f.position, e ? e->scores : std::vector<float>()});
  }
  for (size_t i = 0; i < maps.size() && i < overlay_pubs_.size(); ++i) {
    if (overlay_pubs_[i].getNumSubscribers() == 0) continue;
    std_msgs::Header header = graph.header;
    header.frame_id = maps[i].frame;
    overlay_pubs_[i].publish(visionOverlay(header, maps[i], nodes, scoring_params_.tau_front));
  }
}

}  // namespace wildos_scoring

PLUGINLIB_EXPORT_CLASS(wildos_scoring::ScoringNodelet, nodelet::Nodelet)
