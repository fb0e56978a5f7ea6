#include "segment_pool.h"

namespace libopt::shooting {

SegmentPool::SegmentPool(int threads) : pool_(threads), contexts_(pool_.threads(), nullptr) {
  for (SUNContext& c : contexts_)
    if (SUNContext_Create(nullptr, &c) != 0) c = nullptr;
}

SegmentPool::~SegmentPool() {
  for (SUNContext& c : contexts_)
    if (c) SUNContext_Free(&c);
}

void SegmentPool::run(int count, const Task& task) {
  pool_.run(count, [&](int worker, int index) { task(contexts_[worker], index); });
}

}  // namespace libopt::shooting
