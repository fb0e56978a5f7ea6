#include <stdexcept>

#include <catch2/catch.hpp>

#include "grid.h"

using vls_sweep::Grid;
using vls_sweep::parse_axis;

TEST_CASE("sweep axes: start:stop:count and lists; bad specs are refused") {
  CHECK(parse_axis("300:1000:3", "a") == std::vector<double>{300.0, 650.0, 1000.0});
  CHECK(parse_axis("5:9:1", "a") == std::vector<double>{5.0});
  CHECK(parse_axis("2.3,10,20", "a") == std::vector<double>{2.3, 10.0, 20.0});
  for (const char* bad : {"", "1:2", "1:2:0", "1:2:2.5", "3,2", "1,x", "1,,2", "1,2,", "1:1:2"})
    CHECK_THROWS_AS(parse_axis(bad, "a"), std::invalid_argument);
}

TEST_CASE("sweep tree: spine along the inclinations, chains along the altitudes, parents first") {
  Grid g;
  g.altitudes_km = {1, 2, 3};
  g.inclinations_deg = {10, 20};
  CHECK(g.size() == 6);
  CHECK(g.parent(0) == -1);
  CHECK(g.parent(1) == 0);
  CHECK(g.parent(2) == 1);
  CHECK(g.parent(3) == 0);  // first altitude of the second inclination
  CHECK(g.parent(5) == 4);
  CHECK(g.children(0) == std::vector<int>{1, 3});
  CHECK(g.children(2).empty());
  CHECK(g.children(3) == std::vector<int>{4});
  for (int p = 1; p < g.size(); ++p) CHECK(g.parent(p) < p);  // the numbering is a topological order
  CHECK(g.altitude_km(4) == 2);
  CHECK(g.inclination_deg(4) == 20);
}
