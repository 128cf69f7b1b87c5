// The metaheuristics of the study (OR-Tools' names), each starting from PATH_CHEAPEST_ARC (what
// OR-Tools' automatic first solution picks for a TSP) and searching the neighbourhood of
// local_search.h. Each honours SolveOptions::time_limit_s; SolveOptions::effort sets a
// deterministic budget (the default depends on the size).
#pragma once

#include "planner/src/solve_context.h"

namespace romie::planner {

// descend to the first local optimum and stop
SolveResult greedy_descent(const Problem& problem, const SolveOptions& options, SolveContext& context);
// Voudouris & Tsang: at each local optimum, penalise the tour arcs of greatest utility
// c / (1 + p) and descend again on c * (1 + lambda * p); keeps the best true-cost tour
SolveResult guided_local_search(const Problem& problem, const SolveOptions& options, SolveContext& context);
// Kirkpatrick et al.: random neighbourhood moves, Metropolis acceptance, geometric cooling
SolveResult simulated_annealing(const Problem& problem, const SolveOptions& options, SolveContext& context);
// best admissible move each iteration; recently removed arcs may not be re-added for a tenure,
// unless the move beats the best tour (aspiration)
SolveResult tabu_search(const Problem& problem, const SolveOptions& options, SolveContext& context);
// best admissible move each iteration; a move is tabu when the tour cost it leads to is one of the
// recently visited costs (tabu on the objective value), unless it beats the best tour
SolveResult generic_tabu_search(const Problem& problem, const SolveOptions& options, SolveContext& context);

}  // namespace romie::planner
