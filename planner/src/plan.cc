#include "planner/plan.h"
#include "planner/src/solve_context.h"

#include <algorithm>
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

namespace {

// the solver a request names (the default when it names none)
const SolverInfo& solver_of(const PlanRequest& request) {
  const SolverInfo* solver = request.solver.empty() ? &default_solver() : find_solver(request.solver);
  if (!solver) throw RequestError("solver", "unknown solver '" + request.solver + "' (see romie solvers)");
  return *solver;
}

PlanResult plan_distinct(const SiteSet& sites, const PlanRequest& request) {
  const SolverInfo* solver = &solver_of(request);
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

// sites at one place, as the solvers see them: each first occurrence stands for its repeats
struct Distinct {
  SiteSet sites;
  std::vector<std::vector<int>> group;  // per distinct site, the original sites it stands for
  std::vector<int> of;                  // per original site, its distinct site
};

// the distinct places; a path's end stays apart from its start's place (it must come last)
Distinct distinct_sites(const SiteSet& sites, const ProblemSpec& spec) {
  std::vector<int> first(sites.size());
  for (int i = 0; i < sites.size(); ++i) first[i] = i;
  for (const auto& [a, b] : sites.duplicates) first[b] = first[a];
  const int end = spec.objective == Objective::Path ? spec.end : -1;
  if (end >= 0 && first[end] == first[spec.start]) first[end] = end;
  Distinct d;
  d.sites.source = sites.source;
  d.sites.kind = sites.kind;
  d.of.assign(sites.size(), -1);
  for (int i = 0; i < sites.size(); ++i) {
    if (first[i] == i) {
      d.of[i] = d.sites.size();
      d.sites.a.push_back(sites.a[i]);
      d.sites.b.push_back(sites.b[i]);
      d.sites.line.push_back(sites.line.empty() ? 0 : sites.line[i]);
      d.group.emplace_back();
    } else {
      d.of[i] = d.of[first[i]];
    }
    d.group[d.of[i]].push_back(i);
  }
  return d;
}

}  // namespace

// Identical sites cost nothing to go between, so some tour visits each repeat right after its
// first: the solvers see each place once (SAVINGS on 2000 sites at one place took 16 s, its
// nearest lists all the same ten), and the repeats are put back after the place's first, the
// start's before and a path's end last.
PlanResult plan(const SiteSet& sites, const PlanRequest& request) {
  if (sites.duplicates.empty()) return plan_distinct(sites, request);
  const Problem full(sites, request.spec);  // checks the request against the sites as given
  const Distinct d = distinct_sites(sites, request.spec);
  PlanRequest reduced = request;
  reduced.spec.start = d.of[request.spec.start];
  if (request.spec.objective == Objective::Path) reduced.spec.end = d.of[request.spec.end];
  std::vector<int> order_distinct;
  PlanResult out;
  if (d.sites.size() >= 2) {
    out = plan_distinct(d.sites, reduced);
    order_distinct = out.order;
  } else {  // every site at one place: any order is a shortest one
    out.solver = solver_of(request).name;
    out.objective = full.objective();
    out.metric = full.metric();
    out.units = full.units();
    out.proven_optimal = true;
    out.status = SolveStatus::Optimal;
    order_distinct = {0};
  }
  const int start = request.spec.start, end = request.spec.objective == Objective::Path ? request.spec.end : -1;
  out.order.clear();
  for (int k : order_distinct) {
    std::vector<int> members = d.group[k];
    // the start first of its place, a path's end last of its
    std::stable_partition(members.begin(), members.end(), [&](int v) { return v == start; });
    std::stable_partition(members.begin(), members.end(), [&](int v) { return v != end; });
    out.order.insert(out.order.end(), members.begin(), members.end());
  }
  out.n = sites.size();
  out.start = start;
  out.end = end;
  out.length = full.route_length(out.order);
  if (out.lower_bound) out.lower_bound = std::min(*out.lower_bound, out.length);
  if (d.sites.size() < 2) out.lower_bound = out.length, out.bound_method = "proven_by_solver";
  out.duplicates = sites.duplicates;
  return out;
}

}  // namespace romie::planner
