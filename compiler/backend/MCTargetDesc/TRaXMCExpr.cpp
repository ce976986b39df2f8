//===-- TRaXMCExpr.cpp - %hi / %lo expressions ----------------------------===//

#include "MCTargetDesc/TRaXMCExpr.h"
#include "MCTargetDesc/TRaXBaseInfo.h"
#include "llvm/ADT/StringSwitch.h"
#include "llvm/MC/MCContext.h"
#include "llvm/MC/MCStreamer.h"
#include "llvm/MC/MCValue.h"
#include "llvm/Support/raw_ostream.h"

using namespace llvm;

const TRaXMCExpr *TRaXMCExpr::create(const MCExpr *Expr, VariantKind Kind,
                                     MCContext &Ctx) {
  return new (Ctx) TRaXMCExpr(Expr, Kind);
}

TRaXMCExpr::VariantKind TRaXMCExpr::getVariantKindForName(StringRef Name) {
  return StringSwitch<VariantKind>(Name.lower())
      .Case("hi", VK_TRaX_HI)
      .Case("lo", VK_TRaX_LO)
      .Default(VK_TRaX_None);
}

void TRaXMCExpr::printImpl(raw_ostream &OS, const MCAsmInfo *MAI) const {
  OS << (Kind == VK_TRaX_HI ? "%hi(" : "%lo(");
  Expr->print(OS, MAI);
  OS << ')';
}

bool TRaXMCExpr::evaluateAsRelocatableImpl(MCValue &Res, const MCAssembler *Asm,
                                           const MCFixup *Fixup) const {
  if (!getSubExpr()->evaluateAsRelocatable(Res, Asm, Fixup))
    return false;
  // A constant folds right here: %hi(0x12345) is 0x12.
  if (Res.isAbsolute()) {
    int64_t V = Res.getConstant();
    Res = MCValue::get(Kind == VK_TRaX_HI ? TRaXII::hi20(V) : TRaXII::lo12(V));
    return true;
  }
  // The fixup applies the operator; a difference of two symbols cannot be split.
  Res = MCValue::get(Res.getSymA(), Res.getSymB(), Res.getConstant(), getKind());
  return !Res.getSymB();
}

void TRaXMCExpr::visitUsedExpr(MCStreamer &Streamer) const {
  Streamer.visitUsedExpr(*getSubExpr());
}
