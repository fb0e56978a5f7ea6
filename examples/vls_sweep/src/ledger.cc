#include "ledger.h"

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "driver/config.h"

namespace vls_sweep {

using nlohmann::json;
namespace fs = std::filesystem;

Ledger::Ledger(const SweepSettings& settings, const std::string& path, bool resume)
    : settings_(settings), path_(path) {
  const json header = {{"vls_sweep_checkpoint", 1}, {"identity", settings.identity()}};
  std::error_code ec;
  if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path(), ec);
  if (resume && fs::exists(path)) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream all;
    all << in.rdbuf();
    const std::string text = all.str();
    std::size_t pos = 0, good_end = 0;
    bool first = true;
    while (pos < text.size()) {
      const std::size_t nl = text.find('\n', pos);
      if (nl == std::string::npos) break;  // a truncated last line: dropped below
      const std::string line = text.substr(pos, nl - pos);
      json j;
      try {
        j = json::parse(line);
      } catch (const json::exception&) {
        break;  // a damaged line ends what can be trusted
      }
      if (first) {
        if (!j.contains("vls_sweep_checkpoint"))
          throw driver::ConfigError("'" + path + "' is not a vls_sweep checkpoint; remove it or choose another --output");
        if (j.at("identity") != header.at("identity"))
          throw driver::ConfigError("checkpoint '" + path + "' was written for other sweep settings (" +
                                    j.at("identity").dump() +
                                    "); remove it, pass --no-resume, or choose another --output");
        first = false;
      } else {
        try {
          const PointRecord r = PointRecord::from_json(j.at("record"));
          if (r.index < 0 || r.index >= settings.grid.size()) break;
          records_[r.index] = r;
          solutions_[r.index] = {j.at("solution").get<std::string>(), j.at("relaxed").get<bool>()};
        } catch (const std::exception&) {
          break;
        }
      }
      good_end = nl + 1;
      pos = nl + 1;
    }
    if (!first) {
      loaded_ = static_cast<int>(records_.size());
      // Cut a torn tail so that appended lines start on a line of their own.
      if (good_end < text.size()) fs::resize_file(path, good_end);
      out_.open(path, std::ios::app | std::ios::binary);
      if (!out_) throw std::runtime_error("cannot append to checkpoint '" + path + "'");
      return;
    }
  }
  out_.open(path, std::ios::trunc | std::ios::binary);
  if (!out_) throw std::runtime_error("cannot write checkpoint '" + path + "'");
  out_ << header.dump() << '\n';
  out_.flush();
}

ParentSolution Ledger::parent_solution(int p) const {
  ParentSolution s;
  const int parent = settings_.grid.parent(p);
  if (parent < 0) return s;
  const PointRecord& r = records_.at(parent);
  s.status = r.status;
  const auto& sol = solutions_.at(parent);
  if (r.status == "failed" || sol.first.empty()) return s;  // fixed fallback: cold
  s.index = parent;
  s.guess_json = sol.first;
  s.relaxed = sol.second;
  return s;
}

void Ledger::add(const PointOutcome& o) {
  records_[o.record.index] = o.record;
  solutions_[o.record.index] = {o.guess_json, o.relaxed};
  const json line = {{"record", o.record.to_json()}, {"solution", o.guess_json}, {"relaxed", o.relaxed}};
  out_ << line.dump() << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error("cannot append to checkpoint '" + path_ + "'");
}

}  // namespace vls_sweep
