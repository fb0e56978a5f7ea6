// The built lqr_design executable: outputs, config checking and exit codes.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("lqr_design_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

int run(const std::string& arguments, const fs::path& log) {
  const std::string command = std::string("'") + LQR_DESIGN_EXE + "' " + arguments + " > '" +
                              log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST_CASE("default run writes summary.json with the keys of issue 2") {
  const fs::path dir = scratch("default");
  const fs::path out = dir / "out";
  REQUIRE(run("--no-plots --quiet --output '" + out.string() + "'", dir / "log") == 0);
  CHECK(read(dir / "log").empty());  // --quiet
  const auto summary = nlohmann::json::parse(read(out / "summary.json"));
  CHECK(summary["status"] == "converged");
  CHECK(summary["cases"] == nlohmann::json({"rendezvous", "vlm"}));

  const auto& variants = summary["rendezvous"]["variants"];
  REQUIRE(variants.size() == 33);
  for (const auto& v : variants) {
    for (const char* key : {"subsystem", "approach", "weight", "n", "K", "u0", "state_amplitude",
                            "control_amplitude"})
      CHECK(v.contains(key));
  }
  CHECK(variants[0]["subsystem"] == "hbar");
  CHECK(variants[0]["approach"] == "hbar");
  CHECK(variants[0]["weight"] == "original");
  CHECK(variants[1]["weight"] == "R");
  CHECK(variants[1]["n"] == 1);
  CHECK(std::abs(variants[1]["u0"][0].get<double>() - (-1990)) <= 1.0);
  CHECK(variants[11]["subsystem"] == "rvbar");
  CHECK(variants[11]["approach"] == "vbar");
  CHECK(variants[11]["K"].size() == 2);
  CHECK(variants[11]["K"][0].size() == 4);

  const auto& vlm = summary["vlm"];
  for (const char* key : {"design_time_s", "KP", "KI", "KD", "wn", "zeta", "alpha", "overshoot_pct",
                          "max_deflection_deg", "max_commanded_deflection_deg",
                          "max_tracking_error_deg", "tailoff_max_deflection_deg"})
    CHECK(vlm.contains(key));
  CHECK(vlm["design_time_s"] == 60.0);
  CHECK(vlm["KP"].get<double>() == Approx(16.15).epsilon(0.01));

  // CSV time histories with unit suffixes in the header.
  CHECK(read(out / "rendezvous_hbar_original.csv").rfind("t_s,y_m,vy_mps,uy_n\n", 0) == 0);
  CHECK(read(out / "rendezvous_vbar_Q5.csv").rfind("t_s,x_m,z_m,vx_mps,vz_mps,ux_n,uz_n\n", 0) == 0);
  CHECK(read(out / "vlm_flight.csv").rfind("t_s,theta_ref_deg,theta_deg,", 0) == 0);
  CHECK(fs::exists(out / "vlm_gain_schedule.csv"));
  CHECK(fs::exists(out / "vlm_step_response.csv"));
  fs::remove_all(dir);
}

TEST_CASE("the case option selects one case and a config overrides the defaults") {
  const fs::path dir = scratch("case");
  write(dir / "c.toml", "[vlm]\ndesign_time_s = 50\ngust_peak_mps = 5.0\n");
  const fs::path out = dir / "out";
  REQUIRE(run("--case vlm --no-plots --quiet --config '" + (dir / "c.toml").string() +
                  "' --output '" + out.string() + "'",
              dir / "log") == 0);
  const auto summary = nlohmann::json::parse(read(out / "summary.json"));
  CHECK_FALSE(summary.contains("rendezvous"));
  CHECK(summary["vlm"]["design_time_s"] == 50.0);
  fs::remove_all(dir);
}

TEST_CASE("malformed or invalid configs exit 2 and write nothing") {
  const fs::path dir = scratch("bad");
  const fs::path out = dir / "out";
  const std::string common = "--no-plots --output '" + out.string() + "' --config ";
  struct Case { const char* toml; const char* message; };
  const Case cases[] = {
      {"[vlm\ndesign_time_s = 60\n", "malformed config file"},
      {"[vlm]\ndesign_time = 60\n", "unknown key(s): vlm.design_time"},
      {"[vlm]\ndesign_time_s = \"sixty\"\n", "key 'vlm.design_time_s' must be a number"},
      {"[rendezvous]\nn_max = 500\n", "key 'rendezvous.n_max' must lie in [0, 50]"},
      {"[rendezvous]\nhbar_q = [1.0, 2.0, 3.0]\n", "key 'rendezvous.hbar_q' must have 2 elements"},
      {"[vlm]\nr = -1.0\n", "key 'vlm.r' must be positive"},
      {"[vlm]\nramp_start_s = 30.0\n", "ramp_end_s must be after ramp_start_s"},
  };
  int i = 0;
  for (const auto& c : cases) {
    const fs::path config = dir / ("c" + std::to_string(i++) + ".toml");
    write(config, c.toml);
    INFO(c.toml);
    CHECK(run(common + "'" + config.string() + "'", dir / "log") == 2);
    CHECK_THAT(read(dir / "log"), Catch::Matchers::Contains(c.message));
    CHECK_FALSE(fs::exists(out));
  }
  CHECK(run(common + "'" + (dir / "missing.toml").string() + "'", dir / "log") == 2);
  CHECK_FALSE(fs::exists(out));
  CHECK(run("--case orbit --output '" + out.string() + "'", dir / "log") == 2);
  CHECK_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

TEST_CASE("a design time without control authority exits 3 with the evidence") {
  const fs::path dir = scratch("noauthority");
  write(dir / "c.toml", "[vlm]\ndesign_time_s = 83\n");
  const fs::path out = dir / "out";
  CHECK(run("--case vlm --no-plots --quiet --config '" + (dir / "c.toml").string() +
                "' --output '" + out.string() + "'",
            dir / "log") == 3);
  const auto summary = nlohmann::json::parse(read(out / "summary.json"));
  CHECK(summary["status"] == "unreachable");
  CHECK(summary["vlm"]["status"] == "unreachable");
  CHECK_THAT(summary["vlm"]["message"].get<std::string>(),
             Catch::Matchers::Contains("not stabilisable"));
  fs::remove_all(dir);
}
