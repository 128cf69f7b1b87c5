// Simulated time in whole microseconds: a fixed physics step, plus stationary phases (drilling)
// that advance time without stepping physics. No wall clock anywhere in here.
#pragma once

#include <cstdint>

namespace romie::sim {

class SimClock {
 public:
  // `step_s` is rounded to whole microseconds and must be at least one
  explicit SimClock(double step_s);

  // one physics step
  void tick() { now_us_ += step_us_, ++steps_; }
  // advance by `seconds` (rounded to microseconds) without physics
  void advance(double seconds);

  double now_s() const { return static_cast<double>(now_us_) * 1e-6; }
  std::int64_t now_us() const { return now_us_; }
  std::int64_t steps() const { return steps_; }
  double step_s() const { return static_cast<double>(step_us_) * 1e-6; }
  std::int64_t step_us() const { return step_us_; }

 private:
  std::int64_t step_us_;
  std::int64_t now_us_ = 0;
  std::int64_t steps_ = 0;
};

}  // namespace romie::sim
