// romie run SCENARIO: run a mission headlessly into its run directory; exit 1 if not completed.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "sim/mission/scenario.h"
#include "sim/report/progress.h"
#include "sim/report/run_directory.h"
#include "tools/cli_options.h"

namespace romie::tools {

namespace {

struct RunArgs {
  std::string scenario, out;
  std::optional<std::uint64_t> seed;
  bool no_render = false;
};

int run_scenario(const RunArgs& a) {
  const sim::Scenario scenario = sim::load_scenario(a.scenario);
  const std::uint64_t seed = a.seed.value_or(scenario.seed);
  const std::string out = a.out.empty() ? "out/" + scenario.name : a.out;
  sim::ProgressLine progress("romie run " + scenario.name, stderr);
  std::vector<sim::RunObserver*> observers;
  if (isatty(STDERR_FILENO)) observers.push_back(&progress);
  const sim::RunRecord run = sim::run_to_directory(scenario, seed, out, observers);
  progress.finish();
  if (!a.no_render) std::cerr << "romie run: no renderer yet (OSMesa frames come with a later issue); no frames written\n";
  std::cout << run.metrics.to_json().dump() << std::endl;
  return run.completed ? 0 : 1;
}

}  // namespace

Command add_run_command(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* r = app.add_subcommand("run", "run a mission scenario headlessly; writes metrics.json, events.jsonl, trajectory.csv, route.geojson");
  r->add_option("SCENARIO", a->scenario, "scenario file (scenarios/*.yaml)")->required();
  r->add_option("--out", a->out, "run directory (default: out/<scenario name>)");
  r->add_option("--seed", a->seed, "random seed (default: the scenario's)")->check(kSeed);
  r->add_flag("--no-render", a->no_render, "write no rendered frames");
  return {r, [a] { return run_scenario(*a); }};
}

}  // namespace romie::tools
