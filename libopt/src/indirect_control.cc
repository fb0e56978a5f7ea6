// The control solve of the indirect path: u* = argmin H̃(t, x, λ, u) over
// the admissible box, by projected Newton from the user's closed-form
// guess (or a neutral start), with a search over the circle for angle
// controls when Newton fails or ends at a non-minimum. Where H̃ is not
// convex along a control (affine: a bang control; or concave) the control
// goes to the bound with the lower H̃ — for an affine H̃ the one the sign of
// the switching function H̃_u picks — instead of taking gradient steps;
// where H̃ does not depend on a control at all the solve says so. Phases
// with unit-norm control groups go through solve_on_spheres (below): the
// minimiser of H̃ over each group's sphere, the box solve for the rest.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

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

// `fixed`: controls held at their value (the unit-norm groups while the
// other controls are solved, see solve_on_spheres).
NewtonResult projected_newton(HamiltonianInU& ham, const Box& box, SmallVec u,
                              const ControlSolveOptions& options,
                              const std::array<bool, kMaxPhaseVariables>* fixed = nullptr) {
  const int m = static_cast<int>(u.size());
  NewtonResult r;
  if (fixed) r.held = *fixed;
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

// ---- Unit-norm control groups (PhaseOptions::unit_vector_controls) ----
//
// u_g minimises H̃ over its sphere |u_g| = 1. Where H̃ = bᵀu_g + c is affine
// in the group the minimum is u_g = −b/|b| (undetermined when b = 0).
// Otherwise Newton on the sphere: at u_g with an orthonormal tangent basis Z
// (Zᵀu_g = 0) the gradient is Zᵀb and the Hessian Zᵀ(H̃_gg − (u_gᵀb) I)Z
// (the Lagrangian's, with 2μ = −u_gᵀb); the step u_g + Z a is retracted by
// normalisation, with backtracking on H̃. Ungrouped controls are solved by
// the box solve with the groups held, alternating until nothing moves.

using Group = std::vector<int>;

SmallVec part(const SmallVec& u, const Group& g) {
  SmallVec v(static_cast<Eigen::Index>(g.size()));
  for (size_t a = 0; a < g.size(); ++a) v(static_cast<Eigen::Index>(a)) = u(g[a]);
  return v;
}

void put(SmallVec& u, const Group& g, const SmallVec& v) {
  for (size_t a = 0; a < g.size(); ++a) u(g[a]) = v(static_cast<Eigen::Index>(a));
}

// Orthonormal basis (k × (k−1)) of the tangent space at the unit vector v:
// the columns of the Householder reflection that maps e_j to −sign(v_j) v,
// all but column j, with j the largest |v_j| (well conditioned).
SmallMat tangent_basis(const SmallVec& v) {
  const Eigen::Index k = v.size();
  Eigen::Index j = 0;
  v.cwiseAbs().maxCoeff(&j);
  SmallVec w = v;
  w(j) += v(j) >= 0 ? 1.0 : -1.0;
  const double ww = w.squaredNorm();
  SmallMat Z(k, k - 1);
  for (Eigen::Index c = 0, col = 0; c < k; ++c) {
    if (c == j) continue;
    for (Eigen::Index r = 0; r < k; ++r) Z(r, col) = (r == c ? 1.0 : 0.0) - 2.0 * w(r) * w(c) / ww;
    ++col;
  }
  return Z;
}

// Gradient Zᵀb and Hessian Zᵀ(H̃_gg − (u_gᵀb) I)Z of H̃ on group g's sphere.
void on_sphere(const SmallVec& u, const SmallVec& grad, const SmallMat& hess, const Group& g,
               SmallMat* Z, SmallVec* r, SmallMat* R) {
  const Eigen::Index k = static_cast<Eigen::Index>(g.size());
  const SmallVec ug = part(u, g), b = part(grad, g);
  *Z = tangent_basis(ug);
  SmallMat hg(k, k);
  for (Eigen::Index a = 0; a < k; ++a)
    for (Eigen::Index c = 0; c < k; ++c) hg(a, c) = hess(g[a], g[c]);
  hg.diagonal().array() -= ug.dot(b);
  *r = Z->transpose() * b;
  *R = Z->transpose() * hg * (*Z);
}

struct SphereResult {
  bool converged = false;
  bool not_finite = false;
  double H = kInf;
  double min_eig = -kInf;  // of the Hessian on the sphere at the end
  int iterations = 0;
};

// Newton on the sphere of group g from u (the other controls held).
SphereResult sphere_newton(HamiltonianInU& ham, const Group& g, SmallVec& u,
                           const ControlSolveOptions& options) {
  SphereResult res;
  double H;
  SmallVec grad, r;
  SmallMat hess, Z, R;
  if (!ham.eval(u, &H, &grad, &hess)) {
    res.not_finite = true;
    return res;
  }
  // |u_g| = 1: the tolerances of the box solve's relative tests at |u| = 1.
  const double tol = 2.0 * options.step_tolerance;
  for (int it = 0; it < options.max_iterations; ++it) {
    res.iterations = it + 1;
    on_sphere(u, grad, hess, g, &Z, &r, &R);
    const Eigen::LLT<SmallMat> llt(R);
    const bool newton = llt.info() == Eigen::Success;
    SmallVec a;
    if (newton) {
      a = -llt.solve(r);
    } else {
      // Not near a minimum: a scaled gradient step, or off a stationary
      // maximum or saddle along the most negative curvature.
      a = -r / std::max(1.0, R.cwiseAbs().maxCoeff());
      if (a.cwiseAbs().maxCoeff() <= 1e3 * tol)
        a = 0.5 * Eigen::SelfAdjointEigenSolver<SmallMat>(R).eigenvectors().col(0);
    }
    const double step = a.cwiseAbs().maxCoeff();
    const SmallVec ug = part(u, g);
    if (newton && step <= tol) {
      put(u, g, (ug + Z * a).normalized());
      res.converged = true;
      break;
    }
    SmallVec u_new = u, g_new;
    SmallMat h_new;
    double H_new = kInf, alpha = 1.0;
    bool accepted = false;
    for (int ls = 0; ls < 40; ++ls, alpha *= 0.5) {
      put(u_new, g, (ug + alpha * (Z * a)).normalized());
      if (ham.eval(u_new, &H_new, &g_new, &h_new) && H_new <= H + h_tolerance(H)) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      res.converged = newton && step <= 1e3 * tol;
      break;
    }
    u = u_new;
    H = H_new;
    grad = g_new;
    hess = h_new;
    if (newton && alpha * step <= tol) {
      res.converged = true;
      break;
    }
  }
  if (!ham.eval(u, &res.H, &grad, &hess)) {
    res.not_finite = true;
    return res;
  }
  on_sphere(u, grad, hess, g, &Z, &r, &R);
  res.min_eig = min_eigenvalue(R);
  return res;
}

// Minimises H̃ over group g's sphere (other controls held): from the better
// of the current u_g and −b/|b| (b = H̃_u,g at u: the exact minimum when H̃ is
// affine in the group), then from ±e_i if that ends off a minimum.
// `independent`: b = 0, H̃_gg = 0 and H̃ the same at ±e_i.
SphereResult solve_group(HamiltonianInU& ham, const Group& g, SmallVec& u,
                         const ControlSolveOptions& options, bool* independent) {
  *independent = false;
  SphereResult none;
  double H;
  SmallVec grad;
  SmallMat hess;
  if (!ham.eval(u, &H, &grad, &hess)) {
    none.not_finite = true;
    return none;
  }
  const Eigen::Index k = static_cast<Eigen::Index>(g.size());
  const SmallVec b = part(grad, g), ug = part(u, g);
  std::vector<SmallVec> starts;
  if (b.norm() > 0) starts.push_back(-b / b.norm());
  if (ug.norm() > 0) starts.push_back(ug / ug.norm());
  double flat = b.cwiseAbs().maxCoeff();
  for (Eigen::Index a = 0; a < k; ++a)
    for (Eigen::Index c = 0; c < k; ++c) flat = std::max(flat, std::abs(hess(g[a], g[c])));
  std::vector<SmallVec> axes;
  for (Eigen::Index i = 0; i < 2 * k; ++i) {
    SmallVec e = SmallVec::Zero(k);
    e(i / 2) = i % 2 ? -1.0 : 1.0;
    axes.push_back(e);
  }
  if (flat <= options.flat_tolerance) {
    // Nothing to go by at u: H̃ compared at the axes; all equal means the
    // direction does not matter here.
    bool all_equal = true;
    for (const SmallVec& e : axes) {
      SmallVec v = u;
      put(v, g, e);
      double He;
      if (!ham.value(v, &He) || std::abs(He - H) > h_tolerance(H)) all_equal = false;
    }
    if (all_equal) {
      *independent = true;
      return none;
    }
  }
  // The lowest start first; the axes after it as fallbacks.
  std::stable_sort(starts.begin(), starts.end(), [&](const SmallVec& p, const SmallVec& q) {
    SmallVec v = u, w = u;
    put(v, g, p);
    put(w, g, q);
    double Hp = kInf, Hq = kInf;
    ham.value(v, &Hp);
    ham.value(w, &Hq);
    return Hp < Hq;
  });
  starts.insert(starts.end(), axes.begin(), axes.end());
  const double floor = options.min_curvature;
  SphereResult best;
  SmallVec best_u = u;
  bool have = false;
  for (const SmallVec& s : starts) {
    SmallVec v = u;
    put(v, g, s);
    const SphereResult r = sphere_newton(ham, g, v, options);
    if (r.not_finite) continue;
    const bool good = r.converged && r.min_eig > floor;
    const bool best_good = have && best.converged && best.min_eig > floor;
    if (!have || (good && (!best_good || r.H < best.H - h_tolerance(best.H))) ||
        (!best_good && r.converged && !best.converged)) {
      best = r;
      best_u = v;
      have = true;
    }
    if (good && &s == &starts.front()) break;  // the usual case: one Newton solve
  }
  if (!have) {
    none.not_finite = true;
    return none;
  }
  u = best_u;
  return best;
}

template <class Name>
ControlSolution solve_on_spheres(HamiltonianInU& ham, const Box& box, const Eigen::VectorXd& u0,
                                 const std::vector<Group>& groups,
                                 const ControlSolveOptions& options, Name&& name) {
  const int m = static_cast<int>(u0.size());
  ControlSolution out;
  std::array<bool, kMaxPhaseVariables> grouped{};
  for (const Group& g : groups)
    for (int c : g) grouped[c] = true;
  bool others = false;
  for (int i = 0; i < m; ++i) others = others || !grouped[i];
  SmallVec u = u0;
  for (int i = 0; i < m; ++i)
    if (!grouped[i]) u(i) = box.clamp(i, u(i));
  auto fail = [&](ControlStatus status, int control, std::string message) {
    out.u = u;
    out.status = status;
    out.control = control;
    out.error = std::move(message);
    return out;
  };
  auto group_names = [&](const Group& g) {
    std::string s;
    for (int c : g) s += (s.empty() ? "'" : ", '") + name(c) + "'";
    return "(" + s + ")";
  };
  bool converged = false;
  NewtonResult box_r;
  for (int sweep = 0; sweep < options.max_iterations && !converged; ++sweep) {
    const SmallVec before = u;
    bool all = true;
    if (others) {
      box_r = projected_newton(ham, box, u, options, &grouped);
      out.iterations += box_r.iterations;
      u = box_r.u;
      if (box_r.not_finite)
        return fail(ControlStatus::kNotFinite, -1,
                    "dynamics or running cost returned NaN/Inf (in the control solve)");
      if (box_r.independent >= 0)
        return fail(ControlStatus::kIndependent, box_r.independent,
                    "the Hamiltonian does not depend on control '" + name(box_r.independent) +
                        "' here: the minimum principle leaves it undetermined (a singular arc, or "
                        "zero costates: check the costate guess)");
      all = box_r.converged;
    }
    for (const Group& g : groups) {
      bool independent = false;
      const SphereResult s = solve_group(ham, g, u, options, &independent);
      out.iterations += s.iterations;
      if (independent)
        return fail(ControlStatus::kIndependent, g.front(),
                    "the Hamiltonian does not depend on the direction of the unit vector " +
                        group_names(g) +
                        " here (H_u = 0 and H_uu = 0 on the group, the same H along every axis): the "
                        "minimum principle leaves the direction undetermined (a singular arc, or zero "
                        "costates: check the costate guess)");
      if (s.not_finite)
        return fail(ControlStatus::kNotFinite, -1,
                    "dynamics or running cost returned NaN/Inf (in the control solve of the unit "
                    "vector " + group_names(g) + ")");
      all = all && s.converged;
    }
    // One group and nothing else: its own solve is the whole solve.
    const double moved = (u - before).cwiseAbs().maxCoeff();
    converged = all && ((!others && groups.size() == 1) ||
                        moved <= 10.0 * options.step_tolerance * (1.0 + u.cwiseAbs().maxCoeff()));
  }
  // The joint classification: directions u* can move in, and the
  // Lagrangian's Hessian on them (see ControlSolution::tangent).
  double H;
  SmallVec grad;
  SmallMat hess;
  if (!ham.eval(u, &H, &grad, &hess))
    return fail(ControlStatus::kNotFinite, -1,
                "dynamics or running cost returned NaN/Inf (in the control solve)");
  out.u = u;
  out.H = H;
  out.Huu = hess;
  out.at_bound.assign(m, false);
  Eigen::MatrixXd K = hess;
  int r = 0;
  for (int i = 0; i < m; ++i) {
    if (grouped[i]) continue;
    out.at_bound[i] = (u(i) <= box.lo(i) && grad(i) >= 0) || (u(i) >= box.hi(i) && grad(i) <= 0);
    if (!out.at_bound[i]) ++r;
  }
  for (const Group& g : groups) {
    r += static_cast<int>(g.size()) - 1;
    const double s = part(u, g).dot(part(grad, g));
    for (int c : g) K(c, c) -= s;
  }
  out.tangent = Eigen::MatrixXd::Zero(m, r);
  int col = 0;
  for (int i = 0; i < m; ++i)
    if (!grouped[i] && !out.at_bound[i]) out.tangent(i, col++) = 1.0;
  for (const Group& g : groups) {
    const SmallMat Z = tangent_basis(part(u, g));
    for (Eigen::Index a = 0; a < Z.cols(); ++a, ++col)
      for (size_t c = 0; c < g.size(); ++c) out.tangent(g[c], col) = Z(static_cast<Eigen::Index>(c), a);
  }
  out.reduced_hessian = out.tangent.transpose() * K * out.tangent;
  if (!converged)
    return fail(ControlStatus::kNotConverged, -1,
                "control solve did not converge (H_u = 0 on the unit-norm groups' spheres and the "
                "other controls not reached)");
  const double min_eig =
      r > 0 ? Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(out.reduced_hessian, Eigen::EigenvaluesOnly)
                  .eigenvalues()
                  .minCoeff()
            : kInf;
  if (!(min_eig > options.min_curvature))
    return fail(ControlStatus::kNotMinimum, -1,
                "the Hessian of the Lagrangian on the unit-norm groups' tangent spaces is not positive "
                "definite at the control solution (min eigenvalue " + std::to_string(min_eig) +
                    "): not a minimum of the Hamiltonian");
  out.ok = true;
  out.status = ControlStatus::kSolved;
  return out;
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
  if (!po.unit_vector_controls.empty())
    return solve_on_spheres(ham, box, u0, po.unit_vector_controls, options,
                            [&](int i) { return problem_.control_name(phase, i); });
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
