#include "tools/bench_physics.h"

#include <chrono>
#include <cmath>

#include "robot/robot_description.h"
#include "sim/perception/lidar.h"
#include "sim/world/physics_world.h"
#include "sim/world/world_description.h"

namespace romie::tools {

nlohmann::json run_physics_bench(const PhysicsBenchConfig& c) {
  sim::WorldDescription world = sim::load_world(c.world);
  for (sim::ObstacleField& f : world.fields) f.count = std::lround(static_cast<double>(f.count) * c.obstacle_density);
  const robot::RobotDescription robot = robot::load_robot(c.robot);
  const Eigen::Vector3d start = world.start.value_or(Eigen::Vector3d::Zero());
  const std::vector<sim::Obstacle> obstacles = sim::place_obstacles(world, sim::keep_out_points(world, {start.head<2>()}));
  sim::PhysicsSettings settings;
  settings.step_s = c.step_s;
  settings.solver_iterations = c.solver_iterations;
  settings.robot_model = robot::find_model(c.robot_model).value();

  const auto t0 = std::chrono::steady_clock::now();
  sim::PhysicsWorld physics(world, obstacles, robot, start, settings);
  const auto t1 = std::chrono::steady_clock::now();
  const long steps = std::lround(c.sim_seconds / physics.clock().step_s());
  // the lidar scans at its rate, timed apart: its queries are the other per-obstacle cost
  sim::Lidar lidar(robot.lidar);
  std::mt19937_64 rng(1);
  sim::LidarScan scan;
  const long scan_every = std::max(1L, std::lround(1.0 / (robot.lidar.rate_hz * physics.clock().step_s())));
  long scans = 0;
  double lidar_s = 0;
  double distance = 0;
  Eigen::Vector3d last = physics.base_state().position;
  for (long i = 0; i < steps; ++i) {
    // a weaving course at near top speed: straight runs, arcs both ways, a turn on the spot
    const double t = physics.clock().now_s();
    const double phase = std::fmod(t, 60.0);
    if (phase < 50)
      physics.command({robot.limits.max_speed * 0.9, 0.4 * std::sin(t / 4.0)});
    else
      physics.command({0, 0.6});
    physics.step();
    if (i % scan_every == 0) {
      const auto s0 = std::chrono::steady_clock::now();
      lidar.scan(physics.sensing(), physics.robot().base_link_pose() * robot.lidar.mount, sim::kObstacleGroup, rng, &scan);
      lidar_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
      ++scans;
    }
    const Eigen::Vector3d p = physics.base_state().position;
    distance += (p - last).head<2>().norm();
    last = p;
  }
  const auto t2 = std::chrono::steady_clock::now();
  const double build_s = std::chrono::duration<double>(t1 - t0).count();
  const double wall_s = std::chrono::duration<double>(t2 - t1).count() - lidar_s;  // physics (and the loop) alone
  return {{"world", world.name},
          {"obstacles", obstacles.size()},
          {"step_s", physics.clock().step_s()},
          {"robot_model", c.robot_model},
          {"solver_iterations", c.solver_iterations},
          {"steps", steps},
          {"sim_seconds", physics.clock().now_s()},
          {"build_wall_s", build_s},
          {"wall_s", wall_s},
          {"steps_per_s", steps / wall_s},
          {"real_time_factor", physics.clock().now_s() / wall_s},
          {"distance_m", distance},
          {"lidar_scans", scans},
          {"lidar_scan_us", scans ? 1e6 * lidar_s / scans : 0.0},
          {"lidar_rays_per_scan", robot.lidar.beams * robot.lidar.layers},
          {"collisions", physics.contacts().collisions()},
          {"min_clearance_m", physics.contacts().min_clearance_m()}};
}

}  // namespace romie::tools
