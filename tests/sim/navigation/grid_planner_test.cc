#include "sim/navigation/grid_planner.h"

#include <cmath>

#include <gtest/gtest.h>

namespace romie::sim {
namespace {

// occupied points every 5 cm along a segment
void segment(std::vector<Eigen::Vector2d>* pts, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const int n = static_cast<int>(std::ceil((b - a).norm() / 0.05));
  for (int i = 0; i <= n; ++i) pts->push_back(a + (b - a) * (static_cast<double>(i) / n));
}

double length(const std::vector<Eigen::Vector2d>& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

TEST(LocalGrid, DistanceTransformMeasuresClearance) {
  LocalGrid grid(GridSettings{});
  grid.build_from_points({{3.0, 0.0}}, {0, 0});
  EXPECT_TRUE(grid.occupied(grid.cell_of({3.0, 0.0})));
  EXPECT_NEAR(grid.clearance(grid.cell_of({2.0, 0.0})), 0.9, 0.11);  // one metre minus half a cell
  EXPECT_TRUE(grid.lethal(grid.cell_of({2.5, 0.0})));
  EXPECT_FALSE(grid.lethal(grid.cell_of({1.5, 0.0})));
  EXPECT_GT(grid.step_cost(grid.cell_of({1.9, 0.0})), 1.0);   // inflated
  EXPECT_DOUBLE_EQ(grid.step_cost(grid.cell_of({0.0, 0.0})), 1.0);  // clear
}

TEST(GridPlanner, FindsTheDetourAroundAWall) {
  LocalGrid grid(GridSettings{});
  std::vector<Eigen::Vector2d> wall;
  segment(&wall, {5, -4}, {5, 4});
  grid.build_from_points(wall, {0, 0});
  GridPlanner planner(grid.side());
  const GridPath p = planner.plan(grid, {0, 0}, {10, 0});
  ASSERT_EQ(p.status, PlanStatus::Found);
  EXPECT_TRUE(p.reaches_goal);
  EXPECT_TRUE(path_clear(grid, p.points, 0));
  EXPECT_GT(length(p.points), 2 * std::hypot(5.0, 4.75) - 0.5);  // round an end of the wall
  EXPECT_LT(length(p.points), 18.0);
  double widest = 0;
  for (const auto& q : p.points) widest = std::max(widest, std::abs(q.y()));
  EXPECT_GT(widest, 4.0 + GridSettings{}.lethal_radius_m - 0.2);
}

TEST(GridPlanner, ReportsNoPathWhenTheGoalIsEnclosed) {
  LocalGrid grid(GridSettings{});
  std::vector<Eigen::Vector2d> pen;  // a 6 m square pen around the goal at (6, 0)
  segment(&pen, {3, -3}, {9, -3});
  segment(&pen, {9, -3}, {9, 3});
  segment(&pen, {9, 3}, {3, 3});
  segment(&pen, {3, 3}, {3, -3});
  grid.build_from_points(pen, {0, 0});
  GridPlanner planner(grid.side());
  EXPECT_EQ(planner.plan(grid, {0, 0}, {6, 0}).status, PlanStatus::NoPath);
  // and from inside, the robot is boxed in
  EXPECT_EQ(planner.plan(grid, {6, 0}, {0, 0}).status, PlanStatus::NoPath);
}

TEST(GridPlanner, AGoalInsideAnObstacleFailsLoudly) {
  LocalGrid grid(GridSettings{});
  std::vector<Eigen::Vector2d> block;
  for (double x = 4; x <= 6; x += 0.1)
    for (double y = -1; y <= 1; y += 0.1) block.push_back({x, y});
  grid.build_from_points(block, {0, 0});
  GridPlanner planner(grid.side());
  EXPECT_EQ(planner.plan(grid, {0, 0}, {5, 0}).status, PlanStatus::GoalBlocked);
  EXPECT_EQ(planner.plan(grid, {0, 0}, {5, 1.4}).status, PlanStatus::GoalBlocked);  // against it, within the lethal band
}

TEST(GridPlanner, AFarGoalIsApproachedThroughTheWindowBorder) {
  LocalGrid grid(GridSettings{});  // 24 m window: border 12 m out
  grid.build_from_points({}, {0, 0});
  GridPlanner planner(grid.side());
  const GridPath p = planner.plan(grid, {0, 0}, {100, 30});
  ASSERT_EQ(p.status, PlanStatus::Found);
  EXPECT_FALSE(p.reaches_goal);
  EXPECT_EQ(p.points.back(), Eigen::Vector2d(100, 30));
  const Eigen::Vector2d exit = p.points[p.points.size() - 2];
  EXPECT_NEAR(exit.x(), 11.9, 0.2);                     // the border toward the goal
  EXPECT_NEAR(exit.y() / exit.x(), 0.3, 0.05);          // on the straight line to it
  EXPECT_LT(planner.expansions(), 2000);                // A*, not a flood of the 14 400 cells
}

TEST(GridPlanner, AFarGoalBehindAPenIsReachedRoundIt) {
  LocalGrid grid(GridSettings{});
  std::vector<Eigen::Vector2d> pen;  // a 6 m square pen where the line to the far goal leaves the window
  segment(&pen, {8, -3}, {14, -3});
  segment(&pen, {14, -3}, {14, 3});
  segment(&pen, {14, 3}, {8, 3});
  segment(&pen, {8, 3}, {8, -3});
  grid.build_from_points(pen, {0, 0});
  GridPlanner planner(grid.side());
  const GridPath p = planner.plan(grid, {0, 0}, {60, 0});
  ASSERT_EQ(p.status, PlanStatus::Found);
  std::vector<Eigen::Vector2d> in_window(p.points.begin(), p.points.end() - 1);
  EXPECT_TRUE(path_clear(grid, in_window, 0));
  EXPECT_GT(std::abs(in_window.back().y()), 3.0);  // leaves the window beside the pen, not into it
}

TEST(GridPlanner, PathClearNoticesANewObstacle) {
  LocalGrid grid(GridSettings{});
  grid.build_from_points({}, {0, 0});
  GridPlanner planner(grid.side());
  const GridPath p = planner.plan(grid, {0, 0}, {8, 0});
  ASSERT_EQ(p.status, PlanStatus::Found);
  EXPECT_TRUE(path_clear(grid, p.points, 0));
  grid.build_from_points({{4, 0}}, {0, 0});
  EXPECT_FALSE(path_clear(grid, p.points, 0));
}

}  // namespace
}  // namespace romie::sim
