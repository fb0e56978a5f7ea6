#include "driver/config.h"
#include "driver/config_guard.h"

#include <catch2/catch.hpp>

using driver::Config;
using driver::ConfigError;

TEST_CASE("config values override defaults and keep them when absent") {
  Config c = Config::parse("a = 2.5\n[solver]\nmethod = 'shooting'\nthreads = 4\n");
  double a = 1.0, b = 7.0;
  std::string method = "collocation";
  int threads = 1;
  c.read("a", a);
  c.read("b", b);
  c.read("solver.method", method, {"collocation", "shooting"});
  c.read("solver.threads", threads, 1, 64);
  CHECK(a == 2.5);
  CHECK(b == 7.0);
  CHECK(method == "shooting");
  CHECK(threads == 4);
  CHECK_NOTHROW(c.reject_unknown_keys());
}

TEST_CASE("config errors name the offending key") {
  SECTION("unknown key") {
    Config c = Config::parse("a = 1\ntypo = 2\n");
    double a = 0;
    c.read("a", a);
    CHECK_THROWS_WITH(c.reject_unknown_keys(), Catch::Contains("typo"));
  }
  SECTION("wrong type") {
    Config c = Config::parse("a = 'x'\n");
    double a = 0;
    CHECK_THROWS_WITH(c.read("a", a), Catch::Contains("'a' must be a number"));
  }
  SECTION("out of range") {
    Config c = Config::parse("n = 0\n");
    int n = 1;
    CHECK_THROWS_WITH(c.read("n", n, 1, 5), Catch::Contains("'n' must lie in"));
  }
  SECTION("not in the allowed list") {
    Config c = Config::parse("m = 'newton'\n");
    std::string m;
    CHECK_THROWS_WITH(c.read("m", m, {"a", "b"}), Catch::Contains("allowed: a, b"));
  }
  SECTION("malformed file") {
    CHECK_THROWS_AS(Config::parse("a = = 1\n"), ConfigError);
  }
  SECTION("missing file") {
    CHECK_THROWS_WITH(Config::load("/nonexistent/file.toml"), Catch::Contains("cannot open"));
  }
}

TEST_CASE("config: keys are compared by component, empty unknown tables are unknown") {
  double m = 1.0;
  Config top = Config::parse("\"mission.liftoff_mass_kg\" = -5.0\n");
  top.read("mission.liftoff_mass_kg", m);
  CHECK(m == 1.0);
  CHECK_THROWS_WITH(top.reject_unknown_keys(), Catch::Contains("\"mission.liftoff_mass_kg\""));
  Config inner = Config::parse("[mission]\n\"liftoff_mass_kg.typo\" = -5.0\n");
  inner.read("mission.liftoff_mass_kg", m);
  CHECK_THROWS_WITH(inner.reject_unknown_keys(), Catch::Contains("mission.\"liftoff_mass_kg.typo\""));
  Config empty = Config::parse("[mission]\n[typo]\n");
  empty.read("mission.liftoff_mass_kg", m);
  CHECK_THROWS_WITH(empty.reject_unknown_keys(), Catch::Contains("unknown key(s): typo"));
  Config scalar = Config::parse("mission = 3\n");
  CHECK_THROWS_WITH(scalar.read("mission.liftoff_mass_kg", m), Catch::Contains("'mission' must be a table"));
}

TEST_CASE("config: deep nesting and oversize files are refused before parsing") {
  std::string header = "[a";
  for (int i = 1; i < 40000; ++i) header += ".a";
  CHECK_THROWS_WITH(Config::parse(header + "]\n"), Catch::Contains("nests 40000 levels deep"));
  CHECK(driver::config_nesting_depth("a.b.c = 1\n") == 3);
  CHECK(driver::config_nesting_depth("[a.\"b.c\"]\nd = [[1], {e.f = 2}]\n") == 6);
  CHECK(driver::config_nesting_depth("x = 1.5e3  # a.b.c.d\ns = \"a.b.c.d\"\n[[t.u]]\n") == 3);
  CHECK(driver::config_nesting_depth("m = '''\n[a.b.c.d.e]\n'''\n") == 1);
  std::string limit = "[a";
  for (int i = 1; i < driver::kMaxConfigDepth; ++i) limit += ".a";
  CHECK_NOTHROW(Config::parse(limit + "]\n"));
  CHECK_THROWS_WITH(Config::parse(limit + ".a]\n"), Catch::Contains("levels deep"));
  CHECK_THROWS_WITH(Config::parse(std::string(driver::kMaxConfigBytes + 1, '#')), Catch::Contains("bytes"));
}

TEST_CASE("config: a directory or a device is not a config file") {
  CHECK_THROWS_WITH(Config::load("/tmp"), Catch::Contains("is a directory"));
  CHECK_THROWS_WITH(Config::load("/dev/zero"), Catch::Contains("larger than"));
  CHECK_THROWS_WITH(Config::load("/nonexistent/x.toml"), Catch::Contains("No such file or directory"));
}

TEST_CASE("config: string lists are checked element by element") {
  std::vector<std::string> v = {"a"};
  Config c = Config::parse("l = ['b', 'c']\nbad = ['b', 'x']\ntwice = ['b', 'b']\nnone = []\n");
  c.read("l", v, {"a", "b", "c"});
  CHECK(v == std::vector<std::string>{"b", "c"});
  CHECK_THROWS_WITH(c.read("bad", v, {"a", "b", "c"}), Catch::Contains("'x'"));
  CHECK_THROWS_WITH(c.read("twice", v, {"a", "b", "c"}), Catch::Contains("twice"));
  CHECK_THROWS_WITH(c.read("none", v, {"a", "b", "c"}), Catch::Contains("non-empty"));
}
