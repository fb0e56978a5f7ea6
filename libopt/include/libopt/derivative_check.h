#pragma once
// Checks of the AD derivatives against central finite differences, for
// problem authors and the test suite: a problem's phase and event functions
// (first and second order) and the generated MPBVP (∂F/∂y, ∂F/∂P and the
// boundary Jacobian).

#include <string>

#include <Eigen/Core>

#include "libopt/event.h"
#include "libopt/mpbvp.h"
#include "libopt/phase.h"

namespace libopt {

struct DerivativeCheck {
  double max_error = 0.0;   // max |AD − FD| / (1 + |FD|)
  std::string worst;        // where it occurred
  int entries = 0;          // entries compared
  void update(double ad, double fd, const std::string& where);
};

// ∂(f, L, g)/∂w against differences of values, and the Hessian of
// S = w_L L + w_fᵀ f + w_gᵀ g against differences of AD gradients.
DerivativeCheck check_phase_derivatives(const PhaseModel& phase, double t,
                                        const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                        const Eigen::VectorXd& p, const PhaseWeights& weights,
                                        double step = 1e-6);

// ∂(ψ, φ)/∂v and the Hessian of w φ + νᵀψ.
DerivativeCheck check_event_derivatives(const EventModel& event, double t,
                                        const Eigen::VectorXd& x_minus,
                                        const Eigen::VectorXd& x_plus, const Eigen::VectorXd& p,
                                        double cost_weight, const Eigen::VectorXd& nu,
                                        double step = 1e-6);

// ∂F/∂y and ∂F/∂P at every `stride`-th node of `at`, and the boundary
// Jacobian, against central differences of F and g.
DerivativeCheck check_mpbvp_derivatives(const Mpbvp& problem, const MpbvpSolution& at,
                                        int stride = 1, double step = 1e-6);

}  // namespace libopt
