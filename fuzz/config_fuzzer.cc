// The strict TOML loader alone: the pre-parse guard, toml++, every reader
// on a set of keys, the unknown-key check. Also checks the guard's bound:
// whatever toml++ accepts nests no deeper than config_nesting_depth() said.
#include <cstdlib>
#include <vector>

#include "driver/config_guard.h"
#include "fuzz_input.h"

namespace {

int depth(const toml::node& node) {
  int deepest = 0;
  if (const auto* table = node.as_table()) {
    for (const auto& [key, child] : *table) deepest = std::max(deepest, 1 + depth(child));
  } else if (const auto* array = node.as_array()) {
    for (const auto& child : *array) deepest = std::max(deepest, 1 + depth(child));
  }
  return deepest;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // The guard's bound holds for every text toml++ accepts.
  if (driver::check_config_limits(text).empty()) {
    try {
      const toml::table table = toml::parse(text);
      if (depth(table) > driver::config_nesting_depth(text)) std::abort();
    } catch (const toml::parse_error&) {
    }
  }
  return libopt_fuzz::run(data, size, [](driver::Config& c) {
    double d = 0;
    int i = 0;
    bool b = false;
    std::string s;
    std::vector<double> v;
    std::vector<std::string> list;
    c.read("a", d, -1.0, 1.0);
    c.read_positive("b.c", d);
    c.read("b.i", i, 0, 10);
    c.read("flag", b);
    c.read("s.name", s, {"x", "y"});
    c.read("s.free", s);
    c.read("v", v);
    c.read("w", v, std::size_t(3));
    c.read("l", list, {"x", "y", "z"});
    c.has("t");
    c.reject_unknown_keys();
  });
}
