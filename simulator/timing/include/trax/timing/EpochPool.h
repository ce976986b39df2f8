// Runs the items of one epoch (the TMs to simulate) on N host threads, the
// caller included, and returns when every item is done. Each host thread has a
// share of the items (a contiguous range, so the same TMs tend to stay on the
// same core from one epoch to the next and their state stays in its cache); it
// claims its own items first, then helps with the others' shares. Items are
// claimed one at a time, so a host thread that is descheduled (a loaded host)
// only means the others do its share: the caller never waits for a thread that
// has nothing left to do. Idle workers spin briefly, then yield.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

namespace trax::timing {

class EpochPool {
public:
  explicit EpochPool(unsigned workers);
  ~EpochPool();
  EpochPool(const EpochPool &) = delete;
  EpochPool &operator=(const EpochPool &) = delete;

  unsigned workers() const { return workers_; }
  // Calls item(k) once for every k in [0, count), concurrently; returns when
  // all are done.
  void run(uint32_t count, const std::function<void(uint32_t)> &item);

private:
  // One host thread's share of an epoch's items, on its own cache line.
  struct alignas(64) Share {
    // The epoch number (high 32 bits) and the next unclaimed item (low 32
    // bits); low bits all ones while the epoch is being set up.
    std::atomic<uint64_t> ticket{0xffffffffu};
    std::atomic<uint32_t> end{0}; // one past the share's last item
  };
  void claim(uint64_t epoch, unsigned home);
  void workerLoop(unsigned home);

  unsigned workers_;
  std::unique_ptr<Share[]> shares_;
  alignas(64) std::atomic<uint64_t> epochOpen_{0}; // the epoch workers may join
  std::atomic<const std::function<void(uint32_t)> *> item_{nullptr};
  alignas(64) std::atomic<uint32_t> done_{0};
  std::atomic<bool> stop_{false};
  uint64_t epoch_ = 0;
  std::vector<std::thread> threads_;
};

} // namespace trax::timing
