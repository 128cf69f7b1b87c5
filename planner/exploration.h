// Q-learning's random draws, made cheap without changing the process they sample.
//
// EpsilonGreedyCoin: explore with probability epsilon, then decay epsilon by `decay` while it is
// above `floor`. Once it has stopped decaying every step explores with the same probability, so
// the runs of greedy steps between two explorations are geometric: one draw per exploration
// instead of one per step (about 100 times fewer at epsilon 0.01).
// FairCoin: double Q-learning's choice of table, one bit per step out of a 64-bit draw.
#pragma once

#include <cstdint>
#include <random>

namespace romie::planner {

class EpsilonGreedyCoin {
 public:
  EpsilonGreedyCoin(double epsilon, double decay, double floor) : epsilon_(epsilon), decay_(decay), floor_(floor) {}

  double epsilon() const { return epsilon_; }

  // whether this step explores
  template <class Rng>
  bool explore(Rng& rng) {
    if (epsilon_ > floor_) {
      const bool x = unit_(rng) < epsilon_;
      epsilon_ *= decay_;
      return x;
    }
    if (epsilon_ <= 0) return false;
    if (greedy_run_ < 0) greedy_run_ = epsilon_ >= 1 ? 0 : std::geometric_distribution<long>(epsilon_)(rng);
    if (greedy_run_ > 0) {
      --greedy_run_;
      return false;
    }
    greedy_run_ = -1;  // this step explores; the next step draws the next run
    return true;
  }

 private:
  double epsilon_, decay_, floor_;
  long greedy_run_ = -1;  // greedy steps left before the next exploration; -1: not drawn
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
};

class FairCoin {
 public:
  template <class Rng>
  int flip(Rng& rng) {
    static_assert(Rng::min() == 0 && Rng::max() == ~std::uint64_t{0}, "needs 64 random bits per draw");
    if (left_ == 0) bits_ = rng(), left_ = 64;
    --left_;
    const int b = static_cast<int>(bits_ & 1);
    bits_ >>= 1;
    return b;
  }

 private:
  std::uint64_t bits_ = 0;
  int left_ = 0;
};

}  // namespace romie::planner
