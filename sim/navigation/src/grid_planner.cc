#include "sim/navigation/grid_planner.h"

#include <cmath>
#include <limits>
#include <queue>

namespace romie::sim {

std::string to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::Found: return "found";
    case PlanStatus::StartBlocked: return "start_blocked";
    case PlanStatus::GoalBlocked: return "goal_in_obstacle";
    case PlanStatus::NoPath: return "no_path";
  }
  return "?";
}

namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

double octile(const Eigen::Vector2i& a, const Eigen::Vector2i& b) {
  const double dx = std::abs(a.x() - b.x()), dy = std::abs(a.y() - b.y());
  return std::max(dx, dy) + (M_SQRT2 - 1) * std::min(dx, dy);
}

// the nearest non-lethal cell to c within `radius` cells (c itself if free), or (-1, -1)
Eigen::Vector2i nearest_free(const LocalGrid& grid, const Eigen::Vector2i& c, int radius) {
  Eigen::Vector2i best(-1, -1);
  double best_d = std::numeric_limits<double>::infinity();
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const Eigen::Vector2i q = c + Eigen::Vector2i(dx, dy);
      if (!grid.contains(q) || grid.lethal(q)) continue;
      const double d = dx * dx + dy * dy;
      if (d < best_d) best_d = d, best = q;
    }
  return best;
}

// where the segment start -> goal leaves the window, one cell inside its border
Eigen::Vector2d border_point(const LocalGrid& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  const double half = 0.5 * grid.side() * grid.settings().resolution_m - grid.settings().resolution_m;
  const Eigen::Vector2d lo = grid.centre().array() - half, hi = grid.centre().array() + half;
  const Eigen::Vector2d d = goal - start;
  double t = 1.0;
  for (int k = 0; k < 2; ++k) {
    if (d[k] > 1e-12) t = std::min(t, (hi[k] - start[k]) / d[k]);
    if (d[k] < -1e-12) t = std::min(t, (lo[k] - start[k]) / d[k]);
  }
  return start + std::max(0.0, t) * d;
}

// true if the straight segment a -> b crosses no lethal cell
bool segment_clear(const LocalGrid& grid, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double step = 0.5 * grid.settings().resolution_m;
  const int samples = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
  for (int k = 0; k <= samples; ++k) {
    const Eigen::Vector2i c = grid.cell_of(a + (b - a) * (static_cast<double>(k) / samples));
    if (!grid.contains(c) || grid.lethal(c)) return false;
  }
  return true;
}

// string pulling: from each kept point, jump to the farthest later point in straight view, so
// open ground gives straight lines rather than the grid's 45-degree staircase
std::vector<Eigen::Vector2d> shortcut(const LocalGrid& grid, const std::vector<Eigen::Vector2d>& path) {
  if (path.size() <= 2) return path;
  std::vector<Eigen::Vector2d> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !segment_clear(grid, path[i], path[j])) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

}  // namespace

GridPlanner::GridPlanner(int side)
    : side_(side),
      g_(static_cast<std::size_t>(side) * side),
      parent_(static_cast<std::size_t>(side) * side),
      closed_stamp_(static_cast<std::size_t>(side) * side, 0),
      seen_stamp_(static_cast<std::size_t>(side) * side, 0) {}

GridPath GridPlanner::plan(const LocalGrid& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  GridPath p = search(grid, start, goal, true);
  // the straight line's border cell can lie inside a pen the robot cannot enter (the unknown
  // inside of a container): then look for the best way out through the whole border
  if (p.status == PlanStatus::NoPath && !grid.contains(grid.cell_of(goal))) p = search(grid, start, goal, false);
  return p;
}

GridPath GridPlanner::search(const LocalGrid& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal, bool aim_along_line) {
  GridPath out;
  bool via_border = false;
  const int n = grid.side();
  if (n != side_) return out;  // sized for another grid
  Eigen::Vector2i s = grid.cell_of(start);
  if (!grid.contains(s)) return out;
  if (grid.lethal(s)) {
    s = nearest_free(grid, s, static_cast<int>(std::ceil(grid.settings().lethal_radius_m / grid.settings().resolution_m)) + 1);
    if (s.x() < 0) {
      out.status = PlanStatus::StartBlocked;
      return out;
    }
  }
  const Eigen::Vector2i goal_cell = grid.cell_of(goal);
  bool goal_inside = grid.contains(goal_cell);
  Eigen::Vector2i target = goal_cell;
  if (!goal_inside && aim_along_line) {
    // a far goal: aim where the straight line to it leaves the window, if the robot can stand
    // there; otherwise search for the best way out through the border
    const Eigen::Vector2d border = border_point(grid, start, goal);
    const Eigen::Vector2i b = grid.cell_of(border);
    if (grid.contains(b) && !grid.lethal(b)) target = b, goal_inside = true, via_border = true;
  }
  // a goal the robot cannot stand on (in a sensed obstacle or too close to one) fails loudly
  // rather than "succeeding" nearby
  if (goal_inside && !via_border && grid.lethal(goal_cell)) {
    out.status = PlanStatus::GoalBlocked;
    return out;
  }
  const double res = grid.settings().resolution_m;
  const Eigen::Vector2d goal_in_cells = (goal - grid.centre_of({0, 0})) / res;
  // heuristic in cells: octile to the target inside the window; straight-line to the goal outside
  auto h = [&](const Eigen::Vector2i& c) {
    if (goal_inside) return octile(c, target);
    return (goal_in_cells - c.cast<double>()).norm();
  };
  ++stamp_;
  using Item = std::pair<double, int>;  // f, cell index
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const int si = grid.index(s);
  g_[si] = 0;
  parent_[si] = -1;
  seen_stamp_[si] = stamp_;
  open.push({h(s), si});
  int reached = -1;
  double best_exit = std::numeric_limits<double>::infinity();
  expansions_ = 0;
  while (!open.empty()) {
    const auto [f, ci] = open.top();
    open.pop();
    if (closed_stamp_[ci] == stamp_) continue;
    if (f >= best_exit) break;  // no open cell can beat the best way out found
    closed_stamp_[ci] = stamp_;
    ++expansions_;
    const Eigen::Vector2i c(ci % n, ci / n);
    if (goal_inside && c == target) {
      reached = ci;
      break;
    }
    if (!goal_inside && (c.x() == 0 || c.y() == 0 || c.x() == n - 1 || c.y() == n - 1)) {
      const double exit = g_[ci] + h(c);  // leave the window here and go straight on
      if (exit < best_exit) best_exit = exit, reached = ci;
    }
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector2i q(c.x() + kDx[k], c.y() + kDy[k]);
      if (!grid.contains(q)) continue;
      const double step = grid.step_cost(q);
      if (!std::isfinite(step)) continue;
      if (k >= 4 && (grid.lethal({c.x() + kDx[k], c.y()}) || grid.lethal({c.x(), c.y() + kDy[k]}))) continue;  // no corner cutting
      const int qi = grid.index(q);
      if (closed_stamp_[qi] == stamp_) continue;
      const double g = g_[ci] + (k < 4 ? 1.0 : M_SQRT2) * step;
      if (seen_stamp_[qi] != stamp_ || g < g_[qi]) {
        seen_stamp_[qi] = stamp_;
        g_[qi] = g;
        parent_[qi] = ci;
        open.push({g + h(q), qi});
      }
    }
  }
  if (reached < 0) {
    out.status = PlanStatus::NoPath;
    return out;
  }
  std::vector<Eigen::Vector2d> reversed;
  for (int i = reached; i >= 0; i = parent_[i]) reversed.push_back(grid.centre_of({i % n, i / n}));
  out.points = shortcut(grid, std::vector<Eigen::Vector2d>(reversed.rbegin(), reversed.rend()));
  out.points.push_back(goal);
  out.cost = g_[reached] * res;
  out.reaches_goal = goal_inside && !via_border;
  out.status = PlanStatus::Found;
  return out;
}

bool path_clear(const LocalGrid& grid, const std::vector<Eigen::Vector2d>& path, std::size_t from_index) {
  const double step = 0.5 * grid.settings().resolution_m;
  for (std::size_t i = from_index; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d a = path[i], b = path[i + 1];
    const int samples = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int k = 0; k <= samples; ++k) {
      const Eigen::Vector2i c = grid.cell_of(a + (b - a) * (static_cast<double>(k) / samples));
      if (!grid.contains(c)) return true;  // beyond the window: unknown, taken as free
      if (grid.lethal(c)) return false;
    }
  }
  return true;
}

}  // namespace romie::sim
