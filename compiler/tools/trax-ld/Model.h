// The linker's view of its inputs and output: input sections and symbols read
// from ELF32 relocatable objects, global symbols after resolution, and output
// sections after layout.
#pragma once

#include "llvm/ADT/ArrayRef.h"
#include "llvm/ADT/StringRef.h"
#include "llvm/Support/MemoryBuffer.h"

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace traxld {

struct ObjectFile;
struct OutputSection;
struct Symbol;

// The TRaX relocation types of docs/isa.md "Executables".
enum RelocationType : uint32_t {
  R_TRAX_NONE = 0,
  R_TRAX_32 = 1,
  R_TRAX_HI20 = 2,
  R_TRAX_LO12 = 3,
  R_TRAX_BRANCH = 4,
  R_TRAX_JUMP = 5,
};
const char *relocationName(uint32_t Type);

constexpr uint16_t EM_TRAX = 0x5452;
constexpr uint32_t EF_TRAX_FMA = 1;
constexpr uint32_t EF_TRAX_APPROX = 2;

struct Relocation {
  uint32_t Offset;
  uint32_t Type;
  uint32_t SymbolIndex;
  int64_t Addend;
};

// The largest section or COMMON alignment accepted: the default local store's
// size. A larger one cannot be honoured there, and padding the executable to it
// would write gigabytes for a corrupt sh_addralign.
constexpr uint32_t MaxAlignment = 65536;

// Which output section an input section goes to.
enum class OutputKind { Text, Rodata, Data, Bss, Slots, Debug, None };

struct InputSection {
  ObjectFile *File = nullptr;
  unsigned Index = 0;
  std::string Name;
  uint32_t Type = 0;
  uint64_t Flags = 0;
  uint32_t Alignment = 1;
  uint32_t Size = 0;
  llvm::ArrayRef<uint8_t> Contents; // empty for SHT_NOBITS
  OutputKind Kind = OutputKind::None;
  std::vector<Relocation> Relocations;
  bool Discarded = false; // a duplicate COMDAT group member
  bool Live = true;       // false when --gc-sections removed it
  OutputSection *Output = nullptr;
  uint32_t OutputOffset = 0;
};

struct InputSymbol {
  std::string Name;
  uint8_t Binding = 0;
  uint8_t Type = 0;
  uint16_t SectionIndex = 0;
  uint32_t Value = 0;
  uint32_t Size = 0;
  InputSection *Section =
      nullptr;              // null for undefined, absolute and common symbols
  Symbol *Global = nullptr; // set for global and weak symbols
};

struct ObjectFile {
  std::string Name; // "a.o" or "libx.a(a.o)"
  llvm::StringRef Bytes;
  uint32_t ElfFlags = 0;
  std::vector<std::unique_ptr<InputSection>>
      Sections;                     // by section index; null if ignored
  std::vector<InputSymbol> Symbols; // by symbol index
  bool Included =
      true; // archive members start excluded until something needs them
  // COMDAT groups of this object: signature -> member section indices.
  std::map<std::string, std::vector<unsigned>> Groups;
};

// A global symbol after resolution across every included object.
struct Symbol {
  std::string Name;
  ObjectFile *Definer = nullptr; // null while undefined
  InputSymbol *Definition = nullptr;
  bool Weak = false;
  bool Common = false;
  uint32_t CommonSize = 0;
  uint32_t CommonAlignment = 1;
  bool StrongReference = false; // an undefined non-weak reference exists
  // First live reference, for the undefined-symbol message.
  ObjectFile *FirstReferencer = nullptr;
  const InputSection *FirstReferenceSection = nullptr;
  uint32_t FirstReferenceOffset = 0;
  // Set by layout for symbols it defines itself (COMMON, _end ...).
  OutputSection *LinkerSection = nullptr;
  uint32_t LinkerValue = 0;
  bool LinkerDefined = false;

  bool isDefined() const { return Definition || LinkerDefined; }
};

// .init_array and .preinit_array sections, and their call order (lower
// first).
bool isConstructorTable(const InputSection &Section);
uint32_t constructorPriority(const InputSection &Section);

struct OutputSection {
  std::string Name;
  uint32_t Type = 0;
  uint32_t Flags = 0;
  uint32_t Alignment = 1;
  uint32_t Address = 0;
  uint32_t Size = 0;
  std::vector<InputSection *> Members;
  std::vector<uint8_t> Data; // filled for sections with contents
  uint32_t FileOffset = 0;
  unsigned Index = 0; // in the output section header table
};

} // namespace traxld
