// Main memory timing (docs/timing.md "DRAM"): channels of banks with open-page
// row buffers, each channel a data bus of fixed bandwidth; or simtrax's flat
// latency. Requests must be given in non-decreasing arrival order per bank for
// the row-buffer state to be meaningful; the serial phase of the timing model
// presents them in (cycle, TM, TP) order.
#pragma once

#include "trax/timing/TimingConfig.h"

#include <cstdint>
#include <vector>

namespace trax::timing {

struct DramChannelStats {
  uint64_t reads = 0, writes = 0;
  uint64_t rowHits = 0, rowEmpty = 0, rowConflicts = 0;
  uint64_t readLatencySum = 0; // cycles from arrival to data, reads only
  uint64_t busyCycles = 0;     // data-bus cycles
};

class DramModel {
public:
  DramModel(const DramConfig &config, uint32_t lineBytes, double clockGHz);

  // A line read arriving at the controller at `arrival`: the cycle its data are
  // back.
  uint64_t read(uint32_t lineAddress, uint64_t arrival) {
    return access(lineAddress, arrival, false);
  }
  // A write (stores write around the caches): occupies the bank and bus, nobody
  // waits.
  void write(uint32_t lineAddress, uint64_t arrival) {
    access(lineAddress, arrival, true);
  }

  const std::vector<DramChannelStats> &channels() const { return stats_; }
  uint32_t lineBytes() const { return lineBytes_; }
  // The model's cycle counts (after conversion from ns at the clock), for docs
  // and tests.
  uint32_t casCycles() const { return cas_; }
  uint32_t rcdCycles() const { return rcd_; }
  uint32_t rpCycles() const { return rp_; }
  uint32_t burstCycles() const { return burst_; }
  uint32_t controllerCycles() const { return controller_; }

private:
  uint64_t access(uint32_t lineAddress, uint64_t arrival, bool isWrite);

  struct Bank {
    int64_t openRow = -1;
    uint64_t readyAt = 0; // next command may start
  };
  DramConfig config_;
  uint32_t lineBytes_;
  uint32_t linesPerRow_;
  uint32_t cas_, rcd_, rp_, burst_, controller_;
  std::vector<Bank> banks_;         // channel-major
  std::vector<uint64_t> busFreeAt_; // per channel
  std::vector<DramChannelStats> stats_;
};

} // namespace trax::timing
