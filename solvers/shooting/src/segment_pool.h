#pragma once
// The thread pool of one shooting solve (libopt::TaskPool) with a
// SUNContext per worker: a segment integration runs with its worker's
// context, so no context is used by two threads.

#include <functional>
#include <vector>

#include <sundials/sundials_context.h>

#include "libopt/solvers/task_pool.h"

namespace libopt::shooting {

class SegmentPool {
 public:
  using Task = std::function<void(SUNContext context, int index)>;

  // `threads` >= 1 threads in all: the caller and threads − 1 workers.
  explicit SegmentPool(int threads);
  ~SegmentPool();
  SegmentPool(const SegmentPool&) = delete;
  SegmentPool& operator=(const SegmentPool&) = delete;

  int threads() const { return pool_.threads(); }

  // Runs task(context, i) once for every i in [0, count) (TaskPool::run).
  void run(int count, const Task& task);

 private:
  TaskPool pool_;
  std::vector<SUNContext> contexts_;  // per worker (null if creation failed)
};

}  // namespace libopt::shooting
