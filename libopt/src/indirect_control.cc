// The control solve of the indirect path: u* = argmin H̃(t, x, λ, u) over
// the admissible box, by projected Newton from the user's closed-form
// guess (or a neutral start), with a search over the circle for angle
// controls when Newton fails or ends at a non-minimum.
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
  SmallMat Huu;
  std::array<bool, kMaxPhaseVariables> at_bound{};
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
    // Active set: at a bound with the gradient pushing outwards.
    int nf = 0;
    for (int i = 0; i < m; ++i) {
      const bool active = (u(i) <= box.lo(i) && g(i) > 0) || (u(i) >= box.hi(i) && g(i) < 0);
      if (!active) free[nf++] = i;
    }
    SmallVec d = SmallVec::Zero(m);
    bool newton_step = true;
    if (nf > 0) {
      SmallMat hf(nf, nf);
      SmallVec gf(nf);
      for (int a = 0; a < nf; ++a) {
        gf(a) = g(free[a]);
        for (int b = 0; b < nf; ++b) hf(a, b) = h(free[a], free[b]);
      }
      Eigen::LLT<SmallMat> llt(hf);
      SmallVec df;
      if (llt.info() == Eigen::Success) {
        df = -llt.solve(gf);
      } else {
        // Not convex here: a scaled gradient step towards lower H.
        newton_step = false;
        const double s = std::max(1.0, hf.cwiseAbs().maxCoeff());
        df = -gf / s;
      }
      for (int a = 0; a < nf; ++a) d(free[a]) = df(a);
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
      if (ham.eval(u_new, &H_new, &g_new, &h_new) &&
          H_new <= H + 1e-14 * (1.0 + std::abs(H))) {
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
  // Final classification and curvature on the free controls.
  r.u = u;
  r.H = H;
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

ControlSolution IndirectMpbvp::solve_control(int phase, double t, const Eigen::VectorXd& x,
                                             const Eigen::VectorXd& lambda) const {
  const ScaledPhase& sp = phases_[phase];
  const PhaseOptions& po = problem_.phase_options(phase);
  const int m = sp.num_controls();
  ControlSolution out;
  out.u.resize(m);
  if (m == 0) {
    out.ok = true;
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
  HamiltonianInU ham(sp, t, x, lambda);
  NewtonResult best = projected_newton(ham, box, u0, options_.control);
  const double curvature_floor = options_.control.min_curvature;
  auto good = [&](const NewtonResult& r) { return r.converged && r.min_eig > curvature_floor; };

  if (!good(best)) {
    // Angle controls: sample the circle for the best start, per angle.
    bool has_angle = false;
    for (int i = 0; i < m && i < static_cast<int>(po.angle_controls.size()); ++i) {
      if (!po.angle_controls[i]) continue;
      has_angle = true;
      const int K = std::max(4, options_.control.circle_samples);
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
      NewtonResult r = projected_newton(ham, box, u, options_.control);
      if (good(r) || (!good(best) && r.converged)) best = r;
    }
    (void)has_angle;
  }
  out.u = best.u;
  out.H = best.H;
  out.Huu = best.Huu;
  out.at_bound.assign(best.at_bound.begin(), best.at_bound.begin() + m);
  out.iterations = best.iterations;
  if (best.not_finite) {
    out.error = "dynamics or running cost returned NaN/Inf (in the control solve)";
    return out;
  }
  if (!best.converged) {
    out.error = "control solve did not converge (H_u = 0 not reached)";
    return out;
  }
  if (!(best.min_eig > curvature_floor)) {
    out.error = "H_uu is not positive definite at the control solution (min eigenvalue " +
                std::to_string(best.min_eig) + "): not a minimum of the Hamiltonian";
    return out;
  }
  out.ok = true;
  return out;
}

}  // namespace libopt
