// --gc-sections: keeps only the allocated sections reachable through
// relocations from the entry point and the constructor tables (debug sections
// and .trax.slots are always kept; their references to removed code resolve to
// 0).
#include "Linker.h"

#include "llvm/BinaryFormat/ELF.h"

using namespace llvm;

namespace traxld {

void Linker::collectGarbage() {
  std::vector<InputSection *> Work;
  for (ObjectFile *Obj : Objects)
    for (auto &Section : Obj->Sections)
      if (Section && (Section->Kind == OutputKind::Text ||
                      Section->Kind == OutputKind::Rodata ||
                      Section->Kind == OutputKind::Data ||
                      Section->Kind == OutputKind::Bss))
        Section->Live = false;
  auto Mark = [&](InputSection *Section) {
    if (Section && !Section->Live && !Section->Discarded) {
      Section->Live = true;
      Work.push_back(Section);
    }
  };
  auto It = Globals.find(Options.Entry);
  if (It != Globals.end() && It->second->Definition)
    Mark(It->second->Definition->Section);
  // Constructor tables are reached through __init_array_start, not through a
  // relocation: keep them (and so the constructors) like ld's KEEP().
  for (ObjectFile *Obj : Objects)
    for (auto &Section : Obj->Sections)
      if (Section && isConstructorTable(*Section))
        Mark(Section.get());
  // Sections that are never collected still hold references that keep code
  // alive only if the code is otherwise reachable; they are not roots.
  while (!Work.empty()) {
    InputSection *Section = Work.back();
    Work.pop_back();
    for (const Relocation &R : Section->Relocations) {
      const InputSymbol &Sym = Section->File->Symbols[R.SymbolIndex];
      if (Sym.Global) {
        if (Sym.Global->Definition)
          Mark(Sym.Global->Definition->Section);
      } else {
        Mark(Sym.Section);
      }
    }
  }
}

} // namespace traxld
