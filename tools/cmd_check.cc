// romie check SCENARIO|DIR...: the CI gate. Runs each scenario as its own `romie run` process, up
// to --jobs at once, judges its expectations from the run directory it wrote, prints a line per
// scenario and `N passed, M failed`, and writes check.json (and --junit FILE). --repeat N runs
// each N times and fails it when their records differ; --shard I/N runs a slice of the list;
// --list prints the list (--json for a CI matrix); --set KEY=VALUE sets a key over every scenario. Exit: 0 passed, 1 failed, 2 bad input, 3 crashed.

#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "common/version.h"
#include "sim/mission/scenario.h"
#include "sim/report/junit.h"
#include "sim/report/suite_report.h"
#include "tools/check_file.h"
#include "tools/cli_options.h"
#include "tools/scenario_list.h"
#include "tools/suite_runner.h"

namespace romie::tools {

namespace {

namespace fs = std::filesystem;

struct CheckArgs {
  std::vector<std::string> scenarios, sets;
  std::string junit, out = "out/check", shard = "1/1";
  int jobs = 0, repeat = 1;
  bool list = false, json = false, render = false;
};

int print_list(const std::vector<ListedScenario>& list, bool json) {
  if (json) {
    nlohmann::json j = nlohmann::json::array();
    for (const ListedScenario& s : list) j.push_back({{"index", s.index}, {"name", s.name}, {"path", s.path}});
    std::cout << j.dump() << std::endl;
  } else {
    for (const ListedScenario& s : list) std::cout << s.name << "\t" << s.path << "\n";
  }
  return 0;
}

int run_check(const CheckArgs& a) {
  std::vector<ListedScenario> whole = scenario_list(a.scenarios);
  // keys set over every scenario (physics.robot_model=raycast: the suite on the other model)
  std::vector<sim::ScenarioOverride> overrides;
  for (const std::string& kv : a.sets) overrides.push_back(sim::parse_override(kv, "--set"));
  for (ListedScenario& s : whole) {
    if (overrides.empty() || !s.load_error.empty()) continue;
    sim::load_scenario(s.path, overrides);  // a key that does not fit a scenario is an error now, not in a child
    s.sets = a.sets;
  }
  const Shard shard = parse_shard(a.shard);
  const std::vector<ListedScenario> list = in_shard(whole, shard);
  if (a.json && !a.list) throw InputError("--json", 0, "goes with --list");
  if (a.list) return print_list(list, a.json);
  if (a.repeat < 1 || a.repeat > 10) throw InputError("--repeat", 0, "must be 1 to 10");
  check_out_folder(a.out);

  std::vector<sim::ScenarioResult> results = run_suite(list, {a.out, a.jobs, a.repeat, a.render});

  CheckFile file{version(), a.shard, whole, results, "", "", {}};
  write_check_file(a.out, file);
  write_file_atomically(a.out + "/report.html", sim::suite_report_html(results, version(), a.out), "--out");
  write_file_atomically(a.out + "/summary.md", sim::suite_summary_markdown(results, version()), "--out");
  if (!a.junit.empty()) write_file_atomically(a.junit, sim::junit_xml(results, version()), "--junit");
  std::cout << sim::totals_line(results) << std::endl;
  return sim::exit_code(results);
}

}  // namespace

Command add_check_command(CLI::App& app) {
  auto a = std::make_shared<CheckArgs>();
  CLI::App* c = app.add_subcommand("check", "run scenarios as a CI gate: judge their expectations, print a line each and N passed, M failed");
  c->add_option("SCENARIO", a->scenarios, "scenario files, or folders of them (their *.yaml, by name)")->required();
  c->add_option("--out", a->out, "folder for the run directories and check.json (default: out/check)");
  c->add_option("--set", a->sets, "set a scenario key over every scenario, as romie run --set KEY=VALUE; repeatable");
  c->add_option("--junit", a->junit, "write JUnit XML here: a testsuite per scenario, a testcase per expectation");
  c->add_option("--jobs", a->jobs, "scenarios at once (default 0: every core this process may use)")->check(CLI::Range(0, 256));
  c->add_option("--shard", a->shard, "run the I-th of N slices of the list (1-based, such as 2/4)");
  c->add_option("--repeat", a->repeat, "run each N times; its records must not differ (determinism)");
  c->add_flag("--render", a->render, "draw each run's frames and report too (by default the gate runs physics only)");
  c->add_flag("--list", a->list, "print the scenario list (of the shard) and run nothing");
  c->add_flag("--json", a->json, "with --list: as a JSON array, for a CI matrix");
  return {c, [a] { return run_check(*a); }};
}

}  // namespace romie::tools
