// The mission's calls to the global planner: the first visiting order over all sites, and the
// remaining sites re-ordered from where the robot stands after a skip.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/mission/scenario.h"

namespace romie::sim {

struct RoutePlan {
  std::vector<int> order;  // site indices
  double length_m = 0;
  std::string solver;
  std::optional<std::string> learning;  // a Q-learner's setting, by name
};

// the first order, start site first: the scenario's solver and objective on its sites (geodesic
// when they are lat/lon), seeded with `seed`
RoutePlan plan_route(const Scenario& scenario, std::uint64_t seed);

// `remaining` re-ordered from `from` (planar metres in the world frame), ending on the start site
// when the mission returns there; the `replans`-th re-plan is seeded with seed + replans. One
// remaining site without a way back is kept as it is (length_m absent).
struct Replan {
  std::vector<int> order;
  std::optional<double> length_m;
};
Replan replan_route(const Scenario& scenario, std::uint64_t seed, int replans, const Eigen::Vector2d& from, const std::vector<int>& remaining);

}  // namespace romie::sim
