// A user's program: links the installed libopt package, states nothing new
// but solves the shipped orbit-transfer problem with the collocation
// back-end through the public API.
#include <libopt/indirect.h>
#include <libopt/problems/orbit_raising.h>
#include <libopt/solvers/collocation.h>

#include <cmath>
#include <iostream>

int main() {
  libopt::IndirectMpbvp bvp(libopt::orbit_raising::make_problem());
  libopt::PhaseGuess guess;
  static_cast<libopt::StateGuess&>(guess) = libopt::orbit_raising::spiral_state_guess();
  guess.lambda = Eigen::Vector4d(-1.0, 0.0, -1.0, -1.0);
  libopt::CollocationOptions options;
  options.residual_tolerance = 1e-6;
  const libopt::CollocationResult r = libopt::solve_collocation(bvp, bvp.make_guess({guess}), options);
  const auto& y = r.solution.phases[0].y;
  const double r_final = y(0, y.cols() - 1);
  std::cout << "libopt consumer: " << libopt::to_string(r.summary.status) << ", r(t_f) = " << r_final << "\n";
  return r.summary.status == libopt::Status::kConverged && std::abs(r_final - 1.5252777) < 1e-5 ? 0 : 1;
}
