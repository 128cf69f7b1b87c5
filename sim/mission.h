// The mission executive: orders the sites with the planner, then drives leg by leg through the
// sense -> map -> plan -> follow loop at fixed rates on the physics clock, drills at each site
// (stationary: the clock advances without physics), skips a site it cannot reach with a typed
// reason and re-plans the rest from where the robot stands. Deterministic: a run is a function of
// its scenario and seed (wall-clock time is measured for the report, never used).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/scenario.h"

namespace romie::sim {

enum class SiteOutcome { Pending, Drilled, Skipped };

struct SiteRecord {
  int site = -1;
  SiteOutcome outcome = SiteOutcome::Pending;
  std::string reason;       // why it was skipped
  double time_s = 0;        // when it was drilled or skipped
  double arrival_error_m = 0;
};

struct TrajectorySample {
  double t, x, y, yaw, v;
};

struct Progress {
  int done = 0, total = 0;
  double sim_time_s = 0, wall_time_s = 0;
};

struct RunRecord {
  nlohmann::json metrics;
  std::vector<nlohmann::json> events;        // one object per line of events.jsonl, in time order
  std::vector<TrajectorySample> trajectory;
  std::vector<int> planned_order;            // site indices of the first plan
  std::vector<SiteRecord> sites;             // in the order they were handled
  bool completed = false;
};

// run the scenario with `seed` (sensor noise and planner); `progress` is called about once per
// simulated minute with what has been done
RunRecord run_mission(const Scenario& scenario, std::uint64_t seed, const std::function<void(const Progress&)>& progress = {});

}  // namespace romie::sim
