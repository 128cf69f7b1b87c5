// Scenario files on any bytes, beside copies of a world, a robot and a site file they may name
// (world.yaml, romie.yaml and romie.urdf, sites.csv), checked and their site conflicts computed.
#include "fuzz_input.h"
#include "sim/mission/scenario.h"
#include "sim/mission/site_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  romie::fuzz::lay_out_scenario_inputs();
  const std::string path = romie::fuzz::write("scenario.yaml", data, size);
  return romie::fuzz::accept_or_refuse([&] {
    const romie::sim::Scenario s = romie::sim::load_scenario(path);
    long count = static_cast<long>(s.world.obstacles.size());
    for (const auto& f : s.world.fields) count += f.count;
    if (count <= 2000)
      romie::sim::sites_against_obstacles(s, romie::sim::place_obstacles(s.world, romie::sim::keep_out_points(s.world, s.sites_xy)));
  });
}
