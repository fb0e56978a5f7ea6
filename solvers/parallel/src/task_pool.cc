#include "libopt/solvers/task_pool.h"

#include <algorithm>

namespace libopt {

TaskPool::TaskPool(int threads) {
  for (int w = 1; w < threads; ++w) workers_.emplace_back([this, w] { work(w); });
}

TaskPool::~TaskPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
}

void TaskPool::drain(int worker) {
  void* const task = task_;
  const Call call = call_;
  const int count = count_;
  for (int i = next_.fetch_add(1); i < count; i = next_.fetch_add(1)) {
    try {
      call(task, worker, i);
    } catch (...) {
      errors_[static_cast<size_t>(i)] = std::current_exception();  // own slot only
    }
  }
}

void TaskPool::work(int worker) {
  unsigned seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    drain(worker);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--busy_ == 0) done_.notify_one();
    }
  }
}

void TaskPool::run_erased(int count, void* task, Call call) {
  errors_.assign(static_cast<size_t>(std::max(count, 0)), nullptr);
  if (count <= 0) return;
  if (workers_.empty() || count == 1) {  // no hand-off for work the caller does alone
    task_ = task;
    call_ = call;
    count_ = count;
    next_.store(0);
    drain(0);
    task_ = nullptr;
  } else {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      task_ = task;
      call_ = call;
      count_ = count;
      next_.store(0);
      busy_ = static_cast<int>(workers_.size());
      ++generation_;
    }
    wake_.notify_all();
    drain(0);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0; });
    task_ = nullptr;
  }
  for (auto& e : errors_)
    if (e) std::rethrow_exception(e);
}

int resolve_thread_count(int requested) {
  if (requested > 0) return requested;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace libopt
