// Publishes wildos_msgs/VisionMaps made by OracleVision from the rendered frames:
// the "oracle vision" that stands in for ExploRFM when navigation is to be judged
// apart from the learned model.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <wildos_msgs/VisionMaps.h>

#include "wildos_sim/sensors/camera_rig.h"
#include "wildos_sim/sensors/oracle_vision.h"

namespace wildos_sim {

class OracleVisionPublisher {
 public:
  OracleVisionPublisher(ros::NodeHandle& nh, const OracleVisionParams& params,
                        std::string fixed_frame, std::vector<std::string> optical_frames);

  // `tamper`, when given, may change the message before it goes out (fault injection: drop a
  // silent camera, break images); a message left with no camera is not published.
  using Tamper = std::function<void(wildos_msgs::VisionMaps&)>;
  void publish(const ros::Time& stamp, const std::vector<CameraFrame>& frames,
               const CameraRig& rig, const wildos::Pose2D& robot, const std::string& query,
               const Tamper& tamper = {});

 private:
  OracleVision oracle_;
  std::string fixed_frame_;
  std::vector<std::string> optical_frames_;
  ros::Publisher pub_;
  VisionMapsImage maps_;  // reused between frames
};

}  // namespace wildos_sim
