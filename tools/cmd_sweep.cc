// romie sweep FILE --list [--json] | --run [--jobs N] [--shard I/N] [--out DIR]: the variants of a
// scenario over a sweep file's axes. --run runs the shard's variants as `romie check` runs
// scenarios (a `romie run --set ...` child each, into OUT/<id>), skipping a variant whose run
// directory already holds its record for the same inputs, values and romie build (so a failed
// array task is re-run by submitting the same shard again), then writes check.json (for `romie
// merge`), sweep.csv, sweep-stats.csv, report.html and summary.md. Exit codes as romie check's.
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "common/text_file.h"
#include "common/version.h"
#include "sim/mission/sweep.h"
#include "sim/report/junit.h"
#include "sim/report/suite_report.h"
#include "sim/report/sweep_table.h"
#include "tools/check_file.h"
#include "tools/cli_options.h"
#include "tools/suite_runner.h"
#include "tools/sweep_output.h"

namespace romie::tools {

namespace {

struct SweepArgs {
  std::string file, out, shard = "1/1", junit, gl = "osmesa";
  int jobs = 0;
  bool list = false, json = false, run = false, render = false;
};

std::vector<ListedScenario> variant_list(const sim::Sweep& w) {
  std::vector<ListedScenario> list;
  for (std::size_t i = 0; i < w.variants.size(); ++i) {
    ListedScenario l;
    l.index = i;
    l.name = w.variants[i].id;
    l.path = w.scenario;
    for (const sim::ScenarioOverride& o : w.variants[i].overrides) l.sets.push_back(o.text());
    list.push_back(l);
  }
  return list;
}

int print_variants(const sim::Sweep& w, const std::vector<ListedScenario>& list, bool json) {
  if (json) {
    nlohmann::json j = nlohmann::json::array();
    for (const ListedScenario& l : list) {
      nlohmann::json values = nlohmann::json::object();
      for (std::size_t a = 0; a < w.axes.size(); ++a) values[w.axes[a].key] = w.variants[l.index].values[a];
      j.push_back({{"index", l.index}, {"id", l.name}, {"values", values}});
    }
    std::cout << j.dump() << std::endl;
    return 0;
  }
  std::cout << "id";
  for (const sim::SweepAxis& a : w.axes) std::cout << "\t" << a.key;
  std::cout << "\n";
  for (const ListedScenario& l : list) {
    std::cout << l.name;
    for (const std::string& v : w.variants[l.index].values) std::cout << "\t" << v;
    std::cout << "\n";
  }
  std::cerr << "romie sweep: " << list.size() << " of " << w.variants.size() << " variants (" << w.product << " in the axes' product)\n";
  return 0;
}

// does OUT/<id> hold this variant's record already: same romie build, same values set, same
// input files (by content)?
bool has_record(const ListedScenario& l, const std::string& out) {
  const std::string path = out + "/" + l.name + "/metrics.json";
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return false;
  const nlohmann::json m = nlohmann::json::parse(read_text_file(path), nullptr, false);
  if (!m.is_object() || !m.contains("romie") || !m["romie"].is_object() || m["romie"].value("version", "") != version()) return false;
  if (m.value("end_reason", "") == "interrupted") return false;
  if (m.value("overrides", nlohmann::json::array()) != nlohmann::json(l.sets)) return false;
  std::vector<sim::ScenarioOverride> overrides;
  for (const std::string& s : l.sets) overrides.push_back(sim::parse_override(s));
  const sim::Scenario s = sim::load_scenario(l.path, overrides);
  nlohmann::json want = nlohmann::json::array();
  for (const sim::InputFile& f : s.inputs) want.push_back(f.sha256);
  nlohmann::json have = nlohmann::json::array();
  for (const nlohmann::json& f : m.value("inputs", nlohmann::json::array())) have.push_back(f.value("sha256", ""));
  return want == have;
}

int run_sweep(const SweepArgs& a) {
  if (a.list == a.run) throw InputError(a.list ? "--run" : "--list", 0, "give one of --list and --run");
  if (a.json && !a.list) throw InputError("--json", 0, "goes with --list");
  const sim::Sweep w = sim::load_sweep(a.file);
  const std::vector<ListedScenario> whole = variant_list(w);
  const std::vector<ListedScenario> list = in_shard(whole, parse_shard(a.shard));
  if (a.list) return print_variants(w, list, a.json);
  const std::string out = a.out.empty() ? "out/" + w.name : a.out;
  check_out_folder(out);
  std::size_t skipped = 0;
  const std::vector<sim::ScenarioResult> results =
      run_suite(list, {out, a.jobs, 1, a.render}, [&](const ListedScenario& l) { return has_record(l, out); }, &skipped);
  if (skipped > 0) std::cout << "romie sweep: " << skipped << " variants already had their record in " << out << " and were not run again" << std::endl;
  CheckFile file{version(), a.shard, whole, results, w.path, w.name, {}};
  for (const sim::SweepAxis& ax : w.axes) file.axes.push_back(ax.key);
  write_check_file(out, file);
  write_sweep_outputs(out, file, a.gl);
  if (!a.junit.empty()) write_file_atomically(a.junit, sim::junit_xml(results, version()), "--junit");
  std::cout << sim::totals_line(results) << std::endl;
  return sim::exit_code(results);
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* c = app.add_subcommand("sweep", "variants of a scenario over a sweep file's axes: list them, or run them (a shard of them)");
  c->add_option("SWEEP", a->file, "sweep file (*.sweep.yaml; format in scenarios/README.md)")->required();
  c->add_flag("--list", a->list, "print the variants (of the shard): id and values");
  c->add_flag("--json", a->json, "with --list: as a JSON array, for a CI matrix");
  c->add_flag("--run", a->run, "run the variants (of the shard)");
  c->add_option("--out", a->out, "folder for the variants' run directories and the tables (default: out/<sweep name>)");
  c->add_option("--jobs", a->jobs, "variants at once (default 0: every core this process may use)")->check(CLI::Range(0, 256));
  c->add_option("--shard", a->shard, "run the I-th of N slices of the variants (1-based, such as 2/4; a Slurm array task's)");
  c->add_option("--junit", a->junit, "write JUnit XML here");
  c->add_flag("--render", a->render, "draw each variant's frames and report too");
  c->add_option("--gl", a->gl, "GL backend for the report's best and worst frames: osmesa or egl")->check(CLI::IsMember({"osmesa", "egl"}))->capture_default_str();
  return {c, [a] { return run_sweep(*a); }};
}

}  // namespace romie::tools
