// CHRISTOFIDES (1976): minimum spanning tree, minimum-weight perfect matching of the vertices whose
// degree has the wrong parity, Euler walk, shortcut. For a path start..end the wrong-parity set is
// odd(T) xor {start, end} (Hoogeveen 1991); for an open path the free end is the vertex the
// matching leaves to a zero-cost partner. The matching and the Euler walk are LEMON's; LEMON's own
// ChristofidesTsp needs a complete cost map and a closed tour, so the steps are assembled here.
#include <algorithm>
#include <limits>
#include <set>

#include <lemon/euler.h>
#include <lemon/list_graph.h>
#include <lemon/matching.h>

#include "planner/src/construction/construction.h"
#include "planner/src/tours/neighbours.h"

namespace romie::planner {
namespace {

// pairs up `odd` (plus a zero-cost free partner when `with_free` is set) by a minimum-weight
// perfect matching; returns the pairs, with -1 standing for the free partner
std::vector<std::pair<int, int>> match(const Problem& problem, const std::vector<int>& odd, bool with_free) {
  using lemon::ListGraph;
  ListGraph g;
  std::vector<ListGraph::Node> node;
  for (size_t k = 0; k < odd.size(); ++k) node.push_back(g.addNode());
  ListGraph::Node free_node;
  if (with_free) free_node = g.addNode();
  ListGraph::EdgeMap<double> weight(g);
  const bool dense = odd.size() <= 1200;
  // sparse above that size: each vertex's 12 nearest among the odd set (the bound on quality is
  // then Christofides' only for the matching within those edges)
  std::set<std::pair<size_t, size_t>> linked;
  auto add = [&](size_t a, size_t b) {
    auto e = g.addEdge(node[a], node[b]);
    weight[e] = -problem.distance(odd[a], odd[b]);
  };
  if (dense) {
    for (size_t a = 0; a < odd.size(); ++a)
      for (size_t b = a + 1; b < odd.size(); ++b) add(a, b);
  } else {
    for (size_t a = 0; a < odd.size(); ++a) {
      std::vector<std::pair<double, size_t>> near;
      for (size_t b = 0; b < odd.size(); ++b)
        if (b != a) near.emplace_back(problem.distance(odd[a], odd[b]), b);
      const size_t k = std::min<size_t>(12, near.size());
      std::partial_sort(near.begin(), near.begin() + static_cast<long>(k), near.end());
      for (size_t m = 0; m < k; ++m) {
        const size_t b = near[m].second;
        if (linked.insert({std::min(a, b), std::max(a, b)}).second) add(a, b);
      }
    }
  }
  if (with_free)
    for (size_t a = 0; a < odd.size(); ++a) weight[g.addEdge(node[a], free_node)] = 0.0;
  std::vector<std::pair<int, int>> pairs;
  std::vector<char> matched(odd.size(), 0);
  lemon::MaxWeightedPerfectMatching<ListGraph, ListGraph::EdgeMap<double>> mwpm(g, weight);
  if (mwpm.run()) {
    for (size_t a = 0; a < odd.size(); ++a) {
      if (matched[a]) continue;
      const auto m = mwpm.mate(node[a]);
      if (with_free && m == free_node) {
        pairs.emplace_back(odd[a], -1);
        matched[a] = 1;
        continue;
      }
      const size_t b = static_cast<size_t>(g.id(m));
      matched[a] = matched[b] = 1;
      pairs.emplace_back(odd[a], odd[b]);
    }
    return pairs;
  }
  // the sparse graph had no perfect matching: pair the rest greedily by distance
  lemon::MaxWeightedMatching<ListGraph, ListGraph::EdgeMap<double>> mwm(g, weight);
  for (ListGraph::EdgeIt e(g); e != lemon::INVALID; ++e) weight[e] += 1e12;  // cardinality first
  mwm.run();
  bool free_used = false;
  for (size_t a = 0; a < odd.size(); ++a) {
    if (matched[a]) continue;
    const auto m = mwm.mate(node[a]);
    if (m == lemon::INVALID) continue;
    if (with_free && m == free_node) {
      pairs.emplace_back(odd[a], -1), matched[a] = 1, free_used = true;
      continue;
    }
    const size_t b = static_cast<size_t>(g.id(m));
    matched[a] = matched[b] = 1;
    pairs.emplace_back(odd[a], odd[b]);
  }
  std::vector<size_t> rest;
  for (size_t a = 0; a < odd.size(); ++a)
    if (!matched[a]) rest.push_back(a);
  if (with_free && !free_used && !rest.empty()) {
    pairs.emplace_back(odd[rest.back()], -1);
    rest.pop_back();
  }
  while (rest.size() >= 2) {
    const size_t a = rest.back();
    rest.pop_back();
    size_t best = 0;
    for (size_t m = 1; m < rest.size(); ++m)
      if (problem.distance(odd[a], odd[rest[m]]) < problem.distance(odd[a], odd[rest[best]])) best = m;
    pairs.emplace_back(odd[a], odd[rest[best]]);
    rest.erase(rest.begin() + static_cast<long>(best));
  }
  return pairs;
}

}  // namespace

std::vector<int> christofides(const Problem& problem) {
  const RouteEnds ends = route_ends(problem);
  const int n = problem.sites();
  const int s = ends.start;
  const int e = problem.objective() == Objective::Path ? ends.terminal : -1;
  const std::vector<int> parent = minimum_spanning_tree(problem);
  std::vector<int> degree(n, 0);
  for (int v = 0; v < n; ++v)
    if (parent[v] >= 0) ++degree[v], ++degree[parent[v]];
  std::vector<char> wrong(n, 0);
  for (int v = 0; v < n; ++v) wrong[v] = degree[v] % 2;
  if (problem.objective() != Objective::Closed) wrong[s] ^= 1;  // the walk must end at s
  if (e >= 0) wrong[e] ^= 1;                                    // and begin at e
  std::vector<int> odd;
  for (int v = 0; v < n; ++v)
    if (wrong[v]) odd.push_back(v);
  const bool open = problem.objective() == Objective::Open;
  const auto pairs = match(problem, odd, open);

  // multigraph: tree + matching (+ an edge that closes the walk for path and open objectives)
  using lemon::ListGraph;
  ListGraph g;
  std::vector<ListGraph::Node> node;
  for (int v = 0; v < n; ++v) node.push_back(g.addNode());
  for (int v = 0; v < n; ++v)
    if (parent[v] >= 0) g.addEdge(node[v], node[parent[v]]);
  int free_end = e;
  for (const auto& [a, b] : pairs) {
    if (b < 0) free_end = a;
    else g.addEdge(node[a], node[b]);
  }
  if (free_end < 0 && open) free_end = s;  // n == 1 corner: nothing to match
  std::vector<int> walk;
  if (ends.closed) {
    for (lemon::EulerIt<ListGraph> it(g, node[s]); it != lemon::INVALID; ++it)
      walk.push_back(g.id(g.source(static_cast<ListGraph::Arc>(it))));
  } else {
    // close the walk through a marked edge free_end - s, and start just after it
    const auto closing = g.addEdge(node[free_end], node[s]);
    std::vector<int> circuit;
    std::vector<ListGraph::Arc> arcs;
    for (lemon::EulerIt<ListGraph> it(g, node[s]); it != lemon::INVALID; ++it) arcs.push_back(it);
    size_t cut = 0;
    for (size_t k = 0; k < arcs.size(); ++k)
      if (ListGraph::Edge(arcs[k]) == closing) cut = k;
    // the arc after the closing one starts at s (or at free_end, walked backwards)
    for (size_t k = 1; k <= arcs.size(); ++k) circuit.push_back(g.id(g.source(arcs[(cut + k) % arcs.size()])));
    if (circuit.front() != s) std::reverse(circuit.begin(), circuit.end());
    walk = circuit;
  }
  // shortcut repeated vertices
  std::vector<char> seen(problem.size() + 1, 0);
  std::vector<int> route;
  for (int v : walk)
    if (!seen[v] && v != e) seen[v] = 1, route.push_back(v);
  if (route.empty() || route.front() != s) {
    route.erase(std::remove(route.begin(), route.end(), s), route.end());
    route.insert(route.begin(), s);
  }
  route.push_back(ends.terminal);
  return tour_from_route(problem, ends, route);
}

}  // namespace romie::planner
