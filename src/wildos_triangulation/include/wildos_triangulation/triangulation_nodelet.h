// TriangulationNodelet: the goal triangulation stage of WildOS (paper Sec. IV-D,
// Algorithms 6-7). Feeds the object masks of the vision maps to GoalTriangulator,
// replaces the estimate by a LiDAR fix once the object is inside LiDAR range, and
// publishes the goal the planner drives to (goal_estimate) with its spread and
// the rviz views. Resets on a new query and on ~reset, and when cameras close to the
// published goal see no object mask (EstimateConfirmation): a mask on the wrong thing.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <boost/thread/recursive_mutex.hpp>
#include <dynamic_reconfigure/server.h>
#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <wildos_msgs/MemoryViews.h>
#include <wildos_msgs/VisionMaps.h>

#include "wildos_core/triangulation/estimate_confirmation.h"
#include "wildos_core/triangulation/estimate_gate.h"
#include "wildos_core/triangulation/goal_triangulator.h"
#include "wildos_core/triangulation/triangulation_reconfigure.h"
#include "wildos_triangulation/TriangulationConfig.h"
#include "wildos_triangulation/lidar_fix_consensus.h"
#include "wildos_core/log_throttle.h"
#include "wildos_triangulation/view_conversion.h"

namespace wildos_triangulation {

class TriangulationNodelet : public nodelet::Nodelet {
 public:
  void onInit() override;

 private:
  void onVisionMaps(const wildos_msgs::VisionMaps::ConstPtr& msg);
  // The visual memory's rays for a query, taken as views (triangulation_memory.cpp).
  void onMemoryViews(const wildos_msgs::MemoryViews::ConstPtr& msg);
  // The planner gave a goal up: no goal near it is published again (for this query).
  void onGoalGivenUp(const geometry_msgs::PointStamped::ConstPtr& place);
  void onPriorGoal(const geometry_msgs::PoseStamped::ConstPtr& g0);
  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& cloud);
  bool onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  // Live tuning: validated, applied from the next vision maps (the views are kept), or
  // refused with the values in force sent back (config is what the server publishes).
  void startReconfigure(ros::NodeHandle& pnh);
  void onReconfigure(TriangulationConfig& config, uint32_t level);
  void resetLocked(const std::string& why);
  // Adds the views; true when one was kept.
  bool triangulate(const std::vector<MaskedView>& views, double stamp);
  // One LiDAR fix from the view with the most points in its mask, when one was made.
  std::optional<Eigen::Vector3d> localiseWithLidar(const std::vector<MaskedView>& views,
                                                   const ros::Time& stamp);
  // The published goal against every camera of this set (empty masks too); resets
  // the triangulation when it is rejected. A LiDAR fix near the goal confirms it.
  void confirmEstimate(const std::vector<MaskedView>& cameras,
                       const std::optional<Eigen::Vector3d>& lidar_fix);
  void publish(const std_msgs::Header& header);
  // The evidence of an estimate with this covariance (a LiDAR consensus or the rays').
  wildos::EstimateEvidence evidenceOf(const Eigen::Vector3d& goal, const Eigen::Matrix3d& covariance,
                                      size_t support, bool lidar) const;

  std::unique_ptr<wildos::GoalTriangulator> triangulator_;
  LidarFixConsensus lidar_;
  std::unique_ptr<wildos::EstimateConfirmation> confirmation_;  // none: confirm_misses 0
  bool confirm_lidar_goals_ = false;  // also forget LiDAR-localised goals for missing masks
  std::string fixed_frame_ = "map";
  int min_inlier_views_ = 3;
  std::optional<wildos::EstimateGate> gate_;  // plausibility and switching on evidence
  double camera_height_ = 0.7;                 // [m] the cameras above the ground
  int mask_threshold_ = 128;
  double max_cloud_age_ = 0.5;
  int display_particles_ = 20000;
  double marker_diameter_ = 1.0;

  std::mutex mutex_;
  std::optional<std::string> query_;           // of the last vision maps
  sensor_msgs::PointCloud2::ConstPtr cloud_;   // the latest, transformed when needed
  std::string source_;                         // what the published goal came from
  bool from_memory_ = false;                   // the views so far came from the visual memory
  std::optional<Eigen::Vector3d> published_goal_;  // the last one, until a reset
  std::optional<wildos::EstimateEvidence> published_evidence_;
  wildos::LogThrottle throttle_{5.0};          // ~log_period; per kind of refused input

  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Subscriber vision_sub_, cloud_sub_, given_up_sub_, prior_sub_, memory_sub_;
  std::optional<Eigen::Vector2d> prior_goal_;  // g0, a goal the first estimate must beat
  ros::Publisher pose_pub_, point_pub_, spread_pub_, particles_pub_, marker_pub_, source_pub_,
      evidence_pub_, time_pub_;
  ros::Publisher compute_time_pub_;  // wildos_msgs/ComputeTime per vision maps handled
  ros::ServiceServer reset_srv_;

  // dynamic_reconfigure (Triangulation.cfg): its own lock, taken before mutex_, never after.
  wildos::EstimateConfirmationParams confirm_params_;  // in force, also while confirm_misses is 0
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<TriangulationConfig>> reconfigure_;
};

}  // namespace wildos_triangulation
