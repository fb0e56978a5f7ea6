#pragma once
// The multi-point boundary-value problem (MPBVP) every indirect back-end
// solves: per phase k an ODE y' = F_k(τ, y, P) on the normalised time
// τ ∈ [0, 1], coupled by the boundary residual g(y_0(0), y_0(1), ...,
// y_{N-1}(0), y_{N-1}(1), P) = 0 with unknown parameters P (free times,
// multipliers). The number of residuals equals Σ dim_k + dim P.
//
// The interface is const and keeps no evaluation state, so back-ends may
// evaluate it from several threads at once.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace libopt {

// Jacobian of the boundary residual: one dense block per phase end.
struct BoundaryJacobian {
  std::vector<Eigen::MatrixXd> d_start;  // ∂g/∂y_k(0), rows × dim_k
  std::vector<Eigen::MatrixXd> d_end;    // ∂g/∂y_k(1)
  Eigen::MatrixXd d_parameters;          // ∂g/∂P
};

class Mpbvp {
 public:
  virtual ~Mpbvp() = default;
  virtual int num_phases() const = 0;
  virtual int dimension(int phase) const = 0;
  virtual int num_parameters() const = 0;
  int num_boundary_conditions() const;

  // F_k(τ, y, P) and, when the pointers are set, ∂F/∂y and ∂F/∂P. Returns
  // false with a message (NaN, a failed control solve, ...) on failure.
  virtual bool rhs(int phase, double tau, const Eigen::Ref<const Eigen::VectorXd>& y,
                   const Eigen::VectorXd& parameters, Eigen::VectorXd& F,
                   Eigen::MatrixXd* dF_dy, Eigen::MatrixXd* dF_dp,
                   std::string* error) const = 0;

  // Boundary residual g and, when `jacobian` is set, its Jacobian.
  virtual bool boundary(const std::vector<Eigen::VectorXd>& y_start,
                        const std::vector<Eigen::VectorXd>& y_end,
                        const Eigen::VectorXd& parameters, Eigen::VectorXd& g,
                        BoundaryJacobian* jacobian, std::string* error) const = 0;

  // Human-readable name of residual `row` and of parameter `index`, for
  // diagnostics ("event 1 (staging): λ⁻ - ∂Φ/∂x⁻ [m]").
  virtual std::string residual_name(int row) const { return "g[" + std::to_string(row) + "]"; }
  virtual std::string parameter_name(int index) const {
    return "P[" + std::to_string(index) + "]";
  }
  // Name of component i of phase k's y, for diagnostics.
  virtual std::string component_name(int phase, int i) const {
    return "y" + std::to_string(phase) + "[" + std::to_string(i) + "]";
  }
};

// A solution or guess: y on a mesh of τ per phase, and the parameters.
struct MpbvpPhaseMesh {
  Eigen::VectorXd tau;  // increasing, tau(0) = 0, tau(last) = 1
  Eigen::MatrixXd y;    // dimension × tau.size()
};

struct MpbvpSolution {
  std::vector<MpbvpPhaseMesh> phases;
  Eigen::VectorXd parameters;
  // y of phase k at τ by piecewise-linear interpolation of the mesh.
  Eigen::VectorXd interpolate(int phase, double tau) const;
  // Checks that the shapes fit `problem`; returns "" or what is wrong.
  std::string check_shape(const Mpbvp& problem) const;
};

}  // namespace libopt
