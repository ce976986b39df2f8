// A validated TRaX executable (docs/isa.md "Executables"), independent of the
// chip it runs on.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace trax::sim {

// A malformed, truncated or unsupported file; the message names the file and
// the problem.
struct LoadError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr uint16_t EM_TRAX = 0x5452;
inline constexpr uint32_t EF_TRAX_FMA = 1u << 0;
inline constexpr uint32_t EF_TRAX_APPROX = 1u << 1;
// Local-store addresses below this are never mapped (null-pointer dereferences
// fault).
inline constexpr uint32_t LocalStoreBase = 256;

struct DataSegment {
  uint32_t vaddr = 0;
  uint32_t memSize = 0;
  std::vector<uint8_t> bytes; // p_filesz bytes; the rest up to memSize is zero
};

struct Program {
  std::string name;           // the file name, for messages
  uint32_t textBase = 0;      // byte address of text[0]
  std::vector<uint32_t> text; // instruction words
  uint32_t entry = 0;         // byte address
  std::vector<DataSegment> data;
  uint32_t flags = 0;               // e_flags
  std::optional<uint64_t> slotMask; // from .trax.slots
  // First local-store byte above the loaded data (at least LocalStoreBase); the
  // stack must stay at or above it.
  uint32_t dataEnd = LocalStoreBase;
};

// Parses and validates an ELF image. Throws LoadError("NAME: ...").
Program loadProgram(std::span<const uint8_t> image, const std::string &name);
// Reads and loads a file. Throws LoadError for a missing or unreadable file
// too.
Program loadProgramFile(const std::string &path);

} // namespace trax::sim
