// romie merge RESULTDIR... [--junit FILE] [--out DIR]: the results of `romie check` shards (each
// a --out folder with its check.json) as one: a line per scenario in list order, the totals, one
// JUnit file, one check.json. The shards must come from the same list and the same romie; a
// scenario no shard ran is an error of the merge (a lost CI job must not pass unseen).
#include <iostream>
#include <memory>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "sim/report/junit.h"
#include "sim/report/suite_report.h"
#include "tools/check_file.h"
#include "tools/sweep_output.h"
#include "tools/cli_options.h"

namespace romie::tools {

namespace {

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string junit, out, gl = "osmesa";
};

bool same_list(const std::vector<ListedScenario>& a, const std::vector<ListedScenario>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || a[i].path != b[i].path || a[i].sets != b[i].sets) return false;
  return true;
}

int run_merge(const MergeArgs& a) {
  CheckFile merged;
  std::vector<std::string> from;  // which folder each result came from
  for (const std::string& dir : a.dirs) {
    const CheckFile f = read_check_file(dir);
    if (merged.romie.empty()) {
      merged.romie = f.romie;
      merged.list = f.list;
      merged.sweep = f.sweep;
      merged.sweep_name = f.sweep_name;
      merged.axes = f.axes;
      merged.results.resize(f.list.size());
      from.resize(f.list.size());
    }
    if (f.romie != merged.romie) throw InputError(dir, 0, "ran romie " + f.romie + ", " + a.dirs[0] + " ran " + merged.romie + "; merge results of one build");
    if (f.sweep != merged.sweep || f.axes != merged.axes)
      throw InputError(dir, 0, "ran " + (f.sweep.empty() ? std::string("a scenario list") : "the sweep " + f.sweep) + ", " + a.dirs[0] + " ran " +
                                   (merged.sweep.empty() ? std::string("a scenario list") : "the sweep " + merged.sweep));
    if (!same_list(f.list, merged.list)) throw InputError(dir, 0, "ran another scenario list than " + a.dirs[0] + " (shards must be given the same arguments)");
    for (const sim::ScenarioResult& r : f.results) {
      if (!from[r.index].empty()) throw InputError(dir, 0, "holds '" + r.name + "', which " + from[r.index] + " holds too (overlapping shards)");
      merged.results[r.index] = r;
      from[r.index] = dir;
    }
  }
  merged.shard = "merged";
  for (std::size_t i = 0; i < merged.list.size(); ++i) {
    if (!from[i].empty()) continue;
    sim::ScenarioResult& r = merged.results[i];
    r.index = i;
    r.name = merged.list[i].name;
    r.path = merged.list[i].path;
    r.status = sim::CheckStatus::NotRun;
    r.error = "no shard's results hold it";
  }
  for (const sim::ScenarioResult& r : merged.results) std::cout << sim::summary_line(r) << "\n";
  if (!a.out.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.out, ec);
    write_check_file(a.out, merged);
    if (!merged.sweep.empty()) {
      write_sweep_outputs(a.out, merged, a.gl);  // the sweep's table, statistics and report
    } else {
      write_file_atomically(a.out + "/report.html", sim::suite_report_html(merged.results, merged.romie, a.out), "--out");
      write_file_atomically(a.out + "/summary.md", sim::suite_summary_markdown(merged.results, merged.romie), "--out");
    }
  }
  if (!a.junit.empty()) write_file_atomically(a.junit, sim::junit_xml(merged.results, merged.romie), "--junit");
  std::cout << sim::totals_line(merged.results) << std::endl;
  return sim::exit_code(merged.results);
}

}  // namespace

Command add_merge_command(CLI::App& app) {
  auto a = std::make_shared<MergeArgs>();
  CLI::App* m = app.add_subcommand("merge", "combine romie check shards' results into one summary, JUnit file and check.json");
  m->add_option("RESULTDIR", a->dirs, "romie check --out folders (or their check.json)")->required();
  m->add_option("--junit", a->junit, "write the merged JUnit XML here");
  m->add_option("--out", a->out, "write the merged check.json, report.html and summary.md (and a sweep's sweep.csv, sweep-stats.csv) into this folder");
  m->add_option("--gl", a->gl, "GL backend for a sweep report's best and worst frames: osmesa or egl")->check(CLI::IsMember({"osmesa", "egl"}))->capture_default_str();
  return {m, [a] { return run_merge(*a); }};
}

}  // namespace romie::tools
