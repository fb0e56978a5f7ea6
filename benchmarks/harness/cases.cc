#include "cases.h"

#include <cstdlib>
#include <stdexcept>

namespace bench {

namespace {

libopt::DirectOptions& overridden() {
  static libopt::DirectOptions o;
  return o;
}

bool parse_int(const std::string& s, int* v) {
  char* end = nullptr;
  const long n = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0') return false;
  *v = static_cast<int>(n);
  return true;
}

bool parse_real(const std::string& s, double* v) {
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0';
}

}  // namespace

libopt::DirectOptions direct_options(int threads) {
  libopt::DirectOptions o = overridden();
  o.threads = threads;
  return o;
}

void set_direct_overrides(const std::vector<std::string>& ipopt_options, int nodes) {
  libopt::DirectOptions o;
  if (nodes > 0) o.nodes = nodes;
  for (const std::string& entry : ipopt_options) {
    const size_t eq = entry.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("--ipopt-option '" + entry + "': expected NAME=VALUE");
    const std::string name = entry.substr(0, eq), value = entry.substr(eq + 1);
    int i = 0;
    double x = 0.0;
    if (parse_int(value, &i)) o.ipopt_integer_options[name] = i;
    else if (parse_real(value, &x)) o.ipopt_numeric_options[name] = x;
    else o.ipopt_string_options[name] = value;
  }
  overridden() = o;
}

std::vector<Case> all_cases(const std::vector<int>& threads, bool quick) {
  std::vector<Case> cases;
  auto append = [&cases](std::vector<Case> more) {
    for (Case& c : more) cases.push_back(std::move(c));
  };
  append(orbit_cases(threads, quick));
  if (!quick) append(scipy_cases());
  append(lq_cases(quick));
  append(staging_cases(quick));
  if (!quick) append(vls_cases(threads));
  if (!quick) append(vls3d_cases(threads));
  return cases;
}

}  // namespace bench
