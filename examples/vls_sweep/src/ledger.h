#pragma once
// The sweep's results so far and its checkpoint file.
//
// Checkpoint: JSON lines, append-only, flushed after every point.
//   line 1: {"vls_sweep_checkpoint": 1, "identity": {...}}  (SweepSettings::identity())
//   then one line per finished point:
//     {"record": {...PointRecord...}, "solution": "<libopt::to_json(Guess)>", "relaxed": false}
//   ("solution" is "" for a failed point; "relaxed" marks a minimum-violation
//   solution). A resumed run reads every complete line, skips those points,
//   and warm-starts their children from the stored solution text; a
//   truncated last line (a killed run) is cut off and that point solved
//   again. A checkpoint of other settings is refused.
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "point.h"

namespace vls_sweep {

class Ledger {
 public:
  // Opens (resume: reads) or creates `path`. Throws driver::ConfigError
  // when the checkpoint belongs to other settings or is not a checkpoint.
  Ledger(const SweepSettings& settings, const std::string& path, bool resume);

  bool done(int p) const { return records_.count(p) > 0; }
  int num_done() const { return static_cast<int>(records_.size()); }
  int num_loaded() const { return loaded_; }
  const PointRecord& record(int p) const { return records_.at(p); }
  const std::map<int, PointRecord>& records() const { return records_; }
  // What point p starts from: its fixed parent's solution; none for the
  // root and when the parent failed (the fixed fallback: a cold start).
  ParentSolution parent_solution(int p) const;
  // Stores a finished point and appends it to the checkpoint.
  void add(const PointOutcome& outcome);

 private:
  const SweepSettings& settings_;
  std::string path_;
  std::ofstream out_;
  std::map<int, PointRecord> records_;
  std::map<int, std::pair<std::string, bool>> solutions_;  // guess JSON, relaxed
  int loaded_ = 0;
};

}  // namespace vls_sweep
