#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "run_program.h"

namespace fs = std::filesystem;
using libopt::testing::run_program;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("libopt_orbit_driver_" + name);
  fs::remove_all(p);
  return p;
}

}  // namespace

TEST_CASE("orbit_raising writes a converged summary with the documented keys") {
  const fs::path out = scratch("default");
  REQUIRE(run_program(std::string(ORBIT_RAISING_EXE) + " --no-plots --output " + out.string()) == 0);
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  CHECK(s.at("status") == "converged");
  CHECK(s.at("method") == "collocation");
  CHECK(s.at("r_final").get<double>() == Approx(1.5252777).epsilon(1e-6));
  CHECK(s.at("iterations").get<int>() > 0);
  CHECK(s.at("wall_time_s").get<double>() > 0);
  CHECK(fs::exists(out / "trajectory.csv"));
  fs::remove_all(out);
}

TEST_CASE("orbit_raising --method shooting reaches the same radius") {
  const fs::path out = scratch("shooting");
  REQUIRE(run_program(std::string(ORBIT_RAISING_EXE) + " --method shooting --threads 2 --no-plots --output " +
                      out.string()) == 0);
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  CHECK(s.at("status") == "converged");
  CHECK(s.at("method") == "shooting");
  CHECK(s.at("r_final").get<double>() == Approx(1.5252777).epsilon(1e-6));
  fs::remove_all(out);
}

TEST_CASE("orbit_raising --method direct reaches the same radius after refinement") {
  const fs::path out = scratch("direct");
  REQUIRE(run_program(std::string(ORBIT_RAISING_EXE) + " --method direct --no-plots --output " + out.string()) == 0);
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  CHECK(s.at("status") == "converged");
  CHECK(s.at("method") == "direct");
  CHECK(s.at("r_final").get<double>() == Approx(1.5252777).epsilon(1e-6));
  fs::remove_all(out);
}

TEST_CASE("orbit_raising rejects bad input with exit code 2 and writes nothing") {
  const fs::path out = scratch("bad");
  const fs::path config = fs::temp_directory_path() / "libopt_orbit_bad.toml";
  SECTION("unknown key") { std::ofstream(config) << "[problem]\nthrus = 0.1\n"; }
  SECTION("out of range") { std::ofstream(config) << "[problem]\nthrust = -1.0\n"; }
  SECTION("mass runs out") { std::ofstream(config) << "[problem]\nfinal_time = 20.0\n"; }
  SECTION("malformed") { std::ofstream(config) << "[problem\n"; }
  CHECK(run_program(std::string(ORBIT_RAISING_EXE) + " --config " + config.string() +
                    " --output " + out.string()) == 2);
  CHECK_FALSE(fs::exists(out));
  CHECK(run_program(std::string(ORBIT_RAISING_EXE) + " --method newton --output " + out.string()) == 2);
  CHECK_FALSE(fs::exists(out));
}
