#include "planner/src/lin_kernighan/lin_kernighan.h"
#include "planner/src/solve_context.h"

#include <cstdlib>
#include <limits>

#include <gtest/gtest.h>

#include "planner/src/construction/construction.h"
#include "test_sites.h"

namespace romie::planner {
namespace {

// LK's local optimum from `start`, on an array
std::vector<int> lk_optimum(const Problem& p, const std::vector<std::vector<int>>& candidates,
                            const std::vector<int>& start) {
  ArrayTour tour(start);
  LinKernighan lk(p, candidates);
  lk.activate_all(tour);
  lk.optimize(tour);
  return tour.nodes();
}

// iterated LK with `kicks` kicks from the nearest-neighbour tour: a valid tour, shorter than
// LK's optimum from the same start, and every kick made
std::vector<int> expect_ilk_improves_on_lk(const Problem& p, SolveContext& c, long kicks) {
  const auto start = path_cheapest_arc(p);
  const auto lk_only = lk_optimum(p, c.alpha_candidates(), start);
  IteratedLkOptions o;
  o.kicks = kicks;
  long made = 0;
  const auto ilk = iterated_lin_kernighan(p, c.alpha_candidates(), start, o, &made);
  EXPECT_TRUE(is_valid_tour(p, ilk));
  EXPECT_LT(p.tour_cost(ilk), p.tour_cost(lk_only));
  EXPECT_EQ(made, kicks);
  return ilk;
}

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

// an open route's free end is the dummy's neighbour. LK's chains take the dummy at their first
// level only, and LK must still move the end (that level and the alternate step can). Twenty
// sites on a line, 10 m apart, from the start at one end; the route runs out to the middle and
// doubles back from the far end, the shortest way to end in the middle, so only moving the end
// shortens it
TEST(LinKernighan, MovesAnOpenRoutesFreeEnd) {
  SiteSet sites;
  sites.source = "line";
  sites.kind = CoordinateKind::Planar;
  for (int i = 0; i < 20; ++i) sites.a.push_back(10.0 * i), sites.b.push_back(0.0), sites.line.push_back(i + 2);
  ProblemSpec spec;
  spec.objective = Objective::Open;
  const Problem p(sites, spec);
  SolveContext c(p);
  std::vector<int> order;
  for (int i = 0; i < 10; ++i) order.push_back(i);
  for (int i = 19; i >= 10; --i) order.push_back(i);
  ASSERT_NEAR(p.route_cost(order), 280.0, 1e-9);
  ArrayTour tour(p.tour_from_order(order));
  LinKernighan lk(p, c.alpha_candidates());
  lk.activate_all(tour);
  lk.optimize(tour);
  const std::vector<int> route = p.order_from_tour(tour.nodes());
  EXPECT_NEAR(p.route_cost(route), 190.0, 1e-9);
  EXPECT_EQ(route.back(), 19);
}

// LK on a two-level list (segments of 7 nodes, so most moves cross segments) reports as its
// gain what it removed, and lands as low as on an array. The two are not the same search: an
// array's 2-opt move reverses the shorter side, the list's the run it is given, and where the
// tour then reads in the other direction LK tries its two sides in the other order
TEST(LinKernighan, OnATwoLevelListGainsWhatItRemovesAsOnAnArray) {
  double on_lists = 0, on_arrays = 0;
  for (int seed = 1; seed <= 6; ++seed) {
    const SiteSet sites = testing::random_planar(400, seed);
    const Problem p(sites, ProblemSpec{});
    SolveContext c(p);
    const auto start = path_cheapest_arc(p);
    LinKernighan lk(p, c.alpha_candidates());
    TwoLevelTour list(start, 7);
    lk.activate_all(list);
    const double gain = lk.optimize(list);
    EXPECT_NEAR(p.tour_cost(start) - gain, p.tour_cost(list.nodes()), 1e-6);
    EXPECT_TRUE(is_valid_tour(p, list.nodes()));
    ArrayTour array(start);
    lk.activate_all(array);
    lk.optimize(array);
    on_lists += p.tour_cost(list.nodes());
    on_arrays += p.tour_cost(array.nodes());
  }
  EXPECT_NEAR(on_lists / on_arrays, 1.0, 0.005);  // 1.0012 when written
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
  expect_ilk_improves_on_lk(p, c, 2000);  // the race's trials and its winner spend the whole budget
}

// above 3000 sites one trial kicks on a two-level list
TEST(IteratedLinKernighan, OnMoreThan3000SitesKicksOnATwoLevelList) {
  const SiteSet sites = testing::random_planar(3100, 10);
  ProblemSpec spec;
  spec.objective = Objective::Open;
  const Problem p(sites, spec);
  SolveContext c(p);
  const auto ilk = expect_ilk_improves_on_lk(p, c, 300);
  EXPECT_EQ(expect_ilk_improves_on_lk(p, c, 300), ilk);  // deterministic
}

// an open route's kicks: three fifths of the closed budget up to 1000 sites (ity_1000's time),
// rising to the whole of it at 2000 sites and staying there, so no size above gets fewer kicks
// than one below (at 3000 -> 3001 sites, where the dummy stops being everyone's candidate, the
// budget used to jump from three fifths to the whole)
TEST(DefaultKicks, OpenRoutesRiseToTheClosedBudgetFrom1000To2000Sites) {
  ProblemSpec open;
  open.objective = Objective::Open;
  auto kicks = [&](int n, const ProblemSpec& spec) { return default_kicks(Problem(testing::random_planar(n, 3), spec)); };
  // (an open route has one node more, the dummy, which the per-node budget counts: 1.5 % at most)
  auto near = [](long a, long b) { return std::abs(a - b) <= b / 64; };
  for (int n : {200, 500, 1000}) EXPECT_TRUE(near(kicks(n, open), kicks(n, ProblemSpec{}) * 3 / 5)) << n;
  const long mid = kicks(1500, open), closed_mid = kicks(1500, ProblemSpec{});
  EXPECT_GT(mid, closed_mid * 3 / 5 + 1000);
  EXPECT_LT(mid, closed_mid - 1000);
  for (int n : {2000, 2500, 3000, 3001}) EXPECT_TRUE(near(kicks(n, open), kicks(n, ProblemSpec{}))) << n;
  long last = 0;
  for (int n = 900; n <= 3100; n += 100) {
    const long k = kicks(n == 3000 ? 3001 : n, open);
    EXPECT_GE(k, last) << n;
    last = k;
  }
}

// the race's trials and crossovers may run side by side: the tour and the kicks counted are the
// same for any number of threads, also when a trial meets the bound and ends the race early
// (the trials after it, which other threads may have run, are left out as if never run)
TEST(IteratedLinKernighan, RacesToTheSameTourOnAnyNumberOfThreads) {
  for (const Objective objective : {Objective::Closed, Objective::Open}) {
    ProblemSpec spec;
    spec.objective = objective;
    const Problem p(testing::random_planar(300, 12), spec);
    SolveContext c(p);
    auto race = [&](int threads, double lower_bound, long* kicks) {
      IteratedLkOptions o;
      o.kicks = 1200;
      o.threads = threads;
      o.lower_bound = lower_bound;
      return iterated_lin_kernighan(p, c.alpha_candidates(), path_cheapest_arc(p), o, kicks);
    };
    long one = 0, two = 0, five = 0;
    const auto tour = race(1, -std::numeric_limits<double>::infinity(), &one);
    EXPECT_TRUE(is_valid_tour(p, tour));
    EXPECT_EQ(race(2, -std::numeric_limits<double>::infinity(), &two), tour);
    EXPECT_EQ(race(5, -std::numeric_limits<double>::infinity(), &five), tour);
    EXPECT_EQ(two, one);
    EXPECT_EQ(five, one);
    // a bound the first trials reach: the race ends at the first of them whatever ran beside it
    const double length = p.tour_cost(tour) + (p.fixed_a() >= 0 ? p.big() : 0.0);  // without the tie
    // 0.2 % above the race's tour: met in the second trial (closed, 153 kicks) or the third (open)
    const double reached = p.tour_cost(tour) + 0.002 * length;
    long early_one = 0, early_four = 0;
    const auto early = race(1, reached, &early_one);
    EXPECT_GT(early_one, 1200 / 12);  // after the first trial's share
    EXPECT_LT(early_one, one);
    EXPECT_EQ(race(4, reached, &early_four), early);
    EXPECT_EQ(early_four, early_one);
  }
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
