// A sweep: variants of one scenario over axes of values (a sweep file, *.sweep.yaml; format in
// scenarios/README.md). The product of the axes in file order (the last axis varies fastest),
// less the excluded combinations, optionally a seeded sample of it, is the list of variants. Each
// variant is the base scenario with its values set over it (ScenarioOverride, as `romie run
// --set` sets them) and an id derived from those values alone, so the same sweep gives the same
// ids in the same order on every machine.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/mission/scenario.h"

namespace romie::sim {

struct SweepAxis {
  std::string key;                  // a scenario key, dotted (seed, planner.solver, mission.max_speed_mps)
  std::vector<std::string> values;  // each as YAML text in flow style
  int line = 0;                     // in the sweep file
};

struct SweepVariant {
  std::size_t index = 0;                    // in the product (before exclusion and sampling)
  std::string id;                           // "v" and 10 hex digits of the values' SHA-256
  std::vector<std::string> values;          // one per axis
  std::vector<ScenarioOverride> overrides;  // the same as --set KEY=VALUE
};

struct Sweep {
  std::string path, name;  // the sweep file, and its name (the file's stem less .sweep)
  std::string scenario;    // the base scenario, resolved
  std::vector<SweepAxis> axes;
  std::size_t product = 0;  // variants before exclusion and sampling
  std::vector<SweepVariant> variants;
};

// parse a sweep file and check every axis value against the base scenario (each loads with it);
// throws InputError naming the sweep file, line and key
Sweep load_sweep(const std::string& path);

}  // namespace romie::sim
