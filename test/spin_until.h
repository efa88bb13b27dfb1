// Spins the global callback queue until done() holds or `seconds` of wall time have
// passed (a lockstep mission's clock runs at whatever speed the machine allows).
#pragma once

#include <ros/ros.h>

template <class Done>
bool spinUntil(Done done, double seconds, double period = 0.005) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && !done() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(period).sleep();
  }
  return done();
}
