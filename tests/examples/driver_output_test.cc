#include "driver/output.h"

#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

#include "driver/config.h"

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

namespace {

std::set<std::string> names_in(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

std::string contents(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("output: a signal while the files are written leaves no temporary and no lock") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("libopt_output_signal_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (int sig : {SIGTERM, SIGINT}) {
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      // As in a driver: the default actions (Catch2 installs handlers of its own).
      for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) std::signal(s, SIG_DFL);
      driver::OutputDirectory out(dir.string());
      driver::OutputFiles files(out);
      files.add("results.json", std::string(1 << 20, 'j'));
      files.add("results.csv", std::string(1 << 20, 'c'));
      files.draw({});  // both temporaries written, nothing renamed yet
      ::raise(sig);
      ::_exit(0);      // not reached
    }
    int status = 0;
    REQUIRE(::waitpid(child, &status, 0) == child);
    CHECK(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == sig);
    CHECK(names_in(dir).empty());
  }
  fs::remove_all(dir);
}

TEST_CASE("output: the files of one commit appear together or not at all") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("libopt_output_all_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  {
    driver::OutputFiles first(dir.string());
    first.add("results.json", "old json");
    first.add("results.csv", "old csv");
    first.commit();
  }
  fs::remove(dir / "results.csv");
  fs::create_directories(dir / "results.csv");  // the second file cannot be renamed into place
  {
    driver::OutputFiles second(dir.string());
    second.add("results.json", "new json");
    second.add("results.csv", "new csv");
    CHECK_THROWS_WITH(second.commit(), Catch::Contains("in the way"));
  }
  CHECK(contents(dir / "results.json") == "old json");
  CHECK(names_in(dir) == std::set<std::string>{".libopt-manifest", "results.csv", "results.json"});
  CHECK(fs::is_directory(dir / "results.csv"));
  fs::remove_all(dir / "results.csv");
  {
    driver::OutputFiles third(dir.string());
    third.add("results.json", "new json");
    std::ofstream(dir / "results.csv") << "old csv";
    third.commit();  // results.csv was the first run's: removed
  }
  CHECK(names_in(dir) == std::set<std::string>{".libopt-manifest", "results.json"});
  CHECK_THROWS_AS(driver::OutputFiles(dir.string()).add("../escape", ""), std::invalid_argument);
  CHECK_THROWS_AS(driver::OutputFiles(dir.string()).add(".libopt-manifest", ""), std::invalid_argument);
  fs::remove_all(dir);
}

TEST_CASE("output: a directory that cannot be created or is in use is a usage error") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("libopt_output_lock_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  {
    driver::OutputDirectory held((dir / "a" / "b").string());
    CHECK(fs::exists(dir / "a" / "b" / ".libopt-lock"));
    CHECK_THROWS_WITH(driver::OutputDirectory((dir / "a" / "b").string()), Catch::Contains("in use by another run"));
  }
  // Nothing committed: the directories it created are gone again.
  CHECK_FALSE(fs::exists(dir));
  fs::create_directories(dir);
  std::ofstream(dir / "file") << "x";
  CHECK_THROWS_WITH(driver::OutputDirectory((dir / "file" / "out").string()), Catch::Contains("Not a directory"));
  CHECK_THROWS_AS(driver::OutputDirectory((dir / "file").string()), driver::ConfigError);
  fs::remove_all(dir);
}
