// URDF -> body tree: parses a URDF with urdfdom (syntax errors located with tinyxml) and merges
// every fixed-joint link into its parent body. Internal to robot/.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "robot/robot_description.h"

namespace romie::robot::detail {

struct UrdfTree {
  std::string robot_name;
  std::vector<Body> bodies;                                  // bodies[0]: the URDF root link
  std::map<std::string, int> body_of_link;                   // every link, merged ones included
  std::map<std::string, Eigen::Isometry3d> link_in_body;     // link frame in its body's frame
  std::map<std::string, int> link_line, joint_line;          // 1-based source lines, for messages
};

// parse `urdf_path`; throws InputError (file, line, element) on malformed XML, an unsupported
// joint or geometry type, or a moving link without a positive mass and inertia
UrdfTree load_urdf_tree(const std::string& urdf_path);

}  // namespace romie::robot::detail
