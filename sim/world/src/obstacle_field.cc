// place_obstacles: the explicit obstacles, then each generated field by seeded rejection sampling
#include <cmath>
#include <random>
#include <unordered_map>

#include "common/input_error.h"
#include "sim/world/world_description.h"

namespace romie::sim {

double Obstacle::footprint_radius() const {
  switch (shape) {
    case ShapeKind::Box: return 0.5 * std::hypot(size.x(), size.y());
    case ShapeKind::Cylinder: return size.x();
    case ShapeKind::Sphere: return centre.z() >= 0 ? size.x() : std::sqrt(std::max(0.0, size.x() * size.x() - centre.z() * centre.z()));
  }
  return 0;
}

double Obstacle::top() const {
  switch (shape) {
    case ShapeKind::Box: return centre.z() + 0.5 * size.z();
    case ShapeKind::Cylinder: return centre.z() + 0.5 * size.y();
    case ShapeKind::Sphere: return centre.z() + size.x();
  }
  return 0;
}

double Obstacle::footprint_distance(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d d = p - centre.head<2>();
  if (shape != ShapeKind::Box) return std::max(0.0, d.norm() - footprint_radius());
  // into the box's frame, then the distance to its rectangle
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  const Eigen::Vector2d outside = (local.cwiseAbs() - 0.5 * size.head<2>()).cwiseMax(0.0);
  return outside.norm();
}

namespace {

// uniform in [lo, hi) from 53 random bits: the same numbers from every standard library
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
}

// keep-out points bucketed on a square grid, so a candidate is checked against its neighbours only
class PointGrid {
 public:
  PointGrid(const std::vector<Eigen::Vector2d>& points, double cell) : points_(points), cell_(std::max(cell, 1e-3)) {
    for (std::size_t i = 0; i < points_.size(); ++i) cells_[key(cell_of(points_[i]))].push_back(static_cast<int>(i));
  }
  // true when some point lies closer than `distance` to p (distance <= the grid cell)
  bool any_within(const Eigen::Vector2d& p, double distance) const {
    const Eigen::Vector2i c = cell_of(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find(key({c.x() + dx, c.y() + dy}));
        if (it == cells_.end()) continue;
        for (int i : it->second)
          if ((points_[i] - p).squaredNorm() < distance * distance) return true;
      }
    return false;
  }

 private:
  Eigen::Vector2i cell_of(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::floor(p.x() / cell_)), static_cast<int>(std::floor(p.y() / cell_))};
  }
  static std::uint64_t key(const Eigen::Vector2i& c) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x())) << 32) | static_cast<std::uint32_t>(c.y());
  }
  const std::vector<Eigen::Vector2d>& points_;
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

Obstacle draw_shape(const ObstacleField& f, std::mt19937_64& rng) {
  Obstacle o;
  o.shape = f.shape;
  o.line = f.line;
  const double s = uniform(rng, f.size_lo, f.size_hi);
  switch (f.shape) {
    case ShapeKind::Sphere:
      o.size = {s, 0, 0};
      o.centre.z() = s * (1 - f.sink);
      break;
    case ShapeKind::Cylinder: {
      const double h = uniform(rng, f.height_lo, f.height_hi);
      o.size = {s, h, 0};
      o.centre.z() = 0.5 * h;
      break;
    }
    case ShapeKind::Box: {
      const double h = uniform(rng, f.height_lo, f.height_hi);
      o.size = {s, uniform(rng, f.size_lo, f.size_hi), h};
      o.centre.z() = 0.5 * h;
      break;
    }
  }
  o.yaw = uniform(rng, -M_PI, M_PI);
  return o;
}

constexpr int kTriesPerObstacle = 200;

}  // namespace

std::vector<Obstacle> place_obstacles(const WorldDescription& world, const std::vector<Eigen::Vector2d>& keep_out) {
  std::vector<Obstacle> placed = world.obstacles;
  std::vector<Eigen::Vector2d> points = world.keep_out;
  points.insert(points.end(), keep_out.begin(), keep_out.end());
  for (std::size_t fi = 0; fi < world.fields.size(); ++fi) {
    const ObstacleField& f = world.fields[fi];
    const double widest = f.shape == ShapeKind::Box ? M_SQRT1_2 * f.size_hi : f.size_hi;  // largest footprint radius
    const PointGrid grid(points, f.keep_out_m + widest + 1e-9);
    if (f.around_sites_m > 0 && points.empty())
      throw InputError(world.path, f.line, "generate '" + f.name + "': around_sites_m needs sites (the world's `sites` or a scenario's)");
    std::mt19937_64 rng(f.seed * 0x9E3779B97F4A7C15ULL + fi);
    for (long k = 0; k < f.count; ++k) {
      bool ok = false;
      for (int t = 0; t < kTriesPerObstacle && !ok; ++t) {
        Obstacle o = draw_shape(f, rng);
        const double r = o.footprint_radius();
        Eigen::Vector2d p;
        if (f.around_sites_m > 0) {  // uniform over the disc of radius around_sites_m about a random site
          const Eigen::Vector2d& site = points[static_cast<std::size_t>(uniform(rng, 0, static_cast<double>(points.size())))];
          const double a = uniform(rng, -M_PI, M_PI), d = f.around_sites_m * std::sqrt(uniform(rng, 0, 1));
          p = site + d * Eigen::Vector2d(std::cos(a), std::sin(a));
          if (p.x() < f.area_min.x() || p.y() < f.area_min.y() || p.x() > f.area_max.x() || p.y() > f.area_max.y()) continue;
        } else {
          p = {uniform(rng, f.area_min.x(), f.area_max.x()), uniform(rng, f.area_min.y(), f.area_max.y())};
        }
        if (!world.inside_ground(p) || grid.any_within(p, f.keep_out_m + r)) continue;
        o.centre.x() = p.x();
        o.centre.y() = p.y();
        o.id = static_cast<int>(placed.size());
        o.name = f.name + "-" + std::to_string(k);
        placed.push_back(o);
        ok = true;
      }
      if (!ok)
        throw InputError(world.path, f.line,
                         "generate '" + f.name + "': placed only " + std::to_string(k) + " of " + std::to_string(f.count) +
                             " obstacles; the keep-out zones leave too little room in its area");
    }
  }
  for (std::size_t i = 0; i < placed.size(); ++i) placed[i].id = static_cast<int>(i);
  return placed;
}

std::vector<Eigen::Vector2d> keep_out_points(const WorldDescription& world, const std::vector<Eigen::Vector2d>& sites) {
  if (!sites.empty() || !world.start) return sites;
  return {world.start->head<2>()};
}

}  // namespace romie::sim
