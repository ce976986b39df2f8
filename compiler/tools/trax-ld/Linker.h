// The link itself: symbol resolution (with archives and COMDAT groups),
// optional section garbage collection, layout into instruction memory and the
// local-store image, relocation, and writing the ELF32 executable that trax-sim
// loads (docs/isa.md "Executables").
#pragma once

#include "Diagnostics.h"
#include "InputReader.h"
#include "Model.h"

#include "llvm/ADT/StringMap.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace traxld {

struct LinkOptions {
  std::string OutputPath = "a.out";
  std::string Entry = "_start";
  uint32_t TextBase =
      0x1000; // instruction memory; 0 stays unmapped so a null call faults
  uint32_t DataBase = 256; // the local store's first 256 bytes are never mapped
  uint32_t LocalStoreSize =
      65536; // the image (without the stack) must fit below this
  bool GcSections = false;
  bool Verbose = false;
  // --reference-origin <symbol>=<text>: where an undefined <symbol> is
  // referenced from, when the object is not where the user can look (trax-cc
  // links a temporary object and names the sources instead).
  std::map<std::string, std::string> ReferenceOrigins;
};

class Linker {
public:
  Linker(LinkOptions Options, Diagnostics &Diag)
      : Options(std::move(Options)), Diag(Diag) {}

  void addInput(InputGroup Group) { Inputs.push_back(std::move(Group)); }
  // Runs every stage; returns false (after reporting) on any error.
  bool link();

private:
  // Resolve.cpp
  void resolveSymbols();
  void includeObject(ObjectFile &Obj);
  void addGlobal(ObjectFile &Obj, InputSymbol &Sym);
  void includeArchiveMembers();
  // GarbageCollect.cpp
  void collectGarbage();
  // Layout.cpp
  void layoutSections();
  void checkUndefined();
  // Relocate.cpp
  void applyRelocations();
  bool symbolAddress(const ObjectFile &Obj, const InputSymbol &Sym,
                     uint32_t &Address, const OutputSection *&Section) const;
  // Writer.cpp
  bool writeExecutable();

  std::string location(const InputSection &Section, uint32_t Offset) const;
  // The function symbol whose code holds Offset of Section, demangled; empty
  // when there is none.
  std::string functionAt(const InputSection &Section, uint32_t Offset) const;

  LinkOptions Options;
  Diagnostics &Diag;
  std::vector<InputGroup> Inputs;
  std::vector<ObjectFile *> Objects; // included objects, in link order
  llvm::StringMap<std::unique_ptr<Symbol>> Globals;
  std::vector<Symbol *> GlobalOrder;
  llvm::StringMap<ObjectFile *> ComdatOwners;
  // Output sections in address order per memory; Debug ones by name.
  std::unique_ptr<OutputSection> Text, Rodata, Data, Bss, Slots;
  std::vector<std::unique_ptr<OutputSection>> DebugSections;
  uint64_t SlotMask = 0;
  bool HaveSlots = false;
  uint32_t ElfFlags = 0;
  uint32_t EntryAddress = 0;
};

} // namespace traxld
