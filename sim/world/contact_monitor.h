// Contacts between the robot and obstacles, read from Bullet's contact manifolds after each step
// (the ground never counts), grouped into collision episodes: touching the same obstacle again
// within `merge_gap_s` continues the episode (a robot pushing on a boulder bounces). Also the
// clearance: the least distance from any robot collision primitive to any obstacle (GJK).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "sim/world/physics_settings.h"

class btCollisionWorld;
class btCollisionObject;

namespace romie::sim {

struct CollisionEpisode {
  double start_s = 0, end_s = 0;  // end: last touch so far
  int obstacle = -1;
  std::string obstacle_name, robot_part;  // the robot body that touched first
};

class ContactMonitor {
 public:
  // robot colliders carry kRobotUserIndexBase - body as user index, obstacles their id
  ContactMonitor(const ContactSettings& settings, std::vector<std::string> obstacle_names, std::vector<std::string> body_names);

  // inspect the world after a step at simulated time `now_s`
  void update(btCollisionWorld& world, const std::vector<btCollisionObject*>& robot_colliders, double now_s);

  const std::vector<CollisionEpisode>& episodes() const { return episodes_; }
  int collisions() const { return static_cast<int>(episodes_.size()); }
  // episodes started by the last update()
  int new_episodes() const { return new_episodes_; }
  double clearance_m() const { return clearance_; }
  double min_clearance_m() const { return min_clearance_; }
  // obstacles touched at the last update (ids)
  const std::vector<int>& touching() const { return touching_; }

 private:
  void measure_clearance(btCollisionWorld& world, const std::vector<btCollisionObject*>& robot_colliders);

  ContactSettings settings_;
  std::vector<std::string> obstacle_names_, body_names_;
  std::vector<int> open_episode_;      // per obstacle: index into episodes_ of its latest episode, or -1
  std::vector<CollisionEpisode> episodes_;
  std::vector<int> touching_;
  std::vector<const btCollisionObject*> candidates_;
  int new_episodes_ = 0;
  double clearance_ = std::numeric_limits<double>::infinity();
  double min_clearance_ = std::numeric_limits<double>::infinity();
};

}  // namespace romie::sim
