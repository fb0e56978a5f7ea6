#pragma once
// Number formatting for user-facing messages (internal).
#include <cstdio>
#include <sstream>
#include <string>

namespace libopt {
namespace stage_mass {
namespace detail {

// Shortest natural form ("1", "0.07", "nan", "1e+30").
inline std::string num(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

// Fixed decimals, for velocities in messages ("15616.3").
inline std::string fixed(double value, int decimals = 1) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace detail
}  // namespace stage_mass
}  // namespace libopt
