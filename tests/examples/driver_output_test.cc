#include "driver/output.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

TEST_CASE("output files are written whole and CSV rows are checked") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "libopt_output_test";
  fs::remove_all(dir);
  driver::OutputFiles files(dir.string());
  driver::CsvTable table({"t_s", "x_m"});
  table.add_row({0.0, 1.5});
  table.add_row({1.0, 2.5});
  CHECK_THROWS_AS(table.add_row({1.0}), std::invalid_argument);
  files.add_csv("a.csv", table);
  files.add_json("summary.json", {{"status", "converged"}});
  files.commit();
  std::ifstream in(dir / "a.csv");
  std::stringstream s;
  s << in.rdbuf();
  CHECK(s.str() == "t_s,x_m\n0,1.5\n1,2.5\n");
  CHECK(fs::exists(dir / "summary.json"));
  for (const auto& entry : fs::directory_iterator(dir)) {
    CHECK(entry.path().string().find(".tmp.") == std::string::npos);
  }
  fs::remove_all(dir);
}
