#include "sim/report/run_directory.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "sim/mission/mission.h"
#include "sim/report/route_geojson.h"

namespace romie::sim {

void write_run(const std::string& dir, const Scenario& s, const RunRecord& run, const std::string& where) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(where, 0, "cannot create directory " + dir + ": " + ec.message());
  const std::filesystem::path d(dir);
  std::filesystem::remove(d / "metrics.json", ec);  // an old run's metrics must not describe this run's files
  std::ostringstream events;
  for (const Event& e : run.events) events << e.to_json().dump() << "\n";
  write_file_atomically((d / "events.jsonl").string(), events.str(), where);
  std::ostringstream traj;
  traj << "t,x,y,yaw,v\n";
  char line[160];
  for (const TrajectorySample& t : run.trajectory) {
    std::snprintf(line, sizeof line, "%.2f,%.4f,%.4f,%.5f,%.4f\n", t.t, t.x, t.y, t.yaw, t.v);
    traj << line;
  }
  write_file_atomically((d / "trajectory.csv").string(), traj.str(), where);
  write_file_atomically((d / "route.geojson").string(), route_geojson(s, run).dump() + "\n", where);
  write_file_atomically((d / "metrics.json").string(), run.metrics.to_json().dump(2) + "\n", where);
}

RunRecord run_to_directory(const Scenario& scenario, std::uint64_t seed, const std::string& dir, const std::vector<RunObserver*>& observers,
                           const std::string& where) {
  RunRecord run = run_mission(scenario, seed, observers);
  write_run(dir, scenario, run, where);
  return run;
}

}  // namespace romie::sim
