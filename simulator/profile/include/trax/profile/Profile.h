// A source-level profile: the collector's (context, pc) counts resolved through
// DWARF (or ELF symbols without it) into functions, source lines, pcs and
// folded call stacks, and the files trax-sim --profile writes
// (docs/profiler.md).
#pragma once

#include "trax/debuginfo/SourceMap.h"
#include "trax/profile/Collector.h"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace trax::profile {

// A profile file that cannot be written.
struct ProfileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Stall cycles by cause per pc, from the cycle-level model; empty in the
// functional one.
struct StallTable {
  std::vector<std::string> causes;
  std::vector<std::vector<uint64_t>> byPc; // [decoded pc][cause]
};

struct ProfileInput {
  std::string program; // path, for the report
  uint32_t textBase = 0, textWords = 0;
  const Collector *collector = nullptr;
  const debuginfo::SourceMap *map = nullptr;
  StallTable stalls;
  uint64_t chipCycles =
      0; // the run's cycles (cycle-level model), for the report
};

struct Counts {
  uint64_t instructions = 0, cycles = 0;
  std::vector<uint64_t> stalls; // by StallTable cause (self counts only)
};

// One frame as the profile names it.
struct Frame {
  std::string function; // DWARF name, else the ELF symbol, else "0x<pc>"
  std::string file,
      path; // file as DWARF gives it, path absolute (empty without DWARF)
  uint32_t line = 0;
};

struct FunctionRow {
  std::string name;
  Counts self;  // instructions whose innermost frame is this function
  Counts total; // ... with it anywhere on the stack (inline chain or dynamic
                // calls)
};

struct LineRow {
  std::string file, path, function;
  uint32_t line = 0;
  Counts self, total; // total: the line anywhere on the stack (call sites,
                      // inlining sites)
};

struct PcRow {
  uint32_t address = 0;
  Counts self;
  Frame where; // innermost frame
};

struct Profile {
  std::string program;
  bool timed =
      false; // counts include cycles (cycle-level model); weight is cycles
  bool debugInfo = false; // line data present
  std::string note;       // e.g. why there is no line data
  Counts totals;
  uint64_t chipCycles = 0;
  std::vector<std::string> stallCauses;
  std::vector<FunctionRow> functions; // by self weight, heaviest first
  std::vector<LineRow> lines;         // by self weight, heaviest first
  std::vector<PcRow> pcs;             // by address
  std::vector<std::pair<std::string, uint64_t>>
      folded; // "root;...;leaf" -> weight, sorted

  uint64_t weight(const Counts &c) const {
    return timed ? c.cycles : c.instructions;
  }
  const char *weightName() const { return timed ? "cycles" : "instructions"; }

  static Profile build(const ProfileInput &input);
};

// The files of `trax-sim --profile FILE`: FILE (JSON), FILE.folded,
// FILE.annotated.txt.
std::string profileJson(const Profile &p);
std::string foldedText(const Profile &p);
std::string annotatedText(const Profile &p);
// Writes the three files; throws ProfileError naming the file that cannot be
// written.
void writeProfileFiles(const Profile &p, const std::string &file);
// The short summary for stderr: the top functions and lines.
std::string summaryText(const Profile &p, const std::string &file,
                        size_t top = 5);

} // namespace trax::profile
