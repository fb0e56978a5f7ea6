#include "libopt/freed_memory.h"

#include <cstdlib>  // defines __GLIBC__ on glibc (<features.h>)

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace libopt {

FreedMemoryReport keep_freed_memory() {
  FreedMemoryReport r;
#if defined(__GLIBC__)
  // glibc caps the mmap threshold at HEAP_MAX_SIZE / 2 (32 MiB on 64-bit):
  // anything the solvers allocate at once is far below that. Setting either
  // value also switches off glibc's dynamic adjustment of both.
  constexpr long kMmapThreshold = 32L << 20;
  constexpr long kTrimThreshold = 1L << 30;
  // Each value reported only where mallopt took it, so a partial success
  // is visible (applied needs both).
  if (mallopt(M_MMAP_THRESHOLD, static_cast<int>(kMmapThreshold)) == 1) r.mmap_threshold_bytes = kMmapThreshold;
  if (mallopt(M_TRIM_THRESHOLD, static_cast<int>(kTrimThreshold)) == 1) r.trim_threshold_bytes = kTrimThreshold;
  r.applied = r.mmap_threshold_bytes > 0 && r.trim_threshold_bytes > 0;
#endif
  return r;
}

}  // namespace libopt
