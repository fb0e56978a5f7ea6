#pragma once
// Reading the lqr_design TOML config: every parameter of both cases, with the
// built-in defaults kept for missing keys. Unknown keys, wrong types and
// out-of-range values throw driver::ConfigError naming the key.
//
//   [rendezvous]  mu_m3ps2, altitude_m, earth_radius_m, chaser_mass_kg,
//                 hbar_q, hbar_r, rvbar_q, rvbar_r, r_factor, q_factor, n_max,
//                 x0_hbar, x0_vbar, x0_rbar, settle_decay, samples, rtol, atol
//   [vlm]         table, design_time_s, q_diag, r, actuator_bandwidth_radps,
//                 deflection_limit_deg, ramp_start_s, ramp_end_s, ramp_deg,
//                 gust_peak_mps, gust_length_s, gust_centre_s, pitch_start_deg,
//                 pitch_end_deg, pitch_start_s, pitch_end_s, step_horizon_s, sim_start_s, report_end_s,
//                 sim_end_s, output_step_s, rtol, atol

#include "driver/config.h"
#include "rendezvous_case.h"
#include "vlm_case.h"

namespace lqr_design {

struct DesignSettings {
  RendezvousSettings rendezvous;
  VlmSettings vlm;
};

// Applies `config` over the defaults and rejects unknown keys.
DesignSettings read_settings(driver::Config& config);

}  // namespace lqr_design
