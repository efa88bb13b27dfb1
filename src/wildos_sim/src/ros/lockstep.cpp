#include "lockstep.h"

#include <utility>
#include <vector>

#include <ros/ros.h>

namespace wildos_sim {

void Lockstep::wait(const ros::Time& map_stamp, std::mutex& mutex, const std::function<void(bool)>& offer) {
  const double t = map_stamp.toSec();
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_);
  ros::WallTime next_offer = ros::WallTime::now() + ros::WallDuration(1.0);
  while (ros::ok()) {
    bool vision_due = false;
    {
      std::lock_guard<std::mutex> lock(mutex);
      const std::vector<std::pair<Ack*, double>> acks{
          {&graph, t}, {&local_goal, t}, {&vision_maps, camera_stamp}};
      bool all = true;
      for (const auto& [ack, due] : acks) all = all && ack->answered(due);
      if (all) return;
      if (ros::WallTime::now() > deadline) {
        for (const auto& [ack, due] : acks) {
          if (ack->answered(due)) continue;
          ROS_WARN("wildos_sim: no %s answered the sensors of t = %.2f s within %.0f s; "
                   "time goes on without waiting for it until it publishes again",
                   ack->what, due, timeout_);
          ack->silent = true;
          ++ack->timeouts;
        }
        return;
      }
      vision_due = !vision_maps.answered(camera_stamp);
    }
    if (ros::WallTime::now() > next_offer) {
      offer(vision_due);
      next_offer = ros::WallTime::now() + ros::WallDuration(1.0);
    }
    ros::WallDuration(0.001).sleep();
  }
}

}  // namespace wildos_sim
