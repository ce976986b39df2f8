// A functional TRaX chip: TMs x TPs threads running one program in
// deterministic rounds (docs/simulator.md "Threads, rounds and determinism").
#pragma once

#include "trax/MemoryImage.h"
#include "trax/isa/Isa.h"
#include "trax/sim/HostMemory.h"
#include "trax/sim/InstructionObserver.h"
#include "trax/sim/Program.h"
#include "trax/sim/Thread.h"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace trax::sim {

// A chip configuration that cannot run the program (bad sizes, missing
// feature).
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ChipConfig {
  uint32_t tms = 32;
  uint32_t tps = 32;
  uint32_t numL2s = 1;
  uint32_t numGlobals = 8;
  uint32_t localStoreSize = 64 * 1024;
  uint64_t seed = 0;
  bool fma = false;
  uint64_t maxInstructions = 1ull << 32; // per thread
  uint64_t quantum = 1ull << 20; // instructions per thread per round at most
  unsigned hostThreads = 0;      // 0: std::thread::hardware_concurrency()
  uint64_t globalWords =
      536870912; // simtrax's MEMORY capacity (2 GiB), mapped lazily
  uint64_t hostMemory = 0; // bytes the simulated memories may take (0: the host's memory)
};

// Where a thread stands when a deadlock is reported.
struct ThreadPlace {
  uint32_t thread = 0;
  uint32_t pc = 0; // byte address
  ThreadStatus status{};
};

struct FaultReport {
  FaultKind kind{};
  uint32_t thread = 0, core = 0, tp = 0;
  uint32_t pc = 0;         // byte address
  std::string instruction; // disassembly (or a note when there is none)
  uint32_t address = 0;
  std::string message; // one line, everything above in words
  std::vector<ThreadPlace> threadPlaces; // Deadlock only: every thread, in id order
};

struct RunStats {
  uint64_t instructions = 0;
  std::array<uint64_t, isa::NumOps> byOp{};
  uint64_t rounds = 0;
  double hostSeconds = 0;
  unsigned hostThreads = 0;
  uint32_t threads = 0;
  uint32_t halted = 0;
};

struct RunResult {
  std::optional<FaultReport> fault;
  RunStats stats;
  bool stopped = false; // a RoundHook asked to stop (debugger quit)
};

// Lets a debugger run one thread itself (simulator/debugger, docs/debugger.md). Every round,
// the parallel part runs the other threads' slices; then, on the calling thread, the hook runs
// the held thread's slice (if it is runnable); then the round's serial part follows as usual.
class RoundHook {
public:
  virtual ~RoundHook() = default;
  // The thread the hook runs; asked at the start of every round.
  virtual uint32_t heldThread() = 0;
  // Runs `t` like runSlice (at most `budget` instructions, counting each executed record in
  // counts[pc].count). Not called when the held thread is not runnable.
  virtual StepResult runHeld(ThreadState &t, uint64_t budget, DecodedInsn *counts) = 0;
  // Called after every round's parallel part (and runHeld); true stops the run.
  virtual bool stopRequested() = 0;
};

using OutputSink = std::function<void(std::string_view)>;

class Machine {
public:
  // Throws ConfigError when the chip cannot hold or run the program, or when its
  // memories and `modelParts` (a timing model's tables) would not fit the host's memory.
  Machine(const Program &program, const ChipConfig &config,
          const MemoryImage &image, const std::vector<HostMemoryPart> &modelParts = {});
  ~Machine();
  Machine(const Machine &) = delete;
  Machine &operator=(const Machine &) = delete;

  // Runs until every thread halts or one faults. Program output goes to `sink`
  // in thread-id order at the end of every round.
  RunResult run(const OutputSink &sink);
  // The same with one thread run by `hook` (a debugger); `hook` may be null.
  RunResult run(const OutputSink &sink, RoundHook *hook);

  uint32_t readGlobal(uint32_t address) const;
  uint64_t globalWords() const { return config_.globalWords; }
  uint32_t numThreads() const { return static_cast<uint32_t>(threads_.size()); }
  const ThreadState &thread(uint32_t id) const { return threads_[id]; }
  uint32_t globalRegister(uint32_t k) const { return globals_.at(k); }
  const ExecContext &context() const { return ctx_; }
  const std::vector<DecodedInsn> &decoded() const { return code_; }
  // Tells `observer` (the profiler) about every instruction of later run()s; null detaches.
  // With an observer the threads run one step() at a time (runObservedSlice); without one
  // the fast interpreter runs as before.
  void setObserver(InstructionObserver *observer) { observer_ = observer; }

private:
  FaultReport report(const ThreadState &t, FaultKind kind, uint32_t address,
                     const std::string &detail) const;
  std::optional<FaultReport> resolveRound();

  Program program_;
  ChipConfig config_;
  std::vector<DecodedInsn> code_;
  std::vector<ThreadState> threads_;
  std::vector<uint32_t> globals_;
  struct Semaphore {
    bool held = false;
    std::vector<uint32_t> waiters; // FIFO of thread ids
  };
  std::vector<Semaphore> semaphores_;
  struct Mapping;
  std::unique_ptr<Mapping> globalMemory_, localStores_;
  ExecContext ctx_;
  InstructionObserver *observer_ = nullptr;
};

// Pre-decodes .text: one record per word, then OpEndOfText, then one
// OpBadTarget record per branch or jal whose target lies outside .text. Writes
// to r0 go to SinkRegister.
std::vector<DecodedInsn> decodeProgram(const Program &program, bool fma);

// The header slots and frame buffer of docs/isa.md "Global-memory layout" for a
// W x H image.
// Throws ConfigError, before allocating, when the header and the frame buffer would not fit
// `globalWords` words of global memory.
void addFrameBuffer(MemoryImage &image, uint32_t width, uint32_t height, uint32_t numTms,
                    uint64_t globalWords = ~uint64_t(0));
// Sets END_MEMORY and MEM_SIZE once every part is allocated.
void finishImage(MemoryImage &image, uint64_t globalWords);

} // namespace trax::sim
