// A number as fixed-point text with `digits` decimals, for tables and messages ("12.30").
#pragma once

#include <cstdio>
#include <string>

namespace romie {

inline std::string fixed(double v, int digits) {
  char out[48];
  std::snprintf(out, sizeof out, "%.*f", digits, v);
  return out;
}

}  // namespace romie
