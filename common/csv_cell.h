// A CSV cell as RFC 4180 writes it: quoted when it holds a comma, a quote or a line break, its
// quotes doubled. Plan answers (.csv waypoints) and sweep tables write cells this one way.
#pragma once

#include <string>

namespace romie {

inline std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace romie
