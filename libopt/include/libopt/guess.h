#pragma once
// One initial guess for every back-end, in physical units: per phase the
// states and optionally the controls and (time-varying) costates on a mesh
// of the phase's time, plus optional event times, event multipliers and
// free-parameter values. A solved trajectory converts to a Guess (warm
// starts, continuation, sweeps), and a Guess to what each back-end takes.
//
// Room is reserved for what later strategies carry between solves: the
// switching structure of bang/singular arcs and the NLP's own primal and
// dual values (warm starts of the direct path). Both are optional.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "libopt/ocp.h"
#include "libopt/trajectory.h"

namespace libopt {

struct GuessPhase {
  // The mesh: physical times t (s), increasing, or — when t is empty — the
  // normalised phase time tau ∈ [0, 1], increasing from 0 to 1.
  Eigen::VectorXd t;
  Eigen::VectorXd tau;
  Eigen::MatrixXd x;       // states × points (required)
  Eigen::MatrixXd u;       // controls × points (empty: derived from the states)
  Eigen::MatrixXd lambda;  // physical costates × points (empty: none)
  int num_points() const { return static_cast<int>(x.cols()); }
};

// One arc of a phase's control history (reserved for the switching
// structure of bang–bang and singular solutions).
enum class ArcKind { kLowerBound, kUpperBound, kInterior, kSingular };
std::string to_string(ArcKind kind);  // "lower_bound", "upper_bound", "interior", "singular"
struct Arc {
  int phase = 0;
  int control = 0;
  ArcKind kind = ArcKind::kInterior;
  double t_begin = 0.0, t_end = 0.0;  // s
};

// The direct path's NLP point and multipliers on its mesh (reserved for
// warm starts across solves of the same mesh).
struct NlpWarmStart {
  std::vector<Eigen::VectorXd> node_tau;  // mesh nodes per phase
  Eigen::VectorXd x, z_lower, z_upper, lambda;
  bool empty() const { return x.size() == 0; }
};

struct Guess {
  std::vector<GuessPhase> phases;
  Eigen::VectorXd event_times;               // s, one per event (empty: the problem's)
  std::vector<Eigen::VectorXd> nu;           // physical ν per event (empty: zeros)
  Eigen::VectorXd free_parameters;           // one per free parameter, in order (empty: the specs')
  std::vector<Arc> arcs;                     // reserved
  NlpWarmStart nlp;                          // reserved

  bool has_costates() const;  // every phase has lambda
  bool has_controls() const;  // every phase has u
  // "" when the guess fits `problem` (phase count, dimensions, increasing
  // meshes, finite values, event times ordered), else what is wrong.
  std::string validate(const OcpProblem& problem) const;
  // The mesh of phase k as normalised time τ ∈ [0, 1].
  Eigen::VectorXd phase_tau(int k) const;
  // The guess as per-phase state guesses (τ mesh, states, controls).
  std::vector<StateGuess> state_guesses() const;
  // A copy of `problem` whose free event times start from the guess's
  // times and whose free parameters start from its values (where it has them).
  OcpProblem apply_to(const OcpProblem& problem) const;
};

// A solved trajectory as a guess (every field it has: states, controls,
// costates, event times, ν, free parameters of `problem`).
Guess to_guess(const OcpProblem& problem, const OcpTrajectory& trajectory);

}  // namespace libopt
