#include "trax/debuginfo/FaultLocation.h"

#include <cstdio>
#include <map>
#include <utility>

namespace trax::debuginfo {
namespace {

std::string hex8(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

const char *stateText(sim::ThreadStatus s, bool plural) {
  switch (s) {
  case sim::ThreadStatus::BarrierWait:
    return plural ? "wait at a barrier" : "waits at a barrier";
  case sim::ThreadStatus::SemaphoreWait:
    return plural ? "wait for a semaphore" : "waits for a semaphore";
  case sim::ThreadStatus::Halted:
    return plural ? "have halted" : "has halted";
  case sim::ThreadStatus::Faulted:
    return plural ? "have faulted" : "has faulted";
  default:
    return plural ? "are runnable" : "is runnable";
  }
}

} // namespace

std::string threadRanges(const std::vector<uint32_t> &ids, size_t maxRanges) {
  std::string text;
  size_t ranges = 0;
  for (size_t k = 0; k < ids.size();) {
    size_t end = k;
    while (end + 1 < ids.size() && ids[end + 1] == ids[end] + 1)
      ++end;
    if (ranges == maxRanges) {
      text += ", ...";
      break;
    }
    text += (ranges ? ", " : "") + std::to_string(ids[k]);
    if (end > k)
      text += "-" + std::to_string(ids[end]);
    ++ranges;
    k = end + 1;
  }
  return text;
}

std::string faultLocationText(const sim::FaultReport &fault, const SourceMap &map) {
  // A deadlock's (or a cycle limit's) threads, one group per (state, pc), in order of state
  // then address.
  std::map<std::pair<sim::ThreadStatus, uint32_t>, std::vector<uint32_t>> groups;
  if (!fault.threadPlaces.empty())
    for (const sim::ThreadPlace &p : fault.threadPlaces)
      groups[{p.status, p.pc}].push_back(p.thread);
  std::vector<uint32_t> pcs{fault.pc};
  for (const auto &[key, ids] : groups)
    pcs.push_back(key.second);
  std::vector<std::string> sources = map.describeIsolated(pcs);

  std::string text;
  if (!sources[0].empty() && groups.empty()) // a deadlock's groups include the thread's place
    text += "  at " + sources[0] + "\n";
  size_t k = 1;
  for (const auto &[key, ids] : groups) {
    bool plural = ids.size() > 1;
    text += "  " + std::to_string(ids.size()) + (plural ? " threads " : " thread ") +
            stateText(key.first, plural) + " at pc " + hex8(key.second);
    if (!sources[k].empty())
      text += " in " + sources[k];
    text += ": thread" + std::string(plural ? "s " : " ") + threadRanges(ids) + "\n";
    ++k;
  }
  if (!map.problem().empty())
    text += "  (no source location: " + map.problem() + ")\n";
  return text;
}

} // namespace trax::debuginfo
