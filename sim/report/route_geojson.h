// The route of a run as GeoJSON: the planned order (a LineString through the sites), the driven
// track, and each handled site with its outcome.
#pragma once

#include <nlohmann/json.hpp>

#include "sim/mission/run_record.h"
#include "sim/mission/scenario.h"

namespace romie::sim {

// in lon/lat for a geographic world (local x/y metres, said in the properties, for a planar one)
nlohmann::json route_geojson(const Scenario& scenario, const RunRecord& run);

}  // namespace romie::sim
