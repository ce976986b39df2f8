#include "trax/sim/HostMemory.h"

#include "trax/sim/Machine.h"
#include "trax/sim/Thread.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <unistd.h>

namespace trax::sim {

namespace {

// A cgroup memory limit file: a byte count, or "max" (v2) / a huge number (v1) for none.
uint64_t cgroupLimit(const char *path) {
  std::ifstream in(path);
  uint64_t bytes = 0;
  if (!(in >> bytes))
    return 0;
  return bytes;
}

} // namespace

HostMemoryLimit hostMemoryLimit() {
  const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGE_SIZE);
  HostMemoryLimit limit{pages > 0 && pageSize > 0 ? uint64_t(pages) * uint64_t(pageSize)
                                                  : ~uint64_t(0),
                        "physical memory"};
  // A container's limit is what the OOM killer enforces.
  for (const char *path :
       {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    uint64_t bytes = cgroupLimit(path);
    if (bytes && bytes < limit.bytes) {
      limit.bytes = bytes;
      limit.source = std::string("cgroup limit (") + path + ")";
    }
  }
  return limit;
}

std::vector<HostMemoryPart> chipMemoryParts(const ChipConfig &c) {
  const uint64_t threads = uint64_t(c.tms) * c.tps;
  return {
      {"global memory (--mem-size " + std::to_string(c.globalWords) + " words x 4 bytes)",
       c.globalWords * 4},
      {"local stores (--tms " + std::to_string(c.tms) + " x --tps " + std::to_string(c.tps) +
           " x --local-store-size " + std::to_string(c.localStoreSize) + " bytes)",
       threads * c.localStoreSize},
      {"thread states (" + std::to_string(threads) + " threads x " +
           std::to_string(sizeof(ThreadState)) + " bytes)",
       threads * sizeof(ThreadState)},
  };
}

void checkHostMemory(const ChipConfig &config, const std::vector<HostMemoryPart> &parts) {
  HostMemoryLimit limit = config.hostMemory
                              ? HostMemoryLimit{config.hostMemory, "--host-memory"}
                              : hostMemoryLimit();
  uint64_t total = 0;
  for (const HostMemoryPart &p : parts)
    total += p.bytes; // each part is below 2^47: no overflow
  if (total <= limit.bytes)
    return;
  std::string list;
  for (const HostMemoryPart &p : parts)
    if (p.bytes)
      list += (list.empty() ? "" : ", ") + p.what + " " + formatBytes(p.bytes);
  throw ConfigError("the simulated memories would take " + formatBytes(total) +
                    " of host memory, more than the host's " + formatBytes(limit.bytes) +
                    " (" + limit.source + "): " + list);
}

std::string formatBytes(uint64_t bytes) {
  static const char *const units[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  if (bytes < 1024)
    return std::to_string(bytes) + " bytes";
  double v = double(bytes);
  unsigned u = 0;
  for (v /= 1024; v >= 1024 && u + 1 < std::size(units); ++u)
    v /= 1024;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %s", v, units[u]);
  return buf;
}

} // namespace trax::sim
