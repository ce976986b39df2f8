#include "trax/timing/TimingMachine.h"

#include "trax/isa/Disassembler.h"
#include "trax/sim/StepInline.h"
#include "trax/timing/EpochPool.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

namespace trax::timing {

namespace {

using sim::DecodedInsn;
using sim::StepResult;
using sim::ThreadState;
using sim::ThreadStatus;

constexpr uint64_t Never = NotYetKnown;
constexpr unsigned RegisterSlots = sim::NumRegisterSlots;
constexpr uint8_t NoUnit = 0xff;
constexpr uint16_t NoFetchSlot = 0xffff;
constexpr uint32_t NoFill = ~0u; // Tp::fillPc when no fill is bringing a word

// What an issue used up for the rest of its cycle: a unit, a fetch slot (or
// none).
struct Filled {
  uint8_t unit = NoUnit;
  uint16_t fetch = NoFetchSlot;
};

// What the issue logic needs to know of each decoded record, computed once.
enum class Kind : uint8_t { Plain, Control, LoadGlobal, StoreGlobal, Clock };

struct TimingInsn {
  uint8_t unit = 0; // isa::Unit
  Kind kind = Kind::Plain;
  bool pooled = true; // competes for the TM's units of its kind
  uint8_t src[3] = {0, 0, 0};
  uint8_t rd = sim::SinkRegister;
  uint32_t latency = 1;
  uint32_t fetchBank = 0; // the instruction-cache bank holding this word
};

// Why a TP did not issue, charged for the cycles until its next attempt.
enum class Stall : uint8_t {
  None,
  Dependence,
  Memory,
  BankConflict,
  Unit,
  Fetch,
  Sync,
  IcacheMiss
};
// A stall's public cause (PcProfile.h) is its value minus one.
static_assert(
    unsigned(Stall::Dependence) - 1 == unsigned(StallCause::Dependence) &&
    unsigned(Stall::Memory) - 1 == unsigned(StallCause::Memory) &&
    unsigned(Stall::BankConflict) - 1 == unsigned(StallCause::BankConflict) &&
    unsigned(Stall::Unit) - 1 == unsigned(StallCause::Unit) &&
    unsigned(Stall::Fetch) - 1 == unsigned(StallCause::Fetch) &&
    unsigned(Stall::Sync) - 1 == unsigned(StallCause::Sync) &&
    unsigned(Stall::IcacheMiss) - 1 == unsigned(StallCause::IcacheMiss) &&
    unsigned(Stall::IcacheMiss) == NumStallCauses);

struct Tp {
  ThreadState *t = nullptr;
  uint32_t pc =
      0; // t->pc, mirrored so that a failed issue attempt does not touch *t
  uint32_t fetchBase =
      0; // this TP's instruction cache's first bank in Tm::fetchUsed
  uint32_t icacheBase = 0; // its first line slot in Tm::icacheLine
  // The word an instruction-cache fill brings this TP and when: the fill hands
  // the word to the TP as well as to the cache, so another TP evicting the line
  // before this one issues cannot make it miss again (that livelocked TPs that
  // share a small cache: each evicted the line the other waited for).
  uint32_t fillPc = NoFill;
  uint64_t fillReady = 0;
  uint64_t stallSince = 0;
  Stall stall = Stall::None;
  uint16_t stallDetail = 0; // producing op or unit
  bool done = false;        // halted or faulted
  uint64_t doneCycle = 0;
  uint64_t ready[RegisterSlots] = {};
  uint16_t producer[RegisterSlots] = {};
};

// What a TP stalled on instruction fetch or a functional unit waits for
// (Tm::waiting).
struct WaitFor {
  enum Kind : uint8_t { None, Fetch, Unit };
  uint16_t fetch = 0; // index into Tm::fetchUsed
  uint8_t unit = 0;
  bool pooled = false;
  Kind kind = None;
};

struct MemRequest {
  uint64_t arrival; // cycle it reaches the L2 (or memory)
  uint64_t issued;  // cycle of the ldg / stg
  uint32_t tm, tp;
  uint32_t seq; // the TM's request number (issue order)
  uint32_t line;
  bool store;
};

struct Waiter {
  uint32_t request; // the TM's request number
  uint32_t tp;
  uint8_t rd;
};

struct SyncRequest {
  uint64_t cycle;
  uint32_t tm, tp;
};

// Cache-line aligned: host threads run neighbouring TMs at the same time.
struct alignas(64) Tm {
  uint32_t index = 0;
  std::vector<Tp> tps;
  // First cycle worth an issue attempt per TP (Never: blocked or done), apart
  // from the rest of the TP's state so the per-cycle scan stays in a few cache
  // lines.
  std::vector<uint64_t> wake;
  std::vector<WaitFor> waiting;
  std::array<uint64_t, NumUnits>
      unitWaiters{};                  // TPs (below 64) waiting for each unit
  std::vector<uint64_t> fetchWaiters; // and for each fetch slot
  // With the wheel: every TP waiting for a unit or a fetch slot. They are
  // candidates in every cycle without being filed again each cycle.
  uint64_t waitingAll = 0;
  // With at most 64 TPs, a timing wheel indexes `wake`: slot[c & 63] holds the
  // TPs waking in cycle c for c in [base, base + 64), `occupied` its non-empty
  // slots, `far` the TPs waking later (farMin the earliest of them). TPs being
  // visited or blocked (Never) are in none.
  bool wheel = false;
  uint64_t base = 0;
  std::array<uint64_t, 64> slot{};
  uint64_t occupied = 0, far = 0, farMin = ~0ull;
  uint64_t nextWake = 0;
  TmStats stats;
  std::vector<PcCounters>
      profile; // per .text word, when a PcProfile is attached
  CacheTags l1;
  std::vector<uint32_t> l1BankLine; // line + 1 read by each bank this cycle
  std::vector<uint8_t> fetchUsed;   // per icache bank, this cycle
  // The fetchUsed entries that are not 0 (reset at the next cycle's start).
  std::vector<uint16_t> fetchTouched;
  uint32_t fetchTouchedCount = 0;
  // Instruction caches with a capacity: per line slot, the line held + 1 (0:
  // empty) and the cycle its fill completes.
  std::vector<uint32_t> icacheLine;
  std::vector<uint64_t> icacheReady;
  std::array<uint32_t, NumUnits> unitUsed{};
  // Shared-resource requests not resolved yet, in issue order (numbered from
  // firstRequest), the registers waiting for them and the sync requests.
  std::vector<MemRequest> requests;
  uint32_t firstRequest = 0, nextRequest = 0;
  std::vector<uint64_t> requestReady; // of the requests being resolved
  std::vector<Waiter> waiters;
  std::vector<SyncRequest> syncs;
  // Every cycle before `reached` is simulated; this round may simulate up to
  // `limit`, which a waited-for request at cycle c lowers to c + lookahead.
  uint64_t reached = 0, limit = 0;
  uint32_t blockedOnOthers = 0; // TPs at a barrier or waiting for a semaphore
  bool hasOutput = false;
  bool faulted = false;
  uint64_t lastDone = 0;
  uint32_t doneCount = 0; // halted or faulted TPs
  explicit Tm(const CacheConfig &c) : l1(c) {}
};

// Files TP p under tm.wake[p] (at or after tm.base) in the wheel; Never files
// it nowhere.
inline void fileWake(Tm &tm, uint32_t p) {
  const uint64_t w = tm.wake[p];
  if (!tm.wheel || w == Never)
    return;
  const uint64_t bit = 1ull << p;
  if (w < tm.base + 64) {
    tm.slot[w & 63] |= bit;
    tm.occupied |= 1ull << (w & 63);
  } else {
    tm.far |= bit;
    tm.farMin = std::min(tm.farMin, w);
  }
}

// Moves the wheel to cycle `now` (no TP wakes before it): far TPs that now fit
// move in.
inline void advanceWheel(Tm &tm, uint64_t now) {
  tm.base = now;
  if (tm.far && tm.farMin < now + 64) {
    uint64_t keep = 0, keepMin = ~0ull;
    for (uint64_t b = tm.far; b; b &= b - 1) {
      const uint32_t p = static_cast<uint32_t>(__builtin_ctzll(b));
      const uint64_t w = tm.wake[p];
      if (w < now + 64) {
        tm.slot[w & 63] |= 1ull << p;
        tm.occupied |= 1ull << (w & 63);
      } else {
        keep |= 1ull << p;
        keepMin = std::min(keepMin, w);
      }
    }
    tm.far = keep;
    tm.farMin = keepMin;
  }
}

// The earliest cycle after `now` at which a filed TP wakes (Never: none).
inline uint64_t nextFiled(const Tm &tm, uint64_t now) {
  uint64_t next = tm.far ? tm.farMin : Never;
  if (tm.occupied) {
    const unsigned shift = static_cast<unsigned>((now + 1) & 63);
    const uint64_t rotated =
        shift ? (tm.occupied >> shift) | (tm.occupied << (64 - shift))
              : tm.occupied;
    next = std::min(next,
                    now + 1 + static_cast<uint64_t>(__builtin_ctzll(rotated)));
  }
  return next;
}

// The timing model's tables that grow with the configuration, for the
// host-memory check that runs before anything is allocated (docs/reliability.md
// "Resource limits").
std::vector<sim::HostMemoryPart> timingTableParts(const sim::ChipConfig &chip,
                                                  const TimingConfig &c) {
  const uint64_t line = sizeof(CacheTags::Line);
  const uint64_t threads = uint64_t(chip.tms) * chip.tps;
  std::vector<sim::HostMemoryPart> parts;
  if (c.l1.enabled)
    parts.push_back({"L1 tags (--tms " + std::to_string(chip.tms) + " x " +
                         std::to_string(c.l1.lines()) +
                         " lines of the configuration's L1)",
                     chip.tms * uint64_t(c.l1.lines()) * line});
  if (c.l2.enabled)
    parts.push_back({"L2 tags (--num-l2s " + std::to_string(chip.numL2s) +
                         " x " + std::to_string(c.l2.lines()) +
                         " lines of the configuration's L2)",
                     chip.numL2s * uint64_t(c.l2.lines()) * line});
  parts.push_back(
      {"timing thread states (" + std::to_string(threads) + " threads)",
       threads * (sizeof(ThreadState) + sizeof(Tp) + sizeof(WaitFor) + 8)});
  return parts;
}

} // namespace

struct TimingMachine::Impl {
  Impl(const sim::Program &program, const sim::ChipConfig &chip,
       const TimingConfig &config, const MemoryImage &image);

  TimingResult run(const sim::OutputSink &sink, const TimingOptions &options);

  // Profiled: the copy that feeds the PcProfile and the observer (when off,
  // the accounting is compiled out).
  template <bool Profiled> void runTm(Tm &tm);
  // Both return what the TP's issue filled for this cycle.
  template <bool Profiled>
  inline Filled attempt(Tm &tm, uint32_t p, uint64_t now);
  template <bool Profiled>
  inline Filled visit(Tm &tm, uint32_t p, uint64_t now);
  // Ends tp's stall at `now`; `row` (may be null) is the profile entry of the
  // instruction it was waiting to issue.
  void charge(Tp &tp, uint64_t now, TmStats &s, PcCounters *row);
  // The serial phase: the requests issued before `horizon` (every TM has
  // simulated every cycle before it), in (cycle, TM, TP, issue) order.
  void resolveMemory(uint64_t horizon);
  void resolveSync(uint64_t horizon, std::optional<sim::FaultReport> &fault);
  void finishThread(Tm &tm, uint32_t p, uint64_t cycle);
  // Every thread's pc and state, for reports that name where all threads are.
  std::vector<sim::ThreadPlace> threadPlaces() const;
  // --max-cycles: the lowest thread that has not finished, and every thread.
  sim::FaultReport cycleLimitReport(uint64_t limit) const;
  sim::FaultReport report(const ThreadState &t, sim::FaultKind kind,
                          uint32_t address, const std::string &detail) const;

  sim::Program program_;
  sim::ChipConfig chip_;
  TimingConfig config_;
  sim::Machine functional_; // owns the memories, the loaded threads and the
                            // decoded program
  sim::ExecContext ctx_;
  std::vector<ThreadState> threads_;
  std::vector<TimingInsn> insns_;
  std::vector<Tm> tms_;
  uint32_t tmsPerL2_ = 1;
  std::vector<CacheTags> l2_;
  std::vector<BankSchedule> l2Banks_;
  std::vector<CacheStats> l2Stats_;
  std::unique_ptr<DramModel> dram_;
  uint64_t atomicFreeAt_ = 0;
  uint64_t atomics_ = 0, atomicQueue_ = 0, barriers_ = 0;
  struct Semaphore {
    bool held = false;
    std::vector<std::pair<uint32_t, uint32_t>>
        waiters; // (tm, tp), first come first served
  };
  std::vector<Semaphore> semaphores_;
  std::vector<std::pair<uint32_t, uint32_t>> atBarrier_;
  uint64_t barrierLastArrival_ = 0;
  uint32_t doneThreads_ = 0;
  uint32_t log2LineWords_ = 4;
  uint32_t fetchesPerBank_ = 1;
  uint32_t lookahead_ = 1;   // TimingConfig::minimumSharedLatency()
  uint32_t icacheLines_ = 0; // per instruction cache; 0: they never miss
  std::array<uint32_t, NumUnits>
      unitCount_{}; // pooled units per TM; unlimited for the others
  std::vector<MemRequest> memoryBatch_; // the serial phase's buffers, reused
  std::vector<SyncRequest> syncBatch_;
  sim::InstructionObserver *observer_ = nullptr; // for this run, may be null
};

TimingMachine::Impl::Impl(const sim::Program &program,
                          const sim::ChipConfig &chip,
                          const TimingConfig &config, const MemoryImage &image)
    : program_(program), chip_(chip), config_(config),
      functional_(program, chip, image, timingTableParts(chip, config)) {
  config_.validate();
  ctx_ = functional_.context();
  const uint32_t n = functional_.numThreads();
  threads_.reserve(n);
  for (uint32_t id = 0; id < n; ++id)
    threads_.push_back(functional_.thread(id));

  const std::vector<DecodedInsn> &code = functional_.decoded();
  insns_.resize(code.size());
  for (size_t k = 0; k < code.size(); ++k) {
    const DecodedInsn &d = code[k];
    TimingInsn &ti = insns_[k];
    ti.fetchBank = static_cast<uint32_t>(k % config_.icache.banks);
    if (d.op >= isa::NumOps)
      continue; // faults when executed
    const isa::InsnInfo &info = isa::info(static_cast<isa::Op>(d.op));
    ti.unit = static_cast<uint8_t>(info.unit);
    ti.latency = config_.units[ti.unit].latency;
    ti.rd = d.rd;
    unsigned s = 0;
    if (info.fields & isa::FieldRs1)
      ti.src[s++] = d.rs1;
    if (info.fields & isa::FieldRs2)
      ti.src[s++] = d.rs2;
    if (info.fields & isa::FieldRs3)
      ti.src[s++] = d.rs3;
    const isa::Unit u = info.unit;
    ti.pooled = u != isa::Unit::LOCAL && u != isa::Unit::GLOBAL &&
                u != isa::Unit::ATOMIC;
    if (info.flags & (isa::F_BRANCH | isa::F_JUMP))
      ti.kind = Kind::Control;
    else if (static_cast<isa::Op>(d.op) == isa::Op::LDG)
      ti.kind = Kind::LoadGlobal;
    else if (static_cast<isa::Op>(d.op) == isa::Op::STG)
      ti.kind = Kind::StoreGlobal;
    else if (static_cast<isa::Op>(d.op) == isa::Op::CLOCK)
      ti.kind = Kind::Clock;
    if (static_cast<isa::Op>(d.op) == isa::Op::JAL ||
        static_cast<isa::Op>(d.op) == isa::Op::JALR)
      ti.kind = Kind::Control;
  }

  fetchesPerBank_ = config_.icache.fetchesPerBank;
  lookahead_ = config_.minimumSharedLatency();
  if (config_.icache.capacityWords)
    icacheLines_ = config_.icache.capacityWords >> config_.icache.log2LineWords;
  for (unsigned u = 0; u < NumUnits; ++u)
    unitCount_[u] = config_.units[u].count;
  log2LineWords_ =
      config_.l1.enabled ? config_.l1.log2LineWords : config_.l2.log2LineWords;
  CacheConfig l1 = config_.l1;
  tms_.reserve(chip.tms);
  for (uint32_t m = 0; m < chip.tms; ++m) {
    Tm &tm = tms_.emplace_back(l1);
    tm.index = m;
    tm.tps.resize(chip.tps);
    tm.wake.assign(chip.tps, 0);
    tm.wheel = chip.tps <= 64;
    if (tm.wheel) {
      tm.slot[0] = chip.tps == 64 ? ~0ull : (1ull << chip.tps) - 1;
      tm.occupied = 1;
    }
    tm.waiting.assign(chip.tps, WaitFor{});
    for (uint32_t p = 0; p < chip.tps; ++p) {
      tm.tps[p].t = &threads_[size_t(m) * chip.tps + p];
      tm.tps[p].pc = tm.tps[p].t->pc;
      tm.tps[p].fetchBase = (p % config_.icache.count) * config_.icache.banks;
      tm.tps[p].icacheBase = (p % config_.icache.count) * icacheLines_;
    }
    tm.l1BankLine.assign(l1.banks, 0);
    tm.fetchUsed.assign(size_t(config_.icache.count) * config_.icache.banks, 0);
    tm.fetchWaiters.assign(tm.fetchUsed.size(), 0);
    tm.fetchTouched.assign(tm.fetchUsed.size(), 0);
    tm.icacheLine.assign(size_t(config_.icache.count) * icacheLines_, 0);
    tm.icacheReady.assign(tm.icacheLine.size(), 0);
  }
  tmsPerL2_ = (chip.tms + chip.numL2s - 1) / chip.numL2s;
  for (uint32_t k = 0; k < chip.numL2s; ++k) {
    l2_.emplace_back(config_.l2);
    l2Banks_.emplace_back(config_.l2.banks);
  }
  l2Stats_.resize(chip.numL2s);
  dram_ = std::make_unique<DramModel>(config_.dram, 4u << log2LineWords_,
                                      config_.clockGHz);
  semaphores_.resize(chip.numGlobals);
}

inline void TimingMachine::Impl::charge(Tp &tp, uint64_t now, TmStats &s,
                                        PcCounters *row) {
  const uint64_t cycles = now - tp.stallSince;
  if (tp.stall == Stall::None)
    return;
  if (row)
    row->stalls[static_cast<unsigned>(tp.stall) - 1] += cycles;
  switch (tp.stall) {
  case Stall::None:
    return;
  case Stall::Dependence:
    s.dependenceStalls[tp.stallDetail] += cycles;
    break;
  case Stall::Memory:
    s.memoryStalls += cycles;
    break;
  case Stall::BankConflict:
    s.bankConflictStalls += cycles;
    break;
  case Stall::Unit:
    s.unitStalls[tp.stallDetail] += cycles;
    break;
  case Stall::Fetch:
    s.fetchStalls += cycles;
    break;
  case Stall::Sync:
    s.syncStalls += cycles;
    break;
  case Stall::IcacheMiss:
    s.icacheMissStalls += cycles;
    break;
  }
  tp.stall = Stall::None;
}

void TimingMachine::Impl::finishThread(Tm &tm, uint32_t p, uint64_t cycle) {
  Tp &tp = tm.tps[p];
  tp.done = true;
  ++tm.doneCount;
  tp.doneCycle = cycle;
  tm.wake[p] = Never;
  tm.lastDone = std::max(tm.lastDone, cycle + 1);
}

// One issue attempt of TP p in cycle `now`: the in-order, single-issue
// pipeline's checks in order (operands, functional unit, instruction fetch, L1
// bank), then execution.
template <bool Profiled>
[[gnu::always_inline]] inline Filled
TimingMachine::Impl::attempt(Tm &tm, uint32_t p, uint64_t now) {
  Tp &tp = tm.tps[p];
  uint64_t &wake = tm.wake[p];
  ThreadState &t = *tp.t;
  TmStats &s = tm.stats;
  const uint32_t pc = tp.pc;
  const TimingInsn &ti = insns_[pc];
  const InstructionCacheConfig &ic = config_.icache;
  uint8_t &fetch = tm.fetchUsed[tp.fetchBase + ti.fetchBank];

  // Fast path for a TP that already waits for a unit or a fetch slot: its
  // operands stay ready, so only those two checks can change; the stall keeps
  // running (charged when it ends).
  Filled filled;
  const bool unitFull =
      ti.pooled && tm.unitUsed[ti.unit] >= unitCount_[ti.unit];
  // A TP stalled on a unit or a fetch slot stays charged to it while it is
  // taken.
  if ((tp.stall == Stall::Unit && unitFull) ||
      (tp.stall == Stall::Fetch && fetch >= ic.fetchesPerBank)) {
    wake = now + 1;
    return filled;
  }
  PcCounters *row = nullptr;
  if constexpr (Profiled)
    if (!tm.profile.empty())
      row = &tm.profile[pc];
  const Stall before = tp.stall;
  charge(tp, now, s, row);

  // Scoreboard: every source, and the destination (no two writes of a register
  // in flight). A TP that waited for a unit or a fetch slot passed it then, and
  // its operands' ready cycles cannot have changed since (only its own issues
  // and the resolution of loads still unresolved, which it did not use, write
  // them).
  if (before != Stall::Unit && before != Stall::Fetch) {
    uint64_t ready = tp.ready[ti.src[0]];
    uint8_t waitReg = ti.src[0];
    for (unsigned k = 1; k < 3; ++k)
      if (tp.ready[ti.src[k]] > ready)
        ready = tp.ready[ti.src[k]], waitReg = ti.src[k];
    if (tp.ready[ti.rd] > ready)
      ready = tp.ready[ti.rd], waitReg = ti.rd;
    if (ready > now) {
      const uint16_t producer = tp.producer[waitReg];
      tp.stall = producer == static_cast<uint16_t>(isa::Op::LDG)
                     ? Stall::Memory
                     : Stall::Dependence;
      tp.stallDetail = producer;
      tp.stallSince = now;
      wake = ready;
      return filled;
    }
  }
  if (unitFull) {
    tp.stall = Stall::Unit;
    tp.stallDetail = ti.unit;
    tp.stallSince = now;
    wake = now + 1;
    return filled;
  }
  if (fetch >= ic.fetchesPerBank) {
    tp.stall = Stall::Fetch;
    tp.stallSince = now;
    wake = now + 1;
    return filled;
  }
  // Instruction cache (when it has a capacity): a word whose line is absent
  // starts a fill of the line; the TP (and any other TP of the cache that
  // needs the line) waits for it.
  bool waitedForOtherFill = false;
  const bool fromFill = icacheLines_ && tp.fillPc == pc && tp.fillReady <= now;
  if (icacheLines_ && !fromFill) {
    const uint32_t iline = pc >> config_.icache.log2LineWords;
    const size_t k = tp.icacheBase + (iline & (icacheLines_ - 1));
    if (tm.icacheLine[k] != iline + 1) {
      tm.icacheLine[k] = iline + 1;
      tm.icacheReady[k] = now + config_.icache.missLatency;
      ++s.icache.misses;
    } else if (tm.icacheReady[k] > now && before != Stall::IcacheMiss) {
      waitedForOtherFill = true;
    }
    if (tm.icacheReady[k] > now) {
      if (waitedForOtherFill)
        ++s.icache.hitUnderMiss;
      tp.stall = Stall::IcacheMiss;
      tp.stallSince = now;
      tp.fillPc = pc;
      tp.fillReady = tm.icacheReady[k];
      wake = tm.icacheReady[k];
      return filled;
    }
  }
  const DecodedInsn &d = ctx_.code[pc];
  uint32_t line = 0;
  if (ti.kind == Kind::LoadGlobal && config_.l1.enabled) {
    line = static_cast<uint32_t>(
        uint64_t(t.regs[d.rs1] + static_cast<uint32_t>(d.imm)) >>
        log2LineWords_);
    uint32_t &bank = tm.l1BankLine[tm.l1.bank(line)];
    if (bank != 0 && bank != line + 1) {
      ++s.l1.bankConflicts;
      tp.stall = Stall::BankConflict;
      tp.stallSince = now;
      wake = now + 1;
      return filled;
    }
    bank = line + 1;
  }

  // Issue.
  if (icacheLines_) {
    ++s.icache.accesses;
    if (!fromFill)
      ++s.icache.hits;
    tp.fillPc = NoFill;
  }
  if (fetch == 0)
    tm.fetchTouched[tm.fetchTouchedCount++] =
        static_cast<uint16_t>(tp.fetchBase + ti.fetchBank);
  if (++fetch == ic.fetchesPerBank)
    filled.fetch = static_cast<uint16_t>(tp.fetchBase + ti.fetchBank);
  if (ti.pooled && ++tm.unitUsed[ti.unit] == unitCount_[ti.unit])
    filled.unit = ti.unit;
  const StepResult r = sim::stepInline<false>(t, ctx_);
  tp.pc = t.pc;
  ++s.issued;
  if constexpr (Profiled) {
    if (row)
      ++row->issued;
    if (observer_)
      observer_->executed(tm.index, t, pc, now);
  }
  if (d.op < isa::NumOps) {
    ++s.byOp[d.op];
    ++s.unitIssues[ti.unit];
  }
  if (!t.output.empty())
    tm.hasOutput = true;
  switch (r) {
  case StepResult::Next:
    break;
  case StepResult::Sync:
    tp.stall = Stall::Sync;
    tp.stallSince = now + 1;
    wake = Never;
    tm.syncs.push_back({now, tm.index, p});
    tm.limit = std::min(tm.limit, now + lookahead_);
    return filled;
  case StepResult::Halt:
    t.status = ThreadStatus::Halted;
    finishThread(tm, p, now);
    return filled;
  default: // a fault, recorded in the thread
    t.status = ThreadStatus::Faulted;
    tm.faulted = true;
    finishThread(tm, p, now);
    return filled;
  }
  if (t.executed >= chip_.maxInstructions) {
    t.status = ThreadStatus::Faulted;
    t.faultKind = sim::FaultKind::InstructionLimit;
    t.faultAddress = 0;
    t.faultDetail =
        "the thread executed " + std::to_string(t.executed) + " instructions";
    tm.faulted = true;
    finishThread(tm, p, now);
    return filled;
  }
  wake = now + 1;
  switch (ti.kind) {
  case Kind::Plain:
    break;
  case Kind::Control:
    if (ti.latency > 1) { // the next fetch waits for the branch to resolve
      wake = now + ti.latency;
      tp.stall = Stall::Dependence;
      tp.stallDetail = d.op;
      tp.stallSince = now + 1;
    }
    break;
  case Kind::Clock:
    t.regs[ti.rd] = static_cast<uint32_t>(now);
    break;
  case Kind::StoreGlobal: {
    const uint32_t storeLine = static_cast<uint32_t>(
        uint64_t(t.regs[d.rs1] + static_cast<uint32_t>(d.imm)) >>
        log2LineWords_);
    ++s.l1.stores;
    tm.requests.push_back({now + (config_.l1.enabled ? config_.l1.latency : 0u),
                           now, tm.index, p, tm.nextRequest++, storeLine,
                           true}); // nobody waits for a store
    break;
  }
  case Kind::LoadGlobal: {
    if (ti.rd == sim::SinkRegister)
      break; // a load into r0 still occupies the bank but nobody waits for it
    tp.producer[ti.rd] = static_cast<uint16_t>(isa::Op::LDG);
    if (!config_.l1.enabled) {
      line = static_cast<uint32_t>(
          uint64_t(t.regs[d.rs1] + static_cast<uint32_t>(d.imm)) >>
          log2LineWords_);
      tm.waiters.push_back({tm.nextRequest, p, ti.rd});
      tm.requests.push_back(
          {now, now, tm.index, p, tm.nextRequest++, line, false});
      tp.ready[ti.rd] = Never;
      tm.limit = std::min(tm.limit, now + lookahead_);
      return filled;
    }
    ++s.l1.accesses;
    CacheTags::Line &slot = tm.l1.slot(line);
    const uint64_t hitReady = now + config_.l1.latency;
    if (CacheTags::holds(slot, line)) {
      if (slot.ready == NotYetKnown) {
        ++s.l1.hitUnderMiss;
        tm.waiters.push_back({slot.request, p, ti.rd});
        tp.ready[ti.rd] = Never;
      } else if (slot.ready > now) {
        ++s.l1.hitUnderMiss;
        tp.ready[ti.rd] = std::max(hitReady, slot.ready);
      } else {
        ++s.l1.hits;
        tp.ready[ti.rd] = hitReady;
      }
    } else {
      ++s.l1.misses;
      const uint32_t id = tm.nextRequest++;
      tm.requests.push_back({hitReady, now, tm.index, p, id, line, false});
      tm.waiters.push_back({id, p, ti.rd});
      CacheTags::fill(slot, line, NotYetKnown, id);
      tp.ready[ti.rd] = Never;
      tm.limit = std::min(tm.limit, now + lookahead_);
    }
    return filled;
  }
  }
  if (ti.rd != sim::SinkRegister) {
    tp.ready[ti.rd] = now + ti.latency;
    tp.producer[ti.rd] = d.op;
  }
  return filled;
}

// One TP's turn in cycle `now`: a TP that waits for a unit or fetch slot that
// is still taken keeps waiting, decided from its compact wait record without
// touching its state; else a full issue attempt. Keeps the wait record and the
// TM's per-unit waiter masks up to date.
template <bool Profiled>
[[gnu::always_inline]] inline Filled
TimingMachine::Impl::visit(Tm &tm, uint32_t p, uint64_t now) {
  WaitFor &w = tm.waiting[p];
  if ((w.kind == WaitFor::Unit && tm.unitUsed[w.unit] >= unitCount_[w.unit]) ||
      (w.kind == WaitFor::Fetch && tm.fetchUsed[w.fetch] >= fetchesPerBank_)) {
    tm.wake[p] = now + 1; // with the wheel it stays in waitingAll instead
    return {};
  }
  const Filled filled = attempt<Profiled>(tm, p, now);
  const Tp &tp = tm.tps[p];
  const uint64_t bit = p < 64 ? 1ull << p : 0;
  if (w.kind == WaitFor::Unit)
    tm.unitWaiters[w.unit] &= ~bit;
  else if (w.kind == WaitFor::Fetch)
    tm.fetchWaiters[w.fetch] &= ~bit;
  if (tp.stall == Stall::Fetch || tp.stall == Stall::Unit) {
    const TimingInsn &ti = insns_[tp.pc];
    w.fetch = static_cast<uint16_t>(tp.fetchBase + ti.fetchBank);
    w.unit = ti.unit;
    w.pooled = ti.pooled;
    w.kind = tp.stall == Stall::Fetch ? WaitFor::Fetch : WaitFor::Unit;
    if (w.kind == WaitFor::Unit)
      tm.unitWaiters[w.unit] |= bit;
    else
      tm.fetchWaiters[w.fetch] |= bit;
    tm.waitingAll |= bit; // (the wheel only) a candidate in every cycle
  } else {
    w.kind = WaitFor::None;
    tm.waitingAll &= ~bit;
    fileWake(tm, p);
  }
  return filled;
}

// Simulates cycles [tm.reached, tm.limit) of one TM (its own requests may
// lower the limit on the way). Only this TM's state is touched.
template <bool Profiled> void TimingMachine::Impl::runTm(Tm &tm) {
  const uint32_t n = static_cast<uint32_t>(tm.tps.size());
  uint64_t now = std::max(tm.reached, tm.nextWake);
  while (now < tm.limit) {
    tm.unitUsed.fill(0);
    for (uint32_t k = 0; k < tm.fetchTouchedCount; ++k)
      tm.fetchUsed[tm.fetchTouched[k]] = 0;
    tm.fetchTouchedCount = 0;
    std::fill(tm.l1BankLine.begin(), tm.l1BankLine.end(), 0);
    uint64_t next = Never;
    // Rotating priority: TP (now mod n) goes first, then the following ones.
    const uint32_t first = static_cast<uint32_t>(now % n);
    if (n <= 64) {
      // The awake TPs as a mask, visited in priority order. Once a unit is full
      // for the cycle, the TPs that wait for it are dropped from the rest of
      // the cycle at once (they stay awake for the next one): a unit-bound TM
      // costs per issue, not per waiting TP.
      advanceWheel(tm, now);
      // The TPs filed for this cycle and those waiting for a unit or a fetch
      // slot (never filed: they are candidates in every cycle).
      const uint64_t awake = tm.slot[now & 63] | tm.waitingAll;
      tm.slot[now & 63] = 0;
      tm.occupied &= ~(1ull << (now & 63));
      uint64_t pending[2] = {awake & (~0ull << first),
                             awake & ((1ull << first) - 1)};
      for (unsigned half = 0; half < 2; ++half) {
        while (pending[half]) {
          const uint32_t p =
              static_cast<uint32_t>(__builtin_ctzll(pending[half]));
          pending[half] &= pending[half] - 1;
          const Filled filled = visit<Profiled>(tm, p, now);
          uint64_t drop = 0;
          if (filled.unit != NoUnit)
            drop |= tm.unitWaiters[filled.unit];
          if (filled.fetch != NoFetchSlot)
            drop |= tm.fetchWaiters[filled.fetch];
          pending[0] &= ~drop; // they stay waiting, for the next cycle
          pending[1] &= ~drop;
        }
      }
      next = tm.waitingAll ? now + 1 : nextFiled(tm, now);
    } else {
      uint32_t p = first;
      for (uint32_t k = 0; k < n; ++k, p = p + 1 == n ? 0 : p + 1) {
        if (tm.wake[p] <= now)
          visit<Profiled>(tm, p, now);
        next = std::min(next, tm.wake[p]);
      }
    }
    now = next;
  }
  tm.nextWake = now;
  tm.reached = tm.limit;
  if (tm.wheel)
    advanceWheel(tm, tm.limit); // the serial phase files wake-ups from here on
}

// The serial phase, part 1: the L1 misses and stores issued before `horizon`
// reach the L2s and DRAM in (cycle, TM, TP, issue) order; every waiting
// register learns when its data arrive. Requests issued later wait for a later
// round: they arrive later than all of these, so the order is the same as
// resolving everything at once.
void TimingMachine::Impl::resolveMemory(uint64_t horizon) {
  std::vector<MemRequest> &all = memoryBatch_;
  all.clear();
  for (Tm &tm : tms_) {
    size_t k = 0;
    while (k < tm.requests.size() && tm.requests[k].issued < horizon)
      ++k;
    all.insert(all.end(), tm.requests.begin(), tm.requests.begin() + k);
    tm.requestReady.assign(k, Never);
  }
  if (all.empty())
    return;
  std::sort(all.begin(), all.end(),
            [](const MemRequest &a, const MemRequest &b) {
              if (a.arrival != b.arrival)
                return a.arrival < b.arrival;
              if (a.tm != b.tm)
                return a.tm < b.tm;
              return a.seq < b.seq;
            });
  const CacheConfig &c2 = config_.l2;
  for (const MemRequest &q : all) {
    const uint32_t l2 = q.tm / tmsPerL2_;
    CacheStats &s2 = l2Stats_[l2];
    if (q.store) {
      uint64_t at = q.arrival;
      if (c2.enabled) {
        ++s2.stores;
        at += c2.latency;
      }
      dram_->write(q.line, at);
      continue;
    }
    uint64_t ready;
    if (c2.enabled) {
      ++s2.accesses;
      CacheTags &tags = l2_[l2];
      const uint64_t serve =
          l2Banks_[l2].serve(tags.bank(q.line), q.line, q.arrival, s2);
      CacheTags::Line &slot = tags.slot(q.line);
      const uint64_t hitReady = serve + c2.latency;
      if (CacheTags::holds(slot, q.line)) {
        if (slot.ready > serve)
          ++s2.hitUnderMiss;
        else
          ++s2.hits;
        ready = std::max(hitReady, slot.ready);
      } else {
        ++s2.misses;
        ready = dram_->read(q.line, hitReady);
        CacheTags::fill(slot, q.line, ready);
      }
    } else {
      ready = dram_->read(q.line, q.arrival);
    }
    Tm &tm = tms_[q.tm];
    // The lookahead makes ready >= the TM's limit; max() only guards it.
    tm.requestReady[q.seq - tm.firstRequest] = std::max(ready, tm.reached);
  }
  for (Tm &tm : tms_) {
    const size_t resolved = tm.requestReady.size();
    if (!resolved)
      continue;
    for (size_t k = 0; k < resolved; ++k) {
      const MemRequest &q = tm.requests[k];
      if (q.store)
        continue;
      CacheTags::Line &slot = tm.l1.slot(q.line);
      if (config_.l1.enabled && CacheTags::holds(slot, q.line) &&
          slot.ready == NotYetKnown && slot.request == q.seq)
        slot.ready = tm.requestReady[k];
    }
    const uint32_t end = tm.firstRequest + static_cast<uint32_t>(resolved);
    size_t kept = 0;
    for (const Waiter &w : tm.waiters) {
      if (w.request - tm.firstRequest >= resolved) { // issued later
        tm.waiters[kept++] = w;
        continue;
      }
      Tp &tp = tm.tps[w.tp];
      const uint64_t ready = tm.requestReady[w.request - tm.firstRequest];
      tp.ready[w.rd] = ready;
      if (tm.wake[w.tp] == Never && !tp.done && tp.stall != Stall::Sync) {
        tm.wake[w.tp] = ready;
        fileWake(tm, w.tp);
        tm.nextWake = std::min(tm.nextWake, ready);
      }
    }
    tm.waiters.resize(kept);
    tm.requests.erase(tm.requests.begin(), tm.requests.begin() + resolved);
    tm.firstRequest = end;
    tm.requestReady.clear();
  }
}

// The serial phase, part 2: atomics, semaphores and barriers in (cycle, TM, TP)
// order, through step()'s resolve mode (the same global-register semantics as
// the functional simulator).
void TimingMachine::Impl::resolveSync(uint64_t horizon,
                                      std::optional<sim::FaultReport> &fault) {
  std::vector<SyncRequest> &all = syncBatch_;
  all.clear();
  for (Tm &tm : tms_) {
    size_t k = 0;
    while (k < tm.syncs.size() && tm.syncs[k].cycle < horizon)
      ++k;
    all.insert(all.end(), tm.syncs.begin(), tm.syncs.begin() + k);
    tm.syncs.erase(tm.syncs.begin(), tm.syncs.begin() + k);
  }
  std::sort(all.begin(), all.end(),
            [](const SyncRequest &a, const SyncRequest &b) {
              return a.cycle != b.cycle ? a.cycle < b.cycle
                     : a.tm != b.tm     ? a.tm < b.tm
                                        : a.tp < b.tp;
            });
  auto resume = [&](uint32_t m, uint32_t p, uint64_t at) {
    Tm &tm = tms_[m];
    tm.tps[p].pc = tm.tps[p].t->pc; // sync resolution moved it
    tm.wake[p] = at;
    fileWake(tm, p);
    tm.nextWake = std::min(tm.nextWake, at);
  };
  const uint32_t lat = config_.atomicLatency;
  for (const SyncRequest &q : all) {
    Tm &tm = tms_[q.tm];
    Tp &tp = tm.tps[q.tp];
    ThreadState &t = *tp.t;
    const DecodedInsn &d = ctx_.code[t.pc];
    const uint64_t serve = std::max(q.cycle, atomicFreeAt_);
    switch (sim::step(t, ctx_, true)) {
    case StepResult::Next: // a global-register operation
      ++atomics_;
      atomicQueue_ += serve - q.cycle;
      atomicFreeAt_ = serve + 1;
      if (d.rd != sim::SinkRegister) {
        tp.ready[d.rd] = serve + lat;
        tp.producer[d.rd] = d.op;
      }
      resume(q.tm, q.tp, serve + lat);
      break;
    case StepResult::BarrierWait:
      t.status = ThreadStatus::BarrierWait;
      ++tm.blockedOnOthers;
      atBarrier_.push_back({q.tm, q.tp});
      barrierLastArrival_ = std::max(barrierLastArrival_, q.cycle);
      break;
    case StepResult::SemAcquire: {
      ++atomics_;
      atomicQueue_ += serve - q.cycle;
      atomicFreeAt_ = serve + 1;
      Semaphore &sem = semaphores_[t.regs[d.rs1]];
      if (!sem.held) {
        sem.held = true;
        ++t.pc;
        resume(q.tm, q.tp, serve + lat);
      } else {
        t.status = ThreadStatus::SemaphoreWait;
        ++tm.blockedOnOthers;
        sem.waiters.push_back({q.tm, q.tp});
      }
      break;
    }
    case StepResult::SemRelease: {
      ++atomics_;
      atomicQueue_ += serve - q.cycle;
      atomicFreeAt_ = serve + 1;
      const uint32_t k = t.regs[d.rs1];
      Semaphore &sem = semaphores_[k];
      if (!sem.held) {
        t.status = ThreadStatus::Faulted;
        finishThread(tm, q.tp, q.cycle);
        ++doneThreads_; // this epoch's count was taken before the serial phase
        if (!fault)
          fault = report(t, sim::FaultKind::SemaphoreNotHeld, k, "");
        break;
      }
      if (!sem.waiters
               .empty()) { // handed over directly, first come first served
        auto [wm, wp] = sem.waiters.front();
        sem.waiters.erase(sem.waiters.begin());
        ThreadState &w = *tms_[wm].tps[wp].t;
        ++w.pc;
        w.status = ThreadStatus::Runnable;
        --tms_[wm].blockedOnOthers;
        resume(wm, wp, serve + lat);
      } else {
        sem.held = false;
      }
      ++t.pc;
      resume(q.tm, q.tp, serve + lat);
      break;
    }
    default: // a fault (bad global register number)
      t.status = ThreadStatus::Faulted;
      finishThread(tm, q.tp, q.cycle);
      ++doneThreads_; // this epoch's count was taken before the serial phase
      if (!fault)
        fault = report(t, t.faultKind, t.faultAddress, t.faultDetail);
      break;
    }
  }
  // A barrier opens when every thread waits at it (docs/isa.md: a thread that
  // has halted never arrives, so then the run ends in a deadlock report).
  if (!atBarrier_.empty() && atBarrier_.size() == threads_.size()) {
    const uint64_t release = barrierLastArrival_ + config_.barrierLatency;
    ++barriers_;
    for (auto [m, p] : atBarrier_) {
      ThreadState &t = *tms_[m].tps[p].t;
      ++t.pc;
      t.status = ThreadStatus::Runnable;
      --tms_[m].blockedOnOthers;
      resume(m, p, release);
    }
    atBarrier_.clear();
    barrierLastArrival_ = 0;
  }
}

sim::FaultReport TimingMachine::Impl::cycleLimitReport(uint64_t limit) const {
  uint32_t running = 0, barrier = 0, sem = 0, halted = 0;
  const ThreadState *first = nullptr;
  for (const ThreadState &t : threads_) {
    barrier += t.status == ThreadStatus::BarrierWait;
    sem += t.status == ThreadStatus::SemaphoreWait;
    halted += t.status == ThreadStatus::Halted;
    if (t.status != ThreadStatus::Halted && t.status != ThreadStatus::Faulted) {
      running += t.status != ThreadStatus::BarrierWait &&
                 t.status != ThreadStatus::SemaphoreWait;
      if (!first)
        first = &t;
    }
  }
  sim::FaultReport r =
      report(first ? *first : threads_.front(), sim::FaultKind::CycleLimit, 0,
             "the run reached cycle " + std::to_string(limit) + ": " +
                 std::to_string(running) + " threads still run, " +
                 std::to_string(barrier) + " wait at a barrier, " +
                 std::to_string(sem) + " wait for a semaphore, " +
                 std::to_string(halted) + " have halted");
  r.threadPlaces = threadPlaces();
  return r;
}

std::vector<sim::ThreadPlace> TimingMachine::Impl::threadPlaces() const {
  std::vector<sim::ThreadPlace> places;
  places.reserve(threads_.size());
  for (const ThreadState &t : threads_)
    places.push_back({t.id, program_.textBase + 4 * t.pc, t.status});
  return places;
}

sim::FaultReport TimingMachine::Impl::report(const ThreadState &t,
                                             sim::FaultKind kind,
                                             uint32_t address,
                                             const std::string &detail) const {
  sim::FaultReport r;
  r.kind = kind;
  r.thread = t.id;
  r.core = t.core;
  r.tp = t.id % chip_.tps;
  r.pc = program_.textBase + 4 * t.pc;
  r.address = address;
  r.instruction = t.pc < program_.text.size()
                      ? isa::disassemble(program_.text[t.pc])
                      : std::string("(past the end of .text)");
  char where[160];
  std::snprintf(where, sizeof where, "thread %u (TM %u, TP %u) at pc 0x%08x `",
                t.id, r.core, r.tp, r.pc);
  char addr[32];
  std::snprintf(addr, sizeof addr, "0x%08x", address);
  std::string what = sim::faultKindName(kind);
  switch (kind) {
  case sim::FaultKind::LocalOutOfRange:
  case sim::FaultKind::LocalMisaligned:
    what += std::string(" at local address ") + addr +
            " (the local store has " + std::to_string(chip_.localStoreSize) +
            " bytes; accesses are naturally aligned)";
    break;
  case sim::FaultKind::GlobalOutOfRange:
    what += std::string(" at word address ") + addr + " (global memory has " +
            std::to_string(chip_.globalWords) + " words)";
    break;
  case sim::FaultKind::StackOverflow:
    what += std::string(": sp = ") + addr;
    break;
  case sim::FaultKind::JumpOutsideText:
    what += std::string(": target ") + addr;
    break;
  case sim::FaultKind::BadGlobalRegister:
  case sim::FaultKind::SemaphoreNotHeld:
    what += ": " + std::to_string(address) + " (--num-globals is " +
            std::to_string(chip_.numGlobals) + ")";
    break;
  default:
    break;
  }
  if (!detail.empty())
    what += "; " + detail;
  r.message = "fault in " + std::string(where) + r.instruction + "`: " + what;
  return r;
}

TimingResult TimingMachine::Impl::run(const sim::OutputSink &sink,
                                      const TimingOptions &options) {
  const auto startTime = std::chrono::steady_clock::now();
  TimingResult result;
  const uint32_t lookahead = config_.minimumSharedLatency();
  unsigned workers = chip_.hostThreads
                         ? chip_.hostThreads
                         : std::max(1u, std::thread::hardware_concurrency());
  workers = std::min<unsigned>(workers, static_cast<unsigned>(tms_.size()));
  EpochPool pool(workers);
  std::vector<uint32_t> active;
  uint64_t rounds = 0;
  observer_ = options.observer;
  const bool profiled = options.profile || options.observer;
  if (options.profile)
    for (Tm &tm : tms_)
      tm.profile.assign(insns_.size(), PcCounters{});
  if (observer_)
    observer_->begin(static_cast<unsigned>(tms_.size()),
                     static_cast<uint32_t>(threads_.size()));
  const std::function<void(uint32_t)> runActive = [&](uint32_t k) {
    if (profiled)
      runTm<true>(tms_[active[k]]);
    else
      runTm<false>(tms_[active[k]]);
  };
  auto lastProgress = startTime;
  bool stopped = false;

  // Rounds (docs/timing.md "Determinism and host threads"): resolve every
  // request issued before the horizon, then let each TM run ahead until it
  // could need the result of one of its own unresolved requests (issued in c:
  // not before c + lookahead), or of another TM's action (a TM with threads at
  // a barrier or a semaphore: horizon + lookahead), or MaxRoundCycles.
  constexpr uint64_t MaxRoundCycles = 256;
  for (;;) {
    // Every request issued before `horizon` is known: a TM has simulated the
    // cycles before `reached`, and one with nothing unresolved and nobody
    // waiting for others issues nothing before its next wake-up.
    uint64_t horizon = Never;
    for (const Tm &tm : tms_) {
      uint64_t known;
      if (!tm.requests.empty() || !tm.syncs.empty())
        known = tm.reached;
      else if (tm.blockedOnOthers)
        known = tm.nextWake == Never ? Never : tm.reached;
      else
        known = std::max(tm.reached, tm.nextWake);
      horizon = std::min(horizon, known);
    }
    if (horizon == Never)
      break; // every thread is done, or waits for something that cannot happen
    std::optional<sim::FaultReport> fault;
    uint32_t done = 0;
    for (const Tm &tm : tms_)
      done += tm.doneCount;
    doneThreads_ = done;
    resolveMemory(horizon);
    resolveSync(horizon, fault);
    if (fault) {
      result.fault = fault;
      break;
    }
    uint32_t finished = 0; // after this resolution
    for (const Tm &tm : tms_)
      finished += tm.doneCount;
    const bool unfinished = finished < threads_.size();
    if (unfinished && options.stopCycle && horizon >= options.stopCycle) {
      stopped = true;
      break;
    }
    if (unfinished && options.maxCycles && horizon >= options.maxCycles) {
      result.fault = cycleLimitReport(options.maxCycles);
      break;
    }
    uint64_t cap = horizon + MaxRoundCycles;
    if (options.stopCycle)
      cap = std::min(cap, options.stopCycle);
    if (options.maxCycles)
      cap = std::min(cap, options.maxCycles);
    active.clear();
    for (Tm &tm : tms_) {
      uint64_t limit = cap;
      for (const MemRequest &q : tm.requests)
        if (!q.store) {
          limit = std::min(limit, q.issued + lookahead);
          break;
        }
      if (!tm.syncs.empty())
        limit = std::min(limit, tm.syncs.front().cycle + lookahead);
      if (tm.blockedOnOthers)
        limit = std::min(limit, horizon + lookahead);
      tm.limit = std::max(limit, tm.reached);
      if (std::max(tm.reached, tm.nextWake) < tm.limit)
        active.push_back(tm.index);
      else
        tm.reached = tm.limit; // nothing happens in it before the limit
    }
    pool.run(static_cast<uint32_t>(active.size()), runActive);
    ++rounds;

    for (Tm &tm : tms_) {
      if (!tm.faulted)
        continue;
      for (Tp &tp : tm.tps)
        if (tp.done && tp.t->status == ThreadStatus::Faulted && !fault)
          fault = report(*tp.t, tp.t->faultKind, tp.t->faultAddress,
                         tp.t->faultDetail);
    }
    for (Tm &tm : tms_) {
      if (!tm.hasOutput)
        continue;
      for (Tp &tp : tm.tps)
        if (!tp.t->output.empty()) {
          sink(tp.t->output);
          tp.t->output.clear();
        }
      tm.hasOutput = false;
    }
    if (fault) {
      result.fault = fault;
      break;
    }
    if (options.progress && (rounds & 1023) == 0) {
      auto now = std::chrono::steady_clock::now();
      if (now - lastProgress > std::chrono::milliseconds(200)) {
        lastProgress = now;
        uint64_t instructions = 0;
        for (const Tm &tm : tms_)
          instructions += tm.stats.issued;
        options.progress(horizon, instructions);
      }
    }
  }
  {
    uint32_t done = 0;
    for (const Tm &tm : tms_)
      done += tm.doneCount;
    doneThreads_ = done;
  }

  uint64_t cycles = 0;
  for (const Tm &tm : tms_)
    cycles = std::max(cycles, tm.lastDone);
  if (result.fault && result.fault->kind == sim::FaultKind::CycleLimit) {
    cycles = std::max(cycles, options.maxCycles);
  } else if (stopped) {
    cycles = std::max(cycles, options.stopCycle);
  } else if (!result.fault && doneThreads_ != threads_.size()) {
    // Nothing can run any more, yet some threads have not halted.
    uint32_t barrier = 0, sem = 0, halted = 0;
    for (const ThreadState &t : threads_) {
      barrier += t.status == ThreadStatus::BarrierWait;
      sem += t.status == ThreadStatus::SemaphoreWait;
      halted += t.status == ThreadStatus::Halted;
    }
    for (const ThreadState &t : threads_)
      if (t.status == ThreadStatus::BarrierWait ||
          t.status == ThreadStatus::SemaphoreWait) {
        result.fault =
            report(t, sim::FaultKind::Deadlock, 0,
                   std::to_string(barrier) + " threads wait at a barrier, " +
                       std::to_string(sem) + " wait for a semaphore, " +
                       std::to_string(halted) +
                       " have halted (a barrier needs every thread)");
        result.fault->threadPlaces = threadPlaces();
        break;
      }
  }
  for (Tm &tm : tms_)
    for (Tp &tp : tm.tps) {
      const uint64_t end =
          tp.done ? std::min(cycles, tp.doneCycle + 1) : cycles;
      if (tp.stall != Stall::None && tp.stallSince <= end)
        charge(tp, end, tm.stats,
               tm.profile.empty() || tp.pc >= tm.profile.size()
                   ? nullptr
                   : &tm.profile[tp.pc]);
      tp.stall = Stall::None;
      if (tp.done)
        tm.stats.haltedCycles += cycles - end;
    }

  if (options.profile) {
    PcProfile &merged = *options.profile;
    merged.pcs.assign(insns_.size(), PcCounters{});
    merged.cycles = cycles;
    for (Tm &tm : tms_) {
      for (size_t k = 0; k < tm.profile.size(); ++k)
        merged.pcs[k] += tm.profile[k];
      tm.profile.clear();
      tm.profile.shrink_to_fit();
    }
  }
  observer_ = nullptr;

  TimingStats &s = result.stats;
  s.cycles = cycles;
  s.tms = chip_.tms;
  s.tps = chip_.tps;
  s.clockGHz = config_.clockGHz;
  s.lineBytes = 4u << log2LineWords_;
  for (const Tm &tm : tms_) {
    s.perTm.push_back(tm.stats);
    s.total += tm.stats;
  }
  s.l2 = l2Stats_;
  s.dram = dram_->channels();
  s.dramFlat = config_.dram.flat;
  s.atomics = atomics_;
  s.atomicQueueCycles = atomicQueue_;
  s.barriers = barriers_;
  s.epochs = rounds;
  s.lookahead = lookahead;
  s.stopped = stopped;
  s.hostThreads = workers;
  s.hostSeconds = std::chrono::duration<double>(
                      std::chrono::steady_clock::now() - startTime)
                      .count();
  return result;
}

TimingMachine::TimingMachine(const sim::Program &program,
                             const sim::ChipConfig &chip,
                             const TimingConfig &config,
                             const MemoryImage &image)
    : impl_(std::make_unique<Impl>(program, chip, config, image)) {}
TimingMachine::~TimingMachine() = default;

TimingResult TimingMachine::run(const sim::OutputSink &sink,
                                const TimingOptions &options) {
  return impl_->run(sink, options);
}
uint32_t TimingMachine::readGlobal(uint32_t address) const {
  return impl_->functional_.readGlobal(address);
}
uint32_t TimingMachine::numThreads() const {
  return static_cast<uint32_t>(impl_->threads_.size());
}
const sim::ThreadState &TimingMachine::thread(uint32_t id) const {
  return impl_->threads_.at(id);
}
uint32_t TimingMachine::globalRegister(uint32_t k) const {
  if (k >= impl_->ctx_.numGlobals)
    throw std::out_of_range("global register " + std::to_string(k));
  return impl_->ctx_.globalRegisters[k];
}

} // namespace trax::timing
