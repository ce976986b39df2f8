//===-- TRaXELFStreamer.h - TRaX object file streamer -----------*- C++ -*-===//
#ifndef LLVM_LIB_TARGET_TRAX_MCTARGETDESC_TRAXELFSTREAMER_H
#define LLVM_LIB_TARGET_TRAX_MCTARGETDESC_TRAXELFSTREAMER_H

#include "llvm/MC/MCAsmBackend.h"
#include "llvm/MC/MCCodeEmitter.h"
#include "llvm/MC/MCELFStreamer.h"
#include "llvm/MC/MCObjectWriter.h"

namespace llvm {

/// An ELF streamer that records in e_flags which optional instructions the object
/// uses (fma: bit 0, approx: bit 1), whether they come from codegen or assembly.
class TRaXELFStreamer : public MCELFStreamer {
public:
  TRaXELFStreamer(MCContext &Context, std::unique_ptr<MCAsmBackend> TAB,
                  std::unique_ptr<MCObjectWriter> OW,
                  std::unique_ptr<MCCodeEmitter> Emitter)
      : MCELFStreamer(Context, std::move(TAB), std::move(OW), std::move(Emitter)) {}

  void emitInstruction(const MCInst &Inst, const MCSubtargetInfo &STI) override;
};

MCStreamer *createTRaXELFStreamer(const Triple &T, MCContext &Ctx,
                                  std::unique_ptr<MCAsmBackend> &&TAB,
                                  std::unique_ptr<MCObjectWriter> &&OW,
                                  std::unique_ptr<MCCodeEmitter> &&Emitter);
} // namespace llvm

#endif
