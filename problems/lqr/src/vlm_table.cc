#include "libopt/problems/lqr/vlm_table.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace libopt::lqr {
namespace detail {
const char* builtin_vlm_csv();  // generated from the shipped CSV
}  // namespace detail

namespace {

std::vector<double> parse_numbers(const std::string& line, const std::string& where) {
  std::vector<double> values;
  std::stringstream s(line);
  std::string field;
  while (std::getline(s, field, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(field, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < field.size() && std::isspace(static_cast<unsigned char>(field[used]))) ++used;
    if (used == 0 || used != field.size() || !std::isfinite(v))
      throw std::invalid_argument(where + ": '" + field + "' is not a number");
    values.push_back(v);
  }
  return values;
}

}  // namespace

const VlmTable& VlmTable::builtin() {
  // Parsed once; a function-local static is initialised thread-safely.
  static const VlmTable table = parse(detail::builtin_vlm_csv(), "builtin VLM table");
  return table;
}

VlmTable VlmTable::parse(const std::string& csv_text, const std::string& source) {
  VlmTable table;
  std::stringstream in(csv_text);
  std::string line;
  int line_number = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {  // column names; the order is fixed (see VlmRow)
      header_seen = true;
      continue;
    }
    const std::string where = source + " line " + std::to_string(line_number);
    const std::vector<double> v = parse_numbers(line, where);
    if (v.size() != 8)
      throw std::invalid_argument(where + ": expected 8 columns (t_s and 7 coefficients), found " +
                                  std::to_string(v.size()));
    const VlmRow row{v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]};
    if (!table.rows_.empty() && !(row.t_s > table.rows_.back().t_s))
      throw std::invalid_argument(where + ": times must be strictly increasing");
    if (row.U < 0 || row.g <= 0 || row.T_delta > 0)
      throw std::invalid_argument(where + ": expected U >= 0, g > 0 and T_delta <= 0");
    table.rows_.push_back(row);
  }
  if (table.rows_.size() < 2)
    throw std::invalid_argument(source + ": needs at least two rows of coefficients");
  return table;
}

VlmTable VlmTable::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot open VLM coefficient table '" + path + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse(buffer.str(), path);
}

VlmRow VlmTable::at(double t) const {
  if (!(t >= start_time() && t <= end_time())) {
    std::ostringstream s;
    s << "VLM table covers t = " << start_time() << ".." << end_time() << " s, asked for t = " << t;
    throw std::invalid_argument(s.str());
  }
  std::size_t i = 1;
  while (i + 1 < rows_.size() && rows_[i].t_s < t) ++i;
  const VlmRow& a = rows_[i - 1];
  const VlmRow& b = rows_[i];
  const double s = (t - a.t_s) / (b.t_s - a.t_s);
  auto mix = [s](double x, double y) { return x + s * (y - x); };
  return {t, mix(a.A_delta, b.A_delta), mix(a.A_V, b.A_V), mix(a.T_V, b.T_V),
          mix(a.T_delta, b.T_delta), mix(a.T_Omega, b.T_Omega), mix(a.g, b.g), mix(a.U, b.U)};
}

std::vector<double> VlmTable::times() const {
  std::vector<double> t;
  for (const auto& r : rows_) t.push_back(r.t_s);
  return t;
}

}  // namespace libopt::lqr
