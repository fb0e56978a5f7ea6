// JSON round trips of Guess and SolveResult (nlohmann/json).
#include "libopt/solve_json.h"

#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace libopt {

namespace {

using nlohmann::json;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double number(const json& j) { return j.is_null() ? NAN : j.get<double>(); }

json vec(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(number(v(i)));
  return a;
}
Eigen::VectorXd vec(const json& a) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(a.size()));
  for (size_t i = 0; i < a.size(); ++i) v(static_cast<Eigen::Index>(i)) = number(a[i]);
  return v;
}

json mat(const Eigen::MatrixXd& m) {
  json a = json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) a.push_back(vec(Eigen::VectorXd(m.row(r).transpose())));
  return json{{"rows", m.rows()}, {"cols", m.cols()}, {"data", a}};
}
Eigen::MatrixXd mat(const json& j) {
  const Eigen::Index rows = j.at("rows").get<Eigen::Index>(), cols = j.at("cols").get<Eigen::Index>();
  Eigen::MatrixXd m(rows, cols);
  const json& d = j.at("data");
  if (static_cast<Eigen::Index>(d.size()) != rows) throw std::invalid_argument("matrix row count");
  for (Eigen::Index r = 0; r < rows; ++r) {
    if (static_cast<Eigen::Index>(d[r].size()) != cols) throw std::invalid_argument("matrix column count");
    for (Eigen::Index c = 0; c < cols; ++c) m(r, c) = number(d[r][c]);
  }
  return m;
}

json vecs(const std::vector<Eigen::VectorXd>& v) {
  json a = json::array();
  for (const auto& x : v) a.push_back(vec(x));
  return a;
}
std::vector<Eigen::VectorXd> vecs(const json& a) {
  std::vector<Eigen::VectorXd> v;
  for (const json& x : a) v.push_back(vec(x));
  return v;
}

ArcKind arc_kind(const std::string& s) {
  for (ArcKind k : {ArcKind::kLowerBound, ArcKind::kUpperBound, ArcKind::kInterior, ArcKind::kSingular})
    if (to_string(k) == s) return k;
  throw std::invalid_argument("unknown arc kind '" + s + "'");
}

Status status_of(const std::string& s) {
  for (int i = 0; i <= static_cast<int>(Status::kSolverFailure); ++i)
    if (to_string(static_cast<Status>(i)) == s) return static_cast<Status>(i);
  throw std::invalid_argument("unknown status '" + s + "'");
}

json arcs_json(const std::vector<Arc>& arcs) {
  json a = json::array();
  for (const Arc& arc : arcs)
    a.push_back({{"phase", arc.phase},
                 {"control", arc.control},
                 {"kind", to_string(arc.kind)},
                 {"t_begin_s", number(arc.t_begin)},
                 {"t_end_s", number(arc.t_end)}});
  return a;
}
std::vector<Arc> arcs_from(const json& a) {
  std::vector<Arc> out;
  for (const json& j : a)
    out.push_back({j.at("phase").get<int>(), j.at("control").get<int>(), arc_kind(j.at("kind").get<std::string>()),
                   number(j.at("t_begin_s")), number(j.at("t_end_s"))});
  return out;
}

json nlp_json(const NlpWarmStart& n) {
  return {{"node_tau", vecs(n.node_tau)}, {"x", vec(n.x)}, {"z_lower", vec(n.z_lower)},
          {"z_upper", vec(n.z_upper)},   {"lambda", vec(n.lambda)}};
}
NlpWarmStart nlp_from(const json& j) {
  return {vecs(j.at("node_tau")), vec(j.at("x")), vec(j.at("z_lower")), vec(j.at("z_upper")), vec(j.at("lambda"))};
}

json guess_json(const Guess& g) {
  json phases = json::array();
  for (const GuessPhase& p : g.phases)
    phases.push_back({{"t_s", vec(p.t)}, {"tau", vec(p.tau)}, {"x", mat(p.x)}, {"u", mat(p.u)}, {"lambda", mat(p.lambda)}});
  return {{"phases", phases},
          {"event_times_s", vec(g.event_times)},
          {"nu", vecs(g.nu)},
          {"free_parameters", vec(g.free_parameters)},
          {"arcs", arcs_json(g.arcs)},
          {"nlp", nlp_json(g.nlp)}};
}
Guess guess_from(const json& j) {
  Guess g;
  for (const json& p : j.at("phases"))
    g.phases.push_back({vec(p.at("t_s")), vec(p.at("tau")), mat(p.at("x")), mat(p.at("u")), mat(p.at("lambda"))});
  g.event_times = vec(j.at("event_times_s"));
  g.nu = vecs(j.at("nu"));
  g.free_parameters = vec(j.at("free_parameters"));
  g.arcs = arcs_from(j.at("arcs"));
  g.nlp = nlp_from(j.at("nlp"));
  return g;
}

json trajectory_json(const OcpTrajectory& t) {
  json phases = json::array();
  for (const PhaseTrajectory& p : t.phases)
    phases.push_back({{"t_s", vec(p.t)},
                      {"x", mat(p.x)},
                      {"u", mat(p.u)},
                      {"lambda", mat(p.lambda)},
                      {"H", vec(p.H)},
                      {"Huu_min", vec(p.Huu_min)},
                      {"g", mat(p.g)}});
  return {{"phases", phases},
          {"event_times_s", vec(t.event_times)},
          {"multipliers_scaled", vecs(t.multipliers)},
          {"nu", vecs(t.nu)},
          {"parameters", vec(t.parameters)},
          {"max_abs_hamiltonian", number(t.max_abs_hamiltonian)},
          {"min_hamiltonian_curvature", number(t.min_hamiltonian_curvature)},
          {"ok", t.ok},
          {"error", t.error}};
}
OcpTrajectory trajectory_from(const json& j) {
  OcpTrajectory t;
  for (const json& p : j.at("phases")) {
    PhaseTrajectory pt;
    pt.t = vec(p.at("t_s"));
    pt.x = mat(p.at("x"));
    pt.u = mat(p.at("u"));
    pt.lambda = mat(p.at("lambda"));
    pt.H = vec(p.at("H"));
    pt.Huu_min = vec(p.at("Huu_min"));
    pt.g = mat(p.at("g"));
    t.phases.push_back(std::move(pt));
  }
  t.event_times = vec(j.at("event_times_s"));
  t.multipliers = vecs(j.at("multipliers_scaled"));
  t.nu = vecs(j.at("nu"));
  t.parameters = vec(j.at("parameters"));
  t.max_abs_hamiltonian = number(j.at("max_abs_hamiltonian"));
  t.min_hamiltonian_curvature = number(j.at("min_hamiltonian_curvature"));
  t.ok = j.at("ok").get<bool>();
  t.error = j.at("error").get<std::string>();
  return t;
}

template <class F>
auto parse(const std::string& text, const char* what, F read) {
  try {
    return read(json::parse(text));
  } catch (const json::exception& e) {
    throw std::invalid_argument(std::string(what) + ": not a valid JSON document of this kind (" + e.what() + ")");
  }
}

}  // namespace

std::string to_json(const Guess& guess) { return guess_json(guess).dump(); }

Guess guess_from_json(const std::string& text) { return parse(text, "guess_from_json", guess_from); }

std::string to_json(const SolveResult& r) {
  json checks = json::array();
  for (const VerificationCheck& c : r.verification.checks)
    checks.push_back({{"name", c.name}, {"value", number(c.value)}, {"threshold", number(c.threshold)},
                      {"passed", c.passed}, {"detail", c.detail}});
  json steps = json::array();
  for (const SolveStep& s : r.steps)
    steps.push_back({{"method", s.method},
                     {"status", to_string(s.status)},
                     {"message", s.message},
                     {"iterations", s.iterations},
                     {"function_evaluations", s.function_evaluations},
                     {"jacobian_evaluations", s.jacobian_evaluations},
                     {"hessian_evaluations", s.hessian_evaluations},
                     {"wall_time_s", number(s.wall_time_s)}});
  json j = {{"status", to_string(r.status)},
            {"message", r.message},
            {"objective", number(r.objective)},
            {"verified", r.verified},
            {"verification", {{"passed", r.verification.passed}, {"checks", checks}}},
            {"method", r.method},
            {"trajectory", trajectory_json(r.trajectory)},
            {"free_parameters", vec(r.free_parameters)},
            {"arcs", arcs_json(r.arcs)},
            {"nlp", nlp_json(r.nlp)},
            {"steps", steps},
            {"wall_time_s", number(r.wall_time_s)}};
  return j.dump();
}

SolveResult result_from_json(const std::string& text) {
  return parse(text, "result_from_json", [](const json& j) {
    SolveResult r;
    r.status = status_of(j.at("status").get<std::string>());
    r.message = j.at("message").get<std::string>();
    r.objective = number(j.at("objective"));
    r.verified = j.at("verified").get<bool>();
    r.verification.passed = j.at("verification").at("passed").get<bool>();
    for (const json& c : j.at("verification").at("checks"))
      r.verification.checks.push_back({c.at("name").get<std::string>(), number(c.at("value")),
                                       number(c.at("threshold")), c.at("passed").get<bool>(),
                                       c.at("detail").get<std::string>()});
    r.method = j.at("method").get<std::string>();
    r.trajectory = trajectory_from(j.at("trajectory"));
    r.free_parameters = vec(j.at("free_parameters"));
    r.arcs = arcs_from(j.at("arcs"));
    r.nlp = nlp_from(j.at("nlp"));
    for (const json& s : j.at("steps"))
      r.steps.push_back({s.at("method").get<std::string>(), status_of(s.at("status").get<std::string>()),
                         s.at("message").get<std::string>(), s.at("iterations").get<int>(),
                         s.at("function_evaluations").get<std::int64_t>(),
                         s.at("jacobian_evaluations").get<std::int64_t>(),
                         s.at("hessian_evaluations").get<std::int64_t>(), number(s.at("wall_time_s"))});
    r.wall_time_s = number(j.at("wall_time_s"));
    return r;
  });
}

}  // namespace libopt
