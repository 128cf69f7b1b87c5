#include "planner/src/tours/neighbours.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace romie::planner {
namespace {

using Entry = std::pair<double, int>;  // (distance, site)

// keeps the k smallest entries seen in a max-heap
struct SmallestK {
  explicit SmallestK(int k) : k(k) {}
  void offer(double d, int j) {
    if (static_cast<int>(heap.size()) < k) {
      heap.emplace(d, j);
    } else if (k > 0 && Entry(d, j) < heap.top()) {
      heap.pop();
      heap.emplace(d, j);
    }
  }
  std::vector<int> sorted() {
    std::vector<Entry> v;
    while (!heap.empty()) v.push_back(heap.top()), heap.pop();
    std::sort(v.begin(), v.end());
    std::vector<int> out;
    for (const auto& e : v) out.push_back(e.second);
    return out;
  }
  int k;
  std::priority_queue<Entry> heap;
};

}  // namespace

std::vector<std::vector<int>> nearest_neighbours(const Problem& problem, int k) {
  const int n = problem.sites();
  k = std::min(k, n - 1);
  std::vector<std::vector<int>> out(n);
  for (int i = 0; i < n; ++i) {
    SmallestK best(k);
    for (int j = 0; j < n; ++j)
      if (j != i) best.offer(problem.distance(i, j), j);
    out[i] = best.sorted();
  }
  return out;
}

std::vector<std::vector<int>> quadrant_neighbours(const Problem& problem, int k, int per_quadrant) {
  const int n = problem.sites();
  std::vector<std::vector<int>> out(n);
  for (int i = 0; i < n; ++i) {
    SmallestK near(std::min(k, n - 1));
    std::vector<SmallestK> quad(4, SmallestK(per_quadrant));
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const double d = problem.distance(i, j);
      near.offer(d, j);
      const double dx = problem.x(j) - problem.x(i), dy = problem.y(j) - problem.y(i);
      if (dx == 0 || dy == 0) continue;
      quad[(dx > 0 ? 0 : 1) + (dy > 0 ? 0 : 2)].offer(d, j);
    }
    std::vector<int> list = near.sorted();
    for (auto& q : quad)
      for (int j : q.sorted())
        if (std::find(list.begin(), list.end(), j) == list.end()) list.push_back(j);
    out[i] = std::move(list);
  }
  return out;
}

double collinear_share(const Problem& problem, const std::vector<std::vector<int>>& nearest) {
  const int n = problem.sites();
  if (n < 5) return 0;
  const double tolerance = 10.0 * M_PI / 180.0;
  int collinear = 0;
  for (int i = 0; i < n; ++i) {
    auto direction = [&](int j) { return std::atan2(problem.y(j) - problem.y(i), problem.x(j) - problem.x(i)); };
    const double first = direction(nearest[i][0]);
    bool along = true;
    // directions count modulo a half turn: the stations on either side lie on the same line
    for (int r = 1; r < 4; ++r) along = along && std::abs(std::remainder(direction(nearest[i][r]) - first, M_PI)) <= tolerance;
    collinear += along;
  }
  return static_cast<double>(collinear) / n;
}

std::vector<int> minimum_spanning_tree(const Problem& problem) {
  return dense_prim(problem.sites(), [&](int i, int j) { return problem.distance(i, j); });
}

}  // namespace romie::planner
