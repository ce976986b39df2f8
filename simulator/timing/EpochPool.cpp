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
    threads_.emplace_back([this] { workerLoop(); });
}

EpochPool::~EpochPool() {
  stop_.store(true, std::memory_order_release);
  for (std::thread &t : threads_)
    t.join();
}

// Claims and runs items of `epoch` until none is left (or the epoch is over).
void EpochPool::claim(uint64_t epoch) {
  uint64_t t = ticket_.load(std::memory_order_acquire);
  for (;;) {
    if ((t >> 32) != epoch ||
        (t & 0xffffffffu) >= count_.load(std::memory_order_seq_cst))
      return;
    if (!ticket_.compare_exchange_weak(t, t + 1, std::memory_order_acq_rel,
                                       std::memory_order_acquire))
      continue;
    (*item_.load(std::memory_order_relaxed))(
        static_cast<uint32_t>(t & 0xffffffffu));
    done_.fetch_add(1, std::memory_order_acq_rel);
    t = ticket_.load(std::memory_order_acquire);
  }
}

void EpochPool::run(uint32_t count, const std::function<void(uint32_t)> &item) {
  if (workers_ == 1) {
    for (uint32_t k = 0; k < count; ++k)
      item(k);
    return;
  }
  // The previous epoch is complete (done_ == its count), but a worker may still
  // hold its last ticket and be about to compare it with count_. Close the
  // ticket first (a new epoch with no item left), so that a claim with the old
  // ticket fails even if it reads the new count.
  ++epoch_;
  ticket_.store((epoch_ << 32) | 0xffffffffu, std::memory_order_seq_cst);
  count_.store(count, std::memory_order_seq_cst);
  item_.store(&item, std::memory_order_relaxed);
  done_.store(0, std::memory_order_relaxed);
  ticket_.store(epoch_ << 32, std::memory_order_release);
  claim(epoch_);
  waitUntil([&] { return done_.load(std::memory_order_acquire) == count; });
}

void EpochPool::workerLoop() {
  uint64_t seen = 0;
  for (;;) {
    uint64_t epoch = 0;
    waitUntil([&] {
      const uint64_t t = ticket_.load(std::memory_order_acquire);
      epoch = t >> 32;
      const bool open = (t & 0xffffffffu) != 0xffffffffu; // not being set up
      return (open && epoch != seen) || stop_.load(std::memory_order_acquire);
    });
    if (stop_.load(std::memory_order_acquire))
      return;
    seen = epoch;
    claim(epoch);
  }
}

} // namespace trax::timing
