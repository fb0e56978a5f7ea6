#pragma once
// The computations of the stage_mass driver, reusable by tests: the
// trade-off table of a vehicle, and an optimal staging design solved by the
// sweep, NLopt and the Lagrange closed form, cross-checked.

#include <string>
#include <vector>

#include "libopt/problems/stage_mass/designs.h"
#include "libopt/problems/stage_mass/lagrange.h"
#include "libopt/problems/stage_mass/optimality.h"
#include "libopt/problems/stage_mass/sweep.h"
#include "libopt/problems/stage_mass/tradeoff.h"
#include "nlopt_staging.h"

namespace stage_mass_driver {

// ---- Trade-off (Table 1) ----

struct TradeoffCase {
  std::vector<double> exhaust_velocity_mps;
  std::vector<double> initial_mass_kg;
  std::vector<double> final_mass_kg;
  double payload_kg = 0;
};
// Tewari Example 8.4 as printed in the lecture's Table 1.
TradeoffCase table1_case();
// Table 1's printed derivatives, for comparison.
const std::vector<double>& table1_printed_dmL_dms();
const std::vector<double>& table1_printed_dmL_dmp();

struct TradeoffReport {
  libopt::stage_mass::StageMasses vehicle;
  libopt::stage_mass::TradeoffDerivatives closed_form;
  libopt::stage_mass::TradeoffDerivatives autodiff;
  double max_autodiff_difference = 0;  // max |closed form − AD| over all derivatives
  double delta_v_mps = 0;
};
// Throws std::invalid_argument for an inconsistent vehicle.
TradeoffReport run_tradeoff(const TradeoffCase& c);

// ---- Optimal staging designs ----

using DesignCase = libopt::stage_mass::StagingDesign;
// Tewari 8.5 (β2 = 1.5 and 1.75) and 8.6: 5000 kg, 9.5 km/s.
std::vector<DesignCase> default_designs();

// "sweep", "nlopt", "lagrange": every method the driver can cross-check.
const std::vector<std::string>& all_methods();

struct CaseOptions {
  // The methods to run and cross-check (at least one; the sweep handles at
  // most sweep.max_stages stages). Lagrange's closed form is reported when
  // it runs, else NLopt's, else the sweep's.
  std::vector<std::string> methods = all_methods();
  libopt::stage_mass::SweepOptions sweep;
  libopt::NloptOptions nlopt = default_staging_nlopt_options();
  double agreement_tolerance = 1e-8;  // max |λ difference| between methods
};

struct DesignReport {
  DesignCase design;
  // kConverged: the three methods agree and the KKT check passes;
  // kUnreachable: Δv beyond the stages' maximum; kInvalidInput; otherwise
  // the failing method's status or kUnverified.
  libopt::Status status = libopt::Status::kSolverFailure;
  std::string message;
  double max_delta_v_mps = 0;
  std::vector<std::string> methods;    // the methods that ran
  libopt::stage_mass::SweepResult sweep;
  NloptStagingResult nlopt;
  libopt::stage_mass::LagrangeResult lagrange;
  libopt::stage_mass::StagingSolution solution;  // the reported one (Lagrange)
  libopt::stage_mass::StageMassBreakdown masses;
  libopt::stage_mass::OptimalityReport optimality;
  double max_lambda_difference = 0;    // over every pair of methods and stages
  double max_lambda_T_difference = 0;
  bool active_bounds_agree = false;
};

DesignReport run_design(const DesignCase& design, const CaseOptions& options = CaseOptions());

}  // namespace stage_mass_driver
