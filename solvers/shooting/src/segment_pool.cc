#include "segment_pool.h"

namespace libopt::shooting {
namespace {

SUNContext make_context() {
  SUNContext context = nullptr;
  if (SUNContext_Create(nullptr, &context) != 0) return nullptr;
  return context;
}

}  // namespace

SegmentPool::SegmentPool(int threads) : caller_context_(make_context()) {
  for (int i = 1; i < threads; ++i) {
    workers_.emplace_back([this] {
      // The context is created, used and freed on this thread only.
      SUNContext context = make_context();
      work(context);
      if (context) SUNContext_Free(&context);
    });
  }
}

SegmentPool::~SegmentPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
  if (caller_context_) SUNContext_Free(&caller_context_);
}

void SegmentPool::drain(SUNContext context) {
  const Task& task = *task_;
  const int count = count_;
  for (int i = next_.fetch_add(1); i < count; i = next_.fetch_add(1)) {
    try {
      task(context, i);
    } catch (...) {
      errors_[static_cast<size_t>(i)] = std::current_exception();  // own slot only
    }
  }
}

void SegmentPool::work(SUNContext context) {
  unsigned seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    drain(context);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--busy_ == 0) done_.notify_one();
    }
  }
}

void SegmentPool::run(int count, const Task& task) {
  errors_.assign(static_cast<size_t>(count), nullptr);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &task;
    count_ = count;
    next_.store(0);
    busy_ = static_cast<int>(workers_.size());
    ++generation_;
  }
  if (!workers_.empty()) wake_.notify_all();
  drain(caller_context_);
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0; });
    task_ = nullptr;
  }
  for (auto& e : errors_)
    if (e) std::rethrow_exception(e);
}

}  // namespace libopt::shooting
