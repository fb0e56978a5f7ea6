// vls_ascent's settings: named configuration, every key, vls::validate().
#include "fuzz_input.h"
#include "settings.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  return libopt_fuzz::run(data, size, [](driver::Config& c) { vls_ascent::read_settings(c, "", "", -1); });
}
