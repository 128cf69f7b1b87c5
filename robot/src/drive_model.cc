#include "robot/drive_model.h"

#include <algorithm>
#include <cmath>

namespace romie::robot {

Twist clamp_twist(const Twist& command, const DriveLimits& limits, const DriveGeometry& geometry) {
  Twist t{std::clamp(command.v, -limits.max_speed, limits.max_speed),
          std::clamp(command.omega, -limits.max_yaw_rate, limits.max_yaw_rate)};
  if (!std::isfinite(t.v) || !std::isfinite(t.omega)) return {};
  const WheelSpeeds w = wheel_speeds(t, geometry);
  const double fastest = std::max(std::abs(w.left), std::abs(w.right));
  if (fastest > limits.max_wheel_speed) {
    const double s = limits.max_wheel_speed / fastest;
    t.v *= s;
    t.omega *= s;
  }
  return t;
}

double ramp(double current, double target, double rate, double dt) {
  const double step = rate * dt;
  return current + std::clamp(target - current, -step, step);
}

WheelSpeeds wheel_speeds(const Twist& twist, const DriveGeometry& geometry) {
  const double half_track = 0.5 * geometry.track_width * geometry.track_scale;
  return {(twist.v - twist.omega * half_track) / geometry.wheel_radius,
          (twist.v + twist.omega * half_track) / geometry.wheel_radius};
}

WheelSpeeds DriveModel::step(double dt) {
  applied_.v = ramp(applied_.v, target_.v, limits_.max_accel, dt);
  applied_.omega = ramp(applied_.omega, target_.omega, limits_.max_yaw_accel, dt);
  return wheel_speeds(applied_, geometry_);
}

}  // namespace romie::robot
