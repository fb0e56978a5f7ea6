#include "libopt/problems/lqr/vlm_table.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

using libopt::lqr::VlmRow;
using libopt::lqr::VlmTable;

namespace {

const std::string kDataFile =
    std::string(LIBOPT_SOURCE_DIR) + "/problems/lqr/data/vlm_first_stage_coefficients.csv";
// The plain text of the VLM thesis the table was transcribed from (not part
// of this repository, see docs/lqr-gain-design.md): looked for in the folder
// given by $LIBOPT_SEED_DIR, else by the CMake cache variable LIBOPT_SEED_DIR.
std::string seed_path() {
  const char* env = std::getenv("LIBOPT_SEED_DIR");
  const std::string dir = env != nullptr ? env : LIBOPT_SEED_DIR;
  return dir.empty() ? std::string() : dir + "/vlm-onboard-computer-thesis.txt";
}

std::vector<double> as_vector(const VlmRow& r) {
  return {r.t_s, r.A_delta, r.A_V, r.T_V, r.T_delta, r.T_Omega, r.g, r.U};
}

// Rows of Appendix A, Table 1 as printed in the seed: tab-separated numbers.
std::vector<std::vector<double>> seed_rows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  bool in_table = false;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    if (line.rfind("Tabela 1 – Dados aerodinâmicos", 0) == 0) in_table = true;
    if (!in_table) continue;
    std::stringstream s(line);
    std::string field;
    std::vector<double> values;
    bool numeric = true;
    while (std::getline(s, field, '\t')) {
      try {
        std::size_t used = 0;
        values.push_back(std::stod(field, &used));
        numeric = numeric && used == field.size();
      } catch (const std::exception&) {
        numeric = false;
      }
    }
    if (numeric && values.size() == 8) rows.push_back(values);
  }
  return rows;
}

}  // namespace

TEST_CASE("the shipped table has 84 rows, 0..83 s, no authority at both ends") {
  const VlmTable& table = VlmTable::builtin();
  REQUIRE(table.rows().size() == 84);
  CHECK(table.start_time() == 0.0);
  CHECK(table.end_time() == 83.0);
  CHECK(table.rows().front().T_delta == 0.0);
  CHECK(table.rows().back().T_delta == 0.0);
  // Spot checks against the printed table (Appendix A).
  CHECK(as_vector(table.rows()[1]) ==
        std::vector<double>{1, 14.9132, 0.0027, 0.0028, -19.6520, -0.1103, 9.8142, 3.0771});
  CHECK(as_vector(table.rows()[60]) ==
        std::vector<double>{60, 25.3116, 72.1603, 74.3883, -35.9333, 2.0554, 9.7806, 581.9593});
  CHECK(as_vector(table.rows()[83]) ==
        std::vector<double>{83, 0, 35.5811, 42.9418, 0, 1.0948, 9.7562, 741.0568});
}

TEST_CASE("the compiled-in table is the data file") {
  const VlmTable file = VlmTable::load(kDataFile);
  REQUIRE(file.rows().size() == VlmTable::builtin().rows().size());
  for (std::size_t i = 0; i < file.rows().size(); ++i)
    CHECK(as_vector(file.rows()[i]) == as_vector(VlmTable::builtin().rows()[i]));
}

TEST_CASE("every value of the data file matches the seed's Appendix A") {
  const std::string seed = seed_path();
  if (seed.empty() || !std::filesystem::exists(seed)) {
    WARN("VLM thesis text not available (set LIBOPT_SEED_DIR to the folder holding "
         "vlm-onboard-computer-thesis.txt); only the spot checks ran");
    return;
  }
  const auto printed = seed_rows(seed);
  const auto& rows = VlmTable::builtin().rows();
  REQUIRE(printed.size() == rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    INFO("row t = " << printed[i][0]);
    CHECK(as_vector(rows[i]) == printed[i]);  // exact: the file keeps the printed digits
  }
}

TEST_CASE("linear interpolation inside the table, errors outside and for bad files") {
  const VlmTable& table = VlmTable::builtin();
  const VlmRow mid = table.at(60.5);
  CHECK(mid.T_delta == Approx(0.5 * (-35.9333 - 34.9435)));
  CHECK(mid.U == Approx(0.5 * (581.9593 + 599.0230)));
  CHECK(table.at(60.0).T_V == 74.3883);
  CHECK_THROWS_WITH(table.at(84.0), "VLM table covers t = 0..83 s, asked for t = 84");
  CHECK_THROWS_WITH(VlmTable::parse("t,a\n0,1,2\n", "x.csv"),
                    "x.csv line 2: expected 8 columns (t_s and 7 coefficients), found 3");
  CHECK_THROWS_WITH(VlmTable::parse("h\n0,1,1,1,-1,1,9.8,1\n0,1,1,1,-1,1,9.8,1\n", "x.csv"),
                    "x.csv line 3: times must be strictly increasing");
  CHECK_THROWS_WITH(VlmTable::parse("h\n0,1,one,1,-1,1,9.8,1\n", "x.csv"),
                    "x.csv line 2: 'one' is not a number");
  CHECK_THROWS_WITH(VlmTable::load("/nonexistent.csv"),
                    "cannot open VLM coefficient table '/nonexistent.csv'");
}
