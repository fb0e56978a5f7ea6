// The phase adapter evaluates derivatives with fixed-size AD types for few
// variables and with the fixed-maximum types otherwise; every path must
// give the same derivatives (against finite differences, and against each
// other in the controls' block).
#include <cmath>

#include <catch2/catch.hpp>

#include "libopt/derivative_check.h"
#include "libopt/phase.h"

using namespace libopt;

namespace {

// n states, m controls, nonlinear couplings between all of them and t.
struct CoupledChain {
  int n = 1, m = 1;
  int num_states() const { return n; }
  int num_controls() const { return m; }
  template <class T>
  void dynamics(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>&, Vec<T>& dx) const {
    for (int i = 0; i < n; ++i) {
      const T& next = x((i + 1) % n);
      dx(i) = sin(x(i)) * next + u(i % m) * u(i % m) * exp(0.1 * t) + cos(u((i + 1) % m) * x(i));
    }
  }
  template <class T>
  T running_cost(const T& t, const Vec<T>& x, const Vec<T>& u, const Vec<T>&) const {
    T L = 0.5 * t * t;
    for (int i = 0; i < m; ++i) L += u(i) * u(i) * x(0);
    return L;
  }
};

}  // namespace

TEST_CASE("phase derivatives agree on every AD path (fixed-size and fixed-maximum)") {
  for (int m : {1, 2}) {
    for (int n : {1, 4, 7, 9, 12}) {  // n + m + 1 variables: both sides of the switch
      CAPTURE(n, m);
      const auto phase = make_phase(CoupledChain{n, m});
      Eigen::VectorXd x(n), u(m), none(0);
      for (int i = 0; i < n; ++i) x(i) = 0.3 + 0.1 * i;
      for (int i = 0; i < m; ++i) u(i) = -0.4 + 0.25 * i;
      PhaseWeights w;
      w.running_cost = 0.7;
      w.dynamics = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
      const DerivativeCheck c = check_phase_derivatives(*phase, 0.2, x, u, none, w);
      INFO(c.worst);
      CHECK(c.entries > 0);
      CHECK(c.max_error < 1e-6);

      // The control solve's evaluation (controls only) against the
      // controls' block of the full one.
      PhaseEvaluation all, controls;
      phase->evaluate(0.2, x, u, none, DerivativeOrder::kSecond, PhaseVariables::kAll, &w, &all);
      phase->evaluate(0.2, x, u, none, DerivativeOrder::kSecond, PhaseVariables::kControls, &w,
                      &controls);
      REQUIRE(controls.hessian.rows() == m);
      CHECK((controls.hessian - all.hessian.block(n, n, m, m)).cwiseAbs().maxCoeff() < 1e-12);
      CHECK((controls.df - all.df.middleCols(n, m)).cwiseAbs().maxCoeff() < 1e-12);
    }
  }
}
