// romie bench-physics: physics steps per wall second, the robot weaving through a world.
#include <iostream>
#include <memory>

#include "common/input_error.h"
#include "robot/robot_model.h"
#include "tools/bench_physics.h"
#include "tools/cli_options.h"

namespace romie::tools {

namespace {

int run_bench_physics(const PhysicsBenchConfig& c) {
  // the cap keeps the step count a long (1e6 s is 1e12 steps at the smallest step)
  if (!(c.sim_seconds > 0 && c.sim_seconds <= 1e6))
    throw InputError("--seconds", 0, "must be a positive number of simulated seconds, at most 1e6");
  if (!(c.step_s >= 1e-6 && c.step_s <= 0.1)) throw InputError("--step", 0, "must be in [1e-6, 0.1] seconds");
  if (!robot::find_model(c.robot_model)) throw InputError("--robot-model", 0, "expected multibody or raycast, not '" + c.robot_model + "'");
  if (c.solver_iterations < 1) throw InputError("--solver-iterations", 0, "must be at least 1");
  std::cout << run_physics_bench(c).dump(2) << std::endl;
  return 0;
}

}  // namespace

Command add_bench_physics_command(CLI::App& app) {
  auto c = std::make_shared<PhysicsBenchConfig>();
  CLI::App* bp = app.add_subcommand("bench-physics", "physics steps per wall second, robot driving through a world (prints JSON)");
  bp->add_option("--world", c->world, "world file")->capture_default_str();
  bp->add_option("--robot", c->robot, "robot parameter file")->capture_default_str();
  bp->add_option("--seconds", c->sim_seconds, "simulated seconds to drive")->capture_default_str();
  bp->add_option("--step", c->step_s, "physics step (s)")->capture_default_str();
  bp->add_option("--robot-model", c->robot_model, "the robot's physics: multibody or raycast")->capture_default_str();
  bp->add_option("--solver-iterations", c->solver_iterations, "Bullet solver iterations per step")->capture_default_str();
  bp->add_option("--obstacle-density", c->obstacle_density, "scale the world's generated obstacles' counts (the obstacles' share of a step)")
      ->check(CLI::Range(0.0, 100.0))->capture_default_str();
  return {bp, [c] { return run_bench_physics(*c); }};
}

}  // namespace romie::tools
