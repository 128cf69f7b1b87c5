// romie run SCENARIO: run a mission headlessly into its run directory; exit 1 if not completed.
// --dry-run checks and places everything and says what would run, without running it.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "common/input_error.h"
#include "sim/mission/scenario.h"
#include "sim/render/gl_context.h"
#include "sim/mission/site_checks.h"
#include "sim/report/progress.h"
#include "sim/report/run_directory.h"
#include "tools/cli_options.h"

namespace romie::tools {

namespace {

struct RunArgs {
  std::string scenario, out, gl;
  std::optional<std::uint64_t> seed;
  std::vector<std::string> sets;
  bool no_render = false, quiet = false, dry_run = false;
};

int dry_run(const sim::Scenario& scenario, std::uint64_t seed, const std::string& out,
            const std::vector<sim::SiteConflict>& conflicts, const std::vector<sim::Obstacle>& obstacles) {
  nlohmann::json plan = {{"scenario", scenario.name}, {"seed", seed},  {"out", out},
                         {"sites", scenario.sites_xy.size()}, {"obstacles", obstacles.size()},
                         {"solver", scenario.mission.solver.empty() ? "default" : scenario.mission.solver},
                         {"robot_model", robot::model_name(scenario.physics.robot_model)},
                         {"objective", planner::to_string(scenario.mission.objective)},
                         {"sites_against_obstacles", conflicts.size()}};
  nlohmann::json inputs = nlohmann::json::array();
  for (const sim::InputFile& f : scenario.inputs) inputs.push_back({{"role", f.role}, {"path", f.path}, {"sha256", f.sha256}});
  plan["inputs"] = inputs;
  std::cout << plan.dump(2) << std::endl;
  return 0;
}

// the GL backend for the frames: --gl, or the first this build has; "" with --no-render. A build
// without any says so (asked for one by name, it is an error: never a silent fallback)
std::string gl_backend(const RunArgs& a) {
  if (a.no_render) {
    if (!a.gl.empty()) throw InputError("--gl", 0, "goes without --no-render");
    return "";
  }
  const std::vector<std::string> have = sim::gl_backends();
  if (!a.gl.empty()) {
    if (std::find(have.begin(), have.end(), a.gl) == have.end())
      throw InputError("--gl", 0, "this build has no " + a.gl + " backend (it has: " + (have.empty() ? "none" : joined(have)) + ")");
    return a.gl;
  }
  if (have.empty()) {
    std::cerr << "romie run: this build has no GL backend (OSMesa or EGL were not found when it was configured); no frames\n";
    return "";
  }
  return have.front();
}

int run_scenario(const RunArgs& a) {
  // from the start: a stop while the scenario loads still ends in a record
  const std::atomic<bool>& interrupted = catch_stop_signals();
  std::vector<sim::ScenarioOverride> overrides;
  for (const std::string& kv : a.sets) overrides.push_back(sim::parse_override(kv));
  const sim::Scenario scenario = sim::load_scenario(a.scenario, overrides);
  const std::uint64_t seed = a.seed.value_or(scenario.seed);
  const std::string out = a.out.empty() ? "out/" + scenario.name : a.out;
  sim::check_run_directory(out);
  const std::vector<sim::Obstacle> obstacles = sim::place_obstacles(scenario.world, sim::keep_out_points(scenario.world, scenario.sites_xy));
  const std::vector<sim::SiteConflict> conflicts = sim::sites_against_obstacles(scenario, obstacles);
  if (!a.quiet)
    for (const sim::SiteConflict& c : conflicts) std::cerr << "romie run: warning: " << c.message << "\n";
  if (a.dry_run) return dry_run(scenario, seed, out, conflicts, obstacles);
  const bool terminal = isatty(STDERR_FILENO);
  sim::ProgressLine progress("romie run " + scenario.name, stderr, terminal);
  std::vector<sim::RunObserver*> observers;
  if (!a.quiet) observers.push_back(&progress);
  const sim::RunRecord run = sim::run_to_directory(scenario, seed, out, observers, "--out", &interrupted, gl_backend(a));
  progress.finish();
  // a scenario with expectations passes or fails by them (a capped run may be what it expects);
  // one without, by whether the mission completed
  for (const sim::Verdict& v : run.metrics.verdicts)
    std::cerr << "romie run: " << sim::verdict_line(v) << "\n";
  std::cout << run.metrics.to_json().dump() << std::endl;
  if (!scenario.expectations.empty()) return run.metrics.expectations_met() ? 0 : 1;
  return run.completed ? 0 : 1;
}

}  // namespace

Command add_run_command(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* r = app.add_subcommand("run", "run a mission scenario headlessly into its run directory (formats in docs/run-directory.md)");
  r->add_option("SCENARIO", a->scenario, "scenario file (scenarios/*.yaml)")->required();
  r->add_option("--out", a->out, "run directory (default: out/<scenario name>); an earlier run there is replaced");
  r->add_option("--seed", a->seed, "random seed (default: the scenario's)")->check(kSeed);
  r->add_option("--set", a->sets, "set a scenario key over the file: KEY=VALUE, KEY dotted (mission.max_speed_mps=0.8); repeatable");
  r->add_flag("--no-render", a->no_render, "write no rendered frames");
  r->add_option("--gl", a->gl, "GL backend for the frames: osmesa (the default) or egl (Mesa's surfaceless EGL)")->check(CLI::IsMember({"osmesa", "egl"}));
  r->add_flag("--quiet", a->quiet, "no progress and no warnings on stderr");
  r->add_flag("--dry-run", a->dry_run, "check the scenario, place the obstacles, report sites against them, print what would run");
  return {r, [a] { return run_scenario(*a); }};
}

}  // namespace romie::tools
