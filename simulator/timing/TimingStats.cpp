#include "trax/timing/TimingStats.h"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <string>

namespace trax::timing {

TmStats &TmStats::operator+=(const TmStats &o) {
  issued += o.issued;
  for (unsigned k = 0; k < isa::NumOps; ++k) {
    byOp[k] += o.byOp[k];
    dependenceStalls[k] += o.dependenceStalls[k];
  }
  for (unsigned u = 0; u < NumUnits; ++u) {
    unitStalls[u] += o.unitStalls[u];
    unitIssues[u] += o.unitIssues[u];
  }
  memoryStalls += o.memoryStalls;
  bankConflictStalls += o.bankConflictStalls;
  fetchStalls += o.fetchStalls;
  syncStalls += o.syncStalls;
  icacheMissStalls += o.icacheMissStalls;
  haltedCycles += o.haltedCycles;
  l1 += o.l1;
  icache += o.icache;
  return *this;
}

uint64_t TmStats::stallCycles() const {
  uint64_t s = memoryStalls + bankConflictStalls + fetchStalls + syncStalls +
               icacheMissStalls;
  for (uint64_t v : dependenceStalls)
    s += v;
  for (uint64_t v : unitStalls)
    s += v;
  return s;
}

namespace {

double gbps(double bytes, const TimingStats &s) {
  return s.cycles ? bytes / s.seconds() / 1e9 : 0;
}
uint64_t dramReads(const TimingStats &s) {
  uint64_t r = 0;
  for (const DramChannelStats &c : s.dram)
    r += c.reads;
  return r;
}
double ratio(double a, double b) { return b ? a / b : 0; }

// Area (mm^2) and energy (J) per block from the configuration's area and power
// columns (docs/timing.md "Area and energy"): a unit's area counts once per
// unit per TM; its energy is power x one cycle per issue (an access, for the
// caches); DRAM has no area on the chip and its energy per line access.
struct Block {
  std::string name;
  double areaMm2 = 0, energyJ = 0;
};
std::vector<Block> areaEnergy(const TimingStats &s, const TimingConfig &c) {
  std::vector<Block> blocks;
  const double cycleSeconds = 1e-9 / s.clockGHz;
  for (unsigned u = 0; u < NumUnits; ++u) {
    const UnitConfig &uc = c.units[u];
    if (uc.areaUm2 == 0 && uc.powerMw == 0)
      continue;
    blocks.push_back(
        {isa::unitName(static_cast<isa::Unit>(u)),
         uc.areaUm2 * 1e-6 * uc.count * s.tms,
         uc.powerMw * 1e-3 * cycleSeconds * double(s.total.unitIssues[u])});
  }
  uint64_t l2Accesses = 0;
  for (const CacheStats &l2 : s.l2)
    l2Accesses += l2.accesses + l2.stores;
  if (c.l1.enabled && (c.l1.areaUm2 || c.l1.powerMw))
    blocks.push_back({"L1", c.l1.areaUm2 * 1e-6 * s.tms,
                      c.l1.powerMw * 1e-3 * cycleSeconds *
                          double(s.total.l1.accesses + s.total.l1.stores)});
  if (c.l2.enabled && (c.l2.areaUm2 || c.l2.powerMw))
    blocks.push_back({"L2", c.l2.areaUm2 * 1e-6 * double(s.l2.size()),
                      c.l2.powerMw * 1e-3 * cycleSeconds * double(l2Accesses)});
  uint64_t dramAccesses = 0;
  for (const DramChannelStats &ch : s.dram)
    dramAccesses += ch.reads + ch.writes;
  if (c.dram.energyNjPerAccess)
    blocks.push_back(
        {"DRAM", 0, c.dram.energyNjPerAccess * 1e-9 * double(dramAccesses)});
  return blocks;
}

} // namespace

double TimingStats::registerFromL1GBps() const {
  return gbps(4.0 * double(total.byOp[static_cast<unsigned>(isa::Op::LDG)]),
              *this);
}
double TimingStats::l1FromL2GBps() const {
  uint64_t lines = 0;
  for (const CacheStats &c : l2)
    lines += c.accesses;
  return gbps(double(lines) * lineBytes, *this);
}
double TimingStats::l2FromDramGBps() const {
  return gbps(double(dramReads(*this)) * lineBytes, *this);
}

std::string timingSummary(const TimingStats &s, const TimingConfig &config) {
  std::string out;
  char buf[256];
  auto line = [&](const char *fmt, auto... args) {
    std::snprintf(buf, sizeof buf, fmt, args...);
    out += buf;
  };
  const double threadCycles = double(s.cycles) * s.tms * s.tps;
  line("timing: %llu cycles, %.6f ms at %.3g GHz, %.2f frames/s%s\n",
       (unsigned long long)s.cycles, s.seconds() * 1e3, s.clockGHz,
       s.framesPerSecond(), s.stopped ? " (stopped at --stop-cycle)" : "");
  line("timing: %llu instructions, IPC %.3f per chip, %.3f per TM, issue rate "
       "%.1f%% of TP "
       "cycles\n",
       (unsigned long long)s.total.issued, ratio(s.total.issued, s.cycles),
       ratio(s.total.issued, double(s.cycles) * s.tms),
       100 * ratio(s.total.issued, threadCycles));
  if (s.perTm.size() > 1) {
    const auto [low, high] = std::minmax_element(
        s.perTm.begin(), s.perTm.end(),
        [](const TmStats &a, const TmStats &b) { return a.issued < b.issued; });
    line("timing: IPC per TM from %.3f (TM %zu) to %.3f (TM %zu); every TM "
         "in --stats\n",
         ratio(low->issued, s.cycles), size_t(low - s.perTm.begin()),
         ratio(high->issued, s.cycles), size_t(high - s.perTm.begin()));
  }
  uint64_t dep = 0;
  for (uint64_t v : s.total.dependenceStalls)
    dep += v;
  uint64_t unit = 0;
  for (uint64_t v : s.total.unitStalls)
    unit += v;
  line("timing: thread-cycles: %.1f%% issued, %.1f%% data dependence, %.1f%% "
       "memory, %.1f%% "
       "functional units, %.1f%% instruction fetch, %.1f%% instruction-cache "
       "misses, %.1f%% L1 bank conflicts, %.1f%% sync, %.1f%% halted\n",
       100 * ratio(s.total.issued, threadCycles),
       100 * ratio(dep, threadCycles),
       100 * ratio(s.total.memoryStalls, threadCycles),
       100 * ratio(unit, threadCycles),
       100 * ratio(s.total.fetchStalls, threadCycles),
       100 * ratio(s.total.icacheMissStalls, threadCycles),
       100 * ratio(s.total.bankConflictStalls, threadCycles),
       100 * ratio(s.total.syncStalls, threadCycles),
       100 * ratio(s.total.haltedCycles, threadCycles));
  // Every producer that cost dependence stalls, the costliest first.
  std::vector<unsigned> ops(isa::NumOps);
  std::iota(ops.begin(), ops.end(), 0u);
  std::sort(ops.begin(), ops.end(), [&](unsigned a, unsigned b) {
    return s.total.dependenceStalls[a] > s.total.dependenceStalls[b];
  });
  out += "timing: dependence stalls by producer:";
  for (unsigned k = 0; k < ops.size() && s.total.dependenceStalls[ops[k]];
       ++k) {
    line(" %s %llu", isa::info(static_cast<isa::Op>(ops[k])).mnemonic,
         (unsigned long long)s.total.dependenceStalls[ops[k]]);
  }
  out += "\ntiming: functional-unit stalls by unit:";
  for (unsigned u = 0; u < NumUnits; ++u)
    if (s.total.unitStalls[u])
      line(" %s %llu", isa::unitName(static_cast<isa::Unit>(u)),
           (unsigned long long)s.total.unitStalls[u]);
  out += "\ntiming: instruction mix:";
  std::sort(ops.begin(), ops.end(), [&](unsigned a, unsigned b) {
    return s.total.byOp[a] != s.total.byOp[b]
               ? s.total.byOp[a] > s.total.byOp[b]
               : a < b;
  });
  for (unsigned k : ops)
    if (s.total.byOp[k])
      line(" %s %llu", isa::info(static_cast<isa::Op>(k)).mnemonic,
           (unsigned long long)s.total.byOp[k]);
  out += "\ntiming: unit utilisation:";
  for (unsigned u = 0; u < NumUnits; ++u) {
    auto unitKind = static_cast<isa::Unit>(u);
    if (unitKind == isa::Unit::LOCAL || unitKind == isa::Unit::GLOBAL ||
        unitKind == isa::Unit::ATOMIC || unitKind == isa::Unit::DEBUG)
      continue;
    line(" %s %.1f%%", isa::unitName(unitKind),
         100 * ratio(s.total.unitIssues[u],
                     double(s.cycles) * s.tms * config.units[u].count));
  }
  out += "\n";
  const CacheStats &l1 = s.total.l1;
  line("timing: L1: %llu accesses, %.1f%% hits, %llu hit under miss, %llu "
       "misses, %llu bank "
       "conflicts, %llu stores\n",
       (unsigned long long)l1.accesses, 100 * ratio(l1.hits, l1.accesses),
       (unsigned long long)l1.hitUnderMiss, (unsigned long long)l1.misses,
       (unsigned long long)l1.bankConflicts, (unsigned long long)l1.stores);
  const CacheStats &ic = s.total.icache;
  if (config.icache.capacityWords)
    line("timing: instruction caches: %llu fetches, %.1f%% hits, %llu hit "
         "under miss, %llu misses (%u words each, %u-word lines, %u-cycle "
         "fills)\n",
         (unsigned long long)ic.accesses, 100 * ratio(ic.hits, ic.accesses),
         (unsigned long long)ic.hitUnderMiss, (unsigned long long)ic.misses,
         config.icache.capacityWords, 1u << config.icache.log2LineWords,
         config.icache.missLatency);
  for (size_t k = 0; k < s.l2.size(); ++k) {
    const CacheStats &c = s.l2[k];
    line("timing: L2 %zu: %llu accesses, %.1f%% hits, %llu hit under miss, "
         "%llu misses, %llu "
         "bank conflicts, %llu stores\n",
         k, (unsigned long long)c.accesses, 100 * ratio(c.hits, c.accesses),
         (unsigned long long)c.hitUnderMiss, (unsigned long long)c.misses,
         (unsigned long long)c.bankConflicts, (unsigned long long)c.stores);
  }
  uint64_t reads = 0, writes = 0, hits = 0, rowAccesses = 0, latency = 0;
  for (const DramChannelStats &c : s.dram) {
    reads += c.reads;
    writes += c.writes;
    hits += c.rowHits;
    rowAccesses += c.rowHits + c.rowEmpty + c.rowConflicts;
    latency += c.readLatencySum;
  }
  line("timing: DRAM (%s): %llu reads, %llu writes, average read latency %.1f "
       "cycles, row-buffer "
       "hit rate %.1f%%\n",
       s.dramFlat ? "flat latency" : "channels/banks/rows",
       (unsigned long long)reads, (unsigned long long)writes,
       ratio(latency, reads), 100 * ratio(hits, rowAccesses));
  for (size_t k = 0; k < s.dram.size() && !s.dramFlat; ++k) {
    const DramChannelStats &c = s.dram[k];
    line("timing: DRAM channel %zu: %llu reads, %llu writes, row hits %llu, "
         "closed %llu, conflicts %llu, average read latency %.1f cycles, bus "
         "%.1f%% busy\n",
         k, (unsigned long long)c.reads, (unsigned long long)c.writes,
         (unsigned long long)c.rowHits, (unsigned long long)c.rowEmpty,
         (unsigned long long)c.rowConflicts, ratio(c.readLatencySum, c.reads),
         100 * ratio(c.busyCycles, s.cycles));
  }
  line("timing: bandwidth: register<-L1 %.3g GB/s, L1<-L2 %.3g GB/s, L2<-DRAM "
       "%.3g GB/s\n",
       s.registerFromL1GBps(), s.l1FromL2GBps(), s.l2FromDramGBps());
  line("timing: atomics %llu (%llu cycles queued), barriers %llu\n",
       (unsigned long long)s.atomics, (unsigned long long)s.atomicQueueCycles,
       (unsigned long long)s.barriers);
  const std::vector<Block> blocks = areaEnergy(s, config);
  if (!blocks.empty()) {
    double area = 0, energy = 0;
    out += "timing: area mm2 / energy J:";
    for (const Block &b : blocks) {
      line(" %s %.3f/%.3g", b.name.c_str(), b.areaMm2, b.energyJ);
      area += b.areaMm2;
      energy += b.energyJ;
    }
    line("; total %.3f mm2, %.3g J, %.3g W\n", area, energy,
         s.cycles ? energy / s.seconds() : 0);
  }
  line("timing: host: %.3f s, %.2f M instructions/s, %u threads, %llu rounds "
       "(lookahead %u cycles)\n",
       s.hostSeconds, ratio(s.total.issued, s.hostSeconds) / 1e6, s.hostThreads,
       (unsigned long long)s.epochs, s.lookahead);
  return out;
}

namespace {

nlohmann::json cacheJson(const CacheStats &c) {
  return {{"accesses", c.accesses},
          {"hits", c.hits},
          {"hit_under_miss", c.hitUnderMiss},
          {"misses", c.misses},
          {"bank_conflicts", c.bankConflicts},
          {"stores", c.stores},
          {"hit_rate", ratio(c.hits, c.accesses)}};
}

nlohmann::json tmJson(const TmStats &t, const TimingStats &s,
                      const TimingConfig &config, uint32_t tmCount) {
  nlohmann::json j;
  j["issued"] = t.issued;
  j["ipc"] = ratio(t.issued, s.cycles);
  // Issues over TP-cycles of the TMs counted in `t` (all of them for the chip).
  j["issue_rate"] = ratio(t.issued, double(s.cycles) * s.tps * tmCount);
  nlohmann::json dep = nlohmann::json::object(), mix = nlohmann::json::object();
  for (unsigned k = 0; k < isa::NumOps; ++k) {
    const char *m = isa::info(static_cast<isa::Op>(k)).mnemonic;
    if (t.dependenceStalls[k])
      dep[m] = t.dependenceStalls[k];
    if (t.byOp[k])
      mix[m] = t.byOp[k];
  }
  nlohmann::json units = nlohmann::json::object(),
                 unitStalls = nlohmann::json::object();
  for (unsigned u = 0; u < NumUnits; ++u) {
    const char *name = isa::unitName(static_cast<isa::Unit>(u));
    units[name] = {{"issues", t.unitIssues[u]},
                   {"utilisation",
                    ratio(t.unitIssues[u],
                          double(s.cycles) * config.units[u].count * tmCount)}};
    if (t.unitStalls[u])
      unitStalls[name] = t.unitStalls[u];
  }
  j["instruction_mix"] = mix;
  j["stall_cycles"] = {{"data_dependence_by_producer", dep},
                       {"memory", t.memoryStalls},
                       {"l1_bank_conflict", t.bankConflictStalls},
                       {"functional_unit_by_unit", unitStalls},
                       {"instruction_fetch", t.fetchStalls},
                       {"icache_miss", t.icacheMissStalls},
                       {"sync", t.syncStalls},
                       {"halted", t.haltedCycles}};
  j["units"] = units;
  j["l1"] = cacheJson(t.l1);
  j["icache"] = cacheJson(t.icache);
  return j;
}

} // namespace

nlohmann::json timingStatsJson(const TimingStats &s,
                               const TimingConfig &config) {
  nlohmann::json j;
  j["mode"] = "timing";
  j["cycles"] = s.cycles;
  j["clock_ghz"] = s.clockGHz;
  j["frame_seconds"] = s.seconds();
  j["frames_per_second"] = s.framesPerSecond();
  j["stopped"] = s.stopped;
  j["tms"] = s.tms;
  j["tps"] = s.tps;
  j["instructions"] = s.total.issued;
  j["chip"] = tmJson(s.total, s, config, s.tms);
  j["chip"]["ipc_per_tm"] = ratio(s.total.issued, double(s.cycles) * s.tms);
  nlohmann::json perTm = nlohmann::json::array();
  for (const TmStats &t : s.perTm)
    perTm.push_back(
        {{"issued", t.issued},
         {"ipc", ratio(t.issued, s.cycles)},
         {"issue_rate", ratio(t.issued, double(s.cycles) * s.tps)}});
  j["per_tm"] = perTm;
  nlohmann::json l2 = nlohmann::json::array();
  for (const CacheStats &c : s.l2)
    l2.push_back(cacheJson(c));
  j["l2"] = l2;
  nlohmann::json dram = nlohmann::json::array();
  for (const DramChannelStats &c : s.dram)
    dram.push_back({{"reads", c.reads},
                    {"writes", c.writes},
                    {"row_hits", c.rowHits},
                    {"row_empty", c.rowEmpty},
                    {"row_conflicts", c.rowConflicts},
                    {"average_read_latency", ratio(c.readLatencySum, c.reads)},
                    {"bus_utilisation", ratio(c.busyCycles, s.cycles)}});
  j["dram"] = {{"model", s.dramFlat ? "flat" : "banked"}, {"channels", dram}};
  j["bandwidth_gbps"] = {{"register_from_l1", s.registerFromL1GBps()},
                         {"l1_from_l2", s.l1FromL2GBps()},
                         {"l2_from_dram", s.l2FromDramGBps()}};
  j["atomics"] = {{"operations", s.atomics},
                  {"queued_cycles", s.atomicQueueCycles}};
  j["barriers"] = s.barriers;
  nlohmann::json blocks = nlohmann::json::object();
  for (const Block &b : areaEnergy(s, config))
    blocks[b.name] = {{"area_mm2", b.areaMm2}, {"energy_j", b.energyJ}};
  j["area_energy"] = blocks;
  j["host"] = {
      {"seconds", s.hostSeconds},
      {"threads", s.hostThreads},
      {"epochs", s.epochs},
      {"lookahead_cycles", s.lookahead},
      {"instructions_per_second", ratio(s.total.issued, s.hostSeconds)}};
  return j;
}

} // namespace trax::timing
