// Copies section contents into the output and applies the TRaX relocations
// (docs/isa.md), checking that every value fits its field.
#include "Linker.h"

#include "llvm/BinaryFormat/ELF.h"
#include "llvm/Support/Endian.h"

#include <cstring>

using namespace llvm;

namespace traxld {

const char *relocationName(uint32_t Type) {
  switch (Type) {
  case R_TRAX_NONE:
    return "R_TRAX_NONE";
  case R_TRAX_32:
    return "R_TRAX_32";
  case R_TRAX_HI20:
    return "R_TRAX_HI20";
  case R_TRAX_LO12:
    return "R_TRAX_LO12";
  case R_TRAX_BRANCH:
    return "R_TRAX_BRANCH";
  case R_TRAX_JUMP:
    return "R_TRAX_JUMP";
  }
  return "R_TRAX_<unknown>";
}

// The address a relocation sees for Sym. Symbols in removed sections (discarded
// COMDAT copies are redirected earlier; this is --gc-sections) and undefined
// weak symbols are 0.
bool Linker::symbolAddress(const ObjectFile &Obj, const InputSymbol &Sym,
                           uint32_t &Address,
                           const OutputSection *&Section) const {
  Address = 0;
  Section = nullptr;
  const InputSymbol *Def = &Sym;
  if (Sym.Global) {
    const Symbol &G = *Sym.Global;
    if (G.LinkerDefined) {
      Address = G.LinkerValue;
      Section = G.LinkerSection;
      return true;
    }
    if (!G.Definition)
      return false;
    Def = G.Definition;
  }
  if (Def->SectionIndex == ELF::SHN_ABS) {
    Address = Def->Value;
    return true;
  }
  if (!Def->Section || !Def->Section->Output)
    return false;
  Section = Def->Section->Output;
  Address = Section->Address + Def->Section->OutputOffset + Def->Value;
  return true;
}

namespace {

constexpr uint32_t Imm14Shift =
    18; // I, S and B formats: imm[13:0] in bits [31:18]
constexpr uint32_t Imm20Shift =
    12; // U and J formats: imm[19:0] in bits [31:12]

uint32_t insertField(uint32_t Word, uint32_t Shift, uint32_t Value) {
  uint32_t Mask = ~uint32_t(0) << Shift;
  return (Word & ~Mask) | ((Value << Shift) & Mask);
}

} // namespace

void Linker::applyRelocations() {
  std::vector<OutputSection *> WithContents = {Text.get(), Rodata.get(),
                                               Data.get()};
  for (auto &D : DebugSections)
    WithContents.push_back(D.get());
  for (OutputSection *Out : WithContents) {
    Out->Data.assign(Out->Size, 0);
    for (InputSection *Member : Out->Members) {
      if (!Member->Contents.empty())
        std::memcpy(Out->Data.data() + Member->OutputOffset,
                    Member->Contents.data(), Member->Contents.size());
      for (const Relocation &R : Member->Relocations) {
        if (R.Type == R_TRAX_NONE)
          continue;
        const InputSymbol &Sym = Member->File->Symbols[R.SymbolIndex];
        uint32_t S;
        const OutputSection *TargetSection;
        bool Resolved = symbolAddress(*Member->File, Sym, S, TargetSection);
        bool Debug =
            Out != Text.get() && Out != Rodata.get() && Out != Data.get();
        if (!Resolved && !Debug && Sym.Section && Sym.Section->Discarded) {
          Diag.error(
              location(*Member, R.Offset) + ": relocation " +
              relocationName(R.Type) + " refers to '" + displayName(Sym.Name) +
              "' in a discarded COMDAT section of " + Member->File->Name);
          continue;
        }
        if (!Resolved)
          S = 0; // debug information about removed code, or an undefined weak
                 // symbol
        int64_t Value = int64_t(S) + R.Addend;
        uint32_t P = Out->Address + Member->OutputOffset + R.Offset;
        uint8_t *Field = Out->Data.data() + Member->OutputOffset + R.Offset;
        uint32_t Word = support::endian::read32le(Field);
        auto Fail = [&](const Twine &Why) {
          Diag.error(location(*Member, R.Offset) + ": relocation " +
                     relocationName(R.Type) + " against '" +
                     displayName(Sym.Name) + "' " + Why);
        };
        switch (R.Type) {
        case R_TRAX_32:
          if (Value < INT32_MIN || Value > int64_t(UINT32_MAX))
            Fail("out of range: " + Twine(Value) + " does not fit in 32 bits");
          Word = uint32_t(Value);
          break;
        case R_TRAX_HI20:
        case R_TRAX_LO12:
          if (Value < 0 || Value > int64_t(UINT32_MAX))
            Fail("out of range: address " + Twine(Value) +
                 " is not in [0, 2^32)");
          Word = R.Type == R_TRAX_HI20
                     ? insertField(Word, Imm20Shift, uint32_t(Value) >> 12)
                     : insertField(Word, Imm14Shift, uint32_t(Value) & 0xfff);
          break;
        case R_TRAX_BRANCH:
        case R_TRAX_JUMP: {
          if (TargetSection && TargetSection != Text.get()) {
            Fail("targets " + TargetSection->Name + ", not .text");
            break;
          }
          int64_t Distance = Value - int64_t(P);
          if (Distance % 4 != 0) {
            Fail("has a target 0x" + Twine::utohexstr(uint64_t(Value)) +
                 " that is not a multiple of 4 bytes away");
            break;
          }
          int64_t Words = Distance / 4;
          unsigned Bits = R.Type == R_TRAX_BRANCH ? 14 : 20;
          int64_t Limit = int64_t(1) << (Bits - 1);
          if (Words < -Limit || Words >= Limit) {
            Fail("out of range: " + Twine(Words) + " instructions is not in [" +
                 Twine(-Limit) + ", " + Twine(Limit - 1) + "]");
            break;
          }
          uint32_t Imm = uint32_t(Words) & ((uint32_t(1) << Bits) - 1);
          Word = insertField(
              Word, R.Type == R_TRAX_BRANCH ? Imm14Shift : Imm20Shift, Imm);
          break;
        }
        }
        support::endian::write32le(Field, Word);
      }
    }
  }
}

} // namespace traxld
