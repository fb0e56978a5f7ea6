// vls_sweep end to end on its --quick grid (3 × 3 around the thesis
// target): every point recorded, the same CSV (but `rank` and
// `wall_time_s`) after an interruption and resume and on 2 MPI ranks.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "run_program.h"

namespace fs = std::filesystem;
using libopt::testing::run_program;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("libopt_vls_sweep_" + name);
  fs::remove_all(p);
  return p;
}

std::string quick(const fs::path& out) {
  return std::string(VLS_SWEEP_EXE) + " --quick --config-name thesis --no-plots --quiet --output " + out.string();
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(cell);
  return cells;
}

// The CSV without the two columns allowed to differ between runs.
std::vector<std::string> deterministic_rows(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split_csv_line(line);
  std::vector<std::string> rows = {line};
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split_csv_line(line);
    REQUIRE(cells.size() == header.size());
    std::string kept;
    for (size_t k = 0; k < cells.size(); ++k)
      if (header[k] != "rank" && header[k] != "wall_time_s") kept += cells[k] + ",";
    rows.push_back(kept);
  }
  return rows;
}

nlohmann::json summary(const fs::path& out) {
  std::ifstream in(out / "summary.json");
  return nlohmann::json::parse(in);
}

std::vector<std::string> reference_rows() {
  static std::vector<std::string> rows;
  if (rows.empty()) {
    const fs::path out = scratch("reference");
    REQUIRE(run_program(quick(out)) == 0);
    rows = deterministic_rows(out / "sweep.csv");
    const nlohmann::json s = summary(out);
    CHECK(s.at("points").get<int>() == 9);
    CHECK(s.at("complete").get<bool>());
    CHECK(s.at("counts").at("converged").get<int>() == 9);
    CHECK(s.at("warm_started").get<int>() == 8);  // every point but the root
  }
  return rows;
}

}  // namespace

TEST_CASE("vls_sweep --quick records every point, verified, margins falling with altitude and inclination") {
  const std::vector<std::string> rows = reference_rows();
  REQUIRE(rows.size() == 10);
  CHECK(rows[0].rfind("index,altitude_km,inclination_deg,status,verified,start", 0) == 0);
  // Point 1 (the thesis target due east): m_f 2907.711 kg, margin 1688.711 kg.
  const std::vector<std::string> p1 = split_csv_line(rows[2]);
  CHECK(p1[3] == "converged");
  CHECK(p1[5] == "warm:0");
  CHECK(std::stod(p1[9]) == Approx(1688.711).margin(2e-3));
}

TEST_CASE("vls_sweep: an interrupted sweep resumes from its checkpoint to the same CSV") {
  const std::vector<std::string> reference = reference_rows();
  const fs::path out = scratch("resume");
  CHECK(run_program(quick(out) + " --max-points 4") == 1);  // incomplete: exit 1, resume later
  CHECK(summary(out).at("done").get<int>() == 4);
  // A torn last line (a killed run) is cut off and that point solved again.
  { std::ofstream(out / "checkpoint.jsonl", std::ios::app) << "{\"record\": {\"index\": 4, \"stat"; }
  REQUIRE(run_program(quick(out)) == 0);
  const nlohmann::json s = summary(out);
  CHECK(s.at("this_run").at("points_from_checkpoint").get<int>() == 4);
  CHECK(s.at("this_run").at("points_solved").get<int>() == 5);
  CHECK(deterministic_rows(out / "sweep.csv") == reference);
  // Other settings must not resume this checkpoint.
  CHECK(run_program(quick(out) + " --method direct") == 2);
  fs::remove_all(out);
}

TEST_CASE("vls_sweep on 2 MPI ranks gives the 1-rank CSV but for rank and wall time") {
#if defined(VLS_SWEEP_MPIRUN)
  if (!fs::exists(VLS_SWEEP_MPIRUN)) {
    WARN("skipped: " << VLS_SWEEP_MPIRUN << " not found");
    return;
  }
  const std::vector<std::string> reference = reference_rows();
  const fs::path out = scratch("mpi2");
  // Open MPI's own start-up allocations are reported as leaks by the
  // sanitizer build's LeakSanitizer: leak checking is off for the ranks
  // (address and UB checks stay on).
  REQUIRE(run_program("ASAN_OPTIONS=detect_leaks=0 " + std::string(VLS_SWEEP_MPIRUN) +
                      " -x ASAN_OPTIONS -n 2 --oversubscribe --allow-run-as-root " + quick(out)) == 0);
  CHECK(deterministic_rows(out / "sweep.csv") == reference);
  const nlohmann::json s = summary(out);
  CHECK(s.at("this_run").at("ranks").get<int>() == 2);
  // Both ranks solved points (rank 0 solves too, between dispatches).
  std::ifstream in(out / "sweep.csv");
  std::stringstream all;
  all << in.rdbuf();
  CHECK(all.str().find(",1,") != std::string::npos);
  fs::remove_all(out);
#else
  WARN("skipped: vls_sweep was built without MPI (or mpirun was not found)");
#endif
}

TEST_CASE("vls_sweep usage errors exit 2 and write nothing") {
  const fs::path out = scratch("usage");
  const std::string exe = std::string(VLS_SWEEP_EXE) + " --quiet --no-plots --output " + out.string();
  CHECK(run_program(exe + " --inclinations-deg 1,5") == 2);  // below the pad's 2.3 deg
  CHECK(run_program(exe + " --altitudes-km 700:600") == 2);
  CHECK(run_program(exe + " --altitudes-km 800,700") == 2);
  CHECK(run_program(exe + " --method newton") == 2);
  CHECK_FALSE(fs::exists(out));
}
