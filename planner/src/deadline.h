// A wall-clock deadline, checked by iterative solvers and by the bounds' loops when a time
// limit covers them. An infinite one never passes.
#pragma once

#include <algorithm>
#include <chrono>

namespace romie::planner {

class Deadline {
 public:
  explicit Deadline(double seconds) : start_(std::chrono::steady_clock::now()), seconds_(seconds) {}
  bool passed() const { return elapsed() >= seconds_; }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  // seconds left, 0 once passed (infinite for an infinite deadline)
  double remaining() const { return std::max(0.0, seconds_ - elapsed()); }

 private:
  std::chrono::steady_clock::time_point start_;
  double seconds_;
};

}  // namespace romie::planner
