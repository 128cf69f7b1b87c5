// The site readers on any bytes: CSV (lat,lon or x,y with id and name columns) and GeoJSON,
// chosen as load_sites chooses (a leading '{' is GeoJSON).
#include <sstream>

#include "fuzz_input.h"
#include "planner/sites.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  return romie::fuzz::accept_or_refuse([&] {
    const std::size_t first = text.find_first_not_of(" \t\r\n");
    if (first != std::string::npos && text[first] == '{') {
      romie::planner::parse_sites_geojson(text, "fuzz.geojson");
    } else {
      std::istringstream in(text);
      romie::planner::parse_sites_csv(in, "fuzz.csv");
    }
  });
}
