#include "planner/src/lin_kernighan/partition_crossover.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>

#include "planner/src/lin_kernighan/lin_kernighan.h"
#include "planner/src/solve_context.h"
#include "test_sites.h"
#include "test_tours.h"

namespace romie::planner {
namespace {

constexpr int kCircle = 60;

std::vector<int> polygon() { return testing::circle60_polygon(); }

// the polygon with the nodes at positions i..j (inclusive) in reverse order: one 2-opt move
std::vector<int> reversed(std::vector<int> t, int i, int j) {
  std::reverse(t.begin() + i, t.begin() + j + 1);
  return t;
}

void expect_polygon(const Problem& p, const std::vector<int>& child) {
  ASSERT_TRUE(is_valid_tour(p, child));
  EXPECT_NEAR(p.tour_cost(child), p.tour_cost(polygon()), 1e-6);
  EXPECT_EQ(testing::edge_set(child), testing::edge_set(polygon()));
}

// each parent is the polygon spoiled in places the other has right, so the child is the polygon.
// A swap of two neighbours is a component that both parents enter and leave at the same two nodes
TEST(PartitionCrossover, TakesPartsWithTheSameEntriesFromTheParentThatHasThemRight) {
  const SiteSet sites = testing::circle(kCircle);
  const Problem p(sites, ProblemSpec{});
  const std::vector<int> shorter = reversed(polygon(), 20, 21);
  const std::vector<int> longer = reversed(reversed(polygon(), 5, 7), 40, 41);
  ASSERT_LT(p.tour_cost(shorter), p.tour_cost(longer));
  for (const auto& [a, b] : {std::pair{shorter, longer}, std::pair{longer, shorter}}) {
    CrossoverStats st;
    expect_polygon(p, partition_crossover(p, a, b, &st));
    EXPECT_EQ(st.components, 3);
    EXPECT_EQ(st.independent, 2);  // the swaps
    EXPECT_EQ(st.from_other, 1);   // the longer parent's right neighbours 20 and 21
    EXPECT_EQ(st.joined, 0);
  }
}

// reversing positions 5..7 makes the component {4, 5, 7, 8}: the polygon runs 4-5 and 7-8
// through it, the reversal 4-7 and 5-8, so the entry pairs differ. Yet taking the polygon's
// edges there leaves one cycle, so the child takes them
TEST(PartitionCrossover, TakesAPartWithOtherEntriesWhereTheChildStaysOneCycle) {
  const SiteSet sites = testing::circle(kCircle);
  const Problem p(sites, ProblemSpec{});
  const std::vector<int> shorter = reversed(polygon(), 5, 7);
  const std::vector<int> longer = reversed(reversed(reversed(polygon(), 20, 21), 35, 36), 50, 51);
  ASSERT_LT(p.tour_cost(shorter), p.tour_cost(longer));
  for (const auto& [a, b] : {std::pair{shorter, longer}, std::pair{longer, shorter}}) {
    CrossoverStats st;
    expect_polygon(p, partition_crossover(p, a, b, &st));
    EXPECT_EQ(st.components, 4);
    EXPECT_EQ(st.independent, 3);  // the swaps, which the shorter parent has right
    EXPECT_EQ(st.joined, 1);
    EXPECT_EQ(st.from_other, 1);
  }
}

// local optima of LK from different random starts: the child is always a tour of the parents'
// edges no longer than the shorter parent, and sometimes shorter than both
TEST(PartitionCrossover, ChildOfLocalOptimaIsNoLongerThanEitherParent) {
  const SiteSet sites = testing::random_planar(300, 21);
  for (Objective o : {Objective::Closed, Objective::Open}) {
    ProblemSpec spec;
    spec.objective = o;
    const Problem p(sites, spec);
    SolveContext c(p);
    LinKernighan lk(p, c.alpha_candidates());
    std::mt19937 rng(3);
    auto local_optimum = [&] { return testing::local_optimum_from_random_start(p, lk, rng); };
    int shorter_than_both = 0;
    for (int pair = 0; pair < 20; ++pair) {
      const std::vector<int> a = local_optimum(), b = local_optimum();
      const std::vector<int> child = partition_crossover(p, a, b);
      ASSERT_TRUE(is_valid_tour(p, child));
      const double best = std::min(p.tour_cost(a), p.tour_cost(b));
      EXPECT_LE(p.tour_cost(child), best + 1e-6);
      const auto ea = testing::edge_set(a), eb = testing::edge_set(b);
      for (const auto& e : testing::edge_set(child)) EXPECT_TRUE(ea.count(e) || eb.count(e));
      shorter_than_both += p.tour_cost(child) < best - 1e-6;
    }
    // 4 of 20 closed and 2 of 20 open when written: LK optima from random starts differ in a few
    // wide components whose entries seldom match
    EXPECT_GE(shorter_than_both, 2) << "of 20 pairs, " << to_string(o);
  }
}

// a tour crossed with itself is itself
TEST(PartitionCrossover, SameTourTwiceIsThatTour) {
  const SiteSet sites = testing::circle(kCircle);
  const Problem p(sites, ProblemSpec{});
  const std::vector<int> t = reversed(polygon(), 5, 7);
  CrossoverStats st;
  EXPECT_EQ(partition_crossover(p, t, t, &st), t);
  EXPECT_EQ(st.components, 0);
}

}  // namespace
}  // namespace romie::planner
