// Symbol resolution: strong definitions beat weak ones and COMMON, two strong
// definitions are an error, archive members are included while they define a
// strongly referenced symbol, and only the first COMDAT group of each signature
// is kept.
#include "Linker.h"

#include "llvm/BinaryFormat/ELF.h"

using namespace llvm;

namespace traxld {

void Linker::resolveSymbols() {
  // The entry point is needed even though no object refers to it (it may come
  // from an archive).
  auto &Entry = Globals[Options.Entry];
  Entry = std::make_unique<Symbol>();
  Entry->Name = Options.Entry;
  Entry->StrongReference = true;
  GlobalOrder.push_back(Entry.get());

  for (InputGroup &Group : Inputs)
    if (!Group.IsArchive)
      for (auto &Obj : Group.Objects)
        includeObject(*Obj);
  includeArchiveMembers();
}

void Linker::includeObject(ObjectFile &Obj) {
  Obj.Included = true;
  Objects.push_back(&Obj);
  ElfFlags |= Obj.ElfFlags;
  for (auto &[Signature, Members] : Obj.Groups) {
    auto [It, Inserted] = ComdatOwners.try_emplace(Signature, &Obj);
    if (Inserted || It->second == &Obj)
      continue;
    for (unsigned Member : Members)
      if (Member < Obj.Sections.size() && Obj.Sections[Member])
        Obj.Sections[Member]->Discarded = true;
  }
  for (size_t I = 1; I < Obj.Symbols.size(); ++I)
    if (Obj.Symbols[I].Binding != ELF::STB_LOCAL)
      addGlobal(Obj, Obj.Symbols[I]);
}

void Linker::addGlobal(ObjectFile &Obj, InputSymbol &Sym) {
  auto &Slot = Globals[Sym.Name];
  if (!Slot) {
    Slot = std::make_unique<Symbol>();
    Slot->Name = Sym.Name;
    GlobalOrder.push_back(Slot.get());
  }
  Symbol &G = *Slot;
  Sym.Global = &G;
  bool Weak = Sym.Binding == ELF::STB_WEAK;
  // A definition inside a discarded COMDAT copy refers to the kept copy
  // instead.
  bool Undefined = Sym.SectionIndex == ELF::SHN_UNDEF ||
                   (Sym.Section && Sym.Section->Discarded);
  if (Undefined) {
    if (!Weak)
      G.StrongReference = true;
    return;
  }
  if (Sym.SectionIndex == ELF::SHN_COMMON) {
    if (G.Definition && !G.Common)
      return; // a real definition wins over a tentative one
    if (!G.Definition) {
      G.Definition = &Sym;
      G.Definer = &Obj;
    }
    G.Common = true;
    G.CommonSize = std::max(G.CommonSize, Sym.Size);
    G.CommonAlignment =
        std::max(G.CommonAlignment, std::max<uint32_t>(Sym.Value, 1));
    if (!isPowerOf2_32(G.CommonAlignment)) {
      Diag.error(Obj.Name + ": common symbol '" + Sym.Name +
                 "' has alignment " + Twine(Sym.Value) +
                 ", not a power of two");
      G.CommonAlignment = 1;
    } else if (G.CommonAlignment > MaxAlignment) {
      Diag.error(Obj.Name + ": common symbol '" + Sym.Name +
                 "' has alignment " + Twine(Sym.Value) + ", larger than " +
                 Twine(MaxAlignment));
      G.CommonAlignment = 1;
    }
    return;
  }
  if (!G.Definition || G.Common) {
    G.Definition = &Sym;
    G.Definer = &Obj;
    G.Weak = Weak;
    G.Common = false;
    return;
  }
  if (Weak)
    return;
  if (G.Weak) {
    G.Definition = &Sym;
    G.Definer = &Obj;
    G.Weak = false;
    return;
  }
  Diag.error("duplicate symbol '" + displayName(Sym.Name) + "': defined in " +
             G.Definer->Name + " and in " + Obj.Name);
}

// Archives are searched repeatedly (like --start-group), so member order does
// not matter.
void Linker::includeArchiveMembers() {
  for (bool Changed = true; Changed;) {
    Changed = false;
    for (InputGroup &Group : Inputs) {
      if (!Group.IsArchive)
        continue;
      for (auto &Obj : Group.Objects) {
        if (Obj->Included)
          continue;
        bool Needed = false;
        for (size_t I = 1; I < Obj->Symbols.size() && !Needed; ++I) {
          const InputSymbol &Sym = Obj->Symbols[I];
          if (Sym.Binding == ELF::STB_LOCAL ||
              Sym.SectionIndex == ELF::SHN_UNDEF)
            continue;
          auto It = Globals.find(Sym.Name);
          Needed = It != Globals.end() && It->second->StrongReference &&
                   (!It->second->Definition || It->second->Common);
        }
        if (Needed) {
          includeObject(*Obj);
          Changed = true;
        }
      }
    }
  }
}

} // namespace traxld
