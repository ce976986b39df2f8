#include "trax/debugger/Command.h"

#include <array>
#include <cctype>
#include <charconv>
#include <vector>

namespace trax::debugger {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
    s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
    s.remove_suffix(1);
  return s;
}

// Splits off the first word (up to a space or '/').
std::string_view firstWord(std::string_view &rest) {
  size_t end = 0;
  while (end < rest.size() && !std::isspace(static_cast<unsigned char>(rest[end])) &&
         rest[end] != '/')
    ++end;
  std::string_view word = rest.substr(0, end);
  rest = rest.substr(end);
  return word;
}

std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (char c : s.substr(0, 60))
    out += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  if (s.size() > 60)
    out += "...";
  return out + "\"";
}

// A decimal or 0x-hexadecimal number that fits `limit`.
uint64_t parseNumber(std::string_view text, const char *what, uint64_t limit) {
  text = trim(text);
  int base = 10;
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
    base = 16;
    text.remove_prefix(2);
  }
  uint64_t value = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value, base);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size())
    throw CommandError(std::string(what) + " must be a number, not " + quoted(text));
  if (value > limit)
    throw CommandError(std::string(what) + " " + std::string(text) + " is too large (at most " +
                       std::to_string(limit) + ")");
  return value;
}

struct Name {
  const char *full;
  const char *shortest; // the shortest accepted abbreviation (a prefix of full)
  CommandKind kind;
};

// Like gdb: any prefix of the full name at least as long as `shortest`.
constexpr std::array<Name, 23> Names{{
    {"break", "b", CommandKind::Break},
    {"delete", "d", CommandKind::Delete},
    {"run", "r", CommandKind::Run},
    {"continue", "c", CommandKind::Continue},
    {"step", "s", CommandKind::Step},
    {"next", "n", CommandKind::Next},
    {"stepi", "stepi", CommandKind::Stepi},
    {"si", "si", CommandKind::Stepi},
    {"finish", "fin", CommandKind::Finish},
    {"print", "p", CommandKind::Print},
    {"x", "x", CommandKind::Examine},
    {"backtrace", "ba", CommandKind::Backtrace},
    {"bt", "bt", CommandKind::Backtrace},
    {"where", "where", CommandKind::Backtrace},
    {"frame", "f", CommandKind::Frame},
    {"up", "up", CommandKind::Up},
    {"down", "do", CommandKind::Down},
    {"watch", "wa", CommandKind::Watch},
    {"thread", "t", CommandKind::Thread},
    {"list", "l", CommandKind::List},
    {"quit", "q", CommandKind::Quit},
    {"help", "h", CommandKind::Help},
    {"info", "i", CommandKind::Empty}, // handled apart: it takes a subcommand
}};

bool matches(std::string_view word, const Name &n) {
  std::string_view full = n.full, shortest = n.shortest;
  return word.size() >= shortest.size() && word.size() <= full.size() &&
         full.substr(0, word.size()) == word;
}

CommandKind infoKind(std::string_view word) {
  struct Sub {
    const char *full, *shortest;
    CommandKind kind;
  };
  static constexpr Sub Subs[] = {
      {"registers", "r", CommandKind::InfoRegisters},
      {"locals", "lo", CommandKind::InfoLocals},
      {"args", "a", CommandKind::InfoArgs},
      {"breakpoints", "b", CommandKind::InfoBreakpoints},
      {"watchpoints", "wat", CommandKind::InfoBreakpoints},
      {"threads", "th", CommandKind::InfoThreads},
      {"frame", "f", CommandKind::InfoFrame},
  };
  for (const Sub &s : Subs) {
    std::string_view full = s.full, shortest = s.shortest;
    if (word.size() >= shortest.size() && word.size() <= full.size() &&
        full.substr(0, word.size()) == word)
      return s.kind;
  }
  throw CommandError("unknown info command " + quoted(word) +
                     " (info registers, locals, args, breakpoints, threads, frame)");
}

// "/x", "/4x", "/8": a count and a format letter after the command name.
void parseSlash(std::string_view &rest, Command &c, bool allowCount) {
  if (rest.empty() || rest[0] != '/')
    return;
  rest.remove_prefix(1);
  size_t end = 0;
  while (end < rest.size() && !std::isspace(static_cast<unsigned char>(rest[end])))
    ++end;
  std::string_view spec = rest.substr(0, end);
  rest = rest.substr(end);
  size_t digits = 0;
  while (digits < spec.size() && std::isdigit(static_cast<unsigned char>(spec[digits])))
    ++digits;
  if (digits) {
    if (!allowCount)
      throw CommandError("print takes a format letter after '/', not a count");
    c.count = parseNumber(spec.substr(0, digits), "the count", 4096);
    if (c.count == 0)
      throw CommandError("the count must be at least 1");
  }
  std::string_view letters = spec.substr(digits);
  if (letters.size() > 1)
    throw CommandError("one format letter after '/' (x, d, u or f), not " + quoted(letters));
  if (!letters.empty()) {
    char f = letters[0];
    if (f != 'x' && f != 'd' && f != 'u' && f != 'f')
      throw CommandError("unknown format letter " + quoted(letters) + " (x, d, u or f)");
    c.format = f;
  }
  if (spec.empty())
    throw CommandError("a count or format letter must follow '/'");
}

void noArgument(std::string_view rest, const char *name) {
  if (!trim(rest).empty())
    throw CommandError(std::string(name) + " takes no argument (got " + quoted(trim(rest)) +
                       ")");
}

void optionalCount(std::string_view rest, Command &c, const char *what) {
  rest = trim(rest);
  if (!rest.empty()) {
    c.count = parseNumber(rest, what, 1u << 30);
    if (c.count == 0)
      throw CommandError(std::string(what) + " must be at least 1");
  }
}

void optionalNumber(std::string_view rest, Command &c, const char *what) {
  rest = trim(rest);
  if (!rest.empty()) {
    c.number = static_cast<uint32_t>(parseNumber(rest, what, 0xffffffffu));
    c.hasNumber = true;
  }
}

} // namespace

void parseSpaceAddress(std::string_view text, MemorySpace &space, uint32_t &address) {
  text = trim(text);
  size_t colon = text.find(':');
  if (colon == std::string_view::npos)
    throw CommandError("expected SPACE:ADDRESS (global:41, local:0xff00), not " +
                       quoted(text));
  std::string_view name = trim(text.substr(0, colon));
  if (name == "global" || name == "g")
    space = MemorySpace::Global;
  else if (name == "local" || name == "l")
    space = MemorySpace::Local;
  else
    throw CommandError("unknown memory space " + quoted(name) +
                       " (global: word addresses, local: byte addresses)");
  address = static_cast<uint32_t>(parseNumber(text.substr(colon + 1), "the address", 0xffffffffu));
}

Command parseCommand(std::string_view line) {
  Command c;
  std::string_view rest = trim(line);
  if (rest.empty() || rest[0] == '#')
    return c;
  std::string_view word = firstWord(rest);
  if (word.empty())
    throw CommandError("expected a command name before '/' (try help)");
  const Name *found = nullptr;
  for (const Name &n : Names)
    if (matches(word, n)) {
      found = &n;
      break;
    }
  if (!found)
    throw CommandError("unknown command " + quoted(word) + " (try help)");
  if (std::string_view(found->full) == "info") {
    std::string_view sub = trim(rest);
    std::string_view subWord = firstWord(sub);
    if (subWord.empty())
      throw CommandError("info needs a subcommand (registers, locals, args, breakpoints, "
                         "threads, frame)");
    c.kind = infoKind(subWord);
    c.argument = std::string(trim(sub));
    if (c.kind != CommandKind::InfoRegisters)
      noArgument(sub, "this info command");
    return c;
  }
  c.kind = found->kind;
  if (!rest.empty() && rest[0] == '/' && c.kind != CommandKind::Print &&
      c.kind != CommandKind::Examine)
    throw CommandError(std::string(found->full) + " takes no /FORMAT");
  switch (c.kind) {
  case CommandKind::Break:
    c.argument = std::string(trim(rest));
    if (c.argument.empty())
      throw CommandError("break needs a location: FILE:LINE, LINE, FUNCTION or *ADDRESS");
    break;
  case CommandKind::List:
    c.argument = std::string(trim(rest));
    break;
  case CommandKind::Print:
    parseSlash(rest, c, false);
    c.argument = std::string(trim(rest));
    if (c.argument.empty())
      throw CommandError("print needs an expression (a variable, $register, *pointer, ...)");
    break;
  case CommandKind::Examine:
    parseSlash(rest, c, true);
    parseSpaceAddress(rest, c.space, c.address);
    break;
  case CommandKind::Watch:
    parseSpaceAddress(rest, c.space, c.address);
    break;
  case CommandKind::Step:
  case CommandKind::Next:
  case CommandKind::Stepi:
  case CommandKind::Continue:
  case CommandKind::Up:
  case CommandKind::Down:
    optionalCount(rest, c, "the count");
    break;
  case CommandKind::Backtrace:
  case CommandKind::Delete:
  case CommandKind::Thread:
  case CommandKind::Frame:
    optionalNumber(rest, c,
                   c.kind == CommandKind::Thread      ? "the thread"
                   : c.kind == CommandKind::Backtrace ? "the frame count"
                   : c.kind == CommandKind::Frame     ? "the frame"
                                                      : "the breakpoint number");
    break;
  default:
    noArgument(rest, found->full);
    break;
  }
  return c;
}

const char *helpText() {
  return "break LOCATION     (b) stop at FILE:LINE, LINE, FUNCTION or *ADDRESS\n"
         "delete [N]         (d) remove breakpoint/watchpoint N, or all\n"
         "run                (r) start the program (then the same as continue)\n"
         "continue [N]       (c) run until the next stop (the N-th)\n"
         "step [N]           (s) next source line, entering calls\n"
         "next [N]           (n) next source line in this function, over calls\n"
         "stepi [N]          (si) one instruction\n"
         "finish             (fin) until the selected frame returns\n"
         "print[/x|d|u|f] E  (p) a local, $register ($pc $sp $a0 $r5), *pointer, a.field, a[i]\n"
         "x/N[x|d|u|f] SPACE:ADDRESS   N words of global:WORD or local:BYTE memory\n"
         "watch SPACE:ADDRESS (wa) stop when that word changes\n"
         "backtrace [N]      (bt) the call chain, inlined frames included\n"
         "frame [N], up, down  select a frame for print and info locals\n"
         "info registers [R] | locals | args | breakpoints | threads | frame\n"
         "thread [N]         (t) debug thread N from now on (or show the current one)\n"
         "list [LOCATION]    (l) source around the stop or LOCATION\n"
         "quit               (q) stop the simulation\n";
}

} // namespace trax::debugger
