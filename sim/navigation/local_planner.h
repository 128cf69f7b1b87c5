// The local planner's interface: a path from the robot to a goal across the local grid, with a
// typed outcome. Chosen by name in the scenario (navigation.local_planner); a second planner is a
// new file and one line in src/registry.cc.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace romie::sim {

class LocalGrid;

enum class PlanStatus { Found, StartBlocked, GoalBlocked, NoPath };

std::string to_string(PlanStatus s);

struct GridPath {
  PlanStatus status = PlanStatus::NoPath;
  std::vector<Eigen::Vector2d> points;  // world frame, from the start cell to the goal (or border) cell, then the goal
  double cost = 0;
  bool reaches_goal = false;            // false: ends on the window border toward the goal
};

class LocalPlanner {
 public:
  virtual ~LocalPlanner() = default;
  // a path from `start` toward `goal` (world frame) on the grid, or why there is none
  virtual GridPath plan(const LocalGrid& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) = 0;
};

// the planner registered under `name` with buffers for grids of side `grid_side` cells; nullptr
// for an unknown name
std::unique_ptr<LocalPlanner> make_local_planner(const std::string& name, int grid_side);
// the names make_local_planner knows, for messages
std::vector<std::string> local_planner_names();

}  // namespace romie::sim
