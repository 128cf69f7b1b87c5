#include "sim/mission.h"

#include <chrono>
#include <cmath>
#include <memory>

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include "planner/plan.h"

namespace romie::sim {

namespace {

using WallClock = std::chrono::steady_clock;

// wall time spent per component, for the report (never read by the simulation)
struct WallTimes {
  double physics = 0, lidar = 0, mapping = 0, local_planning = 0, control = 0, route_planning = 0;
};

class Stopwatch {
 public:
  explicit Stopwatch(double* total) : total_(total), start_(WallClock::now()) {}
  ~Stopwatch() { *total_ += std::chrono::duration<double>(WallClock::now() - start_).count(); }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

 private:
  double* total_;
  WallClock::time_point start_;
};

enum class LegEnd { Reached, Skipped, TimeCap };

long steps_per(double rate_hz, double step_s) { return std::max(1L, std::lround(1.0 / (rate_hz * step_s))); }

class MissionRun {
 public:
  MissionRun(const Scenario& s, std::uint64_t seed, const std::function<void(const Progress&)>& progress)
      : s_(s),
        seed_(seed),
        progress_(progress),
        rng_(seed * 0x9E3779B97F4A7C15ULL + 0x5EED),
        lidar_(s.robot.lidar),
        map_(s.mapping),
        grid_(s.grid),
        local_planner_(grid_.side()),
        follower_(s.follower) {
    std::vector<Eigen::Vector2d> keep_out = s.sites_xy;
    obstacles_ = place_obstacles(s.world, keep_out);
  }

  RunRecord run() {
    const auto wall_start = WallClock::now();
    wall_start_ = wall_start;
    const MissionSettings& m = s_.mission;
    record_.planned_order = plan_route();
    const int start = m.start_site;
    const Eigen::Vector2d start_xy = s_.sites_xy[start];
    const Eigen::Vector2d first_target = record_.planned_order.size() > 1 ? s_.sites_xy[record_.planned_order[1]] : start_xy;
    const double yaw = (first_target - start_xy).norm() > 1e-9 ? std::atan2(first_target.y() - start_xy.y(), first_target.x() - start_xy.x()) : 0.0;
    physics_ = std::make_unique<PhysicsWorld>(s_.world, obstacles_, s_.robot, Eigen::Vector3d(start_xy.x(), start_xy.y(), yaw), s_.physics);
    lidar_steps_ = steps_per(s_.robot.lidar.rate_hz, physics_->clock().step_s());
    control_steps_ = steps_per(m.control_rate_hz, physics_->clock().step_s());
    trajectory_steps_ = steps_per(m.trajectory_rate_hz, physics_->clock().step_s());
    v_max_ = m.max_speed_mps > 0 ? m.max_speed_mps : s_.robot.limits.max_speed;
    last_xy_ = start_xy;
    event("plan", event_plan_);
    event("mission_start", {{"sites", s_.sites_xy.size()}, {"obstacles", obstacles_.size()}, {"start_site", start}});
    sample();

    std::vector<int> queue(record_.planned_order.begin(), record_.planned_order.end());
    bool capped = false;
    while (!queue.empty() && !capped) {
      const int site = queue.front();
      queue.erase(queue.begin());
      std::string reason;
      const LegEnd end = drive_to(s_.sites_xy[site], site, &reason);
      if (end == LegEnd::TimeCap) {
        capped = true;
        break;
      }
      if (end == LegEnd::Reached) {
        drill(site);
        continue;
      }
      record_.sites.push_back({site, SiteOutcome::Skipped, reason, now(), 0});
      event("skip", {{"site", site}, {"reason", reason}});
      if (!queue.empty()) queue = replan(queue, "site " + std::to_string(site) + " skipped");
    }
    const bool back = m.return_to_start || m.objective == planner::Objective::Closed;
    std::string end_reason = capped ? "time_cap" : "all_sites_done";
    if (!capped && back) {
      std::string reason;
      event("return_start", {});
      const LegEnd end = drive_to(start_xy, -1, &reason);
      if (end == LegEnd::TimeCap) capped = true, end_reason = "time_cap";
      else if (end == LegEnd::Skipped) end_reason = "return_failed: " + reason;
      else stop_robot();
    }
    record_.completed = !capped && end_reason == "all_sites_done";
    sample();
    event("mission_end", {{"end_reason", end_reason}});
    const double wall = std::chrono::duration<double>(WallClock::now() - wall_start).count();
    write_metrics(end_reason, wall);
    return std::move(record_);
  }

 private:
  double now() const { return physics_->clock().now_s(); }

  void event(const std::string& type, nlohmann::json fields) {
    fields["t"] = physics_ ? now() : 0.0;
    fields["type"] = type;
    record_.events.push_back(std::move(fields));
  }

  void sample() {
    const BaseState b = physics_->base_state();
    record_.trajectory.push_back({now(), b.position.x(), b.position.y(), b.yaw, b.v});
  }

  // the first visiting order: the planner on the scenario's sites (geodesic when lat/lon)
  std::vector<int> plan_route() {
    Stopwatch w(&wall_.route_planning);
    planner::PlanRequest req;
    req.solver = s_.mission.solver;
    req.spec.objective = s_.mission.objective;
    req.spec.metric = s_.sites.geographic() ? planner::Metric::Geodesic : planner::Metric::Planar;
    req.spec.start = s_.mission.start_site;
    req.options.seed = seed_;
    req.options.learning = s_.mission.learning;
    req.lower_bound = false;
    const planner::PlanResult r = planner::plan(s_.sites, req);
    planned_length_m_ = r.length;
    solver_ = r.solver;
    event_plan_ = {{"solver", r.solver}, {"length_m", r.length}, {"order", r.order}};
    if (r.learning) event_plan_["learning"] = planner::describe(*r.learning);
    return r.order;
  }

  // the remaining sites re-ordered from where the robot stands (planar metres in the world frame)
  std::vector<int> replan(const std::vector<int>& remaining, const std::string& why) {
    Stopwatch w(&wall_.route_planning);
    const bool back = s_.mission.return_to_start || s_.mission.objective == planner::Objective::Closed;
    ++replans_;
    if (remaining.size() == 1 && !back) {
      event("replan", {{"reason", why}, {"remaining", 1}, {"order", remaining}});
      return remaining;
    }
    planner::SiteSet set;
    set.source = "replan";
    set.kind = planner::CoordinateKind::Planar;
    const BaseState b = physics_->base_state();
    auto add = [&](const Eigen::Vector2d& p) {
      set.a.push_back(p.x());
      set.b.push_back(p.y());
      set.line.push_back(0);
    };
    add(b.position.head<2>());
    for (int site : remaining) add(s_.sites_xy[site]);
    if (back) add(s_.sites_xy[s_.mission.start_site]);
    planner::PlanRequest req;
    req.solver = s_.mission.solver;
    req.spec.metric = planner::Metric::Planar;
    req.spec.start = 0;
    req.spec.objective = back ? planner::Objective::Path : planner::Objective::Open;
    if (back) req.spec.end = set.size() - 1;
    req.options.seed = seed_ + static_cast<std::uint64_t>(replans_);
    req.options.learning = s_.mission.learning;
    req.lower_bound = false;
    const planner::PlanResult r = planner::plan(set, req);
    std::vector<int> order;
    for (int k : r.order)
      if (k > 0 && k <= static_cast<int>(remaining.size())) order.push_back(remaining[k - 1]);
    event("replan", {{"reason", why}, {"remaining", order.size()}, {"order", order}, {"length_m", r.length}});
    return order;
  }

  void step_physics() {
    {
      Stopwatch w(&wall_.physics);
      physics_->step();
    }
    const ContactMonitor& c = physics_->contacts();
    for (int k = c.collisions() - c.new_episodes(); k < c.collisions(); ++k) {
      const CollisionEpisode& e = c.episodes()[k];
      event("collision", {{"obstacle", e.obstacle}, {"obstacle_name", e.obstacle_name}, {"robot_part", e.robot_part}});
    }
    const Eigen::Vector2d xy = physics_->base_state().position.head<2>();
    distance_ += (xy - last_xy_).norm();
    last_xy_ = xy;
    const long step = physics_->clock().steps();
    if (step % trajectory_steps_ == 0) sample();
    if (progress_ && now() >= next_progress_s_) {
      next_progress_s_ = now() + 60;
      progress_({drilled_ + static_cast<int>(skipped()), static_cast<int>(s_.sites_xy.size()), now(),
                 std::chrono::duration<double>(WallClock::now() - wall_start_).count()});
    }
  }

  std::size_t skipped() const {
    std::size_t k = 0;
    for (const SiteRecord& r : record_.sites) k += r.outcome == SiteOutcome::Skipped;
    return k;
  }

  Eigen::Isometry3d sensor_pose() const { return physics_->robot().base_link_pose() * s_.robot.lidar.mount; }

  void sense() {
    const Eigen::Isometry3d pose = sensor_pose();
    {
      Stopwatch w(&wall_.lidar);
      lidar_.scan(physics_->bullet(), pose, kObstacleGroup, rng_, &scan_);
    }
    ++scans_;
    Stopwatch w(&wall_.mapping);
    map_.offer(scan_, pose);
  }

  // a fresh window around the robot when the map changed or the robot has moved off its centre
  void refresh_grid(const Eigen::Vector2d& xy) {
    if (grid_built_ && grid_version_ == map_.version() && (xy - grid_.centre()).norm() < 0.15 * s_.grid.size_m) return;
    grid_.build(map_.tree(), xy);
    grid_version_ = map_.version();
    grid_built_ = true;
  }

  void hold_commanding(const robot::Twist& t, double seconds) {
    physics_->command(t);
    const long steps = std::lround(seconds / physics_->clock().step_s());
    for (long i = 0; i < steps; ++i) {
      if (physics_->clock().steps() % lidar_steps_ == 0) sense();
      step_physics();
    }
  }

  void stop_robot() {
    physics_->command({});
    for (int i = 0; i < 500; ++i) {
      const BaseState b = physics_->base_state();
      if (std::abs(b.v) < 0.02 && std::abs(b.omega) < 0.02 && physics_->drive().applied().v == 0 && physics_->drive().applied().omega == 0) break;
      step_physics();
    }
  }

  void drill(int site) {
    stop_robot();
    const double error = (physics_->base_state().position.head<2>() - s_.sites_xy[site]).norm();
    event("drill_start", {{"site", site}, {"position_error_m", error}});
    const double feed = s_.robot.auger.stroke_m / s_.robot.auger.feed_speed_mps;
    physics_->hold(feed);  // lowering: stationary, the clock moves without physics
    physics_->robot().place_auger(s_.robot.auger.stroke_m);
    physics_->hold(s_.mission.drill_time_s);
    physics_->hold(feed);
    physics_->robot().place_auger(0);
    sample();
    ++drilled_;
    record_.sites.push_back({site, SiteOutcome::Drilled, "", now(), error});
    event("drill_end", {{"site", site}, {"drill_stops", drilled_}});
  }

  LegEnd drive_to(const Eigen::Vector2d& goal, int site, std::string* reason) {
    const MissionSettings& m = s_.mission;
    const double leg_start = now();
    const Eigen::Vector2d from = physics_->base_state().position.head<2>();
    const double timeout = m.leg_timeout_base_s + m.leg_timeout_factor * (goal - from).norm() / v_max_;
    const double distance = (goal - from).norm();
    double last_progress = now(), no_path_since = -1;
    Eigen::Vector2d checkpoint = from;
    int recoveries = 0;
    double next_plan = now();
    bool have_path = false;
    follower_.set_path({});
    if (site >= 0) event("leg_start", {{"site", site}, {"distance_m", distance}});
    while (true) {
      if (now() >= m.time_cap_s) return LegEnd::TimeCap;
      if (now() - leg_start > timeout) {
        *reason = "timeout: not there after " + std::to_string(std::lround(timeout)) + " s";
        return LegEnd::Skipped;
      }
      const BaseState b = physics_->base_state();
      const Eigen::Vector2d xy = b.position.head<2>();
      const double d = (goal - xy).norm();
      if (d <= m.site_tolerance_m) return LegEnd::Reached;
      const long step = physics_->clock().steps();
      if (step % lidar_steps_ == 0) sense();
      if (step % control_steps_ == 0) {
        robot::Twist cmd;
        bool plan_now = !have_path || now() >= next_plan;
        {
          Stopwatch w(&wall_.local_planning);
          if (!plan_now && grid_version_ != map_.version()) {  // new obstacles: is the path still clear?
            refresh_grid(xy);
            plan_now = !path_clear(grid_, follower_.path(), follower_.progress());
          }
          if (plan_now) {
            refresh_grid(xy);
            const GridPath p = local_planner_.plan(grid_, xy, goal);
            ++plans_;
            next_plan = now() + 1.0 / m.plan_rate_hz;
            if (p.status == PlanStatus::Found) {
              follower_.set_path(p.points);
              have_path = true;
              no_path_since = -1;
            } else {
              have_path = false;
              follower_.set_path({});
              if (p.status == PlanStatus::GoalBlocked) {
                *reason = "site inside or against a sensed obstacle";
                physics_->command({});
                return LegEnd::Skipped;
              }
              if (no_path_since < 0) no_path_since = now();
              if (now() - no_path_since > m.no_path_patience_s) {
                *reason = std::string("no path: ") + (p.status == PlanStatus::StartBlocked ? "the robot is boxed in" : "the site is enclosed by sensed obstacles");
                physics_->command({});
                return LegEnd::Skipped;
              }
            }
          }
        }
        {
          Stopwatch w(&wall_.control);
          const Eigen::Vector2i cell = grid_.cell_of(xy);
          const double clearance = grid_.contains(cell) ? grid_.clearance(cell) : s_.grid.inflation_radius_m;
          if (have_path)
            // the gap beyond the lethal band is what the follower slows down for
            cmd = follower_.command({xy.x(), xy.y(), b.yaw}, b.v, std::max(0.0, clearance - s_.grid.lethal_radius_m), v_max_,
                                    s_.robot.limits.max_yaw_rate);
          else
            cmd = {0, 0.4};  // no way known: turn on the spot and look around
          // turning on the spot sweeps the circumscribed circle (the wheels' outer corners): with a
          // mapped obstacle inside it, back off first if there is room behind, else wait
          if (cmd.v == 0 && cmd.omega != 0 && clearance < s_.robot.footprint.circumscribed_radius + 0.1) {
            const Eigen::Vector2i behind = grid_.cell_of(xy - 1.2 * Eigen::Vector2d(std::cos(b.yaw), std::sin(b.yaw)));
            cmd = grid_.contains(behind) && !grid_.lethal(behind) ? robot::Twist{-0.2, 0} : robot::Twist{};
          }
        }
        physics_->command(cmd);
        // progress as Nav2's progress checker sees it: the robot must move stuck_progress_m from
        // where it last did within stuck_window_s (going round an obstacle may take it away
        // from the site for a while; that is progress too)
        if ((xy - checkpoint).norm() >= m.stuck_progress_m) checkpoint = xy, last_progress = now();
        if (now() - last_progress > m.stuck_window_s) {
          if (recoveries >= m.max_recoveries) {
            *reason = "stuck: no progress after " + std::to_string(recoveries) + " recoveries";
            physics_->command({});
            return LegEnd::Skipped;
          }
          ++recoveries;
          ++recoveries_total_;
          event("stuck", {{"site", site}, {"distance_m", d}});
          // back off if the map shows room behind, then plan afresh (turning is the follower's job)
          const double c = std::cos(b.yaw), sn = std::sin(b.yaw);
          const Eigen::Vector2i behind = grid_.cell_of(xy - 1.4 * Eigen::Vector2d(c, sn));
          const bool room = grid_.contains(behind) && !grid_.lethal(behind);
          event("recovery", {{"site", site}, {"attempt", recoveries}, {"backed_up", room}});
          if (room) hold_commanding({-0.3, 0}, 2.0);
          have_path = false;
          checkpoint = physics_->base_state().position.head<2>();
          last_progress = now();
          continue;
        }
      }
      step_physics();
    }
  }

  void write_metrics(const std::string& end_reason, double wall_s) {
    const ContactMonitor& c = physics_->contacts();
    nlohmann::json skipped = nlohmann::json::array(), site_log = nlohmann::json::array();
    for (const SiteRecord& r : record_.sites) {
      if (r.outcome == SiteOutcome::Skipped) skipped.push_back({{"site", r.site}, {"reason", r.reason}, {"t", r.time_s}});
      site_log.push_back({{"site", r.site}, {"outcome", r.outcome == SiteOutcome::Drilled ? "drilled" : "skipped"}, {"t", r.time_s}});
    }
    const double sim = now();
    record_.metrics = {
        {"scenario", s_.name},
        {"seed", seed_},
        {"completed", record_.completed},
        {"end_reason", end_reason},
        {"time_to_complete_s", sim},
        {"drill_stops", drilled_},
        {"sites_total", s_.sites_xy.size()},
        {"sites_skipped", skipped.size()},
        {"skipped", skipped},
        {"sites_in_order", site_log},  // when each site was done, in the order the robot handled them
        {"distance_driven_m", distance_},
        {"planned_length_m", planned_length_m_},
        {"solver", solver_},
        {"collisions", c.collisions()},
        {"min_clearance_m", c.min_clearance_m()},
        {"replans", replans_},
        {"recoveries", recoveries_total_},
        {"local_plans", plans_},
        {"lidar_scans", scans_},
        {"map_insertions", map_.insertions()},
        {"physics_steps", physics_->clock().steps()},
        {"driving_time_s", static_cast<double>(physics_->clock().steps()) * physics_->clock().step_s()},  // the rest is drilling
        {"obstacles", obstacles_.size()},
        {"wall_time_s", wall_s},
        {"real_time_factor", wall_s > 0 ? sim / wall_s : 0.0},
        {"wall_time_breakdown_s",
         {{"physics", wall_.physics}, {"lidar", wall_.lidar}, {"mapping", wall_.mapping}, {"local_planning", wall_.local_planning},
          {"control", wall_.control}, {"route_planning", wall_.route_planning}}},
    };
  }

  const Scenario& s_;
  std::uint64_t seed_;
  std::function<void(const Progress&)> progress_;
  std::mt19937_64 rng_;
  std::vector<Obstacle> obstacles_;
  std::unique_ptr<PhysicsWorld> physics_;
  Lidar lidar_;
  LidarScan scan_;
  OccupancyMap map_;
  LocalGrid grid_;
  GridPlanner local_planner_;
  PathFollower follower_;
  RunRecord record_;
  WallTimes wall_;
  WallClock::time_point wall_start_;
  nlohmann::json event_plan_;
  long lidar_steps_ = 10, control_steps_ = 5, trajectory_steps_ = 10;
  double v_max_ = 1;
  double planned_length_m_ = 0, distance_ = 0, next_progress_s_ = 0;
  std::string solver_;
  Eigen::Vector2d last_xy_ = Eigen::Vector2d::Zero();
  long grid_version_ = -1;
  bool grid_built_ = false;
  int drilled_ = 0, replans_ = 0, recoveries_total_ = 0;
  long plans_ = 0, scans_ = 0;
};

}  // namespace

RunRecord run_mission(const Scenario& scenario, std::uint64_t seed, const std::function<void(const Progress&)>& progress) {
  return MissionRun(scenario, seed, progress).run();
}

}  // namespace romie::sim
