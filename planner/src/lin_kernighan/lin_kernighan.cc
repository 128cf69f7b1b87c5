#include "planner/src/lin_kernighan/lin_kernighan.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <thread>

#include "planner/src/deadline.h"
#include "planner/src/lin_kernighan/edge_assembly.h"
#include "planner/src/lin_kernighan/kicks.h"
#include "planner/src/lin_kernighan/partition_crossover.h"

namespace romie::planner {
namespace {

constexpr double kEps = 1e-9;

}  // namespace

LinKernighan::LinKernighan(const Problem& problem, const std::vector<std::vector<int>>& candidates,
                           bool alternate_chains)
    : problem_(problem), candidates_(candidates), alternate_chains_(alternate_chains),
      dummy_(problem.has_dummy() ? problem.sites() : -1), queued_(problem.size(), 0) {
  candidate_cost_.resize(candidates.size());
  cheapest_candidate_.assign(candidates.size(), std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < candidates.size(); ++i)
    for (int j : candidates[i]) {
      candidate_cost_[i].push_back(problem.cost(static_cast<int>(i), j));
      cheapest_candidate_[i] = std::min(cheapest_candidate_[i], candidate_cost_[i].back());
    }
  queue_.reserve(problem.size() * 2);
}

void LinKernighan::activate(int node) {
  if (queued_[node]) return;
  queued_[node] = 1;
  queue_.push_back(node);
}

template <class Tour>
void LinKernighan::activate_all(const Tour& tour) {
  for (int c : tour.nodes()) activate(c);
}

bool LinKernighan::was_added(int a, int b) const {
  for (const auto& e : added_)
    if ((e.first == a && e.second == b) || (e.first == b && e.second == a)) return true;
  return false;
}

template <class Tour>
double LinKernighan::optimize(Tour& tour) {
  double total = 0;
  while (head_ < queue_.size()) {
    const int t1 = queue_[head_++];
    queued_[t1] = 0;
    if (head_ > 4096 && head_ * 2 > queue_.size()) {  // compact the ring
      queue_.erase(queue_.begin(), queue_.begin() + static_cast<long>(head_));
      head_ = 0;
    }
    double gain = 0;
    touched_.clear();
    if (improve_from(tour, t1, &gain) || or3_from(tour, t1, &gain)) {
      total += gain;
      for (int c : touched_) activate(c);
      activate(t1);
    }
  }
  queue_.clear();
  head_ = 0;
  return total;
}

template <class Tour>
bool LinKernighan::improve_from(Tour& tour, int t1, double* gain) {
  for (int side = 0; side < 2; ++side) {
    const int t2 = side == 0 ? tour.next(t1) : tour.prev(t1);
    if (problem_.is_fixed(t1, t2)) continue;
    added_.clear();
    best_gain_ = kEps;
    best_mark_ = 0;
    const size_t mark = tour.mark();
    if (step(tour, 1, t1, t2, problem_.cost(t1, t2))) {
      tour.undo_to(best_mark_);  // keep the chain up to its best closing point
      *gain = best_gain_;
      touched_.push_back(t2);
      return true;
    }
    tour.undo_to(mark);
  }
  return false;
}

// one LK level: edge (t1,t2) is the one to break next and g the gain so far. The chain goes on
// while the gain criterion holds, remembering its best closing point; alternatives at the first
// levels are tried only while nothing improving has been found
template <class Tour>
bool LinKernighan::step(Tour& tour, int level, int t1, int t2, double g) {
  const bool forward = tour.next(t1) == t2;
  const int breadth = level == 1 ? 3 : level == 2 ? 2 : 1;  // measured on ity_200..1000 at equal time
  struct Alt {
    int t3, t4;
    double score;
  };
  Alt alts[8];
  int count = 0;
  const auto& list = candidates_[t2];
  const auto& list_cost = candidate_cost_[t2];
  for (size_t m = 0; m < list.size(); ++m) {
    const int t3 = list[m];
    if (t3 == t1 || t3 == t2) continue;
    const double g1 = g - list_cost[m];
    if (g1 <= kEps) continue;
    const int t4 = forward ? tour.prev(t3) : tour.next(t3);
    if (t4 == t2 || t4 == t1 || problem_.is_fixed(t3, t4) || was_added(t3, t4)) continue;
    // an open route's free end moves at the chain's first level only. The dummy is a candidate
    // of every site at no cost, so deeper it would pass the gain criterion every time and draw the
    // chain into flipping the route's tail (seeds 1-20, six open fields, sum of mean gaps 0.160
    // -> 0.078 %, runs above 0.1 % 10 -> 2, with the budget below)
    if (level > 1 && (t3 == dummy_ || t4 == dummy_)) continue;
    const double score = g1 + problem_.cost(t3, t4);
    // keep the `breadth` best by score, best first
    int k = count < breadth ? count++ : breadth;
    if (k == breadth && score <= alts[breadth - 1].score) continue;
    if (k == breadth) k = breadth - 1;
    while (k > 0 && alts[k - 1].score < score) alts[k] = alts[k - 1], --k;
    alts[k] = {t3, t4, score};
  }
  for (int a = 0; a < count; ++a) {
    const Alt alt = alts[a];
    touched_.push_back(alt.t3);
    touched_.push_back(alt.t4);
    const double closed = alt.score - problem_.cost(alt.t4, t1);
    // at the deepest level a move that closes no better is not worth making and unmaking
    if (level == max_depth_ && closed <= best_gain_) continue;
    const size_t mark = tour.mark();
    if (forward) tour.two_opt_move(t1, alt.t4);  // t1 t2 .. t4 t3  ->  t1 t4 .. t2 t3
    else tour.two_opt_move(alt.t3, t2);          // t3 t4 .. t2 t1  ->  t3 t2 .. t4 t1
    added_.emplace_back(t2, alt.t3);
    if (closed > best_gain_) best_gain_ = closed, best_mark_ = tour.mark();
    if (level < max_depth_) step(tour, level + 1, t1, alt.t4, alt.score);
    if (best_gain_ > kEps && best_mark_ > 0) return true;
    added_.pop_back();
    tour.undo_to(mark);
  }
  return false;
}

// Lin & Kernighan's alternate step: the sequential 3-opt moves a chain of 2-opt moves cannot
// reach. x2 = (t3, t4) is broken on the side that would close a subtour, and x3 = (t5, t6) with
// t5 between t2 and t3 repairs it; t6 after t5 swaps the two segments, t6 before t5 reverses
// both. A move that closes with a gain is taken at once. Otherwise each move whose gain so far
// is positive goes on as an LK chain from t6 (level 3), in candidate order, as in LK's paper:
// the closed-only form left 5 wide clusters of 1200 sites 0.6 % longer for every seed, since
// moving where a route enters a cluster needs a chain that starts with this step
template <class Tour>
bool LinKernighan::or3_from(Tour& tour, int t1, double* gain) {
  const int n = tour.size();
  if (n < 8) return false;
  // removes (a,b) and (c,d), b after a and d after c in one direction, and adds (a,c) and (b,d):
  // a 2-opt move that reverses the shorter side
  auto two_opt = [&](int a, int b, int c, int d) {
    if (tour.next(a) == b) tour.two_opt_move(a, c);
    else tour.two_opt_move(b, d);
  };
  for (int side = 0; side < 2; ++side) {
    const bool fw = side == 0;
    auto succ = [&](int c) { return fw ? tour.next(c) : tour.prev(c); };
    auto pred = [&](int c) { return fw ? tour.prev(c) : tour.next(c); };
    // whether b lies on the run from a to c along the direction
    auto between = [&](int a, int b, int c) { return fw ? tour.between(a, b, c) : tour.between(c, b, a); };
    const int t2 = succ(t1);
    if (problem_.is_fixed(t1, t2)) continue;
    const double g0 = problem_.cost(t1, t2);
    const auto& l2 = candidates_[t2];
    for (size_t m = 0; m < l2.size(); ++m) {
      const int t3 = l2[m];
      const double g1 = g0 - candidate_cost_[t2][m];
      if (g1 <= kEps || t3 == t1 || t3 == t2 || t3 == succ(t2)) continue;
      const int t4 = succ(t3);
      if (t4 == t1 || problem_.is_fixed(t3, t4)) continue;
      const double g2 = g1 + problem_.cost(t3, t4);
      const auto& l4 = candidates_[t4];
      for (size_t q = 0; q < l4.size(); ++q) {
        const int t5 = l4[q];
        const double g3 = g2 - candidate_cost_[t4][q];
        if (g3 <= kEps || !between(t2, t5, t3)) continue;  // t5 must lie on t2 .. t3
        for (int v = 0; v < 2; ++v) {
          const int t6 = v == 0 ? succ(t5) : pred(t5);
          if ((v == 0 && t5 == t3) || (v == 1 && t5 == t2) || problem_.is_fixed(t5, t6)) continue;
          const double open = g3 + problem_.cost(t5, t6);
          const double closed = open - problem_.cost(t6, t1);
          if (closed <= kEps) {
            if (!alternate_chains_) continue;
            // a chain from t6 needs a candidate edge cheaper than the gain so far
            if (cheapest_candidate_[t6] >= open - kEps) continue;
          }
          const size_t mark = tour.mark();
          // v 0: t1 [t2..t5][t6..t3] t4 -> [t5..t2][t6..t3] -> [t3..t6][t2..t5] -> [t6..t3][t2..t5]
          // v 1: t1 [t2..t6][t5..t3] t4 -> [t6..t2][t5..t3] -> [t6..t2][t3..t5]
          if (v == 0) {
            two_opt(t1, t2, t5, t6), two_opt(t1, t5, t3, t4), two_opt(t1, t3, t6, t2);
          } else {
            two_opt(t1, t2, t6, t5), two_opt(t2, t5, t3, t4);
          }
          touched_.insert(touched_.end(), {t2, t3, t4, t5, t6});
          if (closed > kEps) {
            *gain = closed;
            return true;
          }
          added_.clear();
          added_.emplace_back(t2, t3);
          added_.emplace_back(t4, t5);
          best_gain_ = kEps;
          best_mark_ = 0;
          step(tour, 3, t1, t6, open);
          if (best_gain_ > kEps && best_mark_ > 0) {
            tour.undo_to(best_mark_);  // the chain up to its best closing point
            *gain = best_gain_;
            return true;
          }
          tour.undo_to(mark);
        }
      }
    }
  }
  return false;
}

template double LinKernighan::optimize<ArrayTour>(ArrayTour&);
template double LinKernighan::optimize<TwoLevelTour>(TwoLevelTour&);
template void LinKernighan::activate_all<ArrayTour>(const ArrayTour&);
template void LinKernighan::activate_all<TwoLevelTour>(const TwoLevelTour&);

double meets_bound_below(double bound) {
  return std::isfinite(bound) ? bound + 1e-9 * std::abs(bound) : -std::numeric_limits<double>::infinity();
}

long default_kicks(const Problem& problem) {
  // Kicks per node, set where a target binds (the measurements are in docs/planner/bench/NOTES.md). Up to 200
  // nodes 4.5, at least 900: ity_200's 0.2 s, which 6 met only in the machine's quiet phases,
  // while no 100-250-node field of the checks had a run above 0.1 % even at 3. Rising to 10.8
  // at 350 and 10.8 up to 500: no time target binds there, and uniform fields of 400-500 sites
  // still ended in different local optima by seed. Falling to 7.2 at 1000: ity_1000's 2 s with
  // eight racing trials (the alternate step's chains make each kick about 2x dearer). The cap,
  // 6000 + 4 n up to 2000 nodes and 3 more per node beyond (38 000 at 10 000), keeps 10 000
  // sites inside 30 s in slow phases; more kicks gain little there (3.3x the kicks made a
  // uniform 10 000 0.010 % shorter). Open routes list the dummy everywhere, which makes each
  // kick dearer and each one more useful: up to 1000 sites they get three fifths (two thirds
  // until LK's chains kept the dummy to their first level, which made them better at equal
  // time), where ity_1000's 2 s binds. From there the share rises to the whole budget at 2000
  // sites, which is what open routes get above 3000 too: with three fifths, 2000-site open
  // routes ended twice as far above the best known as closed ones (five uniform fields of
  // 1500-2500 sites, seeds 1-8: mean 0.108 -> 0.074 %, runs above 0.1 % 18 -> 11 of 40, for
  // 25-45 % more time; closed routes given 1.5x the kicks gained about 0.005 %)
  const long n = problem.size();
  long per_node_x100 = 720;
  if (n <= 200) per_node_x100 = 450;
  else if (n <= 350) per_node_x100 = 450 + (n - 200) * 630 / 150;
  else if (n <= 500) per_node_x100 = 1080;
  else if (n <= 1000) per_node_x100 = 1080 - (n - 500) * 360 / 500;
  const long cap = n <= 2000 ? 6000 + 4 * n : 14000 + 3 * (n - 2000);
  const long kicks = std::max<long>(900, std::min<long>(per_node_x100 * n / 100, cap));
  const long s = problem.sites();
  if (!problem.has_dummy() || s >= 2000) return kicks;
  return s <= 1000 ? kicks * 3 / 5 : kicks * (600 + 400 * (s - 1000) / 1000) / 1000;
}

namespace {

// counted in sites, so that an open route races as its closed tour does. 3000 against 2000, seeds
// 1-3 (twentieth session): 2500-3000 uniform sites closed 0.13-0.23 % shorter, c3k_100 (3000 sites
// in 100 clusters) 0.5-1.1 % closed, open routes of 2000-3000 sites 0-0.09 % on the whole, at
// 5-35 % more time (a 3000-site corridor 10.6 -> 14.1 s). At 5000 the race was still 0.07-0.22 %
// shorter but a 5000-site corridor took 28.5 s against 12.2 s on the array's O(n) reversals
constexpr int kRaceMaxSites = 3000;
// eight trials of a twelfth each against six of a tenth, with the budget 10 % smaller to pay for
// the extra starts and crossovers (seeds 1-20, mean gap: ity_1000 closed 0.073 -> 0.054 %, open
// 0.066 -> 0.059 % with 7 -> 4 runs above 0.1 %, ity_500 open 0.022 -> 0.013 %, u1000 open
// 0.061 -> 0.046 %; u1000 closed 0.019 -> 0.030 %)
constexpr int kRaceTrials = 8;
constexpr int kRaceParts = 12;  // each trial gets one part of the budget and of the time limit
constexpr int kScatterNodesPerBridge = 25;

// task(i, worker) for every i in [0, count), on `threads` workers: worker w takes i = w,
// w + threads, ... Each task writes only its own results, so they do not depend on the number
// of workers; an exception in any task is rethrown here once all have finished
template <class F>
void for_each_task(int count, int threads, F task) {
  threads = std::clamp(threads, 1, std::max(1, count));
  std::vector<std::exception_ptr> failed(threads);
  auto work = [&](int w) {
    try {
      for (int i = w; i < count; i += threads) task(i, w);
    } catch (...) {
      failed[w] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < threads; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& t : pool) t.join();
  for (const auto& e : failed)
    if (e) std::rethrow_exception(e);
}

// what the kicks read and never change, made once per problem and shared by every trial
struct KickInputs {
  KickInputs(const Problem& problem, const std::vector<std::vector<int>>& candidates)
      : arrangements(arrangements_replacing_every_cut()), scale(local_scales(problem, candidates)),
        walk(walk_lists(problem, candidates)) {}
  std::vector<Arrangement> arrangements;  // for the long-edge kicks
  std::vector<double> scale;              // each node's local spacing, for the same
  std::vector<std::vector<int>> walk;     // the lists the spatial cuts walk
};

// kicks from `tour` until `budget` kicks, the deadline, or a tour cost of `stop_at` or less;
// returns the kicks made, and sets *timed_out (if given) when the deadline ended them
template <class Tour>
long kick_until(const Problem& problem, const KickInputs& in, LinKernighan& lk, Tour& tour, std::uint64_t seed,
                long budget, const Deadline& deadline, double stop_at, bool* timed_out = nullptr) {
  double cost = problem.tour_cost(tour.nodes());  // kept up to date kick by kick
  const int n = problem.size();
  std::mt19937_64 rng(seed);
  // one kick in 8 cuts at long edges (measured on clustered, uniform and the Ity fields); above
  // 1000 nodes fewer, as each costs reversals of O(n): 1 in 8 made 10 000 open 30-50 % slower
  const long long_period = std::max<long>(8, 8L * n / 1000 * n / 1000);
  long k = 0;
  for (; k < budget && cost > stop_at; ++k) {
    if ((k & 63) == 0 && deadline.passed()) {
      if (timed_out) *timed_out = true;
      break;
    }
    // a double bridge at cuts near one another, or every long_period-th kick a rearrangement at
    // long edges (kicks.h)
    int p[4], ends[8];
    double delta = 0;
    tour.clear_journal();
    if (k % long_period == long_period - 1) {
      if (!long_edge_kick(problem, tour, rng, in.arrangements, in.scale, ends, &delta)) continue;
    } else {
      if (rng() & 1) spatial_cuts(tour, in.walk, rng, p);
      else segment_cuts(n, rng, p);
      if (!usable_cuts(problem, tour, p)) continue;
      delta = arrangement_delta(problem, tour, p, kDoubleBridge);
      cut_ends(tour, p, ends);
      arrange(tour, p, kDoubleBridge);
    }
    for (int c : ends) lk.activate(c);
    const double gain = lk.optimize(tour);
    if (delta - gain > 1e-7) tour.undo_journal();
    else cost += delta - gain;
    tour.clear_journal();
  }
  return k;
}

// `tour` offered the other tours' AB-cycles one at a time (edge_assembly.h), each child brought
// to a local optimum by LK from the nodes it changed and kept when shorter: the entangled
// differences that partition crossover must leave whole
std::vector<int> with_assembled_parts(const Problem& problem, const std::vector<std::vector<int>>& candidates,
                                      LinKernighan& lk, const std::vector<int>& tour,
                                      const std::vector<std::vector<int>>& others, std::uint64_t seed) {
  std::vector<int> best = tour, child, touched;
  double best_cost = problem.tour_cost(best);
  for (size_t o = 0; o < others.size(); ++o) {
    for (const auto& cycle : ab_cycles(best, others[o], seed + o)) {
      if (!assemble(problem, candidates, best, cycle, &child, &touched)) continue;
      ArrayTour t(child);
      for (int c : touched) lk.activate(c);
      lk.optimize(t);
      const double cost = problem.tour_cost(t.nodes());
      if (cost < best_cost - 1e-7) best = t.nodes(), best_cost = cost;
    }
  }
  return best;
}

// `tour` crossed with each of `others` in turn (partition_crossover.h), then LK from every node
// where that made it shorter, then offered their AB-cycles: wherever another tour has a shorter
// way through some part of the field, `tour` takes it. Seeds 1-20, mean gap with neither ->
// with the crossover -> with both, for the shortest trial and at the end: ity_1000 closed
// 0.071 -> 0.065 -> 0.060 %, open 0.133 -> 0.114 -> 0.104 %, c1200_5 closed 0.355 -> 0.352 ->
// 0.313 %, u1000 open 0.099 -> 0.102 -> 0.076 %
std::vector<int> with_better_parts(const Problem& problem, const std::vector<std::vector<int>>& candidates,
                                   LinKernighan& lk, const std::vector<int>& tour,
                                   const std::vector<std::vector<int>>& others, std::uint64_t seed) {
  std::vector<int> child = tour;
  for (const auto& other : others) child = partition_crossover(problem, child, other);
  if (problem.tour_cost(child) < problem.tour_cost(tour) - 1e-7) {
    ArrayTour merged(child);
    lk.activate_all(merged);
    lk.optimize(merged);
    child = merged.nodes();
  } else {
    child = tour;
  }
  return with_assembled_parts(problem, candidates, lk, child, others, seed);
}

}  // namespace

std::vector<int> iterated_lin_kernighan(const Problem& problem,
                                        const std::vector<std::vector<int>>& candidates,
                                        const std::vector<int>& initial, const IteratedLkOptions& options,
                                        long* kicks_done, bool* timed_out) {
  if (timed_out) *timed_out = false;
  const int n = problem.size();
  // the first descent keeps only the alternate step's closing moves: the trials then start from
  // a local optimum with more left to find (seeds 1-10, runs above 0.1 % from a chained descent
  // -> from this one: ity_500 closed 3 -> 0, open 2 -> 0, c1200_5 closed 6 -> 5)
  LinKernighan lk(problem, candidates, false);
  auto descend = [&lk](auto& tour) {
    lk.activate_all(tour);
    lk.optimize(tour);
    lk.set_alternate_chains(true);
    tour.clear_journal();
  };
  const long budget = options.kicks > 0 ? options.kicks : default_kicks(problem);
  // the tour cost at which the search stops: optimal, or within the tolerance of the bound
  const double stop_at = meets_bound_below(options.lower_bound) + options.tolerance;
  const KickInputs kick_inputs(problem, candidates);
  if (problem.sites() > kRaceMaxSites) {
    // one trial, on a two-level list: a reversal there costs O(sqrt n), not O(n)
    TwoLevelTour tour(initial);
    descend(tour);
    const long k = kick_until(problem, kick_inputs, lk, tour, options.seed, budget, Deadline(options.time_limit_s),
                              stop_at, timed_out);
    if (kicks_done) *kicks_done = k;
    return tour.nodes();
  }
  ArrayTour tour(initial);
  descend(tour);
  if (n < 8) {
    if (kicks_done) *kicks_done = 0;
    return tour.nodes();
  }
  // up to kRaceMaxSites sites a race: kRaceTrials trials, a kRaceParts-th of the budget (and of the
  // time) each, then each takes the others' better parts and the shortest child goes on with
  // the rest. Runs settle early in different cluster orders or open-route ends, and a small
  // share is enough to tell them apart (seeds 1-10, runs above 0.1 % with two trials of half
  // the budget each -> six of a tenth: ity_500 closed 4 -> 0, open 6 -> 0, ity_1000 closed
  // 4 -> 3, c1200_5 closed 6 -> 5; u2k closed is 0.05-0.16 % worse, but c1500_40 closed needs
  // it). At 10 000 sites splitting the budget made tours 0.04 % longer: one trial there
  const long share = std::max<long>(1, budget / kRaceParts);
  const Deadline whole(options.time_limit_s);
  // one LK per worker (its queue and chain are its own); the first is the descent's
  const int threads = std::clamp(options.threads, 1, kRaceTrials);
  std::vector<std::unique_ptr<LinKernighan>> workers;
  for (int w = 1; w < threads; ++w) workers.push_back(std::make_unique<LinKernighan>(problem, candidates, true));
  auto lk_of = [&](int w) -> LinKernighan& { return w == 0 ? lk : *workers[w - 1]; };
  std::vector<std::vector<int>> trials(kRaceTrials);
  std::vector<long> trial_kicks(kRaceTrials, 0);
  // a trial that reaches stop_at ends the race: the trials after it are not needed
  std::atomic<int> first_done{kRaceTrials};
  for_each_task(kRaceTrials, threads, [&](int t, int w) {
    if (t > first_done.load()) return;
    LinKernighan& wlk = lk_of(w);
    ArrayTour trial(tour.nodes());
    const std::uint64_t trial_seed = options.seed + 0x9E3779B97F4A7C15ULL * t;
    if (t > 0) {
      // every trial but the first from its own local optimum: n/25 double bridges scattered over
      // the tour, then LK. Trials from one optimum settled in the same cluster order and route
      // end (c1500_40 open: 9 seeds of 10 1.9 % above the LP bound). Seeds 1-20, the same start
      // -> own starts: c1200_5 closed 0.280 -> 0.020 % mean, ity_1000 open 0.094 -> 0.066 %,
      // u1000 closed 0.045 -> 0.019 %, ity_1000 closed 0.060 -> 0.073 % (a bridge per 12, 50
      // or 100 nodes was worse on ity_1000 open)
      std::mt19937_64 rng(trial_seed ^ 0xD1B54A32D192ED03ULL);
      std::vector<int> ends;
      scatter_double_bridges(problem, trial, rng, std::max(1, n / kScatterNodesPerBridge), &ends);
      for (int c : ends) wlk.activate(c);
      wlk.optimize(trial);
      trial.clear_journal();
    }
    // trial seeds step by splitmix64's increment, so the streams differ. Each trial has a
    // twelfth of the time limit; trials that run side by side share their slot
    const int slot = t / threads;
    trial_kicks[t] = kick_until(problem, kick_inputs, wlk, trial, trial_seed, share,
                                Deadline(options.time_limit_s * (slot + 1) / kRaceParts - whole.elapsed()), stop_at);
    trials[t] = trial.nodes();
    if (problem.tour_cost(trials[t]) <= stop_at) {  // (near-)optimal: no other trial can do better by more
      int seen = first_done.load();
      while (t < seen && !first_done.compare_exchange_weak(seen, t)) {
      }
    }
  });
  trials.resize(std::min(kRaceTrials, first_done.load() + 1));
  long k = 0;
  size_t shortest = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (size_t t = 0; t < trials.size(); ++t) {
    k += trial_kicks[t];
    const double cost = problem.tour_cost(trials[t]);
    if (cost < best_cost - 1e-7) best_cost = cost, shortest = t;
  }
  std::vector<int> best = trials[shortest];
  if (best_cost > stop_at) {
    // every trial takes the others' better parts, the shortest first, and the shortest child goes
    // on (seeds 1-20, from the shortest trial's child only -> from every trial's: ity_1000 open
    // 0.104 -> 0.094 % mean, 9 -> 6 runs above 0.1 %; c1200_5 closed 0.313 -> 0.283 %)
    const int count = static_cast<int>(trials.size());
    std::vector<std::vector<int>> children(count);
    for_each_task(count, threads, [&](int i, int w) {
      if (i > 0 && whole.passed()) return;  // left empty: the choice below stops there
      const size_t t = (shortest + i) % trials.size();
      children[i] = with_better_parts(problem, candidates, lk_of(w), trials[t], trials, options.seed + t);
    });
    double child_cost = std::numeric_limits<double>::infinity();
    for (auto& child : children) {
      if (child.empty()) break;
      const double cost = problem.tour_cost(child);
      if (cost < child_cost - 1e-7) child_cost = cost, best = std::move(child);
    }
    ArrayTour winner(best);
    k += kick_until(problem, kick_inputs, lk, winner, options.seed + 0x9E3779B97F4A7C15ULL * kRaceTrials,
                    std::max<long>(0, budget - k), whole, stop_at, timed_out);
    // and once more at the end, for the parts the winner's own kicks never improved
    best = with_better_parts(problem, candidates, lk, winner.nodes(), trials, options.seed + 1);
  }
  if (kicks_done) *kicks_done = k;
  return best;
}

}  // namespace romie::planner
