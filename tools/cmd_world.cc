// romie world WORLD: check a world file (and a robot, and sites) and describe them as JSON.
#include <iostream>
#include <memory>

#include "robot/robot_description.h"
#include "sim/world/world_description.h"
#include "tools/cli_options.h"
#include "tools/world_summary.h"

namespace romie::tools {

namespace {

struct WorldArgs {
  std::string world, robot, sites;
};

int run_world(const WorldArgs& a) {
  const sim::WorldDescription world = sim::load_world(a.world);
  std::vector<Eigen::Vector2d> sites;
  if (!a.sites.empty()) sites = sites_in_world(world, a.sites);
  nlohmann::json answer = describe_world(world, sim::place_obstacles(world, sim::keep_out_points(world, sites)));
  if (!a.robot.empty()) answer["robot"] = describe_robot(robot::load_robot(a.robot));
  std::cout << answer.dump(2) << std::endl;
  return 0;
}

}  // namespace

Command add_world_command(CLI::App& app) {
  auto a = std::make_shared<WorldArgs>();
  CLI::App* w = app.add_subcommand("world", "check a world file (and a robot) and describe them as JSON");
  w->add_option("WORLD", a->world, "world file (worlds/*.yaml)")->required();
  w->add_option("--robot", a->robot, "robot parameter file (e.g. robot/romie.yaml) to check too");
  w->add_option("--sites", a->sites, "sites whose keep-out the generated obstacles respect (the layout a mission on them drives through)");
  return {w, [a] { return run_world(*a); }};
}

}  // namespace romie::tools
