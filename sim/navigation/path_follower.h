// Regulated pure pursuit (Macenski et al., 2023; Nav2's RegulatedPurePursuitController): steer
// toward a carrot one lookahead ahead on the path, slow down on tight curves, near obstacles and
// on the final approach, and turn in place first when the path starts behind the robot. The
// regulation rules are free functions, tested alone.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "robot/drive_model.h"
#include "sim/navigation/controller.h"
#include "sim/navigation/navigation_settings.h"

namespace romie::sim {

// lookahead distance for the current speed
double lookahead_distance(double speed, const FollowerSettings& s);
// curvature of the arc from the robot through `target` (target in the robot frame, x forward)
double pursuit_curvature(const Eigen::Vector2d& target_in_robot);
// the speed after the three regulations (never below min_speed unless v_max is)
double regulated_speed(double v_max, double curvature, double clearance_m, double remaining_m, const FollowerSettings& s);

class PathFollower final : public Controller {
 public:
  explicit PathFollower(const FollowerSettings& settings) : settings_(settings) {}

  void set_path(const std::vector<Eigen::Vector2d>& path) override;
  bool has_path() const { return path_.size() >= 2; }
  const std::vector<Eigen::Vector2d>& path() const override { return path_; }
  std::size_t progress() const override { return progress_; }

  // the command for this control step; `clearance_m` is the robot's distance to the nearest mapped obstacle
  robot::Twist command(const Pose2& pose, double speed, double clearance_m, double v_max, double omega_max) override;

 private:
  FollowerSettings settings_;
  std::vector<Eigen::Vector2d> path_;
  std::size_t progress_ = 0;  // index of the path segment the robot is on
};

}  // namespace romie::sim
