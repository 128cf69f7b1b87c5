#include "planner/src/lin_kernighan/edge_assembly.h"

#include <algorithm>
#include <array>
#include <limits>
#include <random>

#include "planner/src/construction/construction.h"

namespace romie::planner {

namespace {

using Links = std::vector<std::array<int, 2>>;  // each node's two tour neighbours, -1 where none

Links links_of(const std::vector<int>& tour) {
  const int n = static_cast<int>(tour.size());
  Links l(n);
  for (int i = 0; i < n; ++i) l[tour[i]] = {tour[(i + n - 1) % n], tour[(i + 1) % n]};
  return l;
}

int slot_of(const Links& l, int v, int w) { return l[v][0] == w ? 0 : l[v][1] == w ? 1 : -1; }

bool linked(const Links& l, int v, int w) { return slot_of(l, v, w) >= 0; }

void unlink(Links& l, int v, int w) {
  l[v][slot_of(l, v, w)] = -1;
  l[w][slot_of(l, w, v)] = -1;
}

// replaces v's neighbour `old` by `now`
void relink(Links& l, int v, int old, int now) { l[v][slot_of(l, v, old)] = now; }

}  // namespace

std::vector<std::vector<int>> ab_cycles(const std::vector<int>& a, const std::vector<int>& b, std::uint64_t seed) {
  const int n = static_cast<int>(a.size());
  std::vector<std::vector<int>> cycles;
  if (n < 3 || b.size() != a.size()) return cycles;
  Links ea = links_of(a), eb = links_of(b);
  // the shared edges belong to no cycle
  for (int v = 0; v < n; ++v)
    for (int s = 0; s < 2; ++s) {
      const int w = ea[v][s];
      if (w < 0) continue;
      const int t = slot_of(eb, v, w);
      if (t >= 0) ea[v][s] = -1, eb[v][t] = -1;
    }
  std::mt19937_64 rng(seed);
  // follows one unused edge of `l` at v (a random one of two) and marks it used
  auto take = [&](Links& l, int v) {
    int s = l[v][0] >= 0 ? 0 : 1;
    if (l[v][0] >= 0 && l[v][1] >= 0 && (rng() & 1)) s = 1;
    const int w = l[v][s];
    if (w >= 0) unlink(l, v, w);
    return w;
  };
  // the walk alternates a-edges (from even positions) and b-edges; at[v][p] is v's position of
  // parity p on it. Arriving at a node already on it at the same parity closes an AB-cycle. Each
  // node keeps as many unused a-edges as b-edges except the walk's ends, so it never gets stuck
  std::vector<std::array<int, 2>> at(n, {-1, -1});
  std::vector<int> walk;
  for (int k = 0; k < n; ++k) {
    const int s0 = a[k];
    while (ea[s0][0] >= 0 || ea[s0][1] >= 0) {
      walk.assign(1, s0);
      at[s0][0] = 0;
      while (walk.size() > 1 || ea[s0][0] >= 0 || ea[s0][1] >= 0) {
        const int m = static_cast<int>(walk.size()) - 1;  // the next edge's position
        const int next = take(m % 2 == 0 ? ea : eb, walk.back());
        if (next < 0) break;  // cannot happen while every node is balanced
        walk.push_back(next);
        const int p = (m + 1) % 2;
        const int i = at[next][p];
        if (i < 0) {
          at[next][p] = m + 1;
          continue;
        }
        std::vector<int> cycle(walk.begin() + i, walk.end() - 1);
        if (i % 2 == 1) std::rotate(cycle.begin(), cycle.begin() + 1, cycle.end());  // a-edge first
        cycles.push_back(std::move(cycle));
        for (int j = i + 1; j <= m; ++j)
          if (at[walk[j]][j % 2] == j) at[walk[j]][j % 2] = -1;
        walk.resize(i + 1);
      }
      for (int j = 0; j < static_cast<int>(walk.size()); ++j)
        if (at[walk[j]][j % 2] == j) at[walk[j]][j % 2] = -1;
      walk.clear();
    }
  }
  return cycles;
}

bool assemble(const Problem& problem, const std::vector<std::vector<int>>& candidates, const std::vector<int>& a,
              const std::vector<int>& cycle, std::vector<int>* child, std::vector<int>* touched) {
  const int n = static_cast<int>(a.size());
  const int len = static_cast<int>(cycle.size());
  if (len < 4 || len % 2 != 0) return false;
  Links l = links_of(a);
  for (int j = 0; j < len; j += 2) {
    if (!linked(l, cycle[j], cycle[j + 1]) || problem.is_fixed(cycle[j], cycle[j + 1])) return false;
    if (linked(l, cycle[j + 1], cycle[(j + 2) % len])) return false;
  }
  for (int j = 0; j < len; j += 2) unlink(l, cycle[j], cycle[j + 1]);
  for (int j = 1; j < len; j += 2) {
    const int u = cycle[j], w = cycle[(j + 1) % len];
    if (slot_of(l, u, -1) < 0 || slot_of(l, w, -1) < 0) return false;  // a b-edge listed twice
    relink(l, u, -1, w), relink(l, w, -1, u);
  }
  touched->assign(cycle.begin(), cycle.end());

  // the subtours, by walking the links
  std::vector<int> label(n, -1);
  std::vector<std::vector<int>> members;
  for (int v0 = 0; v0 < n; ++v0) {
    if (label[v0] >= 0) continue;
    const int id = static_cast<int>(members.size());
    members.push_back(walk_links(l, v0));
    for (int v : members[id]) label[v] = id;
  }
  std::vector<int> alive(members.size());
  for (size_t i = 0; i < alive.size(); ++i) alive[i] = static_cast<int>(i);
  while (alive.size() > 1) {
    // the smallest subtour joins another at the cheapest exchange of one edge of each
    const auto smallest = std::min_element(alive.begin(), alive.end(), [&](int x, int y) {
      return members[x].size() < members[y].size();
    });
    const int id = *smallest;
    double best = std::numeric_limits<double>::infinity();
    int u1 = -1, u2 = -1, w1 = -1, w2 = -1;
    auto consider = [&](int x1, int x2, double cx, int y1) {
      for (int y2 : l[y1]) {
        if (problem.is_fixed(y1, y2)) continue;
        const double delta = problem.cost(x1, y1) + problem.cost(x2, y2) - cx - problem.cost(y1, y2);
        if (delta < best) best = delta, u1 = x1, u2 = x2, w1 = y1, w2 = y2;
      }
    };
    for (int pass = 0; pass < 2 && u1 < 0; ++pass)  // candidates first, every node if they fail
      for (int x1 : members[id])
        for (int x2 : l[x1]) {
          if (problem.is_fixed(x1, x2)) continue;
          const double cx = problem.cost(x1, x2);
          if (pass == 0) {
            for (int y1 : candidates[x1])
              if (label[y1] != id) consider(x1, x2, cx, y1);
          } else {
            for (int y1 = 0; y1 < n; ++y1)
              if (label[y1] != id) consider(x1, x2, cx, y1);
          }
        }
    if (u1 < 0) return false;  // only tied edges to break: cannot happen on one problem's tours
    relink(l, u1, u2, w1), relink(l, u2, u1, w2), relink(l, w1, w2, u1), relink(l, w2, w1, u2);
    touched->insert(touched->end(), {u1, u2, w1, w2});
    const int into = label[w1];
    for (int v : members[id]) label[v] = into;
    members[into].insert(members[into].end(), members[id].begin(), members[id].end());
    members[id].clear();
    alive.erase(smallest);
  }

  *child = walk_links(l, a[0]);
  return true;
}

}  // namespace romie::planner
