#include "planner/src/bounds/held_karp_bound.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include <lemon/bin_heap.h>
#include <lemon/maps.h>

#include "planner/src/deadline.h"
#include "planner/src/tours/neighbours.h"

namespace romie::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void add_edge(CandidateGraph& g, int i, int j, double c) {
  auto& a = g.adjacency[i];
  for (const auto& e : a)
    if (e.first == j) return;
  a.emplace_back(j, c);
  g.adjacency[j].emplace_back(i, c);
}

// picks the special node: the leaf whose cheapest non-tree edge is dearest (a larger bound)
template <class ForEachEdge>
void close_one_tree(OneTree& t, int n, ForEachEdge for_each_edge) {
  t.degree.assign(n, 0);
  for (int v = 0; v < n; ++v)
    if (t.parent[v] >= 0) ++t.degree[v], ++t.degree[t.parent[v]];
  double best_second = -kInf;
  for (int v = 0; v < n; ++v) {
    if (t.degree[v] != 1) continue;
    const int tree_nb = t.parent[v] >= 0 ? t.parent[v] : -2;
    double second = kInf;
    int partner = -1;
    for_each_edge(v, [&](int j, double c) {
      if (j == tree_nb || t.parent[j] == v) return;
      if (c < second) second = c, partner = j;
    });
    if (partner >= 0 && second > best_second) best_second = second, t.special = v, t.special_partner = partner;
  }
  if (t.special >= 0) {
    t.weight += best_second;
    ++t.degree[t.special], ++t.degree[t.special_partner];
  }
}

// Prim's algorithm on the candidate graph in compressed rows with LEMON's indexed binary heap;
// the ascent builds a 1-tree every iteration, so the rows and buffers are kept between builds
// (a std::priority_queue over the nested adjacency lists was 77 % of the open ity_200 setup).
// Each node's key is also kept in a plain array, so a relaxation reads one entry instead of the
// heap's index and then its slot (the same trees; u10k's setup 6.2 -> 5.6 s)
class OneTreeBuilder {
 public:
  explicit OneTreeBuilder(const CandidateGraph& graph)
      : n_(static_cast<int>(graph.adjacency.size())), first_(n_ + 1, 0), key_(n_), cross_(n_, Heap::PRE_HEAP),
        heap_(cross_) {
    for (int i = 0; i < n_; ++i) first_[i + 1] = first_[i] + static_cast<int>(graph.adjacency[i].size());
    target_.reserve(first_[n_]);
    cost_.reserve(first_[n_]);
    for (const auto& row : graph.adjacency)
      for (const auto& [j, c] : row) target_.push_back(j), cost_.push_back(c);
  }

  const OneTree& build(const std::vector<double>& pi) {
    OneTree& t = tree_;
    t.parent.assign(n_, -1);
    t.order.clear();
    t.weight = 0;
    t.special = t.special_partner = -1;
    for (int v = 0; v < n_; ++v) cross_[v] = Heap::PRE_HEAP;
    // key_[v]: v's priority while in the heap, +inf before it, -inf after (no w beats that)
    std::fill(key_.begin(), key_.end(), kInf);
    heap_.clear();
    heap_.push(0, 0.0);
    key_[0] = 0.0;
    while (!heap_.empty()) {
      const int u = heap_.top();
      const double k = heap_.prio();
      heap_.pop();
      key_[u] = -kInf;
      t.order.push_back(u);
      t.weight += k;
      const double pu = pi[u];
      for (int e = first_[u]; e < first_[u + 1]; ++e) {
        const int v = target_[e];
        const double w = cost_[e] + pu + pi[v];
        if (!(w < key_[v])) continue;
        if (key_[v] == kInf) heap_.push(v, w);
        else heap_.decrease(v, w);
        key_[v] = w, t.parent[v] = u;
      }
    }
    close_one_tree(t, n_, [&](int v, auto&& visit) {
      for (int e = first_[v]; e < first_[v + 1]; ++e) visit(target_[e], cost_[e] + pi[v] + pi[target_[e]]);
    });
    return t;
  }

 private:
  using Heap = lemon::BinHeap<double, lemon::RangeMap<int>>;
  int n_;
  std::vector<int> first_, target_;
  std::vector<double> cost_;
  std::vector<double> key_;
  lemon::RangeMap<int> cross_;
  Heap heap_;
  OneTree tree_;
};

}  // namespace

CandidateGraph build_candidate_graph(const Problem& problem, int nearest) {
  const int n = problem.sites();
  CandidateGraph g;
  g.adjacency.resize(problem.size());
  const auto near = quadrant_neighbours(problem, nearest, 2);
  for (int i = 0; i < n; ++i)
    for (int j : near[i]) add_edge(g, i, j, problem.cost(i, j));
  const auto mst = minimum_spanning_tree(problem);
  for (int i = 0; i < n; ++i)
    if (mst[i] >= 0) add_edge(g, i, mst[i], problem.cost(i, mst[i]));
  if (problem.has_dummy())
    for (int i = 0; i < n; ++i) add_edge(g, i, n, problem.cost(i, n));
  if (problem.fixed_a() >= 0)
    add_edge(g, problem.fixed_a(), problem.fixed_b(), problem.cost(problem.fixed_a(), problem.fixed_b()));
  return g;
}

OneTree one_tree(const CandidateGraph& graph, const std::vector<double>& pi) {
  OneTreeBuilder builder(graph);
  return builder.build(pi);
}

OneTree one_tree(const Problem& problem, const std::vector<double>& pi) {
  const int n = problem.size();
  OneTree t;
  t.order.reserve(n);
  t.parent = dense_prim(n, [&](int u, int v) { return problem.cost(u, v) + pi[u] + pi[v]; }, &t.order, &t.weight);
  close_one_tree(t, n, [&](int v, auto&& visit) {
    for (int j = 0; j < n; ++j)
      if (j != v) visit(j, problem.cost(v, j) + pi[v] + pi[j]);
  });
  return t;
}

AscentResult held_karp_ascent(const Problem& problem, const CandidateGraph& graph,
                              const AscentOptions& options) {
  const int n = problem.size();
  AscentResult r;
  std::vector<double> pi(n, 0.0);
  auto value = [&](const OneTree& t) {
    double s = t.weight;
    for (double p : pi) s -= 2 * p;
    return s;
  };
  auto is_tour = [&](const OneTree& t) {
    for (int d : t.degree)
      if (d != 2) return false;
    return true;
  };
  OneTreeBuilder builder(graph);
  const OneTree& t = builder.build(pi);  // the builder's tree: every build() below updates it
  double best = value(t);
  std::vector<double> best_pi = pi;
  bool tour = is_tour(t);

  // step size relative to the mean distance from a site to its nearest candidate-graph site
  double near_sum = 0;
  for (int i = 0; i < problem.sites(); ++i) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& e : graph.adjacency[i])
      if (e.first < problem.sites()) nearest = std::min(nearest, problem.distance(i, e.first));
    if (std::isfinite(nearest)) near_sum += nearest;
  }
  const double t0 = 0.01 * std::max(near_sum / problem.sites(), 1e-9);
  double step = t0;
  const int max_period = options.max_initial_period;
  int period = std::clamp(n / 2, std::min(100, max_period), max_period);
  bool initial = true;
  std::vector<int> v(n), last_v(n);
  for (int i = 0; i < n; ++i) v[i] = last_v[i] = t.degree[i] - 2;

  int it = 0;
  const Deadline deadline(options.time_limit_s);
  while (!tour && step > t0 / 1024 && period > 0 && it < options.max_iterations && !r.hit_time_limit) {
    for (int p = 1; p <= period && it < options.max_iterations; ++p) {
      if ((r.hit_time_limit = deadline.passed())) break;
      for (int i = 0; i < n; ++i) pi[i] += step * (7 * v[i] + 3 * last_v[i]) / 10.0;
      last_v = v;
      builder.build(pi);
      ++it;
      for (int i = 0; i < n; ++i) v[i] = t.degree[i] - 2;
      const double w = value(t);
      if (is_tour(t)) {
        tour = true;
        best = w, best_pi = pi;
        break;
      }
      if (w > best + 1e-12 * std::abs(best)) {
        best = w, best_pi = pi;
        if (initial) step *= 2;
        if (p == period) period *= 2;
      } else if (initial && p > period / 2) {
        initial = false;
        p = 0;
        step = 3 * step / 4;
      }
    }
    period /= 2;
    step /= 2;
  }
  r.iterations = it;
  r.pi = best_pi;
  pi = best_pi;
  r.tree = one_tree(problem, pi);
  r.bound = value(r.tree);
  r.tree_is_tour = is_tour(r.tree);
  return r;
}

double route_lower_bound(const Problem& problem, const AscentResult& ascent) {
  return ascent.bound + (problem.fixed_a() >= 0 ? problem.big() : 0.0);
}

std::vector<std::vector<int>> alpha_nearest(const Problem& problem, const CandidateGraph& graph,
                                            const AscentResult& ascent, int k) {
  const int n = problem.size();
  const auto& pi = ascent.pi;
  const auto& parent = ascent.tree.parent;
  auto cpi = [&](int i, int j) { return problem.cost(i, j) + pi[i] + pi[j]; };
  // binary lifting over the tree: up[l][v] is the 2^l-th ancestor, top[l][v] the dearest edge on the way
  int levels = 1;
  while ((1 << levels) < n) ++levels;
  std::vector<int> depth(n, 0);
  std::vector<std::vector<int>> up(levels, std::vector<int>(n));
  std::vector<std::vector<double>> top(levels, std::vector<double>(n, -kInf));
  for (int v : ascent.tree.order) {
    const int p = parent[v];
    up[0][v] = p >= 0 ? p : v;
    top[0][v] = p >= 0 ? cpi(v, p) : -kInf;
    depth[v] = p >= 0 ? depth[p] + 1 : 0;
  }
  for (int l = 1; l < levels; ++l)
    for (int v = 0; v < n; ++v) {
      up[l][v] = up[l - 1][up[l - 1][v]];
      top[l][v] = std::max(top[l - 1][v], top[l - 1][up[l - 1][v]]);
    }
  auto path_max = [&](int a, int b) {
    double m = -kInf;
    if (depth[a] < depth[b]) std::swap(a, b);
    for (int l = levels - 1; l >= 0; --l)
      if (depth[a] - (1 << l) >= depth[b]) m = std::max(m, top[l][a]), a = up[l][a];
    if (a == b) return m;
    for (int l = levels - 1; l >= 0; --l)
      if (up[l][a] != up[l][b]) m = std::max({m, top[l][a], top[l][b]}), a = up[l][a], b = up[l][b];
    return std::max({m, top[0][a], top[0][b]});
  };
  std::vector<std::vector<int>> out(n);
  for (int i = 0; i < n; ++i) {
    std::vector<std::pair<std::pair<double, double>, int>> scored;
    for (const auto& [j, c] : graph.adjacency[i]) {
      double alpha;
      if (parent[i] == j || parent[j] == i) {
        alpha = 0;
      } else {
        alpha = std::max(0.0, cpi(i, j) - path_max(i, j));
      }
      scored.push_back({{alpha, c}, j});
    }
    std::sort(scored.begin(), scored.end());
    for (int m = 0; m < static_cast<int>(scored.size()) && m < k; ++m) out[i].push_back(scored[m].second);
  }
  return out;
}

}  // namespace romie::planner
