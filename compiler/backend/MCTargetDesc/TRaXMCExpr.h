//===-- TRaXMCExpr.h - %hi / %lo expressions --------------------*- C++ -*-===//
#ifndef LLVM_LIB_TARGET_TRAX_MCTARGETDESC_TRAXMCEXPR_H
#define LLVM_LIB_TARGET_TRAX_MCTARGETDESC_TRAXMCEXPR_H

#include "llvm/MC/MCExpr.h"

namespace llvm {

/// `%hi(expr)` (the lui part, bits 31:12) and `%lo(expr)` (bits 11:0) of an address.
class TRaXMCExpr : public MCTargetExpr {
public:
  enum VariantKind { VK_TRaX_None, VK_TRaX_HI, VK_TRaX_LO };

private:
  const MCExpr *Expr;
  const VariantKind Kind;

  TRaXMCExpr(const MCExpr *Expr, VariantKind Kind) : Expr(Expr), Kind(Kind) {}

public:
  static const TRaXMCExpr *create(const MCExpr *Expr, VariantKind Kind,
                                  MCContext &Ctx);

  VariantKind getKind() const { return Kind; }
  const MCExpr *getSubExpr() const { return Expr; }

  /// "hi" -> VK_TRaX_HI, "lo" -> VK_TRaX_LO, else VK_TRaX_None (for the asm parser).
  static VariantKind getVariantKindForName(StringRef Name);

  void printImpl(raw_ostream &OS, const MCAsmInfo *MAI) const override;
  bool evaluateAsRelocatableImpl(MCValue &Res, const MCAssembler *Asm,
                                 const MCFixup *Fixup) const override;
  void visitUsedExpr(MCStreamer &Streamer) const override;
  MCFragment *findAssociatedFragment() const override {
    return getSubExpr()->findAssociatedFragment();
  }
  void fixELFSymbolsInTLSFixups(MCAssembler &) const override {}

  static bool classof(const MCExpr *E) { return E->getKind() == MCExpr::Target; }
};

} // namespace llvm

#endif
