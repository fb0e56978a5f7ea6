// A user's program: links the installed libopt package and calls it.
#include <libopt/status.h>

#include <iostream>

int main() {
  const std::string name = libopt::to_string(libopt::Status::kConverged);
  std::cout << "libopt consumer: status name " << name << "\n";
  return name == "converged" ? 0 : 1;
}
