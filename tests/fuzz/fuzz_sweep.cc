// Sweep files on any bytes (at most 1 KiB: every axis value loads the base scenario once), beside
// a base scenario (base.yaml, the scenario seed) and the files it names; each variant's overrides
// loaded over the base for the first few.
#include "fuzz_input.h"
#include "sim/mission/sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1024) return -1;  // not added to the corpus
  romie::fuzz::lay_out_scenario_inputs();
  static const std::string base = romie::fuzz::write("base.yaml", romie::fuzz::read(ROMIE_SOURCE_DIR "/tests/fuzz/seeds/scenario.yaml"));
  (void)base;
  const std::string path = romie::fuzz::write("s.sweep.yaml", data, size);
  return romie::fuzz::accept_or_refuse([&] {
    const romie::sim::Sweep w = romie::sim::load_sweep(path);
    for (std::size_t k = 0; k < w.variants.size() && k < 3; ++k) romie::sim::load_scenario(w.scenario, w.variants[k].overrides);
  });
}
