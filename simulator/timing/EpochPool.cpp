#include "trax/timing/EpochPool.h"

namespace trax::timing {

namespace {
// Spin this many times before yielding the core.
constexpr unsigned SpinsBeforeYield = 2000;
constexpr uint32_t Closed = 0xffffffffu;

template <typename Done> void waitUntil(Done done) {
  for (unsigned spins = 0; !done(); ++spins)
    if (spins >= SpinsBeforeYield)
      std::this_thread::yield();
}
} // namespace

EpochPool::EpochPool(unsigned workers)
    : workers_(workers ? workers : 1),
      shares_(std::make_unique<Share[]>(workers_)) {
  for (unsigned w = 1; w < workers_; ++w)
    threads_.emplace_back([this, w] { workerLoop(w); });
}

EpochPool::~EpochPool() {
  stop_.store(true, std::memory_order_release);
  for (std::thread &t : threads_)
    t.join();
}

// Claims and runs items of `epoch`, first from share `home`, then from the
// others, until none is left (or the epoch is over).
void EpochPool::claim(uint64_t epoch, unsigned home) {
  for (unsigned k = 0; k < workers_; ++k) {
    Share &share = shares_[(home + k) % workers_];
    uint64_t t = share.ticket.load(std::memory_order_acquire);
    for (;;) {
      // A ticket of another epoch (or one being set up) fails here or in the
      // compare-exchange: the set-up closes every ticket before it changes an
      // end.
      if ((t >> 32) != epoch || (t & Closed) == Closed ||
          (t & Closed) >= share.end.load(std::memory_order_seq_cst))
        break;
      if (!share.ticket.compare_exchange_weak(
              t, t + 1, std::memory_order_acq_rel, std::memory_order_acquire))
        continue;
      (*item_.load(std::memory_order_relaxed))(
          static_cast<uint32_t>(t & Closed));
      done_.fetch_add(1, std::memory_order_acq_rel);
      t = share.ticket.load(std::memory_order_acquire);
    }
  }
}

void EpochPool::run(uint32_t count, const std::function<void(uint32_t)> &item) {
  if (workers_ == 1) {
    for (uint32_t k = 0; k < count; ++k)
      item(k);
    return;
  }
  // The previous epoch is complete (done_ == its count), but a worker may still
  // hold one of its tickets and be about to compare it with an end. Close every
  // ticket first, so that a claim with an old ticket fails even if it reads a
  // new end.
  ++epoch_;
  for (unsigned w = 0; w < workers_; ++w)
    shares_[w].ticket.store((epoch_ << 32) | Closed, std::memory_order_seq_cst);
  item_.store(&item, std::memory_order_relaxed);
  done_.store(0, std::memory_order_relaxed);
  for (unsigned w = 0; w < workers_; ++w) {
    const uint32_t begin =
        static_cast<uint32_t>(uint64_t(count) * w / workers_);
    const uint32_t end =
        static_cast<uint32_t>(uint64_t(count) * (w + 1) / workers_);
    shares_[w].end.store(end, std::memory_order_seq_cst);
    shares_[w].ticket.store((epoch_ << 32) | begin, std::memory_order_release);
  }
  epochOpen_.store(epoch_, std::memory_order_release);
  claim(epoch_, 0);
  waitUntil([&] { return done_.load(std::memory_order_acquire) == count; });
}

void EpochPool::workerLoop(unsigned home) {
  uint64_t seen = 0;
  for (;;) {
    uint64_t epoch = 0;
    waitUntil([&] {
      epoch = epochOpen_.load(std::memory_order_acquire);
      return epoch != seen || stop_.load(std::memory_order_acquire);
    });
    if (stop_.load(std::memory_order_acquire))
      return;
    seen = epoch;
    claim(epoch, home);
  }
}

} // namespace trax::timing
