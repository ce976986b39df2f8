// An optional per-instruction observer (the profiler's hook). When one is
// attached the simulators run every instruction through step() and report it
// here; when none is attached nothing changes on the fast path (one null test
// per slice).
#pragma once

#include "trax/sim/Thread.h"

#include <cstdint>

namespace trax::sim {

class InstructionObserver {
public:
  virtual ~InstructionObserver() = default;
  // Before the run: executed() will be called with lane < lanes, for thread ids
  // < threads.
  virtual void begin(unsigned lanes, uint32_t threads) {
    (void)lanes;
    (void)threads;
  }
  // Thread t executed the record at decoded index `pc` (t.pc already names the
  // next one, or is unchanged for a sync, halt or fault). Calls for one thread
  // come in its program order and never concurrently; `lane` names an
  // accumulator that no other host thread uses at the same time (functional
  // mode: the host worker; timing mode: the TM). `cycle`: the issue cycle in
  // the cycle-level model, 0 in the functional one.
  virtual void executed(unsigned lane, const ThreadState &t, uint32_t pc,
                        uint64_t cycle) = 0;
};

// runSlice's contract (Thread.h), one step() at a time, telling `observer`
// about every instruction; counts into code[pc].count as runSlice does, so the
// statistics agree.
inline StepResult runObservedSlice(ThreadState &t, const ExecContext &ctx,
                                   uint64_t budget, DecodedInsn *code,
                                   InstructionObserver &observer,
                                   unsigned lane) {
  for (uint64_t left = budget; left; --left) {
    const uint32_t pc = t.pc;
    ++code[pc].count;
    const StepResult r = step(t, ctx, false);
    observer.executed(lane, t, pc, 0);
    if (r != StepResult::Next)
      return r;
  }
  return StepResult::Next;
}

} // namespace trax::sim
