#include "robot/drive_model.h"

#include <cmath>

#include <gtest/gtest.h>

namespace romie::robot {
namespace {

const DriveLimits kLimits{1.2, 0.5, 0.8, 1.5, 8.0};
const DriveGeometry kGeometry{0.2, 1.0, 1.0};

TEST(DriveModel, StraightCommandTurnsBothSidesAlike) {
  const WheelSpeeds w = wheel_speeds({1.0, 0.0}, kGeometry);
  EXPECT_DOUBLE_EQ(w.left, 5.0);
  EXPECT_DOUBLE_EQ(w.right, 5.0);
}

TEST(DriveModel, TurnInPlaceSpinsSidesOppositely) {
  const WheelSpeeds w = wheel_speeds({0.0, 0.5}, kGeometry);
  EXPECT_DOUBLE_EQ(w.left, -1.25);   // 0.5 rad/s x 0.5 m / 0.2 m
  EXPECT_DOUBLE_EQ(w.right, 1.25);
}

TEST(DriveModel, TrackScaleWidensTheEffectiveTrack) {
  DriveGeometry g = kGeometry;
  g.track_scale = 1.5;
  EXPECT_DOUBLE_EQ(wheel_speeds({0.0, 0.4}, g).right, 0.4 * 0.75 / 0.2);
}

TEST(DriveModel, ClampsToSpeedLimits) {
  const Twist t = clamp_twist({5.0, -3.0}, kLimits, kGeometry);
  EXPECT_DOUBLE_EQ(t.v, 1.2);
  EXPECT_DOUBLE_EQ(t.omega, -0.8);
}

TEST(DriveModel, WheelLimitScalesSpeedAndTurnTogether) {
  // 1.2 m/s and 0.8 rad/s need the outer wheels at (1.2 + 0.4) / 0.2 = 8 rad/s: exactly the limit;
  // a 6 rad/s limit must slow both, keeping the curvature omega / v
  DriveLimits slow = kLimits;
  slow.max_wheel_speed = 6.0;
  const Twist t = clamp_twist({1.2, 0.8}, slow, kGeometry);
  EXPECT_NEAR(t.omega / t.v, 0.8 / 1.2, 1e-12);
  const WheelSpeeds w = wheel_speeds(t, kGeometry);
  EXPECT_NEAR(std::max(std::abs(w.left), std::abs(w.right)), 6.0, 1e-12);
}

TEST(DriveModel, NanCommandStops) {
  const Twist t = clamp_twist({std::nan(""), 0.1}, kLimits, kGeometry);
  EXPECT_EQ(t.v, 0.0);
  EXPECT_EQ(t.omega, 0.0);
}

TEST(DriveModel, RampsAtTheAccelerationLimit) {
  DriveModel d(kLimits, kGeometry);
  d.command({1.0, 0.0});
  for (int i = 0; i < 100; ++i) d.step(0.01);  // 1 s at 0.5 m/s^2
  EXPECT_NEAR(d.applied().v, 0.5, 1e-12);
  for (int i = 0; i < 200; ++i) d.step(0.01);
  EXPECT_DOUBLE_EQ(d.applied().v, 1.0);  // reached, not overshot
  d.command({0.0, 0.0});
  d.step(0.01);
  EXPECT_NEAR(d.applied().v, 0.995, 1e-12);
}

TEST(DriveModel, RampHelperMovesAtMostRateTimesDt) {
  EXPECT_DOUBLE_EQ(ramp(0.0, 1.0, 2.0, 0.1), 0.2);
  EXPECT_DOUBLE_EQ(ramp(0.0, 0.1, 2.0, 0.1), 0.1);
  EXPECT_DOUBLE_EQ(ramp(1.0, -1.0, 2.0, 0.1), 0.8);
}

}  // namespace
}  // namespace romie::robot
