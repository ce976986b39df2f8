// The cycle-level model's per-pc accounting (trax/timing/PcProfile.h) as the
// profile's stall table: one column per StallCause, named by stallCauseName().
#pragma once

#include "trax/profile/Profile.h"
#include "trax/timing/PcProfile.h"

namespace trax::profile {

inline StallTable stallTable(const timing::PcProfile &pcs) {
  StallTable t;
  for (unsigned k = 0; k < timing::NumStallCauses; ++k)
    t.causes.push_back(
        timing::stallCauseName(static_cast<timing::StallCause>(k)));
  t.byPc.reserve(pcs.pcs.size());
  for (const timing::PcCounters &c : pcs.pcs)
    t.byPc.emplace_back(c.stalls.begin(), c.stalls.end());
  return t;
}

} // namespace trax::profile
