#include "robot/robot_model.h"

namespace romie::robot {

std::string model_name(RobotModelKind kind) { return kind == RobotModelKind::Raycast ? "raycast" : "multibody"; }

std::optional<RobotModelKind> find_model(const std::string& name) {
  if (name == "multibody") return RobotModelKind::Multibody;
  if (name == "raycast") return RobotModelKind::Raycast;
  return std::nullopt;
}

}  // namespace romie::robot
