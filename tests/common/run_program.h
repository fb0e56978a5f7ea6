#pragma once
// Runs a driver executable from a test and returns its exit code.
#include <cstdlib>
#include <string>

#include <sys/wait.h>

namespace libopt::testing {

inline int run_program(const std::string& command) {
  const int status = std::system((command + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace libopt::testing
