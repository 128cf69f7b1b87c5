#include "sim/navigation/path_follower.h"

#include <algorithm>
#include <cmath>

namespace romie::sim {

double lookahead_distance(double speed, const FollowerSettings& s) {
  return std::clamp(std::abs(speed) * s.lookahead_time_s, s.min_lookahead_m, s.max_lookahead_m);
}

double pursuit_curvature(const Eigen::Vector2d& t) {
  const double d2 = t.squaredNorm();
  return d2 > 1e-12 ? 2.0 * t.y() / d2 : 0.0;
}

double regulated_speed(double v_max, double curvature, double clearance_m, double remaining_m, const FollowerSettings& s) {
  double v = v_max;
  const double radius = std::abs(curvature) > 1e-9 ? 1.0 / std::abs(curvature) : 1e9;
  if (radius < s.regulated_min_radius_m) v *= radius / s.regulated_min_radius_m;
  if (clearance_m < s.slow_clearance_m) v *= std::max(0.0, clearance_m) / s.slow_clearance_m;
  if (remaining_m < s.approach_distance_m) v *= remaining_m / s.approach_distance_m;
  return std::min(v_max, std::max(v, s.min_speed_mps));
}

void PathFollower::set_path(const std::vector<Eigen::Vector2d>& path) {
  path_ = path;
  progress_ = 0;
}

robot::Twist PathFollower::command(const Pose2& pose, double speed, double clearance_m, double v_max, double omega_max) {
  if (!has_path()) return {};
  const Eigen::Vector2d p(pose.x, pose.y);
  // advance along the path: the closest segment at or after the current one (a few ahead at most)
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_seg = progress_;
  Eigen::Vector2d foot = path_[progress_];
  for (std::size_t i = progress_; i + 1 < path_.size() && i < progress_ + 40; ++i) {
    const Eigen::Vector2d a = path_[i], ab = path_[i + 1] - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    const Eigen::Vector2d q = a + t * ab;
    const double d = (q - p).squaredNorm();
    if (d < best) best = d, best_seg = i, foot = q;
  }
  progress_ = best_seg;
  // the carrot: one lookahead of arc length beyond the foot point (the path's end if nearer)
  double left = lookahead_distance(speed, settings_);
  Eigen::Vector2d carrot = path_.back();
  Eigen::Vector2d from = foot;
  for (std::size_t i = progress_; i + 1 < path_.size(); ++i) {
    const double seg = (path_[i + 1] - from).norm();
    if (seg >= left) {
      carrot = from + (path_[i + 1] - from) * (left / seg);
      break;
    }
    left -= seg;
    from = path_[i + 1];
  }
  const double remaining = (path_.back() - p).norm();  // to the path's end, as the crow flies
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const Eigen::Vector2d d = carrot - p;
  const Eigen::Vector2d target(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  const double heading_error = std::atan2(target.y(), target.x());
  if (std::abs(heading_error) > settings_.rotate_in_place_rad)
    return {0.0, std::clamp(settings_.rotate_gain * heading_error, -omega_max, omega_max)};
  const double k = pursuit_curvature(target);
  double v = regulated_speed(v_max, k, clearance_m, remaining, settings_);
  if (std::abs(v * k) > omega_max) v = omega_max / std::abs(k);
  return {v, v * k};
}

}  // namespace romie::sim
