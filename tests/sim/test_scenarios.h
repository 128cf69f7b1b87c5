// Bundled scenarios edited for a test: their relative paths made absolute (the edited copy is
// written elsewhere) and one value changed.
#pragma once

#include <string>

#include "temp_files.h"

namespace romie::testing {

// wall-detour.yaml with another simulated time cap
inline std::string wall_detour_capped_at(const std::string& cap_s) {
  const std::string scenarios = ROMIE_SOURCE_DIR "/scenarios";
  std::string text = read_file(scenarios + "/wall-detour.yaml");
  text.replace(text.find("time_cap_s: 1200"), 16, "time_cap_s: " + cap_s);
  text.replace(text.find("../worlds"), 9, ROMIE_SOURCE_DIR "/worlds");
  text.replace(text.find("../robot"), 8, ROMIE_SOURCE_DIR "/robot");
  text.replace(text.find("wall-detour.sites.csv"), 21, scenarios + "/wall-detour.sites.csv");
  return text;
}

}  // namespace romie::testing
