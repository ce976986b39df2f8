#include "trax/debugger/Session.h"

#include "trax/debuginfo/FaultLocation.h"
#include "trax/isa/Disassembler.h"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstring>
#include <istream>
#include <map>
#include <ostream>

namespace trax::debugger {
namespace {

std::string hex8(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

const char *const RegisterNames[64] = {
    "zero", "ra",  "sp",  "fp",  "a0",  "a1",  "a2",  "a3",  "a4",  "a5",  "a6",
    "a7",   "t0",  "t1",  "t2",  "t3",  "t4",  "t5",  "t6",  "t7",  "t8",  "t9",
    "t10",  "t11", "t12", "t13", "t14", "t15", "t16", "t17", "t18", "t19", "t20",
    "t21",  "t22", "t23", "s0",  "s1",  "s2",  "s3",  "s4",  "s5",  "s6",  "s7",
    "s8",   "s9",  "s10", "s11", "s12", "s13", "s14", "s15", "s16", "s17", "s18",
    "s19",  "s20", "s21", "s22", "s23", "s24", "s25", "s26", "s27"};

const char *statusText(sim::ThreadStatus s) {
  switch (s) {
  case sim::ThreadStatus::Runnable:
    return "runnable";
  case sim::ThreadStatus::SyncPending:
    return "at a synchronising instruction";
  case sim::ThreadStatus::BarrierWait:
    return "waiting at a barrier";
  case sim::ThreadStatus::SemaphoreWait:
    return "waiting for a semaphore";
  case sim::ThreadStatus::Halted:
    return "halted";
  case sim::ThreadStatus::Faulted:
    return "faulted";
  }
  return "?";
}

bool isCall(const sim::DecodedInsn &d) {
  return (d.op == static_cast<uint16_t>(isa::Op::JAL) ||
          d.op == static_cast<uint16_t>(isa::Op::JALR)) &&
         d.rd == 1;
}

bool isReturn(const sim::DecodedInsn &d) {
  return d.op == static_cast<uint16_t>(isa::Op::JALR) && d.rd == sim::SinkRegister && d.rs1 == 1;
}

} // namespace

Session::Session(sim::Machine &machine, const sim::Program &program, const ProgramInfo &info,
                 const SessionOptions &options)
    : machine_(machine), program_(program), info_(info), options_(options),
      out_(*options.out), selected_(options.thread) {
  breakAt_.assign(program.text.size() + 1, 0);
  if (selected_ >= machine_.numThreads())
    selected_ = 0;
}

// ---------------------------------------------------------------------------------------
// Inspection helpers.

FrameRegisters Session::registersOf(const sim::ThreadState &t) const {
  FrameRegisters r;
  r.pc = program_.textBase + 4 * t.pc;
  for (unsigned k = 0; k < 64; ++k) {
    r.value[k] = t.regs[k];
    r.known[k] = true;
  }
  r.value[0] = 0;
  return r;
}

LocalReader Session::localReader(uint32_t thread) const {
  const sim::ThreadState &t = machine_.thread(thread);
  const uint32_t size = machine_.context().localStoreSize;
  return [&t, size](uint32_t address, uint32_t &word) {
    // As for the program: the first 256 bytes are never mapped (null pointers).
    if (address < sim::LocalStoreBase || address >= size || size - address < 4)
      return false;
    std::memcpy(&word, t.local + address, 4);
    return true;
  };
}

std::vector<Frame> Session::frames() const {
  const sim::ThreadState &t = machine_.thread(selected_);
  // At a return the epilogue has freed the frame already: ra and sp are the caller's.
  bool atReturn = t.pc < program_.text.size() && isReturn(machine_.decoded()[t.pc]);
  return info_.backtrace(registersOf(t), localReader(selected_), 64, atReturn);
}

unsigned Session::inlineDepth(uint32_t pc) {
  auto [it, fresh] = inlineDepthCache_.try_emplace(pc, 0);
  if (fresh) {
    FrameRegisters r;
    r.pc = pc;
    // Only the inlining chain of the innermost physical frame is needed: ask for few frames
    // with no registers known, so unwinding stops at once.
    std::vector<Frame> f = info_.backtrace(r, [](uint32_t, uint32_t &) { return false; }, 16);
    unsigned n = 0;
    for (const Frame &x : f)
      n += !x.caller;
    it->second = n;
  }
  return it->second;
}

std::string Session::sourceLine(const std::string &file, uint32_t line) const {
  std::string text = info_.sourceLines(file, line, line);
  if (text.empty())
    return std::to_string(line) + "\tin " + file + "\n";
  return text;
}

std::string Session::frameLine(const Frame &f, size_t index, bool withArgs) const {
  std::string s = "#" + std::to_string(index) + "  ";
  if (f.caller && !f.inlined && f.inlineDepth == 0)
    s += hex8(f.pc) + " in ";
  s += f.function + " (";
  if (withArgs) {
    bool first = true;
    for (const Variable &v : info_.variables(f, localReader(selected_), true, false)) {
      s += (first ? "" : ", ") + v.name + "=" + v.text;
      first = false;
    }
  }
  s += ")";
  if (!f.file.empty())
    s += " at " + f.file + ":" + std::to_string(f.line);
  else
    s += " at pc " + hex8(f.pc);
  return s;
}

std::string Session::locationText(uint32_t pc) const {
  FrameRegisters r;
  r.pc = pc;
  std::vector<Frame> f = info_.backtrace(r, [](uint32_t, uint32_t &) { return false; }, 1);
  if (f.empty() || f[0].file.empty())
    return f.empty() || f[0].function == "??" ? "pc " + hex8(pc) : f[0].function;
  return f[0].function + " at " + f[0].file + ":" + std::to_string(f[0].line);
}

// ---------------------------------------------------------------------------------------
// Breakpoints and watchpoints.

void Session::addBreakpoint(const std::string &location) {
  Breakpoint b;
  b.number = nextNumber_;
  std::string problem;
  if (location[0] == '*') {
    uint32_t address = 0;
    try {
      MemorySpace space;
      parseSpaceAddress("g:" + location.substr(1), space, address);
    } catch (const CommandError &) {
      throw CommandError("break *ADDRESS needs a number after '*'");
    }
    uint32_t textEnd = program_.textBase + 4 * static_cast<uint32_t>(program_.text.size());
    if (address < program_.textBase || address >= textEnd || (address & 3))
      throw CommandError("address " + hex8(address) + " is not an instruction in .text [" +
                         hex8(program_.textBase) + ", " + hex8(textEnd) + ")");
    b.addresses.push_back(address);
    b.where = "*" + hex8(address) + " (" + locationText(address) + ")";
  } else {
    size_t colon = location.rfind(':');
    std::string file, lineText = location;
    if (colon != std::string::npos) {
      file = location.substr(0, colon);
      lineText = location.substr(colon + 1);
    }
    bool isLine = !lineText.empty() && std::all_of(lineText.begin(), lineText.end(),
                                                   [](char c) { return c >= '0' && c <= '9'; });
    if (!info_.hasLines())
      throw CommandError(info_.problem() + "; use break *ADDRESS");
    if (isLine) {
      if (lineText.size() > 9)
        throw CommandError("line number " + lineText + " is too large");
      uint32_t line = static_cast<uint32_t>(std::stoul(lineText)), resolved = 0;
      std::string fileName;
      b.addresses = info_.lineAddresses(file, line, resolved, fileName, problem);
      if (b.addresses.empty())
        throw CommandError(problem.empty() ? "no code at " + location : problem);
      b.where = fileName + ":" + std::to_string(resolved);
      if (resolved != line)
        out_ << "(line " << line << " has no code; using line " << resolved << ")\n";
    } else {
      if (colon != std::string::npos)
        throw CommandError("expected FILE:LINE, LINE, FUNCTION or *ADDRESS, not \"" + location +
                           "\"");
      b.addresses = info_.functionAddresses(location);
      if (b.addresses.empty())
        throw CommandError("no function \"" + location + "\" in the debug information");
      b.where = location;
    }
  }
  // Damaged DWARF could name addresses outside .text: they can never be reached.
  const uint32_t textEnd = program_.textBase + 4 * static_cast<uint32_t>(program_.text.size());
  std::erase_if(b.addresses, [&](uint32_t a) {
    return a < program_.textBase || a >= textEnd || (a & 3);
  });
  if (b.addresses.empty())
    throw CommandError("the debug information puts " + location + " outside .text");
  for (uint32_t a : b.addresses)
    breakWords_ += !breakAt_[(a - program_.textBase) / 4]++;
  ++nextNumber_;
  out_ << "Breakpoint " << b.number << " at " << hex8(b.addresses.front()) << ": " << b.where;
  if (b.addresses.size() > 1)
    out_ << " (" << b.addresses.size() << " locations)";
  out_ << "\n";
  breakpoints_.push_back(std::move(b));
}

bool Session::readWatched(const Breakpoint &b, uint32_t &value) const {
  if (b.space == MemorySpace::Global) {
    if (b.address >= machine_.globalWords())
      return false;
    value = machine_.readGlobal(b.address);
    return true;
  }
  return localReader(b.thread)(b.address, value);
}

void Session::addWatchpoint(const Command &c) {
  Breakpoint b;
  b.watch = true;
  b.space = c.space;
  b.address = c.address;
  b.thread = selected_;
  if (c.space == MemorySpace::Global && c.address >= machine_.globalWords())
    throw CommandError("global word " + hex8(c.address) + " is outside global memory (" +
                       std::to_string(machine_.globalWords()) + " words)");
  if (c.space == MemorySpace::Local &&
      (c.address & 3 || c.address >= machine_.context().localStoreSize))
    throw CommandError("local address " + hex8(c.address) +
                       " must be a multiple of 4 inside the local store (" +
                       std::to_string(machine_.context().localStoreSize) + " bytes)");
  readWatched(b, b.value);
  b.number = nextNumber_++;
  b.where = (c.space == MemorySpace::Global ? "global:" : "local:") + hex8(c.address);
  if (c.space == MemorySpace::Local)
    b.where += " of thread " + std::to_string(selected_);
  out_ << "Watchpoint " << b.number << ": " << b.where << " (now " << hex8(b.value) << " = "
       << static_cast<int32_t>(b.value) << ")\n";
  breakpoints_.push_back(std::move(b));
}

// Reports every watched word that changed since it was last looked at. `writer` is the held
// thread when it just executed the instruction at `writerPc`, else null (another thread,
// during the round's parallel part).
bool Session::watchChanged(const sim::ThreadState *writer, uint32_t writerPc) {
  bool stop = false;
  for (Breakpoint &b : breakpoints_) {
    if (!b.watch)
      continue;
    uint32_t now = 0;
    if (!readWatched(b, now) || now == b.value)
      continue;
    ++b.hits;
    out_ << "\nThread " << selected_ << " hit Watchpoint " << b.number << ": " << b.where
         << "\n\nOld value = " << hex8(b.value) << " (" << static_cast<int32_t>(b.value)
         << ")\nNew value = " << hex8(now) << " (" << static_cast<int32_t>(now) << ")\n";
    if (writer)
      out_ << "written by thread " << writer->id << " at pc " << hex8(writerPc) << " `"
           << isa::disassemble(program_.text[(writerPc - program_.textBase) / 4]) << "` in "
           << locationText(writerPc) << "\n";
    else
      out_ << "written by another thread in round " << round_ << " (the threads run their "
           << "slices in parallel; the writer's pc is not known)\n";
    b.value = now;
    stop = true;
  }
  return stop;
}

// ---------------------------------------------------------------------------------------
// Stopping.

void Session::reportStop(const std::string &why, bool showFrame) {
  frame_ = 0;
  if (!why.empty())
    out_ << why;
  const sim::ThreadState &t = machine_.thread(selected_);
  std::vector<Frame> f = frames();
  uint32_t pc = program_.textBase + 4 * t.pc;
  if (f.empty() || f[0].file.empty()) {
    out_ << hex8(pc) << " in " << (f.empty() ? "??" : f[0].function) << " `"
         << (t.pc < program_.text.size() ? isa::disassemble(program_.text[t.pc]) : "?")
         << "`\n";
    return;
  }
  if (showFrame)
    out_ << frameLine(f[0], 0, true).substr(4) << "\n";
  if (mode_ == Mode::Stepi)
    out_ << hex8(pc) << "\t";
  out_ << sourceLine(f[0].file, f[0].line);
  listFile_ = f[0].file;
  listNext_ = f[0].line > 5 ? f[0].line - 5 : 1;
}

void Session::announceHalt(const sim::ThreadState &t) {
  out_ << "\n[Thread " << t.id << " halted after " << t.executed
       << " instructions; the other threads run on: thread N to follow another]\n";
}

// Before the held thread executes its next instruction: a breakpoint there, or the end of a
// step. Sets up the stop message.
bool Session::shouldStopBefore(const sim::ThreadState &t) {
  const uint32_t pc = program_.textBase + 4 * t.pc;
  if (t.pc < breakAt_.size() && breakAt_[t.pc] && !skipBreakOnce_) {
    for (Breakpoint &b : breakpoints_)
      if (!b.watch && std::find(b.addresses.begin(), b.addresses.end(), pc) != b.addresses.end()) {
        ++b.hits;
        if (mode_ == Mode::Continue && --remaining_ > 0)
          return false;
        reportStop("\nThread " + std::to_string(t.id) + " hit Breakpoint " +
                       std::to_string(b.number) + ", ",
                   true);
        return true;
      }
  }
  skipBreakOnce_ = false;
  switch (mode_) {
  case Mode::Stepi:
    if (remaining_ == 0) {
      reportStop("", false);
      return true;
    }
    return false;
  case Mode::Step:
  case Mode::Next: {
    if (callDepth_ < 0) {
      // Returned from the starting function: finish the caller's line, then stop.
      const LineRow *row = info_.rowAt(pc);
      callDepth_ = 0;
      leftFunction_ = true;
      startLine_ = row ? row->line : 0;
      startFile_ = row ? row->fileIndex : 0;
      startInline_ = inlineDepth(pc);
      return false;
    }
    if (mode_ == Mode::Next && callDepth_ > 0)
      return false;
    const LineRow *row = info_.rowAt(pc);
    if (inPrologue_) {
      // Like gdb, a step into a function stops after its prologue, where the arguments
      // are in their homes.
      if (row && row->address == pc && row->prologueEnd)
        inPrologue_ = 0;
      else {
        --inPrologue_;
        return false;
      }
    }
    if (!row || row->address != pc || !row->isStmt || row->line == 0)
      return false;
    unsigned depth = inlineDepth(pc);
    bool newLine = row->line != startLine_ || row->fileIndex != startFile_ ||
                   depth != startInline_ || callDepth_ != 0;
    if (mode_ == Mode::Next && depth > startInline_)
      return false; // inside a function inlined into this line
    if (!newLine)
      return false;
    if (--remaining_ > 0) {
      startLine_ = row->line;
      startFile_ = row->fileIndex;
      startInline_ = depth;
      callDepth_ = 0;
      return false;
    }
    bool otherFunction = depth != startInline_ || callDepth_ != 0 || leftFunction_;
    reportStop("", otherFunction);
    return true;
  }
  case Mode::Finish: {
    bool returned = callDepth_ < 0 || (startInline_ > 0 && callDepth_ == 0 &&
                                       inlineDepth(pc) < startInline_);
    if (!returned)
      return false;
    reportStop("", true);
    if (callDepth_ < 0 && finishFloat_) {
      char value[32];
      std::snprintf(value, sizeof value, "%.9g",
                    std::bit_cast<float>(t.regs[12]));
      out_ << "Value returned is $t0 = " << value << " (" << hex8(t.regs[12])
           << ")\n";
    } else if (callDepth_ < 0)
      out_ << "Value returned is $a0 = " << static_cast<int32_t>(t.regs[4]) << " ("
           << hex8(t.regs[4]) << ")\n";
    return true;
  }
  default:
    return false;
  }
}

sim::StepResult Session::runHeld(sim::ThreadState &t, uint64_t budget,
                                 sim::DecodedInsn *counts) {
  const sim::ExecContext &ctx = machine_.context();
  if (mode_ == Mode::None || t.id != selected_) {
    // Nothing to watch for (or the user switched threads mid-slice): full speed.
    return sim::runSlice(t, ctx, budget, counts);
  }
  if (syncCompleted_) {
    syncCompleted_ = false;
    if (mode_ == Mode::Stepi)
      --remaining_;
  }
  // Words the other threads changed during this round's parallel part.
  if (watchChanged(nullptr, 0)) {
    reportStop("", true);
    if (!prompt())
      return sim::StepResult::Next;
  }
  auto watching = [&] {
    return std::any_of(breakpoints_.begin(), breakpoints_.end(),
                       [](const Breakpoint &b) { return b.watch; });
  };
  // Only executed instructions use up the budget (a stop and prompt do not).
  for (uint64_t left = budget; left > 0;) {
    if (quit_)
      return sim::StepResult::Next;
    if (mode_ == Mode::None || t.id != selected_) // resumed with nothing to stop for
      return sim::runSlice(t, ctx, left, counts);
    if (mode_ == Mode::Continue && !watching() && breakWords_ == 0)
      return sim::runSlice(t, ctx, left, counts);
    if (shouldStopBefore(t)) {
      mode_ = Mode::None;
      if (!prompt())
        return sim::StepResult::Next;
      if (mode_ == Mode::None || t.id != selected_)
        continue;
    }
    const sim::DecodedInsn &d = ctx.code[t.pc];
    const uint32_t pc = program_.textBase + 4 * t.pc;
    ++counts[t.pc].count;
    --left;
    sim::StepResult r = sim::step(t, ctx, false);
    if (r == sim::StepResult::Next) {
      if (isCall(d)) {
        ++callDepth_;
        inPrologue_ = mode_ == Mode::Step ? 64 : 0;
      }
      else if (isReturn(d))
        --callDepth_;
      if (mode_ == Mode::Stepi)
        --remaining_;
    }
    if (watchChanged(&t, pc)) {
      reportStop("", true);
      mode_ = Mode::None;
      if (!prompt())
        return sim::StepResult::Next;
    }
    if (r == sim::StepResult::Sync)
      syncCompleted_ = true;
    if (r != sim::StepResult::Next)
      return r;
  }
  return sim::StepResult::Next;
}

bool Session::stopRequested() {
  ++round_;
  if (quit_)
    return true;
  const sim::ThreadState &t = machine_.thread(selected_);
  if (mode_ != Mode::None &&
      (t.status == sim::ThreadStatus::Halted || t.status == sim::ThreadStatus::Faulted)) {
    if (t.status == sim::ThreadStatus::Halted && haltShown_ != t.id) {
      haltShown_ = t.id;
      announceHalt(t);
      mode_ = Mode::None;
      if (!prompt())
        return true;
    }
    return quit_;
  }
  if (mode_ != Mode::None && t.status != sim::ThreadStatus::Runnable &&
      t.status != sim::ThreadStatus::SyncPending && watchChanged(nullptr, 0)) {
    mode_ = Mode::None;
    reportStop("", true);
    if (!prompt())
      return true;
  }
  return quit_;
}

// ---------------------------------------------------------------------------------------
// Commands.

bool Session::startAction(const Command &c) {
  if (phase_ == Phase::Ended) {
    out_ << "The program is not being run (every thread has halted or one faulted).\n";
    return false;
  }
  const sim::ThreadState &t = machine_.thread(selected_);
  if (t.status == sim::ThreadStatus::Halted || t.status == sim::ThreadStatus::Faulted) {
    if (c.kind != CommandKind::Continue && c.kind != CommandKind::Run) {
      out_ << "Thread " << selected_ << " has " << statusText(t.status)
           << "; choose another with thread N, or continue.\n";
      return false;
    }
  }
  skipBreakOnce_ = phase_ == Phase::Running;
  remaining_ = c.count;
  callDepth_ = 0;
  inPrologue_ = 0;
  leftFunction_ = false;
  const uint32_t pc = program_.textBase + 4 * t.pc;
  const LineRow *row = info_.rowAt(pc);
  startLine_ = row ? row->line : 0;
  startFile_ = row ? row->fileIndex : 0;
  startInline_ = inlineDepth(pc);
  switch (c.kind) {
  case CommandKind::Run:
    if (phase_ == Phase::Running) {
      out_ << "The program is already running; continuing.\n";
    }
    mode_ = Mode::Continue;
    remaining_ = 1;
    break;
  case CommandKind::Continue:
    mode_ = Mode::Continue;
    break;
  case CommandKind::Step:
  case CommandKind::Next:
    if (!info_.hasLines()) {
      out_ << "No line information (" << info_.problem() << "); stepping by instruction.\n";
      mode_ = Mode::Stepi;
      break;
    }
    mode_ = c.kind == CommandKind::Step ? Mode::Step : Mode::Next;
    break;
  case CommandKind::Stepi:
    mode_ = Mode::Stepi;
    break;
  case CommandKind::Finish: {
    std::vector<Frame> f = frames();
    if (f.size() < 2) {
      out_ << "\"finish\" not meaningful in the outermost frame.\n";
      return false;
    }
    out_ << "Run till exit from " << frameLine(f[0], 0, true) << "\n";
    // The physical frame returns: a float result in t0, any other in a0.
    auto physical = std::find_if(f.begin(), f.end(),
                                 [](const Frame &x) { return !x.inlined; });
    finishFloat_ = physical != f.end() &&
                   info_.returnsFloat(*physical, localReader(selected_));
    mode_ = Mode::Finish;
    break;
  }
  default:
    return false;
  }
  if (phase_ == Phase::NotStarted) {
    phase_ = Phase::Running;
    if (c.kind == CommandKind::Run || c.kind == CommandKind::Continue)
      out_ << "Starting program: " << program_.name << " (" << machine_.numThreads()
           << (machine_.numThreads() == 1 ? " thread" : " threads") << "; debugging thread "
           << selected_ << ")\n";
  }
  return true;
}

void Session::showRegisters(const std::string &which) {
  const sim::ThreadState &t = machine_.thread(selected_);
  std::vector<Frame> f = frames();
  FrameRegisters regs = frame_ < f.size() ? f[frame_].regs : registersOf(t);
  auto row = [&](const char *name, uint32_t v, bool known) {
    char buf[96];
    if (known)
      std::snprintf(buf, sizeof buf, "%-8s0x%08x  %d\n", name, v, static_cast<int32_t>(v));
    else
      std::snprintf(buf, sizeof buf, "%-8s<not saved>\n", name);
    out_ << buf;
  };
  if (!which.empty()) {
    std::string name = which[0] == '$' ? which.substr(1) : which;
    if (name == "pc") {
      row("pc", regs.pc, true);
      return;
    }
    for (unsigned k = 0; k < 64; ++k)
      if (name == RegisterNames[k] || name == "r" + std::to_string(k)) {
        row(RegisterNames[k], regs.value[k], regs.known[k]);
        return;
      }
    throw CommandError("no register \"" + which + "\" (r0..r63, zero ra sp fp a0..a7 t0..t23 "
                       "s0..s27, pc)");
  }
  for (unsigned k = 0; k < 64; ++k)
    row(RegisterNames[k], regs.value[k], regs.known[k]);
  row("pc", regs.pc, true);
}

void Session::showThreads() {
  std::map<std::pair<int, uint32_t>, std::vector<uint32_t>> groups;
  for (uint32_t id = 0; id < machine_.numThreads(); ++id) {
    if (id == selected_)
      continue;
    const sim::ThreadState &t = machine_.thread(id);
    groups[{static_cast<int>(t.status), t.pc}].push_back(id);
  }
  const sim::ThreadState &s = machine_.thread(selected_);
  auto where = [&](uint32_t pc) {
    std::string text = locationText(pc);
    return text.substr(0, 3) == "pc " ? text : hex8(pc) + " in " + text;
  };
  out_ << "* " << selected_ << "  " << statusText(s.status) << " at "
       << where(program_.textBase + 4 * s.pc) << ", " << s.executed << " instructions\n";
  for (const auto &[key, ids] : groups)
    out_ << "  " << debuginfo::threadRanges(ids) << "  "
         << statusText(static_cast<sim::ThreadStatus>(key.first)) << " at "
         << where(program_.textBase + 4 * key.second) << "\n";
}

void Session::examine(const Command &c) {
  const uint32_t size = machine_.context().localStoreSize;
  if (c.space == MemorySpace::Local && (c.address & 3))
    throw CommandError("local address " + hex8(c.address) + " is not a multiple of 4");
  LocalReader local = localReader(selected_);
  for (uint64_t k = 0; k < c.count; ++k) {
    uint32_t word = 0;
    uint64_t address = c.space == MemorySpace::Global ? uint64_t(c.address) + k
                                                      : uint64_t(c.address) + 4 * k;
    bool ok = c.space == MemorySpace::Global ? address < machine_.globalWords()
                                             : address + 4 <= size;
    if (k % 4 == 0)
      out_ << (k ? "\n" : "") << (c.space == MemorySpace::Global ? "global:" : "local:")
           << hex8(static_cast<uint32_t>(address)) << ":";
    if (!ok) {
      out_ << "\nCannot access " << (c.space == MemorySpace::Global ? "global word " : "local address ")
           << hex8(static_cast<uint32_t>(address))
           << (c.space == MemorySpace::Global
                   ? " (global memory has " + std::to_string(machine_.globalWords()) + " words)"
                   : " (the local store has " + std::to_string(size) + " bytes)")
           << "\n";
      return;
    }
    if (c.space == MemorySpace::Global)
      word = machine_.readGlobal(static_cast<uint32_t>(address));
    else
      local(static_cast<uint32_t>(address), word);
    char buf[32];
    switch (c.format) {
    case 'd':
      std::snprintf(buf, sizeof buf, "\t%d", static_cast<int32_t>(word));
      break;
    case 'u':
      std::snprintf(buf, sizeof buf, "\t%u", word);
      break;
    case 'f':
      std::snprintf(buf, sizeof buf, "\t%.9g", std::bit_cast<float>(word));
      break;
    default:
      std::snprintf(buf, sizeof buf, "\t0x%08x", word);
    }
    out_ << buf;
  }
  out_ << "\n";
}

void Session::list(const std::string &location) {
  std::string file = listFile_;
  uint32_t center = 0;
  if (!location.empty()) {
    size_t colon = location.rfind(':');
    std::string lineText = colon == std::string::npos ? location : location.substr(colon + 1);
    if (colon != std::string::npos)
      file = location.substr(0, colon);
    bool isLine = !lineText.empty() && lineText.size() < 9 &&
                  std::all_of(lineText.begin(), lineText.end(),
                              [](char c) { return c >= '0' && c <= '9'; });
    if (isLine) {
      center = static_cast<uint32_t>(std::stoul(lineText));
    } else {
      std::vector<uint32_t> a = info_.functionAddresses(location);
      if (a.empty())
        throw CommandError("no function or line \"" + location + "\"");
      FrameRegisters r;
      r.pc = a.front();
      std::vector<Frame> f = info_.backtrace(r, [](uint32_t, uint32_t &) { return false; }, 1);
      if (f.empty() || f[0].file.empty())
        throw CommandError("no source for \"" + location + "\"");
      file = f[0].file;
      center = f[0].line;
    }
    if (file.empty()) {
      uint32_t resolved = 0;
      std::string name, problem;
      if (!info_.lineAddresses("", 1, resolved, name, problem).empty())
        file = name;
    }
    listNext_ = center > 5 ? center - 5 : 1;
  } else if (listNext_ == 0) {
    std::vector<Frame> f = frames();
    if (f.empty() || f[0].file.empty())
      throw CommandError("no source line to list (no debug information here)");
    file = f[0].file;
    listNext_ = f[0].line > 5 ? f[0].line - 5 : 1;
  }
  if (file.empty())
    throw CommandError("no source file to list");
  std::string text = info_.sourceLines(file, listNext_, listNext_ + 9);
  if (text.empty())
    throw CommandError("cannot read lines " + std::to_string(listNext_) + "- of " + file);
  out_ << text;
  listFile_ = file;
  listNext_ += 10;
}

bool Session::execute(const std::string &line) {
  Command c = parseCommand(line);
  std::vector<Frame> f;
  auto selectedFrame = [&]() -> const Frame & {
    f = frames();
    if (f.empty())
      throw CommandError("no frame: the thread is outside any known code");
    if (frame_ >= f.size())
      frame_ = f.size() - 1;
    return f[frame_];
  };
  switch (c.kind) {
  case CommandKind::Empty:
    return true;
  case CommandKind::Help:
    out_ << helpText();
    return true;
  case CommandKind::Quit:
    quit_ = true;
    return false;
  case CommandKind::Break:
    addBreakpoint(c.argument);
    return true;
  case CommandKind::Watch:
    addWatchpoint(c);
    return true;
  case CommandKind::Delete: {
    if (!c.hasNumber) {
      breakpoints_.clear();
      std::fill(breakAt_.begin(), breakAt_.end(), 0);
      breakWords_ = 0;
      out_ << "Deleted all breakpoints and watchpoints.\n";
      return true;
    }
    auto it = std::find_if(breakpoints_.begin(), breakpoints_.end(),
                           [&](const Breakpoint &b) { return b.number == c.number; });
    if (it == breakpoints_.end())
      throw CommandError("no breakpoint number " + std::to_string(c.number));
    breakpoints_.erase(it);
    std::fill(breakAt_.begin(), breakAt_.end(), 0);
    breakWords_ = 0;
    for (const Breakpoint &b : breakpoints_)
      for (uint32_t a : b.addresses)
        breakWords_ += !breakAt_[(a - program_.textBase) / 4]++;
    out_ << "Deleted " << c.number << ".\n";
    return true;
  }
  case CommandKind::InfoBreakpoints:
    if (breakpoints_.empty())
      out_ << "No breakpoints or watchpoints.\n";
    for (const Breakpoint &b : breakpoints_) {
      out_ << b.number << "\t" << (b.watch ? "watchpoint" : "breakpoint") << "\t" << b.where;
      if (!b.watch) {
        out_ << " at";
        for (size_t k = 0; k < b.addresses.size() && k < 8; ++k)
          out_ << " " << hex8(b.addresses[k]);
      }
      out_ << "\t(hit " << b.hits << " time" << (b.hits == 1 ? "" : "s") << ")\n";
    }
    return true;
  case CommandKind::Run:
  case CommandKind::Continue:
  case CommandKind::Step:
  case CommandKind::Next:
  case CommandKind::Stepi:
  case CommandKind::Finish:
    return !startAction(c);
  case CommandKind::Print: {
    const Frame &fr = selectedFrame();
    std::string v = info_.evaluate(c.argument, fr, localReader(selected_), c.format);
    out_ << c.argument << " = " << v << "\n";
    return true;
  }
  case CommandKind::InfoRegisters:
    showRegisters(c.argument);
    return true;
  case CommandKind::InfoLocals:
  case CommandKind::InfoArgs: {
    const Frame &fr = selectedFrame();
    bool args = c.kind == CommandKind::InfoArgs;
    std::vector<Variable> vars = info_.variables(fr, localReader(selected_), args, !args);
    if (vars.empty())
      out_ << (args ? "No arguments.\n" : "No locals.\n");
    for (const Variable &v : vars)
      out_ << v.name << " = " << v.text << "\n";
    return true;
  }
  case CommandKind::InfoFrame: {
    const Frame &fr = selectedFrame();
    out_ << "Stack level " << frame_ << ", pc = " << hex8(fr.pc) << " in " << fr.function
         << (fr.inlined ? " (inlined)" : "") << "; sp = " << hex8(fr.regs.value[2]) << "\n";
    return true;
  }
  case CommandKind::InfoThreads:
    showThreads();
    return true;
  case CommandKind::Examine:
    examine(c);
    return true;
  case CommandKind::Backtrace: {
    f = frames();
    size_t n = c.hasNumber ? std::min<size_t>(c.number, f.size()) : f.size();
    for (size_t k = 0; k < n; ++k)
      out_ << frameLine(f[k], k, true) << "\n";
    if (f.empty())
      out_ << "No stack.\n";
    else if (n < f.size())
      out_ << "(More stack frames follow...)\n";
    return true;
  }
  case CommandKind::Frame:
  case CommandKind::Up:
  case CommandKind::Down: {
    f = frames();
    if (f.empty())
      throw CommandError("no stack");
    size_t target = frame_;
    if (c.kind == CommandKind::Frame && c.hasNumber)
      target = c.number;
    else if (c.kind == CommandKind::Up)
      target = frame_ + c.count;
    else if (c.kind == CommandKind::Down) {
      if (c.count > frame_)
        throw CommandError("Bottom (innermost) frame selected; you cannot go down.");
      target = frame_ - c.count;
    }
    if (target >= f.size())
      throw CommandError(c.kind == CommandKind::Up
                             ? "Initial frame selected; you cannot go up."
                             : "no frame " + std::to_string(target) + " (there are " +
                                   std::to_string(f.size()) + ")");
    frame_ = target;
    out_ << frameLine(f[frame_], frame_, true) << "\n";
    if (!f[frame_].file.empty())
      out_ << sourceLine(f[frame_].file, f[frame_].line);
    return true;
  }
  case CommandKind::Thread: {
    if (!c.hasNumber) {
      out_ << "[Current thread is " << selected_ << "]\n";
      return true;
    }
    if (c.number >= machine_.numThreads())
      throw CommandError("no thread " + std::to_string(c.number) + " (threads 0-" +
                         std::to_string(machine_.numThreads() - 1) + ")");
    selected_ = c.number;
    frame_ = 0;
    const sim::ThreadState &t = machine_.thread(selected_);
    out_ << "[Switching to thread " << selected_ << " (TM " << t.core << "), "
         << statusText(t.status) << "]\n";
    f = frames();
    if (!f.empty())
      out_ << frameLine(f[0], 0, true) << "\n";
    if (!f.empty() && !f[0].file.empty())
      out_ << sourceLine(f[0].file, f[0].line);
    return true;
  }
  case CommandKind::List:
    list(c.argument);
    return true;
  }
  return true;
}

bool Session::prompt() {
  if (sink_) // what the held thread printed so far, so a step over a print shows it
    for (uint32_t id : {selected_}) {
      sim::ThreadState &t = const_cast<sim::ThreadState &>(machine_.thread(id));
      if (!t.output.empty()) {
        out_.flush();
        (*sink_)(t.output);
        t.output.clear();
      }
    }
  for (;;) {
    out_ << "(trax-db) ";
    out_.flush();
    std::string line;
    if (!std::getline(*options_.in, line)) {
      out_ << (options_.echo ? "" : "\n") << "[end of input: quit]\n";
      quit_ = true;
      return false;
    }
    if (options_.echo)
      out_ << line << "\n";
    try {
      if (!execute(line))
        return !quit_;
    } catch (const CommandError &e) {
      out_ << "error: " << e.what() << "\n";
    } catch (const std::exception &e) {
      out_ << "error: " << e.what() << "\n";
    }
  }
}

int Session::run(const sim::OutputSink &sink) {
  sink_ = &sink;
  out_ << "trax-sim debugger: " << program_.name << ", " << machine_.numThreads()
       << (machine_.numThreads() == 1 ? " thread" : " threads") << "; debugging thread "
       << selected_ << " (help for commands)\n";
  if (!info_.hasLines())
    out_ << "(" << info_.problem() << ")\n";
  if (!prompt())
    return 0;
  sim::RunResult result = machine_.run(sink, this);
  phase_ = Phase::Ended;
  out_.flush();
  if (result.stopped)
    return 0;
  int status = 0;
  if (result.fault) {
    out_ << "\nThe program faulted: " << result.fault->message << "\n";
    if (result.fault->thread < machine_.numThreads() &&
        result.fault->kind != sim::FaultKind::Deadlock) {
      selected_ = result.fault->thread;
      reportStop("", true);
    }
    status = 1;
  } else {
    out_ << "\n[All " << machine_.numThreads() << " threads halted; " << result.stats.instructions
         << " instructions]\n";
  }
  mode_ = Mode::None;
  prompt(); // post mortem: inspect, then quit
  return status;
}

} // namespace trax::debugger
