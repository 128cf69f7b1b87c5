// A robot's URDF on any bytes, with ROMIE's parameter file beside it.
#include "fuzz_input.h"
#include "robot/robot_description.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string params = romie::fuzz::write("romie.yaml", romie::fuzz::read(ROMIE_SOURCE_DIR "/robot/romie.yaml"));
  romie::fuzz::write("romie.urdf", data, size);
  return romie::fuzz::accept_or_refuse([&] { romie::robot::load_robot(params); });
}
