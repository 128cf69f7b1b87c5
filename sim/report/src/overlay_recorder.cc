#include "sim/report/overlay_recorder.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <octomap/OcTree.h>

#include "common/rounding.h"
#include "sim/mission/run_state.h"

namespace romie::sim {

long overlay_key(double t) { return std::lround(t * 1000); }

void OverlayRecorder::on_event(const RunState& state, const Event& event) {
  const std::string type = event.type();
  const DrillEndEvent* drill = event.as<DrillEndEvent>();
  const bool wanted = (type == "mission_start" && settings_.start) || (type == "mission_end" && settings_.end) ||
                      !frame_kind(settings_, type, drill ? drill->drill_stops : 0).empty();
  if (wanted) capture(state, event.t);
}

void OverlayRecorder::on_time(const RunState& state) {
  if (!(settings_.every_s > 0)) return;
  const double now = state.now_s();
  for (; every_frame_time(settings_, next_every_) <= now + 1e-9; ++next_every_) capture(state, every_frame_time(settings_, next_every_));
}

void OverlayRecorder::capture(const RunState& state, double t) {
  // the key of the time as events.jsonl writes it (to the millisecond)
  const long key = overlay_key(to_ms(t));
  if (!taken_.insert(key).second) return;  // two frames at one moment: one record
  OverlayCapture c;
  c.t_ms = key;
  if (settings_.overlay("map")) {
    std::ostringstream bt;
    state.map.tree().writeBinaryConst(bt);
    c.map_bt = bt.str();
    const octomap::OcTree& tree = state.map.tree();
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) c.voxels += tree.isNodeOccupied(*it);
  }
  if (settings_.overlay("lidar")) {
    const double max_range = state.scenario.robot.lidar.max_range_m;
    std::string csv = "x_m,y_m,z_m,hit\n";
    char line[96];
    for (const LidarReturn& r : state.scan.returns) {
      if (!r.obstacle && !(r.range < max_range - 1e-9)) continue;  // met nothing within range
      std::snprintf(line, sizeof line, "%.3f,%.3f,%.3f,%s\n", to_mm(r.point.x()), to_mm(r.point.y()), to_mm(r.point.z()), r.obstacle ? "obstacle" : "ground");
      csv += line;
      ++c.returns;
    }
    c.lidar_csv = csv;
    for (int k = 0; k < 3; ++k) c.sensor[k] = to_mm(state.scan.origin[k]);
  }
  captures_.push_back(std::move(c));
}

}  // namespace romie::sim
