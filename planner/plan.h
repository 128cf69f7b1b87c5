// One planning request from sites to an answer: the entry point `romie plan` and the simulator use.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planner/problem.h"
#include "planner/solver.h"

namespace romie::planner {

// the wall-clock cap a metaheuristic or learner gets when the request sets none: their default
// budgets are deterministic counts that finish well inside it up to 1000 sites (the longest,
// double Q-learning on ity_1000, in about 60 s), and it keeps a tabu search on 10 000 sites
// (85 ms an iteration, 200 000 iterations) from running 5 hours
constexpr double kDefaultIterativeTimeLimitS = 150.0;

struct PlanRequest {
  ProblemSpec spec;
  std::string solver;  // empty: the default solver
  SolveOptions options;
  bool lower_bound = true;  // also compute the Held-Karp bound (reused from the solver when it ran one)
  bool lp_bound = true;     // let the bound be the linear programme's where it is stronger (subtour_bound.h)
};

// how a solve ended (OMPL's PlannerStatus, for a tour)
enum class SolveStatus {
  Optimal,    // proven optimal: by the solver (exact, a 1-tree that is a tour) or by meeting the bound
  Completed,  // the solver's own budget (kicks, moves, rounds, episodes) or construction ran to its end
  TimeLimit,  // its wall-clock cap ended it first: the answer depends on the machine
};
const char* to_string(SolveStatus s);  // "optimal", "completed", "time_limit"

struct PlanResult {
  std::string solver;
  Objective objective = Objective::Closed;
  Metric metric = Metric::Geodesic;
  std::string units;
  int n = 0;
  int start = 0;
  int end = -1;
  std::vector<int> order;  // site indices, start first (and the path end last)
  double length = 0;       // in the metric (exact geodesic metres for geodesic)
  std::optional<double> lower_bound;
  std::string bound_method;  // how lower_bound was proven (subtour_bound.h); empty without one
  bool proven_optimal = false;
  long iterations = 0;
  double time_s = 0;        // the solver's wall time
  double bound_time_s = 0;  // extra wall time the bound took
  double time_limit_s = 0;  // the wall-clock cap the solver ran under (infinity: none)
  int threads = 1;          // the threads it could use
  SolveStatus status = SolveStatus::Completed;
  bool hit_time_limit() const { return status == SolveStatus::TimeLimit; }
  std::vector<std::pair<int, int>> duplicates;
  // a Q-learner's setting, its episodes those it was to train (effort, the setting's or the default)
  std::optional<QLearningParams> learning;
};

// throws InputError for an unknown solver, a spec that does not fit the sites, or a learner's
// hyper-parameter out of range (check_learning_params)
PlanResult plan(const SiteSet& sites, const PlanRequest& request);

}  // namespace romie::planner
