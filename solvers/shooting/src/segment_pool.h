#pragma once
// A fixed pool of std::threads for the segment integrations of one solve.
// Each thread (the calling thread included) owns a SUNContext for its whole
// life; a batch of tasks is claimed one index at a time, so which thread
// runs which task varies, but every task writes only its own result slot.

#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include <sundials/sundials_context.h>

namespace libopt::shooting {

class SegmentPool {
 public:
  using Task = std::function<void(SUNContext context, int index)>;

  // `threads` >= 1 threads in all: the caller and threads − 1 workers.
  explicit SegmentPool(int threads);
  ~SegmentPool();
  SegmentPool(const SegmentPool&) = delete;
  SegmentPool& operator=(const SegmentPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  // Runs task(context, i) once for every i in [0, count) and returns when
  // all are done. If tasks throw, the exception of the lowest index is
  // rethrown here (after all tasks finished).
  void run(int count, const Task& task);

 private:
  void work(SUNContext context);
  void drain(SUNContext context);

  SUNContext caller_context_ = nullptr;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const Task* task_ = nullptr;
  int count_ = 0;
  std::atomic<int> next_{0};
  int busy_ = 0;
  unsigned generation_ = 0;
  bool stop_ = false;
  std::vector<std::exception_ptr> errors_;
};

}  // namespace libopt::shooting
