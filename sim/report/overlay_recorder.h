// What the robot knew at each frame's moment, recorded during the live run when the scenario
// asks (snapshots.overlays: map, lidar): its OctoMap in OctoMap's own binary format (.bt, which
// octovis and every OctoMap tool open) and the last lidar scan's returns. An observer: the
// mission does not know it exists. Frames are drawn after the run, from the run directory, so
// this is the one part of a frame that cannot be rebuilt from the records: `romie render` draws
// overlays only at the moments recorded here.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "sim/mission/observer.h"
#include "sim/mission/snapshot_settings.h"

namespace romie::sim {

struct OverlayCapture {
  long t_ms = 0;       // the frame's time in whole milliseconds, as events.jsonl writes times
  std::string map_bt;  // the OctoMap (.bt); empty without the map overlay
  long voxels = 0;     // its occupied leaves
  std::string lidar_csv;  // x_m,y_m,z_m,hit (obstacle or ground); empty without the lidar overlay
  long returns = 0;
  double sensor[3] = {0, 0, 0};
};

class OverlayRecorder final : public RunObserver {
 public:
  explicit OverlayRecorder(const SnapshotSettings& settings) : settings_(settings) {}

  void on_event(const RunState& state, const Event& event) override;
  double period_s() const override { return settings_.every_s; }
  // the map when the clock reaches each "every" frame's time: the step or hold that reached it
  void on_time(const RunState& state) override;

  // in the order taken; one per frame time
  const std::vector<OverlayCapture>& captures() const { return captures_; }

 private:
  void capture(const RunState& state, double t);

  SnapshotSettings settings_;
  long next_every_ = 1;  // the next "every" frame, counted from 1
  std::set<long> taken_;
  std::vector<OverlayCapture> captures_;
};

// the key a frame at t is recorded under: t in whole milliseconds
long overlay_key(double t);

}  // namespace romie::sim
