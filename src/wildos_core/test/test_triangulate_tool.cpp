// Runs the built `triangulate` tool on a generated example: synthetic views of an
// object 50 m away written as mask PNGs and a JSON file.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "triangulation_scenario.h"

using json = nlohmann::json;
using namespace wildos::testing;

namespace {

struct ToolRun {
  int status;
  std::string out;
};

ToolRun runTool(const std::string& args) {
  const std::string cmd = std::string(TRIANGULATE_TOOL) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  ToolRun r{-1, ""};
  if (!pipe) return r;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) r.out.append(buf, n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string tempDir() {
  char templ[] = "/tmp/wildos_triangulate_XXXXXX";
  const char* dir = mkdtemp(templ);
  return dir ? dir : "/tmp";
}

// The scenario as the tool's input; returns the JSON file's path.
std::string writeExample(const Scenario& sc, const ScenarioCamera& cam, const std::string& dir) {
  json views = json::array();
  for (size_t i = 0; i < sc.views.size(); ++i) {
    const SyntheticView& v = sc.views[i];
    cv::Mat img(cam.height, cam.width, CV_8UC1, cv::Scalar(0));
    for (const Eigen::Vector2f& px : v.mask) img.at<uint8_t>(int(px.y()), int(px.x())) = 255;
    const std::string name = "mask_" + std::to_string(i) + ".png";
    cv::imwrite(dir + "/" + name, img);
    const Eigen::Quaterniond q(v.T_world_optical.linear());
    const Eigen::Vector3d t = v.T_world_optical.translation();
    json K = json::array();
    for (int r = 0; r < 3; ++r) K.push_back({v.K(r, 0), v.K(r, 1), v.K(r, 2)});
    views.push_back({{"K", K}, {"rotation", {q.x(), q.y(), q.z(), q.w()}}, {"translation", {t.x(), t.y(), t.z()}},
                     {"mask", name}, {"stamp", v.stamp}});
  }
  const std::string path = dir + "/views.json";
  std::ofstream(path) << json{{"views", views}, {"estimator", "robust"}, {"seed", 3}}.dump(2);
  return path;
}

}  // namespace

TEST(TriangulateTool, EstimatesTheObjectFromMaskPngs) {
  std::mt19937 rng(11);
  ScenarioParams p;
  p.range = 50.0;
  p.num_views = 8;
  p.baseline = 20.0;
  p.false_positive = true;
  const Scenario sc = makeScenario(p, rng);
  const std::string dir = tempDir();
  const std::string file = writeExample(sc, p.camera, dir);

  const ToolRun robust = runTool(file);
  ASSERT_EQ(robust.status, 0) << robust.out;
  const json out = json::parse(robust.out);
  EXPECT_EQ(out["estimator_used"], "robust_ray_intersection");
  EXPECT_EQ(out["particles"], 8000);
  EXPECT_EQ(out["views"]["kept"], 8);
  EXPECT_EQ(out["views"]["inliers"], 7);  // the false positive is left out
  const Eigen::Vector3d est(out["estimate"][0], out["estimate"][1], out["estimate"][2]);
  EXPECT_LT((est - sc.object).norm(), 0.1 * p.range) << robust.out;
  EXPECT_GT(double(out["covariance"][0][0]), 0.0);

  const ToolRun paper = runTool(file + " --estimator paper --seed 5");
  ASSERT_EQ(paper.status, 0) << paper.out;
  const json out_paper = json::parse(paper.out);
  EXPECT_EQ(out_paper["estimator_used"], "ray_weighted_mean");
  EXPECT_EQ(out_paper["seed"], 5);
  std::filesystem::remove_all(dir);
}

TEST(TriangulateTool, BadInputNamesTheFileAndFails) {
  const std::string dir = tempDir();
  const std::string file = dir + "/bad.json";
  std::ofstream(file) << R"([{"K": [[0,0,0],[0,0,0],[0,0,1]], "rotation": [0,0,0,1], "translation": [0,0,0],
                              "mask": "m.png"}])";
  cv::imwrite(dir + "/m.png", cv::Mat(4, 4, CV_8UC1, cv::Scalar(255)));
  const ToolRun zeroK = runTool(file);
  EXPECT_EQ(zeroK.status, 1);
  EXPECT_NE(zeroK.out.find(file), std::string::npos) << zeroK.out;
  EXPECT_NE(zeroK.out.find("views[0]"), std::string::npos) << zeroK.out;

  std::ofstream(file) << "[{\"K\": 3}";
  const ToolRun broken = runTool(file);
  EXPECT_EQ(broken.status, 1);
  EXPECT_NE(broken.out.find("not valid JSON"), std::string::npos) << broken.out;

  std::ofstream(file) << R"([{"K": [[500,0,2],[0,500,2],[0,0,1]], "rotation": [0,0,0,1], "translation": [0,0,0],
                              "mask": "missing.png"}])";
  const ToolRun missing = runTool(file);
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.out.find("missing.png"), std::string::npos) << missing.out;

  EXPECT_EQ(runTool("").status, 2);
  std::filesystem::remove_all(dir);
}
