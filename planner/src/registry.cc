#include <algorithm>
#include <array>
#include <cctype>

#include "planner/src/construction/construction.h"
#include "planner/src/bounds/exact.h"
#include "planner/src/lin_kernighan/lin_kernighan.h"
#include "planner/src/metaheuristics/metaheuristics.h"
#include "planner/src/learning/q_learning.h"
#include "planner/src/solve_context.h"

namespace romie::planner {
namespace {

// above this gap between LK's first local optimum and the ascent's bound the ascent has stalled
// (measured: 0.5-2.8 % on uniform fields and the Ity sets, 3.9-30 % on clustered ones and corridors)
constexpr double kStalledAscentGap = 0.04;
// the search stops once its tour is proven within this share of the optimum (CPLEX's default
// relative MIP gap): a 400-site corridor, whose subtour LP bound is 0.005 % below the tour LK
// finds, took 7.4 s on kicks that could not gain more than that
constexpr double kProvenGapTolerance = 1e-4;

// wraps a construction that needs only the problem
template <class F>
SolveFn construct(F f) {
  return [f](const Problem& p, const SolveOptions&, SolveContext&) { return SolveResult{f(p), false, 0}; };
}
template <class F>
SolveFn construct_ctx(F f) {
  return [f](const Problem& p, const SolveOptions&, SolveContext& c) { return SolveResult{f(p, c), false, 0}; };
}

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
  const auto tour = iterated_lin_kernighan(p, *lists, start, lk, &kicks);
  return {tour, p.tour_cost(tour) <= meets_bound_below(lk.lower_bound), kicks};
}

std::vector<SolverInfo> make_registry() {
  using F = SolverFamily;
  std::vector<SolverInfo> r;
  r.push_back({"PATH_CHEAPEST_ARC", {"PCA", "NEAREST_NEIGHBOUR"}, F::FirstSolution, false,
               "extend the route to the nearest unvisited site", construct(path_cheapest_arc)});
  r.push_back({"PATH_MOST_CONSTRAINED_ARC", {"PMCA"}, F::FirstSolution, false,
               "extend the route to the most constrained of the 5 nearest unvisited sites",
               construct_ctx(path_most_constrained_arc)});
  r.push_back({"LOCAL_CHEAPEST_INSERTION", {"LCI"}, F::FirstSolution, false,
               "insert sites in index order, each at its cheapest position", construct(local_cheapest_insertion)});
  r.push_back({"GLOBAL_CHEAPEST_ARC", {"GCA", "GREEDY_EDGE"}, F::FirstSolution, false,
               "greedy edge matching: cheapest arcs first, no degree 3, no early cycle",
               construct_ctx(global_cheapest_arc)});
  r.push_back({"LOCAL_CHEAPEST_ARC", {"LCA"}, F::FirstSolution, false,
               "in index order, each site's cheapest feasible successor", construct(local_cheapest_arc)});
  r.push_back({"FIRST_UNBOUND_MIN_VALUE", {"FUMV"}, F::FirstSolution, false,
               "in index order, each site's lowest-index feasible successor", construct(first_unbound_min_value)});
  r.push_back({"SAVINGS", {"CLARKE_WRIGHT"}, F::FirstSolution, false,
               "Clarke-Wright savings with the start as depot", construct_ctx(savings)});
  r.push_back({"CHRISTOFIDES", {"CHR"}, F::FirstSolution, false,
               "MST + minimum-weight perfect matching (LEMON) + Euler walk, Hoogeveen for paths",
               construct(christofides)});
  r.push_back({"PARALLEL_CHEAPEST_INSERTION", {"PCI", "CHEAPEST_INSERTION"}, F::FirstSolution, false,
               "insert the cheapest (site, position) pair each round, with cached positions",
               construct(parallel_cheapest_insertion)});
  r.push_back({"SWEEP", {}, F::FirstSolution, false, "sites by polar angle around the start", construct(sweep)});
  r.push_back({"BEST_INSERTION", {"BI"}, F::FirstSolution, false,
               "cheapest insertion evaluated exhaustively each round (at most 2000 sites)",
               construct(best_insertion)});
  r.push_back({"GREEDY_DESCENT", {"GD"}, F::Metaheuristic, false,
               "descent to the first local optimum (2-opt, relocate, exchange)", greedy_descent});
  r.push_back({"GUIDED_LOCAL_SEARCH", {"GLS"}, F::Metaheuristic, false,
               "descent on arc costs penalised at each local optimum", guided_local_search});
  r.push_back({"SIMULATED_ANNEALING", {"SA"}, F::Metaheuristic, true,
               "random moves, Metropolis acceptance, geometric cooling", simulated_annealing});
  r.push_back({"TABU_SEARCH", {"TS"}, F::Metaheuristic, false,
               "best admissible move; recently changed arcs are tabu", tabu_search});
  r.push_back({"GENERIC_TABU_SEARCH", {"GTS"}, F::Metaheuristic, false,
               "best admissible move; recently visited objective values are tabu", generic_tabu_search});
  r.push_back({"Q_LEARNING", {"QL"}, F::ReinforcementLearning, true, "tabular Q-learning (the study's text's setting; --rl-params)",
               [](const Problem& p, const SolveOptions& o, SolveContext&) { return q_learning(p, o, o.learning); }});
  r.push_back({"DOUBLE_Q_LEARNING", {"DQL"}, F::ReinforcementLearning, true,
               "tabular double Q-learning (the study's text's setting; --rl-params)",
               [](const Problem& p, const SolveOptions& o, SolveContext&) { return double_q_learning(p, o, o.learning); }});
  r.push_back({"EXACT", {"HELD_KARP", "HK"}, F::Exact, false, "Held-Karp dynamic programming (small sets)",
               [](const Problem& p, const SolveOptions&, SolveContext&) { return held_karp_exact(p); }});
  r.push_back({"ITERATED_LIN_KERNIGHAN", {"ILK", "LK", "DEFAULT", "BEST"}, F::LinKernighan, true,
               "iterated Lin-Kernighan on alpha-nearness candidates (the default)", solve_default});
  return r;
}

std::string upper(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  std::replace(s.begin(), s.end(), '-', '_');
  return s;
}

}  // namespace

const char* to_string(SolverFamily f) {
  switch (f) {
    case SolverFamily::FirstSolution: return "first_solution";
    case SolverFamily::Metaheuristic: return "metaheuristic";
    case SolverFamily::ReinforcementLearning: return "reinforcement_learning";
    case SolverFamily::Exact: return "exact";
    case SolverFamily::LinKernighan: return "lin_kernighan";
  }
  return "?";
}

const std::vector<SolverInfo>& solvers() {
  static const std::vector<SolverInfo> registry = make_registry();
  return registry;
}

bool is_q_learner(const std::string& name) {
  const SolverInfo* info = name.empty() ? &default_solver() : find_solver(name);
  return info && info->family == SolverFamily::ReinforcementLearning;
}

const SolverInfo* find_solver(const std::string& name) {
  const std::string key = upper(name);
  for (const auto& s : solvers()) {
    if (s.name == key) return &s;
    for (const auto& a : s.aliases)
      if (a == key) return &s;
  }
  return nullptr;
}

const SolverInfo& default_solver() { return solvers().back(); }

}  // namespace romie::planner
