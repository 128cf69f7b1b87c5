#include "planner/src/bounds/held_karp_bound.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/plan.h"
#include "planner/src/solve_context.h"
#include "test_sites.h"

namespace romie::planner {
namespace {

TEST(HeldKarpBound, IsTheOptimumWhenTheOneTreeIsATour) {
  // on a circle the minimum 1-tree is the polygon itself
  const SiteSet sites = testing::circle(30);
  const Problem p(sites, ProblemSpec{});
  SolveContext c(p);
  const double polygon = 30 * 2 * 500.0 * std::sin(M_PI / 30);
  EXPECT_NEAR(route_lower_bound(p, c.ascent()), polygon, 1e-6 * polygon);
}

TEST(HeldKarpBound, NeverExceedsTheOptimumAndIsClose) {
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const SiteSet sites = testing::random_planar(16, seed);
    for (Objective o : {Objective::Closed, Objective::Open}) {
      ProblemSpec spec;
      spec.objective = o;
      const Problem p(sites, spec);
      SolveContext c(p);
      PlanRequest r;
      r.solver = "EXACT";
      r.spec = spec;
      const double opt = plan(sites, r).length;
      const double lb = route_lower_bound(p, c.ascent());
      EXPECT_LE(lb, opt * (1 + 1e-9));
      EXPECT_GE(lb, 0.9 * opt) << "the ascent should get within 10% on 16 uniform sites";
    }
  }
}

// a time limit stops the ascent where it is (with no time, before its first step): the penalties
// it keeps still give a proven bound, only a weaker one
TEST(HeldKarpBound, StopsAtItsTimeLimitAndStaysABound) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const SiteSet sites = testing::random_planar(16, seed);
    const Problem p(sites, ProblemSpec{});
    const CandidateGraph graph = build_candidate_graph(p, 10);
    AscentOptions none;
    none.time_limit_s = 0;
    const AscentResult stopped = held_karp_ascent(p, graph, none);
    const AscentResult full = held_karp_ascent(p, graph);
    ASSERT_GT(full.iterations, 0) << "seed " << seed << ": no ascent to stop";
    EXPECT_TRUE(stopped.hit_time_limit);
    EXPECT_EQ(stopped.iterations, 0);
    EXPECT_FALSE(full.hit_time_limit);
    PlanRequest r;
    r.solver = "EXACT";
    const double opt = plan(sites, r).length;
    EXPECT_LE(route_lower_bound(p, stopped), opt * (1 + 1e-9));
    EXPECT_LT(route_lower_bound(p, stopped), route_lower_bound(p, full));
  }
}

// the candidate-graph 1-tree (the ascent's fast path) on a complete candidate graph must be a
// minimum 1-tree of the complete graph: the dense one's weight, a spanning tree, for any penalties
TEST(OneTree, OnACompleteGraphMatchesTheDenseOne) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const SiteSet sites = testing::random_planar(40, seed);
    for (Objective o : {Objective::Closed, Objective::Open}) {
      ProblemSpec spec;
      spec.objective = o;
      const Problem p(sites, spec);
      CandidateGraph complete;
      complete.adjacency.resize(p.size());
      for (int i = 0; i < p.size(); ++i)
        for (int j = 0; j < p.size(); ++j)
          if (i != j) complete.adjacency[i].emplace_back(j, p.cost(i, j));
      std::mt19937 rng(seed);
      std::uniform_real_distribution<double> penalty(-40.0, 40.0);
      for (int round = 0; round < 4; ++round) {
        std::vector<double> pi(p.size(), 0.0);
        if (round > 0)
          for (double& x : pi) x = penalty(rng);
        const OneTree sparse = one_tree(complete, pi);
        const OneTree dense = one_tree(p, pi);
        EXPECT_NEAR(sparse.weight, dense.weight, 1e-9 * std::abs(dense.weight) + 1e-6);
        int edges = 0;
        for (int v = 0; v < p.size(); ++v) {
          edges += sparse.parent[v] >= 0;
          EXPECT_GE(sparse.degree[v], 1);
        }
        EXPECT_EQ(edges, p.size() - 1) << "a spanning tree";
        EXPECT_EQ(static_cast<int>(sparse.order.size()), p.size());
      }
    }
  }
}

TEST(HeldKarpBound, IsTightOnTheRealSmallSets) {
  // optima from data/ity/reference.csv (geodesic rows); the ascent closes ity_20 completely
  const struct {
    const char* file;
    double optimum, within;
  } sets[] = {{"/ity/ity_20.csv", 13315.048, 1e-4}, {"/ity/ity_50.csv", 18680.027, 0.01}};
  for (const auto& set : sets) {
    const SiteSet sites = load_sites(std::string(ROMIE_DATA_DIR) + set.file);
    const Problem p(sites, ProblemSpec{});
    SolveContext c(p);
    const double lb = route_lower_bound(p, c.ascent());
    EXPECT_LE(lb, set.optimum);
    EXPECT_GE(lb, set.optimum * (1 - set.within)) << set.file;
  }
}

TEST(AlphaNearness, CandidatesHoldMostOptimalEdges) {
  const SiteSet sites = testing::random_planar(18, 99);
  const Problem p(sites, ProblemSpec{});
  SolveContext c(p);
  PlanRequest r;
  r.solver = "EXACT";
  const auto order = plan(sites, r).order;
  const auto& cand = c.alpha_candidates();
  int covered = 0;
  for (size_t k = 0; k < order.size(); ++k) {
    const int a = order[k], b = order[(k + 1) % order.size()];
    if (std::find(cand[a].begin(), cand[a].end(), b) != cand[a].end() ||
        std::find(cand[b].begin(), cand[b].end(), a) != cand[b].end())
      ++covered;
  }
  EXPECT_GE(covered, 17);  // of 18 optimal edges
}

}  // namespace
}  // namespace romie::planner
