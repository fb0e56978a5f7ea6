// Hostile and careless input to the four driver executables: configs that
// are directories, nest absurdly deep or hide keys in quotes, values that
// pass each check alone but not together, output directories that hold an
// earlier run, temporaries of a killed run or another run's lock, ranges
// the code cannot serve. Each is a usage error (exit 2, message on stderr
// naming the problem, nothing written) or handled without leaving a mess.
#include <sys/file.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

struct Driver {
  std::string name;
  std::string exe;
  std::string quick;  // arguments of a short, successful run
};

const std::vector<Driver>& drivers() {
  static const std::vector<Driver> all = {
      {"orbit_raising", ORBIT_RAISING_EXE, "--no-plots --quiet"},
      {"stage_mass", STAGE_MASS_EXE, "--no-plots --quiet"},
      {"lqr_design", LQR_DESIGN_EXE, "--case vlm --no-plots --quiet"},
      {"vls_ascent", VLS_ASCENT_EXE, "--no-plots --quiet"},
  };
  return all;
}

const Driver& driver(const std::string& name) {
  for (const Driver& d : drivers())
    if (d.name == name) return d;
  FAIL("no driver " << name);
  throw;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("libopt_hostile_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string quote(const fs::path& p) { return "'" + p.string() + "'"; }

struct Outcome {
  int code = -1;
  std::string err;
};

// Runs `exe` with `arguments` (from `cwd` when given); stdout is dropped.
Outcome run(const std::string& exe, const std::string& arguments, const fs::path& cwd = {}) {
  static int counter = 0;
  const fs::path err = fs::temp_directory_path() /
                       ("libopt_hostile_stderr_" + std::to_string(::getpid()) + "_" + std::to_string(++counter));
  std::string command = "'" + exe + "' " + arguments + " >/dev/null 2>" + quote(err);
  if (!cwd.empty()) command = "cd " + quote(cwd) + " && " + command;
  const int status = std::system(command.c_str());
  Outcome out;
  out.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err);
  std::stringstream s;
  s << in.rdbuf();
  out.err = s.str();
  fs::remove(err);
  return out;
}

void write(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  REQUIRE(in);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("hostile: a directory given as --config is a usage error, nothing written", "[hostile]") {
  const fs::path dir = scratch("config_dir");
  for (const Driver& d : drivers()) {
    INFO(d.name);
    const fs::path out = dir / ("out_" + d.name);
    const Outcome r = run(d.exe, "--config " + quote(dir) + " --output " + quote(out) + " " + d.quick);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("is a directory"));
    CHECK_FALSE(fs::exists(out));
  }
  fs::remove_all(dir);
}

TEST_CASE("hostile: a table header of 40000 dotted components is refused before parsing", "[hostile]") {
  const fs::path dir = scratch("deep");
  std::string header = "[a";
  for (int i = 1; i < 40000; ++i) header += ".a";
  write(dir / "deep.toml", header + "]\nx = 1\n");  // 80 KB; toml++ itself overflows the stack on it
  std::string arrays = "x = ";
  for (int i = 0; i < 200; ++i) arrays += "[";
  write(dir / "arrays.toml", arrays + "\n");
  for (const Driver& d : drivers()) {
    INFO(d.name);
    const fs::path out = dir / ("out_" + d.name);
    for (const char* file : {"deep.toml", "arrays.toml"}) {
      INFO(file);
      const Outcome r = run(d.exe, "--config " + quote(dir / file) + " --output " + quote(out) + " " + d.quick);
      CHECK(r.code == 2);
      CHECK_THAT(r.err, Catch::Contains("levels deep"));
      CHECK_FALSE(fs::exists(out));
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("hostile: quoted keys holding dots and empty unknown tables are unknown keys", "[hostile]") {
  const fs::path dir = scratch("quoted");
  const fs::path out = dir / "out";
  write(dir / "top.toml", "\"mission.liftoff_mass_kg\" = -5.0\n");
  write(dir / "inner.toml", "[mission]\n\"liftoff_mass_kg.typo\" = -5.0\n");
  write(dir / "empty.toml", "[mision]\n");
  const Driver& vls = driver("vls_ascent");
  Outcome r = run(vls.exe, "--config " + quote(dir / "top.toml") + " --output " + quote(out) + " " + vls.quick);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("unknown key(s): \"mission.liftoff_mass_kg\""));
  r = run(vls.exe, "--config " + quote(dir / "inner.toml") + " --output " + quote(out) + " " + vls.quick);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("unknown key(s): mission.\"liftoff_mass_kg.typo\""));
  r = run(vls.exe, "--config " + quote(dir / "empty.toml") + " --output " + quote(out) + " " + vls.quick);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("unknown key(s): mision"));
  CHECK_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

TEST_CASE("hostile: vls_ascent checks values against each other, naming the keys", "[hostile]") {
  const fs::path dir = scratch("cross");
  const fs::path out = dir / "out";
  const Driver& vls = driver("vls_ascent");
  write(dir / "dry.toml", "[mission]\nreference_dry_mass_kg = 1.0e9\n");
  Outcome r = run(vls.exe, "--config " + quote(dir / "dry.toml") + " --output " + quote(out) + " " + vls.quick);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("mission.reference_dry_mass_kg") && Catch::Contains("mission.liftoff_mass_kg") &&
                        Catch::Contains("2481 kg"));
  write(dir / "radius.toml", "[mission]\ninitial_radius_m = 6.0e6\n");
  r = run(vls.exe, "--config " + quote(dir / "radius.toml") + " --output " + quote(out) + " " + vls.quick);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("mission.initial_radius_m") && Catch::Contains("environment.earth_radius_m"));
  CHECK_FALSE(fs::exists(out));
  // The 4-stage configuration's dry mass is exactly its burnout mass: accepted.
  r = run(vls.exe, "--config-name vls-4stage --method direct --output " + quote(out) + " --no-plots --quiet");
  CHECK(r.code != 2);
  fs::remove_all(dir);
}

TEST_CASE("hostile: a run replaces the previous run's files and touches no other", "[hostile]") {
  const fs::path dir = scratch("stale");
  const fs::path out = dir / "out";
  const Driver& orbit = driver("orbit_raising");
  fs::create_directories(out);
  write(out / "notes.txt", "mine");
  write(out / "old.png", "mine too, although it looks like a plot");
  REQUIRE(run(orbit.exe, "--output " + quote(out) + " --quiet").code == 0);
  std::set<std::string> with_plots = listing(out);
  const bool plotted = with_plots.count("trajectory.png") == 1;  // needs python3-matplotlib
  REQUIRE(run(orbit.exe, "--output " + quote(out) + " --no-plots --quiet").code == 0);
  CHECK(listing(out) == std::set<std::string>{".libopt-manifest", "notes.txt", "old.png", "summary.json",
                                               "trajectory.csv"});
  if (!plotted) WARN("no plot was drawn: the stale-plot half of this test did not run");

  // lqr_design: a full run, then one case; the other case's 43 files go.
  const Driver& lqr = driver("lqr_design");
  const fs::path lqr_out = dir / "lqr";
  REQUIRE(run(lqr.exe, "--output " + quote(lqr_out) + " --no-plots --quiet").code == 0);
  int rendezvous = 0;
  for (const std::string& name : listing(lqr_out)) rendezvous += name.rfind("rendezvous_", 0) == 0;
  CHECK(rendezvous > 30);
  REQUIRE(run(lqr.exe, "--output " + quote(lqr_out) + " --case vlm --no-plots --quiet").code == 0);
  CHECK(listing(lqr_out) == std::set<std::string>{".libopt-manifest", "summary.json", "vlm_flight.csv",
                                                   "vlm_gain_schedule.csv", "vlm_step_response.csv"});

  // --output . in a folder of the user's: their files stay, only ours change.
  const fs::path home = dir / "home";
  fs::create_directories(home);
  write(home / "summary.txt", "user");
  write(home / "trajectory.csv.bak", "user");
  REQUIRE(run(orbit.exe, "--output . --no-plots --quiet", home).code == 0);
  REQUIRE(run(orbit.exe, "--output . --no-plots --quiet", home).code == 0);
  CHECK(listing(home) == std::set<std::string>{".libopt-manifest", "summary.json", "summary.txt",
                                                "trajectory.csv", "trajectory.csv.bak"});

  // A manifest naming other files (damaged, or hand-made) deletes nothing outside the names we write.
  write(home / ".libopt-manifest", "summary.txt\n../outside\n/etc/passwd\n.libopt-lock\n");
  write(dir / "outside", "keep");
  REQUIRE(run(orbit.exe, "--output . --no-plots --quiet", home).code == 0);
  CHECK(fs::exists(dir / "outside"));
  // summary.txt was listed, so it counts as a file of the last run: removed.
  CHECK_FALSE(fs::exists(home / "summary.txt"));
  CHECK(fs::exists(home / "trajectory.csv.bak"));
  fs::remove_all(dir);
}

TEST_CASE("hostile: temporaries of an interrupted run are removed by the next", "[hostile]") {
  const fs::path dir = scratch("temporaries");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  // Ours by their prefix, or (earlier versions) NAME.tmp.PID of a file the run writes.
  for (const char* name : {".libopt-tmp.99999.summary.json", ".libopt-tmp.99999.trajectory.png.tmp.png",
                           "summary.json.tmp.4242", "trajectory.csv.tmp.17"}) {
    write(out / name, "left by a killed run");
  }
  write(out / "mine.tmp.1", "not ours");
  const Driver& orbit = driver("orbit_raising");
  REQUIRE(run(orbit.exe, "--output " + quote(out) + " --no-plots --quiet").code == 0);
  CHECK(listing(out) == std::set<std::string>{".libopt-manifest", "mine.tmp.1", "summary.json", "trajectory.csv"});
  fs::remove_all(dir);
}

TEST_CASE("hostile: a second run into a directory in use is refused", "[hostile]") {
  const fs::path dir = scratch("lock");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  // This process plays the other run: it holds the lock.
  const int fd = ::open((out / ".libopt-lock").c_str(), O_RDWR | O_CREAT, 0644);
  REQUIRE(fd >= 0);
  REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);
  for (const Driver& d : drivers()) {
    INFO(d.name);
    const Outcome r = run(d.exe, "--output " + quote(out) + " " + d.quick);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("in use by another run"));
  }
  CHECK(listing(out) == std::set<std::string>{".libopt-lock"});
  ::close(fd);
  const Driver& vls = driver("vls_ascent");
  CHECK(run(vls.exe, "--output " + quote(out) + " " + vls.quick).code == 0);
  CHECK(listing(out) == std::set<std::string>{".libopt-manifest", "summary.json", "trajectory.csv"});

  // Two runs started together: one solves, the other is refused; never a mix.
  const fs::path both = dir / "both";
  const std::string command = "'" + vls.exe + "' --output " + quote(both) + " " + vls.quick;
  const std::string pair = "(" + command + " & " + command + " & wait) >/dev/null 2>&1";
  REQUIRE(std::system(pair.c_str()) == 0);
  CHECK(listing(both) == std::set<std::string>{".libopt-manifest", "summary.json", "trajectory.csv"});
  fs::remove_all(dir);
}

TEST_CASE("hostile: the output directory and file names are checked before solving", "[hostile]") {
  const fs::path dir = scratch("names");
  const Driver& stage = driver("stage_mass");
  const fs::path out = dir / "out";
  write(dir / "long.toml", "[design]\nname = \"" + std::string(300, 'a') + "\"\n");
  Outcome r = run(stage.exe, "--config " + quote(dir / "long.toml") + " --output " + quote(out) + " " + stage.quick);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("design.name") && Catch::Contains("64"));
  CHECK_FALSE(fs::exists(out));
  // An output below a regular file: refused with the system's reason, for every driver.
  write(dir / "file", "");
  for (const Driver& d : drivers()) {
    INFO(d.name);
    r = run(d.exe, "--output " + quote(dir / "file" / "out") + " " + d.quick);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("Not a directory"));
    r = run(d.exe, "--output " + quote(dir / "file") + " " + d.quick);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains("is not a directory"));
  }
  CHECK(listing(dir) == std::set<std::string>{"file", "long.toml"});
  fs::remove_all(dir);
}

TEST_CASE("hostile: lqr_design accepts only what it can serve", "[hostile]") {
  const fs::path dir = scratch("lqr_ranges");
  const fs::path out = dir / "out";
  const Driver& lqr = driver("lqr_design");
  struct Bad {
    const char* text;
    const char* message;
  };
  for (const Bad& bad : {Bad{"[rendezvous]\nsamples = 10000000\n", "rendezvous.samples"},
                         Bad{"[rendezvous]\nn_max = 50\n", "lower rendezvous.samples or rendezvous.n_max"},
                         Bad{"[vlm]\noutput_step_s = 2e-5\n", "vlm.output_step_s"},
                         Bad{"[vlm]\nstep_horizon_s = 1e9\n", "vlm.step_horizon_s"},
                         Bad{"[vlm]\ntable = \"/dev/zero\"\n", "not a readable file"}}) {
    INFO(bad.text);
    write(dir / "bad.toml", bad.text);
    const Outcome r = run(lqr.exe, "--config " + quote(dir / "bad.toml") + " --output " + quote(out) + " --no-plots --quiet");
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains(bad.message));
    CHECK_FALSE(fs::exists(out));
  }
  // The finest step accepted completes, with the default's peaks.
  write(dir / "fine.toml", "[vlm]\noutput_step_s = 1e-3\n");
  REQUIRE(run(lqr.exe, "--config " + quote(dir / "fine.toml") + " --output " + quote(out) + " " + lqr.quick).code == 0);
  const nlohmann::json j = read_json(out / "summary.json");
  CHECK(j["vlm"]["status"] == "converged");
  CHECK(j["vlm"]["max_deflection_deg"].get<double>() == Approx(2.1336).margin(2e-3));
  fs::remove_all(dir);
}

TEST_CASE("hostile: stage_mass lets the sweep be left out for more than 5 stages", "[hostile]") {
  const fs::path dir = scratch("six");
  const fs::path out = dir / "out";
  const Driver& stage = driver("stage_mass");
  write(dir / "six.toml",
        "[design]\nname = \"six\"\nspecific_impulse_s = [200, 250, 300, 320, 340, 450]\n"
        "structural_ratio = [0.07, 0.06, 0.05, 0.05, 0.05, 0.05]\n");
  const std::string config = "--config " + quote(dir / "six.toml") + " --output " + quote(out) + " --no-plots --quiet";
  Outcome r = run(stage.exe, config);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("6 stages") && Catch::Contains("--methods lagrange,nlopt"));
  CHECK_FALSE(fs::exists(out));
  r = run(stage.exe, config + " --methods lagrange,nlopt");
  REQUIRE(r.code == 0);
  const nlohmann::json j = read_json(out / "summary.json");
  REQUIRE(j["designs"].size() == 1);
  const nlohmann::json& d = j["designs"][0];
  CHECK(d["status"] == "converged");
  CHECK(d["methods"].size() == 2);
  CHECK(d["methods"].contains("lagrange"));
  CHECK(d["methods"].contains("nlopt"));
  CHECK(d["max_method_difference"]["lambda"].get<double>() < 1e-8);
  write(dir / "methods.toml", "[solver]\nmethods = [\"lagrange\", \"lagrange\"]\n");
  r = run(stage.exe, "--config " + quote(dir / "methods.toml") + " --output " + quote(dir / "o2") + " --no-plots");
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("solver.methods"));
  CHECK(run(stage.exe, "--methods bogus --output " + quote(dir / "o2")).code == 2);
  CHECK_FALSE(fs::exists(dir / "o2"));
  fs::remove_all(dir);
}
