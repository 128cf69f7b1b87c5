#include "planner/plan.h"
#include "planner/src/solve_context.h"

#include <cmath>
#include <stdexcept>

#include "common/input_error.h"
#include "planner/request_error.h"
#include "planner/src/learning/q_learning.h"

namespace romie::planner {

const char* to_string(SolveStatus s) {
  switch (s) {
    case SolveStatus::Optimal: return "optimal";
    case SolveStatus::Completed: return "completed";
    case SolveStatus::TimeLimit: return "time_limit";
  }
  return "unknown";
}

PlanResult plan(const SiteSet& sites, const PlanRequest& request) {
  const SolverInfo* solver = request.solver.empty() ? &default_solver() : find_solver(request.solver);
  if (!solver) throw RequestError("solver", "unknown solver '" + request.solver + "' (see romie solvers)");
  const bool learner = solver->family == SolverFamily::ReinforcementLearning;
  if (learner) check_learning_params(request.options.learning);
  const Problem problem(sites, request.spec);
  SolveContext context(problem);

  SolveOptions options = request.options;
  const bool iterative = solver->family == SolverFamily::Metaheuristic || solver->family == SolverFamily::ReinforcementLearning;
  if (iterative && !std::isfinite(options.time_limit_s)) options.time_limit_s = kDefaultIterativeTimeLimitS;
  const Deadline clock(1e300);
  SolveResult r = solver->solve(problem, options, context);
  PlanResult out;
  out.time_s = clock.elapsed();
  out.time_limit_s = options.time_limit_s;
  out.threads = options.threads;
  out.status = r.stopped_by_time_limit ? SolveStatus::TimeLimit : SolveStatus::Completed;
  if (!is_valid_tour(problem, r.tour)) throw std::logic_error(solver->name + " returned an invalid tour");

  out.solver = solver->name;
  out.objective = problem.objective();
  out.metric = problem.metric();
  out.units = problem.units();
  out.n = problem.sites();
  out.start = problem.start();
  out.end = problem.end();
  out.order = problem.order_from_tour(r.tour);
  out.length = problem.route_length(out.order);
  out.proven_optimal = r.proven_optimal;
  out.iterations = r.iterations;
  out.duplicates = sites.duplicates;
  if (learner) {
    out.learning = options.learning;
    out.learning->episodes = training_episodes(options, options.learning, problem.sites(), solver->name == "DOUBLE_Q_LEARNING" ? 2 : 1);
  }
  if (out.proven_optimal) {
    out.lower_bound = out.length;
    out.bound_method = "proven_by_solver";
  } else if (request.lower_bound) {
    const Deadline bound_clock(1e300);
    const RouteBound bound = best_route_bound(context, r.tour, request.lp_bound);
    out.lower_bound = std::min(bound.value, out.length);
    out.bound_method = bound.method;
    // bound <= optimum <= length: a bound that meets the length proves the answer optimal (never
    // for geodesic lengths, whose bound is on the shorter chords)
    if (out.length <= bound.value * (1 + 1e-9)) out.proven_optimal = true;
    out.bound_time_s = bound_clock.elapsed();
  }
  if (out.proven_optimal) out.status = SolveStatus::Optimal;
  return out;
}

}  // namespace romie::planner
