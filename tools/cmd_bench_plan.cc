// romie bench-plan DATASET...: every solver asked for on every set, as a Markdown table.
#include <algorithm>
#include <iostream>
#include <memory>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "planner/plan.h"
#include "tools/bench_plan.h"
#include "tools/cli_options.h"
#include "tools/plan_output.h"

namespace romie::tools {

namespace {

struct BenchArgs {
  std::vector<std::string> datasets;
  std::string solvers, objective = "closed", metric = "geodesic", markdown, reference;
  int repeats = 3;
  double time_limit = 10;
  std::uint64_t seed = 1;
  long effort = 0;
  int threads = 0;
  LearningArgs learning;
};

// "ILK,GLS,,QL" -> {ILK, GLS, QL}
std::vector<std::string> split_names(const std::string& list) {
  std::vector<std::string> names;
  std::string cell;
  for (char ch : list + ",") {
    if (ch != ',') {
      cell += ch;
      continue;
    }
    if (!cell.empty()) names.push_back(cell);
    cell.clear();
  }
  return names;
}

int run_bench_plan(const BenchArgs& a) {
  BenchConfig c;
  c.datasets = a.datasets;
  c.solvers = split_names(a.solvers);
  if (!a.solvers.empty() && c.solvers.empty()) throw InputError("--solvers", 0, "names no solver: '" + a.solvers + "'");
  if (!a.markdown.empty()) check_output_folder(a.markdown, "--markdown");
  c.objectives.clear();
  if (a.objective == "both") c.objectives = {planner::Objective::Closed, planner::Objective::Open};
  else c.objectives = {planner::parse_objective(a.objective)};
  c.metric = planner::parse_metric(a.metric);
  if (a.repeats < 1) throw InputError("--repeats", 0, "must be at least 1");
  check_budget(a.time_limit, a.effort);
  c.repeats = a.repeats;
  c.time_limit_s = a.time_limit;
  c.seed = a.seed;
  c.effort = a.effort;
  c.threads = threads_to_use(a.threads);
  c.learning = a.learning.params();
  if (a.learning.given() && !c.solvers.empty() && std::none_of(c.solvers.begin(), c.solvers.end(), planner::is_q_learner))
    throw InputError(a.learning.option(), 0, "the Q-learners' setting needs Q_LEARNING or DOUBLE_Q_LEARNING among --solvers");
  c.reference = a.reference;
  const auto rows = run_bench(c);
  const std::string table = bench_markdown(rows);
  if (!a.markdown.empty()) write_file_atomically(a.markdown, table, "--markdown");
  std::cout << table;
  return 0;
}

}  // namespace

Command add_bench_plan_command(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* b = app.add_subcommand("bench-plan", "benchmark solvers on site sets (prints a Markdown table)");
  b->add_option("DATASET", a->datasets, "site files")->required();
  b->add_option("--solvers", a->solvers, "comma-separated solver names (default: all)");
  b->add_option("--objective", a->objective, "closed | open | path | both")->capture_default_str();
  b->add_option("--metric", a->metric, "geodesic | deg1e5")->capture_default_str();
  b->add_option("--repeats", a->repeats, "runs of each seeded solver")->capture_default_str();
  b->add_option("--time-limit", a->time_limit,
                "wall-clock seconds per run for the solvers that iterate: metaheuristics, Q-learning and the default solver (its ascent and kicks)")
      ->capture_default_str()
      ->check(kFinite);
  b->add_option("--seed", a->seed, "first seed")->capture_default_str()->check(kSeed);
  b->add_option("--effort", a->effort, "solver effort for every run (0: each solver's default)");
  b->add_option("--threads", a->threads, "threads for the default solver's racing trials (0: every core this process may use)")->capture_default_str();
  b->add_option("--reference", a->reference, "reference.csv (default: beside each dataset)");
  b->add_option("--markdown", a->markdown, "also write the table to this file");
  add_learning_options(b, a->learning);
  return {b, [a] { return run_bench_plan(*a); }};
}

}  // namespace romie::tools
