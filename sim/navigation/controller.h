// The controller's interface: follows the local planner's path, one velocity command per control
// step. Chosen by name in the scenario (navigation.controller); a second controller is a new
// file and one line in src/registry.cc.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "robot/drive_model.h"
#include "sim/navigation/navigation_settings.h"

namespace romie::sim {

struct Pose2 {
  double x = 0, y = 0, yaw = 0;
};

class Controller {
 public:
  virtual ~Controller() = default;
  // the path to follow from now on (world frame); empty: none
  virtual void set_path(const std::vector<Eigen::Vector2d>& path) = 0;
  virtual const std::vector<Eigen::Vector2d>& path() const = 0;
  // index of the path segment the robot is on
  virtual std::size_t progress() const = 0;
  // the command for this control step; `clearance_m` is the robot's distance to the nearest mapped obstacle
  virtual robot::Twist command(const Pose2& pose, double speed, double clearance_m, double v_max, double omega_max) = 0;
};

// the controller registered under `name`; nullptr for an unknown name
std::unique_ptr<Controller> make_controller(const std::string& name, const FollowerSettings& settings);
// the names make_controller knows, for messages
std::vector<std::string> controller_names();

}  // namespace romie::sim
