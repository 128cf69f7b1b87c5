// The precision records are written at: millimetres, milliseconds, 1e-7 degrees (about 1 cm).
// Finer digits are noise of the integration, not measurement, and make records hard to read
// (8.67e-19 m, 885.5799999999999 s).
#pragma once

#include <cmath>

namespace romie {

// v to the nearest 1/per: dividing by a whole number gives the double nearest the decimal, so it
// prints as one (94.329, not 94.32900000000001)
inline double rounded(double v, double per) {
  const double r = std::round(v * per) / per;
  return r == 0 ? 0.0 : r;  // no -0.0
}
inline double to_mm(double metres) { return rounded(metres, 1e3); }
inline double to_ms(double seconds) { return rounded(seconds, 1e3); }
inline double to_1e7_deg(double degrees) { return rounded(degrees, 1e7); }

}  // namespace romie
