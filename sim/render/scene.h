// What a frame is drawn from: a run as its directory records it (sites, obstacles' footprints,
// the planned order, the trajectory, when each site was done), in local metres. The live run and
// `romie render` both read it from the run directory's files, so their frames are the same.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace romie::sim {

struct SceneSample {
  double t = 0, x = 0, y = 0, yaw = 0, v = 0;
  int leg = 0;
  std::string phase;  // driving, drilling, recovering, waiting (trajectory.csv's)
  bool drilling() const { return phase == "drilling"; }
};

struct SceneSite {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  std::string label;  // its id, or its index
  // what became of it and when: "drilled" / "skipped" at t_done; "not_reached" at the run's end
  std::string status;
  double t_done = 0;
};

struct SceneObstacle {
  std::vector<Eigen::Vector2d> outline;  // its footprint
  double top = 1;                        // height of its top above the ground
  bool sphere = false;                   // a sphere of `radius` about `centre` (a boulder, partly sunk)
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0;
};

// one of the robot's shapes (its URDF's collision geometry, which is its visual geometry too)
struct SceneShape {
  enum class Kind { Box, Cylinder, Sphere } kind = Kind::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: extents; cylinder: radius, length (axis z); sphere: radius
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // in base_link, joints at zero, base_link on the ground
  bool auger = false;                                       // lowered by auger_drop_m while drilling
};

// what the robot knew at a frame's moment, when the live run recorded it (snapshots.overlays):
// its OctoMap's occupied voxels and the last lidar scan's returns, in local metres
struct SceneOverlay {
  struct Voxel {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double size = 0;
  };
  bool map = false, lidar = false;  // which of the two were recorded
  std::vector<Voxel> occupied;
  Eigen::Vector3d sensor = Eigen::Vector3d::Zero();      // where the scan was taken from
  std::vector<Eigen::Vector3d> obstacle_hits, ground_hits;  // beams that met nothing are left out
};

struct Scene {
  std::string name;
  std::vector<SceneSite> sites;
  std::vector<SceneObstacle> obstacles;
  std::vector<int> planned_order;                       // the first plan's site order
  std::vector<SceneSample> trajectory;
  double front = 0.6, rear = -0.6, half_width = 0.5;    // the robot's footprint about base_link
  std::vector<SceneShape> robot;                        // for the perspective camera
  double auger_drop_m = 0;                              // the auger's stroke
  double auger_feed_s = 0;                              // the time it takes to lower (or raise) it
  std::vector<std::pair<double, double>> drill_stops;   // each stop's drill_start and drill_end times
  double end_t = 0;                                     // the run's last simulated time

  // the robot's recorded pose at t: the last sample at or before it
  SceneSample pose_at(double t) const;
  // "to_do", "drilled", "skipped" or "not_reached": what site i was at time t
  std::string status_at(int i, double t) const;
  // how far the auger is lowered at t: down at its feed speed from drill_start, at the bottom of
  // its stroke while drilling, up again before drill_end (as the mission holds the clock)
  double auger_extension(double t) const;
};

// a polyline cut into dashes of `dash` with gaps of `gap` (same units), as line segments
// (begin, end): drawn explicitly, since GL's line stipple carries its phase from one draw to the
// next on llvmpipe, and a frame must not depend on what was drawn before it
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> dashes(const std::vector<Eigen::Vector3d>& line, double dash, double gap);

}  // namespace romie::sim
