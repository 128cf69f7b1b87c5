// The engine under `romie check` and `romie sweep --run`: each listed scenario (with its --set
// keys) run as its own `romie run` child, up to --jobs at once, into OUT/<name>; a line printed
// as each ends; its result judged from the run directory it wrote. A stop request (SIGINT or
// SIGTERM) starts nothing new, lets the running children end, and leaves the rest not run.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sim/report/check_result.h"
#include "tools/scenario_list.h"

namespace romie::tools {

struct SuiteOptions {
  std::string out;
  int jobs = 0;      // 0: every core this process may use
  int repeat = 1;    // runs of each; their records must not differ
  bool render = false;
};

// `already_done`, when given, says which entries' run directories hold their complete record
// already: those are read back, not run (counted in `skipped`)
std::vector<sim::ScenarioResult> run_suite(const std::vector<ListedScenario>& list, const SuiteOptions& options,
                                           const std::function<bool(const ListedScenario&)>& already_done = {},
                                           std::size_t* skipped = nullptr);

// `out` made ready for results: new, empty, or a folder a check or sweep wrote (check.json in it)
void check_out_folder(const std::string& out);

}  // namespace romie::tools
