// Geometric neighbour lists of the real sites (the dummy node has no position).
#pragma once

#include <limits>
#include <vector>

#include "planner/problem.h"

namespace romie::planner {

// the k nearest other sites of every site, nearest first (ties by index)
std::vector<std::vector<int>> nearest_neighbours(const Problem& problem, int k);

// the k nearest plus, in each of the four quadrants around a site, its `per_quadrant` nearest;
// quadrant neighbours keep clustered fields connected across their gaps. The quadrants leave out
// their axes: on a grid whose lines run along an axis, a quadrant holding its axis would find
// only stations of the site's own line, and the diagonals to the next line in one direction only
std::vector<std::vector<int>> quadrant_neighbours(const Problem& problem, int k, int per_quadrant);

// the share of sites whose 4 nearest sites lie within 10 degrees of one line through the site
// (`nearest`: at least the 4 nearest of every site, nearest first): 0.5-1 on fields sampled
// along lines with stations closer together than the lines, at most 0.15 on the scattered,
// clustered, ring and corridor fields measured (docs/planner/bench/NOTES.md)
double collinear_share(const Problem& problem, const std::vector<std::vector<int>>& nearest);

// Prim's algorithm on the complete graph of n nodes rooted at 0, O(n^2) without a heap (the right
// form for a complete graph); returns parent[i] (-1 at the root), and the join order and total
// weight when asked
template <class Cost>
std::vector<int> dense_prim(int n, Cost&& cost, std::vector<int>* order = nullptr, double* weight = nullptr) {
  std::vector<int> parent(n, -1);
  std::vector<double> key(n, std::numeric_limits<double>::infinity());
  std::vector<char> in_tree(n, 0);
  key[0] = 0;
  for (int step = 0; step < n; ++step) {
    int u = -1;
    for (int v = 0; v < n; ++v)
      if (!in_tree[v] && (u < 0 || key[v] < key[u])) u = v;
    in_tree[u] = 1;
    if (order) order->push_back(u);
    if (weight && step > 0) *weight += key[u];
    for (int v = 0; v < n; ++v) {
      if (in_tree[v]) continue;
      const double c = cost(u, v);
      if (c < key[v]) key[v] = c, parent[v] = u;
    }
  }
  return parent;
}

// the edges of a minimum spanning tree of the complete graph on the real sites, as parent[i]
// (-1 for the root 0)
std::vector<int> minimum_spanning_tree(const Problem& problem);

}  // namespace romie::planner
