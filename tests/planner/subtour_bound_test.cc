#include "planner/src/bounds/subtour_bound.h"
#include "planner/src/solve_context.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/plan.h"
#include "planner/sites.h"
#include "planner/src/construction/construction.h"
#include "test_sites.h"

namespace romie::planner {
namespace {

double exact_length(const SiteSet& sites, const ProblemSpec& spec) {
  PlanRequest r;
  r.solver = "EXACT";
  r.spec = spec;
  r.lower_bound = false;
  return plan(sites, r).length;
}

std::vector<int> default_tour(const SiteSet& sites, const Problem& p) {
  PlanRequest r;
  r.spec = ProblemSpec{p.objective(), p.metric(), p.start(), p.end()};
  r.lower_bound = false;
  return p.tour_from_order(plan(sites, r).order);
}

TEST(SubtourBound, NeverExceedsTheOptimumAndIsNoWeakerThanTheAscent) {
  int with_blossoms = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const SiteSet sites = testing::random_planar(15, seed);
    for (Objective o : {Objective::Closed, Objective::Open, Objective::Path}) {
      ProblemSpec spec;
      spec.objective = o;
      spec.start = 3;
      if (o == Objective::Path) spec.end = 11;
      const Problem p(sites, spec);
      SolveContext c(p);
      const double opt = exact_length(sites, spec);
      const SubtourBoundResult lp = subtour_bound(p, c.candidate_graph(), default_tour(sites, p));
      EXPECT_TRUE(lp.converged);
      EXPECT_LE(lp.bound, opt * (1 + 1e-9)) << "seed " << seed << " " << to_string(o);
      EXPECT_GE(lp.bound, route_lower_bound(p, c.ascent()) - 1e-6 * opt) << "seed " << seed << " " << to_string(o);
      with_blossoms += lp.blossoms > 0;
    }
  }
  EXPECT_GE(with_blossoms, 4) << "the blossom rows should be exercised here";
}

// the subtour programme alone is the Held-Karp value; blossoms cut off the fractional
// 2-matchings it allows and raise the bound on most fields
TEST(SubtourBound, BlossomsRaiseTheBound) {
  int raised = 0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const SiteSet sites = testing::random_planar(100, seed);
    const Problem p(sites, ProblemSpec{});
    SolveContext c(p);
    const std::vector<int> tour = default_tour(sites, p);
    SubtourBoundOptions plain;
    plain.blossoms = false;
    const SubtourBoundResult with = subtour_bound(p, c.candidate_graph(), tour);
    const SubtourBoundResult without = subtour_bound(p, c.candidate_graph(), tour, plain);
    EXPECT_EQ(without.blossoms, 0);
    EXPECT_GE(with.bound, without.bound - 1e-6 * without.bound);
    EXPECT_LE(with.bound, p.tour_cost(tour) * (1 + 1e-9));
    // the ascent converges to the subtour programme's value on uniform fields
    EXPECT_NEAR(without.bound, route_lower_bound(p, c.ascent()), 0.002 * without.bound);
    raised += with.bound > without.bound * (1 + 1e-3);
  }
  EXPECT_GE(raised, 4);
}

TEST(SubtourBound, IsThePerimeterOnACircle) {
  const SiteSet sites = testing::circle(40);
  const Problem p(sites, ProblemSpec{});
  SolveContext c(p);
  const double polygon = 40 * 2 * 500.0 * std::sin(M_PI / 40);
  const SubtourBoundResult lp = subtour_bound(p, c.candidate_graph(), default_tour(sites, p));
  EXPECT_NEAR(lp.bound, polygon, 1e-6 * polygon);
}

// ten tight clusters: a 1-tree links them with nine edges where a tour needs ten, and the ascent
// charges for that only by raising whole clusters' penalties, which it does slowly; the
// programme's cut around each cluster asks for two links directly
TEST(SubtourBound, ChargesForEveryGroupLinkOnAClusteredField) {
  const SiteSet sites = load_sites(std::string(ROMIE_DATA_DIR) + "/fields/clustered_400_1.csv");
  const Problem p(sites, ProblemSpec{});
  SolveContext c(p);
  const double best_known = 26335.8;  // a 60000-kick tour (solvers_test.cc, clustered fields)
  const double ascent = route_lower_bound(p, c.ascent());
  const SubtourBoundResult lp = subtour_bound(p, c.candidate_graph(), default_tour(sites, p));
  EXPECT_TRUE(lp.converged);
  EXPECT_LT(ascent, 0.9 * best_known) << "the field no longer shows the ascent's weakness";
  EXPECT_LE(lp.bound, best_known);
  EXPECT_GE(lp.bound, 0.99 * best_known);
  const RouteBound best = best_route_bound(c, {});  // from a greedy start instead
  EXPECT_STREQ(best.method, "subtour_lp");
  EXPECT_NEAR(best.value, lp.bound, 1e-6 * lp.bound) << "the optimum of the programme, whatever the start";
}

// a thin corridor: every cross-section is crossed twice, which no 1-tree sees
TEST(SubtourBound, ProvesACorridorTourNearlyOptimal) {
  const SiteSet sites = testing::corridor(200, 2000.0, 20.0, 7);
  const Problem p(sites, ProblemSpec{});
  SolveContext c(p);
  const std::vector<int> tour = default_tour(sites, p);
  const double length = p.tour_cost(tour);
  const SubtourBoundResult lp = subtour_bound(p, c.candidate_graph(), tour);
  EXPECT_LE(lp.bound, length * (1 + 1e-9));
  EXPECT_GE(lp.bound, 0.995 * length);
  EXPECT_LT(route_lower_bound(p, c.ascent()), 0.97 * length) << "the corridor no longer shows the ascent's weakness";
}

// 800 sites in 6 wide clusters, open: past its subtour cuts the programme gains a few metres a
// round from blossoms, steadily, and each re-solve costs more; it must tail off well before the
// round cap (at 1e-5 over 8 rounds it ran all 300 rounds, 28 s, for a bound 0.12 % higher)
TEST(SubtourBound, TailsOffBeforeItsRoundCapWhereBlossomsCreep) {
  const SiteSet sites = load_sites(std::string(ROMIE_DATA_DIR) + "/fields/clustered_800_6.csv");
  ProblemSpec spec;
  spec.objective = Objective::Open;
  const Problem p(sites, spec);
  SolveContext c(p);
  const double best_known = 66782.6;  // the default solver's route, seeds 1 and 3
  const SubtourBoundOptions options;
  const SubtourBoundResult lp = subtour_bound(p, c.candidate_graph(), global_cheapest_arc(p, c), options);
  EXPECT_TRUE(lp.tailed_off);
  EXPECT_LT(lp.rounds, options.max_rounds / 2);
  EXPECT_GT(lp.blossoms, 0);
  EXPECT_LE(lp.bound, best_known);
  EXPECT_GE(lp.bound, 0.995 * best_known);
}

// 15 parallel survey lines, closed: past round 100 the programme still finds a cut or two a
// round, each raising it by about 1e-5, and each re-solve costs more. Past late_round it must
// stop at that pace (without the late rule it ran all 300 rounds here, 25 s of simplex)
TEST(SubtourBound, StopsCreepingOnParallelSurveyLines) {
  const SiteSet sites = testing::survey_lines(15, 100, 30.0, 150.0, 0.2, 5);
  const Problem p(sites, ProblemSpec{});
  SolveContext c(p);
  const std::vector<int> tour = global_cheapest_arc(p, c);
  const SubtourBoundOptions options;
  const SubtourBoundResult lp = subtour_bound(p, c.candidate_graph(), tour, options);
  EXPECT_TRUE(lp.tailed_off);
  EXPECT_LT(lp.rounds, options.late_round + 60);
  EXPECT_LE(lp.bound, p.tour_cost(tour));
  EXPECT_GE(lp.bound, 0.9 * p.tour_cost(tour));
}

TEST(SubtourBound, StaysValidWhenStoppedAfterOneRound) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const SiteSet sites = testing::random_planar(16, seed);
    const Problem p(sites, ProblemSpec{});
    SolveContext c(p);
    SubtourBoundOptions one;
    one.max_rounds = 1;
    const SubtourBoundResult lp = subtour_bound(p, c.candidate_graph(), default_tour(sites, p), one);
    EXPECT_LE(lp.rounds, 2) << "one round, and one more solve for the final duals";
    EXPECT_LE(lp.bound, exact_length(sites, ProblemSpec{}) * (1 + 1e-9));
    EXPECT_GT(lp.bound, 0);
  }
}

// with no time, the programme solves its first round only (and once more for the final duals),
// and its bound is still proven
TEST(SubtourBound, StopsAtItsTimeLimitAndStaysValid) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const SiteSet sites = testing::random_planar(40, seed);
    const Problem p(sites, ProblemSpec{});
    SolveContext c(p);
    const std::vector<int> tour = default_tour(sites, p);
    SubtourBoundOptions none;
    none.time_limit_s = 0;
    const SubtourBoundResult stopped = subtour_bound(p, c.candidate_graph(), tour, none);
    const SubtourBoundResult full = subtour_bound(p, c.candidate_graph(), tour);
    ASSERT_GT(full.rounds, 2) << "seed " << seed << ": nothing to stop";
    EXPECT_TRUE(stopped.hit_time_limit);
    EXPECT_FALSE(full.hit_time_limit);
    EXPECT_LE(stopped.rounds, 2);
    EXPECT_GT(stopped.bound, 0);
    EXPECT_LE(stopped.bound, full.bound * (1 + 1e-9));
    EXPECT_LE(full.bound, p.tour_cost(tour) * (1 + 1e-9));
  }
}

TEST(SubtourBound, ProvesAnOpenRouteOnACircleOptimal) {
  ProblemSpec spec;
  spec.objective = Objective::Open;
  PlanRequest r;
  r.spec = spec;
  r.lp_bound = false;
  const SiteSet sites = testing::circle(60);
  const PlanResult ascent_only = plan(sites, r);
  r.lp_bound = true;
  const PlanResult with_lp = plan(sites, r);
  EXPECT_FALSE(ascent_only.proven_optimal) << "the 1-tree ascent alone should not close this one";
  EXPECT_TRUE(with_lp.proven_optimal);
  EXPECT_EQ(with_lp.bound_method, "subtour_lp");
  EXPECT_NEAR(*with_lp.lower_bound, with_lp.length, 1e-9 * with_lp.length);
}

TEST(SubtourBound, PlanReportsItsMethod) {
  const SiteSet sites = testing::random_planar(60, 3);
  PlanRequest r;
  const PlanResult out = plan(sites, r);
  ASSERT_TRUE(out.lower_bound.has_value());
  EXPECT_LE(*out.lower_bound, out.length);
  EXPECT_TRUE(out.bound_method == "subtour_lp" || out.bound_method == "proven_by_solver") << out.bound_method;
  r.lower_bound = false;
  EXPECT_TRUE(plan(sites, r).bound_method.empty());
}

// open routes along a corridor: from the greedy tour the default solver hands it, this one takes
// 187 rounds to converge (2 of 60 such corridors took more than 150, the cap until 2026-12-16,
// and the bound then stopped 0.2 % short)
TEST(SubtourBound, ConvergesOnAnOpenCorridor) {
  const SiteSet sites = testing::corridor(500, 5000.0, 50.0, 43);
  ProblemSpec spec;
  spec.objective = Objective::Open;
  const Problem p(sites, spec);
  SolveContext c(p);
  const SubtourBoundResult lp = subtour_bound(p, c.candidate_graph(), global_cheapest_arc(p, c));
  EXPECT_TRUE(lp.converged) << lp.rounds << " rounds";
}

// nested rings, open: the programme gathers thousands of cuts, each crossed by hundreds of edges,
// and most of them stop binding; kept, they made each round a full pass over a million nonzeros
// and the programme took 4x as long (600 sites; 1500 on three rings: 39 s against 3.4 s)
TEST(SubtourBound, DropsTheCutsThatStopBindingOnNestedRings) {
  const SiteSet sites = testing::rings({120, 200, 280}, {200.0, 400.0, 600.0}, 5);
  ProblemSpec spec;
  spec.objective = Objective::Open;
  const Problem p(sites, spec);
  SolveContext c(p);
  PlanRequest request;
  request.spec = spec;
  request.lower_bound = false;
  const auto answer = plan(sites, request);
  const double route = answer.length;
  const SubtourBoundResult lp = subtour_bound(p, c.candidate_graph(), p.tour_from_order(answer.order));
  EXPECT_GT(lp.dropped, lp.cuts) << lp.rounds << " rounds";
  EXPECT_LT(lp.rounds, SubtourBoundOptions{}.max_rounds);
  EXPECT_LE(lp.bound, route * (1 + 1e-9));
  EXPECT_GE(lp.bound, route_lower_bound(p, c.ascent()));
  EXPECT_GT(lp.bound, 0.97 * route);
}

}  // namespace
}  // namespace romie::planner
