#include "sim/navigation/path_follower.h"

#include <cmath>

#include <gtest/gtest.h>

namespace romie::sim {
namespace {

const FollowerSettings kSettings;

TEST(RegulatedPurePursuit, CurvatureOfThePursuitArc) {
  EXPECT_DOUBLE_EQ(pursuit_curvature({2, 0}), 0.0);
  EXPECT_DOUBLE_EQ(pursuit_curvature({1, 1}), 1.0);    // the unit circle through (1, 1) tangent to x
  EXPECT_DOUBLE_EQ(pursuit_curvature({1, -1}), -1.0);  // to the right: clockwise
}

TEST(RegulatedPurePursuit, SpeedRegulations) {
  EXPECT_DOUBLE_EQ(regulated_speed(1.2, 0.0, 5.0, 50.0, kSettings), 1.2);
  EXPECT_NEAR(regulated_speed(1.2, 1.0 / 0.75, 5.0, 50.0, kSettings), 0.6, 1e-12);  // radius half the regulated minimum
  EXPECT_NEAR(regulated_speed(1.2, 0.0, 0.5, 50.0, kSettings), 0.6, 1e-12);         // half the slow-down clearance
  EXPECT_NEAR(regulated_speed(1.2, 0.0, 5.0, 1.0, kSettings), 0.6, 1e-12);          // half the approach distance
  EXPECT_DOUBLE_EQ(regulated_speed(1.2, 0.0, 0.0, 0.0, kSettings), kSettings.min_speed_mps);
  EXPECT_DOUBLE_EQ(lookahead_distance(1.0, kSettings), 1.5);
  EXPECT_DOUBLE_EQ(lookahead_distance(0.0, kSettings), kSettings.min_lookahead_m);
}

TEST(RegulatedPurePursuit, FollowsAStraightPathAtFullSpeed) {
  PathFollower f(kSettings);
  f.set_path({{0, 0}, {20, 0}});
  const robot::Twist t = f.command({0, 0, 0}, 1.0, 5.0, 1.2, 0.8);
  EXPECT_DOUBLE_EQ(t.v, 1.2);
  EXPECT_DOUBLE_EQ(t.omega, 0.0);
}

TEST(RegulatedPurePursuit, SteersBackOntoThePath) {
  PathFollower f(kSettings);
  f.set_path({{0, 0}, {20, 0}});
  const robot::Twist left_of_path = f.command({2, 0.5, 0}, 1.0, 5.0, 1.2, 0.8);
  EXPECT_GT(left_of_path.v, 0);
  EXPECT_LT(left_of_path.omega, 0);  // turn right, toward y = 0
  EXPECT_GE(f.progress(), 0u);
}

TEST(RegulatedPurePursuit, TurnsOnTheSpotWhenThePathStartsBehind) {
  PathFollower f(kSettings);
  f.set_path({{0, 0}, {-10, 0}});
  const robot::Twist t = f.command({0, 0, 0}, 0.0, 5.0, 1.2, 0.8);
  EXPECT_EQ(t.v, 0.0);
  EXPECT_NEAR(std::abs(t.omega), 0.8, 1e-12);
}

TEST(RegulatedPurePursuit, TightCurvesKeepTheYawRateLimit) {
  PathFollower f(kSettings);
  f.set_path({{0, 0}, {0.3, 0.6}, {0.3, 3}});
  const robot::Twist t = f.command({0, 0, 0.6}, 0.5, 5.0, 1.2, 0.3);
  EXPECT_LE(std::abs(t.omega), 0.3 + 1e-12);
}

}  // namespace
}  // namespace romie::sim
