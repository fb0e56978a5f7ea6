// Switching-function derivatives by AD (libopt/switching.h) against closed
// forms, and the refusal of singular arcs of order two (Fuller).
#include <catch2/catch.hpp>

#include "libopt/indirect.h"
#include "libopt/multi_arc.h"
#include "libopt/switching.h"
#include "multi_arc_problems.h"

using namespace libopt;
using namespace multi_arc_test;

TEST_CASE("switching derivatives: S, S', S'' by AD", "[multi_arc][singular]") {
  // Double integrator with L = x1²: H = x1² + λ1 x2 + λ2 u; S = λ2,
  // Ṡ = −λ1, S̈ = 2 x1 (independent of u: order 2).
  const auto fuller = make_switching_phase(Fuller{});
  const auto* sw = dynamic_cast<const SwitchingModel*>(fuller.get());
  REQUIRE(sw);
  SwitchingValues v;
  std::string error;
  const Eigen::Vector2d x(0.3, -0.7), l(1.5, -0.25);
  REQUIRE(sw->switching(0, -1.0, 1.0, 0.0, x, l, Eigen::VectorXd::Constant(1, 0.4), Eigen::VectorXd(), &v, &error));
  CHECK(v.S == Approx(-0.25).margin(1e-15));
  CHECK(v.S1 == Approx(-1.5).margin(1e-15));
  CHECK(v.S2 == Approx(0.6).margin(1e-15));
  // x' = u, L = x²: S = λ, Ṡ = −2x, S̈ = −2u.
  const auto reg = make_switching_phase(Regulator1D{});
  const auto* sr = dynamic_cast<const SwitchingModel*>(reg.get());
  REQUIRE(sr->switching(0, -1.0, 1.0, 0.0, Eigen::VectorXd::Constant(1, 0.5), Eigen::VectorXd::Constant(1, 0.2),
                        Eigen::VectorXd::Constant(1, 0.3), Eigen::VectorXd(), &v, &error));
  CHECK(v.S == Approx(0.2).margin(1e-15));
  CHECK(v.S1 == Approx(-1.0).margin(1e-15));
  CHECK(v.S2 == Approx(-0.6).margin(1e-15));
}

TEST_CASE("singular law: the order-1 control from S'' = 0, order 2 refused", "[multi_arc][singular]") {
  auto problem = [](std::shared_ptr<const PhaseModel> model, int n) {
    OcpProblem ocp;
    PhaseOptions o;
    o.control_lower = Eigen::VectorXd::Constant(1, -1.0);
    o.control_upper = Eigen::VectorXd::Constant(1, 1.0);
    ocp.add_phase(model, o);
    ocp.set_event(0, make_event(FixedState{Eigen::VectorXd::Constant(n, 1.0), true}), EventTime::fixed(0.0));
    ocp.set_event(1, make_event(FixedState{Eigen::VectorXd::Zero(0), false}), EventTime::fixed(3.0));
    return ocp;
  };
  {
    const OcpProblem ocp = problem(make_switching_phase(Regulator1D{}), 1);
    const MultiArcProblem ma(ocp, {ArcPlan{0, 0, {ArcKind::kLowerBound, ArcKind::kSingular}, {1.0}}});
    const IndirectOptions io = ma.indirect_options();
    Eigen::VectorXd u;
    Eigen::MatrixXd du;
    std::string error;
    REQUIRE(io.control_laws[1]->evaluate(2.0, Eigen::VectorXd::Constant(1, 0.0), Eigen::VectorXd::Constant(1, 0.0),
                                         u, &du, &error));
    CHECK(std::abs(u(0)) < 1e-15);  // −2u = 0
    CHECK(du.cwiseAbs().maxCoeff() < 1e-9);
  }
  {
    const OcpProblem ocp = problem(make_switching_phase(Fuller{}), 2);
    const MultiArcProblem ma(ocp, {ArcPlan{0, 0, {ArcKind::kLowerBound, ArcKind::kSingular}, {1.0}}});
    const IndirectOptions io = ma.indirect_options();
    Eigen::VectorXd u;
    std::string error;
    CHECK_FALSE(io.control_laws[1]->evaluate(2.0, Eigen::Vector2d(0.1, 0.2), Eigen::Vector2d(0.3, 0.4), u, nullptr,
                                             &error));
    CHECK_THAT(error, Catch::Contains("order 2 or more") && Catch::Contains("Fuller"));
  }
}
