#include "wildos_explorfm/memory_feed.h"

#include <boost/make_shared.hpp>
#include <std_msgs/UInt64.h>
#include <wildos_msgs/MemoryViews.h>

#include "wildos_core/triangulation/goal_triangulator.h"

namespace wildos_explorfm {
namespace {

size_t sizeParam(ros::NodeHandle& pnh, const std::string& name, size_t value) {
  int v = static_cast<int>(value);
  pnh.param(name, v, v);
  return v < 0 ? 0 : static_cast<size_t>(v);  // 0 is refused by validate() where it is not allowed
}

}  // namespace

MemoryFeed::MemoryFeed(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& fixed_frame)
    : fixed_frame_(fixed_frame) {
  bool enabled = true;
  pnh.param("memory/enabled", enabled, enabled);
  if (!enabled) {
    ROS_INFO("visual memory disabled (~memory/enabled false): every query starts a fresh search");
    return;
  }
  wildos::VisualMemoryParams p;
  p.entries_per_view = sizeParam(pnh, "memory/entries_per_view", p.entries_per_view);
  p.max_entries_per_node = sizeParam(pnh, "memory/max_entries_per_node", p.max_entries_per_node);
  p.bytes_per_node = sizeParam(pnh, "memory/bytes_per_node", p.bytes_per_node);
  p.max_total_bytes = sizeParam(pnh, "memory/max_total_bytes", p.max_total_bytes);
  double cluster = p.cluster_cosine;
  pnh.param("memory/cluster_cosine", cluster, cluster);
  p.cluster_cosine = static_cast<float>(cluster);
  query_params_.rays = wildos::rayIntersectionParams(wildos::GoalTriangulatorParams());
  query_params_.min_views = sizeParam(pnh, "memory/min_views", query_params_.min_views);
  pnh.param("memory/min_baseline", query_params_.min_baseline, query_params_.min_baseline);
  pnh.param("memory/camera_height", camera_height_, camera_height_);
  pnh.param("memory/file", file_, file_);
  double autosave = 30.0;
  pnh.param("memory/autosave_period", autosave, autosave);
  try {
    memory_ = std::make_unique<wildos::VisualMemory>(p);
    wildos::validate(query_params_);
  } catch (const std::invalid_argument& e) {
    ROS_ERROR("visual memory parameters refused (%s); no visual memory", e.what());
    memory_.reset();
    return;
  }
  if (!file_.empty()) {
    try {
      if (memory_->loadIfExists(file_))
        ROS_INFO("visual memory: %zu entries on %zu nodes loaded from %s", memory_->size(), memory_->nodes(),
                 file_.c_str());
    } catch (const std::exception& e) {
      ROS_ERROR("visual memory file refused (%s); starting with an empty memory", e.what());
    }
    if (autosave > 0.0) autosave_ = nh.createWallTimer(ros::WallDuration(autosave), [this](const ros::WallTimerEvent&) { save(); });
  }
  ROS_INFO("visual memory: %zu entries per view, %zu per node, %zu bytes per node on average%s; a query's "
           "answer needs %zu views %.1f m apart", p.entries_per_view, p.max_entries_per_node, p.bytes_per_node,
           file_.empty() ? " (not saved: ~memory/file empty)" : (", saved to " + file_).c_str(), query_params_.min_views,
           query_params_.min_baseline);
  graph_sub_ = nh.subscribe("nav_graph", 1, &MemoryFeed::onGraph, this);
  views_pub_ = nh.advertise<wildos_msgs::MemoryViews>("memory/views", 1);
  bytes_pub_ = pnh.advertise<std_msgs::UInt64>("memory_bytes", 10);
}

MemoryFeed::~MemoryFeed() { save(); }

void MemoryFeed::onGraph(const wildos_msgs::NavGraph::ConstPtr& graph) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (graph->has_nearest_node) node_ = graph->nearest_node_id;
}

void MemoryFeed::add(double stamp, const FeatureMap& feats, const Eigen::Matrix3d& K, int image_width,
                     int image_height, const Eigen::Isometry3d& T) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!memory_) return;
  if (!node_) {
    if (throttle_.due("no node"))
      ROS_WARN("visual memory: no navigation graph yet (nav_graph); frames are not remembered until one comes");
    return;
  }
  wildos::MemoryFrame f;
  f.height = feats.height;
  f.width = feats.width;
  f.dim = feats.dim;
  f.data = feats.data.data();
  f.K = K;
  f.image_width = image_width;
  f.image_height = image_height;
  f.T_world_optical = T;
  f.ground_z = T.translation().z() - camera_height_;
  try {
    memory_->addFrame(*node_, stamp, f);
  } catch (const std::invalid_argument& e) {
    if (throttle_.due(std::string("frame ") + e.what()))
      ROS_ERROR("visual memory: frame refused (%s); the memory is unchanged", e.what());
    return;
  }
  if (bytes_pub_.getNumSubscribers() > 0) {
    std_msgs::UInt64 b;
    b.data = memory_->bytes();
    bytes_pub_.publish(b);
  }
}

void MemoryFeed::answer(const std::string& query, const std::vector<float>& q_goal, float tau_sim,
                        const ros::Time& stamp) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!memory_ || q_goal.empty()) return;
  wildos::RetrospectiveQueryParams p = query_params_;
  p.tau_sim = tau_sim;
  wildos::RetrospectiveResult r;
  try {
    r = wildos::retrospectiveQuery(*memory_, q_goal, p);
  } catch (const std::invalid_argument& e) {
    ROS_ERROR("visual memory: query '%s' refused (%s)", query.c_str(), e.what());
    return;
  }
  const wildos::MemoryCandidate* best = r.candidates.empty() || !r.candidates[0].confident ? nullptr : &r.candidates[0];
  // Sent with no ray too: the triangulation then drops the last query's goal at once.
  auto msg = boost::make_shared<wildos_msgs::MemoryViews>();
  msg->header.stamp = stamp;
  msg->header.frame_id = fixed_frame_;
  msg->query = query;
  if (!best) {
    ROS_INFO("visual memory: query '%s': %zu of %zu entries above tau_sim %.2f, %zu candidates, none confident; "
             "the search starts afresh", query.c_str(), r.hits, memory_->size(), tau_sim, r.candidates.size());
    views_pub_.publish(msg);
    return;
  }
  ROS_INFO("visual memory: query '%s' answered: (%.1f, %.1f, %.1f) from %zu views, baseline %.1f m, similarity "
           "%.2f, spread %.1f m", query.c_str(), best->point.x(), best->point.y(), best->point.z(), best->views,
           best->baseline, best->similarity, best->sigma);
  for (size_t k = 0; k < best->rays.size(); ++k) {
    geometry_msgs::Point o;
    o.x = best->rays[k].origin.x();
    o.y = best->rays[k].origin.y();
    o.z = best->rays[k].origin.z();
    geometry_msgs::Vector3 d;
    d.x = best->rays[k].direction.x();
    d.y = best->rays[k].direction.y();
    d.z = best->rays[k].direction.z();
    msg->origins.push_back(o);
    msg->directions.push_back(d);
    msg->stamps.push_back(best->stamps[k]);
    msg->similarities.push_back(static_cast<float>(best->similarities[k]));
  }
  msg->candidate.x = best->point.x();
  msg->candidate.y = best->point.y();
  msg->candidate.z = best->point.z();
  views_pub_.publish(msg);
}

void MemoryFeed::save() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!memory_ || file_.empty()) return;
  try {
    memory_->save(file_);
  } catch (const std::exception& e) {
    if (throttle_.due("save")) ROS_ERROR("visual memory not saved (%s)", e.what());
  }
}

}  // namespace wildos_explorfm
