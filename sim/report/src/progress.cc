#include "sim/report/progress.h"

#include "sim/mission/run_state.h"

namespace romie::sim {

ProgressLine::ProgressLine(std::string label, std::FILE* out, bool in_place)
    : label_(std::move(label)), out_(out), in_place_(in_place), start_(WallClock::now()) {}

void ProgressLine::on_time(const RunState& state) {
  const double wall = seconds_since(start_), sim = state.now_s();
  const int total = static_cast<int>(state.scenario.sites_xy.size());
  const int done = static_cast<int>(state.sites.size());  // drilled or skipped (none is "not reached" before the end)
  // the wall time the remaining sites take at this run's pace so far
  char left[48] = "";
  if (done > 0) std::snprintf(left, sizeof left, ", about %.0f s left", wall / done * (total - done));
  std::fprintf(out_, "%s%s: sites %d/%d, simulated %.0f s, %.0fx real time%s%s", in_place_ ? "\r" : "", label_.c_str(), done, total, sim,
               wall > 0 ? sim / wall : 0.0, left, in_place_ ? "   " : "\n");
  std::fflush(out_);
  wrote_ = in_place_;
}

void ProgressLine::finish() {
  if (wrote_) std::fprintf(out_, "\n");
  wrote_ = false;
}

}  // namespace romie::sim
