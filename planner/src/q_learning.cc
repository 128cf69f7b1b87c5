#include "planner/q_learning.h"

#include <algorithm>
#include <limits>
#include <random>

#include "planner/exploration.h"
#include "planner/input_error.h"
#include "planner/row_leaders.h"
#include "planner/row_max.h"

namespace romie::planner {
namespace {

// the episode's bookkeeping: which sites remain, in a swap-remove array for O(1) random picks
struct Remaining {
  explicit Remaining(int n) : slot(n), items(n) {}
  void reset(int n) {
    items.resize(n);
    for (int v = 0; v < n; ++v) items[v] = v, slot[v] = v;
  }
  void remove(int v) {
    const int k = slot[v], last = items.back();
    items[k] = last, slot[last] = k;
    items.pop_back();
    slot[v] = -1;
  }
  bool has(int v) const { return slot[v] >= 0; }
  std::vector<int> slot, items;
};

class Learner {
 public:
  Learner(const Problem& p, int tables)
      : p_(p), n_(p.sites()), q_(tables, std::vector<float>(size_t(n_) * n_, 0.f)),
        sum_(tables > 1 ? size_t(n_) * n_ : 0, 0.f), greedy_(n_), row_max_(tables, RowMax(n_)), left_(n_),
        blocked_(n_, 0.0f) {
    end_ = p.objective() == Objective::Path ? p.end() : -1;
  }

  // what the greedy choice maximises, row s: the table, or the sum of both (double Q-learning)
  const float* keys(int s) const { return &(sum_.empty() ? q_[0] : sum_)[idx(s, 0)]; }
  // best admissible action from s; ties go to the lowest index. Looked up among the row's
  // leaders; the whole row is scanned only when every leader has been visited. `rank` gets its
  // place in the row's list (RowLeaders::kUnlisted after a scan), for the update that follows
  int best_action(int s, int* rank) {
    const auto open = [this](int a) { return blocked_[a] == 0.0f; };
    int r = greedy_.first_rank(s, open);
    if (r < 0 && !greedy_.complete(s) && 2 * greedy_.count(s) < greedy_.capacity()) {
      greedy_.rebuild(s, [row = keys(s)](int c) { return row[c]; });  // thinned out by drops
      r = greedy_.first_rank(s, open);
    }
    *rank = r >= 0 ? r : RowLeaders::kUnlisted;  // no listed column is admissible
    if (r >= 0) return greedy_.column(s, r);
    return greedy_.complete(s) ? -1 : scan_best_action(s);
  }
  // the same answer from a masked scan of the whole row, vectorised against a 0/-inf mask
  int scan_best_action(int s) const {
    const float* row = keys(s);
    return first_equal(row, blocked_.data(), masked_max(row, blocked_.data()));
  }
  // max over actions of the masked key; 16 running maxima so the vector max units do not wait on
  // one another (a single accumulator made this loop latency-bound, 80 % of the run time)
  float masked_max(const float* row, const float* mask) const {
    constexpr int kLanes = 16;
    constexpr float kLow = -std::numeric_limits<float>::infinity();
    float acc[kLanes];
    for (float& x : acc) x = kLow;
    int a = 0;
    for (; a + kLanes <= n_; a += kLanes)
#pragma omp simd
      for (int j = 0; j < kLanes; ++j) acc[j] = std::max(acc[j], row[a + j] + mask[a + j]);
    float m = kLow;
    for (float x : acc) m = std::max(m, x);
    for (; a < n_; ++a) m = std::max(m, row[a] + mask[a]);
    return m;
  }
  // the first action whose masked key equals m: blocks of 16 tested at once, then one scanned
  int first_equal(const float* row, const float* mask, float m) const {
    constexpr int kBlock = 16;
    for (int lo = 0; lo < n_; lo += kBlock) {
      const int hi = std::min(n_, lo + kBlock);
      int hit = 0;
#pragma omp simd reduction(| : hit)
      for (int a = lo; a < hi; ++a) hit |= (row[a] + mask[a] == m);
      if (!hit) continue;
      for (int a = lo; a < hi; ++a)
        if (row[a] + mask[a] == m) return a;
    }
    return -1;
  }
  // marks a site visited; the path end stays masked until it is the only site left
  void take(int v) {
    left_.remove(v);
    blocked_[v] = -std::numeric_limits<float>::infinity();
    if (end_ >= 0) blocked_[end_] = left_.items.size() == 1 && left_.has(end_) ? 0.0f : -std::numeric_limits<float>::infinity();
  }
  // argmax over the whole row of table t at state s, ties to the lowest index
  int row_argmax(int t, int s) { return row_max_[t].argmax(s, &q_[t][idx(s, 0)]); }
  // rank: a's place in row s's leader list, as best_action() gave it, or RowLeaders::kUnknown
  void set(int t, int s, int a, float v, int rank) {
    q_[t][idx(s, a)] = v;
    row_max_[t].changed(s, a, v);
    if (!sum_.empty()) sum_[idx(s, a)] = q_[0][idx(s, a)] + q_[1][idx(s, a)];
    greedy_.changed(s, a, keys(s)[a], rank);
  }
  // the end site of a path objective is only admissible last
  const std::vector<int>& admissible() const {
    if (end_ >= 0 && left_.items.size() > 1 && left_.has(end_)) {
      scratch_ = left_.items;
      scratch_.erase(std::find(scratch_.begin(), scratch_.end(), end_));
      return scratch_;
    }
    return left_.items;
  }
  double reward(int s, int a) const {
    double r = -p_.distance(s, a);
    if (p_.objective() == Objective::Closed && left_.items.size() == 1) r -= p_.distance(a, p_.start());
    return r;
  }

  void begin() {
    left_.reset(n_);
    std::fill(blocked_.begin(), blocked_.end(), 0.0f);
    take(p_.start());
  }

  // one training episode; returns its route length (in optimisation costs) and leaves the route in `route`
  template <class Rng>
  double run_episode(Rng& rng, EpsilonGreedyCoin& coin, FairCoin& table_coin, const QLearningParams& prm, bool twin,
                     std::vector<int>& route) {
    begin();
    int s = p_.start();
    route.assign(1, s);
    double total = 0;
    while (!left_.items.empty()) {
      int a, rank = RowLeaders::kUnknown;
      if (coin.explore(rng)) {
        const auto& acts = admissible();
        a = acts[rng() % acts.size()];
      } else {
        a = best_action(s, &rank);
      }
      const double r = reward(s, a);
      take(a);
      route.push_back(a);
      total += r;
      // bootstrap as Eq. 1 of the study writes it: the max over every action of the next state's
      // row (the mask applies to choosing actions, not to this max); none at the terminal
      const int t = twin ? table_coin.flip(rng) : 0;
      double next = 0;
      if (!left_.items.empty()) {
        const int a_star = row_argmax(t, a);
        // reading row a would cost a cache miss per step, and is mostly not needed: one table's
        // row maximum is kept, and the entries no update writes (the start's column, since the
        // start is never an action, and the diagonal) stay zero
        if (!twin) next = row_max_[0].max(a);
        else if (a_star != a && a_star != p_.start()) next = q_[1 - t][idx(a, a_star)];
      }
      const float qa = q_[t][idx(s, a)];
      set(t, s, a, static_cast<float>(qa + prm.alpha * (r + prm.gamma * next - qa)), rank);
      s = a;
    }
    return -total;
  }

  std::vector<int> greedy_route() {
    begin();
    std::vector<int> route{p_.start()};
    int s = p_.start();
    while (!left_.items.empty()) {
      int rank;
      const int a = best_action(s, &rank);
      take(a);
      route.push_back(a);
      s = a;
    }
    return route;
  }

 private:
  size_t idx(int s, int a) const { return static_cast<size_t>(s) * n_ + a; }
  const Problem& p_;
  int n_;
  int end_ = -1;
  std::vector<std::vector<float>> q_;
  std::vector<float> sum_;        // double Q-learning: the two tables' sum, which it acts on
  RowLeaders greedy_;             // every row's leading actions under keys()
  std::vector<RowMax> row_max_;   // per table: every row's maximum, for the bootstrap
  Remaining left_;
  mutable std::vector<int> scratch_;
  std::vector<float> blocked_;  // 0 for an admissible action, -inf otherwise
};

SolveResult learn(const Problem& problem, const SolveOptions& options, const QLearningParams& params, bool twin) {
  if (problem.sites() > q_learning_max_sites())
    throw InputError("--solver", 0, "Q-learning keeps an n x n table; at most " + std::to_string(q_learning_max_sites()) +
                                        " sites (this set has " + std::to_string(problem.sites()) + ")");
  Learner learner(problem, twin ? 2 : 1);
  std::mt19937_64 rng(options.seed);
  const long episodes = options.effort > 0     ? options.effort
                        : params.episodes > 0 ? params.episodes
                                              : default_episodes(problem.sites(), twin ? 2 : 1);
  EpsilonGreedyCoin coin(params.epsilon, params.epsilon_decay, params.epsilon_min);
  FairCoin table_coin;
  Deadline deadline(options.time_limit_s);
  // the answer is the shortest route the agent has driven: its training episodes and, at the end,
  // the greedy walk on what it learned (the table alone is not a Markov value: the state omits
  // the visited set, so the final greedy walk is often not the best route seen)
  std::vector<int> route, best;
  double best_length = std::numeric_limits<double>::infinity();
  long e = 0;
  for (; e < episodes; ++e) {
    if ((e & 15) == 0 && deadline.passed()) break;
    const double length = learner.run_episode(rng, coin, table_coin, params, twin, route);
    if (length < best_length) best_length = length, best = route;
  }
  route = learner.greedy_route();
  if (best.empty() || problem.route_cost(route) <= problem.route_cost(best)) best = route;
  return {problem.tour_from_order(best), false, e};
}

}  // namespace

// every episode updates n of an n x n table's entries, so n-proportional training gives every
// entry about the same number of updates at any size (360 each); 30000 is the floor that
// reproduces the study's lengths on its 20- and 50-site sets. Double Q-learning updates one of
// its two tables at each step, so it gets twice the episodes for the same training per entry
// (with as many as Q-learning it ran 6.4 % above the study on ity_1000, as long as Q-learning
// with half of them)
long default_episodes(int sites, int tables) { return tables * std::max(30000L, 360L * sites); }

int q_learning_max_sites() { return 5000; }

SolveResult q_learning(const Problem& problem, const SolveOptions& options, const QLearningParams& params) {
  return learn(problem, options, params, false);
}

SolveResult double_q_learning(const Problem& problem, const SolveOptions& options, const QLearningParams& params) {
  return learn(problem, options, params, true);
}

}  // namespace romie::planner
