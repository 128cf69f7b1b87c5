#include "sim/report/map_geojson.h"

#include <cmath>

#include "common/rounding.h"

namespace romie::sim {

namespace {

// a position as GeoJSON writes it: [lon, lat] on a geodetic world, [x, y] metres on a planar one
nlohmann::json position(const WorldDescription& w, const Eigen::Vector2d& xy) {
  if (!w.origin) return {to_mm(xy.x()), to_mm(xy.y())};
  const Eigen::Vector2d ll = w.to_geodetic(xy);
  return {to_1e7_deg(ll.y()), to_1e7_deg(ll.x())};  // GeoJSON: longitude first
}

nlohmann::json feature(nlohmann::json geometry, nlohmann::json properties) {
  return {{"type", "Feature"}, {"geometry", std::move(geometry)}, {"properties", std::move(properties)}};
}

nlohmann::json collection(const WorldDescription& w, nlohmann::json features) {
  nlohmann::json fc = {{"type", "FeatureCollection"}, {"features", std::move(features)}};
  if (!w.origin) fc["coordinates"] = "local_xy_m";  // not GeoJSON's lon/lat: see map_file_name
  return fc;
}

const char* shape_name(ShapeKind s) { return s == ShapeKind::Box ? "box" : s == ShapeKind::Cylinder ? "cylinder" : "sphere"; }

}  // namespace

// counterclockwise and closed, as RFC 7946 3.1.6 has polygon rings
std::vector<Eigen::Vector2d> footprint_outline(const Obstacle& o) {
  std::vector<Eigen::Vector2d> ring;
  const Eigen::Vector2d c = o.centre.head<2>();
  if (o.shape == ShapeKind::Box) {
    const double cy = std::cos(o.yaw), sy = std::sin(o.yaw), hx = o.size.x() / 2, hy = o.size.y() / 2;
    for (const auto& [u, v] : {std::pair{hx, -hy}, std::pair{hx, hy}, std::pair{-hx, hy}, std::pair{-hx, -hy}})
      ring.push_back(c + Eigen::Vector2d(cy * u - sy * v, sy * u + cy * v));
  } else {
    const double r = o.footprint_radius();
    for (int k = 0; k < 32; ++k) ring.push_back(c + r * Eigen::Vector2d(std::cos(k * M_PI / 16), std::sin(k * M_PI / 16)));
  }
  ring.push_back(ring.front());
  return ring;
}

std::string map_file_name(const WorldDescription& world, const std::string& stem) {
  return stem + (world.origin ? ".geojson" : "_local.json");
}

nlohmann::json route_geojson(const Scenario& s, const RunRecord& run) {
  const WorldDescription& w = s.world;
  nlohmann::json planned = nlohmann::json::array(), driven = nlohmann::json::array();
  for (int k : run.planned_order) planned.push_back(position(w, s.sites_xy[k]));
  if (s.mission.returns_to_start()) planned.push_back(position(w, s.sites_xy[s.mission.start_site]));
  // the driven track thinned to one point per metre or turn (a 10 Hz track of a 3 h run is 100 000 points)
  Eigen::Vector2d last(1e18, 1e18);
  for (const TrajectorySample& t : run.trajectory) {
    const Eigen::Vector2d p(t.x, t.y);
    if ((p - last).norm() < 1.0 && &t != &run.trajectory.back()) continue;
    driven.push_back(position(w, p));
    last = p;
  }
  nlohmann::json features = nlohmann::json::array();
  features.push_back(feature({{"type", "LineString"}, {"coordinates", planned}}, {{"name", "planned"}, {"order", run.planned_order}}));
  features.push_back(feature({{"type", "LineString"}, {"coordinates", driven}}, {{"name", "driven"}}));
  // every site: what became of it, in the order the robot handled them (those not reached last)
  for (std::size_t k = 0; k < run.sites.size(); ++k) {
    const SiteOutcome& r = run.sites[k];
    nlohmann::json p = {{"site", r.site}, {"status", to_string(r.status)}};
    if (s.sites.has_ids()) p["id"] = s.sites.id[r.site];
    if (s.sites.has_names()) p["name"] = s.sites.name[r.site];
    if (r.status != SiteStatus::NotReached) p["t"] = to_ms(r.time_s), p["order"] = k;
    if (r.skip) p["reason"] = r.skip->text();
    features.push_back(feature({{"type", "Point"}, {"coordinates", position(w, s.sites_xy[r.site])}}, p));
  }
  return collection(w, features);
}

nlohmann::json obstacles_geojson(const WorldDescription& w, const std::vector<Obstacle>& obstacles) {
  nlohmann::json features = nlohmann::json::array();
  for (const Obstacle& o : obstacles) {
    nlohmann::json ring = nlohmann::json::array();
    for (const Eigen::Vector2d& p : footprint_outline(o)) ring.push_back(position(w, p));
    features.push_back(feature({{"type", "Polygon"}, {"coordinates", {ring}}},
                               {{"id", o.id}, {"name", o.name}, {"shape", shape_name(o.shape)}, {"height_m", to_mm(o.top())},
                                {"world_line", o.line}}));
  }
  return collection(w, features);
}

}  // namespace romie::sim
