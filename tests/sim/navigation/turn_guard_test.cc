#include "sim/navigation/turn_guard.h"

#include <gtest/gtest.h>

#include "sim/navigation/controller.h"
#include "sim/navigation/local_planner.h"

namespace romie::sim {
namespace {

TEST(TurnGuard, ATurnOnTheSpotNearAnObstacleBacksOffOrWaits) {
  LocalGrid grid(GridSettings{});  // lethal within 0.75 m
  grid.build_from_points({{1.0, 0.0}}, {0, 0});
  const double clearance = clearance_at(grid, {0, 0});
  EXPECT_NEAR(clearance, 0.9, 0.11);
  EXPECT_TRUE(room_behind(grid, {0, 0}, 0.0, 1.2));    // facing the obstacle: behind is clear
  EXPECT_FALSE(room_behind(grid, {0, 0}, M_PI, 1.2));  // facing away: behind is the obstacle
  const robot::Twist turn{0, 0.4};
  // inside the circumscribed circle (0.9 m + 0.1 m margin): back off when there is room, else wait
  const robot::Twist back = guard_turn_in_place(grid, {0, 0}, 0.0, clearance, 0.9, turn);
  EXPECT_DOUBLE_EQ(back.v, -0.2);
  EXPECT_DOUBLE_EQ(back.omega, 0.0);
  const robot::Twist wait = guard_turn_in_place(grid, {0, 0}, M_PI, clearance, 0.9, turn);
  EXPECT_DOUBLE_EQ(wait.v, 0.0);
  EXPECT_DOUBLE_EQ(wait.omega, 0.0);
  // a smaller robot turns freely there, and driving is never touched
  EXPECT_DOUBLE_EQ(guard_turn_in_place(grid, {0, 0}, 0.0, clearance, 0.5, turn).omega, 0.4);
  EXPECT_DOUBLE_EQ(guard_turn_in_place(grid, {0, 0}, 0.0, clearance, 0.9, {0.5, 0.2}).v, 0.5);
  // outside the window the clearance is where costs end
  EXPECT_DOUBLE_EQ(clearance_at(grid, {100, 0}), grid.settings().inflation_radius_m);
}

TEST(NavigationRegistry, TheDefaultsAreFoundByNameAndOthersAreNot) {
  EXPECT_NE(make_local_planner("astar", 10), nullptr);
  EXPECT_EQ(make_local_planner("dwa", 10), nullptr);
  EXPECT_NE(make_controller("regulated_pure_pursuit", FollowerSettings{}), nullptr);
  EXPECT_EQ(make_controller("mpc", FollowerSettings{}), nullptr);
  EXPECT_EQ(local_planner_names(), std::vector<std::string>{NavigationSettings{}.local_planner});
  EXPECT_EQ(controller_names(), std::vector<std::string>{NavigationSettings{}.controller});
  // the registered planner is the A* of grid_planner.h: it finds a path on an empty grid
  LocalGrid grid(GridSettings{});
  grid.build_from_points({}, {0, 0});
  EXPECT_EQ(make_local_planner("astar", grid.side())->plan(grid, {0, 0}, {5, 0}).status, PlanStatus::Found);
}

}  // namespace
}  // namespace romie::sim
