// ZeroCopyProbe: a test-only nodelet (test/stack_object_search.test) that shows whether the
// stages' messages are shared or copied. It subscribes to the stage topics named in ~topics
// exactly as the stages subscribe (the concrete message type, a ConstPtr callback) and, for
// every message, reports the address of the message object it was handed on ~received as a
// std_msgs/String "in TOPIC STAMP_NS ADDRESS". Two probes in one manager see one address per
// message when nothing is copied; a probe in another process sees its own copy. With ~ping it
// also publishes a geometry_msgs/PointStamped of its own (as a shared pointer, like the
// stages) on zero_copy_probe/ping and reports "out zero_copy_probe/ping STAMP_NS ADDRESS".
#include <cinttypes>
#include <cstdio>
#include <string>
#include <vector>

#include <boost/make_shared.hpp>
#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <wildos_msgs/NavGraph.h>
#include <wildos_msgs/ScoredNavGraph.h>
#include <wildos_msgs/VisionMaps.h>

namespace wildos_test {

namespace {
const std_msgs::Header& headerOf(const wildos_msgs::ScoredNavGraph& m) { return m.graph.header; }
template <class M>
const std_msgs::Header& headerOf(const M& m) {
  return m.header;
}
}  // namespace

class ZeroCopyProbe : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    std::vector<std::string> topics;
    pnh.getParam("topics", topics);
    report_pub_ = pnh.advertise<std_msgs::String>("received", 2000);
    for (const std::string& t : topics) {
      if (t == "nav_graph") subscribe<wildos_msgs::NavGraph>(nh, t);
      else if (t == "scored_nav_graph") subscribe<wildos_msgs::ScoredNavGraph>(nh, t);
      else if (t == "vision_maps") subscribe<wildos_msgs::VisionMaps>(nh, t);
      else if (t == "goal_estimate" || t == "local_goal") subscribe<geometry_msgs::PoseStamped>(nh, t);
      else if (t == "global_path") subscribe<nav_msgs::Path>(nh, t);
      else if (t == "zero_copy_probe/ping") subscribe<geometry_msgs::PointStamped>(nh, t);
      else NODELET_ERROR("zero-copy probe: no message type known for topic '%s'", t.c_str());
    }
    bool ping = false;
    pnh.param("ping", ping, ping);
    if (ping) {
      ping_pub_ = nh.advertise<geometry_msgs::PointStamped>("zero_copy_probe/ping", 10);
      // Wall time: the simulated clock may stand still (lockstep).
      ping_timer_ = nh.createWallTimer(ros::WallDuration(0.5), &ZeroCopyProbe::onPing, this);
    }
    NODELET_INFO("zero-copy probe: %zu topics%s", topics.size(), ping ? ", pinging" : "");
  }

  template <class M>
  void subscribe(ros::NodeHandle& nh, const std::string& topic) {
    const boost::function<void(const boost::shared_ptr<const M>&)> callback =
        [this, topic](const boost::shared_ptr<const M>& m) { report("in", topic, headerOf(*m).stamp, m.get()); };
    subs_.push_back(nh.subscribe<M>(topic, 100, callback));
  }

  void onPing(const ros::WallTimerEvent&) {
    auto p = boost::make_shared<geometry_msgs::PointStamped>();
    p->header.stamp.fromNSec(++ping_count_ * 1000);  // a key both sides agree on
    p->header.frame_id = "map";
    report("out", "zero_copy_probe/ping", p->header.stamp, p.get());
    ping_pub_.publish(p);
  }

  void report(const char* direction, const std::string& topic, const ros::Time& stamp, const void* address) {
    auto line = boost::make_shared<std_msgs::String>();
    char text[160];
    std::snprintf(text, sizeof(text), "%s %s %" PRIu64 " %p", direction, topic.c_str(), stamp.toNSec(), address);
    line->data = text;
    report_pub_.publish(line);
  }

  std::vector<ros::Subscriber> subs_;
  ros::Publisher report_pub_, ping_pub_;
  ros::WallTimer ping_timer_;
  uint64_t ping_count_ = 0;
};

}  // namespace wildos_test

PLUGINLIB_EXPORT_CLASS(wildos_test::ZeroCopyProbe, nodelet::Nodelet)
