#include "planner/lin_kernighan.h"

#include <gtest/gtest.h>

#include "planner/construction.h"
#include "test_sites.h"

namespace romie::planner {
namespace {

TEST(LinKernighan, GainIsTheTourCostItRemoves) {
  const SiteSet sites = testing::random_planar(300, 5);
  for (Objective o : {Objective::Closed, Objective::Open}) {
    ProblemSpec spec;
    spec.objective = o;
    const Problem p(sites, spec);
    SolveContext c(p);
    const auto start = path_cheapest_arc(p);
    ArrayTour tour(start);
    LinKernighan lk(p, c.alpha_candidates());
    lk.activate_all(tour);
    const double gain = lk.optimize(tour);
    EXPECT_GT(gain, 0);
    EXPECT_NEAR(p.tour_cost(start) - gain, p.tour_cost(tour.nodes()), 1e-6);
    EXPECT_TRUE(is_valid_tour(p, tour.nodes()));
  }
}

// LK's alternate first step going on as a chain reaches moves that its closing 3-opt moves and
// the 2-opt chains do not: it improves true local optima of the search without it
TEST(LinKernighan, AlternateChainsImproveOnTheClosedOnlySearch) {
  int improved = 0;
  for (unsigned seed = 9; seed < 15; ++seed) {
    const SiteSet sites = testing::random_planar(800, seed);
    const Problem p(sites, ProblemSpec{});
    SolveContext c(p);
    auto local_optimum = [&](LinKernighan& lk, ArrayTour& tour) {
      for (int pass = 0; pass < 100; ++pass) {  // until a full pass finds nothing
        lk.activate_all(tour);
        if (lk.optimize(tour) <= 0) return true;
      }
      return false;
    };
    ArrayTour tour(path_cheapest_arc(p));
    LinKernighan closed_only(p, c.alpha_candidates(), false), chained(p, c.alpha_candidates(), true);
    ASSERT_TRUE(local_optimum(closed_only, tour));
    const double before = p.tour_cost(tour.nodes());
    chained.activate_all(tour);
    const double gain = chained.optimize(tour);
    EXPECT_NEAR(before - gain, p.tour_cost(tour.nodes()), 1e-6);
    EXPECT_TRUE(is_valid_tour(p, tour.nodes()));
    improved += gain > 1e-6;
    // and the closed-only search finds nothing in what the chained one leaves
    ASSERT_TRUE(local_optimum(chained, tour));
    closed_only.activate_all(tour);
    EXPECT_EQ(closed_only.optimize(tour), 0.0) << "seed " << seed;
  }
  EXPECT_GE(improved, 3) << "of 6 fields";  // 5 of 6 when written
}

TEST(IteratedLinKernighan, KeepsTheTiedEdgeAndImprovesOnLk) {
  const SiteSet sites = testing::random_planar(200, 6);
  ProblemSpec spec;
  spec.objective = Objective::Path;
  spec.start = 3;
  spec.end = 150;
  const Problem p(sites, spec);
  SolveContext c(p);
  const auto start = path_cheapest_arc(p);
  ArrayTour lk_only(start);
  LinKernighan lk(p, c.alpha_candidates());
  lk.activate_all(lk_only);
  lk.optimize(lk_only);
  IteratedLkOptions o;
  o.kicks = 2000;
  long kicks = 0;
  const auto ilk = iterated_lin_kernighan(p, c.alpha_candidates(), start, o, &kicks);
  EXPECT_TRUE(is_valid_tour(p, ilk));
  EXPECT_LT(p.tour_cost(ilk), p.tour_cost(lk_only.nodes()));
  EXPECT_EQ(kicks, 2000);  // the race's six trials and its winner spend the whole budget
}

// a tour that meets the proven bound is optimal: with a bound above any tour no kick is made,
// in the race or after it
TEST(IteratedLinKernighan, MakesNoKickOnceTheBoundIsMet) {
  const SiteSet sites = testing::random_planar(200, 7);
  const Problem p(sites, ProblemSpec{});
  SolveContext c(p);
  IteratedLkOptions o;
  o.kicks = 2000;
  o.lower_bound = 1e12;
  long kicks = -1;
  const auto tour = iterated_lin_kernighan(p, c.alpha_candidates(), path_cheapest_arc(p), o, &kicks);
  EXPECT_TRUE(is_valid_tour(p, tour));
  EXPECT_EQ(kicks, 0);
}

}  // namespace
}  // namespace romie::planner
