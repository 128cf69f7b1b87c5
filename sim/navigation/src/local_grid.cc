#include "sim/navigation/local_grid.h"

#include <algorithm>
#include <cmath>

#include <octomap/OcTree.h>

namespace romie::sim {

LocalGrid::LocalGrid(const GridSettings& settings)
    : settings_(settings),
      n_(std::max(3, static_cast<int>(std::lround(settings.size_m / settings.resolution_m)))),
      occupied_(static_cast<std::size_t>(n_) * n_, 0),
      distance_(static_cast<std::size_t>(n_) * n_, 0.f) {}

Eigen::Vector2i LocalGrid::cell_of(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d q = (p - origin_) / settings_.resolution_m;
  return {static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y()))};
}

Eigen::Vector2d LocalGrid::centre_of(const Eigen::Vector2i& c) const {
  return origin_ + settings_.resolution_m * (c.cast<double>() + Eigen::Vector2d(0.5, 0.5));
}

double LocalGrid::step_cost(const Eigen::Vector2i& c) const {
  const double d = distance_[index(c)];
  if (d < settings_.lethal_radius_m) return std::numeric_limits<double>::infinity();
  if (d >= settings_.inflation_radius_m) return 1.0;
  const double x = (settings_.inflation_radius_m - d) / (settings_.inflation_radius_m - settings_.lethal_radius_m);
  return 1.0 + settings_.inflation_weight * x * x;
}

void LocalGrid::mark(const Eigen::Vector2d& p) {
  const Eigen::Vector2i c = cell_of(p);
  if (!contains(c)) return;
  std::uint8_t& cell = occupied_[index(c)];
  if (!cell) cell = 1, ++occupied_count_;
}

void LocalGrid::build(const octomap::OcTree& tree, const Eigen::Vector2d& centre) {
  centre_ = centre;
  origin_ = centre - Eigen::Vector2d::Constant(0.5 * n_ * settings_.resolution_m);
  std::fill(occupied_.begin(), occupied_.end(), 0);
  occupied_count_ = 0;
  const double half = 0.5 * n_ * settings_.resolution_m;
  const octomap::point3d lo(centre.x() - half, centre.y() - half, settings_.z_min_m);
  const octomap::point3d hi(centre.x() + half, centre.y() + half, settings_.z_max_m);
  for (auto it = tree.begin_leafs_bbx(lo, hi), end = tree.end_leafs_bbx(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double size = it.getSize();
    const octomap::point3d c = it.getCoordinate();
    if (size <= settings_.resolution_m) {
      mark({c.x(), c.y()});
      continue;
    }
    // a pruned leaf bigger than a grid cell: mark every cell it covers
    for (double x = c.x() - 0.5 * size + 0.5 * settings_.resolution_m; x < c.x() + 0.5 * size; x += settings_.resolution_m)
      for (double y = c.y() - 0.5 * size + 0.5 * settings_.resolution_m; y < c.y() + 0.5 * size; y += settings_.resolution_m) mark({x, y});
  }
  distance_transform();
}

void LocalGrid::build_from_points(const std::vector<Eigen::Vector2d>& occupied, const Eigen::Vector2d& centre) {
  centre_ = centre;
  origin_ = centre - Eigen::Vector2d::Constant(0.5 * n_ * settings_.resolution_m);
  std::fill(occupied_.begin(), occupied_.end(), 0);
  occupied_count_ = 0;
  for (const Eigen::Vector2d& p : occupied) mark(p);
  distance_transform();
}

void LocalGrid::distance_transform() {
  // chamfer distances (1, sqrt 2) in cells: a forward and a backward sweep; within 8 % of Euclidean
  const float far = static_cast<float>(settings_.inflation_radius_m / settings_.resolution_m) + 2.f;
  for (std::size_t i = 0; i < distance_.size(); ++i) distance_[i] = occupied_[i] ? 0.f : far;
  const float d1 = 1.f, d2 = static_cast<float>(M_SQRT2);
  auto at = [&](int x, int y) -> float& { return distance_[static_cast<std::size_t>(y) * n_ + x]; };
  for (int y = 0; y < n_; ++y)
    for (int x = 0; x < n_; ++x) {
      float& v = at(x, y);
      if (x > 0) v = std::min(v, at(x - 1, y) + d1);
      if (y > 0) {
        v = std::min(v, at(x, y - 1) + d1);
        if (x > 0) v = std::min(v, at(x - 1, y - 1) + d2);
        if (x + 1 < n_) v = std::min(v, at(x + 1, y - 1) + d2);
      }
    }
  for (int y = n_ - 1; y >= 0; --y)
    for (int x = n_ - 1; x >= 0; --x) {
      float& v = at(x, y);
      if (x + 1 < n_) v = std::min(v, at(x + 1, y) + d1);
      if (y + 1 < n_) {
        v = std::min(v, at(x, y + 1) + d1);
        if (x + 1 < n_) v = std::min(v, at(x + 1, y + 1) + d2);
        if (x > 0) v = std::min(v, at(x - 1, y + 1) + d2);
      }
    }
  // cells to metres; an occupied cell's own extent counts half a cell
  const float res = static_cast<float>(settings_.resolution_m);
  for (float& v : distance_) v = std::max(0.f, (v - 0.5f) * res);
}

}  // namespace romie::sim
