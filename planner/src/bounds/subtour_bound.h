// The Held-Karp bound solved exactly, then strengthened: the subtour-elimination linear programme
// (Dantzig, Fulkerson & Johnson 1954), whose optimum is the value Held & Karp's 1-tree ascent
// converges to, plus blossom inequalities.
// The ascent creeps where whole groups of sites need one penalty (clusters, corridors); the
// programme gets there in a few dozen rounds of cuts.
//
// Cutting planes on a sparse edge set: LEMON's LP interface (GLPK in Debian's build) solves over
// the candidate edges and the given tour. Each round adds the subtours of a disconnected support
// graph, else the runs of the tour whose cut is below 2, else blossom inequalities (Padberg &
// Hong's heuristic; they cut off fractional 2-matchings the subtour constraints allow, which takes
// the bound past Held & Karp's), else the support's global minimum cut if it is below 2
// (Nagamochi-Ibaraki). When no subtour constraint is violated the complete graph is priced and
// edges of negative reduced cost join; blossoms are added only once none does. Cuts that have
// not bound for a few rounds leave the programme. The bound reported is the dual one, sum of
// duals times right-hand sides plus every negative reduced cost over the complete graph, so it is
// a proven lower bound whenever the loop stops (round cap and tailing off included).
#pragma once

#include <limits>
#include <vector>

#include "planner/problem.h"
#include "planner/src/bounds/held_karp_bound.h"

namespace romie::planner {

struct SubtourBoundOptions {
  // separation and pricing rounds: ity_1000 needs about 60, open routes on corridors 100-190
  // from a greedy tour (500 sites, 5 km x 50 m: 2 of 60 draws more than 150)
  int max_rounds = 300;
  bool blossoms = true;  // also 2-matching (blossom) inequalities, Padberg & Hong's heuristic
  // tailing off: stop adding cuts once the programme's value rose by less than tail_gain
  // (relative) over tail_rounds rounds; the last cuts each add a few metres at a full re-solve.
  // At 1e-5 a clustered open route (800 sites in 6 wide clusters) crept up by blossoms at about
  // 4e-5 per 8 rounds to the round cap, 28 s for a bound 0.12 % higher than 3e-5's in 1.4 s
  int tail_rounds = 8;
  double tail_gain = 3e-5;
  // past late_round rounds a programme still rising by less than late_tail_gain over tail_rounds
  // rounds is creeping, a cut or two a round: 1500 sites on 15 parallel survey lines, closed, ran
  // all 300 rounds (25 s of simplex) at 5e-5 to 1.5e-4 per 8. Open corridors rise as slowly but
  // converge, in up to 190 rounds; every other field measured converges within 120
  int late_round = 200;
  double late_tail_gain = 1e-4;
  // wall-clock cap: no new round starts after it (the bound, from the last duals, stays proven)
  double time_limit_s = std::numeric_limits<double>::infinity();
};

struct SubtourBoundResult {
  double bound = 0;        // proven lower bound on the route cost (the tied edge not counted)
  bool converged = false;  // no violated cut and no negative reduced cost left
  bool tailed_off = false;  // cuts stopped for tailing off (the bound is still proven)
  bool hit_time_limit = false;  // stopped by SubtourBoundOptions::time_limit_s
  int rounds = 0;  // programmes solved
  int cuts = 0;     // subtour constraints in the final programme
  int dropped = 0;  // subtour constraints added and later dropped for not binding
  int blossoms = 0;  // blossom inequalities in it
  int columns = 0;  // edges in the final programme
  std::vector<std::pair<int, int>> support;  // edges of positive value in its last solution
};

// sizes above which the programme is not attempted: its rounds grow with n (3 s at 2000 uniform
// sites and 12 s at 3000 here, against 0.7 s at 1000), and pricing is O(n^2)
constexpr int kSubtourBoundMaxNodes = 2000;

// `tour`: any closed tour over the problem's nodes (its edges keep the first programme feasible)
SubtourBoundResult subtour_bound(const Problem& problem, const CandidateGraph& graph, const std::vector<int>& tour,
                                 const SubtourBoundOptions& options = {});

}  // namespace romie::planner
