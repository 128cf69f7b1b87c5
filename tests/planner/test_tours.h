// Helpers for tests that compare tours.
#pragma once

#include <algorithm>
#include <set>
#include <utility>
#include <vector>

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

}  // namespace romie::planner::testing
