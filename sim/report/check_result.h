// What `romie check` knows of one scenario once it has run (or could not): its verdicts and
// headline figures, read back from the run directory the child process wrote. check.json holds a
// list of these; `romie merge` reads shards' lists back, so they round-trip through JSON.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/mission/expectations.h"

namespace romie::sim {

enum class CheckStatus {
  Passed,    // every expectation held (or, without expectations, the mission completed)
  Failed,    // an expectation did not hold, or --repeat found two runs that differ
  BadInput,  // the scenario could not run: its files are bad input (romie run exited 2)
  Crashed,   // the child died by a signal, exited 3 or left no readable record
  NotRun,    // interrupted (before it started or while it ran), or (romie merge) no shard's results hold it
};
const char* to_string(CheckStatus s);  // passed, failed, bad_input, crashed, not_run

struct ScenarioResult {
  std::size_t index = 0;       // its place in the whole list (every shard numbers alike)
  std::string name, path;      // the scenario's name and file
  std::string run_directory;   // where its run went
  CheckStatus status = CheckStatus::Crashed;
  std::string error;           // BadInput or Crashed: what went wrong (the child's last words)
  std::vector<Verdict> verdicts;  // every expectation (or `completed` alone), then `repeat`
  // headline figures from metrics.json
  std::uint64_t seed = 0;
  bool completed = false;
  int drill_stops = 0, collisions = 0;
  std::size_t sites_total = 0, sites_skipped = 0;
  double sim_time_s = 0, wall_time_s = 0;
  double distance_driven_m = 0;
  double time_to_complete_s = std::nan("");  // NaN unless it completed

  bool is_error() const { return status != CheckStatus::Passed && status != CheckStatus::Failed; }
};

// the verdicts and figures of a finished run directory's metrics.json (a scenario without
// expectations gets one verdict, `completed == true`); throws InputError naming the file when it
// is missing or not a run's metrics
void read_run_directory(const std::string& dir, ScenarioResult* r);

nlohmann::json to_json(const ScenarioResult& r);
// throws InputError naming `where` (the file) when `j` is not to_json's object
ScenarioResult result_from_json(const nlohmann::json& j, const std::string& where);

// the line `romie check` prints for it: "PASS  blocked-site  5/6 drilled, 1 skipped, ..."
std::string summary_line(const ScenarioResult& r);
// "12 passed, 1 failed" and ", 2 errors" when some could not run
std::string totals_line(const std::vector<ScenarioResult>& results);
// 0 all passed; 1 one failed; 2 one was bad input; 3 one crashed or did not run (the worst wins)
int exit_code(const std::vector<ScenarioResult>& results);

}  // namespace romie::sim
