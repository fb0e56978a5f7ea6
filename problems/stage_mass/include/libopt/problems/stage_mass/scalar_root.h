#pragma once
// Scalar root finding for the sweep and the Lagrange closed form: Brent's
// method (inverse quadratic interpolation safeguarded by bisection) on a
// sign-changing bracket, and bracket search by step doubling.

#include <functional>

namespace libopt {
namespace stage_mass {

struct RootResult {
  bool converged = false;  // bracket found and shrunk to the tolerance
  double x = 0;
  double f = 0;
  int evaluations = 0;
};

// Root of f in [a, b] where f(a), f(b) have opposite signs (or one is zero).
// Stops when the bracket is below 4·eps·|x| + x_tolerance. Not converged if
// the signs do not differ or a value is not finite.
RootResult brent_root(const std::function<double(double)>& f, double a, double b,
                      double x_tolerance = 0.0, int max_evaluations = 200);

// Root of a decreasing f near x0: steps of `step` (doubling) towards the sign
// change, within [lower, upper], then brent_root.
RootResult bracket_decreasing_root(const std::function<double(double)>& f, double x0,
                                   double step, double lower, double upper,
                                   double x_tolerance = 0.0, int max_evaluations = 400);

}  // namespace stage_mass
}  // namespace libopt
