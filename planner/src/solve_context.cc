#include <algorithm>

#include "planner/src/construction/construction.h"
#include "planner/src/lin_kernighan/lin_kernighan.h"
#include "planner/src/solve_context.h"
#include "planner/src/tours/neighbours.h"

namespace romie::planner {

const std::vector<std::vector<int>>& SolveContext::nearest() {
  if (!nearest_) nearest_ = nearest_neighbours(problem_, 10);
  return *nearest_;
}

const std::vector<std::vector<int>>& SolveContext::nearest_with_dummy() {
  if (nearest_with_dummy_) return *nearest_with_dummy_;
  const int n = problem_.sites();
  std::vector<std::vector<int>> lists = nearest();
  for (auto& l : lists)
    if (l.size() > 8) l.resize(8);
  if (problem_.has_dummy()) {
    for (auto& l : lists) l.push_back(n);
    std::vector<std::pair<double, int>> far;
    for (int j = 0; j < n; ++j)
      if (j != problem_.start()) far.emplace_back(-problem_.distance(problem_.start(), j), j);
    std::sort(far.begin(), far.end());
    std::vector<int> d;
    for (size_t k = 0; k < far.size() && k < 8; ++k) d.push_back(far[k].second);
    lists.push_back(d);
  }
  nearest_with_dummy_ = std::move(lists);
  return *nearest_with_dummy_;
}

const CandidateGraph& SolveContext::candidate_graph() {
  if (!graph_) graph_ = build_candidate_graph(problem_, line_survey() ? kLineSurveyGraphNearest : kGraphNearest);
  return *graph_;
}

bool SolveContext::line_survey() {
  if (!line_survey_) line_survey_ = collinear_share(problem_, nearest()) >= kLineSurveyShare;
  return *line_survey_;
}

const AscentResult& SolveContext::ascent() {
  if (!ascent_) {
    AscentOptions options;
    options.time_limit_s = ascent_time_limit_s_;
    ascent_ = held_karp_ascent(problem_, candidate_graph(), options);
  }
  return *ascent_;
}

const std::vector<std::vector<int>>& SolveContext::alpha_candidates() {
  if (alpha_) return *alpha_;
  alpha_ = alpha_nearest(problem_, candidate_graph(), ascent(), line_survey() ? kLineSurveyAlphaCandidates : kAlphaCandidates);
  if (problem_.has_dummy()) {
    // every site may become the free end: with the dummy among its candidates, LK can end the
    // route at any site in one move (measured: 0.19 % -> 0.09 % on ity_500 open, 0.17 % -> 0.07 %
    // on ity_1000 open at equal time). Each such move flips an arbitrary stretch of the tour, so
    // above 3000 sites (41 s instead of 24 s at 10 000) the dummy keeps its alpha-nearest only
    const int d = problem_.sites();
    if (d > kDummyEverywhereMaxSites) return *alpha_;
    for (int i = 0; i < d; ++i) {
      auto& l = (*alpha_)[i];
      if (std::find(l.begin(), l.end(), d) == l.end()) l.push_back(d);
    }
  }
  return *alpha_;
}

const SubtourBoundResult& SolveContext::subtour(const std::vector<int>& tour) {
  if (subtour_) return *subtour_;
  const std::vector<int> start = tour.empty() ? global_cheapest_arc(problem_, *this) : tour;
  SubtourBoundOptions options;
  options.time_limit_s = subtour_time_limit_s_;
  subtour_ = subtour_bound(problem_, candidate_graph(), start, options);
  return *subtour_;
}

RouteBound best_route_bound(SolveContext& context, const std::vector<int>& tour, bool use_lp) {
  const Problem& problem = context.problem();
  RouteBound b{route_lower_bound(problem, context.ascent()), "one_tree_ascent"};
  if (!use_lp || problem.size() < 5 || problem.size() > kSubtourBoundMaxNodes) return b;
  const SubtourBoundResult& lp = context.subtour(tour);
  if (lp.bound > b.value) b = {lp.bound, "subtour_lp"};
  return b;
}

}  // namespace romie::planner
