// Arc-choosing constructions: GLOBAL_CHEAPEST_ARC (greedy edge), LOCAL_CHEAPEST_ARC and
// FIRST_UNBOUND_MIN_VALUE (successor by successor, in node-index order).
#include <algorithm>
#include <array>
#include <limits>
#include <numeric>

#include "planner/src/construction/construction.h"
#include "planner/src/solve_context.h"

namespace romie::planner {
namespace {

struct DisjointSets {
  explicit DisjointSets(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) { parent[find(a)] = find(b); }
  std::vector<int> parent;
};

}  // namespace

std::vector<int> global_cheapest_arc(const Problem& problem, SolveContext& context) {
  const int n = problem.size(), sites = problem.sites();
  std::vector<std::array<int, 2>> adj(n, {-1, -1});
  std::vector<int> degree(n, 0);
  DisjointSets sets(n);
  int edges = 0;
  auto link = [&](int a, int b) {
    adj[a][degree[a]++] = b;
    adj[b][degree[b]++] = a;
    sets.unite(a, b);
    ++edges;
  };
  if (problem.fixed_a() >= 0) link(problem.fixed_a(), problem.fixed_b());
  const int dummy = problem.has_dummy() ? sites : -1;
  auto can_link = [&](int a, int b) {
    return a != dummy && b != dummy && degree[a] < 2 && degree[b] < 2 && sets.find(a) != sets.find(b);
  };
  // arcs in increasing (length, i, j) order, each taken when it can be
  std::vector<std::pair<double, std::pair<int, int>>> arcs;
  auto take_in_order = [&] {
    std::sort(arcs.begin(), arcs.end());
    for (const auto& [c, e] : arcs)
      if (can_link(e.first, e.second)) link(e.first, e.second);
    arcs.clear();
  };
  if (sites <= 1500) {
    // every pair, in effect: first the pairs no longer than r, then (below) the rest among the
    // sites still short of two links. Sorting all n^2 / 2 pairs was 7 % of the default solver's
    // time on ity_1000. r is 2.5x the median nearest-site distance: about 4 sites per disc on a
    // uniform field
    std::vector<double> nearest(sites, std::numeric_limits<double>::infinity());
    for (int i = 0; i < sites; ++i)
      for (int j = i + 1; j < sites; ++j) {
        const double d = problem.distance(i, j);
        nearest[i] = std::min(nearest[i], d), nearest[j] = std::min(nearest[j], d);
      }
    std::nth_element(nearest.begin(), nearest.begin() + sites / 2, nearest.end());
    const double r = 2.5 * nearest[sites / 2];
    for (int i = 0; i < sites; ++i)
      for (int j = i + 1; j < sites; ++j)
        if (const double d = problem.distance(i, j); d <= r) arcs.push_back({d, {i, j}});
  } else {
    const auto& near = context.nearest();
    for (int i = 0; i < sites; ++i)
      for (int j : near[i])
        if (i < j || std::find(near[j].begin(), near[j].end(), i) == near[j].end())
          arcs.push_back({problem.distance(i, j), {std::min(i, j), std::max(i, j)}});
  }
  take_in_order();
  // join what is left with every pair of sites still short of two links, in the same order: the
  // cheapest pair that can be linked each time. An arc at a site with two links is never taken,
  // and one offered again was refused for closing a cycle, which it still would; so up to 1500
  // sites the two passes take what one sorted pass over every pair would
  std::vector<int> short_of_two;
  for (int v = 0; v < sites; ++v)
    if (degree[v] < 2) short_of_two.push_back(v);
  for (size_t x = 0; x < short_of_two.size(); ++x)
    for (size_t y = x + 1; y < short_of_two.size(); ++y) {
      const int i = short_of_two[x], j = short_of_two[y];
      arcs.push_back({problem.distance(i, j), {i, j}});
    }
  take_in_order();
  // close the single remaining path
  std::vector<int> ends;
  for (int v = 0; v < n; ++v)
    if (degree[v] < 2) ends.push_back(v);
  if (ends.size() == 2) link(ends[0], ends[1]);
  (void)edges;
  return walk_links(adj, problem.start());
}

namespace {

// successor-by-successor construction over the route start..terminal, as OR-Tools' constraint
// search does it: nodes are taken in index order and `choose` picks among the successors that
// keep the partial assignment completable (no cycle, no early arrival at the terminal), which is
// what its no-cycle propagation leaves in the domain
template <class Choose>
std::vector<int> successor_construction(const Problem& problem, Choose choose) {
  const RouteEnds ends = route_ends(problem);
  const int total = problem.size() + (ends.closed ? 1 : 0);  // node ids, with the virtual terminal
  std::vector<int> succ(total, -1), pred(total, -1);
  // head[tail of a fragment] = its head, and back: fragments are joined tail -> head
  std::vector<int> head_of(total), tail_of(total);
  std::iota(head_of.begin(), head_of.end(), 0);
  std::iota(tail_of.begin(), tail_of.end(), 0);
  int unbound = total - 1;  // every node but the terminal needs a successor
  std::vector<int> feasible;
  for (int i = 0; i < total; ++i) {
    if (i == ends.terminal) continue;
    feasible.clear();
    for (int j = 0; j < total; ++j) {
      if (j == i || j == ends.start || pred[j] >= 0) continue;
      if (j == head_of[i]) continue;  // would close a cycle
      // any set of disjoint paths can still be chained start -> ... -> terminal, except when the
      // start's fragment would reach the terminal while nodes remain outside it
      if (head_of[i] == ends.start && tail_of[j] == ends.terminal && unbound > 1) continue;
      feasible.push_back(j);
    }
    const int j = choose(ends, i, feasible);
    succ[i] = j, pred[j] = i;
    // join the fragment ending at i with the one starting at j
    const int h = head_of[i], t = tail_of[j];
    tail_of[h] = t, head_of[t] = h;
    --unbound;
  }
  std::vector<int> route{ends.start};
  for (int c = ends.start; c != ends.terminal; c = succ[c]) route.push_back(succ[c]);
  return tour_from_route(problem, ends, route);
}

}  // namespace

std::vector<int> local_cheapest_arc(const Problem& problem) {
  return successor_construction(problem, [&](const RouteEnds& ends, int i, const std::vector<int>& f) {
    int best = f.front();
    double best_cost = arc(problem, ends, i, best);
    for (int j : f) {
      const double c = arc(problem, ends, i, j);
      if (c < best_cost) best_cost = c, best = j;
    }
    return best;
  });
}

std::vector<int> first_unbound_min_value(const Problem& problem) {
  return successor_construction(problem, [](const RouteEnds&, int, const std::vector<int>& f) {
    return *std::min_element(f.begin(), f.end());
  });
}

}  // namespace romie::planner
