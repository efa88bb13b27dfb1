// The log lines a node sends to /rosout, for tests that count them: a fault must be
// reported by one clear line, not by none and not by a flood.
#pragma once

#include <string>
#include <vector>

#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>

class RosoutWatch {
 public:
  // Lines from `node` only (empty: from every node).
  RosoutWatch(ros::NodeHandle& nh, const std::string& node) : node_(node) {
    sub_ = nh.subscribe("/rosout", 1000, &RosoutWatch::onLine, this);
  }
  // Lines containing every one of `parts`, at `min_level` or above.
  size_t count(const std::vector<std::string>& parts, uint8_t min_level = rosgraph_msgs::Log::DEBUG) const {
    size_t n = 0;
    for (const auto& l : lines_) {
      if (l.level < min_level) continue;
      bool all = true;
      for (const auto& p : parts) all = all && l.msg.find(p) != std::string::npos;
      n += all;
    }
    return n;
  }
  const std::vector<rosgraph_msgs::Log>& lines() const { return lines_; }

 private:
  void onLine(const rosgraph_msgs::Log::ConstPtr& l) {
    if (node_.empty() || l->name == node_) lines_.push_back(*l);
  }
  std::string node_;
  ros::Subscriber sub_;
  std::vector<rosgraph_msgs::Log> lines_;
};
