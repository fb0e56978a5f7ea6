// lqr_design's settings and both cases' validate() (as the driver runs
// them before any work).
#include "case_config.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  return libopt_fuzz::run(data, size, [](driver::Config& c) {
    const lqr_design::DesignSettings s = lqr_design::read_settings(c);
    lqr_design::validate(s.rendezvous);
    lqr_design::validate(s.vlm);
  });
}
