#include "wildos_core/lrn/lrn_heading_selector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

using namespace wildos;

namespace {

constexpr int kW = 160, kH = 90;

// A camera at the origin, 0.7 m up, looking along world yaw `yaw` (REP 103 optical frame).
Eigen::Isometry3d cameraLooking(double yaw) {
  Eigen::Matrix3d optical_in_body;  // body x forward, y left, z up
  optical_in_body << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * optical_in_body;
  t.translation() = Eigen::Vector3d(0, 0, 0.7);
  return t;
}

// Frontier heat in a block of columns [u0, u1) on the horizon rows.
LrnCameraView view(std::vector<float>& image, double yaw, int u0, int u1) {
  image.assign(kW * kH, 0.0f);
  for (int v = 40; v < 50; ++v)
    for (int u = std::max(u0, 0); u < std::min(u1, kW); ++u) image[v * kW + u] = 0.9f;
  LrnCameraView cam;
  cam.frontiers = image.data();
  cam.width = kW;
  cam.height = kH;
  cam.fx = cam.fy = 100.0;
  cam.cx = (kW - 1) / 2.0;
  cam.cy = (kH - 1) / 2.0;
  cam.world_from_optical = cameraLooking(yaw);
  return cam;
}

double yawOf(const Eigen::Vector2d& p) { return std::atan2(p.y(), p.x()) * 180.0 / M_PI; }

}  // namespace

TEST(LrnHeadingSelector, WithoutFrontiersItHeadsForTheGoal) {
  LrnHeadingSelector lrn;
  const Eigen::Vector2d goal = lrn.chooseGoal({0, 0}, {0, 50});
  EXPECT_NEAR(goal.norm(), 5.0, 1e-9);
  EXPECT_NEAR(yawOf(goal), 90.0, 1e-6);
}

TEST(LrnHeadingSelector, NearTheGoalItSendsTheGoalItself) {
  LrnHeadingSelector lrn;
  EXPECT_TRUE(lrn.chooseGoal({0, 0}, {3, 4}).isApprox(Eigen::Vector2d(3, 4)));
}

TEST(LrnHeadingSelector, HistogramPeaksAtTheYawOfTheFrontierPixels) {
  LrnHeadingSelector lrn;
  std::vector<float> image;
  // Columns left of centre in a camera looking along +x: positive yaw. Column 30
  // is atan((79.5 - 30) / 100) = 26 degrees to the left.
  const std::vector<double> h = lrn.histogram({view(image, 0.0, 25, 36)}, {0, 0});
  const int peak = static_cast<int>(std::max_element(h.begin(), h.end()) - h.begin());
  EXPECT_NEAR(peak * 5.0, 26.0, 5.0);
  EXPECT_EQ(h[36], 0.0);  // nothing behind the camera
}

TEST(LrnHeadingSelector, OpeningRemovesSpecksOfHeat) {
  LrnHeadingSelector lrn;
  std::vector<float> image(kW * kH, 0.0f);
  LrnCameraView cam = view(image, 0.0, 0, 0);
  image[45 * kW + 80] = 1.0f;  // one pixel: noise, not a frontier
  const std::vector<double> h = lrn.histogram({cam}, {0, 0});
  for (double x : h) EXPECT_EQ(x, 0.0);
}

TEST(LrnHeadingSelector, ChoosesAFrontierOffTheGoalLineWhenTheGoalSideHasNone) {
  LrnHeadingSelector lrn;
  std::vector<float> image;
  // The goal is straight ahead (+x), the only frontier 30 degrees to the right.
  const int u = static_cast<int>(79.5 + 100 * std::tan(30 * M_PI / 180));
  for (int i = 0; i < 30; ++i) lrn.observe({view(image, 0.0, u - 5, u + 6)}, {0, 0});
  const Eigen::Vector2d goal = lrn.chooseGoal({0, 0}, {100, 0});
  EXPECT_NEAR(yawOf(goal), -30.0, 5.0);
}

TEST(LrnHeadingSelector, TheFilterAndThePreviousHeadingDampSwitching) {
  LrnHeadingSelector lrn;
  std::vector<float> image;
  const int left = static_cast<int>(79.5 - 100 * std::tan(35 * M_PI / 180));
  const int right = static_cast<int>(79.5 + 100 * std::tan(35 * M_PI / 180));
  for (int i = 0; i < 20; ++i) lrn.observe({view(image, 0.0, left - 5, left + 6)}, {0, 0});
  EXPECT_GT(yawOf(lrn.chooseGoal({0, 0}, {100, 0})), 25.0);
  // One frame of the mirrored scene does not flip the choice (EMA alpha 0.1) ...
  lrn.observe({view(image, 0.0, right - 5, right + 6)}, {0, 0});
  EXPECT_GT(yawOf(lrn.chooseGoal({0, 0}, {100, 0})), 25.0);
  // ... many do.
  for (int i = 0; i < 40; ++i) lrn.observe({view(image, 0.0, right - 5, right + 6)}, {0, 0});
  EXPECT_LT(yawOf(lrn.chooseGoal({0, 0}, {100, 0})), -25.0);
}

TEST(LrnHeadingSelector, SkipsUnusableCamerasAndRejectsBadParameters) {
  LrnHeadingSelector lrn;
  std::vector<float> image;
  LrnCameraView bad = view(image, 0.0, 20, 40);
  bad.fx = 0.0;
  EXPECT_EQ(lrn.observe({bad}, {0, 0}), 0);
  bad = view(image, 0.0, 20, 40);
  bad.world_from_optical.translation().x() = NAN;
  EXPECT_EQ(lrn.observe({bad}, {0, 0}), 0);
  LrnParams p;
  p.ema_alpha = 1.5;
  EXPECT_THROW(LrnHeadingSelector{p}, std::invalid_argument);
  p = LrnParams();
  p.n_bins = 0;
  EXPECT_THROW(LrnHeadingSelector{p}, std::invalid_argument);
}
