#include "sim/world/sim_clock.h"

#include <cmath>
#include <stdexcept>

namespace romie::sim {

SimClock::SimClock(double step_s) : step_us_(std::llround(step_s * 1e6)) {
  if (!(step_s > 0) || step_us_ < 1) throw std::invalid_argument("physics step must be at least 1 microsecond");
}

void SimClock::advance(double seconds) {
  if (!(seconds >= 0)) throw std::invalid_argument("cannot advance the clock by a negative or NaN time");
  now_us_ += std::llround(seconds * 1e6);
}

}  // namespace romie::sim
