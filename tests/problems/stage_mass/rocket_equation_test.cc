// The templated rocket equation: mass and ratio forms agree, AD matches
// central finite differences.
#include "libopt/problems/stage_mass/rocket_equation.h"

#include <cmath>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>
#include <catch2/catch.hpp>

#include "cases.h"

using namespace libopt::stage_mass;

TEST_CASE("the ratio form of the rocket equation equals the mass form") {
  const StageMasses v = stage_mass_test::table1_vehicle();
  const std::vector<double> m0 = v.initial_mass_kg();
  std::vector<double> lambda, sigma;
  for (std::size_t k = 0; k < v.stages(); ++k) {
    lambda.push_back((k + 1 < v.stages() ? m0[k + 1] : v.payload_kg) / m0[k]);
    sigma.push_back(v.structure_kg[k] / (v.structure_kg[k] + v.propellant_kg[k]));
  }
  const double from_masses = delta_v_from_masses(v.exhaust_velocity_mps, v.payload_kg, v.structure_kg, v.propellant_kg);
  CHECK(delta_v_from_ratios(v.exhaust_velocity_mps, sigma, lambda) == Approx(from_masses).epsilon(1e-13));
  CHECK(total_payload_ratio(lambda, lambda.size()) == Approx(v.payload_kg / m0[0]).epsilon(1e-13));
  CHECK(from_masses == Approx(v.delta_v_mps()));
}

TEST_CASE("AD derivatives of the mass form match central differences") {
  using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  const StageMasses v = stage_mass_test::table1_vehicle();
  const int n = static_cast<int>(v.stages());
  const int size = 1 + 2 * n;
  std::vector<double> x{v.payload_kg};
  x.insert(x.end(), v.structure_kg.begin(), v.structure_kg.end());
  x.insert(x.end(), v.propellant_kg.begin(), v.propellant_kg.end());
  auto dv = [&](const std::vector<double>& y) {
    return delta_v_from_masses(v.exhaust_velocity_mps, y[0], std::vector<double>(y.begin() + 1, y.begin() + 1 + n),
                               std::vector<double>(y.begin() + 1 + n, y.end()));
  };
  std::vector<AD> ms, mp;
  for (int k = 0; k < n; ++k) {
    ms.emplace_back(v.structure_kg[k], size, 1 + k);
    mp.emplace_back(v.propellant_kg[k], size, 1 + n + k);
  }
  const AD value = delta_v_from_masses(v.exhaust_velocity_mps, AD(v.payload_kg, size, 0), ms, mp);
  CHECK(value.value() == Approx(dv(x)).epsilon(1e-14));
  for (int i = 0; i < size; ++i) {
    const double h = 1e-3 * x[i];
    std::vector<double> up = x, down = x;
    up[i] += h;
    down[i] -= h;
    const double fd = (dv(up) - dv(down)) / (2 * h);
    CHECK(value.derivatives()[i] == Approx(fd).epsilon(1e-6));
  }
}
