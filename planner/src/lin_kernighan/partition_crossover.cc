#include "planner/src/lin_kernighan/partition_crossover.h"

#include <algorithm>
#include <numeric>
#include <lemon/connectivity.h>
#include <lemon/smart_graph.h>

namespace romie::planner {

namespace {

// whether w is a neighbour of u on `tour`, whose node positions are `pos`
bool adjacent(const std::vector<int>& tour, const std::vector<int>& pos, int u, int w) {
  const int n = static_cast<int>(tour.size()), p = pos[u];
  return tour[(p + 1) % n] == w || tour[(p + n - 1) % n] == w;
}

// a maximal stretch of one tour's consecutive nodes with the same component label
struct Run {
  int label, first, last;  // positions in Runs::order
};

struct Runs {
  std::vector<int> order;  // the tour, rotated so that no run wraps past its end
  std::vector<Run> runs;
};

// the runs of labelled nodes (label >= 0) along `tour`; none when every node has one label
Runs runs_of(const std::vector<int>& tour, const std::vector<int>& label) {
  const int n = static_cast<int>(tour.size());
  Runs r;
  int s = 0;
  while (s < n && label[tour[s]] == label[tour[(s + n - 1) % n]]) ++s;
  if (s == n) return r;
  r.order.resize(n);
  for (int i = 0; i < n; ++i) r.order[i] = tour[(s + i) % n];
  for (int i = 0; i < n; ++i) {
    const int l = label[r.order[i]];
    if (l < 0) continue;
    const int first = i;
    while (i + 1 < n && label[r.order[i + 1]] == l) ++i;
    r.runs.push_back({l, first, i});
  }
  return r;
}

// per label, whether both tours run between the same pairs of entry nodes: then the other's
// runs can replace the base's whatever the rest of the child is
std::vector<char> same_entry_pairs(const Runs& base, const Runs& other, int labels) {
  const int n = static_cast<int>(base.order.size());
  std::vector<int> other_end(n, -1), count(labels, 0);
  std::vector<char> same(labels, 1);
  for (const Run& run : other.runs) {
    const int u = other.order[run.first], w = other.order[run.last];
    other_end[u] = w, other_end[w] = u;
    ++count[run.label];
  }
  // each node ends at most one run of the other tour, so matching every run of the base by its
  // ends and having as many runs makes the pairs the same
  for (const Run& run : base.runs) {
    if (other_end[base.order[run.first]] != base.order[run.last]) same[run.label] = 0;
    --count[run.label];
  }
  for (int l = 0; l < labels; ++l) same[l] &= count[l] == 0;
  return same;
}

// the crossover on tours over nodes 0..size-1 whose edge costs `cost` gives; `base` is the
// shorter parent
template <class Cost>
std::vector<int> cross(const std::vector<int>& base, const std::vector<int>& other, const Cost& cost,
                       CrossoverStats* stats) {
  const int n = static_cast<int>(base.size());
  std::vector<int> pos_base(n), pos_other(n);
  for (int i = 0; i < n; ++i) pos_base[base[i]] = i, pos_other[other[i]] = i;

  // the components of the edges only one parent has
  lemon::SmartGraph g;
  g.reserveNode(n);
  for (int i = 0; i < n; ++i) g.addNode();
  std::vector<char> differs(n, 0);
  auto add_unshared = [&](const std::vector<int>& tour, const std::vector<int>& pos_in_other,
                          const std::vector<int>& other_tour) {
    for (int i = 0; i < n; ++i) {
      const int u = tour[i], w = tour[(i + 1) % n];
      if (adjacent(other_tour, pos_in_other, u, w)) continue;
      g.addEdge(g.nodeFromId(u), g.nodeFromId(w));
      differs[u] = differs[w] = 1;
    }
  };
  add_unshared(base, pos_other, other);
  add_unshared(other, pos_base, base);
  lemon::SmartGraph::NodeMap<int> component(g);
  lemon::connectedComponents(g, component);
  std::vector<int> label(n, -1);
  int labels = 0;
  {
    std::vector<int> id(n, -1);
    for (int u = 0; u < n; ++u) {
      if (!differs[u]) continue;
      int& c = id[component[g.nodeFromId(u)]];
      if (c < 0) c = labels++;
      label[u] = c;
    }
  }
  if (stats) stats->components = labels;

  // what taking the other parent's edges in each component would save
  std::vector<double> gain(labels, 0.0);
  for (int i = 0; i < n; ++i) {
    const int u = base[i], w = base[(i + 1) % n];
    if (!adjacent(other, pos_other, u, w)) gain[label[u]] += cost(u, w);
    const int x = other[i], y = other[(i + 1) % n];
    if (!adjacent(base, pos_base, x, y)) gain[label[x]] -= cost(x, y);
  }
  // the child: each node keeps its two edges from the parent its component is taken from
  std::vector<char> taken(labels, 0);
  auto neighbours = [&](int u, int* x, int* y) {
    const bool from_other = label[u] >= 0 && taken[label[u]];
    const std::vector<int>& tour = from_other ? other : base;
    const int p = (from_other ? pos_other : pos_base)[u];
    *x = tour[(p + 1) % n], *y = tour[(p + n - 1) % n];
  };
  auto walk = [&](std::vector<int>* out) {  // the nodes met from base[0] until back there
    int prev = -1, u = base[0], steps = 0;
    do {
      if (out) out->push_back(u);
      int x, y;
      neighbours(u, &x, &y);
      const int next = x != prev ? x : y;
      prev = u, u = next;
    } while (u != base[0] && ++steps < n);
    return steps + 1;
  };
  if (labels > 0) {
    Runs rb = runs_of(base, label), ro = runs_of(other, label);
    const std::vector<char> independent =
        rb.runs.empty() ? std::vector<char>(labels, 0) : same_entry_pairs(rb, ro, labels);
    // first the components where both parents run between the same pairs of entries: each can be
    // taken whatever else is (GPX). Then the others, best first, each where the child stays one
    // cycle with it
    std::vector<int> rest;
    for (int l = 0; l < labels; ++l) {
      if (gain[l] <= 1e-7) continue;
      if (independent[l]) taken[l] = 1;
      else rest.push_back(l);
    }
    std::sort(rest.begin(), rest.end(), [&](int x, int y) { return gain[x] > gain[y]; });
    for (int l : rest) {
      taken[l] = 1;
      if (walk(nullptr) != n) taken[l] = 0;
      else if (stats) ++stats->joined;
    }
    if (stats) {
      for (int l = 0; l < labels; ++l) {
        stats->independent += independent[l];
        stats->from_other += taken[l];
      }
    }
  }
  std::vector<int> child;
  child.reserve(n);
  walk(&child);
  return child;
}

}  // namespace

std::vector<int> partition_crossover(const Problem& problem, const std::vector<int>& a, const std::vector<int>& b,
                                     CrossoverStats* stats) {
  const bool a_shorter = problem.tour_cost(a) <= problem.tour_cost(b);
  const std::vector<int>& base = a_shorter ? a : b;
  const std::vector<int>& other = a_shorter ? b : a;
  const int n = static_cast<int>(base.size());
  if (stats) *stats = {};
  if (n < 4) return base;  // one tour only

  // GPX2's ghosts: a node that shares no edge becomes two, v then v', joined by a shared edge of
  // no cost in both parents (as each walks its tour, the edge it enters by stays at v, the one
  // it leaves by moves to v'). That splits the components at such nodes, and v, v' stay
  // neighbours in any child, so removing v' gives a tour again
  std::vector<int> pos_base(n), pos_other(n);
  for (int i = 0; i < n; ++i) pos_base[base[i]] = i, pos_other[other[i]] = i;
  std::vector<int> ghost(n, -1), original(n);
  std::iota(original.begin(), original.end(), 0);
  for (int v = 0; v < n; ++v) {
    const int p = pos_other[v];
    const bool shares_an_edge = adjacent(base, pos_base, v, other[(p + 1) % n]) ||
                                adjacent(base, pos_base, v, other[(p + n - 1) % n]);
    if (!shares_an_edge) ghost[v] = static_cast<int>(original.size()), original.push_back(v);
  }
  auto extended = [&](const std::vector<int>& tour) {
    std::vector<int> t;
    t.reserve(original.size());
    for (int v : tour) {
      t.push_back(v);
      if (ghost[v] >= 0) t.push_back(ghost[v]);
    }
    return t;
  };
  auto cost = [&](int x, int y) {
    const int u = original[x], w = original[y];
    return u == w ? 0.0 : problem.cost(u, w);
  };
  std::vector<int> child;
  for (int v : cross(extended(base), extended(other), cost, stats)) {
    if (v < n) child.push_back(v);
  }
  return child;
}

}  // namespace romie::planner
