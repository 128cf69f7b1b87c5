// Reads a scenario's `expect:` block (src/scenario_file.cc's helper).
#pragma once

#include <vector>

#include "common/yaml_reader.h"
#include "sim/mission/expectations.h"

namespace romie::sim {

std::vector<Expectation> read_expectations(const yaml::Document& doc, const YAML::Node& block);

}  // namespace romie::sim
