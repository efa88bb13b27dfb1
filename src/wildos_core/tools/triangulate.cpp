// Offline goal triangulation: reads a JSON list of camera views with object mask
// PNGs, runs GoalTriangulator, prints the estimate, its covariance and the
// particle count as JSON on stdout.
//   triangulate VIEWS.json [--estimator paper|robust] [--seed N]
// Format (README "Offline tools — triangulate"): a list of views, or an object
// {"views": [...], "estimator": "robust", "seed": 0}; each view
// {"K": [[fx,s,cx],[0,fy,cy],[0,0,1]], "rotation": [x,y,z,w] (quaternion of the
// optical frame in the world), "translation": [x,y,z], "mask": "relative/path.png",
// "stamp": 0.0 (optional)}. Non-zero mask pixels are the object.
// Exit status: 0 done, 1 bad input (the message names the file), 2 bad usage.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "wildos_core/triangulation/goal_triangulator.h"

using json = nlohmann::json;
using namespace wildos;

namespace {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string directoryOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

double number(const json& j, const std::string& where) {
  if (!j.is_number()) throw InputError(where + ": expected a number, got " + j.dump());
  return j.get<double>();
}

Eigen::VectorXd numbers(const json& j, size_t n, const std::string& where) {
  if (!j.is_array() || j.size() != n)
    throw InputError(where + ": expected a list of " + std::to_string(n) + " numbers");
  Eigen::VectorXd v(static_cast<Eigen::Index>(n));
  for (size_t i = 0; i < n; ++i) v(static_cast<Eigen::Index>(i)) = number(j[i], where);
  return v;
}

const json& field(const json& view, const char* name, const std::string& where) {
  if (!view.contains(name)) throw InputError(where + ": missing \"" + name + "\"");
  return view.at(name);
}

Eigen::Matrix3d intrinsics(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 3) throw InputError(where + ": K must be 3 rows of 3 numbers");
  Eigen::Matrix3d K;
  for (int r = 0; r < 3; ++r) K.row(r) = numbers(j[size_t(r)], 3, where).transpose();
  return K;
}

Eigen::Isometry3d pose(const json& view, const std::string& where) {
  const Eigen::VectorXd q = numbers(field(view, "rotation", where), 4, where + ".rotation");
  const Eigen::VectorXd t = numbers(field(view, "translation", where), 3, where + ".translation");
  if (!q.allFinite() || !t.allFinite()) throw InputError(where + ": pose is not finite");
  if (std::abs(q.norm() - 1.0) > 1e-3)
    throw InputError(where + ".rotation: quaternion [x,y,z,w] must have unit norm (has " +
                     std::to_string(q.norm()) + ")");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(q(3), q(0), q(1), q(2)).normalized().toRotationMatrix();
  T.translation() = t;
  return T;
}

MaskPixels maskPixels(const std::string& png, const std::string& where) {
  if (!std::ifstream(png)) throw InputError(where + ".mask: cannot open '" + png + "'");
  const cv::Mat img = cv::imread(png, cv::IMREAD_GRAYSCALE);
  if (img.empty()) throw InputError(where + ".mask: cannot read image '" + png + "'");
  MaskPixels mask;
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols; ++u)
      if (img.at<uint8_t>(v, u) != 0) mask.emplace_back(float(u), float(v));
  return mask;
}

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json mat(const Eigen::Matrix3d& m) {
  json rows = json::array();
  for (int r = 0; r < 3; ++r) rows.push_back(json::array({m(r, 0), m(r, 1), m(r, 2)}));
  return rows;
}

int usage() {
  std::cerr << "usage: triangulate VIEWS.json [--estimator paper|robust] [--seed N]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string file, estimator_arg, seed_arg;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--estimator" || a == "--seed") && i + 1 < argc) (a == "--seed" ? seed_arg : estimator_arg) = argv[++i];
    else if (a == "-h" || a == "--help") return usage(), 0;
    else if (file.empty() && a.rfind("--", 0) != 0) file = a;
    else return usage();
  }
  if (file.empty()) return usage();
  try {
    std::ifstream in(file);
    if (!in) throw InputError("cannot open the file");
    json doc;
    try {
      in >> doc;
    } catch (const json::exception& e) {
      throw InputError(std::string("not valid JSON: ") + e.what());
    }
    const json views = doc.is_array() ? doc : (doc.is_object() && doc.contains("views") ? doc["views"] : json());
    if (!views.is_array()) throw InputError("expected a list of views or an object with \"views\"");

    GoalTriangulatorParams params;
    if (doc.is_object() && doc.contains("estimator")) {
      if (!doc["estimator"].is_string()) throw InputError("estimator: expected a string");
      params.estimator = estimatorFromString(doc["estimator"].get<std::string>().c_str());
    }
    if (doc.is_object() && doc.contains("seed")) {
      if (!doc["seed"].is_number_unsigned()) throw InputError("seed: expected a non-negative integer");
      params.seed = doc["seed"].get<uint32_t>();
    }
    if (!estimator_arg.empty()) params.estimator = estimatorFromString(estimator_arg.c_str());
    if (!seed_arg.empty()) params.seed = static_cast<uint32_t>(std::stoul(seed_arg));

    GoalTriangulator triangulator(params);
    size_t kept = 0;
    const std::string dir = directoryOf(file);
    for (size_t i = 0; i < views.size(); ++i) {
      const std::string where = "views[" + std::to_string(i) + "]";
      const json& v = views[i];
      if (!v.is_object()) throw InputError(where + ": expected an object");
      const Eigen::Matrix3d K = intrinsics(field(v, "K", where), where + ".K");
      const Eigen::Isometry3d T = pose(v, where);
      const json& mask = field(v, "mask", where);
      if (!mask.is_string()) throw InputError(where + ".mask: expected a path");
      const std::string png = mask.get<std::string>();
      const double stamp = v.contains("stamp") ? number(v["stamp"], where + ".stamp") : double(i);
      try {
        kept += triangulator.addView(K, T, maskPixels(png.empty() || png[0] == '/' ? png : dir + png, where), stamp);
      } catch (const std::invalid_argument& e) {
        throw InputError(where + ": " + e.what());
      }
    }
    json out;
    out["estimator"] = toString(params.estimator);
    out["estimator_used"] = toString(triangulator.activeEstimator());
    out["seed"] = params.seed;
    out["views"] = {{"given", views.size()}, {"kept", kept}, {"inliers", triangulator.numInlierViews()}};
    out["particles"] = triangulator.particles().size();
    if (const auto e = triangulator.estimate()) {
      out["estimate"] = vec(*e);
      out["covariance"] = mat(*triangulator.spread());
      out["ray_weighted_mean"] = vec(*triangulator.rayWeightedMean());
    } else {
      out["estimate"] = nullptr;  // no view with a non-empty mask
      out["covariance"] = nullptr;
    }
    std::cout << out.dump(2) << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "triangulate: " << file << ": " << e.what() << "\n";
    return 1;
  }
}
