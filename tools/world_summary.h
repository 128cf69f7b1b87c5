// `romie world`: load a world (and a robot) and describe them as JSON, so a user can check a
// world file or their own robot's URDF before running scenarios on it.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "robot/robot_description.h"
#include "sim/world/world_description.h"

namespace romie::tools {

// the world with its obstacles placed (kept clear of `sites` and the start when given)
nlohmann::json describe_world(const sim::WorldDescription& world, const std::vector<sim::Obstacle>& obstacles);
// what the simulator reads from a robot's URDF and parameter file
nlohmann::json describe_robot(const robot::RobotDescription& robot);

// sites (a planner site file) as local points of `world`; throws InputError if they cannot be
// placed in it (lat/lon sites in a planar world, or outside its ground)
std::vector<Eigen::Vector2d> sites_in_world(const sim::WorldDescription& world, const std::string& sites_path);

}  // namespace romie::tools
