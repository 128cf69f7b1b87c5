#include "common/atomic_file.h"

#include <cstdio>
#include <fstream>

#include "common/input_error.h"

namespace romie {

void write_file_atomically(const std::string& path, const std::string& text, const std::string& where) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(where, 0, "cannot write " + path);
    out << text;
    if (!out.flush()) {
      std::remove(tmp.c_str());
      throw InputError(where, 0, "cannot write " + path);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(where, 0, "cannot write " + path);
  }
}

}  // namespace romie
