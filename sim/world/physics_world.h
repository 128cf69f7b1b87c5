// The Bullet world of one run: flat ground, static obstacles and the robot (the model the settings
// name: multibody or ray-cast wheels), stepped at a fixed step by a SimClock. Owns every Bullet object. The static description (WorldDescription,
// RobotDescription, the placed obstacles) is passed in and must outlive it; everything that
// changes during a run (poses, motors, contacts, clock) lives here.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "robot/drive_model.h"
#include "robot/robot_description.h"
#include "robot/robot_model.h"
#include "sim/world/contact_monitor.h"
#include "sim/world/sim_clock.h"
#include "sim/world/world_description.h"

class btDefaultCollisionConfiguration;
class btCollisionDispatcher;
class btBroadphaseInterface;
class btConstraintSolver;
class btDiscreteDynamicsWorld;
class btCollisionShape;
class btCollisionObject;
class btCollisionWorld;

namespace romie::sim {

// collision filter groups; lidar rays (issue 4) see ground and obstacles
constexpr int kGroundGroup = 1 << 6;
constexpr int kObstacleGroup = 1 << 7;
constexpr int kRobotGroup = 1 << 8;

// ground-truth state of base_link
struct BaseState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double roll = 0, pitch = 0, yaw = 0;
  double v = 0;      // forward speed along base_link's x (m/s)
  double omega = 0;  // yaw rate (rad/s)
};

class PhysicsWorld final {
 public:
  // robot placed with base_link above (start.x, start.y) at heading start.z (rad), wheels on the ground
  PhysicsWorld(const WorldDescription& world, const std::vector<Obstacle>& obstacles, const robot::RobotDescription& robot,
               const Eigen::Vector3d& start, const PhysicsSettings& settings);
  // it keeps a reference to the obstacles: a temporary list would dangle
  PhysicsWorld(const WorldDescription&, std::vector<Obstacle>&&, const robot::RobotDescription&, const Eigen::Vector3d&,
               const PhysicsSettings&) = delete;
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // the velocity command the drive model ramps toward from the next step on
  void command(const robot::Twist& twist) { drive_.command(twist); }
  // one fixed physics step: drive model -> wheel motors, auger feed, Bullet, contacts, clock
  void step();
  // hold still for `seconds` without stepping physics (drilling): the clock advances, the drive
  // command is reset to zero so the robot does not lurch afterwards
  void hold(double seconds);

  BaseState base_state() const;
  const SimClock& clock() const { return clock_; }
  const ContactMonitor& contacts() const { return contacts_; }
  robot::RobotModel& robot() { return *robot_; }
  const robot::RobotModel& robot() const { return *robot_; }
  const robot::DriveModel& drive() const { return drive_; }
  btDiscreteDynamicsWorld& bullet() { return *dynamics_; }
  // every obstacle, static, for the sensors' queries (the dynamics world holds only those near
  // the robot: Bullet's per-step passes visit every object in it)
  btCollisionWorld& sensing() { return *sensing_; }
  const PhysicsSettings& settings() const { return settings_; }
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  const WorldDescription& world() const { return world_; }

 private:
  const WorldDescription& world_;
  const std::vector<Obstacle>& obstacles_;
  PhysicsSettings settings_;
  SimClock clock_;
  robot::DriveModel drive_;
  std::unique_ptr<btDefaultCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> dynamics_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btCollisionObject>> statics_;  // ground first, then obstacles by id
  std::unique_ptr<btCollisionDispatcher> sensing_dispatcher_;
  std::unique_ptr<btBroadphaseInterface> sensing_broadphase_;
  std::unique_ptr<btCollisionWorld> sensing_;
  std::vector<std::unique_ptr<btCollisionObject>> sensed_;   // obstacles by id, in the sensing world
  // The dynamics world holds the obstacles within window_radius_m_ of window_centre_, re-centred
  // when the robot has moved kWindowSlack_m: every obstacle within the clearance horizon of any
  // robot part stays in it, so contacts and clearance are those of the whole field
  static constexpr double kWindowSlack_m = 2.0, kWindowMargin_m = 0.5;
  void update_window();
  std::vector<char> in_window_;
  Eigen::Vector2d window_centre_ = Eigen::Vector2d::Zero();
  double window_radius_m_ = 0;
  std::unique_ptr<robot::RobotModel> robot_;
  ContactMonitor contacts_;
};

}  // namespace romie::sim
