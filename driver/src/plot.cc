#include "driver/plot.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "driver/signal_cleanup.h"

namespace driver {
namespace {

// Where plot.py is looked for, first match wins: $LIBOPT_PLOT_SCRIPT; next to
// the driver (<prefix>/bin/../share/libopt/plot.py, so a relocated
// installation finds its own copy); the source tree, only for a driver run
// from this build tree's examples/ (an installed one never reads the
// sources, even when they are still there); the configured install location.
std::vector<std::string> plot_script_candidates() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("LIBOPT_PLOT_SCRIPT")) return {env};
  std::vector<std::string> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back((exe.parent_path() / LIBOPT_PLOT_SCRIPT_FROM_BINDIR).lexically_normal().string());
    const std::string build_tree = std::string(LIBOPT_DRIVER_BUILD_DIR) + "/";
    if (exe.string().compare(0, build_tree.size(), build_tree) == 0) {
      candidates.push_back(LIBOPT_PLOT_SCRIPT_SOURCE);
    }
  }
  candidates.push_back(LIBOPT_PLOT_SCRIPT_INSTALLED);
  return candidates;
}

// Debian's interpreter, where python3-matplotlib is installed, before any
// other python3 on PATH (e.g. a pyenv one without matplotlib).
std::string python() {
  if (const char* env = std::getenv("LIBOPT_PYTHON")) return env;
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string render_plots(const std::string& directory, const std::vector<PlotFigure>& figures) {
  namespace fs = std::filesystem;
  std::string script, tried;
  for (const std::string& candidate : plot_script_candidates()) {
    if (fs::exists(candidate)) {
      script = candidate;
      break;
    }
    tried += (tried.empty() ? "" : ", ") + candidate;
  }
  if (script.empty()) return "plot script not found (looked at " + tried + "; set LIBOPT_PLOT_SCRIPT)";
  nlohmann::json spec = nlohmann::json::array();
  for (const auto& f : figures) {
    nlohmann::json panels = nlohmann::json::array();
    for (const auto& p : f.panels) {
      nlohmann::json panel = {{"csv", (fs::path(directory) / p.csv).string()},
                              {"x", p.x}, {"y", p.y}, {"logy", p.logy}};
      if (!p.title.empty()) panel["title"] = p.title;
      if (!p.xlabel.empty()) panel["xlabel"] = p.xlabel;
      if (!p.ylabel.empty()) panel["ylabel"] = p.ylabel;
      panels.push_back(panel);
    }
    nlohmann::json figure = {{"png", (fs::path(directory) / f.png).string()},
                             {"columns", f.columns}, {"panels", panels}};
    if (!f.title.empty()) figure["title"] = f.title;
    spec.push_back(figure);
  }
  const fs::path spec_path = fs::temp_directory_path() /
                             ("libopt-plot-" + std::to_string(::getpid()) + ".json");
  const int slot = signal_cleanup::add(spec_path.string());  // not left in /tmp by a signal
  {
    std::ofstream out(spec_path);
    if (!out) {
      signal_cleanup::release(slot);
      return "cannot write plot spec " + spec_path.string();
    }
    out << spec.dump();
  }
  const std::string command = python() + " " + shell_quote(script) + " " +
                              shell_quote(spec_path.string()) + " >/dev/null 2>&1";
  const int rc = std::system(command.c_str());
  std::error_code ec;
  fs::remove(spec_path, ec);
  signal_cleanup::release(slot);
  if (rc != 0) return "python3/matplotlib failed (exit " + std::to_string(rc) + "); no plots drawn";
  return "";
}

}  // namespace driver
