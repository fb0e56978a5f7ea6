#include "libopt/status.h"

#include <catch2/catch.hpp>

TEST_CASE("status names are the snake_case strings used in summary.json") {
  CHECK(libopt::to_string(libopt::Status::kConverged) == "converged");
  CHECK(libopt::to_string(libopt::Status::kMaxIterations) == "max_iterations");
  CHECK(libopt::to_string(libopt::Status::kUnreachable) == "unreachable");
  CHECK(libopt::to_string(libopt::Status::kIntegratorFailure) == "integrator_failure");
  CHECK(libopt::succeeded(libopt::Status::kConverged));
  CHECK_FALSE(libopt::succeeded(libopt::Status::kUnverified));
}
