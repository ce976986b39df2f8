// The profiler's instruction observer: counts every executed instruction (and,
// in the cycle-level model, the thread-cycles up to its issue) per calling
// context and pc. Calls and returns are followed per thread (jal/jalr writing
// ra is a call, jalr zero, ra is a return: docs/isa.md's calling convention)
// only while profiling.
#pragma once

#include "trax/sim/Decoded.h"
#include "trax/sim/InstructionObserver.h"

#include <cstdint>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace trax::profile {

// A calling context: the chain of call sites from the entry point. Context 0 is
// the entry (parent and callSite unused); callSite is the decoded index of the
// call instruction.
struct Context {
  uint32_t parent = 0;
  uint32_t callSite = 0;
};

// What one pc did in one context.
struct Sample {
  uint32_t context = 0;
  uint32_t pc = 0; // decoded index (byte address = text base + 4 pc)
  uint64_t instructions = 0;
  // Thread-cycles charged to this pc: for each issue, the cycles since the
  // thread's previous issue (the stall before it plus its issue cycle); 0 in
  // the functional model.
  uint64_t cycles = 0;
};

class Collector final : public sim::InstructionObserver {
public:
  // `code`: the decoded program (to tell calls and returns); `textWords`:
  // .text's length; `timed`: executed() gets issue cycles (the cycle-level
  // model).
  Collector(const std::vector<sim::DecodedInsn> &code, uint32_t textWords,
            bool timed);
  bool timed() const { return timed_; }

  void begin(unsigned lanes, uint32_t threads) override;
  void executed(unsigned lane, const sim::ThreadState &t, uint32_t pc,
                uint64_t cycle) override;

  // After the run: every (context, pc) that executed, merged over lanes, in
  // (context, pc) order. Contexts are numbered in first-seen order, which may
  // differ between runs with several host threads: compare contexts by their
  // call-site chains (callChain).
  std::vector<Sample> samples() const;
  const std::vector<Context> &contexts() const { return contexts_; }
  // Call sites (decoded indices) from the entry to `context`, outermost first.
  std::vector<uint32_t> callChain(uint32_t context) const;

  // Deeper call chains (recursion) stay in the context at this depth.
  static constexpr size_t MaxDepth = 256;

private:
  uint32_t child(unsigned lane, uint32_t parent, uint32_t callSite);

  // Counts of one context on one lane over the pcs [base, base + cells.size()):
  // a context runs one function's code, so a window is small and dense.
  struct Cell {
    uint64_t instructions = 0, cycles = 0;
  };
  struct Row {
    uint32_t base = 0;
    std::vector<Cell> cells;
  };
  static Cell &cellOf(Row &row, uint32_t pc);
  struct alignas(64) Lane {
    std::vector<Row> rows; // by context, grown lazily
    std::unordered_map<uint64_t, uint32_t>
        children; // (parent, call site) -> context
  };
  struct alignas(64) Track {
    std::vector<uint32_t> stack{0}; // contexts; back() is the current one
    int64_t lastIssue = -1;         // cycle of the previous issue
  };
  std::vector<uint8_t> kind_; // per pc: 0 plain, 1 call, 2 return
  uint32_t textWords_;
  bool timed_;
  std::vector<Lane> lanes_;
  std::vector<Track> tracks_;
  std::mutex contextsMutex_;
  std::vector<Context> contexts_{Context{}};
  std::unordered_map<uint64_t, uint32_t> contextIndex_;
};

} // namespace trax::profile
