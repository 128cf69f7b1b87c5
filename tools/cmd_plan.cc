// romie plan SITES: order the sites and print the answer (one JSON object).
#include <iostream>
#include <limits>
#include <memory>

#include "common/input_error.h"
#include "planner/plan.h"
#include "planner/site_grid.h"
#include "planner/sites.h"
#include "common/atomic_file.h"
#include "sim/report/run_directory.h"
#include "tools/cli_options.h"
#include "tools/plan_output.h"

namespace romie::tools {

namespace {

struct PlanArgs {
  std::string sites, solver, objective = "closed", metric = "geodesic", out;
  int start = 0, end = -1;
  double time_limit = std::numeric_limits<double>::infinity();
  std::uint64_t seed = 1;
  long effort = 0;
  int threads = 0;
  bool no_bound = false;
  std::string bound = "best";
  LearningArgs learning;
  double grid = 0, grid_orientation = 0;  // > 0: SITES is a field polygon to grid at this spacing
  std::vector<std::string> keep_outs;
  std::string sites_out;
};

// SITES as a site file, or (--grid) the grid sites of the field polygon it holds
planner::SiteSet sites_of(const PlanArgs& a) {
  if (a.grid <= 0) {
    if (!a.keep_outs.empty()) throw InputError("--keep-out", 0, "goes with --grid (a field polygon to grid)");
    if (a.sites_out.size()) throw InputError("--sites-out", 0, "goes with --grid (a field polygon to grid)");
    return planner::load_sites(a.sites);
  }
  const std::vector<planner::FieldPolygon> fields = planner::load_polygons_geojson(a.sites);
  if (fields.size() != 1)
    throw InputError(a.sites, 0, "holds " + std::to_string(fields.size()) + " polygons; the field is one (give the others with --keep-out)");
  std::vector<planner::FieldPolygon> outs;
  for (const std::string& k : a.keep_outs)
    for (const planner::FieldPolygon& p : planner::load_polygons_geojson(k)) outs.push_back(p);
  const planner::SiteSet sites = planner::grid_sites(fields[0], outs, {a.grid, a.grid_orientation});
  if (!a.sites_out.empty()) write_file_atomically(a.sites_out, sim::sites_csv(sites), "--sites-out");
  return sites;
}

int run_plan(const PlanArgs& a) {
  check_budget(a.time_limit, a.effort);
  const planner::SiteSet sites = sites_of(a);
  if (!a.out.empty()) check_plan_output(a.out, sites.geographic());
  for (const auto& [x, y] : sites.duplicates)
    std::cerr << "romie plan: warning: " << a.sites << ":" << sites.line[y] << ": site " << y
              << " repeats site " << x << " (line " << sites.line[x] << ")\n";
  planner::PlanRequest req;
  req.solver = a.solver;
  req.spec.objective = planner::parse_objective(a.objective);
  req.spec.metric = sites.geographic() ? planner::parse_metric(a.metric) : planner::Metric::Planar;
  if (!sites.geographic() && a.metric == "deg1e5") throw InputError("--metric", 0, "deg1e5 needs lat,lon sites");
  req.spec.start = a.start;
  req.spec.end = a.end;
  req.options.seed = a.seed;
  req.options.time_limit_s = a.time_limit;
  req.options.effort = a.effort;
  req.options.threads = threads_to_use(a.threads);
  req.options.learning = a.learning.params();
  if (a.learning.given() && !planner::is_q_learner(a.solver)) {
    const planner::SolverInfo* info = a.solver.empty() ? nullptr : planner::find_solver(a.solver);
    if (info || a.solver.empty())
      throw InputError(a.learning.option(), 0,
                       "the Q-learners' setting applies to Q_LEARNING and DOUBLE_Q_LEARNING, not " + (info ? info->name : "the default solver"));
  }
  req.lower_bound = !a.no_bound;
  if (a.bound != "best" && a.bound != "ascent") throw InputError("--bound", 0, "must be best or ascent, not '" + a.bound + "'");
  req.lp_bound = a.bound == "best";
  const planner::PlanResult r = planner::plan(sites, req);
  const nlohmann::json answer = plan_to_json(r, sites, a.seed);
  if (!a.out.empty()) write_plan(a.out, r, sites, answer);
  std::cout << answer.dump() << std::endl;
  return 0;
}

}  // namespace

Command add_plan_command(CLI::App& app) {
  auto a = std::make_shared<PlanArgs>();
  CLI::App* p = app.add_subcommand("plan", "order the sampling sites (a travelling-salesman problem)");
  p->add_option("SITES", a->sites, "CSV with lat,lon (or x,y metres) header, GeoJSON Points, or (with --grid) a GeoJSON field Polygon")->required();
  p->add_option("--solver", a->solver, "solver name or alias (romie solvers lists them); default ITERATED_LIN_KERNIGHAN");
  p->add_option("--objective", a->objective, "closed | open | path")->capture_default_str();
  p->add_option("--start", a->start, "start site index (0-based)")->capture_default_str();
  p->add_option("--end", a->end, "end site index, for --objective path");
  p->add_option("--metric", a->metric, "geodesic | deg1e5 (the study's Q-learning unit)")->capture_default_str();
  p->add_option("--time-limit", a->time_limit,
                "wall-clock cap in seconds (metaheuristics and Q-learning: 150 by default; the default solver: none, its budget is kicks)")
      ->check(kFinite);
  p->add_option("--seed", a->seed, "random seed")->capture_default_str()->check(kSeed);
  p->add_option("--effort", a->effort, "solver effort: kicks, moves, penalty rounds or episodes (0: default)");
  p->add_option("--threads", a->threads,
                "threads for the default solver's racing trials (0: every core this process may use); the route is the same for any number "
                "unless --time-limit binds")
      ->capture_default_str();
  p->add_option("--out", a->out, "also write the answer: .json, .csv waypoints or .geojson LineString");
  p->add_flag("--no-bound", a->no_bound, "skip the Held-Karp lower bound");
  add_learning_options(p, a->learning);
  p->add_option("--grid", a->grid, "SITES is a GeoJSON field Polygon: plan the sites of a grid of this spacing (m) inside it")->check(kFinite);
  p->add_option("--grid-orientation", a->grid_orientation, "with --grid: the rows' direction, degrees counter-clockwise from east")->check(kFinite);
  p->add_option("--keep-out", a->keep_outs, "with --grid: a GeoJSON file of polygons to leave out (repeatable)");
  p->add_option("--sites-out", a->sites_out, "with --grid: write the generated sites here (CSV: id,lat,lon)");
  p->add_option("--bound", a->bound,
                "best: the linear programme's bound up to 2000 sites where it is higher (subtour and blossom cuts); "
                "ascent: the 1-tree ascent's only (faster)")
      ->capture_default_str();
  return {p, [a] { return run_plan(*a); }};
}

}  // namespace romie::tools
