// A run directory: metrics.json, events.jsonl, trajectory.csv and route.geojson, each written
// through a temporary file and renamed, metrics.json last, so a directory with a metrics.json
// holds a whole run. The one way a scenario is run into a directory (romie run, and romie check
// to come).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/mission/observer.h"
#include "sim/mission/run_record.h"
#include "sim/mission/scenario.h"

namespace romie::sim {

// write `run` into `dir` (created if need be); throws InputError naming `where` (the option or
// key that named the directory) when it cannot
void write_run(const std::string& dir, const Scenario& scenario, const RunRecord& run, const std::string& where = "--out");

// run the scenario with `seed` and the observers, then write its directory
RunRecord run_to_directory(const Scenario& scenario, std::uint64_t seed, const std::string& dir,
                           const std::vector<RunObserver*>& observers = {}, const std::string& where = "--out");

}  // namespace romie::sim
