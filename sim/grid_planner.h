// A* on a LocalGrid: 8-connected, each step's length weighted by the cost of the cell entered,
// octile-distance heuristic (admissible: every cost multiplier is >= 1). A goal outside the
// window is reached through the best border cell, the rest assumed free (a straight line), so
// the robot always heads the right way and re-plans as the window moves.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/local_grid.h"

namespace romie::sim {

enum class PlanStatus { Found, StartBlocked, GoalBlocked, NoPath };

std::string to_string(PlanStatus s);

struct GridPath {
  PlanStatus status = PlanStatus::NoPath;
  std::vector<Eigen::Vector2d> points;  // world frame, from the start cell to the goal (or border) cell, then the goal
  double cost = 0;
  bool reaches_goal = false;            // false: ends on the window border toward the goal
};

class GridPlanner {
 public:
  // buffers sized for grids of side `side` cells
  explicit GridPlanner(int side);

  // a start in a lethal cell (the robot grazing inflation) escapes to the nearest free cell first
  GridPath plan(const LocalGrid& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal);
  long expansions() const { return expansions_; }

 private:
  // one A* run; a far goal is aimed at along the straight line (aim_along_line) or through the best border cell
  GridPath search(const LocalGrid& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal, bool aim_along_line);

  int side_;
  std::vector<double> g_;
  std::vector<int> parent_;
  std::vector<int> closed_stamp_, seen_stamp_;
  int stamp_ = 0;
  long expansions_ = 0;
};

// true if every cell along the polyline (sampled at half the grid resolution) is free of lethal cost
bool path_clear(const LocalGrid& grid, const std::vector<Eigen::Vector2d>& path, std::size_t from_index);

}  // namespace romie::sim
