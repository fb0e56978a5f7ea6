#include "libopt/problems/lqr/rendezvous.h"

#include <catch2/catch.hpp>

using namespace libopt::lqr;

TEST_CASE("orbit rate and HCW models follow eqs. 3.52 and 3.58") {
  const OrbitParameters orbit;
  const double w = orbit.mean_motion_radps();
  CHECK(w == Approx(1.11850e-3).epsilon(1e-5));
  const LinearModel h = hbar_model(orbit);
  CHECK(h.A == (Eigen::Matrix2d() << 0, 1, -w * w, 0).finished());
  CHECK(h.B == Eigen::Vector2d(0, 1 / 19600.0));
  CHECK(h.state_names == std::vector<std::string>{"y_m", "vy_mps"});
  const LinearModel rv = rvbar_model(orbit);
  Eigen::Matrix4d A;
  A << 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 2 * w, 0, 3 * w * w, -2 * w, 0;
  CHECK(rv.A == A);
  CHECK(rv.B(2, 0) == 1 / 19600.0);
  CHECK(rv.B(3, 1) == 1 / 19600.0);
  CHECK(rv.B.topRows(2).isZero());
  CHECK(rv.input_names == std::vector<std::string>{"ux_n", "uz_n"});
  OrbitParameters bad;
  bad.chaser_mass_kg = 0;
  CHECK_THROWS_WITH(hbar_model(bad), "chaser_mass_kg must be positive and finite");
}

TEST_CASE("R(n) scales R by 20n and Q(n) the position weights by 2n") {
  const WeightDesign design;
  const Weights original = variant_weights(Subsystem::kRvbar, WeightFamily::kOriginal, 0, design);
  CHECK(original.Q.diagonal() == Eigen::Vector4d(2000, 1000, 1, 1));
  CHECK(original.R == Eigen::Matrix2d::Identity());
  const Weights r3 = variant_weights(Subsystem::kHbar, WeightFamily::kR, 3, design);
  CHECK(r3.R(0, 0) == 60.0);
  CHECK(r3.Q.diagonal() == Eigen::Vector2d(2000, 1));
  const Weights q2 = variant_weights(Subsystem::kHbar, WeightFamily::kQ, 2, design);
  CHECK(q2.Q.diagonal() == Eigen::Vector2d(8000, 1));  // diag(4000n, 1)
  const Weights q5 = variant_weights(Subsystem::kRvbar, WeightFamily::kQ, 5, design);
  CHECK(q5.Q.diagonal() == Eigen::Vector4d(20000, 10000, 1, 1));  // diag(4000n, 2000n, 1, 1)
  CHECK(q5.R == Eigen::Matrix2d::Identity());
  CHECK_THROWS_WITH(variant_weights(Subsystem::kHbar, WeightFamily::kQ, 0, design),
                    "variant n must be >= 1 for the R(n) and Q(n) families, is 0");
  WeightDesign negative;
  negative.rvbar_r(1) = 0;
  CHECK_THROWS_WITH(negative.validate(), "rvbar_r[1] must be > 0 and finite");
}

TEST_CASE("the thesis' initial states and the table variants") {
  const InitialStates x0;
  CHECK(x0.of(Approach::kHbar) == Eigen::Vector2d(5.175, 3.1));
  CHECK(x0.of(Approach::kVbar) == Eigen::Vector4d(11.175, 0.305, 1.27, -2.05));
  CHECK(x0.of(Approach::kRbar) == Eigen::Vector4d(0.175, 15.305, 3.27, -3.05));
  const auto variants = table_variants(5);
  REQUIRE(variants.size() == 33);
  CHECK(variants[0].approach == Approach::kHbar);
  CHECK(variants[0].family == WeightFamily::kOriginal);
  CHECK(variants[5].family == WeightFamily::kR);
  CHECK(variants[5].n == 5);
  CHECK(variants[6].family == WeightFamily::kQ);
  CHECK(variants[11].subsystem() == Subsystem::kRvbar);
  CHECK(to_string(variants[22].approach) == "rbar");
  CHECK(to_string(WeightFamily::kQ) == "Q");
  CHECK(to_string(Subsystem::kRvbar) == "rvbar");
}
