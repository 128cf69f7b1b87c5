// A spinning lidar simulated by ray casts against the Bullet world's obstacles (Bullet's
// btCollisionWorld::rayTestSingle): `layers` rings of `beams` beams over the horizontal and
// vertical fields of view, seeded Gaussian range noise. The ground is the plane z = 0 of a flat
// world: a beam that points down ends where it meets it (a ground return, not an obstacle).
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "robot/robot_description.h"

class btCollisionWorld;
class btCollisionObject;

namespace romie::sim {

struct LidarReturn {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // world frame
  double range = 0;
  bool obstacle = false;  // false: the beam met the ground, or nothing within max range (point at max range)
};

struct LidarScan {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // sensor position, world frame
  std::vector<LidarReturn> returns;                  // layers x beams, layer-major
  int obstacle_hits = 0;
};

class Lidar {
 public:
  explicit Lidar(const robot::LidarParams& params);

  // one scan from the sensor's world pose; `obstacle_mask` selects what beams can hit; noise from `rng`
  void scan(btCollisionWorld& world, const Eigen::Isometry3d& sensor_pose, int obstacle_mask, std::mt19937_64& rng,
            LidarScan* out);

  const robot::LidarParams& params() const { return params_; }
  int beam_count() const { return static_cast<int>(directions_.size()); }

 private:
  robot::LidarParams params_;
  std::vector<Eigen::Vector3d> directions_;  // unit beam directions in the sensor frame
  std::vector<double> azimuths_;             // of each beam, sensor frame
  std::vector<const btCollisionObject*> candidates_;
  std::vector<double> lengths_, fractions_;  // per beam, this scan: ray length and nearest hit (1 = none)
};

}  // namespace romie::sim
