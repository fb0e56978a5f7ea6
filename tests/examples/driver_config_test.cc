#include "driver/config.h"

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
