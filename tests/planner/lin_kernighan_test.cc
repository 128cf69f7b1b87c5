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
  const auto ilk = iterated_lin_kernighan(p, c.alpha_candidates(), start, o, nullptr);
  EXPECT_TRUE(is_valid_tour(p, ilk));
  EXPECT_LT(p.tour_cost(ilk), p.tour_cost(lk_only.nodes()));
}

}  // namespace
}  // namespace romie::planner
