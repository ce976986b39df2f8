//===-- TRaXAsmBackend.cpp - TRaX fixups ----------------------------------===//
//
// Resolves fixups that the assembler can compute (branches within a section) and
// range-checks them; the others become relocations (TRaXELFObjectWriter).
//
//===----------------------------------------------------------------------===//

#include "MCTargetDesc/TRaXFixupKinds.h"
#include "MCTargetDesc/TRaXMCTargetDesc.h"
#include "llvm/MC/MCAsmBackend.h"
#include "llvm/MC/MCAssembler.h"
#include "llvm/MC/MCContext.h"
#include "llvm/MC/MCELFObjectWriter.h"
#include "llvm/MC/MCFixupKindInfo.h"
#include "llvm/MC/MCObjectWriter.h"
#include "llvm/MC/MCSubtargetInfo.h"
#include "llvm/MC/MCValue.h"
#include "llvm/Support/EndianStream.h"
#include "llvm/Support/MathExtras.h"

using namespace llvm;

namespace {
class TRaXAsmBackend : public MCAsmBackend {
  uint8_t OSABI;

public:
  explicit TRaXAsmBackend(uint8_t OSABI)
      : MCAsmBackend(llvm::endianness::little), OSABI(OSABI) {}

  unsigned getNumFixupKinds() const override {
    return TRaX::NumTargetFixupKinds;
  }

  const MCFixupKindInfo &getFixupKindInfo(MCFixupKind Kind) const override {
    // Offsets and sizes of the fields within the 32-bit word.
    static const MCFixupKindInfo Infos[TRaX::NumTargetFixupKinds] = {
        {"fixup_trax_hi20", 12, 20, 0},
        {"fixup_trax_lo12", 18, 14, 0},
        {"fixup_trax_branch", 18, 14, MCFixupKindInfo::FKF_IsPCRel},
        {"fixup_trax_jump", 12, 20, MCFixupKindInfo::FKF_IsPCRel},
    };
    if (Kind < FirstTargetFixupKind)
      return MCAsmBackend::getFixupKindInfo(Kind);
    assert(unsigned(Kind - FirstTargetFixupKind) < getNumFixupKinds() &&
           "invalid fixup kind");
    return Infos[Kind - FirstTargetFixupKind];
  }

  std::optional<MCFixupKind> getFixupKind(StringRef Name) const override {
    if (Name == "R_TRAX_NONE")
      return MCFixupKind(FirstLiteralRelocationKind + 0);
    if (Name == "R_TRAX_32")
      return MCFixupKind(FirstLiteralRelocationKind + 1);
    return std::nullopt;
  }

  void applyFixup(const MCAssembler &Asm, const MCFixup &Fixup,
                  const MCValue &Target, MutableArrayRef<char> Data,
                  uint64_t Value, bool IsResolved,
                  const MCSubtargetInfo *STI) const override;

  bool writeNopData(raw_ostream &OS, uint64_t Count,
                    const MCSubtargetInfo *STI) const override {
    // Padding between instructions is `nop` (addi zero, zero, 0); anything that is not
    // a whole word is zero bytes (never executed).
    for (uint64_t I = 0, E = Count % 4; I != E; ++I)
      OS << '\0';
    for (uint64_t I = 0, E = Count / 4; I != E; ++I)
      support::endian::write<uint32_t>(OS, 0x00000002u, llvm::endianness::little);
    return true;
  }

  std::unique_ptr<MCObjectTargetWriter>
  createObjectTargetWriter() const override {
    return createTRaXELFObjectWriter(OSABI);
  }
};
} // namespace

// Turns the fixup's value into the bits of its field, or reports why it cannot.
static uint64_t adjustFixupValue(const MCFixup &Fixup, uint64_t Value,
                                 MCContext &Ctx) {
  int64_t SValue = static_cast<int64_t>(Value);
  switch (unsigned(Fixup.getKind())) {
  case FK_Data_1:
  case FK_Data_2:
  case FK_Data_4:
  case FK_Data_8:
    return Value;
  case TRaX::fixup_trax_hi20:
    return (Value >> 12) & 0xfffff;
  case TRaX::fixup_trax_lo12:
    return Value & 0xfff;
  case TRaX::fixup_trax_branch:
  case TRaX::fixup_trax_jump: {
    bool IsBranch = unsigned(Fixup.getKind()) == TRaX::fixup_trax_branch;
    unsigned Bits = IsBranch ? 14 : 20;
    if (SValue % 4 != 0) {
      Ctx.reportError(Fixup.getLoc(), "branch target is not a multiple of 4 bytes");
      return 0;
    }
    int64_t Words = SValue / 4;
    if (!isIntN(Bits, Words)) {
      Ctx.reportError(Fixup.getLoc(),
                      Twine(IsBranch ? "branch" : "jump") + " target out of range (" +
                          Twine(Words) + " instructions; " + Twine(Bits) +
                          "-bit signed field)");
      return 0;
    }
    return uint64_t(Words) & maskTrailingOnes<uint64_t>(Bits);
  }
  default:
    llvm_unreachable("unknown TRaX fixup kind");
  }
}

void TRaXAsmBackend::applyFixup(const MCAssembler &Asm, const MCFixup &Fixup,
                                const MCValue &Target,
                                MutableArrayRef<char> Data, uint64_t Value,
                                bool IsResolved,
                                const MCSubtargetInfo *STI) const {
  MCFixupKind Kind = Fixup.getKind();
  if (Kind >= FirstLiteralRelocationKind)
    return;
  MCContext &Ctx = Asm.getContext();
  Value = adjustFixupValue(Fixup, Value, Ctx);
  if (!Value)
    return; // nothing to add to the (zero) field
  const MCFixupKindInfo &Info = getFixupKindInfo(Kind);
  unsigned Offset = Fixup.getOffset();
  unsigned NumBytes = alignTo(Info.TargetSize + Info.TargetOffset, 8) / 8;
  assert(Offset + NumBytes <= Data.size() && "fixup outside the fragment");
  Value <<= Info.TargetOffset;
  for (unsigned I = 0; I != NumBytes; ++I)
    Data[Offset + I] |= uint8_t((Value >> (I * 8)) & 0xff);
}

MCAsmBackend *llvm::createTRaXAsmBackend(const Target &T,
                                         const MCSubtargetInfo &STI,
                                         const MCRegisterInfo &MRI,
                                         const MCTargetOptions &Options) {
  uint8_t OSABI = MCELFObjectTargetWriter::getOSABI(STI.getTargetTriple().getOS());
  return new TRaXAsmBackend(OSABI);
}
