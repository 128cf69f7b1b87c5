#include "sim/report/progress.h"

#include "sim/mission/run_state.h"

namespace romie::sim {

ProgressLine::ProgressLine(std::string label, std::FILE* out) : label_(std::move(label)), out_(out), start_(WallClock::now()) {}

void ProgressLine::on_time(const RunState& state) {
  const double wall = seconds_since(start_), sim = state.now_s();
  const int done = state.counters.drilled + static_cast<int>(state.sites_skipped());
  std::fprintf(out_, "\r%s: sites %d/%zu, simulated %.0f s, %.0fx real time   ", label_.c_str(), done, state.scenario.sites_xy.size(), sim,
               wall > 0 ? sim / wall : 0.0);
  std::fflush(out_);
  wrote_ = true;
}

void ProgressLine::finish() {
  if (wrote_) std::fprintf(out_, "\n");
  wrote_ = false;
}

}  // namespace romie::sim
