// Source locations of TRaX program addresses, from the DWARF an executable carries
// (trax-cc -g; trax-ld keeps .debug_*). Read with libLLVM's DWARF reader; the header itself
// needs no LLVM, so trax-sim's files do not pay for LLVM's headers.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace trax::debuginfo {

// One frame of a source location: the innermost function first, then the functions it was
// inlined into.
struct SourceFrame {
  std::string function; // short name; empty when DWARF has none
  std::string file;     // relative to the compilation directory when under it
  uint32_t line = 0, column = 0;
  std::string path; // the file's absolute path (to read the source); empty when unknown
};

// An ELF function symbol (STT_FUNC): what a program without DWARF can still be profiled by.
struct FunctionSymbol {
  std::string name; // demangled
  uint32_t address = 0, size = 0;
};

class SourceMap {
public:
  // Keeps the bytes; nothing is parsed until a lookup.
  static SourceMap fromImage(std::span<const uint8_t> elf, const std::string &name);
  static SourceMap fromFile(const std::string &path);

  SourceMap(SourceMap &&) noexcept;
  SourceMap &operator=(SourceMap &&) noexcept;
  ~SourceMap();

  // In-process lookups, for executables this toolchain just wrote (the profiler): the frames
  // for byte address `pc`, innermost first, or none.
  std::vector<SourceFrame> frames(uint32_t pc) const;
  // The ELF function symbol whose [address, address + size) holds `pc` (the nearest one
  // below when sizes are 0), or null. Needs no DWARF (SourceLookups.cpp).
  const FunctionSymbol *symbolAt(uint32_t pc) const;
  // Every address that the line table gives as the start of a statement of `file`:`line`,
  // inlined copies included, ascending. `file` matches a table path equal to it or ending
  // in "/" + file. Empty without DWARF.
  std::vector<uint32_t> addresses(const std::string &file, uint32_t line) const;
  // True when the program has a usable line table (frames() can find something).
  bool hasDebugInfo() const;

  // "deref at fault.cpp:2:45, inlined into trax_main at fault.cpp:5:10", or "".
  std::string describe(uint32_t pc) const;

  // describe() of each pc, computed in a child process: LLVM 19's DWARF reader can crash on
  // damaged sections (docs/reliability.md), and a fault report must not crash because of its
  // decoration. Gives "" for every pc, and sets problem(), when the child fails.
  std::vector<std::string> describeIsolated(const std::vector<uint32_t> &pcs) const;

  // Why the last lookup found no debug information ("" when it found some).
  const std::string &problem() const { return problem_; }

private:
  SourceMap() = default;
  struct Impl;
  void parse() const;
  std::vector<uint8_t> bytes_;
  std::string name_;
  mutable std::unique_ptr<Impl> impl_;
  mutable bool parsed_ = false;
  mutable std::string problem_;
  mutable std::vector<FunctionSymbol> symbols_;
  mutable bool symbolsRead_ = false;
};

} // namespace trax::debuginfo
