// Tables 4–7 of the rendezvous thesis, reproduced by the lqr_design case code:
// every u(0) within 1 N, every amplitude (eq. 4.1) within 0.5 %.

#include <cmath>

#include <catch2/catch.hpp>

#include "rendezvous_case.h"
#include "thesis_tables.h"

using libopt::lqr::Approach;
using libopt::lqr::WeightFamily;
using lqr_design::VariantResult;

namespace {

const lqr_design::RendezvousResults& results() {
  static const lqr_design::RendezvousResults r = lqr_design::run_rendezvous({});
  return r;
}

const VariantResult& find(Approach a, WeightFamily f, int n) {
  for (const auto& v : results().variants)
    if (v.variant.approach == a && v.variant.family == f && v.variant.n == n) return v;
  FAIL("variant not computed");
  throw;  // unreachable
}

void check_force(double computed, double printed, const char* what, int n, const char* family) {
  INFO(what << " " << family << "(" << n << "): computed " << computed << " N, thesis " << printed);
  CHECK(std::abs(computed - printed) <= 1.0);
}

void check_amplitude(double computed, double printed, const char* what, int n, const char* family) {
  INFO(what << " " << family << "(" << n << "): computed " << computed << ", thesis " << printed);
  CHECK(std::abs(computed - printed) <= 0.005 * std::abs(printed));
}

}  // namespace

TEST_CASE("every rendezvous design converges and settles") {
  REQUIRE(results().status == libopt::Status::kConverged);
  CHECK(results().variants.size() == 33);
  for (const auto& v : results().variants) {
    INFO(v.label());
    CHECK(v.care.usable());
    CHECK(v.care.relative_residual < 1e-13);
    REQUIRE(libopt::succeeded(v.response.status));
    // Settled: the slowest mode has decayed by 1e6 over the horizon; with
    // the modal coefficients the state is well below 1e-4 of its start.
    CHECK(v.response.states.back().norm() <= 1e-4 * v.response.states.front().norm());
  }
}

TEST_CASE("Table 4: H-bar amplitudes and controls") {
  for (int n = 1; n <= 5; ++n) {
    const auto& row = thesis::kTable4[n - 1];
    const auto& r = find(Approach::kHbar, WeightFamily::kR, n);
    const auto& q = find(Approach::kHbar, WeightFamily::kQ, n);
    check_amplitude(r.amplitudes.state(0), row.dy_R, "dy", n, "R");
    check_amplitude(q.amplitudes.state(0), row.dy_Q, "dy", n, "Q");
    check_amplitude(r.amplitudes.state(1), row.dvy_R, "dVy", n, "R");
    check_amplitude(q.amplitudes.state(1), row.dvy_Q, "dVy", n, "Q");
    check_force(r.u0(0), row.u0_R, "uy(0)", n, "R");
    check_force(q.u0(0), row.u0_Q, "uy(0)", n, "Q");
    check_amplitude(r.amplitudes.control(0), row.du_R, "duy", n, "R");
    check_amplitude(q.amplitudes.control(0), row.du_Q, "duy", n, "Q");
  }
}

TEST_CASE("Table 5: RV-bar state amplitudes, R-bar and V-bar approaches") {
  for (Approach a : {Approach::kRbar, Approach::kVbar}) {
    const auto* table = a == Approach::kRbar ? thesis::kTable5Rbar : thesis::kTable5Vbar;
    INFO("approach " << to_string(a));
    for (int n = 1; n <= 5; ++n) {
      const auto& row = table[n - 1];
      const auto& r = find(a, WeightFamily::kR, n).amplitudes.state;
      const auto& q = find(a, WeightFamily::kQ, n).amplitudes.state;
      check_amplitude(r(0), row.dx_R, "dx", n, "R");
      check_amplitude(q(0), row.dx_Q, "dx", n, "Q");
      check_amplitude(r(1), row.dz_R, "dz", n, "R");
      check_amplitude(q(1), row.dz_Q, "dz", n, "Q");
      check_amplitude(r(2), row.dvx_R, "dVx", n, "R");
      check_amplitude(q(2), row.dvx_Q, "dVx", n, "Q");
      check_amplitude(r(3), row.dvz_R, "dVz", n, "R");
      check_amplitude(q(3), row.dvz_Q, "dVz", n, "Q");
    }
  }
}

TEST_CASE("Table 6: RV-bar initial controls and control amplitudes") {
  for (Approach a : {Approach::kRbar, Approach::kVbar}) {
    const auto* table = a == Approach::kRbar ? thesis::kTable6Rbar : thesis::kTable6Vbar;
    INFO("approach " << to_string(a));
    for (int n = 1; n <= 5; ++n) {
      const auto& row = table[n - 1];
      const auto& r = find(a, WeightFamily::kR, n);
      const auto& q = find(a, WeightFamily::kQ, n);
      check_force(r.u0(0), row.ux0_R, "ux(0)", n, "R");
      check_force(q.u0(0), row.ux0_Q, "ux(0)", n, "Q");
      check_force(r.u0(1), row.uz0_R, "uz(0)", n, "R");
      check_force(q.u0(1), row.uz0_Q, "uz(0)", n, "Q");
      check_amplitude(r.amplitudes.control(0), row.dux_R, "dux", n, "R");
      check_amplitude(q.amplitudes.control(0), row.dux_Q, "dux", n, "Q");
      check_amplitude(r.amplitudes.control(1), row.duz_R, "duz", n, "R");
      check_amplitude(q.amplitudes.control(1), row.duz_Q, "duz", n, "Q");
    }
  }
}

TEST_CASE("Table 7: R-bar versus V-bar for the same design") {
  for (WeightFamily f : {WeightFamily::kR, WeightFamily::kQ}) {
    const auto* table = f == WeightFamily::kR ? thesis::kTable7R : thesis::kTable7Q;
    const char* family = f == WeightFamily::kR ? "R" : "Q";
    for (int n = 1; n <= 5; ++n) {
      const auto& rbar = find(Approach::kRbar, f, n);
      const auto& vbar = find(Approach::kVbar, f, n);
      // Quantities in the table's order: ux(0), uz(0), Δux, Δuz.
      const double computed[2][4] = {
          {rbar.u0(0), rbar.u0(1), rbar.amplitudes.control(0), rbar.amplitudes.control(1)},
          {vbar.u0(0), vbar.u0(1), vbar.amplitudes.control(0), vbar.amplitudes.control(1)}};
      const char* names[4] = {"ux(0)", "uz(0)", "dux", "duz"};
      for (int k = 0; k < 4; ++k) {
        const auto& printed = table[n - 1].values[k];
        INFO(names[k] << " " << family << "(" << n << ")");
        // The printed difference is the difference of the printed values.
        CHECK(printed[2] == printed[0] - printed[1]);
        const double difference = computed[0][k] - computed[1][k];
        if (k < 2) {
          check_force(computed[0][k], printed[0], "R-bar", n, family);
          check_force(computed[1][k], printed[1], "V-bar", n, family);
          CHECK(std::abs(difference - printed[2]) <= 2.0);
        } else {
          check_amplitude(computed[0][k], printed[0], "R-bar", n, family);
          check_amplitude(computed[1][k], printed[1], "V-bar", n, family);
          CHECK(std::abs(difference - printed[2]) <=
                0.005 * (std::abs(printed[0]) + std::abs(printed[1])));
        }
      }
    }
  }
}
