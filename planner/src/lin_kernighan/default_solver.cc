// The default solver's orchestration: which structures to build, in what order, under what share
// of a time limit, and when to stop.
#include "planner/src/lin_kernighan/default_solver.h"

#include <algorithm>
#include <array>

#include "planner/src/bounds/exact.h"
#include "planner/src/construction/construction.h"
#include "planner/src/deadline.h"
#include "planner/src/lin_kernighan/lin_kernighan.h"
#include "planner/src/tours/array_tour.h"

namespace romie::planner {

namespace {

// above this gap between LK's first local optimum and the ascent's bound the ascent has stalled
// (measured: 0.5-2.8 % on uniform fields and the Ity sets, 3.9-30 % on clustered ones and corridors)
constexpr double kStalledAscentGap = 0.04;
// the search stops once its tour is proven within this share of the optimum (CPLEX's default
// relative MIP gap): a 400-site corridor, whose subtour LP bound is 0.005 % below the tour LK
// finds, took 7.4 s on kicks that could not gain more than that
constexpr double kProvenGapTolerance = 1e-4;

// under a time limit, the share of it (after the candidate graph) that the 1-tree ascent may
// take; at 30 000 sites the whole ascent takes 37 s on one core. 0.3 against 0.5, u10k and
// corr10k at 4-10 s: shorter routes in 4 cases of 4 (0.5 left corr10k at 4 s no kick at all),
// c5k at 4 s 1.5 % longer, at 8 s the same
constexpr double kAscentShareOfTimeLimit = 0.3;
// and the share of what is left that the linear programme may take where the ascent stalled
// (its support joins the candidates; see solve_default)
constexpr double kProgrammeShareOfTimeLimit = 0.5;

// the default: exact for tiny sets; otherwise iterated LK on alpha-nearness candidates from the
// Held-Karp ascent, starting from the greedy-edge tour
}  // namespace

SolveResult solve_default(const Problem& p, const SolveOptions& o, SolveContext& c) {
  if (p.sites() <= 12) return held_karp_exact(p);
  // a time limit caps the whole solve, not only the kicks: the ascent stops at its share, and
  // the kicks get what the ascent, the start tour and the first descent have left
  const Deadline solve_clock(o.time_limit_s);
  c.candidate_graph();  // the ascent's share is of what its graph leaves
  c.set_ascent_time_limit(kAscentShareOfTimeLimit * solve_clock.remaining());
  const auto& cand = c.alpha_candidates();
  if (c.ascent().tree_is_tour) {  // the 1-tree is a tour: it is optimal
    const auto& t = c.ascent().tree;
    std::vector<std::array<int, 2>> links(p.size(), {-1, -1});
    auto link = [&](int a, int b) {
      links[a][links[a][0] >= 0] = b;
      links[b][links[b][0] >= 0] = a;
    };
    for (int v = 0; v < p.size(); ++v)
      if (t.parent[v] >= 0) link(v, t.parent[v]);
    link(t.special, t.special_partner);
    const std::vector<int> tour = walk_links(links, 0);
    if (is_valid_tour(p, tour)) return {tour, true, 0};
  }
  IteratedLkOptions lk;
  lk.seed = o.seed;
  lk.kicks = o.effort;
  lk.threads = o.threads;
  long kicks = 0;
  // LK's first local optimum lands 0.5-3 % above the ascent's bound on uniform fields and on the
  // Ity sets, 4-30 % on clustered fields and corridors, where the ascent stalls and so its
  // alpha-nearest candidates miss edges a good tour needs. There the linear programme's support
  // (subtour_bound.h) joins the candidates: a 500-site corridor, open, 10296.7 -> 10134.9 m
  const std::vector<int> start = global_cheapest_arc(p, c);
  const double tied = p.fixed_a() >= 0 ? p.big() : 0.0;
  const double bound = route_lower_bound(p, c.ascent());
  lk.lower_bound = bound - tied;  // in tour costs, the tied edge counted
  // LK's first descent (the one iterated_lin_kernighan makes too) tells whether the ascent
  // stalled; above the programme's size there is nothing to decide, so it is not made
  bool stalled = false;
  if (p.size() <= kSubtourBoundMaxNodes) {
    ArrayTour local(start);
    LinKernighan first(p, cand, false);
    first.activate_all(local);
    first.optimize(local);
    const double route = p.tour_cost(local.nodes()) + tied;
    stalled = route - bound > kStalledAscentGap * route;
  }
  const std::vector<std::vector<int>>* lists = &cand;
  std::vector<std::vector<int>> wider;
  if (stalled) {
    wider = cand;
    auto join = [&](int u, int v) {
      if (std::find(wider[u].begin(), wider[u].end(), v) == wider[u].end()) wider[u].push_back(v);
    };
    c.set_subtour_time_limit(kProgrammeShareOfTimeLimit * solve_clock.remaining());
    const SubtourBoundResult& lp = c.subtour(start);
    for (const auto& [u, v] : lp.support) join(u, v), join(v, u);
    lk.lower_bound = std::max(bound, lp.bound) - tied;
    lists = &wider;
  }
  // from the greedy tour in both cases, as measured: the local optimum's array would seed other
  // kicks, and the wider lists lead LK to other local optima. The test above costs one LK pass,
  // about 1 % of the run
  lk.tolerance = kProvenGapTolerance * std::max(0.0, lk.lower_bound + tied);
  lk.time_limit_s = solve_clock.remaining();
  bool timed_out = false;
  const auto tour = iterated_lin_kernighan(p, *lists, start, lk, &kicks, &timed_out);
  // a bound cut short by the time limit gave other candidates and another stopping point
  timed_out = timed_out || c.ascent().hit_time_limit || (stalled && c.subtour(start).hit_time_limit);
  return {tour, p.tour_cost(tour) <= meets_bound_below(lk.lower_bound), kicks, timed_out};
}

}  // namespace romie::planner
