#pragma once
// A solution of a multi-phase problem in physical units, whichever path
// produced it: per phase the times, states, controls, costates and the
// Hamiltonian on the solution's points, and per event the time and the
// constraint multipliers. The indirect path fills every field; the direct
// path's costates are estimates from the NLP multipliers and its H is
// computed from them (NaN where it has none).

#include <string>
#include <vector>

#include <Eigen/Core>

namespace libopt {

struct PhaseTrajectory {
  Eigen::VectorXd t;        // s
  Eigen::MatrixXd x;        // states × points, physical
  Eigen::MatrixXd lambda;   // physical costates (∂J/∂x)
  Eigen::MatrixXd u;        // controls × points
  Eigen::VectorXd H;        // scaled Hamiltonian H̃ (cost rate O(1))
  Eigen::VectorXd Huu_min;  // smallest eigenvalue of H̃_uu on free controls
  Eigen::MatrixXd g;        // path constraints g ≤ 0 × points (empty: none or not evaluated)
};

struct OcpTrajectory {
  std::vector<PhaseTrajectory> phases;
  Eigen::VectorXd event_times;               // s
  std::vector<Eigen::VectorXd> multipliers;  // ν̃ per event (scaled, as the MPBVP's P)
  std::vector<Eigen::VectorXd> nu;           // ν per event, physical (∂J/∂ψ); may be empty
  Eigen::VectorXd parameters;                // every static parameter's value (free ones solved)
  double max_abs_hamiltonian = 0.0;          // max |H̃| over all nodes
  double min_hamiltonian_curvature = 0.0;    // min over nodes of Huu_min
  bool ok = true;
  std::string error;
};

}  // namespace libopt
