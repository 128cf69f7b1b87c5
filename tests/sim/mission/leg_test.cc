// The leg's rules driven with synthetic times and positions: no Bullet, no map.
#include "sim/mission/leg.h"

#include <gtest/gtest.h>

namespace romie::sim {
namespace {

MissionSettings rules() {
  MissionSettings m;
  m.site_tolerance_m = 0.5;
  m.time_cap_s = 1000;
  m.leg_timeout_base_s = 100;
  m.leg_timeout_factor = 4;
  m.max_recoveries = 2;
  m.stuck_window_s = 15;
  m.stuck_progress_m = 0.5;
  m.no_path_patience_s = 8;
  m.plan_rate_hz = 1;
  return m;
}

const Eigen::Vector2d kFrom(0, 0), kGoal(10, 0);

TEST(Leg, ArrivesWithinTheSiteTolerance) {
  const MissionSettings m = rules();
  Leg leg(m, kGoal, kFrom, 50, 1.0);
  EXPECT_EQ(leg.check(50, kFrom), LegCheck::Continue);
  EXPECT_EQ(leg.check(60, {9.4, 0.1}), LegCheck::Continue);  // 0.61 m short
  EXPECT_EQ(leg.check(61, {9.6, 0.1}), LegCheck::Reached);
}

TEST(Leg, TimesOutAfterItsAllowanceAndTheRunCapComesFirst) {
  const MissionSettings m = rules();
  Leg leg(m, kGoal, kFrom, 50, 1.0);
  EXPECT_DOUBLE_EQ(leg.timeout_s(), 100 + 4 * 10.0 / 1.0);
  EXPECT_EQ(leg.check(50 + 140, kFrom), LegCheck::Continue);
  EXPECT_EQ(leg.check(50 + 140.01, kFrom), LegCheck::TimedOut);
  EXPECT_EQ(leg.timeout_reason().cause, SkipCause::Timeout);
  EXPECT_EQ(leg.timeout_reason().text(), "timeout: not there after 140 s");
  // the run's time cap beats both the timeout and arrival
  EXPECT_EQ(leg.check(1000, kGoal), LegCheck::TimeCap);
}

TEST(Leg, PlansWhenItHasNoPathAndOnceAPeriodWhenItHas) {
  const MissionSettings m = rules();
  Leg leg(m, kGoal, kFrom, 0, 1.0);
  EXPECT_TRUE(leg.wants_plan(0));
  EXPECT_FALSE(leg.on_plan(0, PlanStatus::Found).has_value());
  EXPECT_TRUE(leg.has_path());
  EXPECT_FALSE(leg.wants_plan(0.5));
  EXPECT_TRUE(leg.wants_plan(1.0));
}

TEST(Leg, NoPathGivesTheSiteUpAfterThePatienceWithItsCause) {
  const MissionSettings m = rules();
  Leg enclosed(m, kGoal, kFrom, 0, 1.0);
  EXPECT_FALSE(enclosed.on_plan(1, PlanStatus::NoPath).has_value());  // the patience starts here
  EXPECT_FALSE(enclosed.has_path());
  EXPECT_TRUE(enclosed.wants_plan(1.5));                              // no path: ask again at once
  EXPECT_FALSE(enclosed.on_plan(9, PlanStatus::NoPath).has_value());  // 8 s: not yet over
  const auto why = enclosed.on_plan(9.5, PlanStatus::NoPath);
  ASSERT_TRUE(why.has_value());
  EXPECT_EQ(why->cause, SkipCause::Enclosed);
  EXPECT_EQ(why->text(), "no path: the site is enclosed by sensed obstacles");
  // a path found in between starts the patience again
  Leg boxed(m, kGoal, kFrom, 0, 1.0);
  EXPECT_FALSE(boxed.on_plan(1, PlanStatus::StartBlocked).has_value());
  EXPECT_FALSE(boxed.on_plan(5, PlanStatus::Found).has_value());
  EXPECT_FALSE(boxed.on_plan(10, PlanStatus::StartBlocked).has_value());
  EXPECT_FALSE(boxed.on_plan(18, PlanStatus::StartBlocked).has_value());
  const auto boxed_why = boxed.on_plan(18.5, PlanStatus::StartBlocked);
  ASSERT_TRUE(boxed_why.has_value());
  EXPECT_EQ(boxed_why->cause, SkipCause::BoxedIn);
  // a goal in an obstacle is given up at once
  Leg blocked(m, kGoal, kFrom, 0, 1.0);
  const auto blocked_why = blocked.on_plan(0, PlanStatus::GoalBlocked);
  ASSERT_TRUE(blocked_why.has_value());
  EXPECT_EQ(blocked_why->cause, SkipCause::GoalBlocked);
}

TEST(Leg, StuckRecoversUntilTheRecoveriesRunOutThenGivesUp) {
  const MissionSettings m = rules();
  Leg leg(m, kGoal, kFrom, 0, 1.0);
  ASSERT_TRUE(!leg.on_plan(0, PlanStatus::Found));
  // moving: 0.5 m within each 15 s window
  EXPECT_EQ(leg.on_progress(10, {0.5, 0}), LegProgress::Moving);
  EXPECT_EQ(leg.on_progress(24, {0.9, 0}), LegProgress::Moving);  // 14 s since the last progress
  EXPECT_EQ(leg.on_progress(25.1, {0.9, 0}), LegProgress::Recover);
  EXPECT_EQ(leg.recoveries(), 1);
  leg.recovered(27, {0.6, 0});
  EXPECT_FALSE(leg.has_path());  // plan afresh after a recovery
  EXPECT_EQ(leg.on_progress(41, {0.7, 0}), LegProgress::Moving);  // the window counts from the recovery
  EXPECT_EQ(leg.on_progress(42.1, {0.7, 0}), LegProgress::Recover);
  EXPECT_EQ(leg.recoveries(), 2);
  leg.recovered(44, {0.7, 0});
  EXPECT_EQ(leg.on_progress(59.1, {0.8, 0}), LegProgress::GiveUp);
  EXPECT_EQ(leg.recoveries(), 2);
  EXPECT_EQ(leg.stuck_reason().cause, SkipCause::Stuck);
  EXPECT_EQ(leg.stuck_reason().text(), "stuck: no progress after 2 recoveries");
}

TEST(Leg, GoingRoundAnObstacleAwayFromTheSiteIsProgress) {
  const MissionSettings m = rules();
  Leg leg(m, kGoal, kFrom, 0, 1.0);
  for (int k = 1; k <= 10; ++k) EXPECT_EQ(leg.on_progress(10.0 * k, {-0.6 * k, 0.3 * k}), LegProgress::Moving) << k;
}

}  // namespace
}  // namespace romie::sim
