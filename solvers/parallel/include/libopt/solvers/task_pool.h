#pragma once
// A fixed pool of std::threads for batches of independent tasks, shared by
// the back-ends that evaluate in parallel (shooting's segments, the direct
// transcription's points).
//
//   TaskPool pool(threads);                  // the caller and threads − 1 workers
//   pool.run(count, [&](int worker, int i) { ... });
//
// run calls task(worker, i) once for every i in [0, count) and returns
// when all are done. Worker 0 is the calling thread; worker w > 0 is always
// the same std::thread, so per-worker state (scratch memory, a SUNContext)
// indexed by `worker` is never touched by two threads. Which worker runs
// which index varies from run to run: a task that writes only index i's
// outputs and its worker's scratch gives results that do not depend on the
// thread count, bit for bit. One run at a time (not re-entrant).
#include <atomic>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace libopt {

class TaskPool {
 public:
  // `threads` < 1 is taken as 1 (no worker: run executes on the caller).
  explicit TaskPool(int threads);
  ~TaskPool();
  TaskPool(const TaskPool&) = delete;
  TaskPool& operator=(const TaskPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  // `task` is any callable task(int worker, int index), called through a
  // pointer (no std::function: a run allocates nothing once the pool has
  // seen `count`). If tasks throw, the exception of the lowest index is
  // rethrown here, after every task has finished.
  template <class F>
  void run(int count, F&& task) {
    using Callable = std::remove_reference_t<F>;
    run_erased(count, const_cast<void*>(static_cast<const void*>(std::addressof(task))),
               [](void* f, int worker, int index) { (*static_cast<Callable*>(f))(worker, index); });
  }

 private:
  using Call = void (*)(void* task, int worker, int index);
  void run_erased(int count, void* task, Call call);
  void work(int worker);
  void drain(int worker);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  void* task_ = nullptr;
  Call call_ = nullptr;
  int count_ = 0;
  std::atomic<int> next_{0};
  int busy_ = 0;
  unsigned generation_ = 0;
  bool stop_ = false;
  std::vector<std::exception_ptr> errors_;
};

// A thread-count option's value: 0 means std::thread::hardware_concurrency()
// (1 where that is unknown); a positive count is kept.
int resolve_thread_count(int requested);

}  // namespace libopt
