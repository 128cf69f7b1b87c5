#include <algorithm>
#include <array>
#include <cctype>

#include "planner/src/bounds/exact.h"
#include "planner/src/construction/construction.h"
#include "planner/src/learning/q_learning.h"
#include "planner/src/lin_kernighan/default_solver.h"
#include "planner/src/lin_kernighan/lin_kernighan.h"
#include "planner/src/metaheuristics/metaheuristics.h"
#include "planner/src/solve_context.h"

namespace romie::planner {
namespace {

// wraps a construction that needs only the problem
template <class F>
SolveFn construct(F f) {
  return [f](const Problem& p, const SolveOptions&, SolveContext&) { return SolveResult{f(p), false, 0}; };
}
template <class F>
SolveFn construct_ctx(F f) {
  return [f](const Problem& p, const SolveOptions&, SolveContext& c) { return SolveResult{f(p, c), false, 0}; };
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
