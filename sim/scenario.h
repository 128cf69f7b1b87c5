// A scenario: which world, robot and sites, how the planner orders them, and the mission's
// rules (drill time, tolerances, caps). Read once from scenarios/*.yaml; immutable. A run is a
// function of its scenario and seed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "planner/plan.h"
#include "planner/sites.h"
#include "robot/robot_description.h"
#include "sim/grid_planner.h"
#include "sim/lidar.h"
#include "sim/local_grid.h"
#include "sim/occupancy_map.h"
#include "sim/path_follower.h"
#include "sim/physics_world.h"
#include "sim/world_description.h"

namespace romie::sim {

struct MissionSettings {
  std::string solver;                       // empty: the planner's default
  planner::QLearningParams learning;        // a Q-learner's setting (planner.rl_params; learning_params.h)
  planner::Objective objective = planner::Objective::Open;
  int start_site = 0;                       // the robot starts on this site
  double drill_time_s = 120;
  double site_tolerance_m = 0.5;            // base_link within this of a site counts as there
  double max_speed_mps = 0;                 // 0: the robot's own limit
  bool return_to_start = false;
  double time_cap_s = 36000;                // simulated
  double leg_timeout_base_s = 120;          // a leg may take base + factor x straight distance / speed
  double leg_timeout_factor = 4;
  int max_recoveries = 3;                   // per leg, before the site is skipped
  double stuck_window_s = 15;               // no progress of stuck_progress_m in this long: stuck
  double stuck_progress_m = 0.5;
  double no_path_patience_s = 8;            // a site with no path for this long (while turning to look) is skipped
  double control_rate_hz = 20, plan_rate_hz = 1, trajectory_rate_hz = 10;
};

struct Scenario {
  std::string path, name;
  WorldDescription world;
  robot::RobotDescription robot;
  planner::SiteSet sites;
  std::vector<Eigen::Vector2d> sites_xy;    // local metres in the world's frame
  std::uint64_t seed = 1;
  MissionSettings mission;
  PhysicsSettings physics;
  MappingSettings mapping;
  GridSettings grid;
  FollowerSettings follower;
};

// parse a scenario file and everything it names; throws InputError naming file, line and key
// (including sites that are outside the world's ground or given in lat/lon for a planar world)
Scenario load_scenario(const std::string& path);

}  // namespace romie::sim
