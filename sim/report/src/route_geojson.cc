#include "sim/report/route_geojson.h"

namespace romie::sim {

namespace {

nlohmann::json position(const Scenario& s, const Eigen::Vector2d& xy) {
  if (!s.world.origin) return {xy.x(), xy.y()};
  const Eigen::Vector2d ll = s.world.to_geodetic(xy);
  return {ll.y(), ll.x()};  // GeoJSON: longitude first
}

}  // namespace

nlohmann::json route_geojson(const Scenario& s, const RunRecord& run) {
  const char* units = s.world.origin ? "lon_lat_deg" : "local_xy_m";
  nlohmann::json planned = nlohmann::json::array(), driven = nlohmann::json::array();
  for (int k : run.planned_order) planned.push_back(position(s, s.sites_xy[k]));
  if (s.mission.returns_to_start()) planned.push_back(position(s, s.sites_xy[s.mission.start_site]));
  // the driven track thinned to one point per metre or turn (a 10 Hz track of a 3 h run is 100 000 points)
  Eigen::Vector2d last(1e18, 1e18);
  for (const TrajectorySample& t : run.trajectory) {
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
  for (const SiteOutcome& r : run.sites)
    features.push_back({{"type", "Feature"},
                        {"properties", {{"site", r.site}, {"outcome", to_string(r.status)}, {"reason", r.skip ? r.skip->text() : ""}, {"t", r.time_s}}},
                        {"geometry", {{"type", "Point"}, {"coordinates", position(s, s.sites_xy[r.site])}}}});
  return {{"type", "FeatureCollection"}, {"features", features}};
}

}  // namespace romie::sim
