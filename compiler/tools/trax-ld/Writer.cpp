// Writes the linked program as an ELF32 little-endian ET_EXEC for EM_TRAX: a
// PT_LOAD with PF_X for instruction memory, PT_LOADs for the local-store image,
// section headers (so that trax-objdump and debuggers can read it), the symbol
// table, .trax.slots and DWARF.
#include "Linker.h"

#include "llvm/BinaryFormat/ELF.h"
#include "llvm/Support/Endian.h"
#include "llvm/Support/FileSystem.h"
#include "llvm/Support/MathExtras.h"
#include "llvm/Support/raw_ostream.h"

using namespace llvm;

namespace traxld {

namespace {

constexpr uint32_t EhdrSize = 52, PhdrSize = 32, ShdrSize = 40, SymSize = 16;

class StringTable {
public:
  uint32_t add(StringRef S) {
    if (S.empty())
      return 0;
    uint32_t Offset = Bytes.size();
    Bytes.append(S.begin(), S.end());
    Bytes.push_back('\0');
    return Offset;
  }
  std::string Bytes = std::string(1, '\0');
};

struct SectionHeader {
  uint32_t Name, Type, Flags, Address, Offset, Size, Link, Info, Alignment,
      EntrySize;
};
struct ProgramHeader {
  uint32_t Type, Offset, VAddr, FileSize, MemSize, Flags, Alignment;
};

class Image {
public:
  void put8(uint32_t At, uint8_t V) { grow(At + 1)[At] = V; }
  void put16(uint32_t At, uint16_t V) {
    support::endian::write16le(grow(At + 2) + At, V);
  }
  void put32(uint32_t At, uint32_t V) {
    support::endian::write32le(grow(At + 4) + At, V);
  }
  void putBytes(uint32_t At, ArrayRef<uint8_t> B) {
    if (!B.empty())
      std::memcpy(grow(At + B.size()) + At, B.data(), B.size());
  }
  uint32_t size() const { return Bytes.size(); }
  std::vector<uint8_t> Bytes;

private:
  uint8_t *grow(size_t End) {
    if (Bytes.size() < End)
      Bytes.resize(End, 0);
    return Bytes.data();
  }
};

// The smallest offset >= Cursor that is congruent to Address modulo Alignment
// (ELF requires p_offset == p_vaddr mod p_align).
uint32_t congruentOffset(uint32_t Cursor, uint32_t Address,
                         uint32_t Alignment) {
  uint32_t Mask = Alignment - 1;
  return Cursor + ((Address - Cursor) & Mask);
}

} // namespace

bool Linker::writeExecutable() {
  struct Placed {
    OutputSection *Section;
    SectionHeader Header;
    ArrayRef<uint8_t> Contents;
  };
  std::vector<Placed> Sections;
  StringTable SectionNames;
  std::vector<uint8_t> SlotBytes(8);
  support::endian::write64le(SlotBytes.data(), SlotMask);
  if (HaveSlots) {
    Slots = std::make_unique<OutputSection>();
    Slots->Name = ".trax.slots";
    Slots->Type = ELF::SHT_PROGBITS;
    Slots->Alignment = 8;
    Slots->Size = 8;
    Slots->Data = SlotBytes;
  }
  std::vector<OutputSection *> Order = {Text.get(), Rodata.get(), Data.get(),
                                        Bss.get()};
  if (Slots)
    Order.push_back(Slots.get());
  for (auto &D : DebugSections)
    Order.push_back(D.get());

  // Program headers first: their count fixes where contents start.
  unsigned NumSegments =
      1 + (Rodata->Size ? 1 : 0) + (Data->Size || Bss->Size ? 1 : 0);
  uint32_t Cursor = EhdrSize + NumSegments * PhdrSize;
  uint32_t LocalAlignment = std::max(Data->Alignment, Bss->Alignment);
  for (OutputSection *Out : Order) {
    if (Out->Size == 0 && Out != Text.get())
      continue;
    bool Alloc = Out->Flags & ELF::SHF_ALLOC;
    uint32_t SegmentAlignment =
        Out == Data.get() || Out == Bss.get() ? LocalAlignment : Out->Alignment;
    Out->FileOffset =
        Alloc ? congruentOffset(Cursor, Out->Address, SegmentAlignment)
              : uint32_t(alignTo(Cursor, Out->Alignment));
    if (Out->Type != ELF::SHT_NOBITS)
      Cursor = Out->FileOffset + Out->Size;
    Out->Index = Sections.size() + 1;
    SectionHeader H{SectionNames.add(Out->Name),
                    Out->Type,
                    Out->Flags,
                    Out->Address,
                    Out->FileOffset,
                    Out->Size,
                    0,
                    0,
                    Out->Alignment,
                    Out->Flags & ELF::SHF_STRINGS ? 1u : 0u};
    Sections.push_back({Out, H, Out->Data});
  }

  // Symbols: locals of every object, then the globals.
  Image Symtab;
  StringTable Names;
  uint32_t NumSymbols = 1;
  auto AddSymbol = [&](StringRef Name, uint32_t Value, uint32_t Size,
                       uint8_t Binding, uint8_t Type,
                       const OutputSection *Section, bool Absolute) {
    uint32_t At = NumSymbols++ * SymSize;
    Symtab.put32(At, Names.add(Name));
    Symtab.put32(At + 4, Value);
    Symtab.put32(At + 8, Size);
    Symtab.put8(At + 12, (Binding << 4) | Type);
    Symtab.put8(At + 13, ELF::STV_DEFAULT);
    Symtab.put16(At + 14, Absolute  ? ELF::SHN_ABS
                          : Section ? Section->Index
                                    : ELF::SHN_UNDEF);
  };
  Symtab.put32(0, 0);
  Symtab.Bytes.resize(SymSize, 0);
  for (ObjectFile *Obj : Objects) {
    for (size_t I = 1; I < Obj->Symbols.size(); ++I) {
      const InputSymbol &Sym = Obj->Symbols[I];
      if (Sym.Binding != ELF::STB_LOCAL || Sym.Type == ELF::STT_SECTION ||
          Sym.Type == ELF::STT_FILE || Sym.Name.empty() ||
          StringRef(Sym.Name).starts_with(".L"))
        continue;
      bool Absolute = Sym.SectionIndex == ELF::SHN_ABS;
      if (!Absolute && (!Sym.Section || !Sym.Section->Output))
        continue;
      uint32_t Address;
      const OutputSection *Section;
      symbolAddress(*Obj, Sym, Address, Section);
      AddSymbol(Sym.Name, Address, Sym.Size, ELF::STB_LOCAL, Sym.Type, Section,
                Absolute);
    }
  }
  uint32_t FirstGlobal = NumSymbols;
  for (Symbol *G : GlobalOrder) {
    if (!G->isDefined())
      continue;
    uint32_t Address;
    const OutputSection *Section;
    const InputSymbol *Def = G->Definition;
    if (!G->LinkerDefined &&
        !symbolAddress(*G->Definer, *Def, Address, Section))
      continue; // defined in a removed section
    if (G->LinkerDefined) {
      Address = G->LinkerValue;
      Section = G->LinkerSection;
    }
    bool Absolute = !G->LinkerDefined && Def->SectionIndex == ELF::SHN_ABS;
    uint8_t Type = G->Common ? uint8_t(ELF::STT_OBJECT)
                   : Def     ? Def->Type
                             : ELF::STT_NOTYPE;
    uint32_t Size = G->Common ? G->CommonSize : Def ? Def->Size : 0;
    AddSymbol(G->Name, Address, Size, G->Weak ? ELF::STB_WEAK : ELF::STB_GLOBAL,
              Type, Section, Absolute);
  }

  unsigned SymtabIndex = Sections.size() + 1;
  uint32_t SymtabName = SectionNames.add(".symtab");
  uint32_t StrtabName = SectionNames.add(".strtab");
  uint32_t ShstrtabName = SectionNames.add(".shstrtab");
  Cursor = alignTo(Cursor, 4);
  SectionHeader SymtabHeader{
      SymtabName,    ELF::SHT_SYMTAB, 0,           0, Cursor,
      Symtab.size(), SymtabIndex + 1, FirstGlobal, 4, SymSize};
  Cursor += Symtab.size();
  SectionHeader StrtabHeader{StrtabName, ELF::SHT_STRTAB,
                             0,          0,
                             Cursor,     uint32_t(Names.Bytes.size()),
                             0,          0,
                             1,          0};
  Cursor += Names.Bytes.size();
  SectionHeader ShstrtabHeader{ShstrtabName,
                               ELF::SHT_STRTAB,
                               0,
                               0,
                               Cursor,
                               uint32_t(SectionNames.Bytes.size()),
                               0,
                               0,
                               1,
                               0};
  Cursor += SectionNames.Bytes.size();
  uint32_t SectionTable = alignTo(Cursor, 4);
  unsigned NumSections = Sections.size() + 4;

  Image File;
  // ELF header.
  const uint8_t Ident[] = {
      0x7f, 'E', 'L', 'F', ELF::ELFCLASS32, ELF::ELFDATA2LSB, ELF::EV_CURRENT};
  File.putBytes(0, Ident);
  File.put16(16, ELF::ET_EXEC);
  File.put16(18, EM_TRAX);
  File.put32(20, ELF::EV_CURRENT);
  File.put32(24, EntryAddress);
  File.put32(28, EhdrSize);
  File.put32(32, SectionTable);
  File.put32(36, ElfFlags);
  File.put16(40, EhdrSize);
  File.put16(42, PhdrSize);
  File.put16(44, NumSegments);
  File.put16(46, ShdrSize);
  File.put16(48, NumSections);
  File.put16(50, NumSections - 1);

  std::vector<ProgramHeader> Segments;
  Segments.push_back({ELF::PT_LOAD, Text->FileOffset, Text->Address, Text->Size,
                      Text->Size, ELF::PF_R | ELF::PF_X, Text->Alignment});
  if (Rodata->Size)
    Segments.push_back({ELF::PT_LOAD, Rodata->FileOffset, Rodata->Address,
                        Rodata->Size, Rodata->Size, ELF::PF_R,
                        Rodata->Alignment});
  if (Data->Size || Bss->Size) {
    uint32_t Start = Data->Size ? Data->Address : Bss->Address;
    uint32_t End =
        Bss->Size ? Bss->Address + Bss->Size : Data->Address + Data->Size;
    uint32_t Offset = Data->Size
                          ? Data->FileOffset
                          : congruentOffset(Cursor, Start, LocalAlignment);
    Segments.push_back({ELF::PT_LOAD, Offset, Start, Data->Size, End - Start,
                        ELF::PF_R | ELF::PF_W, LocalAlignment});
  }
  for (size_t I = 0; I < Segments.size(); ++I) {
    const ProgramHeader &P = Segments[I];
    uint32_t At = EhdrSize + I * PhdrSize;
    File.put32(At, P.Type);
    File.put32(At + 4, P.Offset);
    File.put32(At + 8, P.VAddr);
    File.put32(At + 12, P.VAddr);
    File.put32(At + 16, P.FileSize);
    File.put32(At + 20, P.MemSize);
    File.put32(At + 24, P.Flags);
    File.put32(At + 28, P.Alignment);
  }

  for (const Placed &P : Sections)
    if (P.Header.Type != ELF::SHT_NOBITS)
      File.putBytes(P.Header.Offset, P.Contents);
  File.putBytes(SymtabHeader.Offset, Symtab.Bytes);
  File.putBytes(
      StrtabHeader.Offset,
      ArrayRef<uint8_t>(reinterpret_cast<const uint8_t *>(Names.Bytes.data()),
                        Names.Bytes.size()));
  File.putBytes(ShstrtabHeader.Offset,
                ArrayRef<uint8_t>(reinterpret_cast<const uint8_t *>(
                                      SectionNames.Bytes.data()),
                                  SectionNames.Bytes.size()));
  auto PutHeader = [&](unsigned Index, const SectionHeader &H) {
    uint32_t At = SectionTable + Index * ShdrSize;
    const uint32_t Fields[] = {H.Name,      H.Type,     H.Flags, H.Address,
                               H.Offset,    H.Size,     H.Link,  H.Info,
                               H.Alignment, H.EntrySize};
    for (unsigned F = 0; F < 10; ++F)
      File.put32(At + 4 * F, Fields[F]);
  };
  PutHeader(0, SectionHeader{});
  for (size_t I = 0; I < Sections.size(); ++I)
    PutHeader(I + 1, Sections[I].Header);
  PutHeader(SymtabIndex, SymtabHeader);
  PutHeader(SymtabIndex + 1, StrtabHeader);
  PutHeader(SymtabIndex + 2, ShstrtabHeader);

  std::error_code EC;
  raw_fd_ostream OS(Options.OutputPath, EC, sys::fs::OF_None);
  if (EC) {
    Diag.error("cannot open output file " + Options.OutputPath + ": " +
               EC.message());
    return false;
  }
  OS.write(reinterpret_cast<const char *>(File.Bytes.data()),
           File.Bytes.size());
  OS.close();
  if (OS.has_error()) {
    Diag.error("cannot write output file " + Options.OutputPath + ": " +
               OS.error().message());
    OS.clear_error();
    return false;
  }
  sys::fs::setPermissions(Options.OutputPath, sys::fs::all_read |
                                                  sys::fs::all_exe |
                                                  sys::fs::owner_write);
  return true;
}

} // namespace traxld
