// One leg driven to its goal: the loop of checks, scans, control ticks and physics steps.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "sim/mission/run_state.h"
#include "sim/mission/scheduler.h"
#include "sim/mission/site_outcome.h"

namespace romie::sim {

struct LegResult {
  enum class End { Reached, Skipped, TimeCap, Interrupted } end = End::Reached;
  std::optional<SkipReason> reason;  // Skipped: why
};

// drive toward `goal` (state.target_site says which site, -1 for the way back) until it is
// reached, given up or the run's time is up
LegResult drive_leg(RunState& state, Scheduler& scheduler, const Eigen::Vector2d& goal, double v_max);

}  // namespace romie::sim
