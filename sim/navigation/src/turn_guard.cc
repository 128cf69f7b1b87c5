#include "sim/navigation/turn_guard.h"

#include <cmath>

namespace romie::sim {

double clearance_at(const LocalGrid& grid, const Eigen::Vector2d& xy) {
  const Eigen::Vector2i cell = grid.cell_of(xy);
  return grid.contains(cell) ? grid.clearance(cell) : grid.settings().inflation_radius_m;
}

bool room_behind(const LocalGrid& grid, const Eigen::Vector2d& xy, double yaw, double distance_m) {
  const Eigen::Vector2i behind = grid.cell_of(xy - distance_m * Eigen::Vector2d(std::cos(yaw), std::sin(yaw)));
  return grid.contains(behind) && !grid.lethal(behind);
}

robot::Twist guard_turn_in_place(const LocalGrid& grid, const Eigen::Vector2d& xy, double yaw, double clearance_m,
                                 double circumscribed_radius_m, const robot::Twist& command) {
  if (command.v != 0 || command.omega == 0 || clearance_m >= circumscribed_radius_m + 0.1) return command;
  return room_behind(grid, xy, yaw, 1.2) ? robot::Twist{-0.2, 0} : robot::Twist{};
}

}  // namespace romie::sim
