// Guesses in and trajectories out of the indirect MPBVP, in physical units.
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "libopt/indirect.h"

namespace libopt {

MpbvpSolution IndirectMpbvp::make_guess(const std::vector<PhaseGuess>& guesses) const {
  const int N = problem_.num_phases();
  if (static_cast<int>(guesses.size()) != N) {
    throw std::invalid_argument("make_guess: " + std::to_string(guesses.size()) +
                                " phase guesses for " + std::to_string(N) + " phases");
  }
  MpbvpSolution s;
  s.phases.resize(N);
  for (int k = 0; k < N; ++k) {
    const PhaseGuess& g = guesses[k];
    const int n = problem_.num_states(k);
    const std::string where = "make_guess: phase " + std::to_string(k);
    if (g.x.rows() != n || g.x.cols() != g.tau.size() || g.tau.size() < 2)
      throw std::invalid_argument(where + ": x must be " + std::to_string(n) +
                                  " x tau.size() with at least two points");
    if (g.lambda.size() && g.lambda.size() != n)
      throw std::invalid_argument(where + ": lambda must have " + std::to_string(n) + " entries");
    const Eigen::VectorXd D = problem_.state_scale(k);
    s.phases[k].tau = g.tau;
    // y = (x̃, λ̃_p, λ̃); the parameter costates start at 0.
    s.phases[k].y.setZero(dimension(k), g.tau.size());
    for (Eigen::Index j = 0; j < g.tau.size(); ++j) {
      s.phases[k].y.col(j).head(n) = g.x.col(j).cwiseQuotient(D);
      s.phases[k].y.col(j).tail(n) = g.lambda.size() ? g.lambda : Eigen::VectorXd::Zero(n);
    }
  }
  s.parameters = Eigen::VectorXd::Zero(num_parameters_);
  for (int e = 0; e <= N; ++e)
    if (time_index_[e] >= 0)
      s.parameters(time_index_[e]) = problem_.event_time(e).value / problem_.time_scale();
  for (int j = 0; j < num_free_parameters(); ++j) {
    const ParameterSpec& spec = problem_.parameter(free_[j]);
    s.parameters(param_offset_ + j) = spec.value / spec.scale;
  }
  const std::string why = s.check_shape(*this);
  if (!why.empty()) throw std::invalid_argument("make_guess: " + why);
  return s;
}

OcpTrajectory IndirectMpbvp::trajectory(const MpbvpSolution& solution) const {
  OcpTrajectory out;
  const int N = problem_.num_phases();
  const double T = problem_.time_scale();
  out.event_times.resize(N + 1);
  for (int e = 0; e <= N; ++e) {
    out.event_times(e) = T * scaled_event_time(e, solution.parameters);
    out.multipliers.push_back(
        solution.parameters.segment(nu_offset_[e], events_[e].num_constraints()));
  }
  out.parameters = parameters(solution.parameters);
  const ParameterOverride guard(free_.empty() ? nullptr : &out.parameters);
  out.min_hamiltonian_curvature = std::numeric_limits<double>::infinity();
  for (int k = 0; k < N; ++k) {
    const ScaledPhase& sp = phases_[k];
    const int n = sp.num_states(), m = sp.num_controls();
    const MpbvpPhaseMesh& mesh = solution.phases[k];
    const Eigen::Index nodes = mesh.tau.size();
    PhaseTrajectory pt;
    pt.t.resize(nodes);
    pt.x.resize(n, nodes);
    pt.lambda.resize(n, nodes);
    pt.u.resize(m, nodes);
    pt.H.resize(nodes);
    pt.Huu_min.resize(nodes);
    const double ta = scaled_event_time(k, solution.parameters);
    const double tb = scaled_event_time(k + 1, solution.parameters);
    for (Eigen::Index j = 0; j < nodes; ++j) {
      const double t = ta + mesh.tau(j) * (tb - ta);
      const Eigen::VectorXd x = mesh.y.col(j).head(n), lambda = mesh.y.col(j).tail(n);
      const ControlSolution c = solve_control(k, t, x, lambda);
      if (!c.ok && out.ok) {
        out.ok = false;
        out.error = "phase " + std::to_string(k) + " node " + std::to_string(j) + ": " + c.error;
      }
      pt.t(j) = T * t;
      pt.x.col(j) = x.cwiseProduct(sp.state_scale());
      pt.lambda.col(j) = sp.physical_costate(lambda);
      pt.u.col(j) = c.u;
      pt.H(j) = c.H;
      // Smallest curvature of H̃ over the free controls.
      std::vector<int> free;
      for (int i = 0; i < m; ++i)
        if (!c.at_bound.empty() && !c.at_bound[i]) free.push_back(i);
      double eig = std::numeric_limits<double>::infinity();
      if (c.tangent.size()) {
        // Unit-norm groups: the Lagrangian's Hessian on the spheres' tangent spaces.
        eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(c.reduced_hessian, Eigen::EigenvaluesOnly)
                  .eigenvalues()
                  .minCoeff();
      } else if (!free.empty() && c.Huu.rows() == m) {
        Eigen::MatrixXd h(free.size(), free.size());
        for (size_t a = 0; a < free.size(); ++a)
          for (size_t b = 0; b < free.size(); ++b) h(a, b) = c.Huu(free[a], free[b]);
        eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(h, Eigen::EigenvaluesOnly)
                  .eigenvalues()
                  .minCoeff();
      }
      pt.Huu_min(j) = eig;
      out.max_abs_hamiltonian = std::max(out.max_abs_hamiltonian, std::abs(c.H));
      out.min_hamiltonian_curvature = std::min(out.min_hamiltonian_curvature, eig);
    }
    out.phases.push_back(std::move(pt));
  }
  return out;
}

}  // namespace libopt
