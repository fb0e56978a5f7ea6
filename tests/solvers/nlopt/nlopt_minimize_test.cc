// The NLopt adapter on small problems with known answers, and its statuses.
#include "libopt/solvers/nlopt_minimize.h"

#include <cmath>
#include <stdexcept>

#include <catch2/catch.hpp>

using libopt::NloptAlgorithm;
using libopt::NloptOptions;
using libopt::NloptProblem;
using libopt::Status;

namespace {

// min (x−1)² + (y−2)²  s.t.  x + y = 1   →  (0, 1)
NloptProblem projected_point() {
  NloptProblem p;
  p.objective = [](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
    if (g) *g = Eigen::Vector2d(2 * (x[0] - 1), 2 * (x[1] - 2));
    return (x[0] - 1) * (x[0] - 1) + (x[1] - 2) * (x[1] - 2);
  };
  p.equalities.push_back({"sum", [](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
                            if (g) *g = Eigen::Vector2d(1, 1);
                            return x[0] + x[1] - 1;
                          }});
  return p;
}

// min −x − y  s.t.  x² + y² ≤ 2   →  (1, 1)
NloptProblem disc() {
  NloptProblem p;
  p.objective = [](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
    if (g) *g = Eigen::Vector2d(-1, -1);
    return -x[0] - x[1];
  };
  p.inequalities.push_back({"disc", [](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
                              if (g) *g = 2 * x;
                              return x.squaredNorm() - 2;
                            }});
  return p;
}

}  // namespace

TEST_CASE("SLSQP solves an equality-constrained quadratic") {
  const auto r = libopt::nlopt_minimize(projected_point(), Eigen::Vector2d(3, 3));
  INFO(r.summary.full_report());
  CHECK(r.summary.status == Status::kConverged);
  CHECK(r.summary.usable());
  CHECK(r.x[0] == Approx(0).margin(1e-10));
  CHECK(r.x[1] == Approx(1).margin(1e-10));
  CHECK(r.summary.objective == Approx(2).epsilon(1e-12));
  CHECK(r.summary.max_constraint_violation <= 1e-10);
  CHECK(r.summary.algorithm == "slsqp");
  CHECK(r.summary.evaluations > 0);
}

TEST_CASE("the augmented Lagrangian (L-BFGS and MMA inside) solves the same problem") {
  for (NloptAlgorithm a : {NloptAlgorithm::kAugLagLbfgs, NloptAlgorithm::kAugLagMma}) {
  NloptOptions o;
  o.algorithm = a;
  o.ftol_rel = 1e-10;
  o.xtol_rel = 1e-8;
  o.feasibility_tolerance = 1e-6;
  auto p = projected_point();
  p.equalities[0].tolerance = 1e-10;
  const auto r = libopt::nlopt_minimize(p, Eigen::Vector2d(3, 3), o);
  INFO(r.summary.full_report());
  CHECK(r.summary.status == Status::kConverged);
  CHECK(r.x[0] == Approx(0).margin(1e-5));
  CHECK(r.x[1] == Approx(1).margin(1e-5));
  }
}

TEST_CASE("bounds are honoured and an active bound is reached") {
  NloptProblem p;
  p.objective = [](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
    if (g) *g = 2 * x;
    return x.squaredNorm();
  };
  p.lower = Eigen::Vector2d(1, -5);
  p.upper = Eigen::Vector2d(4, 5);
  const auto r = libopt::nlopt_minimize(p, Eigen::Vector2d(3, 2));
  CHECK(r.summary.status == Status::kConverged);
  CHECK(r.x[0] == Approx(1).margin(1e-12));
  CHECK(r.x[1] == Approx(0).margin(1e-8));
}

TEST_CASE("inequality constraints with SLSQP and MMA") {
  for (NloptAlgorithm a : {NloptAlgorithm::kSlsqp, NloptAlgorithm::kMma}) {
    NloptOptions o;
    o.algorithm = a;
    o.xtol_rel = 1e-9;
    o.feasibility_tolerance = 1e-6;  // MMA stops at 6e-8 outside the disc
    auto p = disc();
    // SLSQP approaches the disc from outside; NLopt returns the best point
    // within this tolerance, so it must admit the last iterates.
    p.inequalities[0].tolerance = 1e-8;
    p.lower = Eigen::Vector2d(-3, -3);
    p.upper = Eigen::Vector2d(3, 3);
    const auto r = libopt::nlopt_minimize(p, Eigen::Vector2d(0.1, 0.2), o);
    INFO(libopt::to_string(a) << ": " << r.summary.full_report());
    CHECK(r.summary.status == Status::kConverged);
    CHECK(r.x[0] == Approx(1).margin(1e-6));
    CHECK(r.x[1] == Approx(1).margin(1e-6));
  }
}

TEST_CASE("algorithm names round-trip") {
  for (NloptAlgorithm a : {NloptAlgorithm::kSlsqp, NloptAlgorithm::kAugLagLbfgs, NloptAlgorithm::kAugLagMma,
                          NloptAlgorithm::kMma}) {
    NloptAlgorithm b = NloptAlgorithm::kMma;
    REQUIRE(libopt::parse_nlopt_algorithm(libopt::to_string(a), &b));
    CHECK(b == a);
  }
  CHECK_FALSE(libopt::parse_nlopt_algorithm("cobyla", nullptr));
}

TEST_CASE("invalid options and problems give kInvalidInput with the reason") {
  NloptOptions o;
  o.max_evaluations = 0;
  std::string why;
  CHECK_FALSE(o.validate(&why));
  CHECK(why == "max_evaluations must be at least 1");
  auto r = libopt::nlopt_minimize(projected_point(), Eigen::Vector2d(0, 0), o);
  CHECK(r.summary.status == Status::kInvalidInput);
  CHECK(r.summary.message == "invalid NLopt options: max_evaluations must be at least 1");

  NloptOptions none;
  none.ftol_rel = none.xtol_rel = 0;
  CHECK_FALSE(none.validate(&why));
  CHECK(why == "set at least one of ftol_rel, ftol_abs, xtol_rel, xtol_abs above 0");

  NloptOptions mma;
  mma.algorithm = NloptAlgorithm::kMma;
  r = libopt::nlopt_minimize(projected_point(), Eigen::Vector2d(0, 0), mma);
  CHECK(r.summary.status == Status::kInvalidInput);
  CHECK(r.summary.message ==
        "invalid problem: algorithm mma takes no equality constraints: use slsqp, auglag_lbfgs or auglag_mma");

  auto p = projected_point();
  p.lower = Eigen::Vector3d(0, 0, 0);
  r = libopt::nlopt_minimize(p, Eigen::Vector2d(0, 0));
  CHECK(r.summary.message == "invalid problem: lower bounds have 3 entries for 2 variables");

  p = projected_point();
  p.upper = Eigen::Vector2d(1, 1);
  r = libopt::nlopt_minimize(p, Eigen::Vector2d(2, 0));
  CHECK(r.summary.message == "invalid problem: x0[0] lies outside its bounds");

  r = libopt::nlopt_minimize(projected_point(), Eigen::VectorXd());
  CHECK(r.summary.message == "invalid problem: x0 is empty: give at least one variable");
}

TEST_CASE("a NaN from a user function stops the run with kNanDetected") {
  auto p = projected_point();
  p.objective = [](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
    if (g) g->setConstant(1.0);
    return x[0] < 2.5 ? std::nan("") : x[0];
  };
  const auto r = libopt::nlopt_minimize(p, Eigen::Vector2d(3, 3));
  CHECK(r.summary.status == Status::kNanDetected);
  CHECK(r.summary.message == "function 'objective' returned NaN or Inf");
}

TEST_CASE("an exception from a user function is rethrown") {
  auto p = projected_point();
  p.equalities[0].function = [](const Eigen::VectorXd&, Eigen::VectorXd*) -> double {
    throw std::runtime_error("constraint exploded");
  };
  CHECK_THROWS_WITH(libopt::nlopt_minimize(p, Eigen::Vector2d(3, 3)), "constraint exploded");
}

TEST_CASE("the evaluation limit gives kMaxIterations") {
  NloptOptions o;
  o.max_evaluations = 2;
  const auto r = libopt::nlopt_minimize(projected_point(), Eigen::Vector2d(30, -7), o);
  CHECK(r.summary.status == Status::kMaxIterations);
  CHECK(r.summary.message == "evaluation limit 2 reached");
  CHECK_FALSE(r.summary.usable());
}

TEST_CASE("contradictory constraints are not reported as converged") {
  auto p = projected_point();
  p.equalities.push_back({"sum_two", [](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
                            if (g) *g = Eigen::Vector2d(1, 1);
                            return x[0] + x[1] - 2;
                          }});
  const auto r = libopt::nlopt_minimize(p, Eigen::Vector2d(3, 3));
  INFO(r.summary.full_report());
  CHECK_FALSE(r.summary.usable());
}

TEST_CASE("the log callback receives one line per objective evaluation") {
  NloptOptions o;
  int lines = 0;
  o.log = [&lines](libopt::LogLevel level, const std::string& line) {
    CHECK(level == libopt::LogLevel::kDebug);
    CHECK(line.rfind("nlopt evaluation ", 0) == 0);
    ++lines;
  };
  const auto r = libopt::nlopt_minimize(projected_point(), Eigen::Vector2d(3, 3), o);
  CHECK(lines == r.summary.evaluations);
  CHECK(lines > 0);
}
