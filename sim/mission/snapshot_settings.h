// When a run's frames are taken, by which cameras, and what they show besides the records (the
// scenario's `snapshots:`). Static description: the renderer and the overlay recorder read it,
// the mission never does.
#pragma once

#include <string>
#include <vector>

namespace romie::sim {

struct SnapshotSettings {
  std::vector<std::string> cameras = {"overview"};  // overview, follow, chase
  int width = 1280, height = 720;
  bool start = true;       // the planned route before the robot moves
  int drills = 1;          // every k-th drill stop (0: none)
  bool skips = true;       // each site given up
  bool collisions = true;  // each collision
  bool end = true;         // the run's last moment
  double every_s = 0;      // also every T simulated seconds (0: not)
  // what the robot knew, recorded by the live run at each frame's moment: "map" (its OctoMap's
  // occupied voxels), "lidar" (the last scan's returns); none by default
  std::vector<std::string> overlays;
  bool overlay(const std::string& name) const;
};

// the camera names frames can be taken with, and the overlays they can show
const std::vector<std::string>& camera_names();
const std::vector<std::string>& overlay_names();

// the frame an event calls for: "drill", "skip", "collision", or "" for none. `drill_stops`
// counts the drill stops so far, this one included (drill_end events). The live run's overlay
// recorder and the frames read back from events.jsonl both ask here, so they agree.
std::string frame_kind(const SnapshotSettings& settings, const std::string& event_type, int drill_stops);

// the k-th "every" frame's time (k from 1): k * every_s, not a running sum
inline double every_frame_time(const SnapshotSettings& settings, long k) { return static_cast<double>(k) * settings.every_s; }

}  // namespace romie::sim
