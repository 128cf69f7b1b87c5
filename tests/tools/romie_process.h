// The built romie run as a user's shell runs it: its exit code and what it printed, captured in
// files of a test's scratch directory (ctest runs tests side by side: each test its own files).
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "temp_files.h"

namespace romie::testing {

struct RomieResult {
  int code;
  std::string out, err;
};

// `tag` names the capture files, for a test that runs romie several times and reads them later
inline RomieResult romie(const std::string& args, const TempDir& dir, const std::string& tag = "romie") {
  const std::string out = dir.path(tag + ".out"), err = dir.path(tag + ".err");
  const int status = std::system((std::string(ROMIE_BINARY) + " " + args + " >" + out + " 2>" + err).c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(out), read_file(err)};
}

}  // namespace romie::testing
