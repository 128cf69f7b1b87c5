// What a finished run hands back: typed metrics, the events in time order, the trajectory and
// every site's outcome. Everything written to a run directory comes from here.
#pragma once

#include <vector>

#include "sim/mission/events.h"
#include "sim/mission/metrics.h"
#include "sim/mission/site_outcome.h"

namespace romie::sim {

struct TrajectorySample {
  double t, x, y, yaw, v;
};

struct RunRecord {
  Metrics metrics;
  std::vector<Event> events;               // one object per line of events.jsonl, in time order
  std::vector<TrajectorySample> trajectory;
  std::vector<int> planned_order;          // site indices of the first plan
  std::vector<SiteOutcome> sites;          // in the order they were handled
  bool completed = false;
};

}  // namespace romie::sim
