// Wall time, measured for the report and never read by the simulation.
#pragma once

#include <chrono>

namespace romie::sim {

using WallClock = std::chrono::steady_clock;

inline double seconds_since(WallClock::time_point start) { return std::chrono::duration<double>(WallClock::now() - start).count(); }

// adds the wall time of its scope to *total
class Stopwatch final {
 public:
  explicit Stopwatch(double* total) : total_(total), start_(WallClock::now()) {}
  ~Stopwatch() { *total_ += seconds_since(start_); }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

 private:
  double* total_;
  WallClock::time_point start_;
};

}  // namespace romie::sim
