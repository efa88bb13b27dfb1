// Message -> core conversions of the scoring stage: VisionMaps to scorer cameras
// (maps wrapped, not copied) and the navigation graph's frontier nodes.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <wildos_msgs/NavGraph.h>
#include <wildos_msgs/VisionMaps.h>

#include "wildos_core/scoring/pinhole_camera.h"
#include "wildos_core/scoring/scoring_types.h"

namespace wildos_scoring {

// One camera's maps, wrapping the message's buffers: valid while the message lives.
struct CameraMaps {
  wildos::PinholeCamera camera;
  cv::Mat traversability;  // T_vis, CV_32FC1
  cv::Mat frontiers;       // F_vis, CV_32FC1
  std::string frame;
};

// The usable cameras of a message. A camera is refused (with one line in `errors`
// naming it and why) when its maps are not dense 32FC1 images of the CameraInfo's
// size, its K or pose is not finite and proper, or its data is truncated.
std::vector<CameraMaps> toCameraMaps(const wildos_msgs::VisionMaps& msg, std::vector<std::string>& errors);

// The scorer's view of the cameras (pointers into `maps`).
std::vector<wildos::CameraFrame> toCameraFrames(const std::vector<CameraMaps>& maps);

// F^geo_t: the frontier nodes of a graph at height z, with their frontier heading
// mean(frontier points) - position. Nodes with a non-finite position are skipped.
std::vector<wildos::FrontierNode> frontierNodes(const wildos_msgs::NavGraph& graph, double z);

}  // namespace wildos_scoring
