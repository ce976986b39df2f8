#include "trax/sim/Machine.h"

#include "trax/isa/Disassembler.h"

#include <algorithm>
#include <atomic>
#include <barrier>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <sys/mman.h>
#include <thread>

namespace trax::sim {

// An anonymous, lazily committed mapping: only touched pages cost memory.
struct Machine::Mapping {
  void *base = nullptr;
  size_t bytes = 0;
  explicit Mapping(size_t n) : bytes(n) {
    base = mmap(nullptr, n, PROT_READ | PROT_WRITE,
                MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (base == MAP_FAILED)
      throw ConfigError("cannot map " + std::to_string(n) +
                        " bytes of simulated memory");
  }
  ~Mapping() { munmap(base, bytes); }
};

namespace {

std::string hex8(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

// A deadlock report names where every thread stands (trax-sim groups them by place).
FaultReport withThreadPlaces(const std::vector<ThreadState> &threads, uint32_t textBase,
                             FaultReport r) {
  r.threadPlaces.reserve(threads.size());
  for (const ThreadState &t : threads)
    r.threadPlaces.push_back({t.id, textBase + 4 * t.pc, t.status});
  return r;
}

} // namespace

std::vector<DecodedInsn> decodeProgram(const Program &program, bool fma) {
  const uint32_t n = static_cast<uint32_t>(program.text.size());
  std::vector<DecodedInsn> code(n + 1);
  code[n].op = code[n].handlerIndex = OpEndOfText;
  for (uint32_t k = 0; k < n; ++k) {
    DecodedInsn &d = code[k];
    auto f = isa::decode(program.text[k]);
    if (!f) {
      d.op = d.handlerIndex = OpIllegal;
      continue;
    }
    const isa::InsnInfo &info = isa::info(f->op);
    if (info.feature == isa::Feature::FMA && !fma) {
      d.op = d.handlerIndex = OpNoFeature;
      d.aux = static_cast<uint32_t>(f->op);
      continue;
    }
    d.op = static_cast<uint16_t>(f->op);
    d.rd = f->rd == 0 ? SinkRegister : f->rd;
    d.rs1 = f->rs1;
    d.rs2 = f->rs2;
    d.rs3 = f->rs3;
    d.imm = f->imm;
    d.handlerIndex = d.op;
    if ((info.fields & isa::FieldRd) && f->rd == 2)
      d.handlerIndex = static_cast<uint16_t>(d.op + NumDecodedOps);
    if (info.flags & isa::F_BRANCH || f->op == isa::Op::JAL) {
      int64_t target = int64_t(k) + f->imm;
      if (target < 0 || target >= n) {
        DecodedInsn bad;
        bad.op = bad.handlerIndex = OpBadTarget;
        bad.imm = static_cast<int32_t>(k);
        bad.aux = program.textBase + 4u * static_cast<uint32_t>(target);
        d.imm = static_cast<int32_t>(code.size() - k);
        code.push_back(bad);
      }
    }
  }
  linkHandlers(code.data(), code.size());
  return code;
}

void addFrameBuffer(MemoryImage &image, uint32_t width, uint32_t height, uint32_t numTms,
                    uint64_t globalWords) {
  image.setSlot(TRAX_XRES, width);
  image.setSlotFloat(TRAX_INV_XRES, 1.0f / static_cast<float>(width));
  image.setSlotFloat(TRAX_F_XRES, static_cast<float>(width));
  image.setSlot(TRAX_YRES, height);
  image.setSlotFloat(TRAX_INV_YRES, 1.0f / static_cast<float>(height));
  image.setSlotFloat(TRAX_F_YRES, static_cast<float>(height));
  image.setSlot(TRAX_NUM_TMS, numTms);
  uint64_t words = uint64_t(width) * height * 3;
  if (words > 0x40000000ull)
    throw ConfigError("frame buffer of " + std::to_string(width) + " x " +
                      std::to_string(height) + " is too large");
  if (image.size() + words > globalWords)
    throw ConfigError("frame buffer of " + std::to_string(width) + " x " + std::to_string(height) +
                      " (" + std::to_string(words) + " words) does not fit global memory of " +
                      std::to_string(globalWords) + " words (--mem-size)");
  image.setSlot(TRAX_START_FB,
                image.allocate("frame buffer", static_cast<uint32_t>(words)));
}

void finishImage(MemoryImage &image, uint64_t globalWords) {
  // The scene loader sets both itself (its free-memory queue words follow
  // END_MEMORY).
  if (image.slot(TRAX_END_MEMORY) != 0)
    return;
  image.setSlot(TRAX_END_MEMORY, image.size());
  image.setSlot(TRAX_MEM_SIZE, static_cast<uint32_t>(std::min<uint64_t>(
                                   globalWords, 0xffffffffu)));
}

Machine::Machine(const Program &program, const ChipConfig &config,
                 const MemoryImage &image, const std::vector<HostMemoryPart> &modelParts)
    : program_(program), config_(config) {
  const ChipConfig &c = config_;
  if (c.tms == 0 || c.tps == 0)
    throw ConfigError("--tms and --tps must be at least 1");
  if (uint64_t(c.tms) * c.tps > 65536)
    throw ConfigError("at most 65536 threads (--tms x --tps)");
  if (c.numL2s == 0 || c.numL2s > c.tms)
    throw ConfigError("--num-l2s must be between 1 and --tms");
  if (c.numGlobals == 0 || c.numGlobals > 65536)
    throw ConfigError("--num-globals must be between 1 and 65536");
  if (c.localStoreSize % 16 || c.localStoreSize < 1024 ||
      c.localStoreSize > (1u << 30))
    throw ConfigError("--local-store-size must be a multiple of 16 between "
                      "1024 and 2^30 bytes");
  if (uint64_t(c.tms) * c.tps * c.localStoreSize > (uint64_t(64) << 30))
    throw ConfigError(
        "the local stores of all threads would exceed 64 GiB (--tms x --tps x "
        "--local-store-size)");
  if (program.dataEnd + 64 > c.localStoreSize)
    throw ConfigError(
        program.name + ": the program's data (up to local address " +
        std::to_string(program.dataEnd) +
        ") leaves no stack in a local store of " +
        std::to_string(c.localStoreSize) + " bytes (--local-store-size)");
  if ((program.flags & EF_TRAX_FMA) && !c.fma)
    throw ConfigError(
        program.name +
        ": the program uses fused multiply-add (e_flags fma); run with --fma");
  if (c.globalWords < image.size() || c.globalWords > (1ull << 32))
    throw ConfigError("global memory of " + std::to_string(c.globalWords) +
                      " words cannot hold the " + std::to_string(image.size()) +
                      "-word memory image (or exceeds 2^32 words)");
  if (c.quantum == 0)
    throw ConfigError("the quantum must be at least 1");
  std::vector<HostMemoryPart> parts = chipMemoryParts(c);
  parts.insert(parts.end(), modelParts.begin(), modelParts.end());
  checkHostMemory(c, parts);

  code_ = decodeProgram(program, c.fma);
  globalMemory_ = std::make_unique<Mapping>(c.globalWords * 4);
  std::memcpy(globalMemory_->base, image.words().data(), image.size() * 4ull);
  const uint32_t n = c.tms * c.tps;
  localStores_ = std::make_unique<Mapping>(size_t(n) * c.localStoreSize);
  globals_.assign(c.numGlobals, 0);
  semaphores_.resize(c.numGlobals);
  const uint32_t tmsPerL2 = (c.tms + c.numL2s - 1) / c.numL2s;
  threads_.resize(n);
  for (uint32_t id = 0; id < n; ++id) {
    ThreadState &t = threads_[id];
    t.id = id;
    t.core = id / c.tps;
    t.l2 = t.core / tmsPerL2;
    t.randState = seedRandom(c.seed, id);
    t.local = static_cast<uint8_t *>(localStores_->base) +
              size_t(id) * c.localStoreSize;
    for (const DataSegment &d : program.data) {
      if (uint64_t(d.vaddr) + d.memSize > c.localStoreSize)
        throw ConfigError(program.name + ": data segment at local address " +
                          hex8(d.vaddr) + " does not fit a local store of " +
                          std::to_string(c.localStoreSize) + " bytes");
      if (!d.bytes.empty()) // a bss-only segment has no bytes (and no data pointer)
        std::memcpy(t.local + d.vaddr, d.bytes.data(), d.bytes.size());
    }
    t.regs[2] = c.localStoreSize;
    t.pc = (program.entry - program.textBase) / 4;
  }
  ctx_.code = code_.data();
  ctx_.textWords = static_cast<uint32_t>(program.text.size());
  ctx_.textBase = program.textBase;
  ctx_.localStoreSize = c.localStoreSize;
  ctx_.dataEnd = program.dataEnd;
  ctx_.globalMemory = static_cast<uint32_t *>(globalMemory_->base);
  ctx_.globalWords = c.globalWords;
  ctx_.globalRegisters = globals_.data();
  ctx_.numGlobals = c.numGlobals;
}

Machine::~Machine() = default;

uint32_t Machine::readGlobal(uint32_t address) const {
  return std::atomic_ref<uint32_t>(ctx_.globalMemory[address])
      .load(std::memory_order_relaxed);
}

FaultReport Machine::report(const ThreadState &t, FaultKind kind,
                            uint32_t address, const std::string &detail) const {
  FaultReport r;
  r.kind = kind;
  r.thread = t.id;
  r.core = t.core;
  r.tp = t.id % config_.tps;
  r.pc = program_.textBase + 4 * t.pc;
  r.address = address;
  if (t.pc < program_.text.size())
    r.instruction = isa::disassemble(program_.text[t.pc]);
  else
    r.instruction = "(past the end of .text)";
  std::string where = "thread " + std::to_string(t.id) + " (TM " +
                      std::to_string(r.core) + ", TP " + std::to_string(r.tp) +
                      ") at pc " + hex8(r.pc) + " `" + r.instruction + "`";
  std::string what = faultKindName(kind);
  switch (kind) {
  case FaultKind::LocalOutOfRange:
  case FaultKind::LocalMisaligned:
    what += " at local address " + hex8(address) + " (valid: [0x100, " +
            hex8(config_.localStoreSize) + "), naturally aligned)";
    break;
  case FaultKind::GlobalOutOfRange:
    what += " at word address " + hex8(address) + " (global memory has " +
            std::to_string(config_.globalWords) + " words)";
    break;
  case FaultKind::StackOverflow:
    what += ": sp = " + hex8(address) + " left [" + hex8(program_.dataEnd) +
            ", " + hex8(config_.localStoreSize) + "] (the data ends at " +
            hex8(program_.dataEnd) + "; raise --local-store-size?)";
    break;
  case FaultKind::JumpOutsideText:
    what += ": target " + hex8(address) + " (.text is [" +
            hex8(program_.textBase) + ", " +
            hex8(program_.textBase +
                 4 * static_cast<uint32_t>(program_.text.size())) +
            "))";
    break;
  case FaultKind::IllegalInstruction:
    what += ": word " + (t.pc < program_.text.size() ? hex8(program_.text[t.pc])
                                                     : std::string("?"));
    break;
  case FaultKind::BadGlobalRegister:
    what += ": " + std::to_string(address) + " (--num-globals is " +
            std::to_string(config_.numGlobals) + ")";
    break;
  case FaultKind::SemaphoreNotHeld:
    what += ": semaphore " + std::to_string(address);
    break;
  case FaultKind::PrintError:
    break;
  default:
    break;
  }
  if (!detail.empty())
    what += "; " + detail;
  r.message = "fault in " + where + ": " + what;
  return r;
}

// Serial part of a round, in thread-id order: sync operations, barrier release,
// deadlock.
std::optional<FaultReport> Machine::resolveRound() {
  std::optional<FaultReport> fault;
  for (ThreadState &t : threads_) {
    if (t.status != ThreadStatus::SyncPending)
      continue;
    const DecodedInsn &insn = code_[t.pc];
    switch (step(t, ctx_, true)) {
    case StepResult::Next:
      t.status = ThreadStatus::Runnable;
      break;
    case StepResult::BarrierWait:
      t.status = ThreadStatus::BarrierWait;
      break;
    case StepResult::SemAcquire: {
      Semaphore &s = semaphores_[t.regs[insn.rs1]];
      if (!s.held) {
        s.held = true;
        ++t.pc;
        t.status = ThreadStatus::Runnable;
      } else {
        s.waiters.push_back(t.id);
        t.status = ThreadStatus::SemaphoreWait;
      }
      break;
    }
    case StepResult::SemRelease: {
      uint32_t k = t.regs[insn.rs1];
      Semaphore &s = semaphores_[k];
      if (!s.held) {
        t.status = ThreadStatus::Faulted;
        if (!fault)
          fault = report(t, FaultKind::SemaphoreNotHeld, k, "");
        break;
      }
      if (!s.waiters
               .empty()) { // hand it over directly, first come first served
        ThreadState &w = threads_[s.waiters.front()];
        s.waiters.erase(s.waiters.begin());
        ++w.pc;
        w.status = ThreadStatus::Runnable;
      } else {
        s.held = false;
      }
      ++t.pc;
      t.status = ThreadStatus::Runnable;
      break;
    }
    case StepResult::Fault:
      t.status = ThreadStatus::Faulted;
      if (!fault)
        fault = report(t, t.faultKind, t.faultAddress, t.faultDetail);
      break;
    default:
      break;
    }
  }
  if (fault)
    return fault;
  uint32_t atBarrier = 0, runnable = 0, halted = 0, semWait = 0;
  for (const ThreadState &t : threads_) {
    atBarrier += t.status == ThreadStatus::BarrierWait;
    runnable += t.status == ThreadStatus::Runnable;
    halted += t.status == ThreadStatus::Halted;
    semWait += t.status == ThreadStatus::SemaphoreWait;
  }
  if (atBarrier == threads_.size()) {
    for (ThreadState &t : threads_) {
      ++t.pc;
      t.status = ThreadStatus::Runnable;
    }
    return std::nullopt;
  }
  if (runnable == 0 && halted != threads_.size()) {
    for (const ThreadState &t : threads_)
      if (t.status == ThreadStatus::BarrierWait ||
          t.status == ThreadStatus::SemaphoreWait)
        return withThreadPlaces(threads_, program_.textBase, report(t, FaultKind::Deadlock, 0,
                      std::to_string(atBarrier) +
                          " threads wait at a barrier, " +
                          std::to_string(semWait) + " wait for a semaphore, " +
                          std::to_string(halted) +
                          " have halted (a barrier needs every thread)"));
  }
  return std::nullopt;
}

RunResult Machine::run(const OutputSink &sink) { return run(sink, nullptr); }

RunResult Machine::run(const OutputSink &sink, RoundHook *hook) {
  auto start = std::chrono::steady_clock::now();
  RunResult result;
  const uint32_t n = numThreads();
  unsigned workers = config_.hostThreads
                         ? config_.hostThreads
                         : std::max(1u, std::thread::hardware_concurrency());
  workers = std::min<unsigned>(workers, n);
  std::vector<std::vector<DecodedInsn>> codes(workers,
                                              code_); // counts start at 0
  // The profiler's observer counts per lane: the worker whose copy of the records `cnt` is.
  auto laneOf = [&](const DecodedInsn *cnt) {
    unsigned w = 0;
    while (w + 1 < workers && codes[w].data() != cnt)
      ++w;
    return w;
  };
  if (observer_)
    observer_->begin(workers, n);
  std::vector<uint32_t> runnable;
  runnable.reserve(n);
  std::atomic<uint32_t> next{0};
  bool stop = false;

  auto runThread = [&](ThreadState &t, DecodedInsn *cnt, RoundHook *runner) {
    uint64_t budget =
        std::min(config_.quantum, config_.maxInstructions - t.executed);
    StepResult r = !budget ? StepResult::Next
                   : runner ? runner->runHeld(t, budget, cnt)
                   : observer_ ? runObservedSlice(t, ctx_, budget, cnt, *observer_, laneOf(cnt))
                            : runSlice(t, ctx_, budget, cnt);
    switch (r) {
    case StepResult::Next:
      if (t.executed >= config_.maxInstructions) {
        t.status = ThreadStatus::Faulted;
        t.faultKind = FaultKind::InstructionLimit;
        t.faultAddress = 0;
        t.faultDetail = "the thread executed " + std::to_string(t.executed) +
                        " instructions";
      }
      break;
    case StepResult::Sync:
      t.status = ThreadStatus::SyncPending;
      break;
    case StepResult::Halt:
      t.status = ThreadStatus::Halted;
      break;
    default:
      t.status = ThreadStatus::Faulted;
      break;
    }
  };
  auto work = [&](unsigned w) {
    DecodedInsn *cnt = codes[w].data();
    for (;;) {
      uint32_t k = next.fetch_add(1, std::memory_order_relaxed);
      if (k >= runnable.size())
        break;
      runThread(threads_[runnable[k]], cnt, nullptr);
    }
  };

  std::barrier roundStart(static_cast<std::ptrdiff_t>(workers));
  std::barrier roundEnd(static_cast<std::ptrdiff_t>(workers));
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < workers; ++w)
    pool.emplace_back([&, w] {
      for (;;) {
        roundStart.arrive_and_wait();
        if (stop)
          return;
        work(w);
        roundEnd.arrive_and_wait();
      }
    });

  for (;;) {
    const uint32_t held = hook ? hook->heldThread() : n;
    runnable.clear();
    for (const ThreadState &t : threads_)
      if (t.status == ThreadStatus::Runnable && t.id != held)
        runnable.push_back(t.id);
    const bool heldRuns = held < n && threads_[held].status == ThreadStatus::Runnable;
    if (runnable.empty() && !heldRuns)
      break; // every thread halted (resolveRound reports deadlocks)
    ++result.stats.rounds;
    next.store(0, std::memory_order_relaxed);
    roundStart.arrive_and_wait();
    work(0);
    roundEnd.arrive_and_wait();
    if (heldRuns)
      runThread(threads_[held], codes[0].data(), hook);
    if (hook && hook->stopRequested()) {
      for (ThreadState &t : threads_)
        if (!t.output.empty()) {
          sink(t.output);
          t.output.clear();
        }
      result.stopped = true;
      break;
    }
    for (ThreadState &t : threads_)
      if (!t.output.empty()) {
        sink(t.output);
        t.output.clear();
      }
    for (const ThreadState &t : threads_)
      if (t.status == ThreadStatus::Faulted) {
        result.fault = report(t, t.faultKind, t.faultAddress, t.faultDetail);
        break;
      }
    if (!result.fault)
      result.fault = resolveRound();
    for (ThreadState &t : threads_)
      if (!t.output.empty()) {
        sink(t.output);
        t.output.clear();
      }
    if (result.fault)
      break;
  }
  stop = true;
  roundStart.arrive_and_wait();
  for (std::thread &p : pool)
    p.join();

  RunStats &s = result.stats;
  for (size_t k = 0; k < code_.size(); ++k) {
    uint64_t c = 0;
    for (const auto &w : codes)
      c += w[k].count;
    if (code_[k].op < isa::NumOps) {
      s.byOp[code_[k].op] += c;
      s.instructions += c;
    }
  }
  s.threads = n;
  s.hostThreads = workers;
  for (const ThreadState &t : threads_)
    s.halted += t.status == ThreadStatus::Halted;
  s.hostSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  return result;
}

} // namespace trax::sim
