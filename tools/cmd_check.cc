// romie check SCENARIO|DIR...: the CI gate. Runs each scenario as its own `romie run` process, up
// to --jobs at once, judges its expectations from the run directory it wrote, prints a line per
// scenario and `N passed, M failed`, and writes check.json (and --junit FILE). --repeat N runs
// each N times and fails it when their records differ; --shard I/N runs a slice of the list;
// --list prints the list (--json for a CI matrix). Exit: 0 passed, 1 failed, 2 bad input, 3 crashed.

#include <atomic>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "common/version.h"
#include "sim/report/junit.h"
#include "sim/report/suite_report.h"
#include "sim/report/records_diff.h"
#include "tools/check_file.h"
#include "tools/child_process.h"
#include "tools/cli_options.h"
#include "tools/scenario_list.h"

namespace romie::tools {

namespace {

namespace fs = std::filesystem;

struct CheckArgs {
  std::vector<std::string> scenarios;
  std::string junit, out = "out/check", shard = "1/1";
  int jobs = 0, repeat = 1;
  bool list = false, json = false, render = false;
};

// a run of one scenario: the first (k = 1) writes OUT/<name>, a repeat k writes OUT/<name>@k
// ('@' is not allowed in names, so no scenario's directory can be another's repeat)
struct Job {
  std::size_t scenario = 0;  // in the shard's list
  int k = 1;
  std::string dir() const { return k == 1 ? "" : "@" + std::to_string(k); }
};

// the last non-empty line a child wrote on stderr: its error message
std::string last_words(const std::string& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last.empty() ? "(it wrote nothing on stderr)" : last;
}

void check_out_folder(const std::string& out) {
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) throw InputError("--out", 0, out + " exists and is not a folder");
  if (fs::is_directory(out, ec) && !fs::is_empty(out, ec) && !fs::exists(fs::path(out) / "check.json", ec))
    throw InputError("--out", 0, out + " holds other files and is not a romie check folder; name a new or empty one");
  fs::create_directories(out, ec);
  if (ec) throw InputError("--out", 0, "cannot create " + out + ": " + ec.message());
}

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

// a result without a run: it would not load, or was never started
sim::ScenarioResult unrun(const ListedScenario& s, const std::string& out, sim::CheckStatus status, const std::string& why) {
  sim::ScenarioResult r;
  r.index = s.index;
  r.name = s.name;
  r.path = s.path;
  r.run_directory = out + "/" + s.name;
  r.status = status;
  r.error = why;
  return r;
}

// the result of a scenario whose runs have all ended
sim::ScenarioResult judge_runs(const ListedScenario& s, const std::string& out, const std::vector<ChildExit>& exits) {
  sim::ScenarioResult r;
  r.index = s.index;
  r.name = s.name;
  r.path = s.path;
  r.run_directory = out + "/" + s.name;
  const ChildExit& first = exits[0];
  const std::string log = r.run_directory + ".log";
  if (first.signal != 0 || (first.code != 0 && first.code != 1)) {
    r.status = first.signal == 0 && first.code == kBadInput ? sim::CheckStatus::BadInput : sim::CheckStatus::Crashed;
    r.error = (first.code == kBadInput ? "" : "romie run " + first.describe() + ": ") + last_words(log);
    return r;
  }
  try {
    sim::read_run_directory(r.run_directory, &r);
  } catch (const InputError& e) {
    r.status = sim::CheckStatus::Crashed;
    r.error = std::string("romie run ") + first.describe() + " but left no record: " + e.what();
    return r;
  }
  for (std::size_t k = 1; k < exits.size(); ++k) {
    const std::string rep = r.run_directory + "@" + std::to_string(k + 1);
    sim::Verdict v;
    v.name = "repeat";
    v.expected = "run " + std::to_string(k + 1) + "'s records the same as run 1's";
    if (exits[k].signal != 0 || (exits[k].code != 0 && exits[k].code != 1)) {
      v.actual = "run " + std::to_string(k + 1) + " " + exits[k].describe() + ": " + last_words(rep + ".log");
    } else {
      const std::optional<std::string> diff = sim::first_difference(r.run_directory, rep);
      v.passed = !diff;
      v.actual = diff ? *diff : "the same";
    }
    if (!v.passed) r.status = sim::CheckStatus::Failed;
    r.verdicts.push_back(v);
  }
  return r;
}

int run_check(const CheckArgs& a) {
  const std::vector<ListedScenario> whole = scenario_list(a.scenarios);
  const Shard shard = parse_shard(a.shard);
  const std::vector<ListedScenario> list = in_shard(whole, shard);
  if (a.json && !a.list) throw InputError("--json", 0, "goes with --list");
  if (a.list) return print_list(list, a.json);
  if (a.repeat < 1 || a.repeat > 10) throw InputError("--repeat", 0, "must be 1 to 10");
  const int jobs = threads_to_use(a.jobs);
  check_out_folder(a.out);

  const std::atomic<bool>& stop_requested = catch_stop_signals();

  const std::string self = own_executable();
  std::vector<std::vector<ChildExit>> exits(list.size());
  std::vector<sim::ScenarioResult> results(list.size());
  std::vector<char> done(list.size(), 0);
  std::deque<Job> queue;
  for (std::size_t i = 0; i < list.size(); ++i) {
    exits[i].resize(a.repeat);
    if (!list[i].load_error.empty()) {  // it cannot run: no child for it
      results[i] = unrun(list[i], a.out, sim::CheckStatus::BadInput, list[i].load_error);
      done[i] = 1;
      std::cout << sim::summary_line(results[i]) << std::endl;
      continue;
    }
    for (int k = 1; k <= a.repeat; ++k) queue.push_back({i, k});
  }
  std::map<pid_t, Job> running;
  std::vector<int> left(list.size(), a.repeat);
  while (!queue.empty() || !running.empty()) {
    while (!queue.empty() && static_cast<int>(running.size()) < jobs && !stop_requested.load()) {
      const Job j = queue.front();
      queue.pop_front();
      const std::string dir = a.out + "/" + list[j.scenario].name + j.dir();
      std::vector<std::string> argv = {self, "run", list[j.scenario].path, "--out", dir, "--quiet"};
      if (!a.render) argv.push_back("--no-render");  // physics only; romie render draws frames later
      running[spawn(argv, "/dev/null", dir + ".log")] = j;
    }
    if (running.empty()) break;  // stopped with some not started
    const ChildExit e = wait_any();
    if (e.pid < 0) break;
    const auto it = running.find(e.pid);
    if (it == running.end()) continue;
    const Job j = it->second;
    running.erase(it);
    exits[j.scenario][j.k - 1] = e;
    if (--left[j.scenario] == 0) {
      results[j.scenario] = judge_runs(list[j.scenario], a.out, exits[j.scenario]);
      done[j.scenario] = 1;
      std::cout << sim::summary_line(results[j.scenario]) << std::endl;
    }
  }
  for (std::size_t i = 0; i < list.size(); ++i)
    if (!done[i]) {
      results[i] = unrun(list[i], a.out, sim::CheckStatus::NotRun, "interrupted before it ran");
      std::cout << sim::summary_line(results[i]) << std::endl;
    }

  CheckFile file{version(), a.shard, whole, results};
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
