#include "planner/src/bounds/exact.h"
#include "planner/src/solve_context.h"

#include <cmath>
#include <limits>

#include "common/input_error.h"
#include "planner/request_error.h"

namespace romie::planner {

int exact_max_sites(Objective objective) { return objective == Objective::Path ? 22 : 21; }

SolveResult held_karp_exact(const Problem& problem) {
  const int n = problem.sites();
  if (n > exact_max_sites(problem.objective()))
    throw RequestError("solver", "EXACT (Held-Karp) holds at most " +
                                        std::to_string(exact_max_sites(problem.objective())) + " sites in memory; this set has " +
                                        std::to_string(n) + " (use the default solver and its lower bound)");
  const int s = problem.start();
  const int e = problem.objective() == Objective::Path ? problem.end() : -1;
  std::vector<int> inner;  // the sites between the two ends
  for (int v = 0; v < n; ++v)
    if (v != s && v != e) inner.push_back(v);
  const int m = static_cast<int>(inner.size());
  // distances in the reported metric itself (exact geodesic), so the optimum is the metric's
  std::vector<double> md(static_cast<size_t>(n) * n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) md[static_cast<size_t>(a) * n + b] = a == b ? 0.0 : problem.metric_distance(a, b);
  auto dist = [&](int a, int b) { return md[static_cast<size_t>(a) * n + b]; };
  auto d = [&](int a, int b) { return dist(inner[a], inner[b]); };
  // closing cost after the last inner site: back to the start, to the end site, or nothing
  auto close = [&](int j) {
    if (problem.objective() == Objective::Closed) return dist(inner[j], s);
    if (e >= 0) return dist(inner[j], e);
    return 0.0;
  };
  std::vector<int> route{s};
  if (m == 0) {
    if (e >= 0) route.push_back(e);
    return {problem.tour_from_order(route), true, 0};
  }
  const size_t full = (size_t{1} << m) - 1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> dp((full + 1) * static_cast<size_t>(m), kInf);
  auto at = [&](size_t set, int j) -> double& { return dp[set * static_cast<size_t>(m) + static_cast<size_t>(j)]; };
  for (int j = 0; j < m; ++j) at(size_t{1} << j, j) = dist(s, inner[j]);
  for (size_t set = 1; set <= full; ++set) {
    for (int j = 0; j < m; ++j) {
      if (!(set >> j & 1)) continue;
      const double here = at(set, j);
      if (here == kInf) continue;
      for (int k = 0; k < m; ++k) {
        if (set >> k & 1) continue;
        double& next = at(set | (size_t{1} << k), k);
        const double c = here + d(j, k);
        if (c < next) next = c;
      }
    }
  }
  int last = 0;
  double best = kInf;
  for (int j = 0; j < m; ++j)
    if (at(full, j) + close(j) < best) best = at(full, j) + close(j), last = j;
  // walk back: the predecessor whose value plus the arc reproduces the table entry
  std::vector<int> back{last};
  size_t set = full;
  for (int j = last; set != (size_t{1} << j);) {
    const size_t prev_set = set & ~(size_t{1} << j);
    int pick = -1;
    double err = kInf;
    for (int k = 0; k < m; ++k) {
      if (!(prev_set >> k & 1)) continue;
      const double diff = std::abs(at(prev_set, k) + d(k, j) - at(set, j));
      if (diff < err) err = diff, pick = k;
    }
    back.push_back(pick);
    set = prev_set, j = pick;
  }
  for (auto it = back.rbegin(); it != back.rend(); ++it) route.push_back(inner[*it]);
  if (e >= 0) route.push_back(e);
  return {problem.tour_from_order(route), true, static_cast<long>(full)};
}

}  // namespace romie::planner
