// Lin-Kernighan local search (Lin & Kernighan 1973) in the variable-depth 2-opt-move form of
// Johnson & McGeoch (1997): candidate lists (alpha-nearness), don't-look bits with a queue, the
// chain kept up to its best closing point, breadth 3/2/1 at the first levels; plus LK's alternate
// 3-opt first step (which covers segment insertion, Or-opt's move), whose chain goes on like any
// other; and the iterated form driven by double-bridge kicks.
#pragma once

#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "planner/problem.h"
#include "planner/src/solve_context.h"
#include "planner/src/tours/array_tour.h"
#include "planner/src/tours/two_level_tour.h"

namespace romie::planner {

class LinKernighan {
 public:
  // candidates[i]: the nodes LK may join i to, best first. `alternate_chains`: the alternate
  // first step goes on as a chain (LK's paper); false keeps only its closing 3-opt moves
  LinKernighan(const Problem& problem, const std::vector<std::vector<int>>& candidates,
               bool alternate_chains = true);

  void set_alternate_chains(bool on) { alternate_chains_ = on; }
  // improves `tour` until no node in the queue yields an improving move; returns the gain.
  // Tour: ArrayTour or TwoLevelTour
  template <class Tour>
  double optimize(Tour& tour);
  // queue a node whose neighbourhood changed (don't-look bit off)
  void activate(int node);
  template <class Tour>
  void activate_all(const Tour& tour);

 private:
  template <class Tour>
  bool improve_from(Tour& tour, int t1, double* gain);
  template <class Tour>
  bool step(Tour& tour, int level, int t1, int t2, double g);
  template <class Tour>
  bool or3_from(Tour& tour, int t1, double* gain);
  bool was_added(int a, int b) const;

  const Problem& problem_;
  const std::vector<std::vector<int>>& candidates_;
  std::vector<std::vector<double>> candidate_cost_;  // cost of each candidate edge
  std::vector<double> cheapest_candidate_;           // per node, its cheapest candidate edge
  bool alternate_chains_;
  int max_depth_ = 10;  // measured on ity_1000: deeper chains cost more time than they return
  int dummy_;           // an open route's dummy node (its free end's neighbour), or -1
  std::vector<int> queue_;
  size_t head_ = 0;
  std::vector<char> queued_;
  std::vector<std::pair<int, int>> added_;  // edges added by the chain under construction
  std::vector<int> touched_;
  double best_gain_ = 0;   // the best closing gain of the chain under construction
  size_t best_mark_ = 0;   // the tour journal's length at that point
};

struct IteratedLkOptions {
  long kicks = 0;  // <= 0: the default budget for the problem's size
  double time_limit_s = 1e300;
  std::uint64_t seed = 1;
  // a proven lower bound on the tour cost: kicking stops once the tour meets it (it is optimal)
  double lower_bound = -std::numeric_limits<double>::infinity();
  // kicking also stops once the tour is within this much of lower_bound: proven that close to
  // the optimum, more kicks can gain at most that much
  double tolerance = 0;
  // threads for the race's trials and crossovers; the tour is the same for any number unless
  // the time limit binds
  int threads = 1;
};

// iterated LK: local optimum, then repeated kicks (mostly local double bridges, some
// rearrangements at the longest edges; kicks.h), each kept only if LK brings the tour back no
// longer than before. Up to 3000 sites eight trials race on a twelfth of the budget each, the first
// from that optimum and each other from its own (the optimum after scattered double bridges and
// LK); each trial then takes the others' better parts (partition crossover, then
// their AB-cycles one by one: edge_assembly.h), and the shortest child goes on with the rest,
// taking the trials' better parts once more at the end. The trials and the crossovers may run on
// several threads, each with its own LK; the tour does not depend on how many. Above 3000 sites
// one trial kicks, on a two-level list (two_level_tour.h). *timed_out (if given): the time
// limit, not the budget or the bound, ended the kicks
std::vector<int> iterated_lin_kernighan(const Problem& problem,
                                        const std::vector<std::vector<int>>& candidates,
                                        const std::vector<int>& initial, const IteratedLkOptions& options,
                                        long* kicks_done, bool* timed_out = nullptr);

// the tour cost at or below which a tour meets a proven lower bound `bound` (relative rounding
// allowed), so is optimal; -infinity when there is no bound
double meets_bound_below(double bound);

// up to this many sites an open route's dummy is a candidate of every site (solve_context.cc)
constexpr int kDummyEverywhereMaxSites = 3000;

// the default kick budget for a problem
long default_kicks(const Problem& problem);

}  // namespace romie::planner
