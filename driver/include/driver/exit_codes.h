#pragma once
// Exit codes every driver uses (see docs/toolkit.md, "Command-line drivers").
namespace driver {
enum ExitCode : int {
  kExitSolved = 0,       // solved and verified, summary written
  kExitFailed = 1,       // solver failure or unverified solution, summary written
  kExitUsage = 2,        // usage or configuration error, nothing written
  kExitNoSolution = 3,   // the problem has no solution, summary with evidence
};
}  // namespace driver
