// Runs the items of one epoch (the TMs to simulate) on N host threads, the
// caller included, and returns when every item is done. Items are claimed one
// at a time, so a host thread that is descheduled (a loaded host) only means
// the others do its share: the caller never waits for a thread that has nothing
// left to do. Idle workers spin briefly, then yield.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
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
  void claim(uint64_t epoch);
  void workerLoop();

  unsigned workers_;
  // The epoch number (high 32 bits) and the next unclaimed item (low 32 bits).
  std::atomic<uint64_t> ticket_{0};
  std::atomic<uint32_t> count_{0};
  std::atomic<const std::function<void(uint32_t)> *> item_{nullptr};
  std::atomic<uint32_t> done_{0};
  std::atomic<bool> stop_{false};
  uint64_t epoch_ = 0;
  std::vector<std::thread> threads_;
};

} // namespace trax::timing
