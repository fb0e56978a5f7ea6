#include "case_output.h"

#include <cmath>
#include <algorithm>
#include <limits>
#include <map>

namespace lqr_design {
namespace {

using libopt::lqr::WeightFamily;
constexpr double kDeg = 180.0 / M_PI;
constexpr int kMaxCsvRows = 1001;  // per rendezvous variant: enough to plot, small to ship

std::vector<double> to_list(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

nlohmann::json to_rows(const Eigen::MatrixXd& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) rows.push_back(to_list(M.row(i).transpose()));
  return rows;
}

}  // namespace

nlohmann::json rendezvous_summary(const RendezvousResults& results) {
  nlohmann::json variants = nlohmann::json::array();
  for (const VariantResult& r : results.variants) {
    nlohmann::json v = {{"subsystem", to_string(r.variant.subsystem())},
                        {"approach", to_string(r.variant.approach)},
                        {"weight", to_string(r.variant.family)},
                        {"n", r.variant.n}};
    v["K"] = to_rows(r.care.K);
    v["u0"] = to_list(r.u0);
    v["state_amplitude"] = to_list(r.amplitudes.state);
    v["control_amplitude"] = to_list(r.amplitudes.control);
    variants.push_back(v);
  }
  nlohmann::json out = {{"status", libopt::to_string(results.status)}, {"variants", variants}};
  if (!results.message.empty()) out["message"] = results.message;
  return out;
}

nlohmann::json vlm_summary(const VlmSettings& settings, const VlmResults& r) {
  nlohmann::json out = {{"status", libopt::to_string(r.status)},
                        {"design_time_s", settings.design_time_s}};
  if (!r.message.empty()) out["message"] = r.message;
  if (!r.care.usable()) return out;
  out["KP"] = r.design_gains.KP;
  out["KI"] = r.design_gains.KI;
  out["KD"] = r.design_gains.KD;
  out["wn"] = r.shape.wn;
  out["zeta"] = r.shape.zeta;
  out["alpha"] = r.shape.alpha;
  // Figures of a failed integration are not results: left out, not zeros.
  if (!libopt::succeeded(r.step_response.status)) return out;
  out["overshoot_pct"] = r.overshoot_pct;
  out["no_authority_times_s"] = r.no_authority_times_s;
  if (!libopt::succeeded(r.flight.status)) return out;
  out["max_deflection_deg"] = r.max_deflection_deg;
  out["max_commanded_deflection_deg"] = r.max_commanded_deflection_deg;
  out["max_tracking_error_deg"] = r.max_tracking_error_deg;
  out["tailoff_max_deflection_deg"] = r.tailoff_max_deflection_deg;
  return out;
}

void add_rendezvous_outputs(const RendezvousResults& results, driver::OutputFiles& files,
                            std::vector<driver::PlotFigure>& figures) {
  std::map<std::string, driver::PlotFigure> by_approach;
  int n_max = 0;
  for (const VariantResult& r : results.variants) n_max = std::max(n_max, r.variant.n);
  for (const VariantResult& r : results.variants) {
    if (r.response.states.empty()) continue;
    const auto m = libopt::lqr::model(r.variant.subsystem(), libopt::lqr::OrbitParameters());
    std::vector<std::string> columns = {"t_s"};
    columns.insert(columns.end(), m.state_names.begin(), m.state_names.end());
    columns.insert(columns.end(), m.input_names.begin(), m.input_names.end());
    driver::CsvTable table(columns);
    const std::size_t samples = r.response.states.size();
    const std::size_t stride = std::max<std::size_t>(1, (samples - 1) / (kMaxCsvRows - 1));
    for (std::size_t i = 0; i < samples; i += stride) {
      const Eigen::VectorXd& x = r.response.states[i];
      const Eigen::VectorXd u = -r.care.K * x;
      std::vector<double> row = {r.response.times[i]};
      for (Eigen::Index k = 0; k < x.size(); ++k) row.push_back(x(k));
      for (Eigen::Index k = 0; k < u.size(); ++k) row.push_back(u(k));
      table.add_row(row);
    }
    const std::string csv = "rendezvous_" + r.label() + ".csv";
    files.add_csv(csv, table);
    // One figure per approach: the original design and the extreme variants.
    const bool plotted = r.variant.family == WeightFamily::kOriginal || r.variant.n == n_max;
    if (!plotted) continue;
    auto& figure = by_approach[to_string(r.variant.approach)];
    figure.png = "rendezvous_" + to_string(r.variant.approach) + ".png";
    figure.title = to_string(r.variant.approach) + " approach: closed-loop LQR responses";
    figure.columns = 2;
    figure.panels.push_back({csv, "t_s", m.state_names, r.label() + " states", "t [s]", "m, m/s"});
    figure.panels.push_back({csv, "t_s", m.input_names, r.label() + " thrust", "t [s]", "N"});
  }
  for (auto& [name, figure] : by_approach) figures.push_back(figure);
}

void add_vlm_outputs(const VlmResults& r, driver::OutputFiles& files,
                     std::vector<driver::PlotFigure>& figures) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!r.step_response.states.empty()) {
    driver::CsvTable step({"t_s", "theta_deg", "theta_ref_deg", "delta_deg"});
    for (std::size_t i = 0; i < r.step_response.times.size(); i += 10) {
      const Eigen::VectorXd& x = r.step_response.states[i];
      const double delta = r.design_gains.KP * (1 - x(1)) + r.design_gains.KI * x(2) -
                           r.design_gains.KD * x(0);
      // A unit step of 1 rad read as 1 deg: the model is linear.
      step.add_row({r.step_response.times[i], x(1), 1.0, delta});
    }
    files.add_csv("vlm_step_response.csv", step);
    figures.push_back({"vlm_step_response.png", "Reduced pitch model at max q: 1 deg step", 1,
                       {{"vlm_step_response.csv", "t_s", {"theta_deg", "theta_ref_deg"}, "pitch",
                         "t [s]", "deg"},
                        {"vlm_step_response.csv", "t_s", {"delta_deg"}, "nozzle deflection",
                         "t [s]", "deg"}}});
  }
  if (!r.schedule.empty()) {
    driver::CsvTable schedule({"t_s", "has_authority", "KP", "KI", "KD"});
    for (const auto& p : r.schedule) {
      // Rows without authority have no gains: written as nan, not as a number.
      schedule.add_row({p.t_s, p.has_authority ? 1.0 : 0.0, p.has_authority ? p.gains.KP : nan,
                        p.has_authority ? p.gains.KI : nan, p.has_authority ? p.gains.KD : nan});
    }
    files.add_csv("vlm_gain_schedule.csv", schedule);
    figures.push_back({"vlm_gain_schedule.png", "Gain schedule (constant omega_n, zeta, alpha)", 1,
                       {{"vlm_gain_schedule.csv", "t_s", {"KP", "KI", "KD"}, "", "t [s]",
                         "gain", true}}});
  }
  if (!r.flight.states.empty()) {
    driver::CsvTable flight({"t_s", "theta_ref_deg", "theta_deg", "tracking_error_deg", "q_degps",
                             "w_mps", "alpha_deg", "gust_mps", "delta_cmd_deg", "delta_cmd_limited_deg",
                             "delta_deg", "KP", "KI", "KD"});
    for (std::size_t i = 0; i < r.flight.times.size(); ++i) {
      const Eigen::VectorXd& x = r.flight.states[i];
      const auto& s = r.signals[i];
      flight.add_row({r.flight.times[i], s.theta_ref * kDeg, x(libopt::lqr::kTheta) * kDeg,
                      (s.theta_ref - x(libopt::lqr::kTheta)) * kDeg, x(libopt::lqr::kQ) * kDeg,
                      x(libopt::lqr::kW), s.alpha * kDeg, s.gust, s.commanded * kDeg,
                      std::clamp(s.commanded * kDeg, -r.deflection_limit_deg, r.deflection_limit_deg),
                      x(libopt::lqr::kDeflection) * kDeg, s.gains.KP, s.gains.KI, s.gains.KD});
    }
    files.add_csv("vlm_flight.csv", flight);
    figures.push_back({"vlm_flight.png", "Scheduled pitch control on the time-varying model", 2,
                       {{"vlm_flight.csv", "t_s", {"theta_ref_deg", "theta_deg"}, "pitch deviation",
                         "t [s]", "deg"},
                        {"vlm_flight.csv", "t_s", {"tracking_error_deg"}, "tracking error", "t [s]",
                         "deg"},
                        {"vlm_flight.csv", "t_s", {"delta_cmd_limited_deg", "delta_deg"},
                         "nozzle deflection: limited command and actuator", "t [s]", "deg"},
                        {"vlm_flight.csv", "t_s", {"gust_mps", "alpha_deg"}, "gust and angle of attack",
                         "t [s]", "m/s, deg"}}});
  }
}

}  // namespace lqr_design
