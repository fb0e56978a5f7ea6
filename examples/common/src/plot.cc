#include "driver/plot.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "driver/signal_cleanup.h"

namespace driver {
namespace {

std::string plot_script() {
  if (const char* env = std::getenv("LIBOPT_PLOT_SCRIPT")) return env;
  return LIBOPT_PLOT_SCRIPT;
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
  const std::string script = plot_script();
  if (!fs::exists(script)) return "plot script not found at " + script;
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
