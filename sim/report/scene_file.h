// A run directory as the renderer reads it: scene.json (sites in local metres with their labels,
// obstacles' footprints, the robot's footprint, the snapshot settings) with trajectory.csv,
// events.jsonl and metrics.json. The live run and `romie render` read the same files, so they
// draw the same frames.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/mission/run_record.h"
#include "sim/mission/scenario.h"
#include "sim/render/scene.h"

namespace romie::sim {

nlohmann::json scene_json(const Scenario& scenario, const RunRecord& run);

// throws InputError naming the file (and line) of what is missing or malformed
Scene read_scene(const std::string& run_dir);
SnapshotSettings read_snapshot_settings(const std::string& run_dir);

// a moment a frame is taken at
struct FrameTime {
  double t = 0;
  std::string kind;  // start, drill, skip, collision, end, every
  int site = -1;     // drill and skip: the site
};

// the frames the settings ask for, from the run's events, in time order
std::vector<FrameTime> frame_times(const SnapshotSettings& settings, const std::string& run_dir);

}  // namespace romie::sim
