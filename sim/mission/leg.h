// The rules of one leg, as decisions on time and position alone (no Bullet, no map): when the
// site counts as reached, when the leg's time or the run's is up, when to ask the local planner
// again, when a missing path or a lack of progress gives the site up, and when to recover first.
// The executive feeds it what happened; tests feed it synthetic inputs.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "sim/mission/mission_settings.h"
#include "sim/mission/site_outcome.h"
#include "sim/navigation/local_planner.h"

namespace romie::sim {

// what the leg says before each physics step
enum class LegCheck { Continue, Reached, TimedOut, TimeCap };

// what the leg says after each control step's command
enum class LegProgress { Moving, Recover, GiveUp };

class Leg {
 public:
  // a leg toward `goal` begun at `now_s` from `from`; its allowance is the mission's base plus
  // factor x straight distance / top speed
  Leg(const MissionSettings& mission, const Eigen::Vector2d& goal, const Eigen::Vector2d& from, double now_s, double v_max);

  // before each physics step: the run's time cap first, then the leg's timeout, then arrival
  LegCheck check(double now_s, const Eigen::Vector2d& xy) const;

  // at a control step: true when there is no path to follow or the re-plan period is up
  bool wants_plan(double now_s) const { return !have_path_ || now_s >= next_plan_s_; }

  // the local planner's answer at `now_s`: nothing while the leg goes on (a path, or none yet
  // within the patience), else why the site is given up
  std::optional<SkipReason> on_plan(double now_s, PlanStatus status);

  // after a control step's command, with the robot at `xy`: moving while it has made
  // stuck_progress_m within stuck_window_s; else Recover (counted) until the recoveries run out
  LegProgress on_progress(double now_s, const Eigen::Vector2d& xy);

  // a recovery is over with the robot at `xy`: plan afresh, progress counted from here
  void recovered(double now_s, const Eigen::Vector2d& xy);

  SkipReason timeout_reason() const;
  SkipReason stuck_reason() const;
  bool has_path() const { return have_path_; }
  int recoveries() const { return recoveries_; }
  const Eigen::Vector2d& goal() const { return goal_; }
  double timeout_s() const { return timeout_s_; }

 private:
  const MissionSettings& mission_;
  Eigen::Vector2d goal_;
  double start_s_, timeout_s_;
  double last_progress_s_, no_path_since_s_ = -1, next_plan_s_;
  Eigen::Vector2d checkpoint_;
  int recoveries_ = 0;
  bool have_path_ = false;
};

}  // namespace romie::sim
