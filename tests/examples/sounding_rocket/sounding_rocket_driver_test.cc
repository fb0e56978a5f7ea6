// The sounding_rocket driver as a program: exit codes, summary keys, the
// apogee of the multi-arc answer.
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "run_program.h"

namespace fs = std::filesystem;
using libopt::testing::run_program;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("libopt_sounding_rocket_driver_" + name);
  fs::remove_all(p);
  return p;
}

}  // namespace

TEST_CASE("sounding_rocket writes a verified multi-arc summary with the documented keys", "[driver][rocket]") {
  const fs::path out = scratch("default");
  REQUIRE(run_program(std::string(SOUNDING_ROCKET_EXE) + " --no-plots --quiet --output " + out.string()) == 0);
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  CHECK(s.at("status") == "converged");
  CHECK(s.at("verified") == true);
  CHECK(s.at("method") == "multi-arc collocation");
  // Measured (tests/solvers/solve/multi_arc): apogee 81784.007 m, switches
  // 18.94917 s and 58.57376 s, burnout 160.28126 s.
  CHECK(s.at("apogee_m").get<double>() == Approx(81784.007).margin(0.01));
  CHECK(s.at("burnout_time_s").get<double>() == Approx(160.28126).margin(1e-3));
  REQUIRE(s.at("arcs").size() == 3);
  CHECK(s.at("arcs")[0].at("kind") == "upper_bound");
  CHECK(s.at("arcs")[1].at("kind") == "singular");
  CHECK(s.at("arcs")[2].at("kind") == "lower_bound");
  REQUIRE(s.at("switching_times_s").size() == 2);
  CHECK(s.at("switching_times_s")[0].get<double>() == Approx(18.94917).margin(1e-4));
  CHECK(s.at("switching_times_s")[1].get<double>() == Approx(58.57376).margin(1e-4));
  CHECK(s.at("kelley_min").get<double>() > 0.0);
  CHECK(s.at("singular_switching_max").get<double>() < 1e-6);
  for (const char* key : {"message", "burnout_speed_m_s", "resimulation", "iterations", "steps", "wall_time_s"})
    CHECK(s.contains(key));
  CHECK(fs::exists(out / "trajectory.csv"));
  fs::remove_all(out);
}

TEST_CASE("sounding_rocket rejects bad input with exit code 2 and writes nothing", "[driver][rocket]") {
  const fs::path out = scratch("bad");
  const fs::path config = fs::temp_directory_path() / "libopt_sounding_rocket_bad.toml";
  SECTION("unknown key") { std::ofstream(config) << "[problem]\nthrust = 2.0\n"; }
  SECTION("no lift-off") { std::ofstream(config) << "[problem]\nthrust_ratio = 0.5\n"; }
  CHECK(run_program(std::string(SOUNDING_ROCKET_EXE) + " --config " + config.string() + " --output " + out.string()) ==
        2);
  CHECK_FALSE(fs::exists(out));
}
