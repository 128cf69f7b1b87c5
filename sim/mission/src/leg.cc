#include "sim/mission/leg.h"

#include <cmath>

namespace romie::sim {

Leg::Leg(const MissionSettings& mission, const Eigen::Vector2d& goal, const Eigen::Vector2d& from, double now_s, double v_max)
    : mission_(mission),
      goal_(goal),
      start_s_(now_s),
      timeout_s_(mission.leg_timeout_base_s + mission.leg_timeout_factor * (goal - from).norm() / v_max),
      last_progress_s_(now_s),
      next_plan_s_(now_s),
      checkpoint_(from) {}

LegCheck Leg::check(double now_s, const Eigen::Vector2d& xy) const {
  if (now_s >= mission_.time_cap_s) return LegCheck::TimeCap;
  if (now_s - start_s_ > timeout_s_) return LegCheck::TimedOut;
  if ((goal_ - xy).norm() <= mission_.site_tolerance_m) return LegCheck::Reached;
  return LegCheck::Continue;
}

std::optional<SkipReason> Leg::on_plan(double now_s, PlanStatus status) {
  next_plan_s_ = now_s + 1.0 / mission_.plan_rate_hz;
  if (status == PlanStatus::Found) {
    have_path_ = true;
    no_path_since_s_ = -1;
    return std::nullopt;
  }
  have_path_ = false;
  if (status == PlanStatus::GoalBlocked) return SkipReason{SkipCause::GoalBlocked, 0};
  if (no_path_since_s_ < 0) no_path_since_s_ = now_s;
  if (now_s - no_path_since_s_ > mission_.no_path_patience_s)
    return SkipReason{status == PlanStatus::StartBlocked ? SkipCause::BoxedIn : SkipCause::Enclosed, 0};
  return std::nullopt;
}

LegProgress Leg::on_progress(double now_s, const Eigen::Vector2d& xy) {
  // progress as Nav2's progress checker sees it: the robot must move stuck_progress_m from where
  // it last did within stuck_window_s (going round an obstacle may take it away from the site
  // for a while; that is progress too)
  if ((xy - checkpoint_).norm() >= mission_.stuck_progress_m) checkpoint_ = xy, last_progress_s_ = now_s;
  if (now_s - last_progress_s_ <= mission_.stuck_window_s) return LegProgress::Moving;
  if (recoveries_ >= mission_.max_recoveries) return LegProgress::GiveUp;
  ++recoveries_;
  return LegProgress::Recover;
}

void Leg::recovered(double now_s, const Eigen::Vector2d& xy) {
  have_path_ = false;
  checkpoint_ = xy;
  last_progress_s_ = now_s;
}

SkipReason Leg::timeout_reason() const { return {SkipCause::Timeout, std::lround(timeout_s_)}; }

SkipReason Leg::stuck_reason() const { return {SkipCause::Stuck, recoveries_}; }

}  // namespace romie::sim
