// Writers for `romie plan` answers: the JSON object of the CLI contract, CSV waypoints, GeoJSON.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "planner/plan.h"
#include "planner/sites.h"

namespace romie::tools {

nlohmann::json plan_to_json(const planner::PlanResult& r, const planner::SiteSet& sites, std::uint64_t seed);

// writes by extension (.json, .csv, .geojson) through a temporary file renamed into place;
// throws InputError naming --out for another extension or an unwritable place
void write_plan(const std::string& path, const planner::PlanResult& r, const planner::SiteSet& sites,
                const nlohmann::json& answer);

// throws InputError naming `option` unless the folder `path` would be written in exists: checked
// before the work whose answer it is to hold, not after
void check_output_folder(const std::string& path, const std::string& option);

// what write_plan would refuse, checked before the solve: the folder, a type it knows (.json,
// .csv, .geojson), and GeoJSON only for lat,lon sites
void check_plan_output(const std::string& path, bool geographic);

}  // namespace romie::tools
