// Safety rules around the controller, as free functions on the local grid: how much room the
// robot has, and what a turn on the spot may do when something is close.
#pragma once

#include <Eigen/Core>

#include "robot/drive_model.h"
#include "sim/navigation/local_grid.h"

namespace romie::sim {

// the robot's distance to the nearest mapped obstacle at `xy` (the inflation radius, where costs
// end, when `xy` is outside the window)
double clearance_at(const LocalGrid& grid, const Eigen::Vector2d& xy);

// true if the cell `distance_m` straight behind the robot is in the window and not lethal
bool room_behind(const LocalGrid& grid, const Eigen::Vector2d& xy, double yaw, double distance_m);

// a turn on the spot sweeps the circumscribed circle (the wheels' outer corners): with a mapped
// obstacle inside it, back off at 0.2 m/s if there is room 1.2 m behind, else wait (a zero
// command); every other command passes unchanged
robot::Twist guard_turn_in_place(const LocalGrid& grid, const Eigen::Vector2d& xy, double yaw, double clearance_m,
                                 double circumscribed_radius_m, const robot::Twist& command);

}  // namespace romie::sim
