#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "run_program.h"

namespace fs = std::filesystem;
using libopt::testing::run_program;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("libopt_vls_driver_" + name);
  fs::remove_all(p);
  return p;
}

// A direct solve of the thesis ascent with a dynamic-pressure cap (Pa):
// the exit code must be `exit_code`; returns summary.json.
nlohmann::json capped_run(const std::string& name, double cap_pa, int exit_code) {
  const fs::path out = scratch(name);
  const fs::path config = fs::temp_directory_path() / ("libopt_vls_" + name + ".toml");
  std::ofstream(config) << "[solver]\nmethod = \"direct\"\n[mission]\nmax_dynamic_pressure_pa = " << std::to_string(cap_pa) << "\n";
  REQUIRE(run_program(std::string(VLS_ASCENT_EXE) + " --quiet --no-plots --config " + config.string() +
                      " --output " + out.string()) == exit_code);
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  fs::remove_all(out);
  return s;
}

}  // namespace

TEST_CASE("vls_ascent writes the summary keys, the trajectory and exit code 0") {
  const fs::path out = scratch("default");
  REQUIRE(run_program(std::string(VLS_ASCENT_EXE) + " --quiet --no-plots --output " + out.string()) == 0);
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  for (const char* key : {"status", "config", "method", "final_time_s", "final_mass_kg", "payload_kg",
                          "staging_times_s", "coast_s", "boundary_residual_max", "hamiltonian_max_abs",
                          "resimulation_error", "max_dynamic_pressure_pa", "wall_time_s"})
    CHECK(s.contains(key));
  CHECK(s.at("status") == "converged");
  CHECK(s.at("config") == "thesis");
  CHECK(s.at("payload_kg").get<double>() ==
        Approx(s.at("final_mass_kg").get<double>() - 1219.0));
  CHECK(s.at("resimulation_error").contains("r_m"));
  std::ifstream csv(out / "trajectory.csv");
  std::string header;
  std::getline(csv, header);
  CHECK(header.rfind("t_s,phase,r_m,sigma_deg,u_mps,v_mps,m_kg,beta_deg,lambda_r", 0) == 0);
  fs::remove_all(out);
}

TEST_CASE("vls_ascent: the nominal vehicle exits 3 with the evidence in the summary") {
  const fs::path out = scratch("nominal");
  REQUIRE(run_program(std::string(VLS_ASCENT_EXE) + " --quiet --config-name nominal-3stage --output " +
                      out.string()) == 3);
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  CHECK(s.at("status") == "unreachable");
  CHECK(s.at("unreachable").at("last_stage_propellant_needed_kg").get<double>() > 4452.0);
  const auto& closest = s.at("unreachable").at("closest_reachable_state");
  CHECK(closest.at("status") == "converged");
  CHECK(closest.at("miss_v_mps").get<double>() < -500.0);
  CHECK(s.at("delta_v_budget").at("ideal_mps").get<double>() < 7044.0);
  fs::remove_all(out);
}

// The cap is checked before the capped solve: the minimum-violation solve
// alone, 3.7 s (Release, measured 2026-12-25).
TEST_CASE("vls_ascent: a 1 Pa dynamic-pressure cap exits 3 with the smallest achievable peak") {
  const nlohmann::json s = capped_run("q1", 1.0, 3);
  CHECK(s.at("status") == "infeasible");
  const auto& f = s.at("infeasible");
  CHECK(f.at("status") == "converged");
  // Measured 23060.6 Pa (21-node minimum-violation solve from the cold
  // start, its controls fitted to the guessed states). A local minimum
  // whose basin turns on rounding and on Ipopt's path: 23107.7 Pa before
  // the atmosphere and aerodynamic fits went through libopt::univariate
  // (the same derivatives, rounded differently), 23227.4 Pa with
  // Ipopt's default perturb_inc_fact 8 (ipopt_adapter.cc), 23119.9 Pa
  // with the nested AutoDiffScalar's second derivatives (both agree with
  // finite differences to 2.4e-10 on the VLS phases), 23231 Pa with the
  // controls at the middle of their bounds.
  CHECK(f.at("min_peak_dynamic_pressure_pa").get<double>() == Approx(23060.6).epsilon(1e-4));
}

// About 40 s in Release, 2 min 10 s under ASan; it runs in CI because
// this case once regressed unseen while hidden. The capped solve rings,
// then libopt::solve's control-rate form of the capped phases
// (SolveOptions::control_rate_weights 1e-2, 1e-3) with mesh refinement,
// Ipopt's barrier parameter capped at 1e-3 (it starts next to a solution).
TEST_CASE("vls_ascent: a 45 kPa cap is verified, its peak on the dense re-simulation within 0.1 %", "[slow]") {
  const nlohmann::json s = capped_run("q45", 45000.0, 0);
  CHECK(s.at("status") == "converged");
  CHECK(s.at("max_dynamic_pressure_pa").get<double>() <= 45000.0 * 1.001);
  // Measured: t_f = 330.50813 s, m_f = 2822.8374 kg (weight 1e-3), peak q 45000.16 Pa.
  CHECK(s.at("final_time_s").get<double>() == Approx(330.50813).epsilon(1e-6));
  CHECK(s.at("strategy").get<std::string>().find("control-rate form, weight 0.001") != std::string::npos);
}

TEST_CASE("vls_ascent rejects bad input with exit code 2 and writes nothing") {
  const fs::path out = scratch("bad");
  const fs::path config = fs::temp_directory_path() / "libopt_vls_bad.toml";
  SECTION("unknown key") { std::ofstream(config) << "[mission]\ntarget_radius = 7e6\n"; }
  SECTION("wrong type") { std::ofstream(config) << "[stage1]\nthrust_n = 'big'\n"; }
  SECTION("impossible boundary condition") { std::ofstream(config) << "[mission]\ntarget_radius_m = 6.0e6\n"; }
  SECTION("stage the configuration does not have") { std::ofstream(config) << "[stage4]\nthrust_n = 1.0\n"; }
  SECTION("malformed") { std::ofstream(config) << "config_name = \n"; }
  CHECK(run_program(std::string(VLS_ASCENT_EXE) + " --config " + config.string() + " --output " +
                    out.string()) == 2);
  CHECK_FALSE(fs::exists(out));
  CHECK(run_program(std::string(VLS_ASCENT_EXE) + " --config-name vls-9stage --output " + out.string()) == 2);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("vls_ascent --model 3d writes the 3-D keys and Cartesian states; a low inclination exits 2") {
  const fs::path out = scratch("3d");
  REQUIRE(run_program(std::string(VLS_ASCENT_EXE) + " --quiet --no-plots --model 3d --method direct --output " +
                      out.string()) == 0);
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  for (const char* key : {"status", "model", "final_mass_kg", "payload_kg", "final_time_s", "staging_times_s",
                          "launch_azimuth_deg", "inclination_deg", "checks", "resimulation_error", "verified"})
    CHECK(s.contains(key));
  CHECK(s.at("model") == "3d");
  CHECK(s.at("status") == "converged");
  CHECK(s.at("inclination_deg").get<double>() == Approx(2.3).margin(1e-6));
  // The pad moves at ω × r, 0.9 m/s faster than the planar lift-off: 0.054 kg more.
  CHECK(s.at("final_mass_kg").get<double>() == Approx(2907.711).margin(2e-3));
  std::ifstream csv(out / "trajectory.csv");
  std::string header;
  std::getline(csv, header);
  CHECK(header.rfind("t_s,phase,rx_m,ry_m,rz_m,vx_mps,vy_mps,vz_mps,m_kg", 0) == 0);
  fs::remove_all(out);
  CHECK(run_program(std::string(VLS_ASCENT_EXE) + " --model 3d --inclination-deg 1.5 --output " + out.string()) ==
        2);
  CHECK_FALSE(fs::exists(out));
  CHECK(run_program(std::string(VLS_ASCENT_EXE) + " --inclination-deg 10 --output " + out.string()) == 2);
  CHECK_FALSE(fs::exists(out));
}
