// Observers of a run: the renderer, progress output and recorders attach here, and the
// executive knows none of them. They see the run state read-only: at every event, just after it
// is recorded, and on a simulated-time schedule. An observer must not change the run; a run with
// observers is the same run, byte for byte, as one without.
#pragma once

#include "sim/mission/events.h"

namespace romie::sim {

struct RunState;

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // every event (plan, mission_start, leg_start, drill_start/end, skip, replan, collision,
  // stuck, recovery, return_start, mission_end), in time order
  virtual void on_event(const RunState& state, const Event& event) {
    (void)state;
    (void)event;
  }
  // simulated seconds between on_time calls; 0 (the default): none
  virtual double period_s() const { return 0; }
  // once for each multiple k * period_s of simulated time, after the physics step or hold that
  // reached it (one call when a hold passes several)
  virtual void on_time(const RunState& state) { (void)state; }
};

}  // namespace romie::sim
