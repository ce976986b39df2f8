// Layout: .text at the instruction-memory base; .rodata, .data (with .sdata)
// and .bss (with COMMON) in the local-store image from address 256 up; debug
// sections merged by name at address 0; .trax.slots masks ORed together
// (dropped if some object with code has none); constructor tables
// (.init_array) at the end of .rodata.
#include "Linker.h"

#include "llvm/ADT/StringSet.h"
#include "llvm/BinaryFormat/ELF.h"
#include "llvm/Support/Endian.h"
#include "llvm/Support/MathExtras.h"

#include <algorithm>

using namespace llvm;

namespace traxld {

namespace {

std::unique_ptr<OutputSection> makeSection(StringRef Name, uint32_t Type,
                                           uint32_t Flags) {
  auto Out = std::make_unique<OutputSection>();
  Out->Name = Name.str();
  Out->Type = Type;
  Out->Flags = Flags;
  return Out;
}

// Places the members from Cursor up, honouring each alignment; returns the end
// address.
uint64_t place(OutputSection &Out, uint64_t Cursor) {
  for (InputSection *Member : Out.Members)
    Out.Alignment = std::max(Out.Alignment, Member->Alignment);
  Out.Address = alignTo(Cursor, Out.Alignment);
  uint64_t Address = Out.Address;
  for (InputSection *Member : Out.Members) {
    Address = alignTo(Address, Member->Alignment);
    Member->Output = &Out;
    Member->OutputOffset = Address - Out.Address;
    Address += Member->Size;
  }
  Out.Size = Address - Out.Address;
  return Address;
}

} // namespace

bool isConstructorTable(const InputSection &Section) {
  return Section.Type == ELF::SHT_INIT_ARRAY ||
         Section.Type == ELF::SHT_PREINIT_ARRAY;
}

// .preinit_array first, then .init_array.<priority> in increasing priority,
// then plain .init_array (priority 65535, as in GNU ld and lld).
uint32_t constructorPriority(const InputSection &Section) {
  if (Section.Type == ELF::SHT_PREINIT_ARRAY)
    return 0;
  StringRef Name = Section.Name;
  uint32_t Priority = 65535;
  if (Name.consume_front(".init_array.") && !Name.getAsInteger(10, Priority))
    return Priority + 1;
  return 65536;
}

void Linker::layoutSections() {
  Text = makeSection(".text", ELF::SHT_PROGBITS,
                     ELF::SHF_ALLOC | ELF::SHF_EXECINSTR);
  Rodata = makeSection(".rodata", ELF::SHT_PROGBITS, ELF::SHF_ALLOC);
  Data =
      makeSection(".data", ELF::SHT_PROGBITS, ELF::SHF_ALLOC | ELF::SHF_WRITE);
  Bss = makeSection(".bss", ELF::SHT_NOBITS, ELF::SHF_ALLOC | ELF::SHF_WRITE);
  bool SlotsUnknown = false;
  std::vector<InputSection *> InitArrays;
  for (ObjectFile *Obj : Objects) {
    bool HasCode = false, HasSlots = false;
    for (auto &Section : Obj->Sections) {
      if (!Section || Section->Discarded || !Section->Live)
        continue;
      HasCode |= Section->Kind == OutputKind::Text && Section->Size > 0;
      HasSlots |= Section->Kind == OutputKind::Slots;
      llvm::StringRef Name = Section->Name;
      if ((Name == ".ctors" || Name.starts_with(".ctors.")) &&
          Section->Size > 0)
        Diag.error(Obj->Name + ": constructors in " + Name +
                   " are never run on TRaX: put them in .init_array (as "
                   "trax-cc and trax-llc do)");
      if (isConstructorTable(*Section)) {
        InitArrays.push_back(Section.get());
        continue;
      }
      switch (Section->Kind) {
      case OutputKind::Text:
        Text->Members.push_back(Section.get());
        break;
      case OutputKind::Rodata:
        Rodata->Members.push_back(Section.get());
        break;
      case OutputKind::Data:
        Data->Members.push_back(Section.get());
        break;
      case OutputKind::Bss:
        Bss->Members.push_back(Section.get());
        break;
      case OutputKind::Slots:
        HaveSlots = true;
        SlotMask |= support::endian::read64le(Section->Contents.data());
        break;
      case OutputKind::Debug: {
        OutputSection *Out = nullptr;
        for (auto &D : DebugSections)
          if (D->Name == Section->Name)
            Out = D.get();
        if (!Out) {
          DebugSections.push_back(makeSection(Section->Name, Section->Type, 0));
          Out = DebugSections.back().get();
        }
        Out->Flags |= Section->Flags & (ELF::SHF_MERGE | ELF::SHF_STRINGS);
        Out->Members.push_back(Section.get());
        break;
      }
      case OutputKind::None:
        break;
      }
    }
    // Code without a recorded mask may read any header slot.
    SlotsUnknown |= HasCode && !HasSlots;
  }
  if (SlotsUnknown)
    HaveSlots = false; // no .trax.slots: the simulator builds every scene part
  // Constructor tables go last in .rodata, in priority order, between
  // __init_array_start and __init_array_end: the start-up code of objects
  // linked from assembly calls them (whole programs from trax-cc call their
  // constructors directly and have none).
  std::stable_sort(InitArrays.begin(), InitArrays.end(),
                   [](const InputSection *A, const InputSection *B) {
                     return constructorPriority(*A) < constructorPriority(*B);
                   });
  size_t FirstInitArray = Rodata->Members.size();
  Rodata->Members.insert(Rodata->Members.end(), InitArrays.begin(),
                         InitArrays.end());

  uint64_t TextEnd = place(*Text, Options.TextBase);
  if (TextEnd > UINT32_MAX)
    Diag.error("the .text section (" + Twine(Text->Size) +
               " bytes) does not fit below 4 GiB");
  uint64_t Cursor = place(*Rodata, Options.DataBase);
  Cursor = place(*Data, Cursor);
  uint64_t DataEnd = Cursor;
  Cursor = place(*Bss, Cursor);
  // Tentative definitions go at the end of .bss.
  for (Symbol *G : GlobalOrder) {
    if (!G->Common || !G->Definition)
      continue;
    Bss->Alignment = std::max(Bss->Alignment, G->CommonAlignment);
    if (Bss->Members.empty() && Bss->Size == 0)
      Bss->Address = alignTo(Cursor, G->CommonAlignment);
    Cursor = alignTo(Cursor, G->CommonAlignment);
    G->LinkerDefined = true;
    G->LinkerSection = Bss.get();
    G->LinkerValue = Cursor;
    Cursor += G->CommonSize;
    Bss->Size = Cursor - Bss->Address;
  }
  for (auto &D : DebugSections)
    place(*D, 0);

  if (Cursor > Options.LocalStoreSize)
    Diag.error("the local-store image (.rodata, .data, .bss: 256 to 0x" +
               Twine::utohexstr(Cursor) + ") does not fit in the " +
               Twine(Options.LocalStoreSize) +
               "-byte local store (--local-store-size)");

  // Symbols the linker provides when a program asks for them (heap start, .bss
  // bounds).
  auto Provide = [&](StringRef Name, uint64_t Value, OutputSection *Section) {
    auto It = Globals.find(Name);
    if (It == Globals.end() || It->second->isDefined())
      return;
    It->second->LinkerDefined = true;
    It->second->LinkerValue = Value;
    It->second->LinkerSection = Section;
  };
  Provide("_edata", DataEnd, Data.get());
  Provide("__bss_start", Bss->Address, Bss.get());
  Provide("__bss_end", Bss->Address + Bss->Size, Bss.get());
  Provide("_end", Cursor, Bss.get());
  uint32_t RodataEnd = Rodata->Address + Rodata->Size;
  Provide("__init_array_start",
          FirstInitArray < Rodata->Members.size()
              ? Rodata->Address + Rodata->Members[FirstInitArray]->OutputOffset
              : RodataEnd,
          Rodata.get());
  Provide("__init_array_end", RodataEnd, Rodata.get());
}

// An undefined symbol is an error when the entry needs it or a kept section
// refers to it without a weak reference.
void Linker::checkUndefined() {
  auto Entry = Globals.find(Options.Entry);
  if (!Entry->second->isDefined())
    Diag.error("entry symbol '" + Options.Entry +
               "' is not defined (option -e)");
  llvm::StringSet<> Reported;
  for (ObjectFile *Obj : Objects) {
    for (auto &Section : Obj->Sections) {
      if (!Section || !Section->Output)
        continue;
      for (const Relocation &R : Section->Relocations) {
        const InputSymbol &Sym = Obj->Symbols[R.SymbolIndex];
        if (!Sym.Global || Sym.Global->isDefined() ||
            Sym.Binding == ELF::STB_WEAK)
          continue;
        if (!Reported.insert(Sym.Name).second)
          continue;
        auto Origin = Options.ReferenceOrigins.find(Sym.Name);
        if (Origin != Options.ReferenceOrigins.end()) {
          Diag.error("undefined symbol '" + displayName(Sym.Name) +
                     "' referenced from " + Origin->second);
          continue;
        }
        std::string Function = functionAt(*Section, R.Offset);
        Diag.error("undefined symbol '" + displayName(Sym.Name) +
                   "', referenced by " + location(*Section, R.Offset) +
                   (Function.empty() ? "" : " in function '" + Function + "'"));
      }
    }
  }
  if (Entry->second->isDefined()) {
    const InputSymbol *Def = Entry->second->Definition;
    if (!Def || !Def->Section || Def->Section->Output != Text.get())
      Diag.error("entry symbol '" + Options.Entry + "' is not in .text");
  }
}

std::string Linker::location(const InputSection &Section,
                             uint32_t Offset) const {
  return Section.File->Name + ":(" + Section.Name + "+0x" +
         Twine::utohexstr(Offset).str() + ")";
}

std::string Linker::functionAt(const InputSection &Section,
                               uint32_t Offset) const {
  for (const InputSymbol &Sym : Section.File->Symbols)
    if (Sym.Type == ELF::STT_FUNC && Sym.Section == &Section &&
        Sym.Value <= Offset && Offset - Sym.Value < Sym.Size)
      return displayName(Sym.Name);
  return "";
}

} // namespace traxld
