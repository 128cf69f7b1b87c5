#include "tools/suite_runner.h"

#include <atomic>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "common/input_error.h"
#include "sim/report/records_diff.h"
#include "tools/child_process.h"
#include "tools/cli_options.h"

namespace romie::tools {

namespace fs = std::filesystem;

namespace {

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

}  // namespace

void check_out_folder(const std::string& out) {
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) throw InputError("--out", 0, out + " exists and is not a folder");
  if (fs::is_directory(out, ec) && !fs::is_empty(out, ec) && !fs::exists(fs::path(out) / "check.json", ec))
    throw InputError("--out", 0, out + " holds other files and is not a romie check folder; name a new or empty one");
  fs::create_directories(out, ec);
  if (ec) throw InputError("--out", 0, "cannot create " + out + ": " + ec.message());
}

namespace {

// a listed entry's result, before anything is known of it: which it is and where its run goes
sim::ScenarioResult result_of(const ListedScenario& s, const std::string& out) {
  sim::ScenarioResult r;
  r.index = s.index;
  r.name = s.name;
  r.path = s.path;
  r.run_directory = out + "/" + s.name;
  return r;
}

// a result without a run: it would not load, or was never started
sim::ScenarioResult unrun(const ListedScenario& s, const std::string& out, sim::CheckStatus status, const std::string& why) {
  sim::ScenarioResult r = result_of(s, out);
  r.status = status;
  r.error = why;
  return r;
}

// the result of a scenario whose runs have all ended
sim::ScenarioResult judge_runs(const ListedScenario& s, const std::string& out, const std::vector<ChildExit>& exits) {
  sim::ScenarioResult r = result_of(s, out);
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

}  // namespace

std::vector<sim::ScenarioResult> run_suite(const std::vector<ListedScenario>& list, const SuiteOptions& o,
                                           const std::function<bool(const ListedScenario&)>& already_done, std::size_t* skipped_out) {
  const int jobs = threads_to_use(o.jobs);
  std::size_t skipped = 0;
  const std::atomic<bool>& stop_requested = catch_stop_signals();

  const std::string self = own_executable();
  std::vector<std::vector<ChildExit>> exits(list.size());
  std::vector<sim::ScenarioResult> results(list.size());
  std::vector<char> done(list.size(), 0);
  std::deque<Job> queue;
  for (std::size_t i = 0; i < list.size(); ++i) {
    exits[i].resize(o.repeat);
    if (!list[i].load_error.empty()) {  // it cannot run: no child for it
      results[i] = unrun(list[i], o.out, sim::CheckStatus::BadInput, list[i].load_error);
      done[i] = 1;
      std::cout << sim::summary_line(results[i]) << std::endl;
      continue;
    }
    if (already_done && already_done(list[i])) {  // its record is there, for the same inputs and romie
      results[i] = result_of(list[i], o.out);
      sim::read_run_directory(results[i].run_directory, &results[i]);
      done[i] = 1;
      ++skipped;
      continue;
    }
    for (int k = 1; k <= o.repeat; ++k) queue.push_back({i, k});
  }
  std::map<pid_t, Job> running;
  std::vector<int> left(list.size(), o.repeat);
  while (!queue.empty() || !running.empty()) {
    while (!queue.empty() && static_cast<int>(running.size()) < jobs && !stop_requested.load()) {
      const Job j = queue.front();
      queue.pop_front();
      const std::string dir = o.out + "/" + list[j.scenario].name + j.dir();
      std::vector<std::string> argv = {self, "run", list[j.scenario].path, "--out", dir, "--quiet"};
      for (const std::string& kv : list[j.scenario].sets) argv.insert(argv.end(), {"--set", kv});
      if (!o.render) argv.push_back("--no-render");  // physics only; romie render draws frames later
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
      results[j.scenario] = judge_runs(list[j.scenario], o.out, exits[j.scenario]);
      done[j.scenario] = 1;
      std::cout << sim::summary_line(results[j.scenario]) << std::endl;
    }
  }
  for (std::size_t i = 0; i < list.size(); ++i)
    if (!done[i]) {
      results[i] = unrun(list[i], o.out, sim::CheckStatus::NotRun, "interrupted before it ran");
      std::cout << sim::summary_line(results[i]) << std::endl;
    }

  if (skipped_out) *skipped_out = skipped;
  return results;
}

}  // namespace romie::tools
