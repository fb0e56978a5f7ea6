// The SciPy baseline beside the toolkit's rows: scipy.integrate.solve_bvp
// on the orbit transfer (benchmarks/scipy/orbit_transfer_solve_bvp.py), run
// as a child process per timed run. The script times its own solve, so the
// row's time excludes the interpreter's start-up and imports.
#include <array>
#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cases.h"

namespace bench {

namespace {

// Output of `command` (stdout), empty when it cannot be run.
std::string run_command(const std::string& command, int* status) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) {
    *status = -1;
    return out;
  }
  std::array<char, 4096> buf;
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  *status = pclose(pipe);
  return out;
}

// The first interpreter that imports SciPy (Debian's python3-scipy lives
// with /usr/bin/python3; a python3 earlier on PATH may lack it).
std::string find_python() {
  for (const char* python : {"/usr/bin/python3", "python3"}) {
    int status = 0;
    run_command(std::string(python) + " -c 'import scipy.integrate' >/dev/null 2>&1", &status);
    if (status == 0) return python;
  }
  return "";
}

Outcome solve_bvp(const std::string& python) {
  int status = 0;
  const std::string text =
      run_command(python + " '" LIBOPT_SCIPY_ORBIT_SCRIPT "' --runs 1 2>/dev/null", &status);
  Outcome o;
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) {
    o.message = "the SciPy script gave no result (exit status " + std::to_string(status) + ")";
    return o;
  }
  o.converged = j.value("converged", false);
  o.message = j.value("message", std::string());
  o.objective = j.value("r_tf", 0.0);
  o.max_residual = j.value("max_residual", 0.0);
  o.self_timed_s = j.value("median_s", -1.0);
  return o;
}

}  // namespace

std::vector<Case> scipy_cases() {
  const std::string python = find_python();
  if (python.empty()) return {};
  return {{"orbit_transfer", "scipy_solve_bvp", 1, "orbit_transfer/collocation",
           [python]() { return solve_bvp(python); }}};
}

}  // namespace bench
