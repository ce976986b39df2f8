// Runs one job on N host threads (the caller is worker 0) and waits for all of them: the
// parallel step of each epoch. Workers spin briefly, then yield, so a loaded host (or more
// workers than cores) does not stall everyone.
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
  // Calls job(w) for every worker w in [0, workers) concurrently; returns when all are done.
  void run(const std::function<void(unsigned)> &job);

private:
  void workerLoop(unsigned w);

  unsigned workers_;
  const std::function<void(unsigned)> *job_ = nullptr;
  std::atomic<uint64_t> generation_{0};
  std::atomic<unsigned> remaining_{0};
  std::atomic<bool> stop_{false};
  std::vector<std::thread> threads_;
};

} // namespace trax::timing
