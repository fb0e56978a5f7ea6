// The stage_mass executable: exit codes and files (docs/toolkit.md).
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("libopt_stage_mass_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

int run(const std::string& arguments) {
  const std::string command = std::string("'") + STAGE_MASS_EXE + "' " + arguments + " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  return WEXITSTATUS(status);
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  REQUIRE(in);
  return nlohmann::json::parse(in);
}

void write(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

}  // namespace

TEST_CASE("default run: exit 0, summary with the documented keys and the sweep CSVs") {
  const fs::path dir = scratch("default");
  const fs::path out = dir / "out";
  CHECK(run("--output '" + out.string() + "' --no-plots --quiet") == 0);
  const nlohmann::json j = read_json(out / "summary.json");
  CHECK(j["status"] == "converged");
  REQUIRE(j["tradeoff"].size() == 4);
  CHECK(j["tradeoff"][3]["dmL_dms"] == -1.0);
  REQUIRE(j["designs"].size() == 3);
  CHECK(j["designs"][0]["lambda_T"].get<double>() == Approx(0.01017221).margin(5e-9));
  CHECK(j["designs"][1]["lambda_T"].get<double>() == Approx(0.02117565).margin(5e-9));
  CHECK(j["designs"][2]["lambda_T"].get<double>() == Approx(0.035020).margin(5e-7));
  CHECK(j["designs"][2]["active_bounds"][0]["stage"] == 1);
  for (const char* key : {"name", "lambda", "lambda_T", "stage_propellant_kg", "stage_structure_kg",
                          "liftoff_mass_kg", "active_bounds"}) {
    CHECK(j["designs"][0].contains(key));
  }
  CHECK(j.contains("wall_time_s"));
  CHECK(fs::exists(out / "sweep_tewari_8_6_reduced1.csv"));
  for (const auto& entry : fs::directory_iterator(out)) {
    CHECK(entry.path().string().find(".tmp.") == std::string::npos);
  }
  fs::remove_all(dir);
}

TEST_CASE("malformed or invalid config: exit 2 and nothing written") {
  const fs::path dir = scratch("bad");
  const fs::path out = dir / "out";
  write(dir / "broken.toml", "[design\nname = ");
  CHECK(run("--config '" + (dir / "broken.toml").string() + "' --output '" + out.string() + "'") == 2);
  CHECK_FALSE(fs::exists(out));
  write(dir / "unknown.toml", "[design]\nmass = 3\n");
  CHECK(run("--config '" + (dir / "unknown.toml").string() + "' --output '" + out.string() + "'") == 2);
  CHECK_FALSE(fs::exists(out));
  write(dir / "sigma.toml", "[design]\nstructural_ratio = [1.0, 0.05]\n");
  CHECK(run("--config '" + (dir / "sigma.toml").string() + "' --output '" + out.string() + "'") == 2);
  CHECK_FALSE(fs::exists(out));
  CHECK(run("--config '" + (dir / "missing.toml").string() + "' --output '" + out.string() + "'") == 2);
  CHECK(run("--bogus --output '" + out.string() + "'") == 2);
  CHECK_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

TEST_CASE("unreachable delta-v: exit 3 with the achievable maximum in the summary") {
  const fs::path dir = scratch("unreachable");
  const fs::path out = dir / "out";
  write(dir / "far.toml", "[design]\nname = \"far\"\ndelta_v_mps = 15000\n");
  CHECK(run("--config '" + (dir / "far.toml").string() + "' --output '" + out.string() + "' --no-plots") == 3);
  const nlohmann::json j = read_json(out / "summary.json");
  CHECK(j["status"] == "unreachable");
  REQUIRE(j["designs"].size() == 1);
  CHECK(j["designs"][0]["status"] == "unreachable");
  CHECK(j["designs"][0]["max_delta_v_mps"].get<double>() == Approx(14033.9).margin(0.05));
  CHECK(j["designs"][0]["message"].get<std::string>().find("at most 14033.9 m/s") != std::string::npos);
  fs::remove_all(dir);
}
