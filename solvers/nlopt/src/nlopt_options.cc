// Options, algorithm names and reports of the NLopt adapter.
#include <cmath>
#include <sstream>

#include "libopt/solvers/nlopt_minimize.h"

namespace libopt {

std::string to_string(NloptAlgorithm algorithm) {
  switch (algorithm) {
    case NloptAlgorithm::kSlsqp: return "slsqp";
    case NloptAlgorithm::kAugLagLbfgs: return "auglag_lbfgs";
    case NloptAlgorithm::kAugLagMma: return "auglag_mma";
    case NloptAlgorithm::kMma: return "mma";
  }
  return "unknown";
}

bool parse_nlopt_algorithm(const std::string& name, NloptAlgorithm* algorithm) {
  for (NloptAlgorithm a : {NloptAlgorithm::kSlsqp, NloptAlgorithm::kAugLagLbfgs, NloptAlgorithm::kAugLagMma,
                           NloptAlgorithm::kMma}) {
    if (to_string(a) == name) {
      if (algorithm) *algorithm = a;
      return true;
    }
  }
  return false;
}

bool NloptOptions::validate(std::string* why) const {
  auto fail = [why](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  auto non_negative = [](double v) { return std::isfinite(v) && v >= 0; };
  if (!non_negative(ftol_rel)) return fail("ftol_rel must be finite and >= 0");
  if (!non_negative(ftol_abs)) return fail("ftol_abs must be finite and >= 0");
  if (!non_negative(xtol_rel)) return fail("xtol_rel must be finite and >= 0");
  if (!non_negative(xtol_abs)) return fail("xtol_abs must be finite and >= 0");
  if (ftol_rel == 0 && ftol_abs == 0 && xtol_rel == 0 && xtol_abs == 0) {
    return fail("set at least one of ftol_rel, ftol_abs, xtol_rel, xtol_abs above 0");
  }
  if (max_evaluations < 1) return fail("max_evaluations must be at least 1");
  if (!non_negative(max_time_s)) return fail("max_time_s must be finite and >= 0 (0: no limit)");
  if (!(std::isfinite(feasibility_tolerance) && feasibility_tolerance > 0)) {
    return fail("feasibility_tolerance must be finite and > 0");
  }
  return true;
}

std::string NloptSummary::brief_report() const {
  std::ostringstream s;
  s << "nlopt " << algorithm << ": " << to_string(status) << " (" << nlopt_result << "), f = "
    << objective << ", max violation " << max_constraint_violation << ", " << evaluations
    << " evaluations";
  return s.str();
}

std::string NloptSummary::full_report() const {
  std::ostringstream s;
  s << "NLopt summary\n"
    << "  algorithm:            " << algorithm << "\n"
    << "  status:               " << to_string(status) << "\n"
    << "  NLopt result:         " << nlopt_result << "\n"
    << "  message:              " << (message.empty() ? "-" : message) << "\n"
    << "  objective:            " << objective << "\n"
    << "  max violation:        " << max_constraint_violation
    << (worst_constraint.empty() ? "" : " (" + worst_constraint + ")") << "\n"
    << "  evaluations:          " << evaluations << "\n"
    << "  solve time:           " << solve_time_s << " s\n";
  return s.str();
}

}  // namespace libopt
