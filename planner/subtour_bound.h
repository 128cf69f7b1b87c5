// The Held-Karp bound solved exactly: the subtour-elimination linear programme (Dantzig,
// Fulkerson & Johnson 1954), whose optimum is the value Held & Karp's 1-tree ascent converges to.
// The ascent creeps where whole groups of sites need one penalty (clusters, corridors); the
// programme gets there in a few dozen rounds of cuts.
//
// Cutting planes on a sparse edge set: LEMON's LP interface (GLPK in Debian's build) solves over
// the candidate edges and the given tour; each round adds the subtours of a disconnected support
// graph or, once it is connected, every cut of its Gomory-Hu tree below 2; then the complete
// graph is priced and edges of negative reduced cost join. The bound reported is the dual one,
// sum of duals times right-hand sides plus every negative reduced cost over the complete graph,
// so it is a proven lower bound whenever the loop stops (round cap included).
#pragma once

#include <vector>

#include "planner/held_karp_bound.h"
#include "planner/problem.h"
#include "planner/solver.h"

namespace romie::planner {

struct SubtourBoundOptions {
  int max_rounds = 150;  // separation and pricing rounds; ity_1000 needs about 40
};

struct SubtourBoundResult {
  double bound = 0;        // proven lower bound on the route cost (the tied edge not counted)
  bool converged = false;  // no violated cut and no negative reduced cost left
  int rounds = 0;  // programmes solved
  int cuts = 0;     // subtour constraints in the final programme
  int columns = 0;  // edges in the final programme
};

// sizes above which the programme is not attempted (complete-graph pricing is O(n^2))
constexpr int kSubtourBoundMaxNodes = 3000;

// `tour`: any closed tour over the problem's nodes (its edges keep the first programme feasible)
SubtourBoundResult subtour_bound(const Problem& problem, const CandidateGraph& graph, const std::vector<int>& tour,
                                 const SubtourBoundOptions& options = {});

// the strongest proven bound on the route cost (metres or deg1e5 units; the tied edge not
// counted): the subtour programme up to kSubtourBoundMaxNodes nodes, the 1-tree ascent above
// (and wherever the ascent is higher). `tour`: a tour to start from, or empty for a greedy one
struct RouteBound {
  double value = 0;
  const char* method = "";  // "subtour_lp" or "one_tree_ascent"
};
RouteBound best_route_bound(const Problem& problem, SolveContext& context, const std::vector<int>& tour);

}  // namespace romie::planner
