#pragma once
// Case 1: LQR designs of the ATV–ISS rendezvous (H-bar; RV-bar with V-bar and
// R-bar approaches) and their closed-loop responses, integrated with CVODES.

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "libopt/problems/lqr/rendezvous.h"
#include "libopt/problems/lqr/response_metrics.h"
#include "libopt/solvers/ode_integrator.h"
#include "libopt/solvers/riccati.h"

namespace lqr_design {

// What the driver can serve: the responses of every variant are kept in
// memory (about 100 bytes a sample).
constexpr int kMaxSamples = 100001;
constexpr double kMaxTotalSamples = 4e6;  // variants x samples, about 400 MB

struct RendezvousSettings {
  libopt::lqr::OrbitParameters orbit;
  libopt::lqr::WeightDesign weights;
  libopt::lqr::InitialStates initial;
  int n_max = 5;               // variants R(1..n_max), Q(1..n_max)
  // The response is integrated until the slowest closed-loop mode has decayed
  // by this factor ("until settled"); amplitudes are taken over that horizon.
  double settle_decay = 1e6;
  int samples = 20001;         // output points over the horizon
  libopt::OdeOptions ode;      // rtol 1e-10, atol 1e-12
};

struct VariantResult {
  libopt::lqr::Variant variant;
  libopt::lqr::Weights weights;
  libopt::CareResult care;
  libopt::OdeResult response;                 // closed-loop x(t) from x0
  Eigen::VectorXd u0;                         // −K x0, N
  libopt::lqr::ResponseAmplitudes amplitudes; // eq. 4.1
  double horizon_s = 0;
  std::string label() const;  // e.g. "vbar_Q3", "hbar_original"
};

struct RendezvousResults {
  std::vector<VariantResult> variants;
  libopt::Status status = libopt::Status::kConverged;  // first failure, if any
  std::string message;
};

// Throws std::invalid_argument naming what is wrong.
void validate(const RendezvousSettings& settings);
// Runs every variant; validates first.
RendezvousResults run_rendezvous(const RendezvousSettings& settings);

}  // namespace lqr_design
