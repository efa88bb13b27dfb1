// Runs the score_frame tool on a small generated frame and checks a score by hand.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <Eigen/Geometry>

#ifndef SCORE_FRAME_TOOL
#error "SCORE_FRAME_TOOL must name the score_frame executable"
#endif

using nlohmann::json;

namespace {

struct ToolRun {
  int status;
  std::string out;  // stdout and stderr
};

ToolRun runTool(const std::string& args) {
  const std::string cmd = std::string(SCORE_FRAME_TOOL) + " " + args + " 2>&1";
  ToolRun r{-1, ""};
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// A 60 x 80 frame: T = 1 everywhere, one frontier pixel (row 30, col 60, F = 0.8);
// the camera at (0, 0, 1) looks along world +x; one node seen at pixel (30, 20),
// one behind the camera.
class ScoreFrameTool : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "score_frame_" + std::to_string(::getpid()) + "/";
    ASSERT_EQ(std::system(("mkdir -p " + dir_).c_str()), 0);
    cv::Mat T(60, 80, CV_16UC1, cv::Scalar(65535)), F(60, 80, CV_16UC1, cv::Scalar(0));
    F.at<uint16_t>(30, 60) = 52428;  // 0.8
    ASSERT_TRUE(cv::imwrite(dir_ + "T.png", T));
    ASSERT_TRUE(cv::imwrite(dir_ + "F.png", F));
    Eigen::Matrix3d R;
    R << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // optical z = world x, x = -y, y = -z
    const Eigen::Quaterniond q(R);
    frame_ = {{"K", {{40, 0, 39.5}, {0, 40, 29.5}, {0, 0, 1}}},
              {"camera_pose",
               {{"quaternion", {{"x", q.x()}, {"y", q.y()}, {"z", q.z()}, {"w", q.w()}}},
                {"translation", {0, 0, 1}}}},
              {"params", {{"frontier_opening", 0}, {"downscale", 1}}},
              // Depth 5 m at pixel (u, v) = (20, 30): optical (-2.4375, 0.0625, 5).
              {"nodes", {{{"id", 7}, {"position", {5, 2.4375, 0.9375}}},
                         {{"id", 8}, {"position", {-3, 0, 0}}}}}};
    write(frame_);
  }
  void TearDown() override { std::system(("rm -rf " + dir_).c_str()); }
  void write(const json& j) { std::ofstream(dir_ + "frame.json") << j.dump(); }
  std::string args() const { return dir_ + "T.png " + dir_ + "F.png " + dir_ + "frame.json"; }

  std::string dir_;
  json frame_;
};

}  // namespace

TEST_F(ScoreFrameTool, PrintsTheHandComputedScores) {
  for (const std::string flag : {"", " --reference"}) {
    const ToolRun r = runTool(args() + flag);
    ASSERT_EQ(r.status, 0) << r.out;
    const json out = json::parse(r.out);
    ASSERT_EQ(out.at("n_bins"), 16);
    ASSERT_EQ(out.at("nodes").size(), 2u);
    const json& seen = out["nodes"][0];
    EXPECT_EQ(seen.at("id"), 7);
    ASSERT_TRUE(seen.at("valid").get<bool>());
    // 40 straight steps into T = 1; pixel (60, 30)'s ray heads (1, -(60 - 39.5) / 40).
    const double R = 1.0 - std::tanh((40.0 / 1.001) / (60 + 80));
    const Eigen::Vector2d h = Eigen::Vector2d(1.0, -20.5 / 40.0).normalized();
    for (int k = 0; k < 16; ++k) {
      const double G = (3.0 + h.dot(Eigen::Vector2d(std::cos(k * M_PI / 8), std::sin(k * M_PI / 8)))) / 4.0;
      EXPECT_NEAR(seen["scores"][k].get<double>(), G * R * (52428.0 / 65535.0), 1e-4) << flag << " bin " << k;
    }
    EXPECT_EQ(out["nodes"][1].at("id"), 8);
    EXPECT_FALSE(out["nodes"][1].at("valid").get<bool>());
    EXPECT_TRUE(out["nodes"][1].at("scores").empty());
  }
}

TEST_F(ScoreFrameTool, BadInputNamesTheFileAndFails) {
  ToolRun r = runTool(dir_ + "missing.png " + dir_ + "F.png " + dir_ + "frame.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("missing.png"), std::string::npos) << r.out;

  cv::imwrite(dir_ + "rgb.png", cv::Mat(60, 80, CV_8UC3, cv::Scalar(1, 2, 3)));
  r = runTool(dir_ + "rgb.png " + dir_ + "F.png " + dir_ + "frame.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("rgb.png"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("16-bit"), std::string::npos) << r.out;

  cv::imwrite(dir_ + "small.png", cv::Mat(10, 10, CV_16UC1, cv::Scalar(0)));
  r = runTool(dir_ + "T.png " + dir_ + "small.png " + dir_ + "frame.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("small.png"), std::string::npos) << r.out;

  json bad = frame_;
  bad["camera_pose"]["quaternion"]["w"] = 3.0;
  write(bad);
  r = runTool(args());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("frame.json"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("quaternion"), std::string::npos) << r.out;

  bad = frame_;
  bad.erase("K");
  write(bad);
  r = runTool(args());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("frame.json"), std::string::npos) << r.out;

  std::ofstream(dir_ + "frame.json") << "{ not json";
  r = runTool(args());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("frame.json"), std::string::npos) << r.out;

  EXPECT_EQ(runTool("").status, 2);
}
