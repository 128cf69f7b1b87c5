// A scenario's `sites:` given as a field to grid (src/scenario_file.cc's helper): the polygon (a
// GeoJSON file, or inline lat_lon / xy vertices), spacing, orientation and keep-outs, turned into
// sites by planner::grid_sites. Every file it names joins the scenario's inputs.
#pragma once

#include <string>

#include "common/yaml_reader.h"
#include "planner/sites.h"
#include "sim/mission/scenario.h"

namespace romie::sim {

// `node` is the scenario's `sites` map; `*where` is set to the file that messages about the
// generated sites should name (the polygon's GeoJSON, or the scenario)
planner::SiteSet read_site_grid(const yaml::Document& doc, const YAML::Node& node, Scenario* s, std::string* where);

}  // namespace romie::sim
