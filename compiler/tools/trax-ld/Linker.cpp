#include "Linker.h"

namespace traxld {

bool Linker::link() {
  if (Inputs.empty()) {
    Diag.error("no input files");
    return false;
  }
  resolveSymbols();
  if (Diag.errorCount())
    return false;
  if (Options.GcSections)
    collectGarbage();
  layoutSections();
  checkUndefined();
  if (Diag.errorCount())
    return false;
  const InputSymbol *Entry = Globals.find(Options.Entry)->second->Definition;
  const OutputSection *EntrySection = nullptr;
  symbolAddress(*Entry->Section->File, *Entry, EntryAddress, EntrySection);
  applyRelocations();
  if (Diag.errorCount())
    return false;
  return writeExecutable();
}

} // namespace traxld
