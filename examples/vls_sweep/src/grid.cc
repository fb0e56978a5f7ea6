#include "grid.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vls_sweep {

int Grid::parent(int p) const {
  if (altitude_index(p) > 0) return p - 1;
  if (inclination_index(p) > 0) return p - num_altitudes();
  return -1;
}

std::vector<int> Grid::children(int p) const {
  std::vector<int> out;
  if (altitude_index(p) + 1 < num_altitudes()) out.push_back(p + 1);
  if (altitude_index(p) == 0 && inclination_index(p) + 1 < num_inclinations()) out.push_back(p + num_altitudes());
  return out;
}

namespace {

double number(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  while (used < text.size() && text[used] == ' ') ++used;
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw std::invalid_argument(what + ": '" + text + "' is not a number");
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::stringstream in(s);
  std::string part;
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!s.empty() && s.back() == sep) parts.push_back("");
  return parts;
}

}  // namespace

std::vector<double> parse_axis(const std::string& spec, const std::string& what) {
  std::vector<double> values;
  if (spec.find(':') != std::string::npos) {
    const std::vector<std::string> p = split(spec, ':');
    if (p.size() != 3) throw std::invalid_argument(what + ": expected start:stop:count, got '" + spec + "'");
    const double a = number(p[0], what), b = number(p[1], what), n = number(p[2], what);
    if (n < 1 || n != std::floor(n) || n > 100000)
      throw std::invalid_argument(what + ": count '" + p[2] + "' must be a whole number from 1 to 100000");
    const int count = static_cast<int>(n);
    for (int k = 0; k < count; ++k) values.push_back(count == 1 ? a : a + (b - a) * k / (count - 1));
  } else {
    for (const std::string& part : split(spec, ',')) values.push_back(number(part, what));
  }
  if (values.empty()) throw std::invalid_argument(what + ": no values");
  for (size_t k = 1; k < values.size(); ++k)
    if (!(values[k] > values[k - 1]))
      throw std::invalid_argument(what + ": values must be increasing ('" + spec + "')");
  return values;
}

}  // namespace vls_sweep
