// A direct-mapped, banked cache tag store (simtrax's L1 and L2 organisation).
// Data are not kept here: values come from global memory when an instruction
// executes; the cache only decides how long a load takes.
#pragma once

#include "trax/timing/TimingConfig.h"

#include <cstdint>
#include <vector>

namespace trax::timing {

struct CacheStats {
  uint64_t accesses = 0; // loads looked up
  uint64_t hits = 0;     // the line was present and filled
  uint64_t hitUnderMiss =
      0; // the line was on its way: the load waited for the fill
  uint64_t misses = 0;
  uint64_t bankConflicts = 0; // accesses delayed because their bank was busy
  uint64_t stores = 0;        // written around the cache
  CacheStats &operator+=(const CacheStats &o);
};

inline constexpr uint64_t NotYetKnown = ~0ull;

class CacheTags {
public:
  struct Line {
    uint32_t lineAddressPlusOne = 0; // 0: empty
    uint32_t request = 0; // the fill request while ready is NotYetKnown
    uint64_t ready = 0;   // cycle the fill arrives (NotYetKnown until resolved)
  };

  explicit CacheTags(const CacheConfig &config);

  uint32_t lineAddress(uint64_t wordAddress) const {
    return static_cast<uint32_t>(wordAddress >> log2LineWords_);
  }
  uint32_t bank(uint32_t lineAddress) const { return lineAddress % banks_; }
  Line &slot(uint32_t lineAddress) { return lines_[lineAddress & indexMask_]; }
  static bool holds(const Line &l, uint32_t lineAddress) {
    return l.lineAddressPlusOne == lineAddress + 1;
  }
  // Installs lineAddress in its slot, arriving at `ready` (or NotYetKnown, with
  // `request`).
  static void fill(Line &l, uint32_t lineAddress, uint64_t ready,
                   uint32_t request = 0) {
    l.lineAddressPlusOne = lineAddress + 1;
    l.ready = ready;
    l.request = request;
  }

private:
  std::vector<Line> lines_;
  uint32_t indexMask_;
  uint32_t banks_;
  uint32_t log2LineWords_;
};

// Banks that serve one line per cycle each, requests served in arrival order
// (the shared L2): an access to a busy bank waits; an access to the line the
// bank is about to read shares it.
class BankSchedule {
public:
  explicit BankSchedule(uint32_t banks) : banks_(banks) {}
  // Returns the cycle the access is served (>= arrival); counts a conflict when
  // it waits.
  uint64_t serve(uint32_t bank, uint32_t lineAddress, uint64_t arrival,
                 CacheStats &stats);

private:
  struct Bank {
    uint64_t lastServe = 0;
    uint32_t lastLinePlusOne = 0;
  };
  std::vector<Bank> banks_;
};

} // namespace trax::timing
