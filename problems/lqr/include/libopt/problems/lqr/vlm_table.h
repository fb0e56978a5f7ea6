#pragma once
// First-stage flight coefficients of the VLM launcher, one row per second
// from t = 0 to 83 s (VLM thesis, Appendix A, Table 1; values as printed).
// A_V and T_V are per radian of angle of attack; "T_Omega" is the thesis' T_ω.

#include <string>
#include <vector>

namespace libopt::lqr {

struct VlmRow {
  double t_s = 0;
  double A_delta = 0;  // m/s²/rad  lateral acceleration per nozzle deflection
  double A_V = 0;      // m/s²/rad  lateral acceleration per angle of attack
  double T_V = 0;      // rad/s²/rad pitch acceleration per angle of attack
  double T_delta = 0;  // rad/s²/rad pitch acceleration per nozzle deflection (< 0)
  double T_Omega = 0;  // rad/s²/rad pitch damping
  double g = 0;        // m/s²
  double U = 0;        // m/s longitudinal speed
};

class VlmTable {
 public:
  // The table shipped with the library (problems/lqr/data/vlm_first_stage_coefficients.csv).
  static const VlmTable& builtin();
  // CSV with '#' comment lines, one header line, then t_s and the seven
  // coefficients in the order of VlmRow. Throws std::invalid_argument naming
  // the line when malformed, or when times are not strictly increasing.
  static VlmTable parse(const std::string& csv_text, const std::string& source = "<string>");
  static VlmTable load(const std::string& path);

  const std::vector<VlmRow>& rows() const { return rows_; }
  double start_time() const { return rows_.front().t_s; }
  double end_time() const { return rows_.back().t_s; }
  // Linear interpolation in time; throws std::invalid_argument outside the table.
  VlmRow at(double t) const;
  // The breakpoints of the interpolation (the row times).
  std::vector<double> times() const;

 private:
  std::vector<VlmRow> rows_;
};

}  // namespace libopt::lqr
