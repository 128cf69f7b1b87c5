// Insertion constructions: LOCAL_CHEAPEST_INSERTION, PARALLEL_CHEAPEST_INSERTION, BEST_INSERTION.
#include <limits>
#include <tuple>

#include "common/input_error.h"
#include "planner/request_error.h"
#include "planner/src/construction/construction.h"

namespace romie::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// a route start -> ... -> terminal as a singly linked list over node ids (terminal may be size())
struct Route {
  Route(const Problem& p) : ends(route_ends(p)), next(p.size() + 1, -1), routed(p.size() + 1, 0) {
    next[ends.start] = ends.terminal;
    routed[ends.start] = routed[ends.terminal] = 1;
  }
  void insert_after(int a, int k) {
    next[k] = next[a];
    next[a] = k;
    routed[k] = 1;
  }
  std::vector<int> sequence() const {
    std::vector<int> s{ends.start};
    for (int c = ends.start; c != ends.terminal; c = next[c]) s.push_back(next[c]);
    return s;
  }
  RouteEnds ends;
  std::vector<int> next;
  std::vector<char> routed;
};

double insertion_cost(const Problem& p, const Route& r, int a, int k) {
  const int b = r.next[a];
  return arc(p, r.ends, a, k) + arc(p, r.ends, k, b) - arc(p, r.ends, a, b);
}

// cheapest position (edge tail) for k in the route, scanning it from the start
std::pair<double, int> cheapest_position(const Problem& p, const Route& r, int k) {
  double best = kInf;
  int at = -1;
  for (int a = r.ends.start; a != r.ends.terminal; a = r.next[a]) {
    const double c = insertion_cost(p, r, a, k);
    if (c < best) best = c, at = a;
  }
  return {best, at};
}

}  // namespace

std::vector<int> local_cheapest_insertion(const Problem& problem) {
  Route r(problem);
  for (int k = 0; k < problem.size(); ++k) {
    if (r.routed[k]) continue;
    r.insert_after(cheapest_position(problem, r, k).second, k);
  }
  return tour_from_route(problem, r.ends, r.sequence());
}

std::vector<int> parallel_cheapest_insertion(const Problem& problem) {
  Route r(problem);
  const int n = problem.size();
  std::vector<double> best(n, kInf);
  std::vector<int> at(n, -1);
  for (int k = 0; k < n; ++k)
    if (!r.routed[k]) std::tie(best[k], at[k]) = cheapest_position(problem, r, k);
  for (;;) {
    int k = -1;
    for (int u = 0; u < n; ++u)
      if (!r.routed[u] && (k < 0 || best[u] < best[k])) k = u;
    if (k < 0) break;
    const int a = at[k];
    r.insert_after(a, k);
    // edge (a, b) is gone; (a, k) and (k, b) are new
    for (int u = 0; u < n; ++u) {
      if (r.routed[u]) continue;
      if (at[u] == a) {
        std::tie(best[u], at[u]) = cheapest_position(problem, r, u);
        continue;
      }
      const double via_a = insertion_cost(problem, r, a, u), via_k = insertion_cost(problem, r, k, u);
      if (via_a < best[u]) best[u] = via_a, at[u] = a;
      if (via_k < best[u]) best[u] = via_k, at[u] = k;
    }
  }
  return tour_from_route(problem, r.ends, r.sequence());
}

std::vector<int> best_insertion(const Problem& problem) {
  constexpr int kMaxSites = 2000;
  if (problem.sites() > kMaxSites)
    throw RequestError("solver", "BEST_INSERTION evaluates every insertion every round (O(n^3)) and "
                                    "accepts at most " + std::to_string(kMaxSites) +
                                    " sites; PARALLEL_CHEAPEST_INSERTION makes the same choices faster");
  Route r(problem);
  for (;;) {
    double best = kInf;
    int node = -1, at = -1;
    for (int k = 0; k < problem.size(); ++k) {
      if (r.routed[k]) continue;
      const auto [c, a] = cheapest_position(problem, r, k);
      if (c < best) best = c, node = k, at = a;
    }
    if (node < 0) break;
    r.insert_after(at, node);
  }
  return tour_from_route(problem, r.ends, r.sequence());
}

}  // namespace romie::planner
