// First-solution strategies under the study's (OR-Tools) names. Each builds a route from the start
// to the route's terminal (the start again for closed, the dummy for open, the end site for path)
// and returns it as a closed tour over Problem::size() nodes.
#pragma once

#include <array>
#include <vector>

#include "planner/problem.h"
#include "planner/src/solve_context.h"

namespace romie::planner {

// the route's two ends as the constructions see them; `terminal` is problem.size() (a virtual
// copy of the start) for a closed tour
struct RouteEnds {
  int start;
  int terminal;
  bool closed;
};
RouteEnds route_ends(const Problem& problem);
// arc cost used while building: metres between sites, 0 to the dummy, the virtual terminal as the start
double arc(const Problem& problem, const RouteEnds& ends, int i, int j);
// the closed tour over problem nodes for a route start..terminal given as a node sequence
std::vector<int> tour_from_route(const Problem& problem, const RouteEnds& ends, const std::vector<int>& route);

// the node sequence of a path or cycle whose nodes hold up to two neighbours each (-1: none),
// walked from `start` (an end of a path) until it ends or comes back
std::vector<int> walk_links(const std::vector<std::array<int, 2>>& links, int start);

// nearest neighbour: extend the route from its last node to the cheapest unvisited node
std::vector<int> path_cheapest_arc(const Problem& problem);
// extend from the last node to the most constrained of its nearest unvisited nodes (fewest
// unvisited nodes left among its own nearest neighbours), cheapest first on ties
std::vector<int> path_most_constrained_arc(const Problem& problem, SolveContext& context);
// insert the nodes in index order, each at its cheapest position
std::vector<int> local_cheapest_insertion(const Problem& problem);
// repeatedly insert the (node, position) of least cost, with cached best positions
std::vector<int> parallel_cheapest_insertion(const Problem& problem);
// the same choice evaluated exhaustively each round (O(n^3)); refuses above 2000 sites
std::vector<int> best_insertion(const Problem& problem);
// greedy edge matching: cheapest arcs first, no node of degree 3, no early cycle
std::vector<int> global_cheapest_arc(const Problem& problem, SolveContext& context);
// in index order, give each node without a successor its cheapest feasible successor
std::vector<int> local_cheapest_arc(const Problem& problem);
// in index order, give each node without a successor the first (lowest-index) feasible node
std::vector<int> first_unbound_min_value(const Problem& problem);
// Clarke-Wright savings with the start as the depot
std::vector<int> savings(const Problem& problem, SolveContext& context);
// Christofides: minimum spanning tree + minimum-weight perfect matching (LEMON) + Euler walk;
// Hoogeveen's variant for path and open objectives
std::vector<int> christofides(const Problem& problem);
// visit the sites by polar angle around the start, beginning after the widest angular gap
std::vector<int> sweep(const Problem& problem);

}  // namespace romie::planner
