#pragma once
// The optimal mass distribution problem (lecture §4, Tewari §8.4): given the
// structural ratio σ_k and exhaust velocity v_e,k of every stage and a
// required ideal Δv, choose the payload ratios λ_k = m_0,k+1 / m_0,k that
//     maximise λ_T = Π_k λ_k
//     subject to Δv = −Σ_k v_e,k ln(σ_k + (1 − σ_k) λ_k),   0 < λ_k ≤ 1.
// λ_k = 1 means stage k has no mass: a stage that should not exist.
//
// In x_k = ln λ_k the problem is convex (linear objective, convex constraint
// set), so a KKT point is the unique optimum; the methods of this module
// (sweep.h, lagrange.h) and a generic NLP (staging_nlp.h) can be checked
// against each other and against check_optimality() (optimality.h).

#include <string>
#include <vector>

#include "libopt/status.h"

namespace libopt {
namespace stage_mass {

// Standard gravity used to turn a specific impulse into an exhaust velocity
// (the lecture's v_e = I_sp · 9.81 m/s²).
constexpr double kStandardGravity = 9.81;

struct StagingProblem {
  std::vector<double> exhaust_velocity_mps;  // v_e,k, bottom stage first
  std::vector<double> structural_ratio;      // σ_k = m_s,k / (m_s,k + m_p,k)
  double delta_v_mps = 0;                    // required ideal Δv
  double payload_kg = 0;                     // m_L (only scales the masses)

  std::size_t stages() const { return exhaust_velocity_mps.size(); }
};

// Result of checking a problem before solving it.
struct ProblemCheck {
  // kConverged: solvable; kInvalidInput: malformed (message says what to
  // change); kUnreachable: the stages cannot give the requested Δv.
  Status status = Status::kConverged;
  std::string message;
  double max_delta_v_mps = 0;  // the achievable maximum (0 if malformed)
  bool ok() const { return status == Status::kConverged; }
};
ProblemCheck check_staging_problem(const StagingProblem& problem);

// Largest Δv the stages can give: −Σ v_e,k ln σ_k, approached as every
// λ_k → 0 (an infinitely heavy vehicle for any payload). Requires valid
// stages (throws std::invalid_argument otherwise).
double max_delta_v_mps(const StagingProblem& problem);

// Δv (eq. 44) of payload ratios `lambda`.
double delta_v_mps(const StagingProblem& problem, const std::vector<double>& lambda);

// Mass of every stage for payload ratios `lambda` and the problem's payload.
struct StageMassBreakdown {
  std::vector<double> initial_mass_kg;     // m_0,k: stage k and everything above
  std::vector<double> propellant_kg;       // m_p,k
  std::vector<double> structure_kg;        // m_s,k
  double payload_kg = 0;
  double liftoff_mass_kg = 0;              // m_0,0
};
// Throws std::invalid_argument if a λ_k is not in (0, 1].
StageMassBreakdown stage_masses(const StagingProblem& problem, const std::vector<double>& lambda);

// The problem without the stages in `removed` (0-based, held at λ = 1: they
// contribute neither Δv nor mass). Throws std::invalid_argument on a bad index.
StagingProblem reduced_problem(const StagingProblem& problem, const std::vector<int>& removed);
// λ of the full problem from λ of the reduced one (1 at the removed stages).
std::vector<double> expand_lambda(const std::vector<double>& reduced_lambda,
                                  const std::vector<int>& removed, std::size_t stages);
// The stages not in `removed`, in order.
std::vector<int> free_stages(std::size_t stages, const std::vector<int>& removed);

// What every staging method returns.
struct StagingSolution {
  Status status = Status::kSolverFailure;
  std::string message;
  std::vector<double> lambda;       // every stage; exactly 1 where a bound is active
  double lambda_T = 0;              // Π λ_k
  std::vector<int> active_bounds;   // 0-based stages at λ = 1 (should not exist)
  std::vector<double> reduced_lambda;  // λ of the free stages, from the reduced problem
  double max_delta_v_mps = 0;       // achievable maximum (evidence when unreachable)
  int evaluations = 0;              // rocket-equation or NLP evaluations

  bool usable() const { return status == Status::kConverged; }
  // One line: status, λ, λ_T, active bounds.
  std::string brief_report() const;
};

}  // namespace stage_mass
}  // namespace libopt
