// ScoringNodelet: stage 4 of WildOS (paper Sec. IV-E, Algorithm 8). On each
// navigation graph it scores the frontier nodes the robot now sees better than
// before in N_bins goal headings from the latest vision maps (ExploRFM or the
// simulator's oracle), keeps S_t and D_t per node (FrontierScoreMemory) and
// publishes the scored graph — stamped like the graph, so that a lockstep
// simulator and the planner see one answer per local map.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <set>

#include <boost/thread/recursive_mutex.hpp>
#include <dynamic_reconfigure/server.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <wildos_msgs/NavGraph.h>
#include <wildos_msgs/PlannerStatus.h>
#include <wildos_msgs/VisionMaps.h>

#include "wildos_core/log_throttle.h"
#include "wildos_core/scoring/frontier_score_memory.h"
#include "wildos_core/scoring/frontier_scorer.h"
#include "wildos_core/scoring/scoring_reconfigure.h"
#include "wildos_core/util/silence_watch.h"
#include "wildos_scoring/ScoringConfig.h"
#include "wildos_scoring/vision_stamp_gate.h"

namespace wildos_scoring {

class ScoringNodelet : public nodelet::Nodelet {
 public:
  void onInit() override;

 private:
  void onGraph(const wildos_msgs::NavGraph::ConstPtr& graph);
  void onVisionMaps(const wildos_msgs::VisionMaps::ConstPtr& maps);
  void onPlannerStatus(const wildos_msgs::PlannerStatus::ConstPtr& status);
  // Scores from the vision maps when they are new and fresh; empty answers otherwise.
  std::vector<wildos::NodeScore> scoreFrontiers(const wildos_msgs::NavGraph& graph,
                                                const std::vector<wildos::FrontierNode>& frontiers,
                                                const Eigen::Vector3d& robot);
  // Live tuning: validated, applied from the next graph, or refused with the values in
  // force sent back (config is what the server publishes).
  void startReconfigure(ros::NodeHandle& pnh);
  void onReconfigure(ScoringConfig& config, uint32_t level);
  void publishVisualisation(const wildos_msgs::NavGraph& graph,
                            const std::vector<wildos::FrontierNode>& frontiers);

  wildos::ScoringParams scoring_params_;
  double frontier_opening_fraction_ = 0.021;
  std::unique_ptr<wildos::FrontierScorer> scorer_;  // for scorer_width_ wide images
  int scorer_width_ = 0;
  std::unique_ptr<wildos::FrontierScoreMemory> memory_;
  double node_height_ = 0.0, max_vision_age_ = 2.0;

  std::mutex mutex_;
  wildos_msgs::VisionMaps::ConstPtr vision_;  // the latest vision maps
  std::unique_ptr<VisionStampGate> stamp_gate_;  // which vision maps are new
  std::unique_ptr<wildos::SilenceWatch> camera_watch_;  // cameras missing from the vision maps
  wildos::LogThrottle throttle_{5.0};         // one line per kind of fault and period
  std::set<uint32_t> removed_;                // blacklisted frontier nodes already removed
  std::map<uint32_t, Eigen::Vector2d> frontier_positions_;  // of the last graph, for removals

  ros::Subscriber graph_sub_, vision_sub_, status_sub_;
  ros::Publisher scored_pub_, marker_pub_, time_pub_;
  ros::Publisher compute_time_pub_;  // wildos_msgs/ComputeTime per graph scored
  std::vector<ros::Publisher> overlay_pubs_;

  // dynamic_reconfigure (Scoring.cfg): its own lock, taken before mutex_, never after.
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<ScoringConfig>> reconfigure_;
  wildos::ScoringTuning tuning_;  // in force, as given (doubles: the params hold floats)
};

}  // namespace wildos_scoring
