#include "rendezvous_case.h"

#include <stdexcept>

namespace lqr_design {

using namespace libopt::lqr;

std::string VariantResult::label() const {
  std::string s = to_string(variant.approach) + "_" + to_string(variant.family);
  if (variant.family != WeightFamily::kOriginal) s += std::to_string(variant.n);
  return s;
}

void validate(const RendezvousSettings& settings) {
  settings.orbit.validate();
  settings.weights.validate();
  settings.initial.validate();
  if (settings.n_max < 0) throw std::invalid_argument("rendezvous: n_max must be >= 0");
  if (settings.samples < 2 || settings.samples > kMaxSamples) {
    throw std::invalid_argument("rendezvous: samples must lie in [2, " + std::to_string(kMaxSamples) + "]");
  }
  const double variants = 3.0 * (1 + 2 * settings.n_max);
  if (variants * settings.samples > kMaxTotalSamples) {
    throw std::invalid_argument(
        "rendezvous: n_max = " + std::to_string(settings.n_max) + " gives " +
        std::to_string(static_cast<int>(variants)) + " variants of " + std::to_string(settings.samples) +
        " samples each, more than the " + std::to_string(static_cast<long>(kMaxTotalSamples)) +
        " samples kept in memory: lower rendezvous.samples or rendezvous.n_max");
  }
  if (!(settings.settle_decay > 1)) throw std::invalid_argument("rendezvous: settle_decay must be > 1");
  std::string why;
  if (!settings.ode.validate(&why)) throw std::invalid_argument("rendezvous: " + why);
}

RendezvousResults run_rendezvous(const RendezvousSettings& settings) {
  validate(settings);

  RendezvousResults results;
  auto record_failure = [&results](libopt::Status status, const std::string& message) {
    if (results.status == libopt::Status::kConverged) {
      results.status = status;
      results.message = message;
    }
  };
  for (const Variant& variant : table_variants(settings.n_max)) {
    VariantResult r;
    r.variant = variant;
    const LinearModel m = model(variant.subsystem(), settings.orbit);
    r.weights = variant_weights(variant.subsystem(), variant.family, variant.n, settings.weights);
    r.care = libopt::solve_care(m.A, m.B, r.weights.Q, r.weights.R);
    if (!r.care.usable()) {
      record_failure(r.care.status, r.label() + ": " + r.care.message);
      results.variants.push_back(std::move(r));
      continue;
    }
    const Eigen::VectorXd& x0 = settings.initial.of(variant.approach);
    r.u0 = initial_control(r.care.K, x0);
    r.horizon_s = settling_horizon(r.care.closed_loop_eigenvalues, settings.settle_decay);
    std::vector<double> times(settings.samples);
    for (int i = 0; i < settings.samples; ++i)
      times[i] = r.horizon_s * i / (settings.samples - 1);
    const Eigen::MatrixXd closed_loop = m.A - m.B * r.care.K;
    r.response = libopt::integrate(
        [&closed_loop](double, const Eigen::VectorXd& x, Eigen::VectorXd& dxdt) {
          dxdt.noalias() = closed_loop * x;
          return true;
        },
        0.0, x0, times, settings.ode);
    if (!libopt::succeeded(r.response.status)) {
      record_failure(r.response.status, r.label() + ": " + r.response.message);
    } else {
      r.amplitudes = response_amplitudes(r.response.states, r.care.K);
    }
    results.variants.push_back(std::move(r));
  }
  return results;
}

}  // namespace lqr_design
