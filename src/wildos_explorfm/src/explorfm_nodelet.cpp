#include "wildos_explorfm/explorfm_nodelet.h"

#include <algorithm>
#include <chrono>

#include <geometry_msgs/TransformStamped.h>
#include <pluginlib/class_list_macros.hpp>
#include <std_msgs/Float64.h>
#include <wildos_msgs/ComputeTime.h>
#include <wildos_msgs/VisionMaps.h>

#include "wildos_core/util/stamp_range.h"
#include "wildos_explorfm/image_conversion.h"
#include "wildos_explorfm/similarity.h"
#include "wildos_explorfm/vision_visualisation.h"
#include "wildos_core/util/compute_timer.h"

namespace wildos_explorfm {
namespace {

constexpr double kThrottle = 5.0;  // [s] one line per kind of bad input per period
constexpr size_t kCameras = 3;     // the synchroniser's arity (paper: left, front, right)

}  // namespace

ExploRFMNodelet::~ExploRFMNodelet() = default;

void ExploRFMNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  ExploRFMParams p;
  std::vector<std::string> cameras{"camera_left", "camera_front", "camera_right"};
  double slop = 0.1, tau_sim = -1.0, tau_front = tau_front_;
  int queue_size = 3, input_width = 0, input_height = 0;
  std::string encoder_type = "table", encoder_path, query;
  pnh.param("model_path", p.model_path, p.model_path);
  pnh.param("num_threads", p.num_threads, p.num_threads);
  pnh.param("device", p.device, p.device);
  pnh.param("input_width", input_width, input_width);
  pnh.param("input_height", input_height, input_height);
  pnh.param("check_ranges", p.check_ranges, p.check_ranges);
  pnh.param("cameras", cameras, cameras);
  pnh.param("slop", slop, slop);
  pnh.param("queue_size", queue_size, queue_size);
  pnh.param("rate", rate_, rate_);
  pnh.param("max_stamp_ahead", max_stamp_ahead_, max_stamp_ahead_);
  pnh.param("fixed_frame", fixed_frame_, std::string("map"));
  pnh.param("tau_sim", tau_sim, tau_sim);
  pnh.param("tau_front", tau_front, tau_front);
  pnh.param("text_encoder", encoder_type, encoder_type);
  pnh.param("text_encoder_path", encoder_path, encoder_path);
  pnh.param("query", query, query);
  bool read_as_trained_names = true;
  pnh.param("read_as_trained_names", read_as_trained_names, read_as_trained_names);
  p.input_size = cv::Size(input_width, input_height);
  tau_front_ = static_cast<float>(tau_front);
  if (cameras.size() != kCameras) {
    NODELET_FATAL("~cameras needs %zu camera namespaces, got %zu; ExploRFM will not run", kCameras, cameras.size());
    return;
  }
  try {
    model_ = std::make_unique<ExploRFM>(p);
  } catch (const std::exception& e) {  // ExploRFMError, or bad_alloc from a huge model
    NODELET_FATAL("ExploRFM model refused: %s. This nodelet publishes nothing.", e.what());
    return;
  }
  const ModelInfo& info = model_->info();
  tuning_ = {rate_, input_width, input_height, tau_sim};
  tau_sim_ = effectiveTauSim(tuning_, info.tau_sim);  // < 0: the model's calibration
  if (!encoder_path.empty()) {
    try {
      text_encoder_ = makeTextEncoder(encoder_type, encoder_path);
      model_->checkTextSpace(text_encoder_->space(), text_encoder_->dim());
    } catch (const std::exception& e) {
      NODELET_ERROR("text encoder refused: %s. Vision maps go out without object masks.", e.what());
      text_encoder_.reset();
    }
  }
  if (text_encoder_ && read_as_trained_names) vocabulary_ = trainedVocabulary(info.trained_names);
  NODELET_INFO("ExploRFM: %s (backbone %s, stride %d, D %d, text space %s) on %s; rate %.2f Hz, slop %.3f s, "
               "tau_sim %.3f, text encoder %s, queries read as %zu trained names", p.model_path.c_str(),
               info.backbone.c_str(), info.stride, info.text_dim, info.text_space.c_str(),
               model_->deviceName().c_str(), rate_, slop, tau_sim_, text_encoder_ ? encoder_type.c_str() : "none",
               vocabulary_.size());

  tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
  maps_pub_ = nh.advertise<wildos_msgs::VisionMaps>("vision_maps", 1);
  time_pub_ = nh.advertise<std_msgs::Float64>("explorfm/time_ms", 10);
  compute_time_pub_ = pnh.advertise<wildos_msgs::ComputeTime>("compute_time", 10);  // per message, every stage
  infos_.resize(kCameras);
  for (size_t i = 0; i < kCameras; ++i) {
    image_inputs_.push_back(std::make_unique<message_filters::PassThrough<Image>>());
    image_subs_.push_back(nh.subscribe<Image>(cameras[i] + "/image_raw", static_cast<uint32_t>(std::max(1, queue_size)),
                                              [this, i, name = cameras[i]](const Image::ConstPtr& m) {
                                                onImageHeard(name, m->header.stamp);
                                                onImage(i, m);
                                              }));
    info_subs_.push_back(nh.subscribe<sensor_msgs::CameraInfo>(
        cameras[i] + "/camera_info", 1, [this, i](const sensor_msgs::CameraInfo::ConstPtr& m) { onInfo(i, m); }));
    overlay_pubs_.push_back(nh.advertise<Image>("explorfm/" + cameras[i] + "/overlay", 1));
  }
  // slop 0: cameras stamped alike (a simulator, a hardware trigger). ExactTime hands a set
  // on as soon as it is complete; ApproximateTime may hold it until later images arrive.
  if (slop <= 0.0) {
    exact_sync_ = std::make_unique<message_filters::Synchronizer<ExactSyncPolicy>>(
        ExactSyncPolicy(queue_size), *image_inputs_[0], *image_inputs_[1], *image_inputs_[2]);
    exact_sync_->registerCallback(&ExploRFMNodelet::onImages, this);
  } else {
    sync_ = std::make_unique<message_filters::Synchronizer<SyncPolicy>>(SyncPolicy(queue_size), *image_inputs_[0],
                                                                        *image_inputs_[1], *image_inputs_[2]);
    sync_->getPolicy()->setMaxIntervalDuration(ros::Duration(slop));
    sync_->registerCallback(&ExploRFMNodelet::onImages, this);
  }
  query_sub_ = nh.subscribe("query", 1, &ExploRFMNodelet::onQuery, this);
  if (!query.empty()) setQuery(query);
  // rate <= 0: every synchronised set, as it comes (no clock involved).
  if (rate_ > 0.0) timer_ = nh.createTimer(ros::Duration(1.0 / rate_), &ExploRFMNodelet::onTimer, this);
  startReconfigure(pnh);
}

void ExploRFMNodelet::startReconfigure(ros::NodeHandle& pnh) {
  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<ExplorfmConfig>>(reconfigure_mutex_, pnh);
  // The server starts from the rosparams and Explorfm.cfg's defaults for any missing: tell it
  // the values in force first, so that its first callback changes nothing.
  ExplorfmConfig config = ExplorfmConfig::__getDefault__();
  config.rate = tuning_.rate;
  config.input_width = tuning_.input_width;
  config.input_height = tuning_.input_height;
  config.tau_sim = tuning_.tau_sim;
  reconfigure_->updateConfig(config);
  reconfigure_->setCallback([this](auto& config, uint32_t level) { onReconfigure(config, level); });
}

void ExploRFMNodelet::onReconfigure(ExplorfmConfig& config, uint32_t) {
  std::lock_guard<std::mutex> lock(mutex_);
  const ExploRFMTuning wanted{config.rate, config.input_width, config.input_height, config.tau_sim};
  const wildos::ReconfigureChanges changed = changes(tuning_, wanted);
  if (changed.empty()) return;
  try {
    validate(wanted, model_->info().stride);
  } catch (const std::invalid_argument& e) {
    NODELET_ERROR("reconfigure refused (%s): %s; keeping the values in force", changed.str().c_str(), e.what());
    config.rate = tuning_.rate;  // the server publishes (and rqt shows) what is left in config
    config.input_width = tuning_.input_width;
    config.input_height = tuning_.input_height;
    config.tau_sim = tuning_.tau_sim;
    return;
  }
  if (wanted.rate > 0.0 && timer_.isValid()) {
    timer_.setPeriod(ros::Duration(1.0 / wanted.rate));
    timer_.start();
  } else if (wanted.rate > 0.0) {
    timer_ = getNodeHandle().createTimer(ros::Duration(1.0 / wanted.rate), &ExploRFMNodelet::onTimer, this);
  } else {
    timer_.stop();  // every set, as it comes
  }
  rate_ = wanted.rate;
  tau_sim_ = effectiveTauSim(wanted, model_->info().tau_sim);
  tuning_ = wanted;  // the input size reaches the model in process()
  NODELET_INFO("reconfigured: %s (from the next camera set; S_vis threshold %.3f)", changed.str().c_str(), tau_sim_);
}

// The model's trained names in the text encoder's space; a name the encoder cannot embed
// (a table without it) is left out with a warning.
TrainedVocabulary ExploRFMNodelet::trainedVocabulary(const std::vector<std::string>& names) const {
  std::vector<std::string> kept;
  std::vector<std::vector<float>> embeddings;
  for (const auto& n : names) {
    try {
      embeddings.push_back(text_encoder_->encode(n));
      kept.push_back(n);
    } catch (const std::exception& e) {
      NODELET_WARN("trained name '%s' left out of the query reading: %s", n.c_str(), e.what());
    }
  }
  try {
    return TrainedVocabulary(kept, embeddings);
  } catch (const std::invalid_argument& e) {
    NODELET_ERROR("queries are used as given: the trained names are unusable (%s)", e.what());
    return {};
  }
}

bool ExploRFMNodelet::logDue(const std::string& fault) {
  std::lock_guard<std::mutex> lock(mutex_);  // the synchroniser may call from several threads
  return throttle_.due(fault);
}

void ExploRFMNodelet::onInfo(size_t camera, const sensor_msgs::CameraInfo::ConstPtr& info) {
  std::lock_guard<std::mutex> lock(mutex_);
  infos_[camera] = info;
}

void ExploRFMNodelet::onImageHeard(const std::string& camera, const ros::Time& stamp) {
  std::vector<wildos::SilenceWatch::Event> events;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    events = camera_watch_.heard({camera}, stamp.toSec());
  }
  for (const wildos::SilenceWatch::Event& e : events) {
    if (e.silent)
      NODELET_WARN("camera %s: no image for %.1f s while the others come; no vision maps until it is back "
                   "(a set needs every camera)", e.name.c_str(), e.gap);
    else
      NODELET_INFO("camera %s: images back after %.1f s", e.name.c_str(), e.gap);
  }
}

void ExploRFMNodelet::onQuery(const std_msgs::String::ConstPtr& query) { setQuery(query->data); }

// The query is embedded once per change, not once per frame.
void ExploRFMNodelet::setQuery(const std::string& query) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (query == query_) return;
  query_ = query;
  q_goal_.clear();
  if (query.empty()) return;
  if (!text_encoder_) {
    NODELET_ERROR("query '%s' but no usable text encoder (~text_encoder_path); no object masks", query.c_str());
    return;
  }
  try {
    const TrainedVocabulary::Reading r = vocabulary_.read(text_encoder_->encode(query));
    q_goal_ = r.embedding;
    if (!r.name.empty() && normalisePhrase(r.name) != normalisePhrase(query))
      NODELET_INFO("query '%s' read as the trained name '%s' (cosine %.2f; %.2f with the next name)",
                   query.c_str(), r.name.c_str(), r.cosine, r.second_cosine);
    else
      NODELET_INFO("query '%s' embedded (D = %zu)", query.c_str(), q_goal_.size());
  } catch (const std::exception& e) {
    NODELET_ERROR("query '%s' cannot be embedded: %s; no object masks", query.c_str(), e.what());
  }
}

// The synchronisers subtract stamps: one past 2038 would throw from inside them.
void ExploRFMNodelet::onImage(size_t camera, const Image::ConstPtr& image) {
  if (!wildos::stampUsable(image->header.stamp.sec)) {
    if (logDue("stamp"))
      NODELET_ERROR("camera %zu (%s): image stamp %u s is past 2038, where ROS durations overflow; skipping it",
                    camera, image->header.frame_id.c_str(), image->header.stamp.sec);
    return;
  }
  // One image from the far future would hold the synchroniser's sets back for good: it
  // waits for the other cameras to pass that stamp (the fuzzer's stack stopped answering).
  const double now = ros::Time::now().toSec();
  if (wildos::stampFarAhead(image->header.stamp.toSec(), now, max_stamp_ahead_)) {
    if (logDue("stamp ahead"))
      NODELET_ERROR("camera %zu (%s): image stamped %.0f s ahead of the clock (~max_stamp_ahead %.0f s); "
                    "skipping it", camera, image->header.frame_id.c_str(), image->header.stamp.toSec() - now,
                    max_stamp_ahead_);
    return;
  }
  image_inputs_[camera]->add(image);
}

void ExploRFMNodelet::onImages(const Image::ConstPtr& a, const Image::ConstPtr& b, const Image::ConstPtr& c) {
  std::vector<Image::ConstPtr> set{a, b, c};
  {
    std::lock_guard<std::mutex> lock(mutex_);  // rate_ changes with a reconfiguration
    if (rate_ > 0.0) {
      latest_ = std::move(set);
      fresh_ = true;
      return;
    }
  }
  process(set);
}

void ExploRFMNodelet::onTimer(const ros::TimerEvent&) {
  std::vector<Image::ConstPtr> set;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!fresh_) return;
    fresh_ = false;
    set = latest_;
  }
  process(set);
}

void ExploRFMNodelet::process(const std::vector<Image::ConstPtr>& images) {
  const wildos::ComputeTimer timer;
  std::vector<sensor_msgs::CameraInfo::ConstPtr> infos;
  std::vector<float> q_goal;
  std::string query;
  float tau_sim = 0.0f;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    infos = infos_;
    q_goal = q_goal_;
    query = query_;
    tau_sim = tau_sim_;
    if (model_->inputSize() != inputSize(tuning_)) model_->setInputSize(inputSize(tuning_));
  }
  std::vector<cv::Mat> rgb(images.size());
  auto msg = boost::make_shared<wildos_msgs::VisionMaps>();
  msg->header.stamp = images.front()->header.stamp;
  msg->header.frame_id = fixed_frame_;
  msg->query = q_goal.empty() ? "" : query;
  msg->cameras.resize(images.size());
  for (size_t i = 0; i < images.size(); ++i) {
    const Image& img = *images[i];
    std::string error;
    if (!toRgb(img, rgb[i], error)) {
      NODELET_ERROR_THROTTLE(kThrottle, "camera %zu (%s): %s; skipping this set", i, img.header.frame_id.c_str(),
                             error.c_str());
      return;
    }
    if (!infos[i]) {
      NODELET_WARN_THROTTLE(kThrottle, "camera %zu: no camera_info yet; skipping this set", i);
      return;
    }
    if (infos[i]->width != img.width || infos[i]->height != img.height) {
      NODELET_ERROR_THROTTLE(kThrottle, "camera %zu: image %u x %u but camera_info %u x %u; skipping this set", i,
                             img.width, img.height, infos[i]->width, infos[i]->height);
      return;
    }
    // Never a timed wait: under a lockstep simulator the clock may stand still.
    const std::string& frame = img.header.frame_id.empty() ? infos[i]->header.frame_id : img.header.frame_id;
    geometry_msgs::TransformStamped pose;
    try {
      pose = tf_buffer_->lookupTransform(fixed_frame_, frame, img.header.stamp);
    } catch (const tf2::TransformException& e) {
      NODELET_WARN_THROTTLE(kThrottle, "no pose of %s in %s at the image stamp (%s); skipping this set",
                            frame.c_str(), fixed_frame_.c_str(), e.what());
      return;
    }
    auto& cam = msg->cameras[i];
    cam.camera_info = *infos[i];
    cam.camera_info.header = img.header;
    cam.camera_info.header.frame_id = frame;
    cam.camera_pose.position.x = pose.transform.translation.x;
    cam.camera_pose.position.y = pose.transform.translation.y;
    cam.camera_pose.position.z = pose.transform.translation.z;
    cam.camera_pose.orientation = pose.transform.rotation;
  }
  std::vector<CameraOutput> out;
  const auto start = std::chrono::steady_clock::now();
  // The boundary: nothing a frame does may escape the callback and end the manager.
  try {
    out = model_->infer(rgb);
  } catch (const ExploRFMError& e) {
    if (logDue("refused")) NODELET_ERROR("ExploRFM inference refused: %s; skipping this set", e.what());
    return;
  } catch (const std::exception& e) {  // bad_alloc, an OpenCV error on resizing
    if (logDue("failed")) NODELET_ERROR("ExploRFM inference failed: %s; skipping this set", e.what());
    return;
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std_msgs::Float64 time;
  time.data = ms;
  time_pub_.publish(time);
  for (size_t i = 0; i < images.size(); ++i) {
    auto& cam = msg->cameras[i];
    const std_msgs::Header& header = cam.camera_info.header;
    cam.traversability = toImageMsg(header, out[i].traversability);
    cam.frontiers = toImageMsg(header, out[i].frontiers);
    cv::Mat mask;
    if (!q_goal.empty()) {
      mask = similarityMask(out[i].text_feats, q_goal, tau_sim, rgb[i].size());
      cam.object_mask = toImageMsg(header, mask);
    }
    if (overlay_pubs_[i].getNumSubscribers() > 0)
      overlay_pubs_[i].publish(toImageMsg(header, visionOverlay(rgb[i], out[i].traversability, out[i].frontiers,
                                                                mask, tau_front_)));
  }
  maps_pub_.publish(msg);
  compute_time_pub_.publish(
      wildos::computeTimeMsg<wildos_msgs::ComputeTime>("explorfm", msg->header.stamp, timer.elapsed()));
}

}  // namespace wildos_explorfm

PLUGINLIB_EXPORT_CLASS(wildos_explorfm::ExploRFMNodelet, nodelet::Nodelet)
