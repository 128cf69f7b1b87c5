// What the solvers share inside the planner: their result, the structures several of them
// compute once (nearest lists, candidate graphs, the ascent, the linear programme), the candidate
// set sizes, and the strongest proven bound. Not part of the planner's public surface.
#pragma once

#include <limits>
#include <optional>
#include <vector>

#include "planner/problem.h"
#include "planner/solver.h"
#include "planner/src/bounds/held_karp_bound.h"
#include "planner/src/bounds/subtour_bound.h"
#include "planner/src/deadline.h"

namespace romie::planner {

struct SolveResult {
  std::vector<int> tour;  // a closed tour over Problem::size() nodes
  bool proven_optimal = false;
  long iterations = 0;    // what the solver counts as one step (kicks, moves, episodes)
  bool stopped_by_time_limit = false;  // its wall-clock cap ended it before its budget: the answer depends on the machine
};

// A field whose sites mostly have their 4 nearest on one line through them (collinear_share,
// neighbours.h) is sampled along lines. There a site's 5 alpha-nearest are its own line's
// stations and the diagonals to one side, while every tour must cross between the lines, and an
// odd number of lines only through a staircase of diagonals two or more stations across. So a
// line survey gets 10 candidates, and the ascent's graph its 16 nearest sites instead of 10,
// which hold the diagonals two stations across at any orientation of the lines. The default
// solver then gets within 0.1 % on such grids (0.25-0.5 % before), at 1.6-5x the time
// (docs/planner/bench/NOTES.md, "Line surveys get twice the candidates")
constexpr double kLineSurveyShare = 0.3;
constexpr int kAlphaCandidates = 5, kLineSurveyAlphaCandidates = 10;
constexpr int kGraphNearest = 10, kLineSurveyGraphNearest = 16;

// structures several solvers share, computed on first use and kept for the next solver
class SolveContext {
 public:
  explicit SolveContext(const Problem& problem) : problem_(problem) {}
  const Problem& problem() const { return problem_; }
  // 10 nearest sites of every site (real sites only)
  const std::vector<std::vector<int>>& nearest();
  // 8 nearest sites of every node, plus the dummy for every site when there is one; the dummy's
  // own list is the 8 sites farthest from the start (where an open route tends to end)
  const std::vector<std::vector<int>>& nearest_with_dummy();
  const CandidateGraph& candidate_graph();
  // whether the field is sampled along lines (kLineSurveyShare)
  bool line_survey();
  const AscentResult& ascent();
  // a wall-clock cap for the ascent, if it has not run yet (a solver's time limit covers it)
  void set_ascent_time_limit(double seconds) { ascent_time_limit_s_ = seconds; }
  // 5 alpha-nearest candidates of every node, 10 on a line survey (kLineSurveyShare); for an
  // open route every site also lists the dummy
  const std::vector<std::vector<int>>& alpha_candidates();
  bool has_ascent() const { return ascent_.has_value(); }
  // the linear-programme bound (subtour_bound.h), solved on first use from `tour` (its runs seed
  // the cuts; the value does not depend on it when the programme converges), or from the
  // greedy tour when `tour` is empty
  const SubtourBoundResult& subtour(const std::vector<int>& tour);
  // a wall-clock cap for the programme, if it has not been solved yet
  void set_subtour_time_limit(double seconds) { subtour_time_limit_s_ = seconds; }

 private:
  const Problem& problem_;
  std::optional<std::vector<std::vector<int>>> nearest_;
  std::optional<std::vector<std::vector<int>>> nearest_with_dummy_;
  std::optional<CandidateGraph> graph_;
  std::optional<AscentResult> ascent_;
  double ascent_time_limit_s_ = std::numeric_limits<double>::infinity();
  std::optional<std::vector<std::vector<int>>> alpha_;
  std::optional<bool> line_survey_;
  std::optional<SubtourBoundResult> subtour_;
  double subtour_time_limit_s_ = std::numeric_limits<double>::infinity();
};

// the strongest proven bound on the route cost (metres or deg1e5 units; the tied edge not
// counted): the linear programme up to kSubtourBoundMaxNodes nodes, the 1-tree ascent above
// (and wherever the ascent is higher). `tour`: see SolveContext::subtour
struct RouteBound {
  double value = 0;
  const char* method = "";  // "subtour_lp" or "one_tree_ascent"
};
RouteBound best_route_bound(SolveContext& context, const std::vector<int>& tour, bool use_lp = true);

}  // namespace romie::planner
