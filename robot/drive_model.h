// Skid-steer drive: a (linear, angular) velocity command becomes left and right wheel speed
// targets, after clamping to the robot's speed limits and ramping at its acceleration limits.
// Pure maths, no physics: the Bullet motors take the wheel speeds (robot/bullet_robot.h).
#pragma once

namespace romie::robot {

struct Twist {
  double v = 0;      // m/s forward
  double omega = 0;  // rad/s counter-clockwise
};

struct DriveLimits {
  double max_speed = 1.0, max_accel = 0.5, max_yaw_rate = 1.0, max_yaw_accel = 1.0;
  double max_wheel_speed = 1e9;  // rad/s, from the wheel joints' velocity limits
};

struct DriveGeometry {
  double wheel_radius = 0.2;
  double track_width = 1.0;  // between the left and right wheel centres
  double track_scale = 1.0;  // effective track / geometric track (skid steering slips when it turns)
};

struct WheelSpeeds {
  double left = 0, right = 0;  // rad/s, positive drives forward
};

// the command within the speed limits; if a wheel would exceed its top speed, v and omega are
// scaled down together so the path's curvature is kept
Twist clamp_twist(const Twist& command, const DriveLimits& limits, const DriveGeometry& geometry);

// `current` moved toward `target` by at most rate * dt
double ramp(double current, double target, double rate, double dt);

// wheel speeds that realise a twist on a skid-steer base
WheelSpeeds wheel_speeds(const Twist& twist, const DriveGeometry& geometry);

// the drive's state: the command actually applied, ramped toward the latest target each step
class DriveModel {
 public:
  DriveModel(const DriveLimits& limits, const DriveGeometry& geometry) : limits_(limits), geometry_(geometry) {}

  void command(const Twist& target) { target_ = clamp_twist(target, limits_, geometry_); }
  // advance one step of dt seconds; returns the wheel speed targets for that step
  WheelSpeeds step(double dt);

  const Twist& applied() const { return applied_; }
  const Twist& target() const { return target_; }
  const DriveLimits& limits() const { return limits_; }
  const DriveGeometry& geometry() const { return geometry_; }

 private:
  DriveLimits limits_;
  DriveGeometry geometry_;
  Twist target_, applied_;
};

}  // namespace romie::robot
