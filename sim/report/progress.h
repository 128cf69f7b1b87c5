// Progress of a long run on a terminal: one line rewritten in place each simulated minute with
// the sites done, the simulated time and the real-time factor. An observer: the run is the same
// with or without it.
#pragma once

#include <cstdio>
#include <string>

#include "sim/mission/observer.h"
#include "sim/mission/wall_clock.h"

namespace romie::sim {

class ProgressLine final : public RunObserver {
 public:
  // writes to `out` (stderr for romie run); finish() ends the line
  ProgressLine(std::string label, std::FILE* out);
  double period_s() const override { return 60; }
  void on_time(const RunState& state) override;
  void finish();

 private:
  std::string label_;
  std::FILE* out_;
  WallClock::time_point start_;
  bool wrote_ = false;
};

}  // namespace romie::sim
