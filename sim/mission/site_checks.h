// What can be told about a scenario's sites before any physics: the sites that lie inside or
// against an obstacle the world places (the robot could not stand there to drill).
#pragma once

#include <string>
#include <vector>

#include "sim/mission/scenario.h"
#include "sim/world/world_description.h"

namespace romie::sim {

struct SiteConflict {
  int site = -1;
  int obstacle = -1;      // index in the placed list
  double distance_m = 0;  // from the site to the obstacle's footprint (0: inside it)
  // "sites.csv:4: site 3 (P-03) lies inside obstacle 'container' (world.yaml:12)"
  std::string message;
};

// the sites within the robot's half-width of an obstacle's footprint
std::vector<SiteConflict> sites_against_obstacles(const Scenario& scenario, const std::vector<Obstacle>& obstacles);

}  // namespace romie::sim
