// Scenario files on any bytes, beside copies of a world, a robot and a site file they may name
// (world.yaml, romie.yaml and romie.urdf, sites.csv), checked and their site conflicts computed.
#include "fuzz_input.h"
#include "sim/mission/scenario.h"
#include "sim/mission/site_checks.h"

namespace {

void lay_out_the_named_files() {
  static const bool done = [] {
    namespace f = romie::fuzz;
    f::write("world.yaml", f::read(ROMIE_SOURCE_DIR "/worlds/test-blocked.yaml"));
    f::write("romie.yaml", f::read(ROMIE_SOURCE_DIR "/robot/romie.yaml"));
    f::write("romie.urdf", f::read(ROMIE_SOURCE_DIR "/robot/romie.urdf"));
    f::write("sites.csv", f::read(ROMIE_SOURCE_DIR "/scenarios/blocked-site.sites.csv"));
    f::write("ity.csv", f::read(ROMIE_SOURCE_DIR "/data/ity/ity_20.csv"));
    f::write("ity-open.yaml", f::read(ROMIE_SOURCE_DIR "/worlds/ity-open.yaml"));
    return true;
  }();
  (void)done;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  lay_out_the_named_files();
  const std::string path = romie::fuzz::write("scenario.yaml", data, size);
  return romie::fuzz::accept_or_refuse([&] {
    const romie::sim::Scenario s = romie::sim::load_scenario(path);
    long count = static_cast<long>(s.world.obstacles.size());
    for (const auto& f : s.world.fields) count += f.count;
    if (count <= 2000)
      romie::sim::sites_against_obstacles(s, romie::sim::place_obstacles(s.world, romie::sim::keep_out_points(s.world, s.sites_xy)));
  });
}
