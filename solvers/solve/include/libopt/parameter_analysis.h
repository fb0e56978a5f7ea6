#pragma once
// Free static parameters after a solve: which ones sit at a bound (and
// holding them there for the indirect path, whose conditions are those of
// an interior optimum), and the finite-difference check of stationarity:
// re-solving with each parameter perturbed and fixed must change the
// objective by O(δ²) at an interior optimum, and by the first-order
// prediction dJ/dp·δ (+ O(δ²)) into the interval at an active bound.
// (dJ/dp itself, from a trajectory's costates and ν: parameter_gradient()
// in libopt/verify.h.)
#include <string>
#include <vector>

#include <Eigen/Core>

#include "libopt/guess.h"
#include "libopt/ocp.h"
#include "libopt/solve.h"

namespace libopt {

// A free parameter at one of its bounds.
struct HeldParameter {
  int index = 0;       // among the statement's parameters
  int side = 0;        // −1 lower bound, +1 upper bound
  double value = 0.0;  // the bound
};

// The free parameters of `problem` whose values (problem.parameters())
// lie within `tolerance` of a bound, relative to 1 + |bound| (as verify's
// "parameter_bounds"), or beyond it.
std::vector<HeldParameter> parameters_at_bounds(const OcpProblem& problem, double tolerance = 1e-8);
// A copy of `problem` with each of `held` fixed at its bound
// (OcpProblem::fix_parameter): the remaining free parameters keep their
// order.
OcpProblem hold_parameters(const OcpProblem& problem, const std::vector<HeldParameter>& held);
// `guess` for hold_parameters(problem, held): its free-parameter values
// without the held ones.
Guess without_held(const OcpProblem& problem, const Guess& guess, const std::vector<HeldParameter>& held);
// "p3_kg held at its lower bound 2671.2" (joined by "; ").
std::string describe(const OcpProblem& problem, const std::vector<HeldParameter>& held);

struct PerturbationOptions {
  // Steps δ_j = fraction · scale_j, from the larger to the smaller; the
  // observed order of the remainder between two steps is compared.
  std::vector<double> fractions = {1e-2, 5e-3};
  // The remainder r(δ) = ΔJ − (dJ/dp)·δ must fall at least like δ^min_order
  // between consecutive steps (2 for a correct derivative, 1 for a wrong
  // one); below noise_floor (in units of |J| + 1) it counts as converged.
  double min_order = 1.5;
  double noise_floor = 1e-9;
};

// One re-solve: parameter `index` fixed at its optimum + step (physical).
struct PerturbedSolve {
  double step = 0.0;
  double objective = 0.0;
  double change = 0.0;     // J(p + step) − J*
  double predicted = 0.0;  // dJ/dp · step (0 at an interior optimum)
  bool verified = false;
  std::string message;     // the solve's, when it was not verified
};

struct ParameterPerturbation {
  int index = 0;
  std::string name;
  int side = 0;            // the active bound (−1, +1), 0 interior
  double gradient = 0.0;   // dJ/dp at the optimum (physical; 0 assumed at an interior optimum)
  std::vector<PerturbedSolve> solves;  // per fraction: −δ then +δ (only into the interval at a bound)
  double observed_order = 0.0;         // of max |remainder| between the last two fractions
  bool passed = false;
  std::string detail;
};

struct PerturbationCheck {
  bool passed = false;
  std::vector<ParameterPerturbation> parameters;
  double wall_time_s = 0.0;
  std::string report() const;  // one line per parameter
};

// For each free parameter of `problem`: re-solves the problem with it fixed
// at optimum ± δ (the other free parameters free, those at an active bound
// held there), each solve warm-started from `optimum` with `options`. At an
// active bound only the side into the interval is taken and the predicted
// change uses dJ/dp from `gradient` (physical, one entry per statement
// parameter, e.g. parameter_gradient() of the optimum); `gradient` may be
// empty when no bound is active.
PerturbationCheck check_parameter_perturbations(const OcpProblem& problem, const SolveResult& optimum,
                                                const Eigen::VectorXd& gradient, const SolveOptions& options,
                                                const PerturbationOptions& perturbation = {});

}  // namespace libopt
