#include "planner/src/learning/q_learning.h"
#include "planner/src/solve_context.h"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>

#include <sys/mman.h>

#include "common/input_error.h"
#include "planner/request_error.h"
#include "planner/src/learning/exploration.h"
#include "planner/src/learning/greedy_prefix.h"
#include "planner/src/learning/row_leaders.h"
#include "planner/src/learning/row_max.h"
#include "planner/src/learning/whole_row_order.h"

namespace romie::planner {
namespace {

// an allocator that asks the kernel for 2 MB pages for arrays of 2 MB or more: a step touches one
// random entry of tables of up to hundreds of MB, and with 4 kB pages such a touch also misses
// the processor's cache of page addresses more often (double Q-learning on ity_1000, 12 MB of
// tables: about 4 % faster)
template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}
  static constexpr size_t kPage = size_t(2) << 20;
  T* allocate(size_t n) {
    const size_t bytes = n * sizeof(T);
    if (bytes < kPage) {
      if (void* p = std::malloc(bytes)) return static_cast<T*>(p);
      throw std::bad_alloc();
    }
    const size_t pages = (bytes + kPage - 1) / kPage * kPage;  // aligned_alloc needs a multiple
    void* p = std::aligned_alloc(kPage, pages);
    if (!p) throw std::bad_alloc();
    madvise(p, pages, MADV_HUGEPAGE);  // advice only: without it the pages are small
    return static_cast<T*>(p);
  }
  void deallocate(T* p, size_t) { std::free(p); }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const { return true; }
};
template <class T>
using HugeVector = std::vector<T, HugePageAllocator<T>>;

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

// the maximum of row[a] + mask[a] over every block of B actions, kept in block_max; n >= B. The
// last block ends at the row's end and may overlap the one before it. Inlined (as block_of is),
// so that it takes the instruction set of its caller's build
template <int B>
[[gnu::always_inline]] inline float block_maxima(const float* row, const float* mask, int n, float* block_max) {
  float m = -std::numeric_limits<float>::infinity();
  for (int b = 0, blocks = (n + B - 1) / B; b < blocks; ++b) {
    const int from = std::min(b * B, n - B);
    float x = -std::numeric_limits<float>::infinity();
#pragma omp simd reduction(max : x)
    for (int j = 0; j < B; ++j) x = std::max(x, row[from + j] + mask[from + j]);
    block_max[b] = x;
    m = std::max(m, x);
  }
  return m;
}

// the first action whose row[a] + mask[a] is m, in the first block of B whose maximum is m: the
// block's first match as a minimum over the block, which vectorises (a search that stops at the
// match does not, and cost more than the maxima)
template <int B>
[[gnu::always_inline]] inline int first_of(const float* row, const float* mask, const float* block_max, int n,
                                           float m) {
  int b = 0;
  while (block_max[b] != m) ++b;
  const int from = std::min(b * B, n - B);
  int first = B;
#pragma omp simd reduction(min : first)
  for (int j = 0; j < B; ++j) first = std::min(first, row[from + j] + mask[from + j] == m ? j : B);
  return from + first;
}

// first a maximising row[a] + mask[a] over n >= 1 actions, at least one of them admissible (mask
// 0; the others -inf). One pass keeps the maximum of every block of 64 actions in block_max (n /
// 64 + 1 of them; 16 on rows shorter than 64), then the first block holding the maximum is
// searched: a second pass over the row cost as much as the first, and blocks of 16 spent most of
// their time on the maxima's last steps, across the vector. Built for AVX2 as well as the
// baseline, picked when the program loads: the sums and maxima are exact, so every build gives
// the same answers
__attribute__((target_clones("avx2", "default"))) int masked_argmax(const float* row, const float* mask, int n,
                                                                     float* block_max) {
  if (n >= 64) return first_of<64>(row, mask, block_max, n, block_maxima<64>(row, mask, n, block_max));
  if (n >= 16) return first_of<16>(row, mask, block_max, n, block_maxima<16>(row, mask, n, block_max));
  float m = -std::numeric_limits<float>::infinity();
  for (int a = 0; a < n; ++a) m = std::max(m, row[a] + mask[a]);
  for (int a = 0; a < n; ++a)
    if (row[a] + mask[a] == m) return a;
  return -1;
}

// kWhole: every row's whole order (up to 128 sites) instead of leader lists; a parameter of the
// type, so that the larger sets' learner is compiled as if the whole orders did not exist (as a
// run-time choice it cost 3 % at 200 and 500 sites)
template <bool kWhole>
class Learner {
 public:
  Learner(const Problem& p, int tables)
      : p_(p), n_(p.sites()), tables_(tables), q_(size_t(tables) * n_ * n_, 0.f),
        sum_(tables > 1 ? size_t(n_) * n_ : 0, 0.f), greedy_(kWhole ? 0 : n_),
        row_max_(tables, RowMax(n_)), left_(n_), prefix_(n_, p.start()), block_max_(kWhole ? 0 : n_ / 16 + 1),
        blocked_(kWhole ? 0 : n_, 0.0f),
        open_(n_, 1), order_(kWhole ? n_ : 0) {
    end_ = p.objective() == Objective::Path ? p.end() : -1;
    // every step's reward is a distance: read from a table where the table stays in a core's
    // cache (up to 256 sites), computed (a square root) above, where reading it would miss
    if (size_t(n_) * n_ * sizeof(double) <= kDistanceCache) {
      dist_.resize(size_t(n_) * n_);
      for (int s = 0; s < n_; ++s)
        for (int a = 0; a < n_; ++a) dist_[idx(s, a)] = p.distance(s, a);
    }
  }
  static constexpr size_t kDistanceCache = 512 << 10;

  // what the greedy choice maximises, row s: the table, or the sum of both (double Q-learning)
  const float* keys(int s) const { return &(tables_ == 1 ? q_ : sum_)[idx(s, 0)]; }
  // entry (s, a) of table t; the tables are interleaved, so that a step's reads and writes of
  // both tables' (s, a) share one cache line
  float& q(int t, int s, int a) { return q_[idx(s, a) * tables_ + t]; }
  // best admissible action from s; ties go to the lowest index. Read from the row's whole order
  // up to 128 sites; above, looked up among the row's leaders, and the whole row scanned only
  // when every leader has been visited. `rank` gets its place in the row's list or order
  // (RowLeaders::kUnlisted after a scan), for the update that follows
  int best_action(int s, int* rank) {
    if constexpr (kWhole) {
      const int r = order_.first_open(s, closed_);
      *rank = r;
      return r >= 0 ? order_.column(s, r) : -1;
    }
    if (!listed_) {
      *rank = RowLeaders::kUnlisted;
      return scan_best_action(s);
    }
    const int r = greedy_.first_rank(s, [this](int a) { return open_[a]; });
    *rank = r;
    return r >= 0 ? greedy_.column(s, r) : best_action_beyond_leaders(s, rank);
  }
  // the rest of best_action(), out of line so that the common case stays small: refills a list
  // thinned out by drops, or else scans the row
  [[gnu::noinline]] int best_action_beyond_leaders(int s, int* rank) {
    *rank = RowLeaders::kUnlisted;  // no listed column is admissible
    if (greedy_.complete(s)) return -1;
    if (2 * greedy_.count(s) < greedy_.capacity()) {
      greedy_.rebuild(s, [this, s, row = keys(s)](int c) { return never_open(s, c) ? kClosed : row[c]; });
      if (const int r = greedy_.first_rank(s, [this](int a) { return open_[a]; }); r >= 0) {
        *rank = r;
        return greedy_.column(s, r);
      }
    }
    return scan_best_action(s);
  }
  // the start and s itself are visited whenever s is the state: they are kept out of row s's
  // leaders (listed, they took the first two places, since no update ever lowers their zeros)
  bool never_open(int s, int c) const { return c == s || c == p_.start(); }
  static constexpr float kClosed = -std::numeric_limits<float>::infinity();
  // the same answer from a masked scan of the whole row
  int scan_best_action(int s) { return masked_argmax(keys(s), blocked_.data(), n_, block_max_.data()); }
  // marks a site visited; the path end stays masked until it is the only site left
  void take(int v) {
    left_.remove(v);
    open_[v] = 0;
    if constexpr (kWhole)
      close(v, true);
    else
      blocked_[v] = kClosed;
    if (end_ >= 0) {
      open_[end_] = left_.items.size() == 1 && left_.has(end_);
      if constexpr (kWhole)
        close(end_, !open_[end_]);
      else
        blocked_[end_] = open_[end_] ? 0.0f : kClosed;
    }
  }
  // site v's bit in closed_
  void close(int v, bool closed) {
    const std::uint64_t bit = std::uint64_t(1) << (v & 63);
    closed_[v >> 6] = closed ? closed_[v >> 6] | bit : closed_[v >> 6] & ~bit;
  }
  // asks the cache for what the update of entry (s, a) reads, and for the lookup from a. Not for
  // double Q-learning's sum, which only an update that changes the entry writes (one in ten at
  // 500 sites): fetched every step, it crowded the cache for nothing
  void prefetch(int s, int a) const {
    __builtin_prefetch(&q_[idx(s, a) * tables_]);
    if constexpr (kWhole)
      order_.prefetch(a);
    else
      greedy_.prefetch(a);
  }
  // argmax over the whole row of table t at state s, ties to the lowest index
  int row_argmax(int t, int s) {
    return row_max_[t].argmax(s, [this, t, s](int a) { return q(t, s, a); });
  }
  // rank: a's place in row s's leader list, as best_action() gave it, or RowLeaders::kUnknown.
  // Most updates leave the entry as it was: an entry taken often has settled where its update
  // rounds back to itself (79 % of updates at 100 sites, 92 % at 1000), and then the kept
  // maxima, the sum and the leaders need no work
  void set(int t, int s, int a, float v, int rank) {
    if (v == q(t, s, a)) return;
    // the greedy prefix: the step into s if the bootstrap its updates read from row s may
    // change (table t's argmax moves, or the other table reads this entry as its argmax's)
    const int i = prefix_.position(s);
    if (i >= 1 && (row_max_[t].may_move(s, a, v) || (tables_ > 1 && row_max_[1 - t].may_hold(s, a))))
      prefix_.truncate(i - 1);
    if constexpr (kWhole)  // before the writes: it reads row s
      order_.changed(s, a, keys(s), tables_ == 1 ? v : t == 0 ? v + q(1, s, a) : q(0, s, a) + v);
    q(t, s, a) = v;
    row_max_[t].changed(s, a, v);
    if (tables_ > 1) sum_[idx(s, a)] = q(0, s, a) + q(1, s, a);
    if (!kWhole && listed_) greedy_.changed(s, a, keys(s)[a], rank);
    if (i >= 0 && i < prefix_.steps()) {  // and the step from s: its own entry changed, or another may now come first
      const int c = prefix_.site(i + 1);
      const float k = keys(s)[a], kc = prefix_.key(i);
      if (a == c || k > kc || (k == kc && a < c)) prefix_.truncate(i);
    }
  }
  // the bootstrap of table t's update into state a: the max over every action of a's row (Eq. 1
  // of the study: the mask applies to choosing actions, not to this max); double Q-learning
  // reads it from the other table at this table's argmax
  double bootstrap(int t, int a) {
    const int a_star = row_argmax(t, a);
    // reading row a would cost a cache miss per step, and is mostly not needed: one table's
    // row maximum is kept, and the entries no update writes (the start's column, since the
    // start is never an action, and the diagonal) stay zero
    if (tables_ == 1) return row_max_[0].max(a);
    return a_star != a && a_star != p_.start() ? q(1 - t, a, a_star) : 0.0;
  }
  // the value the update of table t's entry (s, a) gives it: reward r, bootstrap `next`
  float updated(int t, int s, int a, double r, double next, const QLearningParams& prm) {
    const float qa = q(t, s, a);
    return static_cast<float>(qa + prm.alpha * (r + prm.gamma * next - qa));
  }
  // whether that update, with its bootstrap, maps the entry to itself
  bool settled(int t, int s, int a, double r, const QLearningParams& prm) {
    return updated(t, s, a, r, left_.items.empty() ? 0.0 : bootstrap(t, a), prm) == q(t, s, a);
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
    double r = dist_.empty() ? -p_.distance(s, a) : -dist_[idx(s, a)];
    if (p_.objective() == Objective::Closed && left_.items.size() == 1) r -= p_.distance(a, p_.start());
    return r;
  }

  void begin() {
    left_.reset(n_);
    std::fill(open_.begin(), open_.end(), 1);
    if constexpr (kWhole)
      closed_[0] = closed_[1] = 0;
    else
      std::fill(blocked_.begin(), blocked_.end(), 0.0f);
    take(p_.start());
  }

  // the action from s: epsilon-greedy. `rank` as best_action() gives it, or RowLeaders::kUnknown
  template <class Rng>
  int choose(int s, Rng& rng, EpsilonGreedyCoin& coin, int* rank) {
    *rank = RowLeaders::kUnknown;
    if (coin.explore(rng)) {
      const auto& acts = admissible();
      return acts[rng() % acts.size()];
    }
    return best_action(s, rank);
  }

  // one training episode; returns its route length (in optimisation costs) and points `driven` at
  // its route. It first drives the greedy prefix as far as the coin's next exploration allows,
  // without computing those steps. Each step then chooses the next action before it updates the
  // entry of the step just taken: the choice reads only row a, which the update of row s leaves
  // alone, and it tells which entries the next update will read, so that they are on their way
  // meanwhile. The random draws come in the same order as step by step
  template <class Rng>
  double run_episode(Rng& rng, EpsilonGreedyCoin& coin, FairCoin& table_coin, const QLearningParams& prm, bool twin,
                     std::vector<int>& route, const std::vector<int>** driven) {
    const int k = int(std::min<long>(coin.greedy_ahead(rng), prefix_.steps()));
    coin.skip(k);
    if (twin) table_coin.skip(rng, k);
    if (k == n_ - 1) {  // the whole episode: nothing to compute, nothing changes
      *driven = &prefix_.route();
      return -prefix_.reward(k);
    }
    *driven = &route;
    begin();
    route.assign(prefix_.route().begin(), prefix_.route().begin() + k + 1);
    for (int i = 1; i <= k; ++i) take(route[i]);
    double total = prefix_.reward(k);
    // at the prefix's end, greedily so far: a greedy step that changes nothing extends it
    bool extending = k == prefix_.steps();
    int s = route.back();
    int rank;
    int a = choose(s, rng, coin, &rank);
    while (true) {
      const double r = reward(s, a);
      take(a);
      route.push_back(a);
      total += r;
      const int t = twin ? table_coin.flip(rng) : 0;
      double next = 0;  // none at the terminal
      int next_a = -1, next_rank = RowLeaders::kUnknown;
      if (!left_.items.empty()) {
        next_a = choose(a, rng, coin, &next_rank);
        prefetch(a, next_a);
        next = bootstrap(t, a);
      }
      const float v = updated(t, s, a, r, next, prm);
      if (extending) {
        extending = rank != RowLeaders::kUnknown && v == q(t, s, a) && (!twin || settled(1 - t, s, a, r, prm));
        if (extending) prefix_.extend(a, keys(s)[a], total);
      }
      set(t, s, a, v, rank);
      if (next_a < 0) break;
      s = a, a = next_a, rank = next_rank;
    }
    return -total;
  }

  // from now on the greedy choice is looked up among every row's leaders, kept up to date.
  // Before, it scans: early in training nearly every update changes its entry, and a list's
  // first entries are the untried actions of lowest index, which the episode visits first, so
  // the lists cost their upkeep and the lookups scan anyway
  void list_leaders() {
    if constexpr (kWhole) return;
    for (int s = 0; s < n_; ++s)
      greedy_.rebuild(s, [this, s, row = keys(s)](int c) { return never_open(s, c) ? kClosed : row[c]; });
    listed_ = true;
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
  bool listed_ = false;  // whether the greedy choice is looked up among the rows' leaders
  int tables_;
  HugeVector<float> q_;           // entry (s, a) of table t at (s n + a) tables + t
  std::vector<double> dist_;      // the distances, where they fit in a core's cache
  HugeVector<float> sum_;         // double Q-learning: the two tables' sum, which it acts on
  RowLeaders greedy_;             // every row's leading actions under keys()
  std::vector<RowMax> row_max_;   // per table: every row's maximum, for the bootstrap
  Remaining left_;
  GreedyPrefix prefix_;           // the greedy walk's settled start
  mutable std::vector<int> scratch_;
  std::vector<float> block_max_;  // scan_best_action()'s per-block maxima (not kWhole)
  std::vector<float> blocked_;    // 0 for an admissible action, -inf otherwise (not kWhole)
  std::vector<unsigned char> open_;  // 1 for an admissible action, 0 otherwise
  // kWhole: every row's whole order, looked up with the visited set as a bit set (closed_; the
  // path end in it until it is the last site left)
  WholeRowOrder order_;
  WholeRowOrder::Set closed_ = {0, 0};
};

template <bool kWhole>
SolveResult train(const Problem& problem, const SolveOptions& options, const QLearningParams& params, bool twin) {
  Learner<kWhole> learner(problem, twin ? 2 : 1);
  std::mt19937_64 rng(options.seed);
  const long episodes = training_episodes(options, params, problem.sites(), twin ? 2 : 1);
  const long list_from = params.lists_from >= 0 ? params.lists_from : default_lists_from(problem.sites(), twin ? 2 : 1);
  EpsilonGreedyCoin coin(params.epsilon, params.epsilon_decay, params.epsilon_min);
  FairCoin table_coin;
  Deadline deadline(options.time_limit_s);
  // the answer is the shortest route the agent has driven: its training episodes and, at the end,
  // the greedy walk on what it learned (the table alone is not a Markov value: the state omits
  // the visited set, so the final greedy walk is often not the best route seen)
  std::vector<int> route, best;
  double best_length = std::numeric_limits<double>::infinity();
  long e = 0;
  bool timed_out = false;
  for (; e < episodes; ++e) {
    if ((e & 15) == 0 && (timed_out = deadline.passed())) break;
    if (e == list_from) learner.list_leaders();
    const std::vector<int>* driven;
    const double length = learner.run_episode(rng, coin, table_coin, params, twin, route, &driven);
    if (length < best_length) best_length = length, best = *driven;
  }
  route = learner.greedy_route();
  if (best.empty() || problem.route_cost(route) <= problem.route_cost(best)) best = route;
  return {problem.tour_from_order(best), false, e, timed_out};
}

SolveResult learn(const Problem& problem, const SolveOptions& options, const QLearningParams& params, bool twin) {
  if (problem.sites() > q_learning_max_sites())
    throw RequestError("solver", "Q-learning keeps an n x n table; at most " + std::to_string(q_learning_max_sites()) +
                                        " sites (this set has " + std::to_string(problem.sites()) + ")");
  if (params.whole_orders && problem.sites() <= WholeRowOrder::kMaxColumns) return train<true>(problem, options, params, twin);
  return train<false>(problem, options, params, twin);
}

}  // namespace

// every episode updates n of an n x n table's entries, so n-proportional training gives every
// entry about the same number of updates at any size; 30000 is the floor that reproduces the
// study's lengths on its 20- and 50-site sets. Q-learning gets 480 updates per entry: with 360,
// 5 of 10 seeds ended more than 3 % above the study on ity_100 (mean +3.3 %) and 2 of 8 on
// ity_500; with 480, 20 seeds on ity_100 and 8 on ity_500 stay within +2.6 %. Double
// Q-learning updates one of its two tables at each step, and with 360 updates per entry of each
// table (twice Q-learning's old episodes) 20 seeds on ity_100 and 8 on ity_500 and ity_1000 end
// within +0.9 % of the study (with Q-learning's old episodes it ran 6.4 % above it on ity_1000)
long default_episodes(int sites, int tables) {
  return tables == 1 ? std::max(30000L, 480L * sites) : 2 * std::max(30000L, 360L * sites);
}

long training_episodes(const SolveOptions& options, const QLearningParams& params, int sites, int tables) {
  return options.effort > 0 ? options.effort : params.episodes > 0 ? params.episodes : default_episodes(sites, tables);
}

// ten updates per entry on average, from measured pairs (one core, default episodes, open): from
// 5 to 20 all alike within the noise, against lists from the start Q-learning 4-8 % faster on
// 200-1000 sites, double Q-learning 3-5 % on 500 and 1000, no change on 20-100 sites
long default_lists_from(int sites, int tables) { return 10L * tables * sites; }

int q_learning_max_sites() { return 5000; }

SolveResult q_learning(const Problem& problem, const SolveOptions& options, const QLearningParams& params) {
  return learn(problem, options, params, false);
}

SolveResult double_q_learning(const Problem& problem, const SolveOptions& options, const QLearningParams& params) {
  return learn(problem, options, params, true);
}

}  // namespace romie::planner
