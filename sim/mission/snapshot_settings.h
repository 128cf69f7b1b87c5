// When a run's frames are taken and by which cameras (the scenario's `snapshots:`). Static
// description: the renderer reads it, the mission never does.
#pragma once

#include <string>
#include <vector>

namespace romie::sim {

struct SnapshotSettings {
  std::vector<std::string> cameras = {"overview"};  // overview, follow
  int width = 1280, height = 720;
  bool start = true;       // the planned route before the robot moves
  int drills = 1;          // every k-th drill stop (0: none)
  bool skips = true;       // each site given up
  bool collisions = true;  // each collision
  bool end = true;         // the run's last moment
  double every_s = 0;      // also every T simulated seconds (0: not)
};

// the camera names frames can be taken with
const std::vector<std::string>& camera_names();

}  // namespace romie::sim
