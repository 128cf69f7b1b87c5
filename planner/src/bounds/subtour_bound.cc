#include "planner/src/bounds/subtour_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <unordered_set>

#include <lemon/list_graph.h>
#include <lemon/glpk.h>
#include <lemon/nagamochi_ibaraki.h>

#include "planner/src/deadline.h"

namespace romie::planner {
namespace {

constexpr double kTol = 1e-6;
constexpr double kScale = 1e7;
// a cut that has not bound in this many programmes in a row leaves the programme (1500 sites on
// three rings, open, the bound from the greedy tour: 39 s before; dropped right after each solve,
// 3.4 s at 3, 3.7 s at 1, 4.9 s at 5, the same bound at each; dropped as now, just before the
// programme changes, 3.2 s at 3)
constexpr int kIdleRounds = 3;

// union-find over nodes, for the components the separations start from
class DisjointSets {
 public:
  explicit DisjointSets(int n) : root_(n) { std::iota(root_.begin(), root_.end(), 0); }
  int find(int u) {
    while (root_[u] != u) u = root_[u] = root_[root_[u]];
    return u;
  }
  void join(int u, int v) { root_[find(u)] = find(v); }
  // the node sets, indexed by their roots (empty where a node is not a root)
  std::vector<std::vector<int>> groups() {
    std::vector<std::vector<int>> parts(root_.size());
    for (int v = 0; v < static_cast<int>(root_.size()); ++v) parts[find(v)].push_back(v);
    return parts;
  }

 private:
  std::vector<int> root_;
};

// the programme: x_e in [0, 1] per edge, x(delta(i)) = 2 per node, x(delta(S)) >= 2 per cut,
// and the blossom rows below
class SubtourLp {
 public:
  explicit SubtourLp(const Problem& problem)
      : p_(problem), n_(problem.size()), node_cuts_(n_), node_blossoms_(n_), node_teeth_(n_) {
    lp_.messageLevel(lemon::GlpkLp::MESSAGE_NOTHING);
    lp_.min();
    for (int i = 0; i < n_; ++i) degree_.push_back(lp_.addRow(2, lemon::GlpkLp::Expr(), 2));
  }

  int columns() const { return static_cast<int>(edges_.size()); }
  int cuts() const { return live_cuts_; }
  int dropped() const { return static_cast<int>(cut_rows_.size()) - live_cuts_; }
  int blossoms() const { return static_cast<int>(blossom_rows_.size()); }

  // the tied edge costs 0 here and is held at 1: the bound is on the route, which omits it
  double cost(int u, int v) const { return p_.is_fixed(u, v) ? 0.0 : p_.cost(u, v); }

  void add_edge(int u, int v) {
    if (u == v || !have_.insert(key(u, v)).second) return;
    lemon::GlpkLp::DualExpr column;
    column += degree_[u];
    column += degree_[v];
    for (int k : crossed(u, v)) column += cut_rows_[k];
    for (int b : both_in_handle(u, v)) column += blossom_rows_[b];
    const lemon::GlpkLp::Col c = lp_.addCol(column, cost(u, v));
    lp_.colLowerBound(c, p_.is_fixed(u, v) ? 1.0 : 0.0);
    lp_.colUpperBound(c, 1.0);
    edges_.push_back({u, v});
    cols_.push_back(c);
  }

  // x(delta(S)) >= 2 for the cut between `side` and the rest
  void add_cut(std::vector<int> side) {
    if (2 * static_cast<int>(side.size()) > n_) side = complement(side);
    std::sort(side.begin(), side.end());
    if (!cut_sides_.insert(side).second) return;
    std::vector<char> in(n_, 0);
    for (int v : side) in[v] = 1;
    lemon::GlpkLp::Expr row;
    for (size_t e = 0; e < edges_.size(); ++e)
      if (in[edges_[e].first] != in[edges_[e].second]) row += cols_[e];
    const int k = static_cast<int>(cut_rows_.size());
    cut_rows_.push_back(lp_.addRow(2, row, lemon::GlpkLp::INF));
    for (int v : side) node_cuts_[v].push_back(k);  // stays sorted: k grows
    cut_side_.push_back(std::move(side));
    cut_idle_.push_back(0);
    ++live_cuts_;
  }

  // drops the cuts that have not bound for `idle_rounds` programmes in a row (their slack basic):
  // the optimum and the basis stay as they are, and the rows that no longer bind are most of the
  // programme's nonzeros once it holds a few thousand cuts, each crossed by hundreds of edges
  // (1500 sites on three rings: 1.2 of 1.7 million). A dropped cut that is violated again is
  // found and added again
  void drop_idle_cuts(int idle_rounds) {
    bool dropped = false;
    for (size_t k = 0; k < cut_rows_.size(); ++k) {
      if (cut_side_[k].empty()) continue;
      if (lp_.rowStatus(cut_rows_[k]) != lemon::GlpkLp::BASIC) {
        cut_idle_[k] = 0;
        continue;
      }
      if (++cut_idle_[k] < idle_rounds) continue;
      lp_.erase(cut_rows_[k]);
      cut_sides_.erase(cut_side_[k]);
      cut_side_[k].clear();
      --live_cuts_;
      dropped = true;
    }
    if (!dropped) return;
    for (auto& cuts : node_cuts_)
      cuts.erase(std::remove_if(cuts.begin(), cuts.end(), [&](int k) { return cut_side_[k].empty(); }), cuts.end());
  }

  double value() const { return lp_.primal(); }

  // the last solution's value of every edge, in the order of edges()
  std::vector<double> values() const {
    std::vector<double> x(edges_.size());
    for (size_t e = 0; e < edges_.size(); ++e) x[e] = lp_.primal(cols_[e]);
    return x;
  }

  // the edges of positive value in the last solution
  std::vector<std::pair<int, int>> support() const {
    const std::vector<double> x = values();
    std::vector<std::pair<int, int>> out;
    for (size_t e = 0; e < edges_.size(); ++e)
      if (x[e] > kTol) out.push_back(edges_[e]);
    return out;
  }

  // after new cuts the last basis stays dual feasible (dual simplex), after new edges primal
  // feasible (primal simplex)
  bool solve(bool after_cuts) {
    const auto status = after_cuts ? lp_.solveDual() : lp_.solvePrimal();
    return status == lemon::GlpkLp::SOLVED && lp_.primalType() == lemon::GlpkLp::OPTIMAL;
  }

  // subtours of a disconnected support graph; else the runs of `tour` whose cut is below 2 (the
  // LP's support mostly follows a good tour, so these find nearly every violated cut cheaply)
  std::vector<std::vector<int>> violated_runs(const std::vector<int>& tour, const std::vector<double>& values) const {
    std::vector<std::vector<std::pair<int, double>>> support(n_);
    for (size_t e = 0; e < edges_.size(); ++e) {
      const double v = values[e];
      if (v <= kTol) continue;
      support[edges_[e].first].emplace_back(edges_[e].second, v);
      support[edges_[e].second].emplace_back(edges_[e].first, v);
    }
    DisjointSets sets(n_);
    for (int u = 0; u < n_; ++u)
      for (const auto& [v, x] : support[u]) sets.join(u, v);
    std::vector<std::vector<int>> out;
    for (auto& part : sets.groups())
      if (!part.empty()) out.push_back(std::move(part));
    if (out.size() > 1) {
      if (out.size() == 2) out.pop_back();  // both sides name the same cut
      return out;
    }
    out.clear();

    // runs tour[i .. i+len-1]: x(delta(S)) = 2|S| - 2 x(E(S)), grown one node at a time; each
    // start keeps its most violated length
    std::vector<int> pos(n_);
    for (int k = 0; k < n_; ++k) pos[tour[k]] = k;
    for (int i = 0; i < n_; ++i) {
      double inside = 0, best = 2 - kTol;
      int best_len = 0;
      for (int len = 1; 2 * len <= n_; ++len) {
        const int w = tour[(i + len - 1) % n_];
        for (const auto& [z, x] : support[w]) {
          const int offset = (pos[z] - i + n_) % n_;
          if (offset < len - 1) inside += x;
        }
        const double cut = 2.0 * len - 2.0 * inside;
        if (len >= 2 && cut < best) best = cut, best_len = len;
      }
      if (best_len == 0) continue;
      std::vector<int> side;
      for (int k = 0; k < best_len; ++k) side.push_back(tour[(i + k) % n_]);
      out.push_back(std::move(side));
    }
    return out;
  }

  // the global minimum cut of the support graph (Nagamochi-Ibaraki) if it is below 2: whether
  // any subtour constraint is violated at all
  std::vector<std::vector<int>> violated_min_cut(const std::vector<double>& values) const {
    std::vector<std::vector<int>> out;
    // integral capacities (x scaled by 1e7): LEMON's Nagamochi-Ibaraki compares sums exactly
    // and does not terminate on some fractional inputs
    lemon::ListGraph g;
    std::vector<lemon::ListGraph::Node> node(n_);
    for (auto& v : node) v = g.addNode();
    lemon::ListGraph::EdgeMap<long long> capacity(g);
    for (size_t e = 0; e < edges_.size(); ++e)
      if (values[e] > kTol)
        capacity[g.addEdge(node[edges_[e].first], node[edges_[e].second])] = std::llround(values[e] * kScale);
    lemon::NagamochiIbaraki<lemon::ListGraph, lemon::ListGraph::EdgeMap<long long>> cut(g, capacity);
    cut.run();
    if (cut.minCutValue() >= (2 - kTol) * kScale) return out;
    lemon::ListGraph::NodeMap<bool> in(g);
    cut.minCutMap(in);
    std::vector<int> side;
    for (int v = 0; v < n_; ++v)
      if (in[node[v]]) side.push_back(v);
    out.push_back(std::move(side));
    return out;
  }

  // a blossom (2-matching inequality): handle H and an odd set T of disjoint edges with one end in
  // H, x(E(H)) + x(T) <= |H| + (|T| - 1) / 2
  struct Blossom {
    std::vector<int> handle;
    std::vector<std::pair<int, int>> teeth;
  };

  void add_blossom(Blossom b) {
    std::sort(b.handle.begin(), b.handle.end());
    std::sort(b.teeth.begin(), b.teeth.end());
    std::vector<int> signature = b.handle;
    signature.push_back(-1);
    for (const auto& [u, v] : b.teeth) signature.push_back(u), signature.push_back(v);
    if (!blossom_signatures_.insert(signature).second) return;
    std::vector<char> in(n_, 0);
    for (int v : b.handle) in[v] = 1;
    std::unordered_set<long long> teeth;
    for (const auto& [u, v] : b.teeth) teeth.insert(key(u, v));
    lemon::GlpkLp::Expr row;
    for (size_t e = 0; e < edges_.size(); ++e) {
      const auto [u, v] = edges_[e];
      if ((in[u] && in[v]) || teeth.count(key(u, v))) row += cols_[e];
    }
    const int k = static_cast<int>(blossom_rows_.size());
    const double rhs = static_cast<double>(b.handle.size()) + (static_cast<double>(b.teeth.size()) - 1) / 2;
    blossom_rows_.push_back(lp_.addRow(-lemon::GlpkLp::INF, row, rhs));
    blossom_rhs_.push_back(rhs);
    for (int v : b.handle) node_blossoms_[v].push_back(k);
    for (const auto& [u, v] : b.teeth) node_teeth_[u].push_back({k, v}), node_teeth_[v].push_back({k, u});
  }

  // Padberg & Hong's heuristic: each component of the fractional edges is a handle, the edges at
  // 1 leaving it are the teeth; an odd number of them (made disjoint by taking a node two teeth
  // share into the handle) is a violated blossom
  std::vector<Blossom> violated_blossoms(const std::vector<double>& x) const {
    DisjointSets sets(n_);
    std::vector<std::vector<int>> ones(n_);  // edges at 1, by end
    for (size_t e = 0; e < edges_.size(); ++e) {
      const auto [u, v] = edges_[e];
      if (x[e] > kTol && x[e] < 1 - kTol) sets.join(u, v);
      else if (x[e] >= 1 - kTol) ones[u].push_back(static_cast<int>(e)), ones[v].push_back(static_cast<int>(e));
    }
    std::vector<Blossom> out;
    std::vector<char> in(n_, 0);
    for (auto& handle : sets.groups()) {
      if (handle.size() < 3) continue;
      for (int v : handle) in[v] = 1;
      std::vector<int> teeth;
      std::unordered_set<int> outside;
      for (bool grown = true; grown;) {  // until no outside node holds two teeth
        grown = false;
        teeth.clear();
        outside.clear();
        for (size_t h = 0; h < handle.size() && !grown; ++h) {
          const int v = handle[h];
          for (int e : ones[v]) {
            const int w = edges_[e].first == v ? edges_[e].second : edges_[e].first;
            if (in[w]) continue;
            if (!outside.insert(w).second) {
              in[w] = 1, handle.push_back(w), grown = true;
              break;
            }
            teeth.push_back(e);
          }
        }
      }
      // the inequality holds for disjoint teeth only; inside, rounding could let two share a node
      std::unordered_set<int> inside;
      bool disjoint = true;
      for (int e : teeth) {
        const int end = in[edges_[e].first] ? edges_[e].first : edges_[e].second;
        disjoint = disjoint && inside.insert(end).second;
      }
      double lhs = 0;
      for (size_t e = 0; e < edges_.size(); ++e)
        if (in[edges_[e].first] && in[edges_[e].second]) lhs += x[e];
      for (int e : teeth) lhs += x[e];
      const double rhs = static_cast<double>(handle.size()) + (static_cast<double>(teeth.size()) - 1) / 2;
      if (disjoint && teeth.size() >= 3 && teeth.size() % 2 == 1 && lhs > rhs + kTol) {
        Blossom b{handle, {}};
        for (int e : teeth) b.teeth.push_back(edges_[e]);
        out.push_back(std::move(b));
      }
      for (int v : handle) in[v] = 0;
    }
    return out;
  }

  // the dual bound of the current solution over the complete graph, and the edges outside the
  // programme whose reduced cost is negative (most negative first)
  double price(std::vector<std::pair<double, std::pair<int, int>>>* entering) const {
    std::vector<double> u(n_), y(cut_rows_.size()), reach(n_);
    double bound = 0;
    for (int i = 0; i < n_; ++i) u[i] = lp_.dual(degree_[i]), bound += 2 * u[i];
    for (size_t k = 0; k < y.size(); ++k)
      if (!cut_side_[k].empty()) y[k] = std::max(0.0, lp_.dual(cut_rows_[k])), bound += 2 * y[k];
    // blossom rows are <=, so their duals are <= 0 and only raise reduced costs: the pruning
    // below stays valid without them
    std::vector<double> z(blossom_rows_.size());
    for (size_t k = 0; k < z.size(); ++k) {
      z[k] = std::min(0.0, lp_.dual(blossom_rows_[k]));
      bound += z[k] * blossom_rhs_[k];
    }
    // reduced cost c_ij - u_i - u_j - (y of the cuts the edge crosses) is at least
    // c_ij - reach_i - reach_j, which skips almost every pair without touching the cut lists
    for (int i = 0; i < n_; ++i) {
      reach[i] = u[i];
      for (int k : node_cuts_[i]) reach[i] += y[k];
    }
    entering->clear();
    for (int i = 0; i < n_; ++i)
      for (int j = i + 1; j < n_; ++j) {
        const double c = cost(i, j);
        const bool tied = p_.is_fixed(i, j);
        if (!tied && c - reach[i] - reach[j] >= 0) continue;
        double rc = c - u[i] - u[j];
        for (int k : crossed(i, j)) rc -= y[k];
        for (int k : both_in_handle(i, j)) rc -= z[k];
        for (const auto& [k, partner] : node_teeth_[i])
          if (partner == j) rc -= z[k];
        if (tied) bound += rc;  // held at 1
        else if (rc < 0) {
          bound += rc;  // x <= 1
          if (rc < -kTol && !have_.count(key(i, j))) entering->push_back({rc, {i, j}});
        }
      }
    std::sort(entering->begin(), entering->end());
    return bound;
  }

 private:
  static long long key(int u, int v) {
    if (u > v) std::swap(u, v);
    return static_cast<long long>(u) << 32 | static_cast<unsigned>(v);
  }
  std::vector<int> complement(const std::vector<int>& side) const {
    std::vector<char> in(n_, 0);
    for (int v : side) in[v] = 1;
    std::vector<int> out;
    for (int v = 0; v < n_; ++v)
      if (!in[v]) out.push_back(v);
    return out;
  }
  // the blossoms whose handle holds both ends of u-v
  std::vector<int> both_in_handle(int u, int v) const {
    std::vector<int> out;
    std::set_intersection(node_blossoms_[u].begin(), node_blossoms_[u].end(), node_blossoms_[v].begin(),
                          node_blossoms_[v].end(), std::back_inserter(out));
    return out;
  }
  // the cuts edge u-v crosses: those holding exactly one of its ends
  std::vector<int> crossed(int u, int v) const {
    std::vector<int> out;
    std::set_symmetric_difference(node_cuts_[u].begin(), node_cuts_[u].end(), node_cuts_[v].begin(),
                                  node_cuts_[v].end(), std::back_inserter(out));
    return out;
  }

  const Problem& p_;
  int n_;
  lemon::GlpkLp lp_;
  std::vector<lemon::GlpkLp::Row> degree_, cut_rows_;
  std::vector<std::vector<int>> node_cuts_;  // per node, the cuts whose stored side holds it
  std::vector<std::pair<int, int>> edges_;
  std::vector<lemon::GlpkLp::Col> cols_;
  std::unordered_set<long long> have_;
  std::set<std::vector<int>> cut_sides_;
  std::vector<std::vector<int>> cut_side_;  // per cut, its stored side (empty once dropped)
  std::vector<int> cut_idle_;  // per cut, the programmes in a row in which it did not bind
  int live_cuts_ = 0;
  std::vector<lemon::GlpkLp::Row> blossom_rows_;
  std::vector<double> blossom_rhs_;
  std::vector<std::vector<int>> node_blossoms_;  // per node, the blossoms whose handle holds it
  std::vector<std::vector<std::pair<int, int>>> node_teeth_;  // per node, (blossom, other end) of its teeth
  std::set<std::vector<int>> blossom_signatures_;
};

}  // namespace

SubtourBoundResult subtour_bound(const Problem& problem, const CandidateGraph& graph, const std::vector<int>& tour,
                                 const SubtourBoundOptions& options) {
  SubtourBoundResult r;
  const int n = problem.size();
  if (n < 5 || n > kSubtourBoundMaxNodes || static_cast<int>(tour.size()) != n) return r;
  SubtourLp lp(problem);
  for (int i = 0; i < n; ++i) lp.add_edge(tour[i], tour[(i + 1) % n]);
  for (int i = 0; i < n; ++i)
    for (const auto& e : graph.adjacency[i]) lp.add_edge(i, e.first);

  double best = -std::numeric_limits<double>::infinity();
  std::vector<std::pair<double, std::pair<int, int>>> entering;
  bool priced_last = false, after_cuts = false;
  std::vector<double> value;  // of each programme solved since the last pricing
  const Deadline deadline(options.time_limit_s);
  // the most negative ones, up to one per node a round
  auto add_entering = [&] {
    lp.drop_idle_cuts(kIdleRounds);
    for (size_t k = 0; k < entering.size() && static_cast<int>(k) < n; ++k)
      lp.add_edge(entering[k].second.first, entering[k].second.second);
    after_cuts = false;
    value.clear();  // new edges lower the value: the tail is measured over cut rounds only
  };
  for (int round = 0; round < options.max_rounds; ++round) {
    if (round > 0 && (r.hit_time_limit = deadline.passed())) break;
    ++r.rounds;
    if (!lp.solve(after_cuts)) break;
    priced_last = false;
    value.push_back(lp.value());
    const size_t tail = static_cast<size_t>(options.tail_rounds);
    const double tail_gain = round >= options.late_round ? options.late_tail_gain : options.tail_gain;
    if (!r.tailed_off && tail > 0 && value.size() > tail &&
        value.back() - value[value.size() - 1 - tail] < tail_gain * std::abs(value.back()))
      r.tailed_off = true;
    // the cheap separations first; the exact one (a global minimum cut) only when they find nothing
    const std::vector<double> x = lp.values();
    auto cuts = r.tailed_off ? std::vector<std::vector<int>>{} : lp.violated_runs(tour, x);
    const auto blossoms =
        cuts.empty() && options.blossoms && !r.tailed_off ? lp.violated_blossoms(x) : std::vector<SubtourLp::Blossom>{};
    if (cuts.empty() && blossoms.empty() && !r.tailed_off) cuts = lp.violated_min_cut(x);
    // blossoms go into a programme priced over the complete graph: on a restricted edge set
    // they keep cutting off the fractional solutions that the missing edges force, and the value
    // climbs above the true one while the proven bound falls (1500 sites on three rings, open:
    // 2 blossoms a round for 200 rounds, 39 s, the proven bound falling from 20150 to 19170 m)
    if (cuts.empty() && !blossoms.empty()) {
      best = std::max(best, lp.price(&entering));
      if (!entering.empty()) {
        add_entering();
        continue;
      }
    }
    if (!cuts.empty() || !blossoms.empty()) {
      lp.drop_idle_cuts(kIdleRounds);
      for (const auto& side : cuts) lp.add_cut(side);
      for (const auto& b : blossoms) lp.add_blossom(b);
      after_cuts = true;
      continue;
    }
    best = std::max(best, lp.price(&entering));
    priced_last = true;
    if (entering.empty()) {
      r.converged = !r.tailed_off;
      break;
    }
    add_entering();
  }
  if (!priced_last) {  // stopped at the cap after adding cuts or edges: the final duals
    ++r.rounds;
    if (lp.solve(after_cuts)) best = std::max(best, lp.price(&entering));
  }
  r.bound = std::isfinite(best) ? best : 0.0;
  r.cuts = lp.cuts();
  r.dropped = lp.dropped();
  r.blossoms = lp.blossoms();
  r.columns = lp.columns();
  r.support = lp.support();
  return r;
}

}  // namespace romie::planner
