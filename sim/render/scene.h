// What a frame is drawn from: a run as its directory records it (sites, obstacles' footprints,
// the planned order, the trajectory, when each site was done), in local metres. The live run and
// `romie render` both read it from the run directory's files, so their frames are the same.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace romie::sim {

struct SceneSample {
  double t = 0, x = 0, y = 0, yaw = 0;
};

struct SceneSite {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  std::string label;  // its id, or its index
  // what became of it and when: "drilled" / "skipped" at t_done; "not_reached" at the run's end
  std::string status;
  double t_done = 0;
};

struct Scene {
  std::string name;
  std::vector<SceneSite> sites;
  std::vector<std::vector<Eigen::Vector2d>> obstacles;  // footprint outlines
  std::vector<int> planned_order;                       // the first plan's site order
  std::vector<SceneSample> trajectory;
  double front = 0.6, rear = -0.6, half_width = 0.5;    // the robot's footprint about base_link
  double end_t = 0;                                     // the run's last simulated time

  // the robot's recorded pose at t: the last sample at or before it
  SceneSample pose_at(double t) const;
  // "to_do", "drilled", "skipped" or "not_reached": what site i was at time t
  std::string status_at(int i, double t) const;
};

}  // namespace romie::sim
