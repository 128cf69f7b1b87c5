// romie fidelity SCENARIO|DIR...: each scenario run on both robot models (the multibody, then the
// ray-cast wheels, as `romie run --set physics.robot_model=...` children into OUT/multibody and
// OUT/raycast), and judged by the fidelity oracle (tools/model_fidelity.h): a line each, then
// `N agree, M differ`, and OUT/fidelity.json. Exit: 0 all agree, 1 some differ, 2 bad input, 3 a
// run crashed.

#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "common/text_file.h"
#include "common/version.h"
#include "tools/cli_options.h"
#include "tools/model_fidelity.h"
#include "tools/scenario_list.h"
#include "tools/suite_runner.h"

namespace romie::tools {

namespace {

namespace fs = std::filesystem;

struct FidelityArgs {
  std::vector<std::string> scenarios;
  std::string out = "out/fidelity";
  int jobs = 0;
  double tolerance_pct = 2.0;
};

// the whole record: the per-site outcomes the oracle compares are not in a ScenarioResult
nlohmann::json read_metrics(const std::string& dir) {
  const std::string path = dir + "/metrics.json";
  const nlohmann::json m = nlohmann::json::parse(read_text_file(path), nullptr, false);
  if (!m.is_object()) throw InputError(path, 0, "not the metrics.json of a run");
  return m;
}

int run_fidelity(const FidelityArgs& a) {
  if (!(a.tolerance_pct >= 0 && a.tolerance_pct <= 100)) throw InputError("--tolerance-pct", 0, "must be a percentage in [0, 100]");
  const std::vector<ListedScenario> list = scenario_list(a.scenarios);
  std::error_code ec;
  if (fs::is_directory(a.out, ec) && !fs::is_empty(a.out, ec) && !fs::exists(fs::path(a.out) / "fidelity.json", ec))
    throw InputError("--out", 0, a.out + " holds other files and is not a romie fidelity folder; name a new or empty one");
  for (const char* model : {"multibody", "raycast"}) {
    fs::create_directories(a.out + "/" + model, ec);
    if (ec) throw InputError("--out", 0, "cannot create " + a.out + "/" + model + ": " + ec.message());
  }
  std::vector<std::vector<sim::ScenarioResult>> runs;
  for (const char* model : {"multibody", "raycast"}) {
    std::vector<ListedScenario> on_model = list;
    for (ListedScenario& s : on_model) s.sets.push_back(std::string("physics.robot_model=") + model);
    std::cout << model << ":" << std::endl;
    runs.push_back(run_suite(on_model, {a.out + "/" + model, a.jobs, 1, false}));
  }
  int agree = 0, differ = 0, code = 0;
  nlohmann::json scenarios = nlohmann::json::array();
  std::cout << "multibody -> raycast, tolerance " << a.tolerance_pct << " %:" << std::endl;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const sim::ScenarioResult& ref = runs[0][i];
    const sim::ScenarioResult& cand = runs[1][i];
    if (ref.is_error() || cand.is_error()) {
      const sim::ScenarioResult& bad = ref.is_error() ? ref : cand;
      std::cout << "ERROR  " << list[i].name << ": " << bad.error << std::endl;
      scenarios.push_back({{"scenario", list[i].name}, {"error", bad.error}});
      code = std::max(code, bad.status == sim::CheckStatus::BadInput ? 2 : 3);
      continue;
    }
    const FidelityComparison c = compare_runs(list[i].name, read_metrics(ref.run_directory), read_metrics(cand.run_directory), a.tolerance_pct);
    std::cout << fidelity_line(c) << std::endl;
    (c.agrees() ? agree : differ)++;
    scenarios.push_back(to_json(c, a.tolerance_pct));
  }
  const nlohmann::json file = {{"romie", version()}, {"reference", "multibody"}, {"candidate", "raycast"},
                               {"tolerance_pct", a.tolerance_pct}, {"agree", agree}, {"differ", differ}, {"scenarios", scenarios}};
  write_file_atomically(a.out + "/fidelity.json", file.dump(2) + "\n", "--out");
  std::cout << agree << " agree, " << differ << " differ" << std::endl;
  return code ? code : (differ ? 1 : 0);
}

}  // namespace

Command add_fidelity_command(CLI::App& app) {
  auto a = std::make_shared<FidelityArgs>();
  CLI::App* f = app.add_subcommand("fidelity", "run scenarios on both robot models and judge the ray-cast one against the multibody");
  f->add_option("SCENARIO", a->scenarios, "scenario files, or folders of them (their *.yaml, by name)")->required();
  f->add_option("--out", a->out, "folder for both models' run directories and fidelity.json (default: out/fidelity)");
  f->add_option("--jobs", a->jobs, "runs at once (default 0: every core this process may use)")->check(CLI::Range(0, 256));
  f->add_option("--tolerance-pct", a->tolerance_pct, "how far time to complete and driven distance may differ (default 2)");
  return {f, [a] { return run_fidelity(*a); }};
}

}  // namespace romie::tools
