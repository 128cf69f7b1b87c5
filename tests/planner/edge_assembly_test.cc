#include "planner/src/lin_kernighan/edge_assembly.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <utility>

#include "planner/src/lin_kernighan/lin_kernighan.h"
#include "planner/src/solve_context.h"
#include "test_sites.h"
#include "test_tours.h"

namespace romie::planner {
namespace {

using Edge = std::pair<int, int>;

Edge edge(int u, int w) { return {std::min(u, w), std::max(u, w)}; }

constexpr int kCircle = 60;

std::vector<int> polygon() { return testing::circle60_polygon(); }

// LK optima from random starts: pairs of them differ in wide, entangled parts
struct Optima {
  explicit Optima(Objective o) : sites(testing::random_planar(300, 21)), problem(sites, spec(o)), context(problem) {}
  static ProblemSpec spec(Objective o) {
    ProblemSpec s;
    s.objective = o;
    return s;
  }
  std::vector<int> next(LinKernighan& lk) { return testing::local_optimum_from_random_start(problem, lk, rng); }
  SiteSet sites;
  Problem problem;
  SolveContext context;
  std::mt19937 rng{5};
};

// every cycle alternates an edge only a has with one only b has, and together the cycles hold
// each such edge exactly once
TEST(EdgeAssembly, AbCyclesSplitTheUnsharedEdgesIntoAlternatingCycles) {
  Optima w(Objective::Closed);
  LinKernighan lk(w.problem, w.context.alpha_candidates());
  for (int pair = 0; pair < 5; ++pair) {
    const std::vector<int> a = w.next(lk), b = w.next(lk);
    const auto ea = testing::edge_set(a), eb = testing::edge_set(b);
    std::set<Edge> only_a, only_b;
    for (const Edge& e : ea)
      if (!eb.count(e)) only_a.insert(e);
    for (const Edge& e : eb)
      if (!ea.count(e)) only_b.insert(e);
    ASSERT_FALSE(only_a.empty());
    std::map<Edge, int> seen_a, seen_b;
    const auto cycles = ab_cycles(a, b, 7 + pair);
    for (const auto& c : cycles) {
      ASSERT_GE(c.size(), 4u);
      ASSERT_EQ(c.size() % 2, 0u);
      for (size_t j = 0; j < c.size(); ++j) {
        const Edge e = edge(c[j], c[(j + 1) % c.size()]);
        EXPECT_TRUE(j % 2 == 0 ? only_a.count(e) : only_b.count(e));
        ++(j % 2 == 0 ? seen_a : seen_b)[e];
      }
    }
    EXPECT_EQ(seen_a.size(), only_a.size());
    EXPECT_EQ(seen_b.size(), only_b.size());
    for (const auto& [e, k] : seen_a) EXPECT_EQ(k, 1);
    for (const auto& [e, k] : seen_b) EXPECT_EQ(k, 1);
  }
}

TEST(EdgeAssembly, SameTourTwiceHasNoCycles) {
  EXPECT_TRUE(ab_cycles(polygon(), polygon(), 1).empty());
}

// where b is one 2-opt or one segment insertion away from a, the difference is one cycle, and
// assembling it gives b itself: no subtour to join
TEST(EdgeAssembly, TheOnlyCycleOfAOneMoveNeighbourAssemblesIntoIt) {
  const SiteSet sites = testing::circle(kCircle);
  const Problem p(sites, ProblemSpec{});
  SolveContext c(p);
  std::vector<int> two_opt = polygon();
  std::reverse(two_opt.begin() + 10, two_opt.begin() + 30);
  std::vector<int> moved = polygon();  // positions 40..42 taken out and put back after 50
  std::rotate(moved.begin() + 40, moved.begin() + 43, moved.begin() + 51);
  for (const auto& [a, size] : {std::pair{two_opt, 4u}, std::pair{moved, 6u}}) {
    const auto cycles = ab_cycles(a, polygon(), 3);
    ASSERT_EQ(cycles.size(), 1u);
    EXPECT_EQ(cycles[0].size(), size);
    std::vector<int> child, touched;
    ASSERT_TRUE(assemble(p, c.alpha_candidates(), a, cycles[0], &child, &touched));
    EXPECT_EQ(testing::edge_set(child), testing::edge_set(polygon()));
    EXPECT_EQ(touched.size(), size);  // the cycle's nodes, no join
  }
}

// one cycle of many: the child is one tour; it differs from a only at the cycle's nodes and the
// joins' nodes, and it has every b-edge of the cycle that no join took out again. Some cycles
// leave subtours, so the joins are exercised
TEST(EdgeAssembly, AssembledChildIsOneTourThatDiffersFromAOnlyWhereItWasChanged) {
  for (Objective o : {Objective::Closed, Objective::Open}) {
    Optima w(o);
    const auto& cand = w.context.alpha_candidates();
    LinKernighan lk(w.problem, cand);
    int joined = 0, tried = 0;
    for (int pair = 0; pair < 5; ++pair) {
      const std::vector<int> a = w.next(lk), b = w.next(lk);
      const auto ea = testing::edge_set(a);
      for (const auto& cycle : ab_cycles(a, b, pair)) {
        std::vector<int> child, touched;
        ASSERT_TRUE(assemble(w.problem, cand, a, cycle, &child, &touched));
        ++tried;
        ASSERT_TRUE(is_valid_tour(w.problem, child));
        const std::set<int> changed(touched.begin(), touched.end());
        const auto ec = testing::edge_set(child);
        auto at_changed_nodes = [&](const Edge& e) { return changed.count(e.first) && changed.count(e.second); };
        for (const Edge& e : ec) EXPECT_TRUE(ea.count(e) || at_changed_nodes(e));
        for (const Edge& e : ea) EXPECT_TRUE(ec.count(e) || at_changed_nodes(e));
        std::set<Edge> joins;  // the joins' nodes come after the cycle's in `touched`
        for (size_t k = cycle.size(); k + 3 < touched.size(); k += 4)
          joins.insert(edge(touched[k], touched[k + 1])), joins.insert(edge(touched[k + 2], touched[k + 3]));
        for (size_t j = 1; j < cycle.size(); j += 2) {
          const Edge e = edge(cycle[j], cycle[(j + 1) % cycle.size()]);
          EXPECT_TRUE(ec.count(e) || joins.count(e));
        }
        joined += touched.size() > cycle.size();
      }
    }
    EXPECT_GT(joined, 0) << "of " << tried << " cycles, " << to_string(o);
  }
}

// a cycle found against another tour no longer fits once a has changed there
TEST(EdgeAssembly, RefusesACycleWhoseEdgesAreNotThere) {
  const SiteSet sites = testing::circle(kCircle);
  const Problem p(sites, ProblemSpec{});
  SolveContext c(p);
  std::vector<int> a = polygon();
  std::reverse(a.begin() + 10, a.begin() + 30);
  const auto cycles = ab_cycles(a, polygon(), 1);
  ASSERT_EQ(cycles.size(), 1u);
  std::vector<int> child = {42}, touched;
  EXPECT_FALSE(assemble(p, c.alpha_candidates(), polygon(), cycles[0], &child, &touched));
  EXPECT_EQ(child, std::vector<int>{42});
}

// what iterated LK uses it for: LK optima that differ in entangled parts, each child brought back
// to a local optimum from the nodes it changed. Some children are shorter than a, which no
// partition of the two tours' differences needs to allow
TEST(EdgeAssembly, SomeChildrenOfLocalOptimaImproveAfterLk) {
  Optima w(Objective::Closed);
  const auto& cand = w.context.alpha_candidates();
  LinKernighan lk(w.problem, cand);
  int better = 0, pairs_better = 0;
  for (int pair = 0; pair < 10; ++pair) {
    const std::vector<int> a = w.next(lk), b = w.next(lk);
    bool any = false;
    for (const auto& cycle : ab_cycles(a, b, pair)) {
      std::vector<int> child, touched;
      ASSERT_TRUE(assemble(w.problem, cand, a, cycle, &child, &touched));
      ArrayTour t(child);
      for (int v : touched) lk.activate(v);
      lk.optimize(t);
      ASSERT_TRUE(is_valid_tour(w.problem, t.nodes()));
      if (w.problem.tour_cost(t.nodes()) < w.problem.tour_cost(a) - 1e-6) ++better, any = true;
    }
    pairs_better += any;
  }
  EXPECT_GE(pairs_better, 5) << better << " children shorter than a";
}

}  // namespace
}  // namespace romie::planner
