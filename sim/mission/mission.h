// The mission executive: orders the sites with the planner, then drives leg by leg through the
// sense -> map -> plan -> follow loop at fixed rates on the physics clock, drills at each site
// (stationary: the clock advances without physics), skips a site it cannot reach with a typed
// reason and re-plans the rest from where the robot stands. Deterministic: a run is a function of
// its scenario and seed (wall-clock time is measured for the report, never used).
#pragma once

#include <atomic>
#include <cstdint>
#include <vector>

#include "sim/mission/observer.h"
#include "sim/mission/run_record.h"
#include "sim/mission/scenario.h"

namespace romie::sim {

// run the scenario with `seed` (sensor noise and planner); the observers see the run as it goes
// and must outlive the call. When `interrupt` turns true (a signal handler's flag) the run ends
// where it stands, end_reason interrupted, with what was done so far.
RunRecord run_mission(const Scenario& scenario, std::uint64_t seed, const std::vector<RunObserver*>& observers = {},
                      const std::atomic<bool>* interrupt = nullptr);

}  // namespace romie::sim
