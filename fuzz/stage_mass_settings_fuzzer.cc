// stage_mass's settings: trade-off vehicle (checked by computing its
// table), design, methods, solver options.
#include "fuzz_input.h"
#include "settings.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  return libopt_fuzz::run(data, size, [](driver::Config& c) { stage_mass_driver::read_settings(c); });
}
