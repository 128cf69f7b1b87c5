// The physics settings of a run (the fixed step, Bullet's solver, what counts as a touch): static
// description, read from scenarios, apart from the Bullet world that uses them.
#pragma once

#include "robot/robot_model.h"

namespace romie::sim {

struct ContactSettings {
  double touch_distance_m = 0.005;  // manifold points closer than this are a touch
  double merge_gap_s = 0.5;
  double clearance_horizon_m = 5.0; // obstacles farther than this are not measured (clearance caps here)
};

struct PhysicsSettings {
  // the robot's physics: the Featherstone multibody (the reference) or one chassis on ray-cast wheels
  robot::RobotModelKind robot_model = robot::RobotModelKind::Multibody;
  double step_s = 0.01;        // 100 Hz: see sim/README.md for the measured choice
  int solver_iterations = 30;  // fewer leave skid-steer turns 10-60 % slow (friction rows unconverged): see sim/README.md
  ContactSettings contacts;
};

}  // namespace romie::sim
