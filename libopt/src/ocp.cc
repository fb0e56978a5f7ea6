#include "libopt/ocp.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace libopt {

int OcpProblem::add_phase(std::shared_ptr<const PhaseModel> model, PhaseOptions options) {
  if (!model) throw std::invalid_argument("OcpProblem::add_phase: null phase model");
  phases_.push_back({std::move(model), std::move(options)});
  events_.resize(phases_.size() + 1);
  return num_phases() - 1;
}

void OcpProblem::set_event(int index, std::shared_ptr<const EventModel> model, EventTime time,
                           EventOptions options) {
  if (index < 0 || index >= num_events()) {
    throw std::invalid_argument("OcpProblem::set_event: event index " + std::to_string(index) +
                                " outside 0.." + std::to_string(num_events() - 1) +
                                " (add the phases first)");
  }
  if (!model) throw std::invalid_argument("OcpProblem::set_event: null event model");
  events_[index] = {std::move(model), time, std::move(options)};
}

std::string to_string(ParameterKind kind) {
  switch (kind) {
    case ParameterKind::kFixed: return "fixed";
    case ParameterKind::kHomotopy: return "homotopy";
    case ParameterKind::kFree: return "free";
  }
  return "unknown";
}

void OcpProblem::set_event_time(int index, EventTime time) {
  if (index < 0 || index >= num_events())
    throw std::invalid_argument("OcpProblem::set_event_time: event index " + std::to_string(index) +
                                " outside 0.." + std::to_string(num_events() - 1));
  events_[index].time = time;
}

int OcpProblem::add_parameter(ParameterSpec spec) {
  parameter_specs_.push_back(std::move(spec));
  parameters_.conservativeResize(static_cast<Eigen::Index>(parameter_specs_.size()));
  parameters_(parameters_.size() - 1) = parameter_specs_.back().value;
  return static_cast<int>(parameter_specs_.size()) - 1;
}

void OcpProblem::set_parameters(const Eigen::VectorXd& values) {
  parameters_ = values;
  parameter_specs_.assign(static_cast<size_t>(values.size()), ParameterSpec{});
  for (Eigen::Index i = 0; i < values.size(); ++i) parameter_specs_[i].value = values(i);
}

void OcpProblem::set_parameter_value(int index, double value) {
  if (index < 0 || index >= num_parameters())
    throw std::invalid_argument("OcpProblem::set_parameter_value: parameter index " +
                                std::to_string(index) + " outside 0.." +
                                std::to_string(num_parameters() - 1));
  parameters_(index) = value;
  parameter_specs_[index].value = value;
}

void OcpProblem::fix_parameter(int index, double value) {
  set_parameter_value(index, value);
  parameter_specs_[index].kind = ParameterKind::kFixed;
}

std::string OcpProblem::parameter_name(int i) const {
  const std::string& name = parameter_specs_[i].name;
  return name.empty() ? "p" + std::to_string(i) : name;
}

int OcpProblem::homotopy_parameter() const {
  for (int i = 0; i < num_parameters(); ++i)
    if (parameter_specs_[i].kind == ParameterKind::kHomotopy) return i;
  return -1;
}

std::vector<int> OcpProblem::free_parameters() const {
  std::vector<int> out;
  for (int i = 0; i < num_parameters(); ++i)
    if (parameter_specs_[i].kind == ParameterKind::kFree) out.push_back(i);
  return out;
}

Eigen::VectorXd OcpProblem::state_scale(int k) const {
  const auto& s = phases_[k].options.state_scale;
  return s.size() ? s : Eigen::VectorXd::Ones(num_states(k));
}

Eigen::VectorXd OcpProblem::constraint_scale(int e) const {
  const auto& s = events_[e].options.constraint_scale;
  return s.size() ? s : Eigen::VectorXd::Ones(events_[e].model->num_constraints());
}

std::string OcpProblem::state_name(int k, int i) const {
  const auto& names = phases_[k].options.state_names;
  return i < static_cast<int>(names.size()) ? names[i] : "x" + std::to_string(i);
}

std::string OcpProblem::control_name(int k, int i) const {
  const auto& names = phases_[k].options.control_names;
  return i < static_cast<int>(names.size()) ? names[i] : "u" + std::to_string(i);
}

std::string OcpProblem::event_name(int e) const {
  const auto& name = events_[e].options.name;
  if (!name.empty()) return name;
  if (e == 0) return "start";
  if (e == num_phases()) return "end";
  return "interface " + std::to_string(e);
}

namespace {

bool positive_finite(const Eigen::VectorXd& v) {
  for (int i = 0; i < v.size(); ++i)
    if (!(std::isfinite(v(i)) && v(i) > 0)) return false;
  return true;
}

// PhaseOptions::unit_vector_controls: each group ≥ 2 distinct controls in
// range, groups disjoint, no finite box bound and no angle flag on a
// grouped control (the sphere is its admissible set; a bound on one
// component would cut it, which neither path handles).
std::string check_unit_vector_controls(const PhaseOptions& o, int nu, const std::string& where) {
  std::vector<int> owner(static_cast<size_t>(std::max(nu, 0)), -1);
  for (size_t g = 0; g < o.unit_vector_controls.size(); ++g) {
    const std::vector<int>& group = o.unit_vector_controls[g];
    const std::string name = where + ": unit_vector_controls[" + std::to_string(g) + "]";
    if (group.size() < 2)
      return name + " has " + std::to_string(group.size()) +
             " control(s); a unit vector needs at least two (a single control of norm 1 is a bound)";
    for (int c : group) {
      if (c < 0 || c >= nu)
        return name + ": control index " + std::to_string(c) + " is out of range (the phase has " +
               std::to_string(nu) + " controls)";
      if (owner[c] == static_cast<int>(g))
        return name + ": control " + std::to_string(c) + " is listed twice";
      if (owner[c] >= 0)
        return name + ": control " + std::to_string(c) + " is already in unit_vector_controls[" +
               std::to_string(owner[c]) + "] (groups must be disjoint)";
      owner[c] = static_cast<int>(g);
      const bool lo = o.control_lower.size() && std::isfinite(o.control_lower(c));
      const bool hi = o.control_upper.size() && std::isfinite(o.control_upper(c));
      if (lo || hi)
        return name + ": control " + std::to_string(c) +
               " has a finite box bound; a grouped control must be unbounded (set its bounds to "
               "-inf/+inf: |u_g| = 1 already bounds it to [-1, 1])";
      if (c < static_cast<int>(o.angle_controls.size()) && o.angle_controls[c])
        return name + ": control " + std::to_string(c) +
               " is also flagged in angle_controls; a unit-vector component is not an angle";
    }
  }
  return "";
}

}  // namespace

std::string OcpProblem::validate() const {
  std::ostringstream why;
  if (phases_.empty()) return "the problem has no phase";
  if (!(std::isfinite(time_scale_) && time_scale_ > 0)) return "time scale must be positive";
  if (!(std::isfinite(cost_scale_) && cost_scale_ > 0)) return "cost scale must be positive";
  if (!parameters_.allFinite()) return "static parameters contain NaN or Inf";
  int homotopies = 0;
  for (int i = 0; i < num_parameters(); ++i) {
    const ParameterSpec& s = parameter_specs_[i];
    const std::string where = "parameter " + std::to_string(i) + " (" + parameter_name(i) + ")";
    if (s.kind == ParameterKind::kHomotopy) {
      ++homotopies;
      if (!std::isfinite(s.homotopy_start)) return where + ": homotopy start is not finite";
    }
    if (s.kind == ParameterKind::kFree) {
      if (std::isnan(s.lower) || std::isnan(s.upper) || s.lower > s.upper)
        return where + ": bounds are NaN or not ordered";
      if (s.value < s.lower || s.value > s.upper) return where + ": guess outside its bounds";
      if (!(std::isfinite(s.scale) && s.scale > 0)) return where + ": scale must be positive";
    }
  }
  if (homotopies > 1) return "more than one homotopy parameter (at most one may be declared)";
  for (int k = 0; k < num_phases(); ++k) {
    const auto& m = *phases_[k].model;
    const auto& o = phases_[k].options;
    const std::string where = "phase " + std::to_string(k) + (o.name.empty() ? "" : " (" + o.name + ")");
    const int n = m.num_states(), nu = m.num_controls();
    if (n <= 0) return where + ": needs at least one state";
    if (nu < 0 || m.num_path_constraints() < 0) return where + ": negative dimension";
    if (o.state_scale.size() && (o.state_scale.size() != n || !positive_finite(o.state_scale)))
      return where + ": state_scale must have " + std::to_string(n) + " positive entries";
    auto check_bounds = [&](const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, int size,
                            const char* what) -> std::string {
      if (lo.size() && lo.size() != size) return where + ": " + what + " lower bound has wrong size";
      if (hi.size() && hi.size() != size) return where + ": " + what + " upper bound has wrong size";
      for (int i = 0; i < size && lo.size() && hi.size(); ++i) {
        if (std::isnan(lo(i)) || std::isnan(hi(i)) || lo(i) > hi(i))
          return where + ": " + what + " bounds of component " + std::to_string(i) +
                 " are NaN or not ordered";
      }
      return "";
    };
    std::string b = check_bounds(o.control_lower, o.control_upper, nu, "control");
    if (!b.empty()) return b;
    b = check_bounds(o.state_lower, o.state_upper, n, "state");
    if (!b.empty()) return b;
    if (!o.angle_controls.empty() && static_cast<int>(o.angle_controls.size()) != nu)
      return where + ": angle_controls must have one flag per control";
    b = check_unit_vector_controls(o, nu, where);
    if (!b.empty()) return b;
  }
  for (int e = 0; e < num_events(); ++e) {
    const auto& ev = events_[e];
    const std::string where = "event " + std::to_string(e) + " (" + event_name(e) + ")";
    if (!ev.model) return where + ": not set (call set_event)";
    if (!std::isfinite(ev.time.value)) return where + ": time is not finite";
    if (ev.time.free && ev.time.lower > ev.time.upper) return where + ": time bounds not ordered";
    if (ev.options.constraint_scale.size() &&
        (ev.options.constraint_scale.size() != ev.model->num_constraints() ||
         !positive_finite(ev.options.constraint_scale)))
      return where + ": constraint_scale must have one positive entry per constraint";
    if (e > 0 && ev.time.value < events_[e - 1].time.value)
      return where + ": time (or its guess) precedes the previous event's";
  }
  return "";
}

}  // namespace libopt
