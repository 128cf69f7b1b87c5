// Q-learning's random draws, made cheap without changing the process they sample.
//
// EpsilonGreedyCoin: explore with probability epsilon, then decay epsilon by `decay` while it is
// above `floor`. Once it has stopped decaying every step explores with the same probability, so
// the runs of greedy steps between two explorations are geometric: one draw per exploration
// instead of one per step (about 100 times fewer at epsilon 0.01). The length of the current run
// is known ahead, so a learner can pass over greedy steps it need not compute (skip()).
// FairCoin: double Q-learning's choice of table, one bit per step out of a 64-bit draw.
#pragma once

#include <cstdint>
#include <limits>
#include <random>

namespace romie::planner {

class EpsilonGreedyCoin {
 public:
  EpsilonGreedyCoin(double epsilon, double decay, double floor) : epsilon_(epsilon), decay_(decay), floor_(floor) {}

  double epsilon() const { return epsilon_; }

  // how many of the coming steps are sure to be greedy: 0 while epsilon decays (each step then
  // draws), the rest of the current run after the floor. Draws the run when explore() would, so
  // the draws stay in order; skip(k) then stands for k calls of explore(), all of them greedy
  template <class Rng>
  long greedy_ahead(Rng& rng) {
    if (epsilon_ > floor_) return 0;
    if (epsilon_ <= 0) return kNever;
    if (greedy_run_ < 0) greedy_run_ = epsilon_ >= 1 ? 0 : std::geometric_distribution<long>(epsilon_)(rng);
    return greedy_run_;
  }
  void skip(long k) {
    if (k > 0 && epsilon_ > 0) greedy_run_ -= k;
  }
  static constexpr long kNever = std::numeric_limits<long>::max();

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
  // stands for k flips
  template <class Rng>
  void skip(Rng& rng, long k) {
    while (k > 0) {
      if (left_ == 0) bits_ = rng(), left_ = 64;
      const int m = k < left_ ? int(k) : left_;
      bits_ = m == 64 ? 0 : bits_ >> m;
      left_ -= m, k -= m;
    }
  }

 private:
  std::uint64_t bits_ = 0;
  int left_ = 0;
};

}  // namespace romie::planner
