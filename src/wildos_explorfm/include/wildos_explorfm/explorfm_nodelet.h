// ExploRFMNodelet: stage 2 of WildOS (paper Sec. IV-C, V-A). Synchronises the three
// cameras, runs ExploRFM on the latest set as one batch at ~rate, and publishes
// wildos_msgs/VisionMaps (T_vis, F_vis, S_vis for the query, camera poses from TF at the
// image stamp) for the scorer and the triangulation, plus overlays for rviz.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <boost/thread/recursive_mutex.hpp>
#include <dynamic_reconfigure/server.h>
#include <message_filters/pass_through.h>
#include <message_filters/sync_policies/approximate_time.h>
#include <message_filters/sync_policies/exact_time.h>
#include <message_filters/synchronizer.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/String.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "wildos_core/log_throttle.h"
#include "wildos_core/util/silence_watch.h"
#include "wildos_explorfm/ExplorfmConfig.h"
#include "wildos_explorfm/explorfm.h"
#include "wildos_explorfm/explorfm_reconfigure.h"
#include "wildos_explorfm/text_encoder.h"
#include "wildos_explorfm/trained_vocabulary.h"

namespace wildos_explorfm {

class ExploRFMNodelet : public nodelet::Nodelet {
 public:
  ExploRFMNodelet() = default;
  ~ExploRFMNodelet() override;

 private:
  using Image = sensor_msgs::Image;
  using SyncPolicy = message_filters::sync_policies::ApproximateTime<Image, Image, Image>;
  using ExactSyncPolicy = message_filters::sync_policies::ExactTime<Image, Image, Image>;

  void onInit() override;
  void onImage(size_t camera, const Image::ConstPtr& image);  // the stamp check, then the synchroniser
  void onImages(const Image::ConstPtr& a, const Image::ConstPtr& b, const Image::ConstPtr& c);
  void onInfo(size_t camera, const sensor_msgs::CameraInfo::ConstPtr& info);
  void onImageHeard(const std::string& camera, const ros::Time& stamp);
  void onQuery(const std_msgs::String::ConstPtr& query);
  void onTimer(const ros::TimerEvent&);
  void process(const std::vector<Image::ConstPtr>& images);
  void setQuery(const std::string& query);
  TrainedVocabulary trainedVocabulary(const std::vector<std::string>& names) const;
  bool logDue(const std::string& fault);  // one line per kind of fault and period
  // Live tuning: validated, applied from the next camera set, or refused with the values
  // in force sent back (config is what the server publishes).
  void startReconfigure(ros::NodeHandle& pnh);
  void onReconfigure(ExplorfmConfig& config, uint32_t level);

  std::unique_ptr<ExploRFM> model_;
  std::unique_ptr<TextEncoder> text_encoder_;
  TrainedVocabulary vocabulary_;  // empty: queries used as given
  std::string fixed_frame_;
  float tau_sim_ = 0.09f, tau_front_ = 0.6f;
  double rate_ = 1.4;

  double max_stamp_ahead_ = 60.0;  // [s] images stamped farther ahead of the clock are refused
  std::mutex mutex_;  // guards the members below
  ExploRFMTuning tuning_;  // rate, input size, tau_sim in force (tau_sim_ and rate_ follow it)
  std::vector<Image::ConstPtr> latest_;
  bool fresh_ = false;
  std::vector<sensor_msgs::CameraInfo::ConstPtr> infos_;
  std::string query_;
  std::vector<float> q_goal_;  // empty: no S_vis
  wildos::LogThrottle throttle_{5.0};
  // A silent camera stops the synchroniser (it hands on sets of all three) without a word.
  wildos::SilenceWatch camera_watch_{5.0};

  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::vector<ros::Subscriber> image_subs_;
  std::vector<std::unique_ptr<message_filters::PassThrough<Image>>> image_inputs_;  // the synchroniser's
  std::unique_ptr<message_filters::Synchronizer<SyncPolicy>> sync_;
  std::unique_ptr<message_filters::Synchronizer<ExactSyncPolicy>> exact_sync_;  // slop 0
  std::vector<ros::Subscriber> info_subs_;
  ros::Subscriber query_sub_;
  ros::Timer timer_;
  ros::Publisher maps_pub_, time_pub_;
  ros::Publisher compute_time_pub_;  // wildos_msgs/ComputeTime per camera set
  std::vector<ros::Publisher> overlay_pubs_;

  // dynamic_reconfigure (Explorfm.cfg): its own lock, taken before mutex_, never after.
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<ExplorfmConfig>> reconfigure_;
};

}  // namespace wildos_explorfm
