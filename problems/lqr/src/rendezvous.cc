#include "libopt/problems/lqr/rendezvous.h"

#include <cmath>
#include <stdexcept>

namespace libopt::lqr {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

void require_weights(const Eigen::VectorXd& w, Eigen::Index size, const std::string& name,
                     bool strictly_positive) {
  require(w.size() == size, name + " must have " + std::to_string(size) + " entries, has " +
                                std::to_string(w.size()));
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    const bool ok = std::isfinite(w(i)) && (strictly_positive ? w(i) > 0 : w(i) >= 0);
    require(ok, name + "[" + std::to_string(i) + "] must be " +
                    (strictly_positive ? "> 0" : ">= 0") + " and finite");
  }
}

}  // namespace

double OrbitParameters::mean_motion_radps() const {
  const double r = earth_radius_m + altitude_m;
  return std::sqrt(mu_m3ps2 / (r * r * r));
}

void OrbitParameters::validate() const {
  auto positive = [](double v, const char* name) {
    require(std::isfinite(v) && v > 0, std::string(name) + " must be positive and finite");
  };
  positive(mu_m3ps2, "mu_m3ps2");
  positive(earth_radius_m, "earth_radius_m");
  positive(chaser_mass_kg, "chaser_mass_kg");
  require(std::isfinite(altitude_m) && altitude_m >= 0, "altitude_m must be >= 0 and finite");
}

std::string to_string(Subsystem s) { return s == Subsystem::kHbar ? "hbar" : "rvbar"; }

std::string to_string(Approach a) {
  switch (a) {
    case Approach::kHbar: return "hbar";
    case Approach::kVbar: return "vbar";
    case Approach::kRbar: return "rbar";
  }
  return "unknown";
}

std::string to_string(WeightFamily w) {
  switch (w) {
    case WeightFamily::kOriginal: return "original";
    case WeightFamily::kR: return "R";
    case WeightFamily::kQ: return "Q";
  }
  return "unknown";
}

LinearModel hbar_model(const OrbitParameters& orbit) {
  orbit.validate();
  const double w = orbit.mean_motion_radps();
  LinearModel m;
  m.A.resize(2, 2);
  m.A << 0, 1, -w * w, 0;
  m.B.resize(2, 1);
  m.B << 0, 1 / orbit.chaser_mass_kg;
  m.state_names = {"y_m", "vy_mps"};
  m.input_names = {"uy_n"};
  return m;
}

LinearModel rvbar_model(const OrbitParameters& orbit) {
  orbit.validate();
  const double w = orbit.mean_motion_radps();
  LinearModel m;
  m.A.resize(4, 4);
  m.A << 0, 0, 1, 0,
         0, 0, 0, 1,
         0, 0, 0, 2 * w,
         0, 3 * w * w, -2 * w, 0;
  m.B = Eigen::MatrixXd::Zero(4, 2);
  m.B(2, 0) = m.B(3, 1) = 1 / orbit.chaser_mass_kg;
  m.state_names = {"x_m", "z_m", "vx_mps", "vz_mps"};
  m.input_names = {"ux_n", "uz_n"};
  return m;
}

LinearModel model(Subsystem subsystem, const OrbitParameters& orbit) {
  return subsystem == Subsystem::kHbar ? hbar_model(orbit) : rvbar_model(orbit);
}

void WeightDesign::validate() const {
  require_weights(hbar_q, 2, "hbar_q", false);
  require_weights(hbar_r, 1, "hbar_r", true);
  require_weights(rvbar_q, 4, "rvbar_q", false);
  require_weights(rvbar_r, 2, "rvbar_r", true);
  require(std::isfinite(r_factor) && r_factor > 0, "r_factor must be > 0");
  require(std::isfinite(q_factor) && q_factor > 0, "q_factor must be > 0");
}

Weights variant_weights(Subsystem subsystem, WeightFamily family, int n, const WeightDesign& design) {
  design.validate();
  require(family == WeightFamily::kOriginal || n >= 1,
          "variant n must be >= 1 for the R(n) and Q(n) families, is " + std::to_string(n));
  const bool hbar = subsystem == Subsystem::kHbar;
  Eigen::VectorXd q = hbar ? design.hbar_q : design.rvbar_q;
  Eigen::VectorXd r = hbar ? design.hbar_r : design.rvbar_r;
  // Positions are the first half of the state in both models.
  const Eigen::Index positions = q.size() / 2;
  if (family == WeightFamily::kR) r *= design.r_factor * n;
  if (family == WeightFamily::kQ) q.head(positions) *= design.q_factor * n;
  return {q.asDiagonal(), r.asDiagonal()};
}

const Eigen::VectorXd& InitialStates::of(Approach approach) const {
  switch (approach) {
    case Approach::kHbar: return hbar;
    case Approach::kVbar: return vbar;
    case Approach::kRbar: return rbar;
  }
  return hbar;
}

void InitialStates::validate() const {
  require(hbar.size() == 2 && hbar.allFinite(), "initial state hbar must be 2 finite numbers [y, vy]");
  require(vbar.size() == 4 && vbar.allFinite(),
          "initial state vbar must be 4 finite numbers [x, z, vx, vz]");
  require(rbar.size() == 4 && rbar.allFinite(),
          "initial state rbar must be 4 finite numbers [x, z, vx, vz]");
}

Subsystem subsystem_of(Approach approach) {
  return approach == Approach::kHbar ? Subsystem::kHbar : Subsystem::kRvbar;
}

std::vector<Variant> table_variants(int n_max) {
  require(n_max >= 0, "n_max must be >= 0");
  std::vector<Variant> variants;
  for (Approach a : {Approach::kHbar, Approach::kVbar, Approach::kRbar}) {
    variants.push_back({a, WeightFamily::kOriginal, 0});
    for (WeightFamily f : {WeightFamily::kR, WeightFamily::kQ})
      for (int n = 1; n <= n_max; ++n) variants.push_back({a, f, n});
  }
  return variants;
}

}  // namespace libopt::lqr
