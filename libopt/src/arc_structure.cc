// Detection of bound, interior, singular arcs and ringing on a solved
// trajectory (see arc_structure.h for the rules).
#include "libopt/arc_structure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include "libopt/scaling.h"

namespace libopt {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Per point and control of one phase: the switching function H̃_u (NaN
// without costates) and |H̃_uu(i, i)| (NaN where not finite).
struct PhaseSeries {
  Eigen::MatrixXd sigma;      // controls × points
  Eigen::MatrixXd curvature;  // controls × points
  bool used_costates = true;
};

PhaseSeries evaluate_series(const OcpProblem& problem, int k, const PhaseTrajectory& pt) {
  const ScaledPhase sp(problem, k);
  const int n = sp.num_states(), m = sp.num_controls();
  const Eigen::Index N = pt.t.size();
  const double T = problem.time_scale();
  PhaseSeries s;
  s.sigma = Eigen::MatrixXd::Constant(m, N, kNaN);
  s.curvature = Eigen::MatrixXd::Constant(m, N, kNaN);
  const bool have_lambda = pt.lambda.rows() == n && pt.lambda.cols() == N;
  PhaseWeights w;
  PhaseEvaluation e;
  for (Eigen::Index j = 0; j < N; ++j) {
    const double t = pt.t(j) / T;
    const Eigen::VectorXd x = pt.x.col(j).cwiseQuotient(sp.state_scale());
    const Eigen::VectorXd u = pt.u.col(j);
    if (have_lambda && pt.lambda.col(j).allFinite()) {
      const Eigen::VectorXd lambda = sp.scaled_costate(pt.lambda.col(j));
      w.running_cost = 1.0;
      w.dynamics = lambda;
      sp.evaluate(t, x, u, DerivativeOrder::kSecond, PhaseVariables::kControls, &w, &e);
      if (!e.finite) continue;
      for (int i = 0; i < m; ++i) {
        s.sigma(i, j) = e.dL(i) + lambda.dot(e.df.col(i));
        s.curvature(i, j) = std::abs(e.hessian(i, i));
      }
      // A unit-norm group's components are not free one by one: their
      // curvature is the Lagrangian's on the sphere, Zᵀ(H̃_gg − (u_gᵀH̃_u,g) I)Z
      // (Z ⟂ u_g), smallest eigenvalue (e.g. |b| where H̃ = bᵀu_g + …; zero
      // only where the direction is singular).
      for (const std::vector<int>& g : problem.phase_options(k).unit_vector_controls) {
        const Eigen::Index q = static_cast<Eigen::Index>(g.size());
        Eigen::MatrixXd v(q, 1), h(q, q);
        double ub = 0.0;
        for (Eigen::Index a = 0; a < q; ++a) {
          v(a, 0) = u(g[a]);
          ub += u(g[a]) * s.sigma(g[a], j);
          for (Eigen::Index c = 0; c < q; ++c) h(a, c) = e.hessian(g[a], g[c]);
        }
        h.diagonal().array() -= ub;
        const Eigen::MatrixXd Z =
            Eigen::MatrixXd(Eigen::HouseholderQR<Eigen::MatrixXd>(v).householderQ()).rightCols(q - 1);
        const double c = std::abs(
            Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Z.transpose() * h * Z, Eigen::EigenvaluesOnly)
                .eigenvalues()
                .minCoeff());
        for (int i : g) s.curvature(i, j) = c;
      }
      continue;
    }
    // No costates here: H is affine in u_i for every λ only if L and each
    // f_k are, so take the largest of their curvatures.
    s.used_costates = false;
    Eigen::VectorXd largest = Eigen::VectorXd::Zero(m);
    bool finite = true;
    for (int c = -1; c < n && finite; ++c) {
      w.running_cost = c < 0 ? 1.0 : 0.0;
      w.dynamics = Eigen::VectorXd::Zero(n);
      if (c >= 0) w.dynamics(c) = 1.0;
      sp.evaluate(t, x, u, DerivativeOrder::kSecond, PhaseVariables::kControls, &w, &e);
      finite = e.finite;
      for (int i = 0; i < m && finite; ++i)
        largest(i) = std::max(largest(i), std::abs(e.hessian(i, i)));
    }
    if (finite) s.curvature.col(j) = largest;
    // Unit-norm groups: H affine in u_g is no singular arc on the sphere;
    // without costates nothing tells (NaN: no evidence of a singular arc).
    for (const std::vector<int>& g : problem.phase_options(k).unit_vector_controls)
      for (int i : g) s.curvature(i, j) = kNaN;
  }
  return s;
}

enum class PointClass { kLower, kUpper, kRegular, kSingular };

bool is_bound(PointClass c) { return c == PointClass::kLower || c == PointClass::kUpper; }

ArcKind kind_of(PointClass c) {
  switch (c) {
    case PointClass::kLower: return ArcKind::kLowerBound;
    case PointClass::kUpper: return ArcKind::kUpperBound;
    case PointClass::kSingular: return ArcKind::kSingular;
    case PointClass::kRegular: break;
  }
  return ArcKind::kInterior;
}

struct Run {
  PointClass cls;
  int first, last;
};

std::string format_time(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", t);
  return buf;
}

std::string interval(const Arc& a) {
  return "[" + format_time(a.t_begin) + ", " + format_time(a.t_end) + "]";
}

// Linear interpolation of the zero of v between points j and j + 1.
double zero_between(double ta, double tb, double va, double vb) {
  if (va == vb) return 0.5 * (ta + tb);
  return ta + va / (va - vb) * (tb - ta);
}

class ControlDetector {
 public:
  ControlDetector(const OcpProblem& problem, int k, int i, const PhaseTrajectory& pt,
                  const PhaseSeries& series, const ArcStructureOptions& options)
      : t_(pt.t), u_(pt.u.row(i).transpose()), sigma_(series.sigma.row(i).transpose()),
        curvature_(series.curvature.row(i).transpose()), options_(options) {
    const PhaseOptions& po = problem.phase_options(k);
    lo_ = po.control_lower.size() ? po.control_lower(i) : -INFINITY;
    hi_ = po.control_upper.size() ? po.control_upper(i) : INFINITY;
    const bool flo = std::isfinite(lo_), fhi = std::isfinite(hi_);
    bound_scale_ = (flo && fhi) ? hi_ - lo_
                   : flo        ? std::max(1.0, std::abs(lo_))
                   : fhi        ? std::max(1.0, std::abs(hi_))
                                : 0.0;
    result_.phase = k;
    result_.control = i;
  }

  ControlArcs run() {
    const int N = static_cast<int>(t_.size());
    if (N == 0) return result_;
    std::vector<Run> runs;
    for (int j = 0; j < N; ++j) {
      const PointClass c = classify(j);
      if (runs.empty() || runs.back().cls != c)
        runs.push_back({c, j, j});
      else
        runs.back().last = j;
    }
    drop_transitions(runs);
    std::vector<double> switches;
    for (size_t r = 0; r + 1 < runs.size(); ++r) switches.push_back(switch_time(runs[r], runs[r + 1]));
    for (size_t r = 0; r < runs.size(); ++r) {
      DetectedArc d;
      d.arc.phase = result_.phase;
      d.arc.control = result_.control;
      d.arc.kind = kind_of(runs[r].cls);
      d.arc.t_begin = r == 0 ? t_(0) : switches[r - 1];
      d.arc.t_end = r + 1 == runs.size() ? t_(N - 1) : switches[r];
      d.first_point = runs[r].first;
      d.last_point = runs[r].last;
      d.max_abs_curvature = 0.0;
      for (int j = d.first_point; j <= d.last_point; ++j)
        d.max_abs_curvature = std::isnan(curvature_(j)) ? kNaN
                                                        : std::max(d.max_abs_curvature, curvature_(j));
      if (!is_bound(runs[r].cls)) detect_ringing(&d);
      result_.ringing = result_.ringing || d.ringing;
      result_.ringing_amplitude = std::max(result_.ringing_amplitude, d.ringing_amplitude);
      result_.arcs.push_back(d);
    }
    result_.switching_times = switches;
    describe();
    return result_;
  }

 private:
  PointClass classify(int j) const {
    const double tol = options_.bound_tolerance * bound_scale_;
    if (std::isfinite(lo_) && u_(j) <= lo_ + tol) return PointClass::kLower;
    if (std::isfinite(hi_) && u_(j) >= hi_ - tol) return PointClass::kUpper;
    // NaN curvature (not evaluable) is no evidence of a singular arc.
    return curvature_(j) <= options_.singular_curvature ? PointClass::kSingular : PointClass::kRegular;
  }

  // Short interior runs between arcs on opposite bounds are the points a
  // discretisation puts on the jump of a switch: remove them.
  void drop_transitions(std::vector<Run>& runs) const {
    for (size_t r = 0; r < runs.size(); ++r) {
      if (!is_bound(runs[r].cls)) continue;
      size_t s = r + 1;
      int between = 0;
      while (s < runs.size() && !is_bound(runs[s].cls)) between += runs[s].last - runs[s].first + 1, ++s;
      if (s < runs.size() && s > r + 1 && runs[s].cls != runs[r].cls &&
          between <= options_.transition_points)
        runs.erase(runs.begin() + static_cast<long>(r) + 1, runs.begin() + static_cast<long>(s));
    }
  }

  double bound_value(PointClass c) const { return c == PointClass::kLower ? lo_ : hi_; }

  double switch_time(const Run& a, const Run& b) const {
    const double ta = t_(a.last), tb = t_(b.first), middle = 0.5 * (ta + tb);
    if (is_bound(a.cls) && is_bound(b.cls)) {
      // Bang–bang: where the switching function changes sign, else where
      // the control crosses the middle of its bounds.
      for (int j = a.last; j < b.first; ++j)
        if (std::isfinite(sigma_(j)) && std::isfinite(sigma_(j + 1)) &&
            sigma_(j) * sigma_(j + 1) <= 0.0 && sigma_(j) != sigma_(j + 1))
          return zero_between(t_(j), t_(j + 1), sigma_(j), sigma_(j + 1));
      const double level = 0.5 * (lo_ + hi_);
      for (int j = a.last; j < b.first; ++j)
        if ((u_(j) - level) * (u_(j + 1) - level) <= 0.0)
          return zero_between(t_(j), t_(j + 1), u_(j) - level, u_(j + 1) - level);
      return middle;
    }
    // Bound ↔ regular interior arc: the control is continuous at the
    // junction, so extrapolate the interior arc to the bound.
    int p = -1, q = -1;
    double bound = 0.0;
    if (a.cls == PointClass::kRegular && is_bound(b.cls) && a.last > a.first) {
      p = a.last - 1, q = a.last, bound = bound_value(b.cls);
    } else if (b.cls == PointClass::kRegular && is_bound(a.cls) && b.last > b.first) {
      p = b.first, q = b.first + 1, bound = bound_value(a.cls);
    }
    if (p >= 0 && u_(p) != u_(q)) {
      const double tj = t_(p) + (bound - u_(p)) / (u_(q) - u_(p)) * (t_(q) - t_(p));
      if (tj >= ta && tj <= tb) return tj;
    }
    // A jump somewhere in the gap (e.g. bang → singular).
    return middle;
  }

  void detect_ringing(DetectedArc* d) const {
    const int first = d->first_point, last = d->last_point;
    if (last - first < 3) return;
    double scale = bound_scale_ > 0.0 && std::isfinite(lo_) && std::isfinite(hi_) ? bound_scale_ : 0.0;
    if (scale == 0.0) {
      scale = 1.0;
      for (int j = first; j <= last; ++j) scale = std::max(scale, std::abs(u_(j)));
    }
    const double threshold = options_.ringing_tolerance * scale;
    // Reversal at j: differences d_{j-1} = u_j − u_{j−1} and d_j = u_{j+1} − u_j of opposite signs.
    std::vector<int> reversals;
    for (int j = first + 1; j < last; ++j) {
      const double d0 = u_(j) - u_(j - 1), d1 = u_(j + 1) - u_(j);
      if (d0 * d1 < 0.0 && std::abs(d0) >= threshold && std::abs(d1) >= threshold)
        reversals.push_back(j);
    }
    // Runs of reversals at most two points apart: a period of 2–4 points.
    size_t begin = 0;
    for (size_t r = 1; r <= reversals.size(); ++r) {
      if (r < reversals.size() && reversals[r] - reversals[r - 1] <= 2) continue;
      const int count = static_cast<int>(r - begin);
      if (count >= options_.ringing_min_reversals) {
        d->ringing = true;
        d->reversals += count;
        for (size_t q = begin; q < r; ++q) {
          const int j = reversals[q];
          const double step = std::max(std::abs(u_(j) - u_(j - 1)), std::abs(u_(j + 1) - u_(j)));
          d->ringing_amplitude = std::max(d->ringing_amplitude, 0.5 * step);
        }
      }
      begin = r;
    }
  }

  void describe() {
    std::string text, ringing;
    for (const DetectedArc& d : result_.arcs) {
      if (!text.empty()) text += " – ";
      text += arc_label(d.arc.kind) + " " + interval(d.arc);
      if (d.ringing)
        ringing += "; ringing on " + arc_label(d.arc.kind) + " " + interval(d.arc) +
                   " (amplitude " + format_time(d.ringing_amplitude) + ")";
    }
    result_.description = text + ringing;
  }

  const Eigen::VectorXd& t_;
  Eigen::VectorXd u_, sigma_, curvature_;
  const ArcStructureOptions& options_;
  double lo_, hi_, bound_scale_;
  ControlArcs result_;
};

void check_fits(const OcpProblem& problem, const OcpTrajectory& trajectory) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("detect_arc_structure: " + what);
  };
  if (static_cast<int>(trajectory.phases.size()) != problem.num_phases())
    fail("the trajectory has " + std::to_string(trajectory.phases.size()) +
         " phases, the problem " + std::to_string(problem.num_phases()));
  for (int k = 0; k < problem.num_phases(); ++k) {
    const PhaseTrajectory& pt = trajectory.phases[k];
    const std::string where = "phase " + std::to_string(k) + ": ";
    const Eigen::Index N = pt.t.size();
    if (pt.x.rows() != problem.num_states(k) || pt.x.cols() != N)
      fail(where + "x must be " + std::to_string(problem.num_states(k)) + " x t.size()");
    if (pt.u.rows() != problem.num_controls(k) || pt.u.cols() != N)
      fail(where + "u must be " + std::to_string(problem.num_controls(k)) + " x t.size()");
    for (Eigen::Index j = 1; j < N; ++j)
      if (!(pt.t(j) >= pt.t(j - 1))) fail(where + "times must be nondecreasing");
    if (!pt.u.allFinite() || !pt.x.allFinite()) fail(where + "x and u must be finite");
  }
}

}  // namespace

std::string arc_label(ArcKind kind) {
  switch (kind) {
    case ArcKind::kLowerBound: return "lower";
    case ArcKind::kUpperBound: return "upper";
    case ArcKind::kInterior: return "interior";
    case ArcKind::kSingular: return "singular";
  }
  return "unknown";
}

std::vector<Arc> ArcStructure::arcs() const {
  std::vector<Arc> all;
  for (const ControlArcs& c : controls)
    for (const DetectedArc& d : c.arcs) all.push_back(d.arc);
  return all;
}

ArcStructure detect_arc_structure(const OcpProblem& problem, const OcpTrajectory& trajectory,
                                  const ArcStructureOptions& options) {
  check_fits(problem, trajectory);
  ArcStructure out;
  for (int k = 0; k < problem.num_phases(); ++k) {
    const int m = problem.num_controls(k);
    if (m == 0) continue;
    const PhaseTrajectory& pt = trajectory.phases[k];
    const PhaseSeries series = evaluate_series(problem, k, pt);
    out.used_costates = out.used_costates && series.used_costates;
    const std::string phase_name =
        problem.phase_options(k).name.empty() ? "" : " (" + problem.phase_options(k).name + ")";
    for (int i = 0; i < m; ++i) {
      ControlArcs c = ControlDetector(problem, k, i, pt, series, options).run();
      out.ringing = out.ringing || c.ringing;
      out.ringing_amplitude = std::max(out.ringing_amplitude, c.ringing_amplitude);
      if (!out.description.empty()) out.description += "\n";
      out.description += "phase " + std::to_string(k) + phase_name + ", control " +
                         problem.control_name(k, i) + ": " + c.description;
      out.controls.push_back(std::move(c));
    }
  }
  return out;
}

}  // namespace libopt
