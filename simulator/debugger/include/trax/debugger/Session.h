// trax-sim --debug: a gdb-like prompt over the functional machine (docs/debugger.md). One
// chosen thread runs under the debugger's control, one instruction at a time, while the
// others run their round slices as usual; when it stops, the whole chip stops.
#pragma once

#include "trax/debugger/Command.h"
#include "trax/debugger/ProgramInfo.h"
#include "trax/sim/Machine.h"

#include <cstdint>
#include <iosfwd>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace trax::debugger {

struct SessionOptions {
  std::istream *in = nullptr;
  std::ostream *out = nullptr;
  bool echo = false;   // print each command after the prompt (scripts, pipes)
  uint32_t thread = 0; // the thread debugged at the start
};

class Session : public sim::RoundHook {
public:
  Session(sim::Machine &machine, const sim::Program &program, const ProgramInfo &info,
          const SessionOptions &options);

  // Runs the session to its end (quit, end of input, or the end of the program followed by
  // end of input). Returns trax-sim's exit status: 0, or 1 when the program faulted.
  int run(const sim::OutputSink &sink);

  // One command line, as typed (also the fuzzing entry point): false when it ends the
  // session or resumes the program.
  bool execute(const std::string &line);

  // sim::RoundHook
  uint32_t heldThread() override { return selected_; }
  sim::StepResult runHeld(sim::ThreadState &t, uint64_t budget,
                          sim::DecodedInsn *counts) override;
  bool stopRequested() override;

private:
  enum class Mode { None, Continue, Step, Next, Stepi, Finish };
  enum class Phase { NotStarted, Running, Ended };
  struct Breakpoint {
    uint32_t number = 0;
    std::string where; // as shown by info breakpoints
    std::vector<uint32_t> addresses;
    bool watch = false;
    MemorySpace space = MemorySpace::Global;
    uint32_t address = 0, thread = 0, value = 0;
    uint64_t hits = 0;
  };

  // The prompt loop: reads commands until one resumes the program (true) or ends (false).
  bool prompt();
  bool startAction(const Command &c);
  // Checks, before thread t executes the instruction at its pc, whether it must stop.
  bool shouldStopBefore(const sim::ThreadState &t);
  bool watchChanged(const sim::ThreadState *writer, uint32_t writerPc);
  void reportStop(const std::string &why, bool showFrame);
  void announceHalt(const sim::ThreadState &t);

  // Inspection.
  FrameRegisters registersOf(const sim::ThreadState &t) const;
  LocalReader localReader(uint32_t thread) const;
  std::vector<Frame> frames() const;
  std::string frameLine(const Frame &f, size_t index, bool withArgs) const;
  std::string sourceLine(const std::string &file, uint32_t line) const;
  std::string locationText(uint32_t pc) const;
  unsigned inlineDepth(uint32_t pc);
  void showRegisters(const std::string &which);
  void showThreads();
  void examine(const Command &c);
  void addBreakpoint(const std::string &location);
  void addWatchpoint(const Command &c);
  void list(const std::string &location);
  bool readWatched(const Breakpoint &b, uint32_t &value) const;

  sim::Machine &machine_;
  const sim::Program &program_;
  const ProgramInfo &info_;
  SessionOptions options_;
  std::ostream &out_;
  const sim::OutputSink *sink_ = nullptr;

  Phase phase_ = Phase::NotStarted;
  uint32_t selected_ = 0;
  size_t frame_ = 0; // selected frame in the backtrace
  Mode mode_ = Mode::None;
  uint64_t remaining_ = 0;
  bool quit_ = false;
  bool skipBreakOnce_ = false; // resuming from a breakpoint: do not stop at it again
  bool syncCompleted_ = false; // the held thread's last instruction was a sync op
  // Step/next/finish bookkeeping.
  int64_t callDepth_ = 0;
  uint32_t startLine_ = 0, startFile_ = 0;
  unsigned startInline_ = 0;
  uint32_t startFunctionPc_ = 0;
  bool finishFloat_ =
      false; // finish: the returning function's result is a float (t0)
  bool leftFunction_ = false; // the step left the function it started in (show the frame)
  uint32_t haltShown_ = ~0u;  // the thread whose halt was announced last
  unsigned inPrologue_ = 0; // step entered a function: instructions left to skip its prologue
  uint64_t round_ = 0;

  std::vector<Breakpoint> breakpoints_;
  uint32_t nextNumber_ = 1;
  std::vector<uint32_t> breakAt_; // per .text word: how many breakpoints are there
  size_t breakWords_ = 0;        // words with a breakpoint
  std::unordered_map<uint32_t, unsigned> inlineDepthCache_;
  std::string listFile_;
  uint32_t listNext_ = 0;
};

} // namespace trax::debugger
