// Case 2: the VLM pitch design at max q, its closed-loop shape, the gain
// schedule and the scheduled flight on the time-varying model.

#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "case_output.h"
#include "vlm_case.h"

namespace {

const lqr_design::VlmResults& results() {
  static const lqr_design::VlmResults r = lqr_design::run_vlm({});
  return r;
}

bool within(double computed, double reference, double relative) {
  return std::abs(computed - reference) <= relative * std::abs(reference);
}

}  // namespace

TEST_CASE("LQ design at t = 60 s reproduces the thesis' gains within 1 %") {
  const auto& r = results();
  REQUIRE(r.status == libopt::Status::kConverged);
  CHECK(r.design_row.t_s == 60.0);
  INFO("KP " << r.design_gains.KP << ", KI " << r.design_gains.KI << ", KD " << r.design_gains.KD);
  CHECK(within(r.design_gains.KP, 16.15, 0.01));
  CHECK(within(r.design_gains.KI, 8.63, 0.01));
  CHECK(within(r.design_gains.KD, 2.43, 0.01));
  // docs/lqr-gain-design.md: the LQR on the t = 60 s row: 16.08, 8.66, 2.428.
  CHECK(r.design_gains.KP == Approx(16.08).epsilon(5e-4));
  CHECK(r.design_gains.KI == Approx(8.66).epsilon(5e-4));
  CHECK(r.design_gains.KD == Approx(2.428).epsilon(5e-4));
  // K_I = √(q₃/r) exactly: the integral state is weighted alone.
  CHECK(r.design_gains.KI == Approx(std::sqrt(0.75 / 0.01)).epsilon(1e-9));
}

TEST_CASE("closed-loop poles and (wn, zeta, alpha) as docs/lqr-gain-design.md derives them") {
  const auto& r = results();
  std::vector<double> poles;
  for (Eigen::Index i = 0; i < 3; ++i) {
    CHECK(std::abs(r.care.closed_loop_eigenvalues(i).imag()) < 1e-9);
    poles.push_back(r.care.closed_loop_eigenvalues(i).real());
  }
  std::sort(poles.begin(), poles.end());
  CHECK(poles[0] == Approx(-81.08).epsilon(1e-3));
  CHECK(poles[1] == Approx(-5.459).epsilon(1e-3));
  CHECK(poles[2] == Approx(-0.703).epsilon(1e-3));
  CHECK(r.shape.wn == Approx(21.04).epsilon(1e-3));
  CHECK(r.shape.zeta == Approx(2.057).epsilon(1e-3));
  CHECK(r.shape.alpha == Approx(0.0334).epsilon(2e-3));
  // Within 1.5 % of the printed triple ω_n = 20.8092, ζ = 2.0363, α = 0.0338.
  CHECK(within(r.shape.wn, 20.8092, 0.015));
  CHECK(within(r.shape.zeta, 2.0363, 0.015));
  CHECK(within(r.shape.alpha, 0.0338, 0.015));
  // Step response at max q: ≈ 18.5 % overshoot (the thesis aimed at ≈ 20 %).
  CHECK(r.overshoot_pct == Approx(18.5).margin(0.3));
}

TEST_CASE("the gain schedule keeps the shape, reports rows without authority") {
  const auto& r = results();
  REQUIRE(r.schedule.size() == 84);
  CHECK(r.no_authority_times_s == std::vector<double>{0.0, 83.0});
  CHECK_FALSE(r.schedule.front().has_authority);
  CHECK_FALSE(r.schedule.back().has_authority);
  // At the design row the schedule returns the LQR gains themselves.
  const auto& at60 = r.schedule[60].gains;
  CHECK(at60.KP == Approx(r.design_gains.KP).epsilon(1e-9));
  CHECK(at60.KI == Approx(r.design_gains.KI).epsilon(1e-9));
  CHECK(at60.KD == Approx(r.design_gains.KD).epsilon(1e-9));
  // The gains grow as T_δ → 0 at burn-out.
  CHECK(r.schedule[82].gains.KP > 10 * r.schedule[60].gains.KP);
}

TEST_CASE("scheduled flight: no saturation before tail-off, small tracking error") {
  const auto& r = results();
  REQUIRE(libopt::succeeded(r.flight.status));
  CHECK(r.flight.times.front() == 1.0);
  CHECK(r.flight.times.back() == 83.0);
  INFO("max deflection " << r.max_deflection_deg << " deg, commanded "
                         << r.max_commanded_deflection_deg << " deg, tracking error "
                         << r.max_tracking_error_deg << " deg, tail-off " << r.tailoff_max_deflection_deg);
  CHECK_FALSE(r.limit_reached_before_tailoff);
  CHECK(r.max_commanded_deflection_deg < 3.0);
  CHECK(r.max_deflection_deg > 1.5);  // the gust at max q is the largest demand
  CHECK(r.max_tracking_error_deg < 0.2);
  // The thesis saw the actuator saturate in the tail-off: so do we.
  CHECK(r.tailoff_max_deflection_deg == Approx(3.0).margin(1e-3));
  // The peak deflection comes from the gust centred on t = 60 s.
  double t_peak = 0, peak = 0;
  for (std::size_t i = 0; i < r.flight.times.size(); ++i) {
    if (r.flight.times[i] > 80) break;
    const double d = std::abs(r.flight.states[i](libopt::lqr::kDeflection));
    if (d > peak) { peak = d; t_peak = r.flight.times[i]; }
  }
  CHECK(t_peak == Approx(60).margin(2.0));
}

TEST_CASE("no design exists where the nozzle has no authority") {
  lqr_design::VlmSettings s;
  s.design_time_s = 83;  // T_δ = 0 at burn-out
  const auto r = lqr_design::run_vlm(s);
  CHECK(r.status == libopt::Status::kUnreachable);
  CHECK_THAT(r.message, Catch::Matchers::Contains("(A, B) is not stabilisable"));
}

TEST_CASE("a failed flight simulation reports no peaks, and the finest output step completes") {
  lqr_design::VlmSettings s;
  s.output_step_s = lqr_design::kMinOutputStepS;
  lqr_design::VlmResults r = lqr_design::run_vlm(s);
  REQUIRE(r.status == libopt::Status::kConverged);
  CHECK(r.max_deflection_deg == Approx(2.1336).margin(2e-3));
  CHECK(lqr_design::vlm_summary(s, r).contains("max_deflection_deg"));
  // As CVODES reports a failure: the peaks over a partial flight are no result.
  r.flight.status = libopt::Status::kIntegratorFailure;
  r.status = r.flight.status;
  const nlohmann::json j = lqr_design::vlm_summary(s, r);
  CHECK(j["status"] == "integrator_failure");
  for (const char* key : {"max_deflection_deg", "max_commanded_deflection_deg", "max_tracking_error_deg",
                          "tailoff_max_deflection_deg"}) {
    CHECK_FALSE(j.contains(key));
  }
  CHECK(j.contains("KP"));
  s.output_step_s = 2e-5;
  CHECK_THROWS_AS(lqr_design::validate(s), std::invalid_argument);
}
