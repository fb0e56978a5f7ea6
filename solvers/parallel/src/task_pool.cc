#include "libopt/solvers/task_pool.h"

#include <algorithm>
#include <chrono>

namespace libopt {
namespace {

// Before sleeping on a condition variable, a worker waiting for the next
// run and the caller waiting for the workers poll (yielding the core to
// any other thread that wants it) for this long: a solver's runs come a
// few tens of microseconds apart (collocation's Newton steps: residuals,
// Jacobians, condensation), and a wake-up through the kernel costs about
// as much as the work it would hand over.
constexpr std::chrono::microseconds kPollFor{200};

template <class Ready>
bool poll(Ready ready) {
  const auto until = std::chrono::steady_clock::now() + kPollFor;
  for (int i = 0;; ++i) {
    if (ready()) return true;
    if ((i & 15) == 15 && std::chrono::steady_clock::now() > until) return false;
    std::this_thread::yield();
  }
}

}  // namespace

TaskPool::TaskPool(int threads) {
  for (int w = 1; w < threads; ++w) workers_.emplace_back([this, w] { work(w); });
}

TaskPool::~TaskPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_.store(true);
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
}

void TaskPool::drain(int worker) {
  void* const task = task_;
  const Call call = call_;
  const int count = count_;
  auto one = [&](int i) {
    try {
      call(task, worker, i);
    } catch (...) {
      errors_[static_cast<size_t>(i)] = std::current_exception();  // own slot only
    }
  };
  if (split_) {
    const long long n = count, t = threads();
    for (int i = static_cast<int>(n * worker / t); i < static_cast<int>(n * (worker + 1) / t); ++i) one(i);
    return;
  }
  for (int i = next_.fetch_add(1); i < count; i = next_.fetch_add(1)) one(i);
}

void TaskPool::work(int worker) {
  unsigned seen = 0;
  for (;;) {
    // The run's task_, call_ and count_ are written before generation_
    // (under mutex_); its acquiring load makes them visible.
    auto ready = [&] { return stop_.load() || generation_.load(std::memory_order_acquire) != seen; };
    if (!poll(ready)) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, ready);
    }
    if (stop_) return;
    seen = generation_.load(std::memory_order_acquire);
    drain(worker);
    if (busy_.fetch_sub(1) == 1) {
      std::lock_guard<std::mutex> lock(mutex_);  // the caller checks busy_ under it before sleeping
      done_.notify_one();
    }
  }
}

void TaskPool::run_erased(int count, void* task, Call call, bool split) {
  errors_.assign(static_cast<size_t>(std::max(count, 0)), nullptr);
  if (count <= 0) return;
  if (workers_.empty() || count == 1) {  // no hand-off for work the caller does alone
    task_ = task;
    call_ = call;
    count_ = count;
    split_ = false;  // every index is the caller's
    next_.store(0);
    drain(0);
    task_ = nullptr;
  } else {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      task_ = task;
      call_ = call;
      count_ = count;
      split_ = split;
      next_.store(0);
      busy_.store(static_cast<int>(workers_.size()));
      generation_.fetch_add(1, std::memory_order_release);
    }
    wake_.notify_all();
    drain(0);
    auto finished = [&] { return busy_.load() == 0; };
    if (!poll(finished)) {
      std::unique_lock<std::mutex> lock(mutex_);
      done_.wait(lock, finished);
    }
    task_ = nullptr;
  }
  for (auto& e : errors_)
    if (e) std::rethrow_exception(e);
}

std::shared_ptr<TaskPool> TaskPool::for_this_thread(int threads) {
  thread_local std::shared_ptr<TaskPool> kept;
  const bool idle = kept && kept.use_count() == 1;  // held by no caller
  if (idle && kept->threads() == std::max(threads, 1)) return kept;
  auto pool = std::make_shared<TaskPool>(threads);
  if (!kept || idle) kept = pool;  // an idle pool of another count is replaced
  return pool;
}

int resolve_thread_count(int requested) {
  if (requested > 0) return requested;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace libopt
