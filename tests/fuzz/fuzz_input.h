// What every fuzz target shares: the input as a file on disk (the loaders read paths, and files
// they name resolve beside it), and the rule that bad input may only ever be an InputError.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "common/input_error.h"

namespace romie::fuzz {

// a scratch folder of this process, made once (it holds the fixed files a target pairs the input with)
inline const std::string& scratch() {
  static const std::string dir = [] {
    char name[] = "/tmp/romie_fuzz_XXXXXX";
    const char* made = mkdtemp(name);
    return std::string(made ? made : "/tmp");
  }();
  return dir;
}

inline std::string write(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch() + "/" + name;
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

inline std::string write(const std::string& name, const std::string& text) {
  return write(name, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

inline std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// once per process, the files a scenario may name, beside the input: world.yaml (test-blocked),
// romie.yaml and romie.urdf, sites.csv (blocked-site's), ity.csv and ity-open.yaml
inline void lay_out_scenario_inputs() {
  static const bool done = [] {
    write("world.yaml", read(ROMIE_SOURCE_DIR "/worlds/test-blocked.yaml"));
    write("romie.yaml", read(ROMIE_SOURCE_DIR "/robot/romie.yaml"));
    write("romie.urdf", read(ROMIE_SOURCE_DIR "/robot/romie.urdf"));
    write("sites.csv", read(ROMIE_SOURCE_DIR "/scenarios/blocked-site.sites.csv"));
    write("ity.csv", read(ROMIE_SOURCE_DIR "/data/ity/ity_20.csv"));
    write("ity-open.yaml", read(ROMIE_SOURCE_DIR "/worlds/ity-open.yaml"));
    return true;
  }();
  (void)done;
}

// runs `load`; an InputError is the answer to bad input, anything else escapes to libFuzzer as a crash
template <class Load>
int accept_or_refuse(Load load) {
  try {
    load();
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace romie::fuzz
