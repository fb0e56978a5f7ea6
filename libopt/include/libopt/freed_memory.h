#pragma once
// Process-wide allocator setting for programs that solve many problems.
//
// A solve allocates its meshes, Jacobians and factorisations afresh and
// frees them at the end. glibc's malloc returns large freed blocks (and the
// free top of the heap) to the operating system, so the next solve has
// every page of them faulted in again; on a virtual machine a page fault
// costs microseconds, and a few thousand of them per solve can double a
// collocation solve's time (benchmarks/README.md, "Freed memory kept").
// keep_freed_memory() tells malloc to keep freed memory for reuse: large
// blocks come from the heap instead of their own mappings, and the heap is
// not trimmed. The process's resident size then stays at its peak.
//
// It changes the whole process, so the library never calls it: an
// application (a driver, a sweep, a benchmark) calls it once, early in
// main(), before it starts threads. Results are unaffected; only where
// memory comes from changes.
namespace libopt {

struct FreedMemoryReport {
  bool applied = false;  // false: no such control (not glibc, or a sanitizer's malloc)
  // The values set (0: that one was not): blocks larger than the first
  // still get their own mapping; a free heap top is kept up to the second.
  long mmap_threshold_bytes = 0;
  long trim_threshold_bytes = 0;
};

FreedMemoryReport keep_freed_memory();

}  // namespace libopt
