// `romie bench-physics`: physics steps per wall second with the robot driving a weaving course
// through a world (ity-boulders by default). A benchmark: it prints figures, asserts nothing.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace romie::tools {

struct PhysicsBenchConfig {
  std::string world = "worlds/ity-boulders.yaml";
  std::string robot = "robot/romie.yaml";
  double sim_seconds = 600;
  double step_s = 0.01;
  int solver_iterations = 30;
  std::string robot_model = "multibody";  // or raycast
  double obstacle_density = 1;  // the world's generated fields' counts scaled (366 -> 2000, 10 000 obstacles)
};

nlohmann::json run_physics_bench(const PhysicsBenchConfig& config);

}  // namespace romie::tools
