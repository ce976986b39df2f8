//===-- TRaXMCTargetDesc.h - TRaX target descriptions -----------*- C++ -*-===//
#ifndef LLVM_LIB_TARGET_TRAX_MCTARGETDESC_TRAXMCTARGETDESC_H
#define LLVM_LIB_TARGET_TRAX_MCTARGETDESC_TRAXMCTARGETDESC_H

#include "llvm/MC/MCTargetOptions.h"
#include <cstdint>
#include <memory>

namespace llvm {
class MCAsmBackend;
class MCCodeEmitter;
class MCContext;
class MCInstrInfo;
class MCObjectTargetWriter;
class MCRegisterInfo;
class MCSubtargetInfo;
class Target;

namespace TRaX {
/// ELF e_machine of TRaX objects and executables ("TR").
constexpr uint16_t EM_TRAX = 0x5452;
/// e_flags bits (docs/isa.md "Executables").
constexpr unsigned EF_TRAX_FMA = 1u << 0;
constexpr unsigned EF_TRAX_APPROX = 1u << 1;
} // namespace TRaX

MCCodeEmitter *createTRaXMCCodeEmitter(const MCInstrInfo &MCII, MCContext &Ctx);
MCAsmBackend *createTRaXAsmBackend(const Target &T, const MCSubtargetInfo &STI,
                                   const MCRegisterInfo &MRI,
                                   const MCTargetOptions &Options);
std::unique_ptr<MCObjectTargetWriter> createTRaXELFObjectWriter(uint8_t OSABI);
} // namespace llvm

// Register and instruction enums (TRaX::R5, TRaX::ADDI, ...).
#define GET_REGINFO_ENUM
#include "TRaXGenRegisterInfo.inc"

#define GET_INSTRINFO_ENUM
#define GET_INSTRINFO_MC_HELPER_DECLS
#include "TRaXGenInstrInfo.inc"

#define GET_SUBTARGETINFO_ENUM
#include "TRaXGenSubtargetInfo.inc"

#endif
