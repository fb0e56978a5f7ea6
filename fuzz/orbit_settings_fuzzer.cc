// orbit_raising's settings and the problem's validate().
#include "fuzz_input.h"
#include "settings.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  return libopt_fuzz::run(data, size, [](driver::Config& c) { orbit_raising_driver::read_settings(c); });
}
