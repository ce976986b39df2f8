// What the debugger reads from a program's DWARF (trax-cc -g) with libLLVM: line tables for
// breakpoints and stepping, call-frame information for backtraces, variables and their types
// for print and info locals. The header needs no LLVM.
#pragma once

#include "trax/debuginfo/SourceMap.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace trax::debugger {

// One line-table row: the code from `address` up to the next row is `file`:`line`.
struct LineRow {
  uint32_t address = 0;
  uint32_t line = 0;
  uint32_t fileIndex = 0; // into ProgramInfo::files()
  bool isStmt = false;
  bool endSequence = false;
  bool prologueEnd = false; // the first instruction after a function's prologue
};

// The registers of one frame as far as they are known (callee-saved ones restored by CFI).
struct FrameRegisters {
  uint32_t pc = 0;
  uint32_t value[64] = {};
  bool known[64] = {};
};

// Reads a 32-bit word of the thread's local store; false outside it.
using LocalReader = std::function<bool(uint32_t address, uint32_t &word)>;

// One frame of a backtrace: a physical frame (a function's activation) or a function
// inlined into it at this pc (then `inlined` and the same registers as its physical frame).
struct Frame {
  uint32_t pc = 0; // the frame's pc; for callers the return address
  bool inlined = false;
  bool caller = false;      // not the innermost physical frame: pc is a return address
  unsigned inlineDepth = 0; // 0: innermost in the physical frame
  std::string function, file;
  uint32_t line = 0, column = 0;
  FrameRegisters regs;
};

struct Variable {
  std::string name;
  bool parameter = false;
  std::string text; // "3", "{x = 1, y = 2}", "<optimized out>", "<not available: ...>"
};

class ProgramInfo {
public:
  // Reads the file's DWARF. A program without -g gives an object with no lines; `problem()`
  // then says why.
  static std::unique_ptr<ProgramInfo> load(const std::string &path);
  ~ProgramInfo();

  bool hasLines() const;
  const std::string &problem() const { return problem_; }
  const std::vector<std::string> &files() const { return files_; }
  // Rows in address order (all units).
  const std::vector<LineRow> &rows() const { return rows_; }
  // The row that covers `pc`, or null.
  const LineRow *rowAt(uint32_t pc) const;

  // Addresses of a breakpoint at `file`:`line` (file matched by its tail, "" = the main
  // unit's file): the first address of every block of rows of that line, inlined copies
  // included. When the line has no code, the next line that has some; `resolvedLine` says
  // which. Empty if no file matches (`problem` then says which files there are).
  std::vector<uint32_t> lineAddresses(const std::string &file, uint32_t line,
                                      uint32_t &resolvedLine, std::string &fileName,
                                      std::string &problem) const;
  // Entry points (after the prologue) of function `name`, and of every place it was inlined.
  std::vector<uint32_t> functionAddresses(const std::string &name) const;

  // The frames at a stopped thread, innermost first, physical frames unwound through CFI
  // (or ra/sp for a leaf without any). `atReturn`: the innermost frame stands at its return
  // instruction, after the epilogue (its ra and sp are the caller's already).
  std::vector<Frame> backtrace(const FrameRegisters &regs, const LocalReader &local,
                               unsigned maxFrames = 64, bool atReturn = false) const;

  // The variables visible in `frame` (parameters first). `params`/`locals` select which.
  std::vector<Variable> variables(const Frame &frame, const LocalReader &local, bool params,
                                  bool locals) const;
  // Whether the function of physical frame `frame` returns a 32-bit float,
  // which the calling convention returns in t0 (r12) rather than a0
  // (docs/isa.md).
  bool returnsFloat(const Frame &frame, const LocalReader &local) const;
  // Evaluates a print expression in `frame`: NAME, $REG, *E, &NAME, E.FIELD, E[N], E->FIELD,
  // a number. Throws std::runtime_error with a one-line reason.
  std::string evaluate(const std::string &expression, const Frame &frame,
                       const LocalReader &local, char format) const;

  // Source lines [first, last] of a file, numbered; "" when the file cannot be read.
  std::string sourceLines(const std::string &file, uint32_t first, uint32_t last) const;
  // The file name a row refers to, as the line table spells it (full path).
  std::string fullPath(uint32_t fileIndex) const;

  // The ELF function symbol holding pc (debuginfo::SourceMap::symbolAt: no DWARF needed),
  // "" when none.
  std::string symbolAt(uint32_t pc) const;

  struct Impl;

private:
  std::unique_ptr<debuginfo::SourceMap> symbols_;
  ProgramInfo() = default;
  std::unique_ptr<Impl> impl_;
  std::string problem_;
  std::vector<std::string> files_;     // short names (relative to the compilation directory)
  std::vector<std::string> fullPaths_; // absolute where known
  std::vector<LineRow> rows_;
};

} // namespace trax::debugger
