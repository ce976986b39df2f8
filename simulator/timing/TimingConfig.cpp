#include "trax/timing/TimingConfig.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

namespace trax::timing {

TimingConfig::TimingConfig() {
  using isa::Unit;
  // simtrax's defaults: latency, units per TM; area (um^2 per unit) and power
  // (mW when busy) are the columns of simtrax's samples/configs/default.config
  // (65 nm; docs/timing.md "Area and energy"), FPCMP, CONV and BLT with the
  // area 0 that file gives them.
  unit(Unit::FPADD) = {2, 2, 3311, 0.719};
  unit(Unit::FPMIN) = {1, 1, 721, 0.13};
  unit(Unit::FPCMP) = {1, 1, 0, 0.13};
  unit(Unit::INTADD) = {1, 1, 450, 0.101};
  unit(Unit::FPMUL) = {2, 1, 10327, 3.15};
  unit(Unit::INTMUL) = {1, 1, 9184, 2.97};
  unit(Unit::FPINV) = {16, 1, 57936, 45.55};
  unit(Unit::CONV) = {1, 1, 0, 0.001};
  unit(Unit::BLT) = {1, 1, 0, 0.13};
  unit(Unit::BITWISE) = {1, 1, 450, 0.101};
  unit(Unit::DEBUG) = {1, 100};
  // Not functional units in simtrax: the local store is private to each TP
  // (count is ignored), global accesses are limited by the L1 banks, atomics by
  // the chip-wide unit.
  unit(Unit::LOCAL) = {1, 1};
  unit(Unit::GLOBAL) = {1, 1};
  unit(Unit::ATOMIC) = {4, 1};
}

namespace {

bool isPowerOfTwo(uint64_t v) { return v && !(v & (v - 1)); }

void checkCache(const CacheConfig &c, const char *name) {
  if (!c.enabled)
    return;
  if (c.latency == 0)
    throw TimingConfigError(std::string(name) +
                            " latency must be at least 1 cycle");
  if (c.log2LineWords > 10)
    throw TimingConfigError(std::string(name) + " line size 2^" +
                            std::to_string(c.log2LineWords) +
                            " words is too large");
  if (!isPowerOfTwo(c.capacityWords) || c.capacityWords < c.lineWords())
    throw TimingConfigError(
        std::string(name) + " capacity " + std::to_string(c.capacityWords) +
        " words must be a power of two of at least one line");
  if (c.banks == 0 || c.banks > 1024)
    throw TimingConfigError(std::string(name) + " must have 1 to 1024 banks");
}

// Every check that concerns one block (unit, cache, DRAM, ...) on its own; the
// parser runs it after each line so that an impossible value is reported at
// its line.
void checkBlocks(const TimingConfig &config) {
  const auto &units = config.units;
  const auto &dram = config.dram;
  const auto &icache = config.icache;
  for (unsigned u = 0; u < NumUnits; ++u) {
    const char *name = isa::unitName(static_cast<isa::Unit>(u));
    if (units[u].latency == 0 || units[u].latency > 100000)
      throw TimingConfigError(std::string(name) +
                              " latency must be between 1 and 100000");
    if (units[u].count == 0 || units[u].count > 65535)
      throw TimingConfigError(std::string(name) +
                              " must have between 1 and 65535 units per TM");
  }
  checkCache(config.l1, "L1");
  checkCache(config.l2, "L2");
  if (dram.flatLatency == 0)
    throw TimingConfigError("MEMORY latency must be at least 1 cycle");
  if (dram.channels == 0 || dram.channels > 1024 || dram.banksPerChannel == 0 ||
      dram.banksPerChannel > 1024)
    throw TimingConfigError(
        "DRAM needs 1 to 1024 channels and 1 to 1024 banks per channel");
  if (dram.rowBytes < 64 || !isPowerOfTwo(dram.rowBytes))
    throw TimingConfigError(
        "DRAM row size must be a power of two of at least 64 bytes");
  if (!(dram.channelGBps > 0) || dram.tCasNs < 0 || dram.tRcdNs < 0 ||
      dram.tRpNs < 0 || dram.controllerNs < 0)
    throw TimingConfigError(
        "DRAM timings must be non-negative and the bandwidth positive");
  if (icache.count == 0 || icache.banks == 0 || icache.fetchesPerBank == 0 ||
      icache.count > 1024 || icache.banks > 1024 ||
      icache.count * icache.banks > 65536 || icache.fetchesPerBank > 255)
    throw TimingConfigError(
        "ICACHE needs 1 to 1024 caches, 1 to 1024 banks (65536 in all) and "
        "1 to 255 fetches per bank");
  if (icache.capacityWords &&
      (!isPowerOfTwo(icache.capacityWords) || icache.log2LineWords > 10 ||
       icache.capacityWords < (1u << icache.log2LineWords) ||
       icache.missLatency == 0))
    throw TimingConfigError(
        "ICACHE capacity " + std::to_string(icache.capacityWords) +
        " words must be a power of two of at least one line, and the miss "
        "latency at least 1 cycle");
  if (config.atomicLatency == 0 || config.barrierLatency == 0)
    throw TimingConfigError(
        "ATOMIC and BARRIER latencies must be at least 1 cycle");
  if (!(config.clockGHz >= 0.001 && config.clockGHz <= 1000))
    throw TimingConfigError("CLOCK must be between 0.001 and 1000 GHz");
}

// The one check that involves two lines of a file.
void checkLineSizes(const TimingConfig &config) {
  const CacheConfig &l1 = config.l1, &l2 = config.l2;
  if (l1.enabled && l2.enabled && l1.log2LineWords != l2.log2LineWords)
    throw TimingConfigError("L1 and L2 line sizes must match (2^" +
                            std::to_string(l1.log2LineWords) + " and 2^" +
                            std::to_string(l2.log2LineWords) + " words)");
}

} // namespace

void TimingConfig::validate() const {
  checkBlocks(*this);
  checkLineSizes(*this);
}

uint32_t TimingConfig::minimumSharedLatency() const {
  // A global load that misses L1 comes back no sooner than L1 + L2 latency (or
  // L1 + memory); atomics and barriers take their latencies. The lookahead is
  // the smallest of these.
  uint32_t memoryMin = dram.flat ? dram.flatLatency : 1;
  uint32_t load =
      (l1.enabled ? l1.latency : 0) + (l2.enabled ? l2.latency : memoryMin);
  return std::max(1u, std::min({load, atomicLatency, barrierLatency}));
}

namespace {

struct Line {
  const std::string &file;
  unsigned number;
  std::vector<std::string> words;

  [[noreturn]] void fail(const std::string &what) const {
    throw TimingConfigError(file + ":" + std::to_string(number) + ": " + what);
  }
  size_t size() const { return words.size(); }
  void arity(size_t min, size_t max, const char *usage) const {
    if (words.size() < min || words.size() > max)
      fail("expected `" + std::string(usage) + "`");
  }
  uint64_t integer(size_t k, uint64_t min, uint64_t max) const {
    const std::string &w = words[k];
    uint64_t v = 0;
    auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    const bool digits = ec == std::errc::result_out_of_range ||
                        (ec == std::errc() && p == w.data() + w.size());
    if (!digits || p != w.data() + w.size())
      fail("`" + w + "` is not a non-negative integer");
    if (ec == std::errc::result_out_of_range || v < min || v > max)
      fail("`" + w + "` is out of range [" + std::to_string(min) + ", " +
           std::to_string(max) + "]");
    return v;
  }
  double real(size_t k) const {
    const std::string &w = words[k];
    double v = 0;
    auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || p != w.data() + w.size() || !std::isfinite(v) ||
        v < 0)
      fail("`" + w + "` is not a non-negative number");
    return v;
  }
};

void parseCache(const Line &l, CacheConfig &c, const char *usage) {
  if (l.size() == 2 && l.words[1] == "off") {
    c.enabled = false;
    return;
  }
  l.arity(5, 7, usage);
  c.enabled = true;
  c.latency = static_cast<uint32_t>(l.integer(1, 1, 100000));
  c.capacityWords = static_cast<uint32_t>(l.integer(2, 1, 1u << 30));
  c.banks = static_cast<uint32_t>(l.integer(3, 1, 1024));
  c.log2LineWords = static_cast<uint32_t>(l.integer(4, 0, 10));
  if (l.size() > 5)
    c.areaUm2 = l.real(5);
  if (l.size() > 6)
    c.powerMw = l.real(6);
}

// Applies one non-empty line to `config`.
void applyLine(const Line &l, TimingConfig &config) {
  const std::string &key = l.words[0];
  bool isUnit = false;
  for (unsigned u = 0; u < NumUnits && !isUnit; ++u) {
    if (key != isa::unitName(static_cast<isa::Unit>(u)))
      continue;
    isUnit = true;
    const auto unit = static_cast<isa::Unit>(u);
    // A GLOBAL latency would be read and then never used: say so instead.
    if (unit == isa::Unit::GLOBAL)
      l.fail("GLOBAL takes no latency: global loads are timed by the L1, L2 "
             "and MEMORY/DRAM lines, and stores write around them");
    // The local store is private to each TP and the atomic unit chip-wide:
    // neither has a count per TM (nor area and power columns).
    if (unit == isa::Unit::LOCAL || unit == isa::Unit::ATOMIC)
      l.arity(2, 2,
              unit == isa::Unit::LOCAL ? "LOCAL latency" : "ATOMIC latency");
    else
      l.arity(2, 5, "UNIT latency [units-per-TM] [area-um2] [power-mW]");
    UnitConfig &c = config.units[u];
    c.latency = static_cast<uint32_t>(l.integer(1, 1, 100000));
    if (l.size() > 2)
      c.count = static_cast<uint32_t>(l.integer(2, 1, 65535));
    if (l.size() > 3)
      c.areaUm2 = l.real(3);
    if (l.size() > 4)
      c.powerMw = l.real(4);
    if (unit == isa::Unit::ATOMIC)
      config.atomicLatency = c.latency;
  }
  if (isUnit)
    return;
  if (key == "L1") {
    parseCache(
        l, config.l1,
        "L1 latency capacity-words banks log2-line-words [area] [power]");
  } else if (key == "L2") {
    parseCache(
        l, config.l2,
        "L2 latency capacity-words banks log2-line-words [area] [power]");
  } else if (key == "MEMORY") {
    l.arity(2, 3, "MEMORY latency [capacity-words]");
    config.dram.flatLatency = static_cast<uint32_t>(l.integer(1, 1, 100000));
    if (l.size() > 2)
      config.dram.capacityWords = l.integer(2, 1, 1ull << 32);
  } else if (key == "STREAM") {
    // simtrax's stream memory does not exist on TRaX chips; accepted and
    // ignored.
  } else if (key == "ICACHE") {
    l.arity(4, 7,
            "ICACHE caches-per-TM banks fetches-per-bank-per-cycle "
            "[capacity-words [log2-line-words [miss-latency]]]");
    config.icache.count = static_cast<uint32_t>(l.integer(1, 1, 1024));
    config.icache.banks = static_cast<uint32_t>(l.integer(2, 1, 1024));
    config.icache.fetchesPerBank = static_cast<uint32_t>(l.integer(3, 1, 255));
    if (l.size() > 4)
      config.icache.capacityWords =
          static_cast<uint32_t>(l.integer(4, 0, 1u << 30));
    if (l.size() > 5)
      config.icache.log2LineWords = static_cast<uint32_t>(l.integer(5, 0, 10));
    if (l.size() > 6)
      config.icache.missLatency =
          static_cast<uint32_t>(l.integer(6, 1, 100000));
  } else if (key == "DRAM") {
    if (l.size() == 2 && l.words[1] == "flat") {
      config.dram.flat = true;
      return;
    }
    l.arity(9, 10,
            "DRAM channels banks-per-channel row-bytes tCAS-ns tRCD-ns tRP-ns "
            "GB/s-per-channel controller-ns [nJ-per-access]` or `DRAM flat");
    DramConfig &d = config.dram;
    d.flat = false;
    d.channels = static_cast<uint32_t>(l.integer(1, 1, 1024));
    d.banksPerChannel = static_cast<uint32_t>(l.integer(2, 1, 1024));
    d.rowBytes = static_cast<uint32_t>(l.integer(3, 64, 1u << 24));
    d.tCasNs = l.real(4);
    d.tRcdNs = l.real(5);
    d.tRpNs = l.real(6);
    d.channelGBps = l.real(7);
    d.controllerNs = l.real(8);
    if (l.size() > 9)
      d.energyNjPerAccess = l.real(9);
  } else if (key == "BARRIER") {
    l.arity(2, 2, "BARRIER latency");
    config.barrierLatency = static_cast<uint32_t>(l.integer(1, 1, 100000));
  } else if (key == "CLOCK") {
    l.arity(2, 2, "CLOCK GHz");
    config.clockGHz = l.real(1);
  } else {
    l.fail("unknown keyword `" + key +
           "` (expected a unit name, LOCAL, ATOMIC, L1, L2, MEMORY, ICACHE, "
           "DRAM, BARRIER, CLOCK or STREAM)");
  }
}

} // namespace

void parseTimingConfig(std::string_view text, const std::string &name,
                       TimingConfig &config) {
  std::istringstream in{std::string(text)};
  std::string raw;
  unsigned number = 0;
  // The last L1 and L2 lines: a line-size mismatch is reported at the later.
  unsigned cacheLine = 0;
  while (std::getline(in, raw)) {
    ++number;
    if (auto hash = raw.find('#'); hash != std::string::npos)
      raw.erase(hash);
    Line l{name, number, {}};
    std::istringstream words(raw);
    for (std::string w; words >> w;)
      l.words.push_back(w);
    if (l.words.empty())
      continue;
    applyLine(l, config);
    if (l.words[0] == "L1" || l.words[0] == "L2")
      cacheLine = number;
    // Earlier lines passed these checks, so a failure is this line's value.
    try {
      checkBlocks(config);
    } catch (const TimingConfigError &e) {
      l.fail(e.what());
    }
  }
  try {
    checkLineSizes(config);
  } catch (const TimingConfigError &e) {
    throw TimingConfigError(name +
                            (cacheLine ? ":" + std::to_string(cacheLine) : "") +
                            ": " + e.what());
  }
}

TimingConfig loadTimingConfigFile(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw TimingConfigError(path + ": cannot open the configuration file");
  std::ostringstream text;
  text << in.rdbuf();
  TimingConfig config;
  parseTimingConfig(text.str(), path, config);
  return config;
}

} // namespace trax::timing
