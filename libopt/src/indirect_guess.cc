#include "libopt/indirect_guess.h"

#include "libopt/scaling.h"

namespace libopt {

MpbvpSolution indirect_guess(const IndirectMpbvp& bvp, const Guess& guess) {
  const OcpProblem& problem = bvp.problem();
  const int N = problem.num_phases();
  MpbvpSolution s;
  s.phases.resize(N);
  for (int k = 0; k < N; ++k) {
    const GuessPhase& p = guess.phases[k];
    const ScaledPhase& sp = bvp.scaled_phase(k);
    const int n = problem.num_states(k);
    s.phases[k].tau = guess.phase_tau(k);
    s.phases[k].y.setZero(bvp.dimension(k), p.num_points());  // (x̃, λ̃_p = 0, λ̃)
    for (int j = 0; j < p.num_points(); ++j) {
      s.phases[k].y.col(j).head(n) = p.x.col(j).cwiseQuotient(sp.state_scale());
      if (p.lambda.cols() == p.x.cols()) s.phases[k].y.col(j).tail(n) = sp.scaled_costate(p.lambda.col(j));
    }
  }
  s.parameters = Eigen::VectorXd::Zero(bvp.num_parameters());
  for (int e = 0; e <= N; ++e) {
    if (bvp.time_parameter(e) >= 0) {
      const double t = guess.event_times.size() ? guess.event_times(e) : problem.event_time(e).value;
      s.parameters(bvp.time_parameter(e)) = t / problem.time_scale();
    }
    const int nc = problem.event(e).num_constraints();
    if (static_cast<int>(guess.nu.size()) == problem.num_events() && guess.nu[e].size() == nc) {
      // ν̃ = ν C / J (see libopt/scaling.h).
      s.parameters.segment(bvp.multiplier_offset(e), nc) =
          guess.nu[e].cwiseProduct(problem.constraint_scale(e)) / problem.cost_scale();
    }
  }
  // Free parameters: the guess's values, else the statement's (p̃ = p / scale).
  const std::vector<int> free = problem.free_parameters();
  for (int j = 0; j < bvp.num_free_parameters(); ++j) {
    const double value = j < guess.free_parameters.size() ? guess.free_parameters(j) : problem.parameter(free[j]).value;
    s.parameters(bvp.free_parameter_index(j)) = value / problem.parameter(free[j]).scale;
  }
  return s;
}

}  // namespace libopt
