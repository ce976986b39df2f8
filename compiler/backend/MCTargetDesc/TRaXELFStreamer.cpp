//===-- TRaXELFStreamer.cpp - TRaX object file streamer -------------------===//

#include "MCTargetDesc/TRaXELFStreamer.h"
#include "MCTargetDesc/TRaXMCTargetDesc.h"
#include "llvm/MC/MCAssembler.h"
#include "llvm/MC/MCELFObjectWriter.h"
#include "llvm/MC/MCInst.h"

using namespace llvm;

static unsigned eflagsFor(unsigned Opcode) {
  switch (Opcode) {
  case TRaX::FMADD:
  case TRaX::FMSUB:
  case TRaX::FNMADD:
  case TRaX::FNMSUB:
    return TRaX::EF_TRAX_FMA;
  case TRaX::FRCPA:
  case TRaX::FRSQRTA:
  case TRaX::FDIVA:
    return TRaX::EF_TRAX_APPROX;
  default:
    return 0;
  }
}

void TRaXELFStreamer::emitInstruction(const MCInst &Inst,
                                      const MCSubtargetInfo &STI) {
  if (unsigned Flags = eflagsFor(Inst.getOpcode())) {
    auto &W = static_cast<ELFObjectWriter &>(getAssembler().getWriter());
    W.setELFHeaderEFlags(W.getELFHeaderEFlags() | Flags);
  }
  MCELFStreamer::emitInstruction(Inst, STI);
}

MCStreamer *llvm::createTRaXELFStreamer(const Triple &T, MCContext &Ctx,
                                        std::unique_ptr<MCAsmBackend> &&TAB,
                                        std::unique_ptr<MCObjectWriter> &&OW,
                                        std::unique_ptr<MCCodeEmitter> &&Emitter) {
  return new TRaXELFStreamer(Ctx, std::move(TAB), std::move(OW), std::move(Emitter));
}
