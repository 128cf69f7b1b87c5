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

template <class Entry>
const Entry* find(const std::vector<Entry>& list, const std::string& name) {
  for (const Entry& e : list)
    if (name == e.name) return &e;
  return nullptr;
}

template <class Entry>
std::vector<std::string> names_of(const std::vector<Entry>& list) {
  std::vector<std::string> names;
  for (const Entry& e : list) names.push_back(e.name);
  return names;
}

}  // namespace

std::unique_ptr<LocalPlanner> make_local_planner(const std::string& name, int grid_side) {
  const PlannerEntry* e = find(planners(), name);
  return e ? e->make(grid_side) : nullptr;
}

std::vector<std::string> local_planner_names() { return names_of(planners()); }

std::unique_ptr<Controller> make_controller(const std::string& name, const FollowerSettings& settings) {
  const ControllerEntry* e = find(controllers(), name);
  return e ? e->make(settings) : nullptr;
}

std::vector<std::string> controller_names() { return names_of(controllers()); }

}  // namespace romie::sim
