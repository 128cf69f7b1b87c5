// Route-extending constructions: PATH_CHEAPEST_ARC and PATH_MOST_CONSTRAINED_ARC.
#include <algorithm>
#include <limits>

#include "planner/src/construction/construction.h"
#include "planner/src/solve_context.h"

namespace romie::planner {
namespace {

// the nodes the route must pass between its start and terminal
std::vector<char> inner_mask(const Problem& problem, const RouteEnds& ends) {
  std::vector<char> inner(problem.size(), 1);
  inner[ends.start] = 0;
  if (!ends.closed) inner[ends.terminal] = 0;
  return inner;
}

}  // namespace

std::vector<int> path_cheapest_arc(const Problem& problem) {
  const RouteEnds ends = route_ends(problem);
  std::vector<char> free = inner_mask(problem, ends);
  std::vector<int> route{ends.start};
  int left = static_cast<int>(std::count(free.begin(), free.end(), 1));
  for (int cur = ends.start; left > 0; --left) {
    int best = -1;
    double best_cost = std::numeric_limits<double>::infinity();
    for (int j = 0; j < problem.size(); ++j) {
      if (!free[j]) continue;
      const double c = arc(problem, ends, cur, j);
      if (c < best_cost) best_cost = c, best = j;
    }
    free[best] = 0;
    route.push_back(best);
    cur = best;
  }
  route.push_back(ends.terminal);
  return tour_from_route(problem, ends, route);
}

std::vector<int> path_most_constrained_arc(const Problem& problem, SolveContext& context) {
  const RouteEnds ends = route_ends(problem);
  std::vector<char> free = inner_mask(problem, ends);
  const auto& near = context.nearest();  // real sites only; the dummy is never inner
  const int n = problem.sites();
  // options[j]: free sites among j's nearest neighbours; fewer means more constrained
  std::vector<std::vector<int>> listed_by(n);
  std::vector<int> options(n, 0);
  for (int j = 0; j < n; ++j)
    for (int k : near[j]) {
      listed_by[k].push_back(j);
      if (free[k]) ++options[j];
    }
  auto take = [&](int v) {
    free[v] = 0;
    if (v < n)
      for (int j : listed_by[v]) --options[j];
  };
  constexpr int kConsidered = 5;
  std::vector<int> route{ends.start};
  int left = static_cast<int>(std::count(free.begin(), free.end(), 1));
  for (int cur = ends.start; left > 0; --left) {
    // the kConsidered cheapest free arcs from cur
    std::vector<std::pair<double, int>> arcs;
    for (int j = 0; j < problem.size(); ++j)
      if (free[j]) arcs.emplace_back(arc(problem, ends, cur, j), j);
    const size_t m = std::min<size_t>(kConsidered, arcs.size());
    std::partial_sort(arcs.begin(), arcs.begin() + static_cast<long>(m), arcs.end());
    int best = arcs[0].second;
    for (size_t k = 1; k < m; ++k) {
      const int j = arcs[k].second;
      if (j < n && best < n && options[j] < options[best]) best = j;
    }
    take(best);
    route.push_back(best);
    cur = best;
  }
  route.push_back(ends.terminal);
  return tour_from_route(problem, ends, route);
}

}  // namespace romie::planner
