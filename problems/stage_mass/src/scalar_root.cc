// Brent's zero finder (R. P. Brent, "Algorithms for Minimization without
// Derivatives", 1973, ch. 4), written from the published algorithm.
#include "libopt/problems/stage_mass/scalar_root.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace libopt {
namespace stage_mass {

RootResult brent_root(const std::function<double(double)>& f, double a, double b,
                      double x_tolerance, int max_evaluations) {
  RootResult r;
  double fa = f(a), fb = f(b);
  r.evaluations = 2;
  if (!std::isfinite(fa) || !std::isfinite(fb)) return r;
  if (fa == 0) { r.converged = true; r.x = a; r.f = 0; return r; }
  if (fb == 0) { r.converged = true; r.x = b; r.f = 0; return r; }
  if ((fa > 0) == (fb > 0)) { r.x = b; r.f = fb; return r; }
  const double eps = std::numeric_limits<double>::epsilon();
  double c = a, fc = fa, d = b - a, e = d;
  while (r.evaluations < max_evaluations) {
    if ((fb > 0) == (fc > 0)) {  // keep the root between b and c
      c = a; fc = fa; d = e = b - a;
    }
    if (std::fabs(fc) < std::fabs(fb)) {  // b is the best estimate
      a = b; b = c; c = a;
      fa = fb; fb = fc; fc = fa;
    }
    const double tol = 2 * eps * std::fabs(b) + 0.5 * x_tolerance;
    const double m = 0.5 * (c - b);
    if (std::fabs(m) <= tol || fb == 0) {
      r.converged = true; r.x = b; r.f = fb;
      return r;
    }
    if (std::fabs(e) >= tol && std::fabs(fa) > std::fabs(fb)) {
      // Interpolation: secant if only two points, else inverse quadratic.
      const double s = fb / fa;
      double p, q;
      if (a == c) {
        p = 2 * m * s;
        q = 1 - s;
      } else {
        const double qa = fa / fc, rb = fb / fc;
        p = s * (2 * m * qa * (qa - rb) - (b - a) * (rb - 1));
        q = (qa - 1) * (rb - 1) * (s - 1);
      }
      if (p > 0) q = -q; else p = -p;
      if (2 * p < std::min(3 * m * q - std::fabs(tol * q), std::fabs(e * q))) {
        e = d; d = p / q;
      } else {
        d = m; e = m;  // interpolation not trusted: bisect
      }
    } else {
      d = m; e = m;
    }
    a = b; fa = fb;
    b += std::fabs(d) > tol ? d : (m > 0 ? tol : -tol);
    fb = f(b);
    ++r.evaluations;
    if (!std::isfinite(fb)) { r.x = b; r.f = fb; return r; }
  }
  r.x = b; r.f = fb;
  return r;
}

RootResult bracket_decreasing_root(const std::function<double(double)>& f, double x0,
                                   double step, double lower, double upper,
                                   double x_tolerance, int max_evaluations) {
  RootResult r;
  x0 = std::clamp(x0, lower, upper);
  double f0 = f(x0);
  r.evaluations = 1;
  if (!std::isfinite(f0)) { r.x = x0; r.f = f0; return r; }
  if (f0 == 0) { r.converged = true; r.x = x0; return r; }
  // f decreasing: the root lies to the right where f > 0.
  const double direction = f0 > 0 ? 1.0 : -1.0;
  double x1 = x0, f1 = f0;
  while (r.evaluations < max_evaluations) {
    x0 = x1; f0 = f1;
    x1 = std::clamp(x0 + direction * step, lower, upper);
    f1 = f(x1);
    ++r.evaluations;
    if (!std::isfinite(f1)) { r.x = x1; r.f = f1; return r; }
    if ((f1 > 0) != (f0 > 0) || f1 == 0) {
      RootResult b = brent_root(f, std::min(x0, x1), std::max(x0, x1), x_tolerance,
                                max_evaluations - r.evaluations);
      b.evaluations += r.evaluations;
      return b;
    }
    if (x1 == lower || x1 == upper) break;  // no sign change inside the limits
    step *= 2;
  }
  r.x = x1; r.f = f1;
  return r;
}

}  // namespace stage_mass
}  // namespace libopt
