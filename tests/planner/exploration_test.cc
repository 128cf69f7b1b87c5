#include "planner/src/learning/exploration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace romie::planner {
namespace {

// while epsilon decays, every step is the plain coin: one uniform draw against the current epsilon
TEST(EpsilonGreedyCoin, DecaysAsAPlainCoinPerStepWould) {
  std::mt19937_64 rng(7), plain(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  EpsilonGreedyCoin coin(0.99, 0.995, 0.01);
  double epsilon = 0.99;
  int steps = 0;
  for (; epsilon > 0.01; ++steps) {
    ASSERT_EQ(coin.explore(rng), unit(plain) < epsilon) << "step " << steps;
    epsilon *= 0.995;
    ASSERT_DOUBLE_EQ(coin.epsilon(), epsilon);
  }
  EXPECT_EQ(steps, 917);  // 0.99 * 0.995^917 < 0.01 <= 0.99 * 0.995^916
}

// after the floor, a run of geometric gaps explores with the floor's probability, at random:
// the share of exploring steps, and of two exploring steps in a row, match epsilon and epsilon^2
TEST(EpsilonGreedyCoin, ExploresAtTheFloorsRateOnceEpsilonStopsDecaying) {
  std::mt19937_64 rng(11);
  EpsilonGreedyCoin coin(0.5, 0.5, 0.02);  // 0.5, 0.25, ..., 0.015625: at the floor after 5 steps
  for (int i = 0; i < 5; ++i) coin.explore(rng);
  const double p = coin.epsilon();
  ASSERT_DOUBLE_EQ(p, 0.015625);
  const long n = 4'000'000;
  long explored = 0, pairs = 0;
  bool last = false;
  for (long i = 0; i < n; ++i) {
    const bool x = coin.explore(rng);
    explored += x;
    pairs += x && last;
    last = x;
  }
  const double sigma = std::sqrt(p * (1 - p) / n);
  EXPECT_NEAR(double(explored) / n, p, 5 * sigma);
  EXPECT_NEAR(double(pairs) / n, p * p, 5 * std::sqrt(p * p / n));
}

TEST(EpsilonGreedyCoin, NeverExploresAtZeroAndAlwaysAtOne) {
  std::mt19937_64 rng(3);
  EpsilonGreedyCoin never(0.0, 0.9, 0.0), always(1.0, 1.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_FALSE(never.explore(rng));
    ASSERT_TRUE(always.explore(rng));
  }
}

// the coin's flips are the draw's bits, lowest first: fair, and one draw per 64 flips
TEST(FairCoin, FlipsTheBitsOfOneDrawPer64Flips) {
  std::mt19937_64 rng(5), plain(5);
  FairCoin coin;
  for (int d = 0; d < 10; ++d) {
    const std::uint64_t bits = plain();
    for (int i = 0; i < 64; ++i) ASSERT_EQ(coin.flip(rng), int((bits >> i) & 1)) << "draw " << d << " bit " << i;
  }
}

// skip(k) leaves the coin and the draws where k flips would: skips of every length, 64 and more
// among them, from every place in a draw's bits
TEST(FairCoin, SkipsAsThatManyFlipsWould) {
  std::mt19937_64 rng(8), plain_rng(8);
  FairCoin coin, plain;
  std::mt19937 lengths(2);
  for (int round = 0; round < 2000; ++round) {
    const long k = round % 50 == 0 ? 64 + long(lengths() % 200) : long(lengths() % 70);
    coin.skip(rng, k);
    for (long i = 0; i < k; ++i) plain.flip(plain_rng);
    ASSERT_EQ(coin.flip(rng), plain.flip(plain_rng)) << "round " << round << ", skip " << k;
  }
  EXPECT_EQ(rng(), plain_rng());
}

// greedy_ahead() counts the greedy steps before the next exploration, drawing what explore()
// would, and skip(k) stands for k greedy steps: a coin that skips whenever it can explores at the
// same steps, and leaves the draws in the same place, as one that is asked at every step
TEST(EpsilonGreedyCoin, SkipsTheGreedyStepsThatExploreWouldTake) {
  std::mt19937_64 rng(4), plain_rng(4);
  EpsilonGreedyCoin coin(0.99, 0.995, 0.01), plain(0.99, 0.995, 0.01);
  std::mt19937 share(6);
  long step = 0, skipped = 0, explored = 0;
  while (step < 200000) {
    const long ahead = coin.greedy_ahead(rng);
    const long k = ahead == 0 ? 0 : 1 + long(share() % ahead);  // all of the run, or part of it
    coin.skip(k);
    for (long i = 0; i < k; ++i) ASSERT_FALSE(plain.explore(plain_rng)) << "step " << step + i;
    step += k, skipped += k;
    const bool x = coin.explore(rng);
    ASSERT_EQ(x, plain.explore(plain_rng)) << "step " << step;
    explored += x, ++step;
  }
  EXPECT_GT(skipped, step / 2);
  EXPECT_NEAR(double(explored) / step, 0.01, 0.002);
  EXPECT_EQ(rng(), plain_rng());
  // while epsilon decays nothing is sure to be greedy; at zero, everything is
  EpsilonGreedyCoin fresh(0.99, 0.995, 0.01), never(0.0, 0.9, 0.0);
  EXPECT_EQ(fresh.greedy_ahead(rng), 0);
  EXPECT_EQ(never.greedy_ahead(rng), EpsilonGreedyCoin::kNever);
}

}  // namespace
}  // namespace romie::planner
