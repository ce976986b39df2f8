// The source side of a trax-sim fault report: where the faulting thread was (function,
// file:line, inlining), and for a deadlock where every other thread waits or has halted.
#pragma once

#include "trax/debuginfo/SourceMap.h"
#include "trax/sim/Machine.h"

#include <string>

namespace trax::debuginfo {

// Lines to print after FaultReport::message, each starting with two spaces and ending in a
// newline; "" when there is nothing to add. An empty map (no DWARF) still gives the
// deadlock's thread groups (by pc) and a hint to compile with -g.
std::string faultLocationText(const sim::FaultReport &fault, const SourceMap &map);

// "0-3, 7, 9" (at most `maxRanges` ranges, then ", ..."): ids must be ascending.
std::string threadRanges(const std::vector<uint32_t> &ids, size_t maxRanges = 8);

} // namespace trax::debuginfo
