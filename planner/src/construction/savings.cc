// SAVINGS: Clarke & Wright (1964) with the start as the depot. Every node starts on its own route
// start -> i -> terminal; routes are merged in decreasing order of the saving
// s(i, j) = c(i, terminal) + c(start, j) - c(i, j) of joining i's route end to j's route start.
// For a closed tour the savings are symmetric and routes may be reversed (the classic method).
#include <algorithm>
#include <array>
#include <limits>
#include <numeric>

#include "planner/src/construction/construction.h"
#include "planner/src/solve_context.h"

namespace romie::planner {

std::vector<int> savings(const Problem& problem, SolveContext& context) {
  const RouteEnds ends = route_ends(problem);
  const int n = problem.size();
  std::vector<int> inner;
  for (int v = 0; v < n; ++v)
    if (v != ends.start && (ends.closed || v != ends.terminal)) inner.push_back(v);
  const int real = problem.sites();
  auto saving = [&](int i, int j) {
    return arc(problem, ends, i, ends.terminal) + arc(problem, ends, ends.start, j) - arc(problem, ends, i, j);
  };
  // candidate pairs: all for small fields, the nearest neighbours otherwise
  std::vector<std::pair<double, std::pair<int, int>>> pairs;
  const bool all_pairs = real <= 1500;
  for (int i : inner)
    if (all_pairs || i >= real) {
      for (int j : inner)
        if (i != j && (ends.closed ? i < j : true)) pairs.push_back({saving(i, j), {i, j}});
    } else {
      for (int j : context.nearest()[i])
        if (j != ends.start && (ends.closed || j != ends.terminal)) pairs.push_back({saving(i, j), {i, j}});
    }
  std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  // routes as node chains: nb[v] holds up to two chain neighbours; ends of a chain are joinable
  std::vector<std::array<int, 2>> nb(n, {-1, -1});
  std::vector<int> other_end(n);
  std::iota(other_end.begin(), other_end.end(), 0);
  std::vector<char> is_head(n, 1), is_tail(n, 1);  // orientation for the directed (open/path) case
  auto degree = [&](int v) { return (nb[v][0] >= 0) + (nb[v][1] >= 0); };
  int routes = static_cast<int>(inner.size());
  auto join = [&](int i, int j) {
    const int ei = other_end[i], ej = other_end[j];
    nb[i][nb[i][0] >= 0] = j;
    nb[j][nb[j][0] >= 0] = i;
    other_end[ei] = ej, other_end[ej] = ei;
    is_tail[i] = 0, is_head[j] = 0;
    --routes;
  };
  auto joinable = [&](int i, int j) {
    if (degree(i) == 2 || degree(j) == 2 || other_end[i] == j) return false;
    if (ends.closed) return true;
    return is_tail[i] && is_head[j];  // directed: i ends its route, j starts another
  };
  for (const auto& [s, e] : pairs)
    if (routes > 1 && joinable(e.first, e.second)) join(e.first, e.second);
  // routes still apart (sparse pairs or direction): join the best remaining end pairs
  while (routes > 1) {
    double best = -std::numeric_limits<double>::infinity();
    int bi = -1, bj = -1;
    std::vector<int> loose;
    for (int v : inner)
      if (degree(v) < 2) loose.push_back(v);
    for (int i : loose)
      for (int j : loose)
        if (i != j && joinable(i, j) && saving(i, j) > best) best = saving(i, j), bi = i, bj = j;
    join(bi, bj);
  }
  // the single chain: from its head (directed) or any end, between start and terminal
  int first = -1;
  for (int v : inner)
    if (degree(v) < 2 && (ends.closed || is_head[v])) { first = v; break; }
  if (inner.size() == 1) first = inner[0];
  std::vector<int> route{ends.start};
  if (first >= 0)  // none when every site is the start or the end (a path of two sites)
    for (int v : walk_links(nb, first)) route.push_back(v);
  route.push_back(ends.terminal);
  return tour_from_route(problem, ends, route);
}

}  // namespace romie::planner
