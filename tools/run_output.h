// `romie run` outputs: metrics.json, events.jsonl, trajectory.csv and route.geojson in the run
// directory, each written through a temporary file and renamed, metrics.json last, so a
// directory with a metrics.json holds a whole run.
#pragma once

#include <string>

#include "sim/mission.h"
#include "sim/scenario.h"

namespace romie::tools {

void write_run(const std::string& dir, const sim::Scenario& scenario, const sim::RunRecord& run);

// the route as GeoJSON: planned order (LineString through the sites) and driven track, in lon/lat
// for a geographic world (local x/y metres, said in the properties, for a planar one)
nlohmann::json route_geojson(const sim::Scenario& scenario, const sim::RunRecord& run);

}  // namespace romie::tools
