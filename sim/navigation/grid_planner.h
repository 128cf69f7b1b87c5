// A* on a LocalGrid: 8-connected, each step's length weighted by the cost of the cell entered,
// octile-distance heuristic (admissible: every cost multiplier is >= 1). A goal outside the
// window is reached through the best border cell, the rest assumed free (a straight line), so
// the robot always heads the right way and re-plans as the window moves.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/navigation/local_grid.h"
#include "sim/navigation/local_planner.h"

namespace romie::sim {

class GridPlanner final : public LocalPlanner {
 public:
  // buffers sized for grids of side `side` cells
  explicit GridPlanner(int side);

  // a start in a lethal cell (the robot grazing inflation) escapes to the nearest free cell first
  GridPath plan(const LocalGrid& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) override;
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
