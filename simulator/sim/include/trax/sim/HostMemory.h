// The host memory a simulated chip would take, checked against what the host has before
// anything is allocated (docs/reliability.md "Resource limits"): a configuration that
// cannot fit gets a ConfigError naming the options and the sizes, not std::bad_alloc or the
// OOM killer in the middle of a run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace trax::sim {

struct ChipConfig;

// One simulated memory or table, with the options that size it.
struct HostMemoryPart {
  std::string what; // e.g. "global memory (--mem-size 536870912 words x 4 bytes)"
  uint64_t bytes = 0;
};

struct HostMemoryLimit {
  uint64_t bytes = 0;
  std::string source; // "physical memory", "cgroup limit (/sys/fs/cgroup/memory.max)"
};

// The host's physical memory, or its cgroup's limit when that is lower.
HostMemoryLimit hostMemoryLimit();

// The functional chip's memories: global memory, the local stores and the thread states.
std::vector<HostMemoryPart> chipMemoryParts(const ChipConfig &config);

// Throws ConfigError when the parts together exceed the limit: config.hostMemory bytes
// when set (--host-memory), else hostMemoryLimit().
void checkHostMemory(const ChipConfig &config, const std::vector<HostMemoryPart> &parts);

// "2.0 GiB", "64.0 KiB", "512 bytes".
std::string formatBytes(uint64_t bytes);

} // namespace trax::sim
