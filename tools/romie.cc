// The `romie` command line: the contract scripts and CI rely on (see DESIGN.md).
// Exit codes: 0 success; 1 the mission failed or an expectation did not hold; 2 bad input or
// usage; 3 internal error.
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <iostream>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "planner/plan.h"
#include "planner/sites.h"
#include "robot/robot_description.h"
#include "sim/world_description.h"
#include "tools/bench_physics.h"
#include "tools/bench_plan.h"
#include "tools/plan_output.h"
#include "tools/run_output.h"
#include "tools/world_summary.h"
#include "sim/mission.h"
#include "sim/scenario.h"

namespace {

using namespace romie;

constexpr int kBadInput = 2;
constexpr int kInternal = 3;

// a Q-learner's setting by name, then any hyper-parameter given alone on top of it
struct LearningArgs {
  std::string setting = "study-text";
  std::optional<double> alpha, gamma, epsilon, epsilon_decay, epsilon_min;
  bool given() const { return !option().empty(); }
  // the first of these options given, for the message when no learner is to use them
  std::string option() const {
    if (setting != "study-text") return "--rl-params";
    if (alpha) return "--alpha";
    if (gamma) return "--gamma";
    if (epsilon) return "--epsilon";
    if (epsilon_decay) return "--epsilon-decay";
    if (epsilon_min) return "--epsilon-min";
    return "";
  }
  planner::QLearningParams params() const {
    planner::QLearningParams p = planner::learning_setting(setting);
    if (alpha) p.alpha = *alpha;
    if (gamma) p.gamma = *gamma;
    if (epsilon) p.epsilon = *epsilon;
    if (epsilon_decay) p.epsilon_decay = *epsilon_decay;
    if (epsilon_min) p.epsilon_min = *epsilon_min;
    planner::check_learning_params(p);
    return p;
  }
};

void add_learning_options(CLI::App* app, LearningArgs& l, const CLI::Validator& finite) {
  app->add_option("--rl-params", l.setting,
                  "Q-learners' setting: study-text (alpha 0.01, gamma 0.95, epsilon 0.99, decay 0.995, the study's text) or "
                  "study-code (alpha 0.9, gamma 0.95, epsilon 0.7, decay 0.999, 2000 episodes, its published code)")
      ->capture_default_str();
  app->add_option("--alpha", l.alpha, "Q-learners' learning rate, in (0, 1] (overrides --rl-params)")->check(finite);
  app->add_option("--gamma", l.gamma, "Q-learners' discount, in [0, 1]")->check(finite);
  app->add_option("--epsilon", l.epsilon, "Q-learners' first exploration rate, in [0, 1]")->check(finite);
  app->add_option("--epsilon-decay", l.epsilon_decay, "factor on epsilon after every step, in (0, 1]")->check(finite);
  app->add_option("--epsilon-min", l.epsilon_min, "epsilon's floor, in [0, 1]")->check(finite);
}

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
};

// the budget options romie plan and romie bench-plan share
void check_budget(double time_limit, long effort) {
  if (!(time_limit > 0)) throw InputError("--time-limit", 0, "must be a positive number of seconds");
  if (effort < 0) throw InputError("--effort", 0, "must be 0 (the default) or more");
}

// --threads: 0 is every core this process may run on (taskset's affinity, not the machine's
// count, so a run pinned to one core races its trials on one thread)
int threads_to_use(int threads) {
  if (threads < 0) throw InputError("--threads", 0, "must be 0 (every core this process may use) or more");
  if (threads > 0) return threads;
  cpu_set_t cpus;
  CPU_ZERO(&cpus);
  if (sched_getaffinity(0, sizeof cpus, &cpus) != 0) return 1;
  return std::max(1, CPU_COUNT(&cpus));
}

// a number option's value must be finite: 1e400 parses as infinity, which the options' own checks
// would let through (and an unlimited time is the time limit's "not given")
const CLI::Validator kFinite(
    [](std::string& v) {
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      return end != v.c_str() && !std::isfinite(x) ? std::string("must be a finite number, got ") + v : std::string();
    },
    "FINITE");

// a seed is a whole number from 0 to 2^64 - 1: the unsigned parse would wrap "-1" round to
// 2^64 - 1, and clamp larger numbers to it
const CLI::Validator kSeed(
    [](std::string& v) {
      if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos)
        return "must be a whole number, 0 or more, got " + v;
      errno = 0;
      std::strtoull(v.c_str(), nullptr, 10);
      return errno == ERANGE ? "must be at most 18446744073709551615, got " + v : std::string();
    },
    "SEED");

int run_plan(const PlanArgs& a) {
  check_budget(a.time_limit, a.effort);
  const planner::SiteSet sites = planner::load_sites(a.sites);
  if (!a.out.empty()) tools::check_plan_output(a.out, sites.geographic());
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
  if (a.learning.given()) {
    const planner::SolverInfo* info = a.solver.empty() ? nullptr : planner::find_solver(a.solver);
    if (info && info->family != planner::SolverFamily::ReinforcementLearning)
      throw InputError(a.learning.option(), 0, "the Q-learners' setting applies to Q_LEARNING and DOUBLE_Q_LEARNING, not " + info->name);
    if (!info && a.solver.empty())
      throw InputError(a.learning.option(), 0, "the Q-learners' setting applies to Q_LEARNING and DOUBLE_Q_LEARNING, not the default solver");
  }
  req.lower_bound = !a.no_bound;
  if (a.bound != "best" && a.bound != "ascent") throw InputError("--bound", 0, "must be best or ascent, not '" + a.bound + "'");
  req.lp_bound = a.bound == "best";
  const planner::PlanResult r = planner::plan(sites, req);
  const nlohmann::json answer = tools::plan_to_json(r, sites, a.seed);
  if (!a.out.empty()) tools::write_plan(a.out, r, sites, answer);
  std::cout << answer.dump() << std::endl;
  return 0;
}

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

int run_bench_plan(const BenchArgs& a) {
  tools::BenchConfig c;
  c.datasets = a.datasets;
  if (!a.solvers.empty()) {
    std::string cell;
    for (char ch : a.solvers + ",") {
      if (ch == ',') {
        if (!cell.empty()) c.solvers.push_back(cell);
        cell.clear();
      } else {
        cell += ch;
      }
    }
  }
  if (!a.solvers.empty() && c.solvers.empty()) throw InputError("--solvers", 0, "names no solver: '" + a.solvers + "'");
  if (!a.markdown.empty()) tools::check_output_folder(a.markdown, "--markdown");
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
  if (a.learning.given() && !c.solvers.empty() &&
      std::none_of(c.solvers.begin(), c.solvers.end(), [](const std::string& n) {
        const planner::SolverInfo* info = planner::find_solver(n);
        return info && info->family == planner::SolverFamily::ReinforcementLearning;
      }))
    throw InputError(a.learning.option(), 0, "the Q-learners' setting needs Q_LEARNING or DOUBLE_Q_LEARNING among --solvers");
  c.reference = a.reference;
  const auto rows = tools::run_bench(c);
  const std::string table = tools::bench_markdown(rows);
  if (!a.markdown.empty()) write_file_atomically(a.markdown, table, "--markdown");
  std::cout << table;
  return 0;
}

struct WorldArgs {
  std::string world, robot, sites;
};

int run_world(const WorldArgs& a) {
  const sim::WorldDescription world = sim::load_world(a.world);
  std::vector<Eigen::Vector2d> keep_out;
  if (world.start) keep_out.push_back(world.start->head<2>());
  if (!a.sites.empty()) {
    const auto sites = tools::sites_in_world(world, a.sites);
    keep_out.insert(keep_out.end(), sites.begin(), sites.end());
  }
  nlohmann::json answer = tools::describe_world(world, sim::place_obstacles(world, keep_out));
  if (!a.robot.empty()) answer["robot"] = tools::describe_robot(robot::load_robot(a.robot));
  std::cout << answer.dump(2) << std::endl;
  return 0;
}

int run_bench_physics(const tools::PhysicsBenchConfig& c) {
  // the cap keeps the step count a long (1e6 s is 1e12 steps at the smallest step)
  if (!(c.sim_seconds > 0 && c.sim_seconds <= 1e6))
    throw InputError("--seconds", 0, "must be a positive number of simulated seconds, at most 1e6");
  if (!(c.step_s >= 1e-6 && c.step_s <= 0.1)) throw InputError("--step", 0, "must be in [1e-6, 0.1] seconds");
  if (c.solver_iterations < 1) throw InputError("--solver-iterations", 0, "must be at least 1");
  std::cout << tools::run_physics_bench(c).dump(2) << std::endl;
  return 0;
}

struct RunArgs {
  std::string scenario, out;
  std::optional<std::uint64_t> seed;
  bool no_render = false;
};

int run_scenario(const RunArgs& a) {
  const sim::Scenario scenario = sim::load_scenario(a.scenario);
  const std::uint64_t seed = a.seed.value_or(scenario.seed);
  const std::string out = a.out.empty() ? "out/" + scenario.name : a.out;
  const bool tty = isatty(STDERR_FILENO);
  auto progress = [&](const sim::Progress& p) {
    std::fprintf(stderr, "\rromie run %s: sites %d/%d, simulated %.0f s, %.0fx real time   ", scenario.name.c_str(), p.done, p.total,
                 p.sim_time_s, p.wall_time_s > 0 ? p.sim_time_s / p.wall_time_s : 0.0);
    std::fflush(stderr);
  };
  const sim::RunRecord run = sim::run_mission(scenario, seed, tty ? std::function<void(const sim::Progress&)>(progress) : nullptr);
  if (tty) std::fprintf(stderr, "\n");
  tools::write_run(out, scenario, run);
  if (!a.no_render) std::cerr << "romie run: no renderer yet (OSMesa frames come with a later issue); no frames written\n";
  std::cout << run.metrics.dump() << std::endl;
  return run.completed ? 0 : 1;
}

int list_solvers() {
  for (const auto& s : planner::solvers()) {
    std::cout << s.name;
    for (const auto& al : s.aliases) std::cout << (&al == &s.aliases.front() ? " (" : ", ") << al;
    if (!s.aliases.empty()) std::cout << ")";
    std::cout << "  [" << planner::to_string(s.family) << (s.stochastic ? ", seeded" : "") << "] " << s.summary
              << (&s == &planner::default_solver() ? "  <- default" : "") << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"romie: the ROMIE sampling-robot testbed"};
  app.require_subcommand(1);

  PlanArgs plan;
  auto* p = app.add_subcommand("plan", "order the sampling sites (a travelling-salesman problem)");
  p->add_option("SITES", plan.sites, "CSV with lat,lon (or x,y metres) header, or GeoJSON Points")->required();
  p->add_option("--solver", plan.solver, "solver name or alias (romie solvers lists them); default ITERATED_LIN_KERNIGHAN");
  p->add_option("--objective", plan.objective, "closed | open | path")->capture_default_str();
  p->add_option("--start", plan.start, "start site index (0-based)")->capture_default_str();
  p->add_option("--end", plan.end, "end site index, for --objective path");
  p->add_option("--metric", plan.metric, "geodesic | deg1e5 (the study's Q-learning unit)")->capture_default_str();
  p->add_option("--time-limit", plan.time_limit, "wall-clock cap in seconds (metaheuristics and Q-learning: 150 by default; the default solver: none, its budget is kicks)")
      ->check(kFinite);
  p->add_option("--seed", plan.seed, "random seed")->capture_default_str()->check(kSeed);
  p->add_option("--effort", plan.effort, "solver effort: kicks, moves, penalty rounds or episodes (0: default)");
  p->add_option("--threads", plan.threads, "threads for the default solver's racing trials (0: every core this process may use); the route is the same for any number unless --time-limit binds")->capture_default_str();
  p->add_option("--out", plan.out, "also write the answer: .json, .csv waypoints or .geojson LineString");
  p->add_flag("--no-bound", plan.no_bound, "skip the Held-Karp lower bound");
  add_learning_options(p, plan.learning, kFinite);
  p->add_option("--bound", plan.bound,
                "best: the linear programme's bound up to 2000 sites where it is higher (subtour and blossom cuts); "
                "ascent: the 1-tree ascent's only (faster)")
      ->capture_default_str();

  BenchArgs bench;
  auto* b = app.add_subcommand("bench-plan", "benchmark solvers on site sets (prints a Markdown table)");
  b->add_option("DATASET", bench.datasets, "site files")->required();
  b->add_option("--solvers", bench.solvers, "comma-separated solver names (default: all)");
  b->add_option("--objective", bench.objective, "closed | open | path | both")->capture_default_str();
  b->add_option("--metric", bench.metric, "geodesic | deg1e5")->capture_default_str();
  b->add_option("--repeats", bench.repeats, "runs of each seeded solver")->capture_default_str();
  b->add_option("--time-limit", bench.time_limit, "wall-clock seconds per run for the solvers that iterate: metaheuristics, Q-learning and the default solver (its ascent and kicks)")->capture_default_str()->check(kFinite);
  b->add_option("--seed", bench.seed, "first seed")->capture_default_str()->check(kSeed);
  b->add_option("--effort", bench.effort, "solver effort for every run (0: each solver's default)");
  b->add_option("--threads", bench.threads, "threads for the default solver's racing trials (0: every core this process may use)")->capture_default_str();
  b->add_option("--reference", bench.reference, "reference.csv (default: beside each dataset)");
  b->add_option("--markdown", bench.markdown, "also write the table to this file");
  add_learning_options(b, bench.learning, kFinite);

  app.add_subcommand("solvers", "list the solvers and their aliases");

  WorldArgs world;
  auto* w = app.add_subcommand("world", "check a world file (and a robot) and describe them as JSON");
  w->add_option("WORLD", world.world, "world file (worlds/*.yaml)")->required();
  w->add_option("--robot", world.robot, "robot parameter file (e.g. robot/romie.yaml) to check too");
  w->add_option("--sites", world.sites, "sites whose keep-out the generated obstacles respect");

  RunArgs run;
  auto* r = app.add_subcommand("run", "run a mission scenario headlessly; writes metrics.json, events.jsonl, trajectory.csv, route.geojson");
  r->add_option("SCENARIO", run.scenario, "scenario file (scenarios/*.yaml)")->required();
  r->add_option("--out", run.out, "run directory (default: out/<scenario name>)");
  r->add_option("--seed", run.seed, "random seed (default: the scenario's)")->check(kSeed);
  r->add_flag("--no-render", run.no_render, "write no rendered frames");

  tools::PhysicsBenchConfig physics;
  auto* bp = app.add_subcommand("bench-physics", "physics steps per wall second, robot driving through a world (prints JSON)");
  bp->add_option("--world", physics.world, "world file")->capture_default_str();
  bp->add_option("--robot", physics.robot, "robot parameter file")->capture_default_str();
  bp->add_option("--seconds", physics.sim_seconds, "simulated seconds to drive")->capture_default_str();
  bp->add_option("--step", physics.step_s, "physics step (s)")->capture_default_str();
  bp->add_option("--solver-iterations", physics.solver_iterations, "Bullet solver iterations per step")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "romie: " << e.what() << "\n";
    return kBadInput;
  }
  try {
    if (*p) return run_plan(plan);
    if (*b) return run_bench_plan(bench);
    if (*w) return run_world(world);
    if (*r) return run_scenario(run);
    if (*bp) return run_bench_physics(physics);
    return list_solvers();
  } catch (const InputError& e) {
    std::cerr << "romie: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "romie: internal error: " << e.what() << "\n";
    return kInternal;
  }
}
