// The debugger's command language (docs/debugger.md): gdb's names and abbreviations, parsed
// from one line of text with no other state, so the parser can be tested and fuzzed alone.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace trax::debugger {

// A line that is not a command; what() says what is wrong, in one line.
struct CommandError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class CommandKind {
  Empty,           // blank line or comment: repeats nothing (scripts stay exact)
  Break,           // break LOCATION (file:line, line, function, *ADDRESS)
  Delete,          // delete [N]: a breakpoint or watchpoint, or all of them
  Run,             // run: start (the same as continue once started)
  Continue,        // continue [N]: until the N-th next stop
  Step,            // step [N] source lines, into calls
  Next,            // next [N] source lines, over calls
  Stepi,           // stepi [N] instructions
  Finish,          // finish: until the current frame returns
  Print,           // print[/FMT] EXPRESSION
  InfoRegisters,   // info registers [REG]
  InfoLocals,      // info locals
  InfoArgs,        // info args
  InfoBreakpoints, // info breakpoints (and watchpoints)
  InfoThreads,     // info threads
  InfoFrame,       // info frame
  Examine,         // x/N[FMT] SPACE:ADDRESS
  Backtrace,       // backtrace [N]
  Frame,           // frame N (up, down too)
  Up,
  Down,
  Watch,           // watch SPACE:ADDRESS
  Thread,          // thread [N]
  List,            // list [LOCATION]
  Quit,
  Help,
};

enum class MemorySpace { Global, Local };

struct Command {
  CommandKind kind = CommandKind::Empty;
  std::string argument;   // Break/List location, Print expression, InfoRegisters register
  uint64_t count = 1;     // repeat count (step, next, stepi, continue, x, bt, up, down)
  bool hasNumber = false; // Delete, Thread, Frame, Backtrace: a number was given
  uint32_t number = 0;
  char format = 0;        // print/x, x/4x: 'x' hex, 'd' signed, 'u' unsigned, 'f' float
  MemorySpace space = MemorySpace::Global; // Examine, Watch
  uint32_t address = 0;   // Examine, Watch: word address (global) or byte address (local)
};

// Parses one line. Throws CommandError for an unknown command, a missing or malformed
// argument, or a number out of range. Never anything else.
Command parseCommand(std::string_view line);

// "global:0x29" / "g:41" / "local:0xff00" / "l:256" (the space is required).
void parseSpaceAddress(std::string_view text, MemorySpace &space, uint32_t &address);

// The help text (one line per command).
const char *helpText();

} // namespace trax::debugger
