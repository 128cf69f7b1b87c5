// The mission's rules: how the planner orders the sites, how long a drill takes, when a site
// counts as reached or is given up, the caps and the loop's rates. Static description.
#pragma once

#include <string>

#include "planner/learning_params.h"
#include "planner/problem.h"

namespace romie::sim {

struct MissionSettings {
  std::string solver;                       // empty: the planner's default
  planner::QLearningParams learning;        // a Q-learner's setting (planner.rl_params; learning_params.h)
  planner::Objective objective = planner::Objective::Open;
  int start_site = 0;                       // the robot starts on this site
  double drill_time_s = 120;
  double site_tolerance_m = 0.5;            // base_link within this of a site counts as there
  double max_speed_mps = 0;                 // 0: the robot's own limit
  bool return_to_start = false;
  double time_cap_s = 36000;                // simulated
  double leg_timeout_base_s = 120;          // a leg may take base + factor x straight distance / speed
  double leg_timeout_factor = 4;
  int max_recoveries = 3;                   // per leg, before the site is skipped
  double stuck_window_s = 15;               // no progress of stuck_progress_m in this long: stuck
  double stuck_progress_m = 0.5;
  double no_path_patience_s = 8;            // a site with no path for this long (while turning to look) is skipped
  double control_rate_hz = 20, plan_rate_hz = 1, trajectory_rate_hz = 10;

  // closed routes always come back; open ones when asked to
  bool returns_to_start() const { return return_to_start || objective == planner::Objective::Closed; }
};

}  // namespace romie::sim
