// score_frame: score the frontier nodes of one camera frame offline.
//   score_frame T_vis.png F_vis.png frame.json [--reference]
// The maps are 16-bit single-channel PNGs (value / 65535). frame.json holds K, the
// optical frame's pose in the z-up world (REP 103 optical frame: z forward, x right,
// y down; rotation as a quaternion {x, y, z, w}, as geometry_msgs/Pose), optionally
// the robot position (default: the camera's) and parameter overrides, and the
// frontier nodes as world points with ids. Prints every node's N_bins scores as JSON.
// Exit 0 on success, 1 on bad input (the message names the file), 2 on bad usage.

#include <cmath>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "wildos_core/scoring/frontier_scorer.h"
#include "wildos_core/scoring/reference_frontier_scorer.h"

using namespace wildos;
using nlohmann::json;

namespace {

struct InputError : std::runtime_error {
  InputError(const std::string& file, const std::string& what)
      : std::runtime_error(file + ": " + what) {}
};

cv::Mat readMap(const std::string& path) {
  if (!std::ifstream(path)) throw InputError(path, "cannot open");
  const cv::Mat raw = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (raw.empty()) throw InputError(path, "cannot read the image");
  if (raw.type() != CV_16UC1)
    throw InputError(path, "expected a 16-bit single-channel PNG (value / 65535), got " +
                               std::to_string(raw.channels()) + " channel(s) of depth " +
                               std::to_string(raw.depth()));
  cv::Mat out;
  raw.convertTo(out, CV_32FC1, 1.0 / 65535.0);
  return out;
}

Eigen::Vector3d vec3(const json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 3) throw std::invalid_argument(what + " must be [x, y, z]");
  Eigen::Vector3d v(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
  if (!v.allFinite()) throw std::invalid_argument(what + " is not finite");
  return v;
}

Eigen::Matrix3d matrix3(const json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 3) throw std::invalid_argument(what + " must be 3 rows of 3");
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r) {
    if (!j[r].is_array() || j[r].size() != 3)
      throw std::invalid_argument(what + " must be 3 rows of 3");
    for (int c = 0; c < 3; ++c) m(r, c) = j[r][c].get<double>();
  }
  return m;
}

ScoringParams params(const json& frame) {
  ScoringParams p;
  if (!frame.contains("params")) return p;
  for (const auto& [key, value] : frame.at("params").items()) {
    if (key == "n_bins") p.n_bins = value.get<int>();
    else if (key == "d_score_max") p.d_score_max = value.get<double>();
    else if (key == "tau_trav") p.tau_trav = value.get<float>();
    else if (key == "epsilon") p.epsilon = value.get<float>();
    else if (key == "tau_front") p.tau_front = value.get<float>();
    else if (key == "tau_front_trav") p.tau_front_trav = value.get<float>();
    else if (key == "frontier_opening") p.frontier_opening = value.get<int>();
    else if (key == "downscale") p.downscale = value.get<double>();
    else if (key == "gap_tolerance") p.gap_tolerance = value.get<float>();
    else throw std::invalid_argument("unknown parameter \"" + key + "\"");
  }
  validateScoringParams(p);
  return p;
}

int run(const std::string& t_path, const std::string& f_path, const std::string& json_path,
        bool reference) {
  const cv::Mat T = readMap(t_path), F = readMap(f_path);
  if (F.size() != T.size())
    throw InputError(f_path, "is " + std::to_string(F.rows) + " x " + std::to_string(F.cols) +
                                 ", " + t_path + " is " + std::to_string(T.rows) + " x " +
                                 std::to_string(T.cols));
  std::ifstream in(json_path);
  if (!in) throw InputError(json_path, "cannot open");
  json frame;
  ScoringParams p;
  std::vector<FrontierNode> nodes;
  Eigen::Vector3d robot;
  std::vector<CameraFrame> cameras;
  try {
    frame = json::parse(in);
    p = params(frame);
    const Eigen::Matrix3d K = matrix3(frame.at("K"), "K");
    const json& pose = frame.at("camera_pose");
    const json& q = pose.at("quaternion");
    const Eigen::Quaterniond quat(q.at("w").get<double>(), q.at("x").get<double>(),
                                  q.at("y").get<double>(), q.at("z").get<double>());
    if (!quat.coeffs().allFinite() || std::abs(quat.norm() - 1.0) > 1e-3)
      throw std::invalid_argument("camera_pose.quaternion must be a unit quaternion");
    Eigen::Isometry3d T_world_optical = Eigen::Isometry3d::Identity();
    T_world_optical.linear() = quat.normalized().toRotationMatrix();
    T_world_optical.translation() = vec3(pose.at("translation"), "camera_pose.translation");
    robot = frame.contains("robot") ? vec3(frame.at("robot"), "robot")
                                    : Eigen::Vector3d(T_world_optical.translation());
    cameras.push_back({PinholeCamera(K, T_world_optical, T.rows, T.cols), &T, &F});
    for (const json& n : frame.at("nodes")) {
      FrontierNode v;
      v.id = n.at("id").get<NodeId>();
      v.position = vec3(n.at("position"), "node " + std::to_string(v.id) + " position");
      nodes.push_back(v);
    }
  } catch (const std::exception& e) {  // json errors and invalid values alike
    throw InputError(json_path, e.what());
  }
  const std::vector<NodeScore> scores =
      reference ? ReferenceFrontierScorer(p).score(cameras, nodes, robot)
                : FrontierScorer(p).score(cameras, nodes, robot);
  nlohmann::ordered_json out;  // keys in the documented order
  out["n_bins"] = p.n_bins;
  out["scorer"] = reference ? "reference" : "fast";
  out["nodes"] = nlohmann::ordered_json::array();
  for (size_t i = 0; i < nodes.size(); ++i)
    out["nodes"].push_back(
        {{"id", nodes[i].id}, {"valid", scores[i].valid}, {"scores", scores[i].scores}});
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  bool reference = false;
  if (!args.empty() && args.back() == "--reference") {
    reference = true;
    args.pop_back();
  }
  if (args.size() != 3) {
    std::cerr << "usage: score_frame T_vis.png F_vis.png frame.json [--reference]\n";
    return 2;
  }
  try {
    return run(args[0], args[1], args[2], reference);
  } catch (const std::exception& e) {
    std::cerr << "score_frame: " << e.what() << "\n";
    return 1;
  }
}
