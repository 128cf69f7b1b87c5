// Progress of a long run on stderr: the sites done of the total, the simulated time, the
// real-time factor and the wall time left at this pace. On a terminal one line rewritten in
// place each simulated minute; elsewhere (CI logs) a plain line every ten simulated minutes. An
// observer: the run is the same with or without it.
#pragma once

#include <cstdio>
#include <string>

#include "sim/mission/observer.h"
#include "sim/mission/wall_clock.h"

namespace romie::sim {

class ProgressLine final : public RunObserver {
 public:
  // writes to `out`; `in_place`: rewrite one line (a terminal); finish() ends it
  ProgressLine(std::string label, std::FILE* out, bool in_place);
  double period_s() const override { return in_place_ ? 60 : 600; }
  void on_time(const RunState& state) override;
  void finish();

 private:
  std::string label_;
  std::FILE* out_;
  bool in_place_;
  WallClock::time_point start_;
  bool wrote_ = false;
};

}  // namespace romie::sim
