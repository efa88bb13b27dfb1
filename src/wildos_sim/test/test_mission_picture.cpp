// The mission picture's furniture: a scale bar of a round length exactly that many metres
// long in pixels, a footer below the map for it and the legend, a north arrow.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "wildos_sim/mission/mission_picture.h"
#include "wildos_sim/world/world_raster.h"

namespace {

using namespace wildos_sim;

TEST(MissionPicture, TheScaleBarIsOneTwoOrFiveTimesAPowerOfTenWithinAQuarterOfTheWidth) {
  EXPECT_DOUBLE_EQ(scaleBarMetres(400.0), 100.0);
  EXPECT_DOUBLE_EQ(scaleBarMetres(300.0), 50.0);
  EXPECT_DOUBLE_EQ(scaleBarMetres(100.0), 20.0);
  EXPECT_DOUBLE_EQ(scaleBarMetres(12.0), 2.0);
  EXPECT_DOUBLE_EQ(scaleBarMetres(3000.0), 500.0);
  for (double w : {7.0, 33.0, 160.0, 999.0, 2500.0}) EXPECT_LE(scaleBarMetres(w), w / 4.0) << w;
}

TEST(MissionPicture, AFooterBelowTheMapHoldsAScaleBarOfItsLengthInPixels) {
  World world;
  world.min = Vec2(-50.0, -30.0);
  world.max = Vec2(50.0, 30.0);
  const WorldRaster raster(world);
  const double ppm = 8.0;
  const cv::Mat img = drawMission(world, raster, MissionDrawing{}, ppm);
  ASSERT_EQ(img.cols, 800);
  ASSERT_EQ(img.rows, 480 + kFooterHeight);
  // The bar: the longest run of black pixels in the footer's rows, 20 m = 160 px.
  int longest = 0;
  for (int v = 480; v < img.rows; ++v) {
    int run = 0;
    for (int u = 0; u < img.cols; ++u) {
      const cv::Vec3b& p = img.at<cv::Vec3b>(v, u);
      run = (p[0] == 0 && p[1] == 0 && p[2] == 0) ? run + 1 : 0;
      longest = std::max(longest, run);
    }
  }
  EXPECT_NEAR(longest, scaleBarMetres(100.0) * ppm, 1.0);
  // The north arrow: dark ink in the map's top right corner, on pale ground.
  int ink = 0;
  for (int v = 10; v < 50; ++v)
    for (int u = img.cols - 30; u < img.cols - 14; ++u) ink += img.at<cv::Vec3b>(v, u)[0] < 60;
  EXPECT_GT(ink, 20);
}

}  // namespace
