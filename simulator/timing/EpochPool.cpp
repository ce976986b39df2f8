#include "trax/timing/EpochPool.h"

namespace trax::timing {

namespace {
// Spin this many times before yielding the core.
constexpr unsigned SpinsBeforeYield = 2000;

template <typename Done> void waitUntil(Done done) {
  for (unsigned spins = 0; !done(); ++spins)
    if (spins >= SpinsBeforeYield)
      std::this_thread::yield();
}
} // namespace

EpochPool::EpochPool(unsigned workers) : workers_(workers ? workers : 1) {
  for (unsigned w = 1; w < workers_; ++w)
    threads_.emplace_back([this, w] { workerLoop(w); });
}

EpochPool::~EpochPool() {
  stop_.store(true, std::memory_order_release);
  generation_.fetch_add(1, std::memory_order_acq_rel);
  for (std::thread &t : threads_)
    t.join();
}

void EpochPool::run(const std::function<void(unsigned)> &job) {
  if (workers_ == 1) {
    job(0);
    return;
  }
  job_ = &job;
  remaining_.store(workers_ - 1, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_acq_rel);
  job(0);
  waitUntil([&] { return remaining_.load(std::memory_order_acquire) == 0; });
}

void EpochPool::workerLoop(unsigned w) {
  uint64_t seen = 0;
  for (;;) {
    waitUntil([&] { return generation_.load(std::memory_order_acquire) != seen; });
    seen = generation_.load(std::memory_order_acquire);
    if (stop_.load(std::memory_order_acquire))
      return;
    (*job_)(w);
    remaining_.fetch_sub(1, std::memory_order_acq_rel);
  }
}

} // namespace trax::timing
