// A run's places as GeoJSON (RFC 7946): the route (planned order, driven track, each site with
// what became of it) and the placed obstacles' footprints as polygons. Geodetic worlds write
// WGS84 lon/lat at 1e-7 degrees; a planar world has no lon/lat, so the same features carry local
// x/y metres and must be written to a file that is not named .geojson (route_local.json), which
// GIS tools would otherwise draw near lon 0, lat 0.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/mission/run_record.h"
#include "sim/mission/scenario.h"
#include "sim/world/world_description.h"

namespace romie::sim {

nlohmann::json route_geojson(const Scenario& scenario, const RunRecord& run);

// every obstacle's footprint: boxes as their rotated rectangles, cylinders and spheres as
// 32-gons of their footprint radius; properties id, name, shape, height_m, world_line
nlohmann::json obstacles_geojson(const WorldDescription& world, const std::vector<Obstacle>& obstacles);

// an obstacle's footprint outline in local metres, counterclockwise and closed: a box's rotated
// rectangle, a 32-gon of a cylinder's or sphere's footprint radius
std::vector<Eigen::Vector2d> footprint_outline(const Obstacle& o);

// the file name of a map in a run directory: "route" -> route.geojson, or route_local.json on a
// planar world
std::string map_file_name(const WorldDescription& world, const std::string& stem);

}  // namespace romie::sim
