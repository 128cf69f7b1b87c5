// `romie bench-plan`: solvers x datasets x objectives with repeats, every row on one objective and
// one metric, its gap measured to the best known length (reference.csv beside the dataset) or,
// when none is known, to the Held-Karp lower bound.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planner/learning_params.h"
#include "planner/problem.h"

namespace romie::tools {

struct BenchConfig {
  std::vector<std::string> datasets;
  std::vector<std::string> solvers;  // registry names or aliases; empty: all
  std::vector<planner::Objective> objectives{planner::Objective::Closed};
  planner::Metric metric = planner::Metric::Geodesic;
  int repeats = 3;                   // runs of each stochastic solver (deterministic ones run once)
  double time_limit_s = 10;          // per run, for the iterative solvers
  std::uint64_t seed = 1;
  long effort = 0;                   // solver effort for every run (0: each solver's default)
  int threads = 1;                   // for the default solver's racing trials
  std::string reference;             // reference.csv; empty: the one beside each dataset, if any
  planner::QLearningParams learning; // the Q-learners' setting (its name beside theirs unless study-text)
};

struct BenchRow {
  std::string dataset, solver, objective, metric, units;
  int n = 0, runs = 0;
  double mean = 0, stddev = 0, best = 0;
  double time_mean = 0, time_stddev = 0;
  std::optional<double> reference;   // best known length (same objective and metric)
  bool reference_optimal = false;
  double lower_bound = 0;
  std::optional<double> study;       // the study's number for this method and dataset (its own objective/units)
  std::string study_basis;
};

// runs the benchmark, printing a progress line per row to stderr
std::vector<BenchRow> run_bench(const BenchConfig& config);
// the rows as a Markdown table, the study's table shape
std::string bench_markdown(const std::vector<BenchRow>& rows);

}  // namespace romie::tools
