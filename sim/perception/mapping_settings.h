// How the robot's map is kept (resolution, when a scan is worth inserting): static description.
#pragma once

namespace romie::sim {

struct MappingSettings {
  double resolution_m = 0.1;
  double refresh_travel_m = 1.0;    // re-insert after this much travel ...
  double refresh_turn_rad = 0.35;   // ... or this much turn, even without new obstacle cells
  double min_obstacle_z_m = 0.05;   // returns below this height are taken as ground
  int min_new_cells = 3;            // fewer new occupied cells than this is range noise at a cell edge, not news
};

}  // namespace romie::sim
