// A robot's parameter file on any bytes, with ROMIE's URDF beside it.
#include "fuzz_input.h"
#include "robot/robot_description.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool urdf = [] {
    romie::fuzz::write("romie.urdf", romie::fuzz::read(ROMIE_SOURCE_DIR "/robot/romie.urdf"));
    return true;
  }();
  (void)urdf;
  const std::string params = romie::fuzz::write("params.yaml", data, size);
  return romie::fuzz::accept_or_refuse([&] { romie::robot::load_robot(params); });
}
