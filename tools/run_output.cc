#include "tools/run_output.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "tools/plan_output.h"

namespace romie::tools {

namespace {

nlohmann::json position(const sim::Scenario& s, const Eigen::Vector2d& xy) {
  if (!s.world.origin) return {xy.x(), xy.y()};
  const Eigen::Vector2d ll = s.world.to_geodetic(xy);
  return {ll.y(), ll.x()};  // GeoJSON: longitude first
}

}  // namespace

nlohmann::json route_geojson(const sim::Scenario& s, const sim::RunRecord& run) {
  const char* units = s.world.origin ? "lon_lat_deg" : "local_xy_m";
  nlohmann::json planned = nlohmann::json::array(), driven = nlohmann::json::array(), sites = nlohmann::json::array();
  for (int k : run.planned_order) planned.push_back(position(s, s.sites_xy[k]));
  if (s.mission.return_to_start || s.mission.objective == planner::Objective::Closed) planned.push_back(position(s, s.sites_xy[s.mission.start_site]));
  // the driven track thinned to one point per metre or turn (a 10 Hz track of a 3 h run is 100 000 points)
  Eigen::Vector2d last(1e18, 1e18);
  for (const sim::TrajectorySample& t : run.trajectory) {
    const Eigen::Vector2d p(t.x, t.y);
    if ((p - last).norm() < 1.0 && &t != &run.trajectory.back()) continue;
    driven.push_back(position(s, p));
    last = p;
  }
  nlohmann::json features = nlohmann::json::array();
  features.push_back({{"type", "Feature"},
                      {"properties", {{"name", "planned"}, {"coordinates", units}, {"order", run.planned_order}}},
                      {"geometry", {{"type", "LineString"}, {"coordinates", planned}}}});
  features.push_back({{"type", "Feature"},
                      {"properties", {{"name", "driven"}, {"coordinates", units}}},
                      {"geometry", {{"type", "LineString"}, {"coordinates", driven}}}});
  for (const sim::SiteRecord& r : run.sites)
    features.push_back({{"type", "Feature"},
                        {"properties", {{"site", r.site}, {"outcome", r.outcome == sim::SiteOutcome::Drilled ? "drilled" : "skipped"},
                                        {"reason", r.reason}, {"t", r.time_s}}},
                        {"geometry", {{"type", "Point"}, {"coordinates", position(s, s.sites_xy[r.site])}}}});
  return {{"type", "FeatureCollection"}, {"features", features}};
}

void write_run(const std::string& dir, const sim::Scenario& s, const sim::RunRecord& run) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("--out", 0, "cannot create directory " + dir + ": " + ec.message());
  const std::filesystem::path d(dir);
  std::filesystem::remove(d / "metrics.json", ec);  // an old run's metrics must not describe this run's files
  std::ostringstream events;
  for (const nlohmann::json& e : run.events) events << e.dump() << "\n";
  write_file_atomically((d / "events.jsonl").string(), events.str(), "--out");
  std::ostringstream traj;
  traj << "t,x,y,yaw,v\n";
  char line[160];
  for (const sim::TrajectorySample& t : run.trajectory) {
    std::snprintf(line, sizeof line, "%.2f,%.4f,%.4f,%.5f,%.4f\n", t.t, t.x, t.y, t.yaw, t.v);
    traj << line;
  }
  write_file_atomically((d / "trajectory.csv").string(), traj.str(), "--out");
  write_file_atomically((d / "route.geojson").string(), route_geojson(s, run).dump() + "\n", "--out");
  write_file_atomically((d / "metrics.json").string(), run.metrics.dump(2) + "\n", "--out");
}

}  // namespace romie::tools
