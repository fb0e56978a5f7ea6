#pragma once
// Ipopt with MUMPS is not re-entrant: one direct solve at a time per
// process. Every direct solve of this module (solve(), solve_multi_arc())
// holds this lock while Ipopt runs.
#include <mutex>

namespace libopt {

std::mutex& ipopt_mutex();

}  // namespace libopt
