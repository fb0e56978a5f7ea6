#pragma once
// A fixed pool of std::threads for batches of independent tasks, shared by
// the back-ends that evaluate in parallel (shooting's segments, the direct
// transcription's points, collocation's points and intervals, Newton's
// condensed blocks).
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
#include <string>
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

  // A pool of `threads` (< 1: 1) for the calling thread, kept between
  // calls: a sequence of solves on one thread (continuation steps, a
  // sweep's points, a benchmark's repeats) starts its workers once, and
  // they keep their caches and scratch memory. A kept pool that an earlier
  // caller on this thread still holds (a solve inside a solve) is not
  // shared: the call gets a pool of its own. The kept pool's workers end
  // with the thread.
  static std::shared_ptr<TaskPool> for_this_thread(int threads);

  // `task` is any callable task(int worker, int index), called through a
  // pointer (no std::function: a run allocates nothing once the pool has
  // seen `count`). If tasks throw, the exception of the lowest index is
  // rethrown here, after every task has finished.
  template <class F>
  void run(int count, F&& task) {
    run_erased(count, erase(task), call_of(task), false);
  }
  // As run, but worker w takes the w-th of threads() contiguous shares of
  // [0, count), the same at every run of that count: for tasks of even
  // cost whose outputs the next run over the same indices reads (a mesh's
  // points, then its intervals), which then finds them in its own core's
  // cache rather than in the other's.
  template <class F>
  void run_split(int count, F&& task) {
    run_erased(count, erase(task), call_of(task), true);
  }

 private:
  using Call = void (*)(void* task, int worker, int index);
  template <class F>
  static void* erase(F& task) {
    return const_cast<void*>(static_cast<const void*>(std::addressof(task)));
  }
  template <class F>
  static Call call_of(F&) {
    return [](void* f, int worker, int index) { (*static_cast<std::remove_reference_t<F>*>(f))(worker, index); };
  }
  void run_erased(int count, void* task, Call call, bool split);
  void work(int worker);
  void drain(int worker);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  void* task_ = nullptr;
  Call call_ = nullptr;
  int count_ = 0;
  bool split_ = false;
  std::atomic<int> next_{0};
  // Changed under mutex_ (for the condition variables) and read without it
  // by threads that poll before they sleep (see task_pool.cc).
  std::atomic<int> busy_{0};
  std::atomic<unsigned> generation_{0};
  std::atomic<bool> stop_{false};
  std::vector<std::exception_ptr> errors_;
};

// The worker indices a run on `pool` hands out, 0 … workers_of(pool) − 1
// (null: the calling thread alone, worker 0): the size of per-worker
// scratch.
inline int workers_of(const TaskPool* pool) { return pool ? pool->threads() : 1; }

// Runs task(worker, i, &error) -> bool for every i in [0, count): on
// `pool` in contiguous shares (TaskPool::run_split), or in order on the
// calling thread (worker 0) when it is null.
// True when every task succeeded; else false, with *error the message of
// the lowest failing index (whatever the thread count: a serial run stops
// there, a parallel one finishes the others and keeps that one's).
template <class F>
bool run_checked(TaskPool* pool, int count, F&& task, std::string* error) {
  if (!pool) {
    for (int i = 0; i < count; ++i) {
      std::string why;
      if (!task(0, i, &why)) {
        if (error) *error = std::move(why);
        return false;
      }
    }
    return true;
  }
  std::mutex mutex;
  int lowest = count;
  std::string message;
  pool->run_split(count, [&](int worker, int i) {
    std::string why;
    if (task(worker, i, &why)) return;
    std::lock_guard<std::mutex> lock(mutex);
    if (i < lowest) {
      lowest = i;
      message = std::move(why);
    }
  });
  if (lowest == count) return true;
  if (error) *error = std::move(message);
  return false;
}

// A thread-count option's value: 0 means std::thread::hardware_concurrency()
// (1 where that is unknown); a positive count is kept.
int resolve_thread_count(int requested);

}  // namespace libopt
