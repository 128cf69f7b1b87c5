// Helpers for tests that compare tours.
#pragma once

#include <algorithm>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "planner/problem.h"
#include "planner/src/lin_kernighan/lin_kernighan.h"
#include "planner/src/tours/array_tour.h"

namespace romie::planner::testing {

// a closed tour's edges, each as (lower node, higher node)
inline std::set<std::pair<int, int>> edge_set(const std::vector<int>& tour) {
  std::set<std::pair<int, int>> e;
  for (size_t i = 0; i < tour.size(); ++i) {
    const int a = tour[i], b = tour[(i + 1) % tour.size()];
    e.insert({std::min(a, b), std::max(a, b)});
  }
  return e;
}

// the polygon around testing::circle(60), its optimal tour: the site at the k-th angle is
// 43k mod 60, as 7 * 43 = 1 mod 60
inline std::vector<int> circle60_polygon() {
  std::vector<int> t(60);
  for (int k = 0; k < 60; ++k) t[k] = 43 * k % 60;
  return t;
}

// LK's local optimum from a random order of the sites (the start kept first)
inline std::vector<int> local_optimum_from_random_start(const Problem& p, LinKernighan& lk, std::mt19937& rng) {
  std::vector<int> order(p.sites());
  for (int i = 0; i < p.sites(); ++i) order[i] = i;
  std::shuffle(order.begin() + 1, order.end(), rng);
  ArrayTour t(p.tour_from_order(order));
  lk.activate_all(t);
  lk.optimize(t);
  return t.nodes();
}

}  // namespace romie::planner::testing
