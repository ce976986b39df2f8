// The pre-decoded form of .text that the interpreters run: one compact record
// per word.
#pragma once

#include "trax/isa/Isa.h"

#include <cstdint>

namespace trax::sim {

// Pseudo-ops appended after the table's ops: words that fault when executed.
enum InternalOp : uint16_t {
  OpIllegal = isa::NumOps, // not an instruction
  OpNoFeature, // needs a feature the chip lacks (aux = the table op)
  OpBadTarget, // stands for a branch/jal whose target is outside .text
  OpEndOfText, // execution ran past the last instruction
  NumDecodedOps
};

// Register index that writes to r0 are redirected to, so no handler checks rd
// == 0.
inline constexpr uint8_t SinkRegister = 64;
inline constexpr unsigned NumRegisterSlots = 65;

struct DecodedInsn {
  // The fast interpreter's handler (a label address), filled in by
  // linkHandlers().
  const void *handler = nullptr;
  // Executions of this record; each host worker runs its own copy of the
  // decoded program, so counting is one increment of a line already in cache,
  // with no sharing between workers.
  uint64_t count = 0;
  int32_t imm = 0; // for branches/jal: the offset in records (may point at an
                   // OpBadTarget)
  uint8_t rd = SinkRegister, rs1 = 0, rs2 = 0, rs3 = 0;
  uint16_t op = OpIllegal; // isa::Op or InternalOp
  // op, or op + NumDecodedOps for the stack-checked variant (rd is sp, so the
  // handler verifies sp after the write).
  uint16_t handlerIndex = OpIllegal;
  uint32_t aux = 0; // OpBadTarget: the target byte address; OpNoFeature: the op
};
static_assert(sizeof(DecodedInsn) == 32);

} // namespace trax::sim
