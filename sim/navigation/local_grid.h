// A 2D occupancy window around the robot, sliced from the OctoMap over the height band of the
// robot's body, with each cell's distance to the nearest occupied cell (a two-pass chamfer
// distance transform), from which the planner's costs come: lethal closer than the robot's
// inscribed radius plus a margin, a rising penalty out to the inflation radius.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "sim/navigation/navigation_settings.h"

namespace octomap {
class OcTree;
}

namespace romie::sim {

class LocalGrid {
 public:
  explicit LocalGrid(const GridSettings& settings);

  // rebuild around `centre` from the map's occupied leaves in the height band
  void build(const octomap::OcTree& tree, const Eigen::Vector2d& centre);
  // the same from explicit occupied points (tests, and cells marked by hand)
  void build_from_points(const std::vector<Eigen::Vector2d>& occupied, const Eigen::Vector2d& centre);

  int side() const { return n_; }
  bool contains(const Eigen::Vector2i& c) const { return c.x() >= 0 && c.y() >= 0 && c.x() < n_ && c.y() < n_; }
  Eigen::Vector2i cell_of(const Eigen::Vector2d& p) const;
  Eigen::Vector2d centre_of(const Eigen::Vector2i& c) const;
  int index(const Eigen::Vector2i& c) const { return c.y() * n_ + c.x(); }
  // distance (m) from the cell to the nearest occupied cell, capped at the inflation radius
  double clearance(const Eigen::Vector2i& c) const { return distance_[index(c)]; }
  bool lethal(const Eigen::Vector2i& c) const { return distance_[index(c)] < settings_.lethal_radius_m; }
  // multiplier >= 1 on the length of a step into the cell (infinite when lethal)
  double step_cost(const Eigen::Vector2i& c) const;
  bool occupied(const Eigen::Vector2i& c) const { return occupied_[index(c)] != 0; }
  const Eigen::Vector2d& centre() const { return centre_; }
  const GridSettings& settings() const { return settings_; }
  int occupied_cells() const { return occupied_count_; }

 private:
  void mark(const Eigen::Vector2d& p);
  void distance_transform();

  GridSettings settings_;
  int n_;
  Eigen::Vector2d centre_ = Eigen::Vector2d::Zero(), origin_ = Eigen::Vector2d::Zero();  // origin_: corner of cell (0, 0)
  std::vector<std::uint8_t> occupied_;
  std::vector<float> distance_;
  int occupied_count_ = 0;
};

}  // namespace romie::sim
