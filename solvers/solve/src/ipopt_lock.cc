// The process-wide Ipopt lock (see ipopt_lock.h).
#include "ipopt_lock.h"

namespace libopt {

std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace libopt
