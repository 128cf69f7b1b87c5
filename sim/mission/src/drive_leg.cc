#include "sim/mission/src/drive_leg.h"

#include <algorithm>
#include <cmath>

#include "sim/mission/leg.h"
#include "sim/mission/wall_clock.h"
#include "sim/navigation/grid_planner.h"
#include "sim/navigation/turn_guard.h"

namespace romie::sim {

namespace {

// a fresh window around the robot when the map changed or the robot has moved off its centre
void refresh_grid(RunState& s, const Eigen::Vector2d& xy) {
  if (s.grid_built && s.grid_version == s.map.version() && (xy - s.grid.centre()).norm() < 0.15 * s.grid.settings().size_m) return;
  s.grid.build(s.map.tree(), xy);
  s.grid_version = s.map.version();
  s.grid_built = true;
}

// the local planner when the leg asks or new obstacles block the path; the leg's verdict on it
std::optional<SkipReason> local_planning(RunState& s, Leg& leg, const Eigen::Vector2d& xy) {
  Stopwatch w(&s.wall.local_planning);
  const double now = s.now_s();
  bool plan_now = leg.wants_plan(now);
  if (!plan_now && s.grid_version != s.map.version()) {  // new obstacles: is the path still clear?
    refresh_grid(s, xy);
    plan_now = !path_clear(s.grid, s.controller->path(), s.controller->progress());
  }
  if (!plan_now) return std::nullopt;
  refresh_grid(s, xy);
  const GridPath p = s.local_planner->plan(s.grid, xy, leg.goal());
  ++s.counters.local_plans;
  s.controller->set_path(p.status == PlanStatus::Found ? p.points : std::vector<Eigen::Vector2d>{});
  return leg.on_plan(now, p.status);
}

// the controller's command on the path, or a turn on the spot to look round when there is none
robot::Twist control(RunState& s, const Leg& leg, const BaseState& b, double v_max) {
  Stopwatch w(&s.wall.control);
  const Eigen::Vector2d xy = b.position.head<2>();
  const double clearance = clearance_at(s.grid, xy);
  const robot::RobotDescription& robot = s.scenario.robot;
  robot::Twist cmd{0, 0.4};
  if (leg.has_path())
    // the gap beyond the lethal band is what the controller slows down for
    cmd = s.controller->command({xy.x(), xy.y(), b.yaw}, b.v, std::max(0.0, clearance - s.grid.settings().lethal_radius_m), v_max,
                                robot.limits.max_yaw_rate);
  return guard_turn_in_place(s.grid, xy, b.yaw, clearance, robot.footprint.circumscribed_radius, cmd);
}

// back off if the map shows room behind, then plan afresh (turning is the controller's job)
void recover(RunState& s, Scheduler& scheduler, Leg& leg, const BaseState& b, double distance) {
  ++s.counters.recoveries;
  scheduler.record(StuckEvent{s.target_site, distance});
  const bool room = room_behind(s.grid, b.position.head<2>(), b.yaw, 1.4);
  scheduler.record(RecoveryEvent{s.target_site, leg.recoveries(), room});
  if (room) scheduler.drive_for({-0.3, 0}, 2.0);
  leg.recovered(s.now_s(), s.position());
}

LegResult skipped(RunState& s, const SkipReason& why) {
  s.physics->command({});
  return {LegResult::End::Skipped, why};
}

}  // namespace

LegResult drive_leg(RunState& s, Scheduler& scheduler, const Eigen::Vector2d& goal, double v_max) {
  const Eigen::Vector2d from = s.position();
  Leg leg(s.scenario.mission, goal, from, s.now_s(), v_max);
  s.controller->set_path({});
  ++s.leg;
  s.phase = Phase::Driving;
  if (s.target_site >= 0) scheduler.record(LegStartEvent{s.target_site, (goal - from).norm()});
  while (true) {
    const BaseState b = s.physics->base_state();
    const Eigen::Vector2d xy = b.position.head<2>();
    switch (leg.check(s.now_s(), xy)) {
      case LegCheck::TimeCap: return {LegResult::End::TimeCap, std::nullopt};
      case LegCheck::TimedOut: return {LegResult::End::Skipped, leg.timeout_reason()};
      case LegCheck::Reached: return {LegResult::End::Reached, std::nullopt};
      case LegCheck::Continue: break;
    }
    if (s.interrupt && s.interrupt->load(std::memory_order_relaxed)) return {LegResult::End::Interrupted, std::nullopt};
    if (scheduler.sense_due()) scheduler.sense();
    if (scheduler.control_due()) {
      if (const auto why = local_planning(s, leg, xy)) return skipped(s, *why);
      s.physics->command(control(s, leg, b, v_max));
      const LegProgress progress = leg.on_progress(s.now_s(), xy);
      if (progress == LegProgress::GiveUp) return skipped(s, leg.stuck_reason());
      if (progress == LegProgress::Recover) {
        recover(s, scheduler, leg, b, (goal - xy).norm());
        continue;
      }
    }
    scheduler.step();
  }
}

}  // namespace romie::sim
