// Strict reading of the driver config.
#include "settings.h"

#include <catch2/catch.hpp>

using namespace stage_mass_driver;

namespace {

Settings parse(const std::string& text) {
  driver::Config config = driver::Config::parse(text, "test.toml");
  return read_settings(config);
}

}  // namespace

TEST_CASE("an empty config keeps every default") {
  const Settings s = parse("");
  CHECK(s.designs.size() == 3);
  CHECK(s.tradeoff.payload_kg == 1134.2061);
  CHECK(s.options.nlopt.algorithm == libopt::NloptAlgorithm::kSlsqp);
}

TEST_CASE("a [design] table replaces the default designs") {
  const Settings s = parse(
      "[design]\nname = \"v2\"\ndelta_v_mps = 9000\nspecific_impulse_s = [250, 300, 450]\n"
      "structural_ratio = [0.08, 0.06, 0.1]\n[solver]\nnlopt_algorithm = \"auglag_lbfgs\"\n");
  REQUIRE(s.designs.size() == 1);
  CHECK(s.designs[0].name == "v2");
  CHECK(s.designs[0].problem.exhaust_velocity_mps[2] == Approx(450 * 9.81));
  CHECK(s.designs[0].problem.payload_kg == 5000);
  CHECK(s.options.nlopt.algorithm == libopt::NloptAlgorithm::kAugLagLbfgs);
}

TEST_CASE("config mistakes name the key") {
  CHECK_THROWS_WITH(parse("[design]\nstructural_ratio = [0.07, 1.0]\n"),
                    "config 'test.toml': key 'design.structural_ratio' element 1 is 1; each must lie in (0, 1)");
  CHECK_THROWS_WITH(parse("[design]\nstructural_ratio = [0.07]\n"),
                    "config 'test.toml': key 'design.structural_ratio' has 1 elements but "
                    "design.exhaust_velocity_mps has 2: give one per stage");
  CHECK_THROWS_WITH(parse("[design]\ndelta_v_mps = \"fast\"\n"),
                    "config 'test.toml': key 'design.delta_v_mps' must be a number");
  CHECK_THROWS_WITH(parse("[design]\ndelta_v_mps = 0\n"),
                    "config 'test.toml': key 'design.delta_v_mps' must be positive");
  CHECK_THROWS_WITH(parse("[design]\nstages = 3\n"), "config 'test.toml': unknown key(s): design.stages");
  CHECK_THROWS_WITH(parse("[solver]\nnlopt_algorithm = \"cobyla\"\n"),
                    "config 'test.toml': key 'solver.nlopt_algorithm' is 'cobyla'; allowed: slsqp, auglag_lbfgs, auglag_mma");
  CHECK_THROWS_WITH(parse("[design]\nname = \"a b\"\n"),
                    "config 'test.toml': key 'design.name' must be 1 to 64 characters long and use only letters, "
                    "digits, '_' and '-' (it names the output files)");
  CHECK_THROWS_WITH(parse("[design]\nspecific_impulse_s = [200, 300]\nexhaust_velocity_mps = [1, 2]\n"),
                    "config 'test.toml': key 'design.specific_impulse_s' and 'design.exhaust_velocity_mps' both "
                    "given: give one");
  CHECK_THROWS_AS(parse("[tradeoff]\nfinal_mass_kg = [54426.68, 23869.02, 7010.05, 1000.0]\n"), driver::ConfigError);
  CHECK_THROWS_WITH(parse("[solver]\nsweep_points = 1\n"),
                    "config 'test.toml': key 'solver.sweep_points' must lie in [3, 2001]");
}
