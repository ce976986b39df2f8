//===-- TRaXELFObjectWriter.cpp - TRaX ELF relocations --------------------===//
//
// ELF32 little-endian, e_machine EM_TRAX, Elf32_Rela relocations numbered as in
// docs/isa.md "Executables".
//
//===----------------------------------------------------------------------===//

#include "MCTargetDesc/TRaXFixupKinds.h"
#include "MCTargetDesc/TRaXMCTargetDesc.h"
#include "llvm/MC/MCContext.h"
#include "llvm/MC/MCELFObjectWriter.h"
#include "llvm/MC/MCFixup.h"
#include "llvm/MC/MCObjectWriter.h"
#include "llvm/MC/MCValue.h"

using namespace llvm;

namespace {
enum TRaXReloc : unsigned {
  R_TRAX_NONE = 0,
  R_TRAX_32 = 1,
  R_TRAX_HI20 = 2,
  R_TRAX_LO12 = 3,
  R_TRAX_BRANCH = 4,
  R_TRAX_JUMP = 5,
};

class TRaXELFObjectWriter : public MCELFObjectTargetWriter {
public:
  explicit TRaXELFObjectWriter(uint8_t OSABI)
      : MCELFObjectTargetWriter(/*Is64Bit=*/false, OSABI, TRaX::EM_TRAX,
                                /*HasRelocationAddend=*/true) {}

protected:
  unsigned getRelocType(MCContext &Ctx, const MCValue &Target,
                        const MCFixup &Fixup, bool IsPCRel) const override {
    unsigned Kind = Fixup.getTargetKind();
    if (Kind >= FirstLiteralRelocationKind)
      return Kind - FirstLiteralRelocationKind;
    switch (Kind) {
    case FK_Data_4:
      if (IsPCRel)
        break;
      return R_TRAX_32;
    case TRaX::fixup_trax_hi20:
      return R_TRAX_HI20;
    case TRaX::fixup_trax_lo12:
      return R_TRAX_LO12;
    case TRaX::fixup_trax_branch:
      return R_TRAX_BRANCH;
    case TRaX::fixup_trax_jump:
      return R_TRAX_JUMP;
    default:
      break;
    }
    Ctx.reportError(Fixup.getLoc(), "TRaX has no relocation for this expression");
    return R_TRAX_NONE;
  }

};
} // namespace

std::unique_ptr<MCObjectTargetWriter>
llvm::createTRaXELFObjectWriter(uint8_t OSABI) {
  return std::make_unique<TRaXELFObjectWriter>(OSABI);
}
