// The local planners and controllers a scenario can name (navigation.local_planner,
// navigation.controller): one line each.
#include <functional>

#include "sim/navigation/controller.h"
#include "sim/navigation/grid_planner.h"
#include "sim/navigation/local_planner.h"
#include "sim/navigation/path_follower.h"

namespace romie::sim {

namespace {

struct PlannerEntry {
  const char* name;
  std::function<std::unique_ptr<LocalPlanner>(int grid_side)> make;
};
struct ControllerEntry {
  const char* name;
  std::function<std::unique_ptr<Controller>(const FollowerSettings&)> make;
};

const std::vector<PlannerEntry>& planners() {
  static const std::vector<PlannerEntry> list = {
      {"astar", [](int side) { return std::make_unique<GridPlanner>(side); }},
  };
  return list;
}

const std::vector<ControllerEntry>& controllers() {
  static const std::vector<ControllerEntry> list = {
      {"regulated_pure_pursuit", [](const FollowerSettings& s) { return std::make_unique<PathFollower>(s); }},
  };
  return list;
}

}  // namespace

std::unique_ptr<LocalPlanner> make_local_planner(const std::string& name, int grid_side) {
  for (const PlannerEntry& e : planners())
    if (name == e.name) return e.make(grid_side);
  return nullptr;
}

std::vector<std::string> local_planner_names() {
  std::vector<std::string> names;
  for (const PlannerEntry& e : planners()) names.push_back(e.name);
  return names;
}

std::unique_ptr<Controller> make_controller(const std::string& name, const FollowerSettings& settings) {
  for (const ControllerEntry& e : controllers())
    if (name == e.name) return e.make(settings);
  return nullptr;
}

std::vector<std::string> controller_names() {
  std::vector<std::string> names;
  for (const ControllerEntry& e : controllers()) names.push_back(e.name);
  return names;
}

}  // namespace romie::sim
