#include "trax/timing/Cache.h"

namespace trax::timing {

CacheStats &CacheStats::operator+=(const CacheStats &o) {
  accesses += o.accesses;
  hits += o.hits;
  hitUnderMiss += o.hitUnderMiss;
  misses += o.misses;
  bankConflicts += o.bankConflicts;
  stores += o.stores;
  return *this;
}

CacheTags::CacheTags(const CacheConfig &config)
    : lines_(config.enabled ? config.lines() : 1),
      indexMask_(static_cast<uint32_t>(lines_.size() - 1)),
      banks_(config.banks), log2LineWords_(config.log2LineWords) {}

uint64_t BankSchedule::serve(uint32_t bank, uint32_t lineAddress,
                             uint64_t arrival, CacheStats &stats) {
  Bank &b = banks_[bank];
  if (b.lastLinePlusOne != 0 && arrival <= b.lastServe) {
    if (b.lastLinePlusOne == lineAddress + 1)
      return b.lastServe; // the same line is being read: one read serves both
    ++stats.bankConflicts;
    b.lastServe += 1;
  } else {
    b.lastServe = arrival;
  }
  b.lastLinePlusOne = lineAddress + 1;
  return b.lastServe;
}

} // namespace trax::timing
