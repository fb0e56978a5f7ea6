#pragma once
// What every harness does with an input: parse it as a config and hand it to
// a settings reader. A usage error (driver::ConfigError, or
// std::invalid_argument from a problem's own checks) is the expected answer
// to a bad input; anything else escaping (std::out_of_range, bad_alloc, a
// crash, a sanitizer report) is a bug libFuzzer reports.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "driver/config.h"

namespace libopt_fuzz {

template <class Reader>
int run(const uint8_t* data, std::size_t size, Reader&& reader) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    driver::Config config = driver::Config::parse(text, "fuzz.toml");
    reader(config);
  } catch (const driver::ConfigError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

}  // namespace libopt_fuzz
