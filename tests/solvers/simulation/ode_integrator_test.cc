#include "libopt/solvers/ode_integrator.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <unistd.h>

#include <catch2/catch.hpp>

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using libopt::OdeOptions;
using libopt::Status;

namespace {

bool decay(double, const Eigen::VectorXd& x, Eigen::VectorXd& dxdt) {
  dxdt = -x;
  return true;
}

bool oscillator(double, const Eigen::VectorXd& x, Eigen::VectorXd& dxdt) {
  dxdt(0) = x(1);
  dxdt(1) = -x(0);
  return true;
}

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(values.size());
  int i = 0;
  for (double x : values) v(i++) = x;
  return v;
}

}  // namespace

TEST_CASE("exponential decay is integrated to the requested accuracy, Adams and BDF") {
  for (bool stiff : {false, true}) {
    OdeOptions options;
    options.stiff = stiff;
    const auto result = libopt::integrate(decay, 0.0, vec({1.0, -2.0}), {0.0, 0.5, 1.0, 5.0}, options);
    REQUIRE(result.status == Status::kConverged);
    REQUIRE(result.times.size() == 4);
    CHECK(result.message.empty());
    CHECK(result.states[0](0) == 1.0);
    for (std::size_t i = 0; i < result.times.size(); ++i) {
      const double exact = std::exp(-result.times[i]);
      CHECK(std::abs(result.states[i](0) - exact) < 1e-9);
      CHECK(std::abs(result.states[i](1) + 2 * exact) < 2e-9);
    }
    CHECK(result.steps > 0);
    CHECK(result.rhs_evaluations >= result.steps);
  }
}

TEST_CASE("harmonic oscillator over ten periods, forward and backward") {
  const double T = 2 * M_PI;
  const auto forward = libopt::integrate(oscillator, 0.0, vec({1.0, 0.0}), {10 * T});
  REQUIRE(forward.status == Status::kConverged);
  CHECK(std::abs(forward.states[0](0) - 1.0) < 1e-8);
  CHECK(std::abs(forward.states[0](1)) < 1e-8);
  const auto backward = libopt::integrate(oscillator, 0.0, vec({1.0, 0.0}), {-M_PI / 2, -M_PI});
  REQUIRE(backward.status == Status::kConverged);
  CHECK(std::abs(backward.states[0](0)) < 1e-9);  // x(−π/2) = cos(−π/2) = 0
  CHECK(std::abs(backward.states[0](1) - 1.0) < 1e-9);  // v = −sin(−π/2) = 1
  CHECK(std::abs(backward.states[1](0) + 1.0) < 1e-9);
}

TEST_CASE("breakpoints of a discontinuous right-hand side are stepped on exactly") {
  // x' = +1 before t = 1, −1 after: x(2) = 0, x(1) = 1.
  auto kink = [](double t, const Eigen::VectorXd&, Eigen::VectorXd& dxdt) {
    dxdt(0) = t < 1.0 ? 1.0 : -1.0;
    return true;
  };
  OdeOptions options;
  options.discontinuities = {1.0, 7.0, -3.0};  // outside ones are ignored
  const auto result = libopt::integrate(kink, 0.0, vec({0.0}), {0.5, 1.0, 2.0}, options);
  REQUIRE(result.status == Status::kConverged);
  CHECK(result.states[0](0) == Approx(0.5).margin(1e-12));
  CHECK(result.states[1](0) == Approx(1.0).margin(1e-12));
  CHECK(result.states[2](0) == Approx(0.0).margin(1e-11));
}

TEST_CASE("invalid input is reported with kInvalidInput and a message") {
  const Eigen::VectorXd x0 = vec({1.0});
  auto r = libopt::integrate(decay, 0.0, x0, {});
  CHECK(r.status == Status::kInvalidInput);
  CHECK(r.message == "integrate: output_times is empty; give at least one time");
  r = libopt::integrate(decay, 0.0, x0, {1.0, 0.5});
  CHECK(r.status == Status::kInvalidInput);
  CHECK(r.message ==
        "integrate: output_times must be strictly monotone and on one side of t0 (entry 1)");
  r = libopt::integrate(decay, 0.0, Eigen::VectorXd(), {1.0});
  CHECK(r.message == "integrate: the initial state is empty");
  r = libopt::integrate(decay, 0.0, vec({std::nan("")}), {1.0});
  CHECK(r.message == "integrate: the initial state contains NaN or Inf");
  r = libopt::integrate(libopt::OdeRhs(), 0.0, x0, {1.0});
  CHECK(r.message == "integrate: the right-hand side is empty");
  OdeOptions bad;
  bad.rtol = 0;
  r = libopt::integrate(decay, 0.0, x0, {1.0}, bad);
  CHECK(r.status == Status::kInvalidInput);
  CHECK(r.message == "integrate: invalid options: rtol must lie in (0, 1)");
}

TEST_CASE("failures of the right-hand side are reported, never printed") {
  // CVODES' own messages must go to the result, not to stderr.
  std::fflush(stderr);
  char path[] = "/tmp/libopt_ode_stderrXXXXXX";
  const int fd = mkstemp(path);
  REQUIRE(fd >= 0);
  const int saved = dup(2);
  dup2(fd, 2);

  auto refuses = [](double t, const Eigen::VectorXd&, Eigen::VectorXd& dxdt) {
    dxdt(0) = 1.0;
    return t < 0.5;
  };
  const auto failed = libopt::integrate(refuses, 0.0, vec({0.0}), {1.0});
  auto nan_rhs = [](double t, const Eigen::VectorXd&, Eigen::VectorXd& dxdt) {
    dxdt(0) = t > 0.25 ? std::numeric_limits<double>::quiet_NaN() : 1.0;
    return true;
  };
  const auto nan = libopt::integrate(nan_rhs, 0.0, vec({0.0}), {1.0});
  OdeOptions few;
  few.max_steps = 5;
  const auto too_long = libopt::integrate(oscillator, 0.0, vec({1.0, 0.0}), {100.0}, few);

  std::fflush(stderr);
  dup2(saved, 2);
  close(saved);
  std::ifstream in(path);
  std::stringstream printed;
  printed << in.rdbuf();
  close(fd);
  std::remove(path);
  CHECK(printed.str().empty());

  CHECK(failed.status == Status::kIntegratorFailure);
  CHECK_THAT(failed.message, Contains("the right-hand side could not be evaluated at t = 0.5"));
  CHECK(nan.status == Status::kNanDetected);
  // Where f first returns NaN depends on the step sequence, but it is past 0.25.
  const std::string nan_prefix = "the right-hand side returned NaN or Inf at t = ";
  REQUIRE_THAT(nan.message, StartsWith(nan_prefix));
  CHECK(std::stod(nan.message.substr(nan_prefix.size())) > 0.25);
  CHECK(too_long.status == Status::kIntegratorFailure);
  CHECK_THAT(too_long.message, StartsWith("max_steps = 5 reached near t = 0 before t = 100"));
}

TEST_CASE("an exception thrown by the right-hand side reaches the caller") {
  auto throws = [](double t, const Eigen::VectorXd&, Eigen::VectorXd& dxdt) -> bool {
    if (t > 0.1) throw std::runtime_error("model table ends");
    dxdt(0) = 1.0;
    return true;
  };
  CHECK_THROWS_WITH(libopt::integrate(throws, 0.0, vec({0.0}), {1.0}), "model table ends");
}

TEST_CASE("concurrent integrations give the serial results") {
  std::vector<double> times;
  for (int i = 1; i <= 50; ++i) times.push_back(0.2 * i);
  const auto serial = libopt::integrate(oscillator, 0.0, vec({1.0, 0.5}), times);
  REQUIRE(serial.status == Status::kConverged);
  std::vector<libopt::OdeResult> parallel(4);
  std::vector<std::thread> threads;
  for (auto& r : parallel)
    threads.emplace_back([&r, &times] { r = libopt::integrate(oscillator, 0.0, vec({1.0, 0.5}), times); });
  for (auto& t : threads) t.join();
  for (const auto& r : parallel) {
    REQUIRE(r.status == Status::kConverged);
    for (std::size_t i = 0; i < times.size(); ++i) CHECK(r.states[i] == serial.states[i]);
  }
}
