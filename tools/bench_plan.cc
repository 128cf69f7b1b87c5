#include "tools/bench_plan.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "common/input_error.h"
#include "common/number_text.h"
#include "planner/plan.h"
#include "planner/sites.h"
#include "planner/src/solve_context.h"
#include "tools/csv_table.h"

namespace romie::tools {
namespace {

namespace fs = std::filesystem;

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / static_cast<double>(v.size());
}

double stddev_of(const std::vector<double>& v) {
  if (v.size() < 2) return 0;
  const double m = mean_of(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

// times to a tenth of a millisecond: the Q-learners' runs on 20-100 sites take 3-120 ms, and
// whole milliseconds hid changes of a quarter there
constexpr int kTimeDigits = 4;

}  // namespace

std::vector<BenchRow> run_bench(const BenchConfig& config) {
  std::vector<std::string> names = config.solvers;
  if (names.empty())
    for (const auto& s : planner::solvers()) names.push_back(s.name);
  for (const auto& n : names)
    if (!planner::find_solver(n)) throw InputError("--solvers", 0, "unknown solver '" + n + "'");
  // the default solver's times depend on it (its racing trials run side by side)
  std::cerr << "bench-plan: " << config.threads << " thread" << (config.threads == 1 ? "" : "s")
            << " for the default solver's racing trials\n";
  std::vector<BenchRow> rows;
  for (const auto& path : config.datasets) {
    const planner::SiteSet sites = planner::load_sites(path);
    const std::string stem = fs::path(path).stem().string();
    const std::string dir = fs::path(path).parent_path().string();
    // the default, beside the dataset, may be absent (the gap is then to the bound); one named may not
    const auto reference = config.reference.empty() ? read_table((fs::path(dir) / "reference.csv").string(), nullptr)
                                                    : read_table(config.reference, "--reference");
    const auto study = read_table((fs::path(dir) / "study_results.csv").string(), nullptr);
    for (const auto objective : config.objectives) {
      planner::PlanRequest base;
      base.spec.objective = objective;
      base.spec.metric = sites.geographic() ? config.metric : planner::Metric::Planar;
      // the bound once per dataset and objective
      const planner::Problem bound_problem(sites, base.spec);
      planner::SolveContext bound_context(bound_problem);
      const double lower_bound = planner::best_route_bound(bound_context, {}).value;
      std::optional<double> ref;
      bool ref_optimal = false;
      for (const auto& r : reference)
        if (r.count("dataset") && r.at("dataset") == stem && r.at("objective") == planner::to_string(objective) &&
            r.at("metric") == planner::to_string(base.spec.metric)) {
          ref = std::stod(r.at("best_length"));
          ref_optimal = r.at("proven_optimal") == "yes";
        }
      // the geodesic rows of reference.csv are the haversine optimum's tour measured on WGS84; a
      // tour proven optimal in haversine is optimal in geodesic only up to the two metrics' difference
      if (base.spec.metric == planner::Metric::Geodesic) ref_optimal = false;
      for (const auto& name : names) {
        const planner::SolverInfo* info = planner::find_solver(name);
        if (info->family == planner::SolverFamily::Exact && sites.size() > 21) continue;
        if (info->name == "BEST_INSERTION" && sites.size() > 2000) continue;
        BenchRow row;
        row.dataset = stem;
        row.solver = info->name;
        // a Q-learner's row names its setting unless it is the default, the study's text
        if (info->family == planner::SolverFamily::ReinforcementLearning && planner::describe(config.learning) != "study-text")
          row.solver += " (" + planner::describe(config.learning) + ")";
        row.objective = planner::to_string(objective);
        row.metric = planner::to_string(base.spec.metric);
        row.n = sites.size();
        row.reference = ref;
        row.reference_optimal = ref_optimal;
        row.lower_bound = lower_bound;
        std::vector<double> lengths, times;
        const int runs = info->stochastic ? config.repeats : 1;
        for (int k = 0; k < runs; ++k) {
          planner::PlanRequest req = base;
          req.solver = info->name;
          req.options.seed = config.seed + static_cast<std::uint64_t>(k);
          req.options.time_limit_s = config.time_limit_s;
          req.options.effort = config.effort;
          req.options.threads = config.threads;
          req.options.learning = config.learning;
          req.lower_bound = false;
          const auto r = planner::plan(sites, req);
          lengths.push_back(r.length);
          times.push_back(r.time_s);
          row.units = r.units;
        }
        row.runs = runs;
        row.mean = mean_of(lengths);
        row.stddev = stddev_of(lengths);
        row.best = *std::min_element(lengths.begin(), lengths.end());
        row.time_mean = mean_of(times);
        row.time_stddev = stddev_of(times);
        for (const auto& s : study)
          if (s.count("method") && s.at("method") == info->name && s.at("dataset") == stem && !s.at("tour_length").empty()) {
            row.study = std::stod(s.at("tour_length"));
            row.study_basis = s.at("objective") + ", " + s.at("units");
          }
        std::cerr << "bench-plan: " << stem << " " << row.objective << " " << row.solver << " " << fixed(row.mean, 1)
                  << " " << row.units << " in " << fixed(row.time_mean, kTimeDigits) << " s\n";
        rows.push_back(row);
      }
    }
  }
  return rows;
}

std::string bench_markdown(const std::vector<BenchRow>& rows) {
  std::ostringstream o;
  o << "| dataset | n | objective | metric | solver | runs | length (mean) | std | best | gap to ref % | ref | gap to bound % | time s (mean) | time std | study (its objective, units) |\n";
  o << "|---|---:|---|---|---|---:|---:|---:|---:|---:|---|---:|---:|---:|---|\n";
  for (const auto& r : rows) {
    const double ref = r.reference ? *r.reference : r.lower_bound;
    o << "| " << r.dataset << " | " << r.n << " | " << r.objective << " | " << r.metric << " | " << r.solver << " | "
      << r.runs << " | " << fixed(r.mean, 1) << " | " << fixed(r.stddev, 1) << " | " << fixed(r.best, 1) << " | "
      << (r.reference ? fixed(100 * (r.mean - ref) / ref, 3) : "") << " | "
      << (r.reference ? (r.reference_optimal ? "optimal " : "best known ") + fixed(*r.reference, 1) : std::string("—"))
      << " | " << fixed(100 * (r.mean - r.lower_bound) / r.lower_bound, 3) << " | " << fixed(r.time_mean, kTimeDigits) << " | "
      << fixed(r.time_stddev, kTimeDigits) << " | "
      << (r.study ? fixed(*r.study, 1) + " (" + r.study_basis + ")" : std::string("")) << " |\n";
  }
  return o.str();
}

}  // namespace romie::tools
