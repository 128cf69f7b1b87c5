// How the robot finds its way between sites: the local grid's window and costs, the controller's
// regulation, and which local planner and controller run (by their registry names). Static
// description, read from scenarios.
#pragma once

#include <string>

namespace romie::sim {

struct GridSettings {
  double size_m = 24;          // window side, centred on the robot
  double resolution_m = 0.2;
  double z_min_m = 0.05, z_max_m = 1.2;  // the robot's body: ground clearance to mast top
  double lethal_radius_m = 0.75;         // scenarios set the robot's half-width + 0.15 m (ROMIE: 0.73 m)
  double inflation_radius_m = 1.6;       // costs fall to zero here (at least the circumscribed radius + 0.5 m)
  double inflation_weight = 4.0;         // extra cost per metre at the lethal edge
};

struct FollowerSettings {
  double lookahead_time_s = 1.5;
  double min_lookahead_m = 0.6, max_lookahead_m = 2.0;
  double regulated_min_radius_m = 1.5;   // curves tighter than this are taken slower
  double slow_clearance_m = 1.0;         // closer than this to an obstacle: slower in proportion
  double approach_distance_m = 2.0;      // within this of the goal: slower in proportion
  double min_speed_mps = 0.15;
  double rotate_in_place_rad = 0.8;      // heading error beyond which the robot turns on the spot
  double rotate_gain = 1.5;              // rad/s per rad of heading error while turning on the spot
};

struct NavigationSettings {
  std::string local_planner = "astar";                // navigation.local_planner (local_planner.h lists them)
  std::string controller = "regulated_pure_pursuit";  // navigation.controller (controller.h lists them)
  GridSettings grid;
  FollowerSettings follower;
};

}  // namespace romie::sim
