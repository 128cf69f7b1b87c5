// World files on any bytes: parsed, and their obstacles placed when there are few enough to place
// quickly (placement itself is bounded by the world's caps, not by the fuzzer's patience).
#include "fuzz_input.h"
#include "sim/world/world_description.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = romie::fuzz::write("world.yaml", data, size);
  return romie::fuzz::accept_or_refuse([&] {
    const romie::sim::WorldDescription w = romie::sim::load_world(path);
    long count = static_cast<long>(w.obstacles.size());
    for (const auto& f : w.fields) count += f.count;
    if (count <= 2000) romie::sim::place_obstacles(w, romie::sim::keep_out_points(w, {}));
  });
}
