// romie world WORLD: check a world file (and a robot, and sites) and describe them as JSON;
// --geojson FILE writes the placed obstacles as polygons for a GIS.
#include <iostream>
#include <memory>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "robot/robot_description.h"
#include "sim/report/map_geojson.h"
#include "sim/world/world_description.h"
#include "tools/cli_options.h"
#include "tools/plan_output.h"
#include "tools/world_summary.h"

namespace romie::tools {

namespace {

struct WorldArgs {
  std::string world, robot, sites, geojson;
};

bool ends_with(const std::string& s, const std::string& tail) { return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0; }

int run_world(const WorldArgs& a) {
  const sim::WorldDescription world = sim::load_world(a.world);
  // a GeoJSON file is lon/lat (RFC 7946): a planar world's metres go to a file named otherwise
  if (!a.geojson.empty() && !world.origin && (ends_with(a.geojson, ".geojson") || ends_with(a.geojson, ".GEOJSON")))
    throw InputError("--geojson", 0, a.world + " is planar (no origin): its obstacles are in local metres; write them to a .json file");
  if (!a.geojson.empty()) check_output_folder(a.geojson, "--geojson");
  std::vector<Eigen::Vector2d> sites;
  if (!a.sites.empty()) sites = sites_in_world(world, a.sites);
  const std::vector<sim::Obstacle> obstacles = sim::place_obstacles(world, sim::keep_out_points(world, sites));
  nlohmann::json answer = describe_world(world, obstacles);
  if (!a.robot.empty()) answer["robot"] = describe_robot(robot::load_robot(a.robot));
  if (!a.geojson.empty()) write_file_atomically(a.geojson, sim::obstacles_geojson(world, obstacles).dump() + "\n", "--geojson");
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
  w->add_option("--geojson", a->geojson, "also write the placed obstacles' footprints as GeoJSON polygons (lon/lat; .json in metres for a planar world)");
  return {w, [a] { return run_world(*a); }};
}

}  // namespace romie::tools
