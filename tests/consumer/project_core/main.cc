// A user's program on libopt::core alone (plus a problem statement, which
// depends on the core only): generates the indirect MPBVP of the shipped
// orbit-transfer problem and checks its AD Jacobians against finite
// differences — no solver, no third-party library but Eigen.
#include <libopt/derivative_check.h>
#include <libopt/indirect.h>
#include <libopt/problems/orbit_raising.h>

#include <iostream>

int main() {
  libopt::IndirectMpbvp bvp(libopt::orbit_raising::make_problem());
  libopt::PhaseGuess guess;
  static_cast<libopt::StateGuess&>(guess) = libopt::orbit_raising::spiral_state_guess();
  guess.lambda = Eigen::Vector4d(-1.0, 0.0, -1.0, -1.0);
  const libopt::DerivativeCheck check =
      libopt::check_mpbvp_derivatives(bvp, bvp.make_guess({guess}), 4);
  std::cout << "libopt core consumer: MPBVP dimension " << bvp.dimension(0) << ", "
            << check.entries << " Jacobian entries, max AD-FD error " << check.max_error
            << " (" << check.worst << ")\n";
  // Central differences with step 1e-6 agree to ~1e-8 on this smooth problem.
  return bvp.dimension(0) == 8 && check.entries > 0 && check.max_error < 1e-6 ? 0 : 1;
}
