// EstimateConfirmation: an estimate viewed with empty masks by a robot that stopped
// closing in is rejected after confirm_misses sets; a robot driving up to it counts no
// miss; a mask keeps it; views from outside the band never count; a rejected place is
// refused later, another place is not.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "wildos_core/triangulation/estimate_confirmation.h"

using namespace wildos;

namespace {

constexpr int kW = 320, kH = 240;

// A camera at (0, y, 1) looking along world +y (optical x = world x, y = -world z).
PinholeCamera cameraAt(double y, bool facing_forward = true) {
  Eigen::Matrix3d K;
  K << 200, 0, 159.5, 0, 200, 119.5, 0, 0, 1;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (facing_forward)
    T.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  else
    T.linear() << -1, 0, 0, 0, 0, -1, 0, -1, 0;  // looking along -y
  T.translation() = Eigen::Vector3d(0, y, 1);
  return PinholeCamera(K, T, kH, kW);
}

const Eigen::Vector3d kEstimate(0.0, 20.0, 1.0);

std::vector<CameraSight> sight(double y, size_t mask_pixels, bool facing_forward = true) {
  return {CameraSight{cameraAt(y, facing_forward), mask_pixels}};
}

}  // namespace

TEST(EstimateConfirmation, AnEstimateViewedWithEmptyMasksByARobotThatStoppedIsRejectedAfterNMisses) {
  EstimateConfirmation c;  // 2-8 m, 4 misses
  EXPECT_EQ(c.update(kEstimate, sight(0.0, 0)), ConfirmationResult::kNotViewed);     // 20 m: too far
  EXPECT_EQ(c.update(kEstimate, sight(13.0, 0)), ConfirmationResult::kApproaching);  // 7 m, 13 m nearer
  EXPECT_EQ(c.update(kEstimate, sight(13.0, 0)), ConfirmationResult::kMiss);         // it stopped
  EXPECT_EQ(c.update(kEstimate, sight(13.1, 0)), ConfirmationResult::kMiss);         // 0.1 m is no approach
  EXPECT_EQ(c.update(kEstimate, sight(12.5, 0)), ConfirmationResult::kMiss);         // backing off is none
  EXPECT_EQ(c.misses(), 3u);
  EXPECT_FALSE(c.isRejected(kEstimate));
  EXPECT_EQ(c.update(kEstimate, sight(13.0, 0)), ConfirmationResult::kRejected);
  EXPECT_TRUE(c.isRejected(kEstimate));
  ASSERT_EQ(c.rejected().size(), 1u);
  EXPECT_TRUE(c.rejected()[0].isApprox(kEstimate));
  EXPECT_EQ(c.misses(), 0u);
}

// The orange flag of 2026-12-20 (seeds 2 and 4): its mask faded at 2-8 m while the robot
// drove up to it, and it was forgotten 0.1-0.8 m from where the robot was going. A robot
// closing in counts no miss; once it stands on the estimate and sees nothing, it does.
TEST(EstimateConfirmation, ARobotDrivingUpToTheEstimateCountsNoMissUntilItStops) {
  EstimateConfirmation c;
  for (double y = 8.0; y <= 18.8; y += 0.6)  // 12 m to 1.2 m at 0.6 m a set, no mask
    EXPECT_NE(c.update(kEstimate, sight(y, 0)), ConfirmationResult::kMiss) << "at " << 20.0 - y << " m";
  EXPECT_EQ(c.misses(), 0u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(c.update(kEstimate, sight(18.8, 0)), ConfirmationResult::kMiss);
  // A pause does not restart the count: the next approach holds it, the next stop ends it.
  EXPECT_EQ(c.update(kEstimate, sight(19.2, 0)), ConfirmationResult::kApproaching);
  EXPECT_EQ(c.misses(), 3u);
  EXPECT_EQ(c.update(kEstimate, sight(19.2, 0)), ConfirmationResult::kRejected);

  EstimateConfirmationParams no_hold;
  no_hold.approach_progress = 0.0;  // the literal band rule: 4 sets driving in reject it
  EstimateConfirmation d(no_hold);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(d.update(kEstimate, sight(13.0 + i, 0)), ConfirmationResult::kMiss);
  EXPECT_EQ(d.update(kEstimate, sight(16.0, 0)), ConfirmationResult::kRejected);
}

TEST(EstimateConfirmation, AnEstimateWhoseMaskIsThereIsKept) {
  EstimateConfirmation c;
  for (int i = 0; i < 10; ++i) {
    // An empty mask now and then (a missed detection) is forgiven by the next mask.
    const size_t pixels = i % 3 == 2 ? 0 : 500;
    const ConfirmationResult r = c.update(kEstimate, sight(12.5 + 0.5 * i, pixels));
    EXPECT_NE(r, ConfirmationResult::kRejected) << "set " << i;
  }
  EXPECT_FALSE(c.isRejected(kEstimate));
  EXPECT_TRUE(c.rejected().empty());

  // One camera with the mask among cameras without it: seen.
  std::vector<CameraSight> two = sight(15.0, 0);
  two.push_back(CameraSight{cameraAt(15.0), 80});
  EXPECT_EQ(c.update(kEstimate, two), ConfirmationResult::kSeen);
}

TEST(EstimateConfirmation, ARobotStandingOnTheEstimateCountsAMissUnlessSomeCameraSeesTheObject) {
  EstimateConfirmation c;
  // 1 m from the estimate, facing away: too close for the band, but the robot is there
  // (the first set is the robot's arrival).
  EXPECT_EQ(c.update(kEstimate, sight(19.0, 0, false)), ConfirmationResult::kApproaching);
  EXPECT_EQ(c.update(kEstimate, sight(19.0, 0, false)), ConfirmationResult::kMiss);
  std::vector<CameraSight> seen = sight(19.0, 0, false);
  seen.push_back(CameraSight{cameraAt(19.0), 40});  // another camera of the rig sees the mask
  EXPECT_EQ(c.update(kEstimate, seen), ConfirmationResult::kSeen);
  EXPECT_EQ(c.misses(), 0u);
  for (int i = 0; i < 3; ++i) c.update(kEstimate, sight(19.0, 0, false));
  EXPECT_EQ(c.update(kEstimate, sight(19.0, 0, false)), ConfirmationResult::kRejected);
}

// The golf-cart stalls of 2026-12-20: a robot stood beside a false estimate while
// the mask kept firing. A mask only in a camera that looks away from the estimate
// is on something else: it keeps nothing.
TEST(EstimateConfirmation, AMaskInACameraLookingAwayDoesNotKeepAnEstimateTheRobotStandsOn) {
  EstimateConfirmation c;
  EXPECT_EQ(c.update(kEstimate, sight(19.0, 500, false)), ConfirmationResult::kApproaching);
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(c.update(kEstimate, sight(19.0, 500, false)), ConfirmationResult::kMiss);
  EXPECT_EQ(c.update(kEstimate, sight(19.0, 500, false)), ConfirmationResult::kRejected);
  // Above the camera's image, 1 m ahead: the camera faces it, so its mask counts.
  EstimateConfirmation d;
  const Eigen::Vector3d tall(0.0, 20.0, 4.0);
  EXPECT_EQ(d.update(tall, sight(19.0, 500)), ConfirmationResult::kSeen);
  EXPECT_EQ(d.update(tall, sight(19.0, 0)), ConfirmationResult::kMiss);
}

TEST(EstimateConfirmation, ViewsOutsideTheBandOrBehindTheCameraNeverCount) {
  EstimateConfirmation c;
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(c.update(kEstimate, sight(5.0, 0)), ConfirmationResult::kNotViewed);          // 15 m
    EXPECT_EQ(c.update(kEstimate, sight(15.0, 0, false)), ConfirmationResult::kNotViewed);  // behind
    EXPECT_EQ(c.update(Eigen::Vector3d(6.0, 20.0, 1.0), sight(15.0, 0)),
              ConfirmationResult::kNotViewed);  // beside the image (at 5 m, 6 m to the side)
    EXPECT_EQ(c.update(kEstimate, {}), ConfirmationResult::kNotViewed);  // no camera
  }
  EXPECT_EQ(c.misses(), 0u);
  EXPECT_TRUE(c.rejected().empty());
  // Not-viewed sets do not break a run of misses either.
  EXPECT_EQ(c.update(kEstimate, sight(14.0, 0)), ConfirmationResult::kApproaching);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(c.update(kEstimate, sight(14.0, 0)), ConfirmationResult::kMiss);
    EXPECT_EQ(c.update(kEstimate, sight(0.0, 0)), ConfirmationResult::kNotViewed);
  }
  EXPECT_EQ(c.update(kEstimate, sight(14.0, 0)), ConfirmationResult::kRejected);
}

TEST(EstimateConfirmation, ALaterEstimateNearARejectedPointIsRefusedOneFarFromItIsNot) {
  EstimateConfirmation c;
  for (int i = 0; i < 5; ++i) c.update(kEstimate, sight(14.0, 0));  // an arrival, 4 misses
  ASSERT_EQ(c.rejected().size(), 1u);
  EXPECT_TRUE(c.isRejected(kEstimate + Eigen::Vector3d(3.0, -2.0, 5.0)));  // 3.6 m on the ground
  EXPECT_FALSE(c.isRejected(kEstimate + Eigen::Vector3d(4.0, 4.0, 0.0)));  // 5.7 m
  EXPECT_FALSE(c.isRejected(Eigen::Vector3d(-17.5, 69.4, 0.6)));
  c.restart();  // a reset keeps the rejected places
  EXPECT_TRUE(c.isRejected(kEstimate));
  c.clear();  // another object: forgotten
  EXPECT_FALSE(c.isRejected(kEstimate));
}

TEST(EstimateConfirmation, MissesOfAnotherPlaceDoNotCount) {
  EstimateConfirmation c;
  for (int i = 0; i < 4; ++i) c.update(kEstimate, sight(14.0, 0));
  EXPECT_EQ(c.misses(), 3u);
  // The estimate jumps 10 m: its count starts anew (the robot, 6 m from it, arrives anew).
  const Eigen::Vector3d moved = kEstimate + Eigen::Vector3d(0.0, 10.0, 0.0);
  EXPECT_EQ(c.update(moved, sight(24.0, 0)), ConfirmationResult::kApproaching);
  EXPECT_EQ(c.update(moved, sight(24.0, 0)), ConfirmationResult::kMiss);
  EXPECT_EQ(c.misses(), 1u);
  c.confirm();  // a LiDAR fix at the estimate
  EXPECT_EQ(c.misses(), 0u);
}

TEST(EstimateConfirmation, AnEstimateUnderTheRobotIsUnderfootWhateverTheMasksShow) {
  EstimateConfirmation c;  // footprint_radius 0.3 m
  // The rig (the cameras' mean position) stands 0.2 m from the estimate, a mask in view.
  std::vector<CameraSight> rig = sight(19.8, 40);
  rig.push_back(CameraSight{cameraAt(20.2, false), 0});
  EXPECT_TRUE(c.underfoot(kEstimate, rig));
  // 1 m off it is not underfoot: the confirmation decides, and the mask keeps it.
  EXPECT_FALSE(c.underfoot(kEstimate, sight(19.0, 40)));
  EXPECT_FALSE(c.underfoot(kEstimate, {}));
  EXPECT_FALSE(c.isRejected(kEstimate));  // underfoot is not a rejected place
  EstimateConfirmationParams off;
  off.footprint_radius = 0.0;
  EXPECT_FALSE(EstimateConfirmation(off).underfoot(kEstimate, rig));
}

TEST(EstimateConfirmation, RefusesBadParameters) {
  EstimateConfirmationParams p;
  p.confirm_min_range = 9.0;  // above confirm_range
  EXPECT_THROW(EstimateConfirmation{p}, std::invalid_argument);
  p = {};
  p.confirm_misses = 0;
  EXPECT_THROW(EstimateConfirmation{p}, std::invalid_argument);
  p = {};
  p.reject_radius = -1.0;
  EXPECT_THROW(EstimateConfirmation{p}, std::invalid_argument);
  p = {};
  p.footprint_radius = NAN;
  EXPECT_THROW(EstimateConfirmation{p}, std::invalid_argument);
  p = {};
  p.approach_progress = -0.1;
  EXPECT_THROW(EstimateConfirmation{p}, std::invalid_argument);
  EXPECT_NO_THROW(EstimateConfirmation{});
}

// A live reconfiguration: the count so far and the rejected places survive new parameters.
TEST(EstimateConfirmation, SetParamsKeepsTheCountAndRefusesBadValues) {
  EstimateConfirmation c;
  c.reject(Eigen::Vector3d(50.0, 0.0, 0.0));
  c.update(kEstimate, sight(13.0, 0));
  c.update(kEstimate, sight(13.0, 0));
  ASSERT_EQ(c.misses(), 1u);
  EstimateConfirmationParams p = c.params();
  p.confirm_misses = 2;
  c.setParams(p);
  EXPECT_EQ(c.misses(), 1u);
  EXPECT_TRUE(c.isRejected(Eigen::Vector3d(50.0, 0.0, 0.0)));
  EXPECT_EQ(c.update(kEstimate, sight(13.0, 0)), ConfirmationResult::kRejected);  // the 2nd miss, tuned
  p.confirm_range = 1.0;  // below confirm_min_range
  EXPECT_THROW(c.setParams(p), std::invalid_argument);
  EXPECT_EQ(c.params().confirm_misses, 2u);
  EXPECT_EQ(c.params().confirm_range, 8.0);
}
