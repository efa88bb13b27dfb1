#include "oracle_vision_publisher.h"

#include <Eigen/Geometry>
#include <wildos_msgs/VisionMaps.h>

#include "ros_images.h"

namespace wildos_sim {

OracleVisionPublisher::OracleVisionPublisher(ros::NodeHandle& nh, const OracleVisionParams& params,
                                             std::string fixed_frame,
                                             std::vector<std::string> optical_frames)
    : oracle_(params),
      fixed_frame_(std::move(fixed_frame)),
      optical_frames_(std::move(optical_frames)),
      pub_(nh.advertise<wildos_msgs::VisionMaps>("vision_maps", 1)) {}

void OracleVisionPublisher::publish(const ros::Time& stamp, const std::vector<CameraFrame>& frames,
                                    const CameraRig& rig, const wildos::Pose2D& robot,
                                    const std::string& query, const Tamper& tamper) {
  wildos_msgs::VisionMapsPtr msg(new wildos_msgs::VisionMaps);
  msg->header.stamp = stamp;
  msg->header.frame_id = fixed_frame_;
  msg->query = query;
  for (size_t i = 0; i < frames.size() && i < rig.size() && i < optical_frames_.size(); ++i) {
    const Eigen::Isometry3d pose = rig.opticalInWorld(i, robot);
    oracle_.makeMaps(frames[i], rig.camera(i), pose, stamp.toSec(), maps_);
    std_msgs::Header header;
    header.stamp = stamp;
    header.frame_id = optical_frames_[i];
    wildos_msgs::CameraVisionMaps camera;
    camera.camera_info = cameraInfo(header, rig.camera(i));
    const Eigen::Quaterniond q(pose.rotation());
    camera.camera_pose.position.x = pose.translation().x();
    camera.camera_pose.position.y = pose.translation().y();
    camera.camera_pose.position.z = pose.translation().z();
    camera.camera_pose.orientation.x = q.x();
    camera.camera_pose.orientation.y = q.y();
    camera.camera_pose.orientation.z = q.z();
    camera.camera_pose.orientation.w = q.w();
    camera.traversability = *toImage(header, maps_.width, maps_.height, "32FC1", maps_.traversability, 1);
    camera.frontiers = *toImage(header, maps_.width, maps_.height, "32FC1", maps_.frontiers, 1);
    if (!query.empty())
      camera.object_mask = *toImage(header, maps_.width, maps_.height, "mono8", maps_.object_mask, 1);
    msg->cameras.push_back(std::move(camera));
  }
  if (tamper) tamper(*msg);
  if (!msg->cameras.empty()) pub_.publish(msg);
}

}  // namespace wildos_sim
