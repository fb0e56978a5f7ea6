// The control solve of the indirect path: u* = argmin H̃(t, x, λ, u) over
// the admissible box, by projected Newton from the user's closed-form
// guess (or a neutral start), with a search over the circle for angle
// controls when Newton fails or ends at a non-minimum. Where H̃ is not
// convex along a control (affine: a bang control; or concave) the control
// goes to the bound with the lower H̃ — for an affine H̃ the one the sign of
// the switching function H̃_u picks — instead of taking gradient steps;
// where H̃ does not depend on a control at all the solve says so.
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "libopt/indirect.h"

namespace libopt {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The solve runs at every collocation point: its vectors and matrices have
// a fixed maximum size and live on the stack (no allocation per step).
using SmallVec = Vec<double>;
using SmallMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxPhaseVariables,
                               kMaxPhaseVariables>;

struct Box {
  SmallVec lo, hi;
  double clamp(int i, double v) const { return std::min(std::max(v, lo(i)), hi(i)); }
};

struct NewtonResult {
  bool converged = false;
  SmallVec u;
  double H = kInf;
  SmallVec g;  // H̃_u at u
  SmallMat Huu;
  std::array<bool, kMaxPhaseVariables> at_bound{};
  // Flat controls held fixed: H̃ independent of them, or a flat minimum.
  std::array<bool, kMaxPhaseVariables> held{};
  int independent = -1;  // first control H̃ does not depend on
  int iterations = 0;
  double min_eig = 0.0;
  bool not_finite = false;  // H could not be evaluated at the start point
};

class HamiltonianInU {
 public:
  HamiltonianInU(const ScaledPhase& phase, double t, const Eigen::VectorXd& x,
                 const Eigen::VectorXd& lambda)
      : phase_(phase), t_(t), x_(x), lambda_(lambda) {
    weights_.running_cost = 1.0;
    weights_.dynamics = lambda;
  }
  // H̃, ∂H̃/∂u, ∂²H̃/∂u² at u; false if not finite.
  bool eval(const SmallVec& u, double* H, SmallVec* g, SmallMat* h) {
    phase_.evaluate(t_, x_, u, DerivativeOrder::kSecond, PhaseVariables::kControls, &weights_,
                    &e_);
    if (!e_.finite) return false;
    *H = e_.L + lambda_.dot(e_.f);
    const Eigen::Index m = u.size();
    g->resize(m);
    for (Eigen::Index j = 0; j < m; ++j) {
      double gj = e_.dL(j);
      for (Eigen::Index i = 0; i < lambda_.size(); ++i) gj += lambda_(i) * e_.df(i, j);
      (*g)(j) = gj;
    }
    *h = e_.hessian;
    return std::isfinite(*H);
  }
  bool value(const SmallVec& u, double* H) {
    phase_.evaluate(t_, x_, u, DerivativeOrder::kValue, PhaseVariables::kControls, nullptr, &e_);
    *H = e_.L + lambda_.dot(e_.f);
    return std::isfinite(*H);
  }

 private:
  const ScaledPhase& phase_;
  double t_;
  const Eigen::VectorXd& x_;
  const Eigen::VectorXd& lambda_;
  // Per-thread scratch: keeps its storage from one solve to the next.
  static thread_local PhaseWeights weights_;
  static thread_local PhaseEvaluation e_;
};

thread_local PhaseWeights HamiltonianInU::weights_;
thread_local PhaseEvaluation HamiltonianInU::e_;

// Smallest eigenvalue of the symmetric `h` (closed form for one control).
double min_eigenvalue(const SmallMat& h) {
  if (h.rows() == 1) return h(0, 0);
  return Eigen::SelfAdjointEigenSolver<SmallMat>(h, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
}

// Tolerance of H̃ comparisons (the same as the line search's decrease test).
double h_tolerance(double H) { return 1e-14 * (1.0 + std::abs(H)); }

// The point among `candidates` of control i (others at u) with the lowest
// H̃, if it is below H by more than the comparison tolerance. `all_equal`
// tells whether every candidate had H̃ equal to H (within the tolerance).
bool lowest_candidate(HamiltonianInU& ham, const SmallVec& u, double H, int i,
                      const std::array<double, 2>& candidates, int count, double* best_value,
                      bool* all_equal) {
  SmallVec v = u;
  double best_H = H - h_tolerance(H);
  bool found = false;
  *all_equal = true;
  for (int c = 0; c < count; ++c) {
    v(i) = candidates[c];
    double Hc;
    const bool finite = ham.value(v, &Hc);
    if (!finite || std::abs(Hc - H) > h_tolerance(H)) *all_equal = false;
    if (finite && Hc < best_H) {
      best_H = Hc;
      *best_value = candidates[c];
      found = true;
    }
  }
  return found;
}

NewtonResult projected_newton(HamiltonianInU& ham, const Box& box, SmallVec u,
                              const ControlSolveOptions& options) {
  const int m = static_cast<int>(u.size());
  NewtonResult r;
  for (int i = 0; i < m; ++i) u(i) = box.clamp(i, u(i));
  SmallVec g;
  SmallMat h;
  double H;
  if (!ham.eval(u, &H, &g, &h)) {
    r.u = u;
    r.not_finite = true;
    return r;
  }
  std::array<int, kMaxPhaseVariables> free{};
  for (int it = 0; it < options.max_iterations; ++it) {
    r.iterations = it + 1;
    // Active set: at a bound with the gradient pushing outwards. Flat
    // controls (H̃_u = 0 and a zero row of H̃_uu) cannot be decided by
    // derivatives: H̃ is compared at their bounds instead. The test is two
    // comparisons per control, so regular controls keep the plain path.
    int nf = 0;
    bool moved = false;  // a control sent to a bound (or probe) this iteration
    SmallVec d = SmallVec::Zero(m);
    for (int i = 0; i < m; ++i) {
      if (r.held[i]) continue;
      const bool active = (u(i) <= box.lo(i) && g(i) > 0) || (u(i) >= box.hi(i) && g(i) < 0);
      if (active) continue;
      if (std::abs(g(i)) <= options.flat_tolerance &&
          h.row(i).cwiseAbs().maxCoeff() <= options.flat_tolerance) {
        const double reach = std::max(1.0, std::abs(u(i)));
        const std::array<double, 2> probes{
            std::isfinite(box.lo(i)) ? box.lo(i) : u(i) - reach,
            std::isfinite(box.hi(i)) ? box.hi(i) : u(i) + reach};
        double to = u(i);
        bool all_equal = true;
        if (lowest_candidate(ham, u, H, i, probes, 2, &to, &all_equal)) {
          d(i) = to - u(i);
          moved = true;
        } else {
          // Nothing lower nearby: a flat minimum (its zero curvature is
          // judged below) or, when H̃ is the same everywhere, independence.
          r.held[i] = true;
          if (all_equal && r.independent < 0) r.independent = i;
        }
        continue;
      }
      free[nf++] = i;
    }
    bool newton_step = !moved;
    if (nf > 0 && !moved) {
      SmallMat hf(nf, nf);
      SmallVec gf(nf);
      for (int a = 0; a < nf; ++a) {
        gf(a) = g(free[a]);
        for (int b = 0; b < nf; ++b) hf(a, b) = h(free[a], free[b]);
      }
      Eigen::LLT<SmallMat> llt(hf);
      if (llt.info() == Eigen::Success) {
        const SmallVec df = -llt.solve(gf);
        for (int a = 0; a < nf; ++a) d(free[a]) = df(a);
      } else {
        newton_step = false;
        // Not convex here. Along a control with H̃_ii ≤ 0 (affine: a bang
        // control; or concave) the minimum over its interval is at an end:
        // go to the bound with the lower H̃, e.g. the one the sign of the
        // switching function H̃_u picks when H̃ is affine.
        for (int a = 0; a < nf; ++a) {
          const int i = free[a];
          if (!(h(i, i) <= 0.0)) continue;
          std::array<double, 2> ends{};
          int count = 0;
          if (std::isfinite(box.lo(i))) ends[count++] = box.lo(i);
          if (std::isfinite(box.hi(i))) ends[count++] = box.hi(i);
          double to = u(i);
          bool all_equal;
          if (count > 0 && lowest_candidate(ham, u, H, i, ends, count, &to, &all_equal)) {
            d(i) = to - u(i);
            moved = true;
          }
        }
        if (!moved) {
          // No bound to go to (e.g. an angle near a maximum): a scaled
          // gradient step towards lower H.
          const double s = std::max(1.0, hf.cwiseAbs().maxCoeff());
          for (int a = 0; a < nf; ++a) d(free[a]) = -gf(a) / s;
        }
      }
    }
    // A Newton step negligible relative to u itself: take it without
    // evaluating H there (the derivatives at u serve). The test is relative
    // on purpose: controls near zero (e.g. a regulator's at the end of its
    // horizon) must keep every digit.
    if (newton_step && d.cwiseAbs().maxCoeff() <= options.step_tolerance * u.cwiseAbs().maxCoeff()) {
      for (int i = 0; i < m; ++i) u(i) = box.clamp(i, u(i) + d(i));
      r.converged = true;
      break;
    }
    // Step with projection and backtracking on H.
    double alpha = 1.0;
    SmallVec u_new = u;
    double H_new = kInf;
    SmallVec g_new;
    SmallMat h_new;
    bool accepted = false;
    for (int ls = 0; ls < 40; ++ls, alpha *= 0.5) {
      for (int i = 0; i < m; ++i) u_new(i) = box.clamp(i, u(i) + alpha * d(i));
      if (ham.eval(u_new, &H_new, &g_new, &h_new) && H_new <= H + h_tolerance(H)) {
        accepted = true;
        break;
      }
    }
    const double step = (u_new - u).cwiseAbs().maxCoeff();
    if (!accepted) {
      // No decrease possible at machine precision: we are at the minimum if
      // the Newton step was tiny.
      r.converged = newton_step && d.cwiseAbs().maxCoeff() <=
                                       1e3 * options.step_tolerance * (1.0 + u.cwiseAbs().maxCoeff());
      break;
    }
    u = u_new;
    H = H_new;
    g = g_new;
    h = h_new;
    if (newton_step && step <= options.step_tolerance * (1.0 + u.cwiseAbs().maxCoeff())) {
      r.converged = true;
      break;
    }
  }
  // Final classification and curvature on the free controls (held flat
  // ones included: a zero curvature is no proof of a minimum).
  r.u = u;
  r.H = H;
  r.g = g;
  r.Huu = h;
  int nf = 0;
  for (int i = 0; i < m; ++i) {
    r.at_bound[i] = (u(i) <= box.lo(i) && g(i) >= 0) || (u(i) >= box.hi(i) && g(i) <= 0);
    if (!r.at_bound[i]) free[nf++] = i;
  }
  r.min_eig = kInf;
  if (nf > 0) {
    SmallMat hf(nf, nf);
    for (int a = 0; a < nf; ++a)
      for (int b = 0; b < nf; ++b) hf(a, b) = h(free[a], free[b]);
    r.min_eig = min_eigenvalue(hf);
  }
  return r;
}

}  // namespace

std::string to_string(ControlStatus status) {
  switch (status) {
    case ControlStatus::kSolved: return "solved";
    case ControlStatus::kNotFinite: return "not_finite";
    case ControlStatus::kNotConverged: return "not_converged";
    case ControlStatus::kNotMinimum: return "not_minimum";
    case ControlStatus::kIndependent: return "independent";
    case ControlStatus::kUnbounded: return "unbounded";
  }
  return "unknown";
}

ControlSolution IndirectMpbvp::solve_control(int phase, double t, const Eigen::VectorXd& x,
                                             const Eigen::VectorXd& lambda) const {
  if (control_law(phase)) return law_control(phase, t, x, lambda, nullptr);  // multi-arc arcs
  const ScaledPhase& sp = phases_[phase];
  const PhaseOptions& po = problem_.phase_options(phase);
  const ControlSolveOptions& options = options_.control;
  const int m = sp.num_controls();
  ControlSolution out;
  out.u.resize(m);
  if (m == 0) {
    out.ok = true;
    out.status = ControlStatus::kSolved;
    HamiltonianInU ham(sp, t, x, lambda);
    ham.value(out.u, &out.H);
    return out;
  }
  Box box{po.control_lower.size() ? SmallVec(po.control_lower) : SmallVec::Constant(m, -kInf),
          po.control_upper.size() ? SmallVec(po.control_upper) : SmallVec::Constant(m, kInf)};
  // Start point: the user's closed form (physical arguments), else the
  // middle of the box, else 0 (or the finite bound).
  Eigen::VectorXd u0(m);
  const double T = sp.time_scale();
  Eigen::VectorXd p = problem_.parameters();
  if (!sp.model().control_guess(T * t, x.cwiseProduct(sp.state_scale()),
                                sp.physical_costate(lambda), p, u0) ||
      u0.size() != m || !u0.allFinite()) {
    u0.resize(m);
    for (int i = 0; i < m; ++i) {
      const bool lo = std::isfinite(box.lo(i)), hi = std::isfinite(box.hi(i));
      u0(i) = (lo && hi) ? 0.5 * (box.lo(i) + box.hi(i)) : lo ? box.lo(i) : hi ? box.hi(i) : 0.0;
    }
  }
  auto is_angle = [&](int i) {
    return i < static_cast<int>(po.angle_controls.size()) && po.angle_controls[i];
  };
  HamiltonianInU ham(sp, t, x, lambda);
  NewtonResult best = projected_newton(ham, box, u0, options);
  const double curvature_floor = options.min_curvature;
  auto good = [&](const NewtonResult& r) {
    return r.converged && r.independent < 0 && r.min_eig > curvature_floor;
  };

  if (!good(best)) {
    // Angle controls: sample the circle for the best start, per angle.
    for (int i = 0; i < m; ++i) {
      if (!is_angle(i)) continue;
      const int K = std::max(4, options.circle_samples);
      SmallVec u = best.u.size() ? best.u : SmallVec(u0);
      double best_h = kInf, best_angle = u(i);
      for (int s = 0; s < K; ++s) {
        u(i) = -M_PI + 2.0 * M_PI * s / K;
        double h;
        if (ham.value(u, &h) && h < best_h) {
          best_h = h;
          best_angle = u(i);
        }
      }
      u(i) = best_angle;
      NewtonResult r = projected_newton(ham, box, u, options);
      if (good(r) || (!good(best) && r.converged)) best = r;
    }
  }
  out.u = best.u;
  out.H = best.H;
  out.Huu = best.Huu;
  out.at_bound.assign(best.at_bound.begin(), best.at_bound.begin() + m);
  out.iterations = best.iterations;
  auto fail = [&](ControlStatus status, int control, std::string message) {
    out.status = status;
    out.control = control;
    out.error = std::move(message);
    return out;
  };
  if (best.not_finite)
    return fail(ControlStatus::kNotFinite, -1,
                "dynamics or running cost returned NaN/Inf (in the control solve)");
  if (best.independent >= 0) {
    const int i = best.independent;
    const bool bounded = std::isfinite(box.lo(i)) && std::isfinite(box.hi(i));
    return fail(ControlStatus::kIndependent, i,
                "the Hamiltonian does not depend on control '" + problem_.control_name(phase, i) +
                    "' here (H_u = 0, H_uu = 0 and the same H " +
                    (bounded ? "at both bounds" : "at u +/- max(1, |u|)") +
                    "): the minimum principle leaves it undetermined (a singular arc, or zero "
                    "costates: check the costate guess)");
  }
  if (!best.converged) {
    // An unbounded control on which H̃ is affine has no minimum: say so
    // rather than report a slow descent (angles are periodic, never affine).
    for (int i = 0; i < m; ++i) {
      if (is_angle(i) || best.at_bound[i] || best.held[i]) continue;
      const bool descent_unbounded = (best.g(i) > 0 && !std::isfinite(box.lo(i))) ||
                                     (best.g(i) < 0 && !std::isfinite(box.hi(i)));
      if (descent_unbounded && best.Huu.row(i).cwiseAbs().maxCoeff() <= options.flat_tolerance)
        return fail(ControlStatus::kUnbounded, i,
                    "the Hamiltonian is affine in control '" + problem_.control_name(phase, i) +
                        "' (H_u = " + std::to_string(best.g(i)) + ", H_uu = 0) and the control has no " +
                        (best.g(i) > 0 ? "lower" : "upper") +
                        " bound: H has no minimum (give the control bounds)");
    }
    return fail(ControlStatus::kNotConverged, -1,
                "control solve did not converge (H_u = 0 not reached)");
  }
  if (!(best.min_eig > curvature_floor))
    return fail(ControlStatus::kNotMinimum, -1,
                "H_uu is not positive definite at the control solution (min eigenvalue " +
                    std::to_string(best.min_eig) + "): not a minimum of the Hamiltonian");
  out.ok = true;
  out.status = ControlStatus::kSolved;
  return out;
}

}  // namespace libopt
